//! # rockfrag-fragility — lognormal fragility functions
//!
//! Pure computation (no I/O, no threads) of the two fragility estimators of
//! the 2020 thesis on rocking structures with inerters: the
//! maximum-likelihood overturning fragility of §3.7.3 (eq 3.39) and the
//! Cloud-to-IDA limit-state fragility of §7.9.3 (spec study 5; also used
//! for the Ch. 4 walls). The crate depends on no other rockfrag crate; the
//! structural analysis that Cloud-to-IDA drives is a callback ([`Rerun`]),
//! so the pipeline decides how (and in parallel or not) records are rerun.
//!
//! ## Principal types and functions
//!
//! * [`FragilityData`] — validated `(IM_j > 0, z_j ∈ {0,1})` observations;
//!   [`log_likelihood`], [`log_likelihood_gradient`] — eq 3.39 and its
//!   analytic gradient in `(ln θ, ln β)`.
//! * [`MleSettings`], [`fit_lognormal_mle`] / [`fit_lognormal`] →
//!   [`FragilityFit`] with a [`FitStatus`] (`Converged`, `MaxIterations`,
//!   `Stalled`, `Degenerate` with a [`DegenerateReason`]).
//! * [`CloudPoint`], [`CloudFit`] — cloud data and `ln DCR = ln a + b ln IM`.
//! * [`CloudToIdaSettings`], [`Rerun`] / [`RerunOutcome`] / [`RerunWithIm`], [`cloud_to_ida`] /
//!   [`cloud_to_ida_from_cloud`] → [`CloudToIdaResult`] ([`IdaPoint`],
//!   [`BoxHalfWidths`], [`Exclusion`], [`CloudToIdaStatus`]).
//! * [`normal_cdf`], [`normal_ln_cdf`], [`normal_pdf`], [`normal_ln_pdf`],
//!   [`inverse_mills_ratio`] — the standard normal, robust in both tails.
//! * [`FragilityError`] — the single error type (invalid inputs/settings).
//!
//! ## Overturning fragility by maximum likelihood (eq 3.39)
//!
//! With `z_j = 1` for overturning (exceedance) at intensity `x_j`, the
//! lognormal fragility `P(z = 1 | IM = x) = Φ(ln(x/θ)/β)` has likelihood
//!
//! ```text
//! L(θ, β) = Π_j Φ(u_j)^{z_j} (1 − Φ(u_j))^{1 − z_j},   u_j = (ln x_j − ln θ)/β,
//! ℓ = ln L = Σ_j [ z_j ln Φ(u_j) + (1 − z_j) ln Φ(−u_j) ].
//! ```
//!
//! (The thesis writes `μ = ln θ`.) `ℓ` is maximised over `p = (ln θ, ln β)`,
//! so `β > 0` needs no constraint. With `λ = φ/Φ`,
//! `g_j = z_j λ(u_j) − (1 − z_j) λ(−u_j)`:
//! `∂ℓ/∂ln θ = −Σ g_j/β`, `∂ℓ/∂ln β = −Σ g_j u_j`. `ln Φ` and `λ` are
//! evaluated without forming `Φ` in the tails (Mills-ratio continued
//! fraction), so `ℓ` is finite for every finite `p` — no `ln 0`.
//!
//! The optimiser is argmin's BFGS with a Moré–Thuente line search on
//! `−ℓ/N` with the analytic gradient, started at `ln θ₀` = midpoint of the
//! two classes' mean `ln x`, `β₀` = standard deviation of `ln x`; if it
//! fails or stalls, argmin's Nelder–Mead continues from the best point. The
//! fit is `Converged` when `‖∇ℓ‖/N <= gradient_tolerance` at the returned
//! point. The MLE does not exist, and the status is `Degenerate` (never an
//! error or a panic), when all outcomes are 0 or all 1, when the classes are
//! (quasi-)separated (`max{x : z = 0} <= min{x : z = 1}`, `β → 0`), or when
//! the dispersion runs off beyond `max_beta` (exceedances not increasing
//! with IM, `β → ∞`).
//!
//! ## Cloud-to-IDA (Miano et al. 2018; thesis §7.9.3, eq 7.54)
//!
//! The performance variable is the critical demand-to-capacity ratio
//! `DCR_LS = D/C(LS)` (eq 7.54), equal to 1 at the onset of the limit state.
//! Given the cloud `(IM_i, DCR_i)` of records `i` at scale 1 and its
//! regression `ln DCR = ln a + b ln IM` with residual dispersion `β`
//! (eq 7.51–7.52; [`CloudFit::from_points`] computes it, or pass one):
//!
//! 1. `IM* = IM(DCR=1) = (1/a)^{1/b}`.
//! 2. Selection box: `|ln IM_i − ln IM*| <= ¼·β/b` and `|ln DCR_i| <= ½·β`,
//!    restricted to records whose scale factor `1/DCR_i` is below
//!    `max_scale` = 1.5 *up or down* (`1/1.5 < 1/DCR_i < 1.5`: "scaled
//!    up/down by a factor lower than 1.5"). If fewer than `min_records` = 20
//!    qualify, both half-widths are multiplied by `widening_factor` = 1.25,
//!    at most `max_widenings` = 10 times (×9.3); if even the widest box is
//!    short, its records are used and the status is `TooFewSelected`.
//! 3. Each selected record is rerun at `s₁ = 1/DCR_i` giving `DCR'`; the IDA
//!    segment between `(ln 1, ln DCR_i)` and `(ln s₁, ln DCR')` is
//!    intersected with `ln DCR = 0` (log-log interpolation) to give the next
//!    scale; the record is rerun there and the estimate refined by the secant
//!    through the nearest bracketing pair of all its points (largest
//!    `ln DCR < 0`, smallest `ln DCR > 0`; without a bracket, the two points
//!    closest to `ln DCR = 0`), until a rerun has `|ln DCR| < tolerance`
//!    (0.01) or `max_refinements` (2) reruns after the first are spent. The
//!    estimate is `IM_i(DCR=1) = s·IM_i` at the converged rerun, else the
//!    final interpolation (reported in `not_within_tolerance`).
//!
//!    *IMs not proportional to the scale* (the uniform duration t_uni of
//!    thesis Fig 3.18 / eq 4.21, used by the Ch. 4 fragilities of Fig 4.16):
//!    the trace above is carried out in `(ln s, ln DCR)`, which needs no
//!    assumption about the IM, and the IM of every rerun and of the estimate
//!    is that of the *scaled record*, `IM_i(s)`, supplied by
//!    [`Rerun::im`] ([`RerunWithIm`]) and computed exactly as for the cloud;
//!    `IM_i(DCR=1) = IM_i(s*)` at the converged (or finally interpolated)
//!    scale `s*`. The selection box (step 2) is unchanged: it is drawn on the
//!    scale-1 cloud in `(ln IM, ln DCR)`, and its scale-factor limit is on
//!    `1/DCR_i`, the first rerun's scale, which does not involve the IM.
//!    An estimate whose IM is not `> 0` is excluded
//!    ([`ExclusionReason::NonPositiveIm`]).
//! 4. Reruns that collapse, do not converge or return an invalid DCR exclude
//!    the record (reported with the scale and reason; the thesis is silent —
//!    excluding collapses can bias the median upwards if they are frequent).
//! 5. Lognormal fit of the estimates: median `= exp(mean ln IM_i(DCR=1))`,
//!    `β = √(Σ (ln IM_i − mean)² / (N − 1))` (moment estimators; `N − 1`
//!    for the unbiased variance).
//!
//! For a model linear in the scale (`DCR(s) = s·DCR_i`) the first rerun is
//! exactly at `DCR = 1`, and for a power law `DCR ∝ s^k` the log-log secant
//! is exact: both are tested.
//!
//! ## References
//!
//! * Baker, J. W. (2015). Efficient analytical fragility function fitting
//!   using dynamic structural analysis. *Earthquake Spectra* 31(1), 579–599.
//! * Miano, A., Jalayer, F., Ebrahimian, H. & Prota, A. (2018). Cloud to
//!   IDA: efficient fragility assessment with limited scaling. *Earthquake
//!   Engineering & Structural Dynamics* 47(5), 1124–1147.
//! * Jalayer, F., Ebrahimian, H., Miano, A., Manfredi, G. & Sezen, H.
//!   (2017). Analytical fragility assessment using unscaled ground motion
//!   records. *Earthquake Engineering & Structural Dynamics* 46(15),
//!   2639–2663.
//! * Albert, A. & Anderson, J. A. (1984). On the existence of maximum
//!   likelihood estimates in logistic regression models. *Biometrika* 71(1),
//!   1–10 (separation; the same conditions hold for the probit model).
//! * The 2020 PhD thesis, §3.7.3 (eq 3.39) and §7.9.2–7.9.3 (eq 7.51–7.54).
#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod cloud_fit;
mod cloud_to_ida;
mod error;
mod likelihood;
mod lognormal;
mod mle;
mod normal;
mod selection;
mod settings;

pub use cloud_fit::{CloudFit, CloudPoint};
pub use cloud_to_ida::{
    cloud_to_ida, cloud_to_ida_from_cloud, CloudToIdaResult, CloudToIdaStatus, Exclusion,
    ExclusionReason, IdaPoint, Rerun, RerunOutcome, RerunWithIm,
};
pub use error::FragilityError;
pub use likelihood::{log_likelihood, log_likelihood_gradient, FragilityData};
pub use mle::{
    fit_lognormal, fit_lognormal_mle, DegenerateReason, FitStatus, FragilityFit, MleSettings,
};
pub use normal::{inverse_mills_ratio, normal_cdf, normal_ln_cdf, normal_ln_pdf, normal_pdf};
pub use selection::BoxHalfWidths;
pub use settings::CloudToIdaSettings;
