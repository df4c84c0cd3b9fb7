//! Validated binary fragility data and the lognormal (probit) log-likelihood
//! of eq 3.39 with its analytic gradient.

use serde::{Deserialize, Serialize};

use crate::error::FragilityError;
use crate::normal::{inverse_mills_ratio, normal_ln_cdf};

/// Validated observations `(IM_j > 0, z_j ∈ {0, 1})` for a fragility fit.
///
/// Invariant (enforced by [`FragilityData::new`]): at least one observation,
/// every IM finite and `> 0`, every outcome 0 or 1. The natural logarithms
/// of the IMs are stored.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FragilityData {
    ln_im: Vec<f64>,
    exceeded: Vec<bool>,
}

impl FragilityData {
    /// Validates and stores the observations.
    ///
    /// # Errors
    /// [`FragilityError::EmptyData`], [`FragilityError::LengthMismatch`],
    /// [`FragilityError::NonPositiveIm`] (first offending index) or
    /// [`FragilityError::InvalidOutcome`] (first offending index).
    pub fn new(im: &[f64], outcomes: &[u8]) -> Result<Self, FragilityError> {
        if im.len() != outcomes.len() {
            return Err(FragilityError::LengthMismatch {
                ims: im.len(),
                outcomes: outcomes.len(),
            });
        }
        if im.is_empty() {
            return Err(FragilityError::EmptyData);
        }
        let mut ln_im = Vec::with_capacity(im.len());
        let mut exceeded = Vec::with_capacity(im.len());
        for (index, (&x, &y)) in im.iter().zip(outcomes).enumerate() {
            if !(x.is_finite() && x > 0.0) {
                return Err(FragilityError::NonPositiveIm { index, value: x });
            }
            if y > 1 {
                return Err(FragilityError::InvalidOutcome { index, value: y });
            }
            ln_im.push(x.ln());
            exceeded.push(y == 1);
        }
        Ok(Self { ln_im, exceeded })
    }

    /// Number of observations.
    #[must_use]
    pub fn len(&self) -> usize {
        self.ln_im.len()
    }

    /// Always `false` (construction rejects empty data); provided for API
    /// completeness.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.ln_im.is_empty()
    }

    /// Natural logarithms of the intensity measures.
    #[must_use]
    pub fn ln_im(&self) -> &[f64] {
        &self.ln_im
    }

    /// Outcomes (`true` = limit state exceeded / overturned).
    #[must_use]
    pub fn exceeded(&self) -> &[bool] {
        &self.exceeded
    }

    /// Number of observations with outcome 1.
    #[must_use]
    pub fn count_exceeded(&self) -> usize {
        self.exceeded.iter().filter(|&&e| e).count()
    }
}

impl<'de> Deserialize<'de> for FragilityData {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            im: Vec<f64>,
            outcomes: Vec<u8>,
        }
        let raw = Raw::deserialize(d)?;
        Self::new(&raw.im, &raw.outcomes).map_err(serde::de::Error::custom)
    }
}

/// Log-likelihood of eq 3.39 at `(ln θ, ln β)`:
///
/// ```text
/// ℓ = Σ_j [ z_j ln Φ(u_j) + (1 − z_j) ln Φ(−u_j) ],   u_j = (ln IM_j − ln θ)/β,
/// ```
///
/// using `1 − Φ(u) = Φ(−u)` and the robust [`normal_ln_cdf`], so it is
/// finite for every finite argument. Non-finite arguments give `NaN` or `−∞`.
#[must_use]
pub fn log_likelihood(data: &FragilityData, ln_theta: f64, ln_beta: f64) -> f64 {
    let beta = ln_beta.exp();
    data.ln_im
        .iter()
        .zip(&data.exceeded)
        .map(|(&x, &e)| {
            let u = (x - ln_theta) / beta;
            if e {
                normal_ln_cdf(u)
            } else {
                normal_ln_cdf(-u)
            }
        })
        .sum()
}

/// Analytic gradient `[∂ℓ/∂ln θ, ∂ℓ/∂ln β]` of [`log_likelihood`]:
///
/// ```text
/// g_j = z_j λ(u_j) − (1 − z_j) λ(−u_j),   λ = φ/Φ (inverse Mills ratio),
/// ∂ℓ/∂ln θ = −Σ g_j / β,                  ∂ℓ/∂ln β = −Σ g_j u_j,
/// ```
///
/// since `∂u/∂ln θ = −1/β` and `∂u/∂ln β = −u`.
#[must_use]
pub fn log_likelihood_gradient(data: &FragilityData, ln_theta: f64, ln_beta: f64) -> [f64; 2] {
    let beta = ln_beta.exp();
    let mut sum_g = 0.0;
    let mut sum_gu = 0.0;
    for (&x, &e) in data.ln_im.iter().zip(&data.exceeded) {
        let u = (x - ln_theta) / beta;
        let g = if e {
            inverse_mills_ratio(u)
        } else {
            -inverse_mills_ratio(-u)
        };
        sum_g += g;
        sum_gu += g * u;
    }
    [-sum_g / beta, -sum_gu]
}
