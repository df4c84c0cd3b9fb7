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
//! Beyond the thesis (issue 11 §1), the crate offers the other common ways
//! to fit and use a fragility: multiple-stripe analysis, probit/logit GLMs,
//! IDA by hunt & fill with censored lognormal capacities, modelling
//! uncertainty, and vulnerability (mean loss ratio).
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
//!   [`cloud_to_ida_from_cloud`] / [`cloud_to_ida_with`] (the selected records traced by the
//!   caller, e.g. in parallel, each by [`trace_record`]) → [`CloudToIdaResult`] ([`IdaPoint`],
//!   [`BoxHalfWidths`], [`Exclusion`], [`RecordTrace`], [`CloudToIdaStatus`]
//!   with [`CloudToIdaStatus::advice`]); [`eligible_with_max_scale`].
//! * [`Stripe`], [`fit_msa`] — multiple-stripe analysis (binomial MLE);
//!   [`empirical_exceedance`] → [`EmpiricalPoint`] (fractions with standard errors).
//! * [`Link`], [`GlmSettings`], [`fit_glm`] → [`GlmFit`] with a [`GlmStatus`]
//!   — probit/logit GLM on `ln IM`.
//! * [`HuntFillSettings`], [`trace_ida`] → [`IdaTrace`] ([`IdaRun`],
//!   [`IdaPhase`], [`IdaStatus`]); [`first_crossing`] /
//!   [`first_crossing_with`]; [`fit_lognormal_censored`] for the
//!   capacities, right-censored at the cap.
//! * [`total_beta`], [`rotate_about_percentile`] — modelling uncertainty.
//! * [`DamageState`], [`mean_loss_ratio`] — vulnerability.
//! * [`normal_cdf`], [`normal_ln_cdf`], [`normal_pdf`], [`normal_ln_pdf`],
//!   [`inverse_mills_ratio`] — the standard normal, robust in both tails;
//!   [`normal_quantile`] — `Φ⁻¹`.
//!
//! ## Which distribution functions come from statrs
//!
//! The density `φ`, `ln φ` and the quantile `Φ⁻¹` are statrs' 0.19
//! (`Normal::pdf`, `ln_pdf`, `inverse_cdf`): on 50-digit mpmath references
//! they are within 2e-16, 0 and 4.4e-16 relative. `Φ`, `ln Φ` and the
//! inverse Mills ratio `φ/Φ` stay hand-written (all-positive erf series
//! for `|z| <= 1.5`, Mills-ratio continued fraction beyond; ≤ 1e-15
//! relative on `[−37.5, 8]`, `ln Φ` and `φ/Φ` to `z = −1000`): statrs'
//! `Φ = ½ erfc(−z/√2)` errs by up to 1e-10 relative (7e-11 in the lower
//! tail), and it has no `ln Φ` (ln of its `Φ` is −∞ below `z ≈ −38.5`).
//! The binomial likelihoods (MSA, eq 3.39) are written with `ln Φ(±u)`,
//! not statrs' `Binomial::ln_pmf(Φ(u))`, which is −∞ once `Φ(u)` rounds to
//! 0 or 1 and loses digits to `ln(1 − p)` before that (3e-9 at `u = 6`).
//! All figures: `tests/test_distribution_accuracy_vs_statrs.rs` on
//! `tests/reference/distribution_accuracy_reference.json` (script alongside).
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
//!    short, its records are used and the status is `TooFewSelected`
//!    (a documented fallback; [`CloudToIdaStatus::advice`] names the
//!    settings that admit more records and [`eligible_with_max_scale`]
//!    counts what a larger `max_scale` would admit).
//! 3. Each selected record is rerun at `s₁ = 1/DCR_i` giving `DCR'`; the IDA
//!    segment between `(ln 1, ln DCR_i)` and `(ln s₁, ln DCR')` is
//!    intersected with `ln DCR = 0` (log-log interpolation) to give the next
//!    scale; the record is rerun there and the estimate refined, until a
//!    rerun has `|ln DCR| < tolerance` (0.01) or `max_refinements` (2)
//!    reruns after the first are spent. Refinement targets the *first*
//!    crossing of the IDA curve: the record's nodes (the scale-1 cloud point
//!    included) are sorted by scale, the bracket is the first consecutive
//!    pair with `ln DCR < 0` then `>= 0`, and the next scale is the log-log
//!    secant within it, `ln s = ln s_a − ln DCR_a·(ln s_b − ln s_a)/(ln DCR_b −
//!    ln DCR_a)`. (On a non-monotonic IDA curve the nearest-in-DCR pair can
//!    straddle a later crossing, or reproduce a scale already run.) Without a
//!    bracket the crossing is extrapolated through the two nodes closest to
//!    `ln DCR = 0` with distinct scales. A scale already run (1e-12
//!    relative, the cloud's `s = 1` included) is never rerun: a secant that
//!    lands on one is replaced by bisection of the bracket in `ln s`, and an
//!    extrapolation that lands on one stops the record as not converged.
//!    The estimate is `IM_i(DCR=1) = s·IM_i` at the converged rerun, else at
//!    the final interpolation (or extrapolation) — reported per record in
//!    [`RecordTrace`] (`converged`, `reruns`, final `|ln DCR|`), in
//!    `not_within_tolerance`, and counted by
//!    [`CloudToIdaResult::unconverged`].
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
//! ## Multiple-stripe analysis (Baker 2015, eq 11–12)
//!
//! With `z_j` exceedances in `n_j` analyses at stripe `x_j`, the
//! binomial likelihood is eq 3.39 with counts,
//!
//! ```text
//! ℓ(θ, β) = Σ_j [ z_j ln Φ(u_j) + (n_j − z_j) ln Φ(−u_j) ],   u_j = ln(x_j/θ)/β,
//! ```
//!
//! maximised by the same solver, start and degeneracy screening as the
//! binary fit (which is the case `n_j = 1`; both share one internal
//! binomial representation, so the binary fit is unchanged bit for bit).
//! Separation with counts: at most one stripe with `0 < z_j < n_j` between
//! all-zero and all-one stripes (`β → 0`). The status tolerance is per
//! trial. [`empirical_exceedance`] gives `p̂_j = z_j/n_j` and the binomial
//! standard error `√(p̂_j(1 − p̂_j)/n_j)` for plotting.
//!
//! ## Generalised linear models (as in GEM's oq-vmtk)
//!
//! `P(exceed | IM) = F(c₀ + c₁ ln IM)` with `F = Φ` (probit) or the
//! logistic (logit), by Newton's method on the binomial log-likelihood with
//! the analytic Hessian (IRLS with observed information; both likelihoods
//! are concave) on the centred predictor, with step halving. Median
//! `exp(−c₀/c₁)` (`P = ½`); dispersion `β = 1/c₁` for probit — the probit
//! GLM *is* the lognormal MLE, an independent second solver for
//! [`fit_msa`] — and, for logit, the moment-equivalent `β = π/(√3 c₁)`,
//! the standard deviation of `ln C` of the logistic capacity distribution.
//! A fitted `c₁ <= 0` or separation in either direction is a degenerate
//! status.
//!
//! ## IDA by hunt & fill (Vamvatsikos & Cornell 2002, 2004)
//!
//! One record's IDA curve is traced in its scale factor `s`, within a run
//! budget (default 12): *hunt* `s₀ = first_scale`,
//! `s_{k+1} = s_k + step + k·step_increment` (clipped to `cap_scale`) until
//! a run is at the limit (`DCR >= 1` or collapse); *bracket* the first
//! crossing by bisection in `ln s` until `(s_hi − s_lo)/s_lo <= tolerance`;
//! *fill* the largest gaps below the capacity with the remaining runs (a
//! fill run at the limit reveals an earlier crossing, which is bracketed in
//! turn). No scale is run twice. The capacity is the first crossing along
//! increasing `s` ([`first_crossing`]): log-log interpolation between the
//! last run below and the first at the limit (exact for `DCR ∝ s^k`), or
//! the lower scale when the upper run collapsed. A record that does not
//! reach the limit below the cap is right-censored: [`fit_lognormal_censored`]
//! maximises
//!
//! ```text
//! ℓ(θ, β) = Σ_{observed} [ln φ(u_i) − ln β − ln x_i] + Σ_{censored} ln Φ(−u_i),
//! ```
//!
//! whose maximum without censoring is the closed form (mean of `ln x`,
//! `β` with `N` in the denominator; the Cloud-to-IDA fit reports the
//! `N − 1` moment estimator).
//!
//! ## Modelling uncertainty and vulnerability
//!
//! `β_tot = √(β_rr² + β_u²)` (SRSS, FEMA P-695 eq 7-5). Rotating a
//! fragility about percentile `p` keeps its IM there:
//! `θ' = θ·exp(Φ⁻¹(p)(β − β_tot))` (Porter 2017; `p = ½` keeps `θ`).
//! Vulnerability of sequential damage states `k = 1..K` with loss ratios
//! `L_k`: `P_k = max_{j>=k} Φ(ln(im/θ_j)/β_j)` (the running maximum nests
//! crossing curves), `E[L | im] = Σ_k (P_k − P_{k+1}) L_k` (FEMA P-58;
//! oq-vmtk).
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
//! * Vamvatsikos, D. & Cornell, C. A. (2002). Incremental dynamic analysis.
//!   *Earthquake Engineering & Structural Dynamics* 31(3), 491–514.
//! * Vamvatsikos, D. & Cornell, C. A. (2004). Applied incremental dynamic
//!   analysis. *Earthquake Spectra* 20(2), 523–553.
//! * Porter, K. (2017). When many is not enough: fragility rotation to add
//!   modelling uncertainty (as cited in issue 11; the rotation formula is
//!   derived in [`rotate_about_percentile`]).
//! * FEMA P-695 (2009). *Quantification of Building Seismic Performance
//!   Factors*, eq 7-5. FEMA P-58 (2012/2018). *Seismic Performance
//!   Assessment of Buildings*, Vol. 1.
//! * GEM Foundation, *oq-vmtk* (OpenQuake vulnerability modellers toolkit):
//!   GLM fragility fitting and sequential damage-state vulnerability.
//! * McCullagh, P. & Nelder, J. A. (1989). *Generalized Linear Models*, 2nd
//!   ed., Chapman & Hall (binomial GLMs, IRLS).
//! * statrs 0.19 (Rust statistics crate): `Normal` density and quantile.
//! * The 2020 PhD thesis, §3.7.3 (eq 3.39) and §7.9.2–7.9.3 (eq 7.51–7.54).
#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod cloud_fit;
mod cloud_to_ida;
mod empirical;
mod error;
mod glm;
mod grouped;
mod ida;
mod likelihood;
mod lognormal;
mod maximise;
mod mle;
mod msa;
mod normal;
mod selection;
mod settings;
mod uncertainty;
mod vulnerability;

