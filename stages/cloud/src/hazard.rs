//! Seismic hazard curves and the convolution of a fragility with the hazard
//! (thesis eq 7.50).

use serde::{Deserialize, Serialize};

use crate::demand::DemandModel;
use crate::error::CloudError;

/// Default largest Simpson panel width in `u = ln IM` used by
/// [`mean_annual_frequency`]. For a lognormal fragility of dispersion `β`
/// the composite-Simpson error is of order `(h/β)⁴/180` relative, i.e.
/// ~1e-11 for `β = 0.1`.
pub const DEFAULT_MAX_LN_IM_STEP: f64 = 1e-3;

/// Smallest panel width accepted by [`mean_annual_frequency_parts`]
/// (bounds the work: a curve spanning `Δu` in `ln IM` costs about
/// `Δu/h` fragility evaluations).
pub const MIN_LN_IM_STEP: f64 = 1e-6;

/// A hazard curve: mean annual frequencies of exceedance `λ(im)` (1/yr) at
/// strictly increasing, positive IM levels.
///
/// Between nodes the curve is **piecewise log-log linear**: on
/// `[im_i, im_{i+1}]`, `λ(im) = λ_i·(im/im_i)^{s_i}` with
/// `s_i = ln(λ_{i+1}/λ_i) / ln(im_{i+1}/im_i) <= 0`. Validated on
/// construction and on deserialisation: at least 2 points, IMs finite,
/// `> 0` and strictly increasing, MAFEs finite, `> 0` and non-increasing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "HazardCurveData", into = "HazardCurveData")]
pub struct HazardCurve {
    im: Vec<f64>,
    mafe: Vec<f64>,
}

/// Unvalidated serialised form of [`HazardCurve`].
#[derive(Serialize, Deserialize)]
struct HazardCurveData {
    im: Vec<f64>,
    mafe: Vec<f64>,
}

impl TryFrom<HazardCurveData> for HazardCurve {
    type Error = CloudError;
    fn try_from(d: HazardCurveData) -> Result<Self, CloudError> {
        HazardCurve::new(d.im, d.mafe)
    }
}

impl From<HazardCurve> for HazardCurveData {
    fn from(h: HazardCurve) -> Self {
        HazardCurveData {
            im: h.im,
            mafe: h.mafe,
        }
    }
}

impl HazardCurve {
    /// Validates and builds a hazard curve from IM levels and their MAFEs.
    ///
    /// # Errors
    ///
    /// [`CloudError::HazardLengthMismatch`], [`CloudError::HazardTooShort`],
    /// [`CloudError::HazardInvalidIm`], [`CloudError::HazardImNotIncreasing`],
    /// [`CloudError::HazardInvalidMafe`], [`CloudError::HazardMafeIncreasing`]
    /// (the first problem found, scanning left to right).
    pub fn new(im: Vec<f64>, mafe: Vec<f64>) -> Result<Self, CloudError> {
        if im.len() != mafe.len() {
            return Err(CloudError::HazardLengthMismatch {
                im_len: im.len(),
                mafe_len: mafe.len(),
            });
        }
        if im.len() < 2 {
            return Err(CloudError::HazardTooShort { len: im.len() });
        }
        for (index, (&x, &l)) in im.iter().zip(&mafe).enumerate() {
            if !(x.is_finite() && x > 0.0) {
                return Err(CloudError::HazardInvalidIm { index, value: x });
            }
            if !(l.is_finite() && l > 0.0) {
                return Err(CloudError::HazardInvalidMafe { index, value: l });
            }
            if index > 0 {
                let (px, pl) = (im[index - 1], mafe[index - 1]);
                if x <= px {
                    return Err(CloudError::HazardImNotIncreasing {
                        index,
                        previous: px,
                        value: x,
                    });
                }
                if l > pl {
                    return Err(CloudError::HazardMafeIncreasing {
                        index,
                        previous: pl,
                        value: l,
                    });
                }
            }
        }
        Ok(Self { im, mafe })
    }

    /// IM levels (strictly increasing).
    pub fn im(&self) -> &[f64] {
        &self.im
    }

