//! Discrete minimal and CMC surfaces found numerically (thesis §4.5, Def. 90/113): the fitted
//! constant of Def. 113 with its residual, and Newton's method for critical points of
//! area − H·vol with fixed boundary in a normal gauge (stable or unstable).

mod cmc_fit;
mod newton;

pub use cmc_fit::CmcFit;
pub use newton::{normal_gauge_critical_point, GaugeCriticalPoint, NewtonOptions};
