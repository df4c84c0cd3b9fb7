//! Maximum-likelihood fit of a lognormal fragility function (eq 3.39):
//! degeneracy screening, BFGS on `(ln θ, ln β)` with the analytic gradient
//! (argmin), Nelder–Mead fallback, and the fit's status.

use argmin::core::{CostFunction, Executor, Gradient, State, TerminationReason, TerminationStatus};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::neldermead::NelderMead;
use argmin::solver::quasinewton::BFGS;
use serde::{Deserialize, Serialize};

use crate::error::FragilityError;
use crate::likelihood::{log_likelihood, log_likelihood_gradient, FragilityData};

/// Validated settings of [`fit_lognormal_mle`].
///
/// Invariant (enforced by [`MleSettings::new`] and by deserialisation):
/// `max_iterations >= 1`; `gradient_tolerance` finite and `> 0`;
/// `max_beta` finite and `> 0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawMleSettings")]
pub struct MleSettings {
    max_iterations: u64,
    gradient_tolerance: f64,
    max_beta: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMleSettings {
    max_iterations: u64,
    gradient_tolerance: f64,
    max_beta: f64,
}

impl TryFrom<RawMleSettings> for MleSettings {
    type Error = FragilityError;
    fn try_from(r: RawMleSettings) -> Result<Self, FragilityError> {
        Self::new(r.max_iterations, r.gradient_tolerance, r.max_beta)
    }
}

impl Default for MleSettings {
    /// 200 BFGS iterations, gradient tolerance `1e-6` per observation
    /// (parameter error `≲ 1e-5`, far below any sampling error; BFGS on a
    /// cost evaluated to `1e-16` cannot reliably go below `~1e-8`),
    /// `max_beta = 100`.
    fn default() -> Self {
        Self {
            max_iterations: 200,
            gradient_tolerance: 1e-6,
            max_beta: 100.0,
        }
    }
}

impl MleSettings {
    /// Validates the settings.
    ///
    /// * `max_iterations` — iteration cap of the quasi-Newton solver (and,
    ///   separately, of the Nelder–Mead fallback);
    /// * `gradient_tolerance` — convergence when `‖∇ℓ‖₂ / N <= tol` at the
    ///   returned point (`N` observations; per-observation so that the
    ///   tolerance does not depend on the sample size);
    /// * `max_beta` — a fitted dispersion above this is reported as
    ///   [`DegenerateReason::UnboundedDispersion`] (no increasing trend).
    ///
    /// # Errors
    /// [`FragilityError::InvalidSetting`] naming the first invalid setting.
    pub fn new(
        max_iterations: u64,
        gradient_tolerance: f64,
        max_beta: f64,
    ) -> Result<Self, FragilityError> {
        if max_iterations == 0 {
            return Err(FragilityError::InvalidSetting {
                name: "max_iterations",
                requirement: "must be >= 1",
                value: 0.0,
            });
        }
        if !(gradient_tolerance.is_finite() && gradient_tolerance > 0.0) {
            return Err(FragilityError::InvalidSetting {
                name: "gradient_tolerance",
                requirement: "must be finite and > 0",
                value: gradient_tolerance,
            });
        }
        if !(max_beta.is_finite() && max_beta > 0.0) {
            return Err(FragilityError::InvalidSetting {
                name: "max_beta",
                requirement: "must be finite and > 0",
                value: max_beta,
            });
        }
        Ok(Self {
            max_iterations,
            gradient_tolerance,
            max_beta,
        })
    }

    /// Iteration cap.
    #[must_use]
    pub fn max_iterations(&self) -> u64 {
        self.max_iterations
    }

    /// Per-observation gradient-norm tolerance.
    #[must_use]
    pub fn gradient_tolerance(&self) -> f64 {
        self.gradient_tolerance
    }

    /// Largest dispersion accepted as a fit.
    #[must_use]
    pub fn max_beta(&self) -> f64 {
        self.max_beta
    }
}

/// Why the maximum-likelihood estimate does not exist (the likelihood's
/// supremum is approached only at the boundary of the parameter space).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum DegenerateReason {
    /// Every outcome is 0: `θ → ∞`.
    AllOutcomesZero,
    /// Every outcome is 1: `θ → 0`.
    AllOutcomesOne,
    /// Every exceedance lies at an IM `>=` every non-exceedance (complete or
    /// quasi-complete separation): `β → 0`.
    PerfectlySeparated {
        /// Largest IM with outcome 0.
        max_im_without: f64,
        /// Smallest IM with outcome 1.
        min_im_with: f64,
    },
    /// The likelihood increases without bound in `β` (exceedances are not
    /// more frequent at larger IMs); the solver stopped at this dispersion.
    UnboundedDispersion {
        /// Dispersion at which the solver stopped (> `max_beta`).
        beta: f64,
    },
}