    /// Mean annual frequencies of exceedance (1/yr), non-increasing.
    pub fn mafe(&self) -> &[f64] {
        &self.mafe
    }

    /// `λ(im)` by the piecewise log-log linear interpolation; `None` outside
    /// `[im_min, im_max]` (or for NaN).
    pub fn mafe_at(&self, im: f64) -> Option<f64> {
        let last = self.im.len() - 1;
        if !(im >= self.im[0] && im <= self.im[last]) {
            return None;
        }
        // First node >= im; index 0 only when im == im_min.
        let j = self.im.partition_point(|&x| x < im);
        if self.im[j] == im {
            return Some(self.mafe[j]);
        }
        let i = j - 1;
        let s = segment_slope(self.im[i], self.im[j], self.mafe[i], self.mafe[j]);
        Some(self.mafe[i] * (s * (im / self.im[i]).ln()).exp())
    }

    /// The IM whose MAFE is `mafe` (1/yr) — the inverse of [`HazardCurve::mafe_at`] on the same
    /// piecewise log-log linear curve: on the segment with `λ_i > mafe > λ_{i+1}`,
    /// `im = im_i·exp(ln(mafe/λ_i)/s_i)`; at a node (or on a flat run of equal MAFEs) the
    /// smallest IM with that MAFE. `None` outside `[λ_min, λ_max]` (no extrapolation) or for
    /// NaN. The IM of a return period `T` is `im_at_mafe(1/T)`.
    pub fn im_at_mafe(&self, mafe: f64) -> Option<f64> {
        let last = self.mafe.len() - 1;
        if !(mafe <= self.mafe[0] && mafe >= self.mafe[last]) {
            return None;
        }
        // First node whose MAFE is <= mafe (MAFEs are non-increasing).
        let j = self.mafe.partition_point(|&l| l > mafe);
        if self.mafe[j] == mafe {
            return Some(self.im[j]);
        }
        // j > 0: mafe < λ_0 here; λ_{j-1} > mafe > λ_j, so the slope is finite and < 0.
        let i = j - 1;
        let s = segment_slope(self.im[i], self.im[j], self.mafe[i], self.mafe[j]);
        Some(self.im[i] * ((mafe / self.mafe[i]).ln() / s).exp())
    }
}

/// Log-log slope of a hazard segment.
fn segment_slope(x0: f64, x1: f64, l0: f64, l1: f64) -> f64 {
    (l1 / l0).ln() / (x1 / x0).ln()
}

/// The two parts of the hazard integral of [`mean_annual_frequency_parts`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HazardIntegral {
    /// `∫_{im_min}^{im_max} P(LS | im) |dλ(im)|` on the interpolated curve
    /// (1/yr).
    pub within_curve: f64,
    /// `P(LS | im_max)·λ(im_max)` (1/yr): the events beyond the last hazard
    /// level, counted with the fragility at that level.
    pub above_curve: f64,
}

impl HazardIntegral {
    /// `within_curve + above_curve` (1/yr).
    pub fn total(&self) -> f64 {
        self.within_curve + self.above_curve
    }
}

/// Mean annual frequency of a limit state (eq 7.50),
/// `λ_LS = ∫ P(LS | im) |dλ(im)|`, with the default step
/// [`DEFAULT_MAX_LN_IM_STEP`]; see [`mean_annual_frequency_parts`] for the
/// quadrature and the treatment of the curve's ends.
pub fn mean_annual_frequency(hazard: &HazardCurve, fragility: impl Fn(f64) -> f64) -> f64 {
    integrate(hazard, &fragility, DEFAULT_MAX_LN_IM_STEP).total()
}

