//! # rockfrag-cloud — cloud analysis, cloud fragilities and hazard convolution
//!
//! Pure computation of the probabilistic post-processing of the rockfrag
//! pipeline: given one (IM, EDP) pair per ground-motion record (a *cloud*,
//! thesis §3.7.2, §4.4.2, §7.9.2), fit the power-law demand model of the
//! 2020 thesis on rocking structures with inerters, read off the cloud
//! fragility of a limit state, and convolve fragilities with a seismic
//! hazard curve into mean annual frequencies (§7.9, eq 7.50). The crate
//! performs no I/O, spawns no threads and depends on no other rockfrag
//! crate. The overturning MLE of eq 3.39 and the cloud-to-IDA record
//! selection belong to the fragility stage, not here.
//!
//! ## Principal types and functions
//!
//! * [`CloudPoint`] (`im`, `edp`, optional [`ExclusionReason`]:
//!   overturned, not converged, non-positive).
//! * [`fit_power_law`] → [`DemandModel`] (`a`, `b`, `β`, `R²`, `N`, counts
//!   of excluded points by reason) with [`DemandModel::median`],
//!   [`DemandModel::im_at_edp`], [`DemandModel::prob_exceed`],
//!   [`DemandModel::cloud_fragility_median_beta`].
//! * [`CensoredPoint`], [`CensoredSettings`], [`fit_power_law_censored`] →
//!   [`CensoredDemandModel`] (with a [`CensoredStatus`]) — the
//!   collapse-aware cloud; [`censored_log_likelihood`] and its gradient.
//! * [`standard_normal_cdf`] — Φ (`rockfrag_fragility::normal_cdf`, kept
//!   hand-written there: statrs' Φ is only ~1e-10 accurate, ours ~1e-15).
//! * [`p_t_uni`], [`p_pgv_over_g_tan_alpha`] — dimensionless IMs (§3.7.1).
//! * [`HazardCurve`] (validated), [`mean_annual_frequency`],
//!   [`mean_annual_frequency_parts`] → [`HazardIntegral`],
//!   [`demand_hazard`].
//! * [`CloudError`] — the single error type.
//!
//! ## Governing equations
//!
//! **Demand model** (eq 3.37–3.38, 4.32–4.33, 7.51). The median demand is a
//! power law of the intensity measure, a straight line in log space:
//!
//! ```text
//! EDP̂ = a·IM^b,        ln EDP̂ = ln a + b·ln IM,
//! ```
//!
//! with `ln a` and `b` from ordinary least squares on the usable points
//! (`x = ln IM`, `y = ln EDP`): `b = S_xy/S_xx`, `ln a = ȳ − b·x̄`.
//!
//! **Dispersion** (eq 7.52; "standard error of regression"):
//!
//! ```text
//! β_EDP|IM = √( Σ_i (ln EDP_i − ln(a·IM_i^b))² / (N − 2) ),
//! ```
//!
//! and the coefficient of determination `R² = 1 − SS_res/SS_tot` in log
//! space (the `R²` of thesis Tables 7.12–7.13).
//!
//! **Exclusions.** The thesis fits the safe-rocking cases only (§3.7.2):
//! overturned and non-converged analyses are left out and counted, and so
//! are points whose IM or EDP is `<= 0` (no logarithm, e.g. a record that
//! never uplifts the block, `t_uni = 0`).
//!
//! **Censored cloud** (Tobin 1958; the oq-vmtk `do_cloud_analysis`
//! convention; Jalayer et al. 2017). Leaving overturned or collapsed runs
//! out biases the median demand low: they are the largest demands. Instead
//! a run with `EDP >= c` (`censoring_edp`), or marked collapsed /
//! overturned / not converged by the caller, is a *right-censored*
//! observation — its demand is only known to exceed `c` — and the model
//! `ln EDP = ln a + b ln IM + ε`, `ε ~ N(0, β²)`, is fitted by maximum
//! likelihood:
//!
//! ```text
//! ℓ(a, b, β) = Σ_obs ln[ φ((ln EDP_i − ln a − b ln IM_i)/β) / β ]
//!            + Σ_cen ln Φ( −(ln c − ln a − b ln IM_i)/β ),
//! ```
//!
//! optionally dropping observed runs with `EDP < lower_edp`. The solver is
//! Newton's method on Olsen's (1978) parametrisation `(ln a/β, b/β, 1/β)`,
//! in which `ℓ` is concave, started from least squares on the observed
//! points. With nothing censored, the MLE *is* least squares: `a`, `b` as
//! above and `β_MLE = β·√((N − 2)/N)` (divisor `N`); the model reports both
//! `β_MLE` and `β_MLE·√(N/(N − 2))`, and its fragility uses `β_MLE`.
//!
//! **Cloud fragility** (Cornell et al. 2002; Jalayer & Cornell 2009). With
//! `ln EDP | IM ~ N(ln(a·IM^b), β²)`, the probability of exceeding a
//! capacity `C` — for a demand-to-capacity ratio (eq 7.54) `C = 1`:
//!
//! ```text
//! P(EDP > C | IM) = Φ( (ln(a·IM^b) − ln C) / β )      [ = Φ(ln(a_DCR·IM^b)/β) ],
//! ```
//!
//! which for `b > 0` is a lognormal CDF in IM with median
//! `IM^{DCR=1} = (C/a)^{1/b}` and dispersion `β/b` — the centre and half-
//! widths of the cloud-to-IDA selection box of §7.9.3 (Miano et al. 2018).
//!
//! **Hazard convolution** (eq 7.50):
//!
//! ```text
//! λ_LS = ∫ P(LS | IM = im) |dλ_IM(im)|,
//! ```
//!
//! on a hazard curve interpolated piecewise log-log linearly,
//! `λ(im) = λ_i·(im/im_i)^{s_i}` on `[im_i, im_{i+1}]`, integrated per
//! segment by composite Simpson in `u = ln im` (panels `<= 10⁻³/max(1, |s_i|)`
//! by default, `s_i` the segment's log-log slope),
//! with the exceedances beyond the last level counted at the fragility of
//! that level (see [`mean_annual_frequency_parts`]). For a power-law hazard
//! `λ(im) = k₀·im^{−k}` (exactly log-log linear) and a lognormal fragility
//! (median `θ`, dispersion `β`) the integral has the closed form
//! `λ_LS = k₀·θ^{−k}·exp(k²β²/2)` (Cornell et al. 2002), which the tests
//! reproduce; [`demand_hazard`] gives `λ(EDP > edp)` for the cloud model,
//! in closed form `k₀·((edp/a)^{1/b})^{−k}·exp(k²β²/(2b²))`.
//!
//! **Dimensionless IMs** (§3.7.1): `p·t_uni` (uniform duration above
//! `g·tanα`, Fig 3.18) for rocking demands and `p·PGV/(g·tanα)` for
//! overturning, `g` = [`STANDARD_GRAVITY`].
//!
//! **Φ** ([`standard_normal_cdf`]) is the project's one implementation,
//! `rockfrag_fragility::normal_cdf` (an all-positive erf series for
//! `|z| <= 1.5`, the Mills-ratio continued fraction beyond); this crate's
//! tests check it against 40-digit values to 1e-12 absolute and relative.
//!
//! ## References
//!
//! * Cornell, C. A., Jalayer, F., Hamburger, R. O. & Foutch, D. A. (2002).
//!   Probabilistic basis for 2000 SAC Federal Emergency Management Agency
//!   steel moment frame guidelines. *J. Struct. Eng.* 128(4), 526–533.
//! * Jalayer, F. & Cornell, C. A. (2009). Alternative non-linear demand
//!   estimation methods for probability-based seismic assessments.
//!   *Earthquake Eng. Struct. Dyn.* 38(8), 951–972.
//! * Miano, A., Jalayer, F., Ebrahimian, H. & Prota, A. (2018). Cloud to
//!   IDA: Efficient fragility assessment with limited scaling. *Earthquake
//!   Eng. Struct. Dyn.* 47(5), 1124–1147.
//! * Tobin, J. (1958). Estimation of relationships for limited dependent
//!   variables. *Econometrica* 26(1), 24–36.
//! * Olsen, R. J. (1978). Note on the uniqueness of the maximum likelihood
//!   estimator for the Tobit model. *Econometrica* 46(5), 1211–1215.
//! * Jalayer, F., Ebrahimian, H., Miano, A., Manfredi, G. & Sezen, H.
//!   (2017). Analytical fragility assessment using unscaled ground motion
//!   records. *Earthquake Eng. Struct. Dyn.* 46(15), 2639–2663.
//! * GEM oq-vmtk, `do_cloud_analysis` (censored cloud with lower and
//!   censoring limits on the EDP).
//! * Marsaglia, G. (2004). Evaluating the normal distribution. *J. Stat.
//!   Softw.* 11(4), 1–11.
//! * Dimitrakopoulos, E. G. & Paraskeva, T. S. (2015). Dimensionless
//!   fragility curves for rocking response to near-fault excitations.
//!   *Earthquake Eng. Struct. Dyn.* 44(12), 2015–2033 (dimensionless IMs).
//! * The 2020 PhD thesis on rocking structures with inerters: §3.7
//!   (eq 3.37–3.39), §4.4.2 (eq 4.32–4.33), §7.9 (eq 7.50–7.54).

#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod censored;
mod censored_likelihood;
mod demand;
mod dimensionless;
mod error;
mod hazard;
mod normal;
mod point;

pub use censored::{
    fit_power_law_censored, CensoredDegeneracy, CensoredDemandModel, CensoredPoint,
    CensoredSettings, CensoredStatus,
};
pub use censored_likelihood::{censored_log_likelihood, censored_log_likelihood_gradient};
pub use demand::{fit_power_law, DemandModel, MIN_POINTS};
pub use dimensionless::{p_pgv_over_g_tan_alpha, p_t_uni, STANDARD_GRAVITY};
pub use error::CloudError;
pub use hazard::{
    demand_hazard, mean_annual_frequency, mean_annual_frequency_parts, HazardCurve,
    HazardIntegral, DEFAULT_MAX_LN_IM_STEP, MIN_LN_IM_STEP,
};
pub use normal::standard_normal_cdf;
pub use point::{CloudPoint, ExclusionReason};