pub use cloud_fit::{CloudFit, CloudPoint};
pub use cloud_to_ida::{
    cloud_to_ida, cloud_to_ida_from_cloud, cloud_to_ida_with, trace_record, TracedRecord, CloudToIdaResult, CloudToIdaStatus, Exclusion,
    ExclusionReason, IdaPoint, RecordTrace, Rerun, RerunOutcome, RerunWithIm,
};
pub use empirical::{empirical_exceedance, EmpiricalPoint};
pub use error::FragilityError;
pub use glm::{fit_glm, GlmFit, GlmSettings, GlmStatus, Link};
pub use ida::{
    first_crossing, first_crossing_with, trace_ida, HuntFillSettings, IdaPhase, IdaRun, IdaStatus,
    IdaTrace,
};
pub use likelihood::{log_likelihood, log_likelihood_gradient, FragilityData};
pub use lognormal::fit_lognormal_censored;
pub use mle::{
    fit_lognormal, fit_lognormal_mle, DegenerateReason, FitStatus, FragilityFit, MleSettings,
};
pub use msa::{fit_msa, Stripe};
pub use normal::{
    inverse_mills_ratio, normal_cdf, normal_ln_cdf, normal_ln_pdf, normal_pdf, normal_quantile,
};
pub use selection::{eligible_with_max_scale, BoxHalfWidths};
pub use settings::CloudToIdaSettings;
pub use uncertainty::{rotate_about_percentile, total_beta};
pub use vulnerability::{mean_loss_ratio, DamageState};
