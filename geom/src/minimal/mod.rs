//! Discrete minimal and CMC surfaces found numerically (thesis §4.5, Def. 90/113): the fitted
//! constant of Def. 113 with its residual.

mod cmc_fit;

pub use cmc_fit::CmcFit;
