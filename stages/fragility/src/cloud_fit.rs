//! Cloud data and the cloud regression `ln DCR = ln a + b ln IM` with its
//! residual dispersion (eq 3.38 / 7.51–7.52).

use serde::{Deserialize, Serialize};

use crate::error::FragilityError;

/// One cloud analysis: record `record` run unscaled (scale 1) has intensity
/// `im` and critical demand-to-capacity ratio `dcr` (eq 7.54).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CloudPoint {
    /// Caller's record index (passed back to [`Rerun::dcr`](crate::Rerun::dcr)).
    pub record: usize,
    /// Intensity measure at scale 1 (`> 0`).
    pub im: f64,
    /// DCR at scale 1 (`> 0`).
    pub dcr: f64,
}

/// Validates cloud points: non-empty, finite positive IM and DCR, distinct
/// record indices.
pub(crate) fn validate_points(points: &[CloudPoint]) -> Result<(), FragilityError> {
    if points.is_empty() {
        return Err(FragilityError::EmptyData);
    }
    let mut seen: Vec<(usize, usize)> = Vec::with_capacity(points.len());
    for (index, p) in points.iter().enumerate() {
        if !(p.im.is_finite() && p.im > 0.0) {
            return Err(FragilityError::NonPositiveIm { index, value: p.im });
        }
        if !(p.dcr.is_finite() && p.dcr > 0.0) {
            return Err(FragilityError::NonPositiveDcr {
                index,
                value: p.dcr,
            });
        }
        seen.push((p.record, index));
    }
    seen.sort_unstable();
    for w in seen.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(FragilityError::DuplicateRecord {
                record: w[0].0,
                first: w[0].1,
                second: w[1].1,
            });
        }
    }
    Ok(())
}

/// Cloud regression `ln DCR = ln a + b·ln IM` with residual logarithmic
/// standard deviation `β = β_DCR|IM`.
///
/// Invariant (enforced by [`CloudFit::new`] and by deserialisation):
/// `ln a` finite, `b` finite and `> 0`, `β` finite and `> 0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawCloudFit")]
pub struct CloudFit {
    ln_a: f64,
    b: f64,
    beta: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCloudFit {
    ln_a: f64,
    b: f64,
    beta: f64,
}

impl TryFrom<RawCloudFit> for CloudFit {
    type Error = FragilityError;
    fn try_from(r: RawCloudFit) -> Result<Self, FragilityError> {
        Self::new(r.ln_a, r.b, r.beta)
    }
}

impl CloudFit {
    /// Validates given regression coefficients.
    ///
    /// # Errors
    /// [`FragilityError::InvalidCloudFit`] unless `ln a` is finite and `b`,
    /// `β` are finite and `> 0`.
    pub fn new(ln_a: f64, b: f64, beta: f64) -> Result<Self, FragilityError> {
        if ln_a.is_finite() && b.is_finite() && b > 0.0 && beta.is_finite() && beta > 0.0 {
            Ok(Self { ln_a, b, beta })
        } else {
            Err(FragilityError::InvalidCloudFit { ln_a, b, beta })
        }
    }

    /// Ordinary least squares of `ln DCR` on `ln IM` (eq 7.51) with
    /// `β = √(Σ residual² / (N − 2))` (eq 7.52).
    ///
    /// # Errors
    /// The validation errors of the points, [`FragilityError::TooFewCloudPoints`]
    /// for fewer than 3 points or identical IMs, and
    /// [`FragilityError::InvalidCloudFit`] when the fit has `b <= 0` or
    /// `β = 0` (a perfect fit leaves no selection box).
    pub fn from_points(points: &[CloudPoint]) -> Result<Self, FragilityError> {
        validate_points(points)?;
        let n = points.len();
        let nf = n as f64;
        let mx = points.iter().map(|p| p.im.ln()).sum::<f64>() / nf;
        let my = points.iter().map(|p| p.dcr.ln()).sum::<f64>() / nf;
        let sxx: f64 = points.iter().map(|p| (p.im.ln() - mx).powi(2)).sum();
        let sxy: f64 = points
            .iter()
            .map(|p| (p.im.ln() - mx) * (p.dcr.ln() - my))
            .sum();
        if n < 3 || sxx <= 0.0 {
            return Err(FragilityError::TooFewCloudPoints { count: n });
        }
        let b = sxy / sxx;
        let ln_a = my - b * mx;
        let ss: f64 = points
            .iter()
            .map(|p| (p.dcr.ln() - ln_a - b * p.im.ln()).powi(2))
            .sum();
        Self::new(ln_a, b, (ss / (nf - 2.0)).sqrt())
    }

    /// Intercept `ln a`.
    #[must_use]
    pub fn ln_a(&self) -> f64 {
        self.ln_a
    }

    /// Slope `b`.
    #[must_use]
    pub fn b(&self) -> f64 {
        self.b
    }

    /// Residual logarithmic standard deviation `β_DCR|IM`.
    #[must_use]
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// The IM at which the median cloud demand reaches the limit state,
    /// `IM(DCR=1) = (1/a)^(1/b) = exp(−ln a / b)`.
    #[must_use]
    pub fn im_at_dcr1(&self) -> f64 {
        (-self.ln_a / self.b).exp()
    }
}
