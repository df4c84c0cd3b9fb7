//! Power-law demand model fitted by least squares in log space, and the
//! cloud fragility it implies.

use serde::{Deserialize, Serialize};

use crate::error::CloudError;
use crate::normal::standard_normal_cdf;
use crate::point::{CloudPoint, ExclusionReason};

/// Minimum number of usable points for [`fit_power_law`] (the dispersion of
/// eq 7.52 has `N − 2` degrees of freedom).
pub const MIN_POINTS: usize = 3;

/// A fitted cloud demand model `EDP̂ = a·IM^b` with constant lognormal
/// dispersion `β = β_EDP|IM` (thesis eq 3.37–3.38, 4.32–4.33, 7.51–7.52).
///
/// A plain result record: fields are public and not re-validated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DemandModel {
    /// Coefficient `a` of the median demand `a·IM^b` (`ln a` is the intercept).
    pub a: f64,
    /// Exponent `b` (slope of `ln EDP` on `ln IM`).
    pub b: f64,
    /// Standard error of the regression in log space,
    /// `β = √(Σ(ln EDP_i − ln(a·IM_i^b))² / (N − 2))` (eq 7.52).
    pub beta: f64,
    /// Coefficient of determination of the log-space regression,
    /// `R² = 1 − SS_res/SS_tot` (`1` when all `ln EDP` coincide).
    pub r_squared: f64,
    /// Number `N` of points used in the fit.
    pub n: usize,
    /// Points excluded as [`ExclusionReason::Overturned`].
    pub excluded_overturned: usize,
    /// Points excluded as [`ExclusionReason::NotConverged`].
    pub excluded_not_converged: usize,
    /// Points excluded as [`ExclusionReason::NonPositive`] (explicitly, or
    /// because their IM or EDP was `<= 0`).
    pub excluded_non_positive: usize,
}

impl DemandModel {
    /// Median demand `a·im^b` (eq 3.37).
    pub fn median(&self, im: f64) -> f64 {
        self.a * im.powf(self.b)
    }

    /// The IM whose median demand equals `edp`, `(edp/a)^(1/b)`: with
    /// `edp` = capacity (or `1` for a DCR model) this is `IM^{DCR=1}` of the
    /// cloud-to-IDA procedure (§7.9.3). Infinite or NaN if `b = 0`.
    pub fn im_at_edp(&self, edp: f64) -> f64 {
        (edp / self.a).powf(1.0 / self.b)
    }

    /// `P(EDP > edp_capacity | IM = im) = Φ((ln(a·im^b) − ln edp_capacity)/β)`,
    /// the cloud fragility (Jalayer & Cornell 2009; for a DCR model with
    /// capacity 1 it is `Φ(ln(a_DCR·IM^b)/β)`).
    ///
    /// `ln(a·im^b)` is evaluated as `ln a + b·ln im` (no overflow). A
    /// degenerate `β = 0` (perfect fit) gives the step `1`/`0`, and `½` where
    /// the median equals the capacity. `edp_capacity <= 0` gives `1`.
    pub fn prob_exceed(&self, edp_capacity: f64, im: f64) -> f64 {
        let d = self.a.ln() + self.b * im.ln() - edp_capacity.ln();
        if self.beta == 0.0 && d == 0.0 {
            return 0.5;
        }
        standard_normal_cdf(d / self.beta)
    }

    /// Lognormal fragility in IM implied by the cloud model for a capacity:
    /// `(median IM, β_IM) = ((capacity/a)^(1/b), β/|b|)`.
    ///
    /// For `b > 0`, `prob_exceed(capacity, im) = Φ(ln(im/median)/β_IM)`
    /// exactly; for `b < 0` the demand decreases with IM and the fragility is
    /// `1 − Φ(ln(im/median)/β_IM)` instead.
    pub fn cloud_fragility_median_beta(&self, capacity: f64) -> (f64, f64) {
        (self.im_at_edp(capacity), self.beta / self.b.abs())
    }
}