/// Outcome of a fragility fit (never an error: a property of the data or of
/// the solver run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum FitStatus {
    /// `‖∇ℓ‖/N <= gradient_tolerance` at the returned parameters.
    Converged,
    /// The iteration cap was reached first; the parameters are the best
    /// point found.
    MaxIterations,
    /// The solver stopped (line search / simplex collapse) before the
    /// gradient tolerance was met; the parameters are the best point found.
    Stalled {
        /// `‖∇ℓ‖₂ / N` at the returned parameters.
        gradient_norm: f64,
    },
    /// No maximum-likelihood estimate exists; no parameters are returned.
    Degenerate {
        /// Why.
        reason: DegenerateReason,
    },
}

/// A fitted lognormal fragility `P(exceed | IM) = Φ(ln(IM/θ)/β)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FragilityFit {
    /// Median `θ̂` (IM units); `None` when [`FitStatus::Degenerate`].
    pub median: Option<f64>,
    /// Logarithmic standard deviation `β̂`; `None` when degenerate.
    pub beta: Option<f64>,
    /// `ℓ(θ̂, β̂)`; `None` when degenerate.
    pub log_likelihood: Option<f64>,
    /// How the fit ended.
    pub status: FitStatus,
    /// Solver iterations used (BFGS plus any Nelder–Mead fallback); 0 when
    /// degeneracy was detected before solving.
    pub iterations: u64,
}

impl FragilityFit {
    fn degenerate(reason: DegenerateReason, iterations: u64) -> Self {
        Self {
            median: None,
            beta: None,
            log_likelihood: None,
            status: FitStatus::Degenerate { reason },
            iterations,
        }
    }

    /// Exceedance probability `Φ(ln(im/θ̂)/β̂)` at `im`, or `None` when the
    /// fit is degenerate.
    #[must_use]
    pub fn probability(&self, im: f64) -> Option<f64> {
        match (self.median, self.beta) {
            (Some(m), Some(b)) => Some(crate::normal::normal_cdf((im / m).ln() / b)),
            _ => None,
        }
    }
}

/// Validates `im`/`outcomes` and fits ([`FragilityData::new`] then
/// [`fit_lognormal_mle`]).
///
/// # Errors
/// The validation errors of [`FragilityData::new`].
pub fn fit_lognormal(
    im: &[f64],
    outcomes: &[u8],
    settings: &MleSettings,
) -> Result<FragilityFit, FragilityError> {
    Ok(fit_lognormal_mle(
        &FragilityData::new(im, outcomes)?,
        settings,
    ))
}

/// Screens the data for degeneracy (one class, separation), then maximises
/// eq 3.39 over `(ln θ, ln β)` by BFGS with a Moré–Thuente line search on
/// `−ℓ/N` and the analytic gradient; if BFGS fails or stalls, Nelder–Mead is
/// run from the best point so far and the better point is kept. Never
/// panics; see [`FitStatus`].
#[must_use]
pub fn fit_lognormal_mle(data: &FragilityData, settings: &MleSettings) -> FragilityFit {
    let n_one = data.count_exceeded();
    if n_one == 0 {
        return FragilityFit::degenerate(DegenerateReason::AllOutcomesZero, 0);
    }
    if n_one == data.len() {
        return FragilityFit::degenerate(DegenerateReason::AllOutcomesOne, 0);
    }
    let mut max_without = f64::NEG_INFINITY;
    let mut min_with = f64::INFINITY;
    let (mut sum1, mut sum0) = (0.0, 0.0);
    for (&x, &e) in data.ln_im().iter().zip(data.exceeded()) {
        if e {
            min_with = min_with.min(x);
            sum1 += x;
        } else {
            max_without = max_without.max(x);
            sum0 += x;
        }
    }
    if max_without <= min_with {
        return FragilityFit::degenerate(
            DegenerateReason::PerfectlySeparated {
                max_im_without: max_without.exp(),
                min_im_with: min_with.exp(),
            },
            0,
        );
    }

    // Start: midpoint of the class means of ln IM; β from the spread of ln IM.
    let n = data.len() as f64;
    let mean1 = sum1 / n_one as f64;
    let mean0 = sum0 / (data.len() - n_one) as f64;
    let mean = (sum0 + sum1) / n;
    let var = data.ln_im().iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    let start = vec![0.5 * (mean0 + mean1), var.sqrt().max(1e-3).ln()];

    let problem = NegLogLikelihood { data };
    let grad_norm = |p: &[f64]| -> f64 {
        let g = log_likelihood_gradient(data, p[0], p[1]);
        g[0].hypot(g[1]) / n
    };

    let mut iterations = 0;
    let mut best = start.clone();
    let mut hit_max_iter = false;
    if let Some((p, iters, reason)) = run_bfgs(&problem, start.clone(), settings) {
        iterations += iters;
        best = p;
        hit_max_iter = reason == Some(TerminationReason::MaxItersReached);
    }
    let better = |a: &[f64], b: &[f64]| -> bool {
        let la = log_likelihood(data, a[0], a[1]);
        let lb = log_likelihood(data, b[0], b[1]);
        la.is_finite() && (!lb.is_finite() || la > lb)
    };
    let gn = grad_norm(&best);
    let unconverged = gn.is_nan() || gn > settings.gradient_tolerance;
    if unconverged && !hit_max_iter {
        if let Some((p, iters, reason)) = run_nelder_mead(&problem, &best, settings) {
            iterations += iters;
            if better(&p, &best) {
                best = p;
            }
            hit_max_iter = reason == Some(TerminationReason::MaxItersReached);
        }
    }

    let beta = best[1].exp();
    if beta > settings.max_beta {
        return FragilityFit::degenerate(
            DegenerateReason::UnboundedDispersion { beta },
            iterations,
        );
    }
    let gn = grad_norm(&best);
    let status = if gn <= settings.gradient_tolerance {
        FitStatus::Converged
    } else if hit_max_iter {
        FitStatus::MaxIterations
    } else {
        FitStatus::Stalled { gradient_norm: gn }
    };
    FragilityFit {
        median: Some(best[0].exp()),
        beta: Some(beta),
        log_likelihood: Some(log_likelihood(data, best[0], best[1])),
        status,
        iterations,
    }
}