/// The hazard integral of eq 7.50 split into its two parts, with Simpson
/// panels no wider than `max_ln_im_step` in `ln IM`.
///
/// **Quadrature.** On each segment of the piecewise log-log linear curve,
/// with `u = ln im`, `|dλ| = −s_i·λ_i·e^{s_i(u − u_i)} du`, so
///
/// ```text
/// ∫_{im_i}^{im_{i+1}} P |dλ| = ∫_{u_i}^{u_{i+1}} P(e^u)·(−s_i)·λ_i·e^{s_i(u−u_i)} du,
/// ```
///
/// a smooth integrand for a smooth fragility (the kinks of the curve are at
/// segment ends), integrated by composite Simpson with an even number
/// `n = 2⌈Δu/(2h_i)⌉ >= 2` of equal panels per segment,
/// `h_i = h_max/max(1, |s_i|)` so that both the fragility and the weight
/// `e^{s_i u}` are resolved (Simpson's relative error on the weight alone
/// is ~`(s_i h)⁴/180`). Flat segments (`s_i = 0`) contribute nothing.
///
/// **Ends of the curve.** Exceedances beyond `im_max` (frequency
/// `λ(im_max)`) are added with probability `P(LS | im_max)`: exact for a
/// fragility constant beyond `im_max`, a lower bound for a non-decreasing
/// one, the error being at most `(1 − P(im_max))·λ(im_max)`. Events below
/// `im_min` are ignored (their frequency is unknown); they contribute at
/// most `P(im_min)·(λ(0⁺) − λ(im_min))`. With this convention a fragility
/// `≡ 1` gives exactly `λ(im_min)`.
///
/// The fragility is called at `im_min`, `im_max` and the Simpson nodes; its
/// values are used as given (NaN propagates).
///
/// # Errors
///
/// [`CloudError::InvalidStep`] if `max_ln_im_step` is not finite or is
/// below [`MIN_LN_IM_STEP`].
pub fn mean_annual_frequency_parts(
    hazard: &HazardCurve,
    fragility: impl Fn(f64) -> f64,
    max_ln_im_step: f64,
) -> Result<HazardIntegral, CloudError> {
    if !(max_ln_im_step.is_finite() && max_ln_im_step >= MIN_LN_IM_STEP) {
        return Err(CloudError::InvalidStep {
            value: max_ln_im_step,
        });
    }
    Ok(integrate(hazard, &fragility, max_ln_im_step))
}

/// MAF of exceeding each demand level, `λ(EDP > edp)` (eq 7.50), with the
/// cloud model's lognormal `P(EDP > edp | im)` ([`DemandModel::prob_exceed`])
/// and the default quadrature of [`mean_annual_frequency`].
pub fn demand_hazard(model: &DemandModel, hazard: &HazardCurve, edp_levels: &[f64]) -> Vec<f64> {
    edp_levels
        .iter()
        .map(|&edp| mean_annual_frequency(hazard, |im| model.prob_exceed(edp, im)))
        .collect()
}

fn integrate(hazard: &HazardCurve, fragility: &dyn Fn(f64) -> f64, h_max: f64) -> HazardIntegral {
    let (im, mafe) = (&hazard.im, &hazard.mafe);
    let mut within = 0.0;
    for i in 0..im.len() - 1 {
        let (x0, x1, l0, l1) = (im[i], im[i + 1], mafe[i], mafe[i + 1]);
        let s = segment_slope(x0, x1, l0, l1);
        if s == 0.0 {
            continue;
        }
        let (u0, u1) = (x0.ln(), x1.ln());
        let du = u1 - u0;
        // Panels resolve both the fragility (width <= h_max) and the
        // exponential weight e^{s u} (|s|·width <= h_max).
        let h_seg = h_max / s.abs().max(1.0);
        let half_panels = (du / (2.0 * h_seg)).ceil().max(1.0);
        // du <= ~1420 (the ln-range of f64), h_max >= MIN_LN_IM_STEP and
        // |s| is finite, so the count is finite (the cast saturates at worst).
        let n = 2 * (half_panels as usize);
        let h = du / n as f64;
        let g = |j: usize, x: f64| fragility(x) * (-s) * l0 * (s * j as f64 * h).exp();
        let mut sum = g(0, x0) + fragility(x1) * (-s) * l1;
        for j in 1..n {
            let w = if j % 2 == 1 { 4.0 } else { 2.0 };
            sum += w * g(j, (u0 + j as f64 * h).exp());
        }
        within += sum * h / 3.0;
    }
    let last = im.len() - 1;
    HazardIntegral {
        within_curve: within,
        above_curve: fragility(im[last]) * mafe[last],
    }
}