/// Fits `ln EDP = ln a + b·ln IM` by ordinary least squares over the usable
/// points (eq 3.38 / 4.33 / 7.51) and the dispersion `β` of eq 7.52.
///
/// A point is *usable* if `excluded` is `None` and both its IM and EDP are
/// `> 0`; a non-excluded point with a value `<= 0` is counted as
/// [`ExclusionReason::NonPositive`]. Points with `excluded = Some(_)` are
/// counted by reason and never inspected.
///
/// The normal equations are solved in centred form (means by a corrected
/// two-pass sum): `b = S_xy/S_xx`, `ln a = ȳ − b·x̄`, with `x = ln IM`,
/// `y = ln EDP`; residuals `e_i = (y_i − ȳ) − b(x_i − x̄)`,
/// `β = √(Σe²/(N − 2))`, `R² = 1 − Σe²/S_yy`.
///
/// # Errors
///
/// * [`CloudError::NonFinite`] — a non-excluded IM or EDP is NaN or ±∞
///   (first such point, IM checked before EDP);
/// * [`CloudError::TooFewPoints`] — fewer than [`MIN_POINTS`] usable points;
/// * [`CloudError::ZeroImVariance`] — all usable points share one IM.
pub fn fit_power_law(points: &[CloudPoint]) -> Result<DemandModel, CloudError> {
    let mut xs = Vec::with_capacity(points.len());
    let mut ys = Vec::with_capacity(points.len());
    let mut first_im = f64::NAN;
    let (mut overturned, mut not_converged, mut non_positive) = (0usize, 0usize, 0usize);

    for (index, p) in points.iter().enumerate() {
        match p.excluded {
            Some(ExclusionReason::Overturned) => {
                overturned += 1;
                continue;
            }
            Some(ExclusionReason::NotConverged) => {
                not_converged += 1;
                continue;
            }
            Some(ExclusionReason::NonPositive) => {
                non_positive += 1;
                continue;
            }
            None => {}
        }
        if !p.im.is_finite() {
            return Err(CloudError::NonFinite {
                index,
                field: "im",
                value: p.im,
            });
        }
        if !p.edp.is_finite() {
            return Err(CloudError::NonFinite {
                index,
                field: "edp",
                value: p.edp,
            });
        }
        if p.im <= 0.0 || p.edp <= 0.0 {
            non_positive += 1;
            continue;
        }
        if xs.is_empty() {
            first_im = p.im;
        }
        xs.push(p.im.ln());
        ys.push(p.edp.ln());
    }

    let n = xs.len();
    if n < MIN_POINTS {
        return Err(CloudError::TooFewPoints {
            usable: n,
            required: MIN_POINTS,
            excluded: overturned + not_converged + non_positive,
        });
    }
    let zero_variance = CloudError::ZeroImVariance { n, im: first_im };
    if xs.iter().all(|&x| x == xs[0]) {
        return Err(zero_variance);
    }

    let x_mean = mean(&xs);
    let y_mean = mean(&ys);
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for (&x, &y) in xs.iter().zip(&ys) {
        let (dx, dy) = (x - x_mean, y - y_mean);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    // Positive whenever two ln IM differ; kept as a guard against underflow.
    if sxx.is_nan() || sxx <= 0.0 {
        return Err(zero_variance);
    }
    let b = sxy / sxx;
    let ln_a = y_mean - b * x_mean;
    let sse: f64 = xs
        .iter()
        .zip(&ys)
        .map(|(&x, &y)| {
            let e = (y - y_mean) - b * (x - x_mean);
            e * e
        })
        .sum();
    let beta = (sse / (n - 2) as f64).sqrt();
    let r_squared = if syy > 0.0 { 1.0 - sse / syy } else { 1.0 };

    Ok(DemandModel {
        a: ln_a.exp(),
        b,
        beta,
        r_squared,
        n,
        excluded_overturned: overturned,
        excluded_not_converged: not_converged,
        excluded_non_positive: non_positive,
    })
}

/// Mean with one correction pass (`m += Σ(v − m)/n`), accurate to ~1 ulp.
fn mean(v: &[f64]) -> f64 {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    m + v.iter().map(|&x| x - m).sum::<f64>() / n
}