/// `−ℓ/N` in the parameters `p = [ln θ, ln β]`, for argmin.
struct NegLogLikelihood<'a> {
    data: &'a FragilityData,
}

impl CostFunction for NegLogLikelihood<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let (a, b) = params(p);
        let c = -log_likelihood(self.data, a, b) / self.data.len() as f64;
        // A non-finite cost (overflowing ln β) is mapped to +∞ so that line
        // searches and simplices treat it as "worse".
        Ok(if c.is_nan() { f64::INFINITY } else { c })
    }
}

impl Gradient for NegLogLikelihood<'_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, p: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        let (a, b) = params(p);
        let n = self.data.len() as f64;
        let g = log_likelihood_gradient(self.data, a, b);
        Ok(vec![-g[0] / n, -g[1] / n])
    }
}

fn params(p: &[f64]) -> (f64, f64) {
    (
        p.first().copied().unwrap_or(f64::NAN),
        p.get(1).copied().unwrap_or(f64::NAN),
    )
}

type Run = (Vec<f64>, u64, Option<TerminationReason>);

fn termination(status: &TerminationStatus) -> Option<TerminationReason> {
    match status {
        TerminationStatus::Terminated(r) => Some(r.clone()),
        TerminationStatus::NotTerminated => None,
    }
}

/// The best parameters, iteration count and termination reason of a finished solver state.
fn summary<S: State<Param = Vec<f64>>>(state: &S) -> Option<Run> {
    let best = state.get_best_param()?.clone();
    Some((best, state.get_iter(), termination(state.get_termination_status())))
}

fn run_bfgs(
    problem: &NegLogLikelihood<'_>,
    start: Vec<f64>,
    settings: &MleSettings,
) -> Option<Run> {
    let linesearch = MoreThuenteLineSearch::new();
    let solver = BFGS::new(linesearch)
        .with_tolerance_grad(settings.gradient_tolerance)
        .ok()?
        .with_tolerance_cost(0.0)
        .ok()?;
    let init_hessian = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
    let result = Executor::new(NegLogLikelihood { data: problem.data }, solver)
        .configure(|state| {
            state
                .param(start)
                .inv_hessian(init_hessian)
                .max_iters(settings.max_iterations)
        })
        .run()
        .ok()?;
    summary(result.state())
}

fn run_nelder_mead(
    problem: &NegLogLikelihood<'_>,
    start: &[f64],
    settings: &MleSettings,
) -> Option<Run> {
    let (a, b) = params(start);
    let simplex = vec![vec![a, b], vec![a + 0.1, b], vec![a, b + 0.1]];
    let solver = NelderMead::new(simplex).with_sd_tolerance(1e-15).ok()?;
    let result = Executor::new(NegLogLikelihood { data: problem.data }, solver)
        .configure(|state| state.max_iters(settings.max_iterations.saturating_mul(10)))
        .run()
        .ok()?;
    summary(result.state())
}
