//! Discrete minimal and CMC surfaces found numerically (thesis §4.5, Def. 90/113): the fitted
//! constant of Def. 113 with its residual, and Newton's method for critical points of
//! area − H·vol with fixed boundary in a normal gauge (stable or unstable), and
//! Levenberg–Marquardt with every vertex free (the full gradient, tangential part included).

mod cmc_fit;
mod full_newton;
mod newton;
mod relaxation;
#[cfg(test)]
mod relaxation_tests;

pub use cmc_fit::CmcFit;
pub use full_newton::{full_critical_point, FullCriticalPoint};
pub use newton::{normal_gauge_critical_point, GaugeCriticalPoint, NewtonOptions};
pub use relaxation::{relax_to_critical_point, RelaxationOptions, RelaxedSurface};
