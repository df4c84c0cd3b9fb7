//! placeholder
#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

mod error;
mod likelihood;
mod mle;
mod normal;

pub use error::FragilityError;
pub use likelihood::{log_likelihood, log_likelihood_gradient, FragilityData};
pub use mle::{fit_lognormal, fit_lognormal_mle, DegenerateReason, FitStatus, FragilityFit, MleSettings};
pub use normal::{inverse_mills_ratio, normal_cdf, normal_ln_cdf, normal_ln_pdf, normal_pdf};
