//! Nonlinear transient analysis: Newmark average acceleration (γ = ½, β = ¼; Newmark 1959) with
//! Newton iterations, line search and sub-stepping fallbacks ([`integrate`] on any
//! [`Structure`]), and [`run_transient`] which drives a [`FibreWall`] through a ground motion and
//! collects the engineering demand parameters in a [`FibreResponse`].
//!
//! Per step `t_n → t_{n+1}` (relative coordinates, `P = P_static − M_g ι ü_g(t_{n+1})`):
//! `a = 4/Δt²(u − u_n) − 4/Δt·v_n − a_n`, `v = 2/Δt(u − u_n) − v_n`,
//! `R(u) = P − M a − C v − F_int(u)`, `K_eff = K_t + 2/Δt·C + 4/Δt²·M`.
//! Predictor: Newmark's displacement update with `a_{n+1}` extrapolated linearly from the last
//! two accepted steps on DOFs with mass, linear extrapolation of the last two displacements on
//! massless DOFs. The factorised `K_eff` is reused across iterations and steps (a modified
//! Newton) while convergence stays fast (residual ratio below 1/8) and every material branch
//! (yield, slack tendon, fuse) is the one it was factorised with — a change of the rocking
//! section's fibres (contact, gap, crushing) is applied to the cached factors as an exact
//! rank-2 update instead (Woodbury, see `SectionUpdate`; counted in
//! [`SolverStatistics::section_updates`]); one cached
//! factorisation per clutch state (and per step level with [`AdaptiveStepping`]), all dropped
//! at a damping switch, refactorised after a step-size change; otherwise it is reassembled at the
//! current state. Converged at an iterate when `‖R‖∞ ≤ force_tolerance` and either the last
//! correction or the correction it produces has `‖Δu‖∞ ≤ displacement_tolerance` (the latter
//! saves the confirming evaluation); the correction is bounded without solving for it when
//! `‖K_eff⁻¹‖∞·‖R‖∞ ≤ displacement_tolerance`, with the factorisation's upper bound on
//! `‖K_eff⁻¹‖∞` ([`DenseLu::inverse_norm_bound`]; counted in
//! [`SolverStatistics::bounded_convergences`]), which saves the solve and accepts the same state.
//! Fallbacks:
//! backtracking line search on `‖R‖∞` (if enabled), then halving the step (up to
//! `max_halvings` times); a step that still fails ends the run with
//! [`TransientStatus::Failed`] and everything computed so far. Steps are fixed (`dt`, the
//! default) or adaptive ([`TransientSettings::with_adaptive`], see [`AdaptiveStepping`]).
//!
//! After every converged (sub-)step: materials are committed; the clutch rule (eq 6.8) is applied
//! on floor-1 relative kinematics; a fused terminal that was disengaged during the step (held,
//! massless, no fuse force) — whether the clutch stays open or re-engages now — or that is
//! released now is reset to zero fuse force moving with floor 1: `x_t = u_1 − δ_p`,
//! `ẋ_t = u̇_1`, and `ẍ_t = ü_1` (spec item 7, [`TerminalReset::FloorAcceleration`], the
//! default) or `ẍ_t = F_fuse/m_r = 0` ([`TerminalReset::Equilibrium`], an option); Rayleigh
//! damping is on iff no base edge is open (spec item 6); `C` is that of the converged state
//! (`α·M + β·K_beams` with the beams' tangents there, plus the soil dashpots): the residual's
//! damping force `C·v` is summed element by element from a copy of the converged beams, and `C`
//! itself is assembled only when `K_eff` is next factorised. Floor accelerations are reported in g of
//! [`rockfrag_records::STANDARD_GRAVITY`] (9.80665 m/s², as the records are converted).

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::adaptive_stepping::AdaptiveStepping;
use crate::dense_lu::DenseLu;
use crate::error::FibreError;
use crate::model::FibreWall;
use crate::structure::{DofIndex, Structure};
use crate::timoshenko_beam::TimoshenkoBeam;

/// Transient solver settings (validated on construction and deserialisation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TransientSettingsRaw")]
pub struct TransientSettings {
    dt: f64,
    force_tolerance: f64,
    displacement_tolerance: f64,
    max_iterations: usize,
    max_halvings: usize,
    line_search: bool,
    record_history: bool,
    terminal_reset: TerminalReset,
    #[serde(skip_serializing_if = "Option::is_none")]
    adaptive: Option<AdaptiveStepping>,
    /// Plain full Newton (tangent reassembled and refactorised at every iteration) instead of
    /// the default modified Newton; serialised only when set, so default settings serialise as
    /// before.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    full_newton: bool,
}

/// The acceleration a fused inerter terminal is given when it is reset after a step taken
/// disengaged (spec item 7). Position and velocity are always floor 1's (fuse unstressed:
/// `x_t = u_1 − δ_p`, `ẋ_t = u̇_1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum TerminalReset {
    /// `ẍ_t = ü_1`: the terminal's whole kinematic state is floor 1's — spec item 7 ("at
    /// re-engagement its velocity/acceleration state is reset to floor 1's") and the thesis'
    /// OpenSees model (Listing 6.1: the inerter DOF is tied to the floor by a rigid link and
    /// only its mass is switched, so it re-engages with the floor's acceleration). The default.
    #[default]
    FloorAcceleration,
    /// `ẍ_t = F_fuse/m_r = 0`: the terminal's own equation of motion at zero fuse force, so an
    /// engaged step starts from equilibrium (no `m_r·ü_1·Δt/2` impulse at each engagement).
    /// An option; it converges to the same solution as `dt → 0`.
    Equilibrium,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TransientSettingsRaw {
    dt: f64,
    force_tolerance: f64,
    displacement_tolerance: f64,
    max_iterations: usize,
    max_halvings: usize,
    line_search: bool,
    record_history: bool,
    #[serde(default)]
    terminal_reset: TerminalReset,
    #[serde(default)]
    adaptive: Option<AdaptiveStepping>,
    #[serde(default)]
    full_newton: bool,
}

impl TryFrom<TransientSettingsRaw> for TransientSettings {
    type Error = FibreError;
    fn try_from(r: TransientSettingsRaw) -> Result<Self, FibreError> {
        Ok(TransientSettings::new(r.dt, r.force_tolerance, r.displacement_tolerance, r.max_iterations, r.max_halvings, r.line_search, r.record_history)?.with_terminal_reset(r.terminal_reset).with_adaptive(r.adaptive).with_full_newton(r.full_newton))
    }
}

impl Default for TransientSettings {
    /// `dt = 1e-3 s`, `force_tolerance = 1e-2 kN` (10⁻⁶ of the walls' weights; the
    /// displacement test is the binding one — with 1e-4 kN, as before issue 14, most steps
    /// needed a third residual evaluation after the correction had already fallen below 1e-8 m,
    /// for the same peaks to 3–4 digits), `displacement_tolerance = 1e-8 m`,
    /// `max_iterations = 25`, `max_halvings = 8`, line search on, no history,
    /// [`TerminalReset::FloorAcceleration`] (spec item 7), fixed steps, and the modified Newton
    /// of [`integrate`] (the factorised effective stiffness reused while convergence is fast and
    /// no material branch changes, fibre contact changes applied as rank-2 updates: about one
    /// factorisation per 110–160 steps on the thesis walls instead of one per iteration, for peaks equal to plain full Newton's —
    /// [`Self::with_full_newton`] — to ~1e-6 relative on drifts, see
    /// `tests/test_transient_modified_newton_matches_full_newton.rs`).
    fn default() -> Self {
        Self { dt: 1e-3, force_tolerance: 1e-2, displacement_tolerance: 1e-8, max_iterations: 25, max_halvings: 8, line_search: true, record_history: false, terminal_reset: TerminalReset::FloorAcceleration, adaptive: None, full_newton: false }
    }
}

fn bad(name: &str, value: f64, requirement: &'static str) -> FibreError {
    FibreError::InvalidArgument { name: name.to_string(), value, requirement }
}

impl TransientSettings {
    /// Validated settings: `dt`, tolerances finite and > 0; `max_iterations` in 1..=1000;
    /// `max_halvings` ≤ 30.
    pub fn new(dt: f64, force_tolerance: f64, displacement_tolerance: f64, max_iterations: usize, max_halvings: usize, line_search: bool, record_history: bool) -> Result<Self, FibreError> {
        for (name, v) in [("dt", dt), ("force_tolerance", force_tolerance), ("displacement_tolerance", displacement_tolerance)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(name, v, "finite and > 0"));
            }
        }
        if !(1..=1000).contains(&max_iterations) {
            return Err(bad("max_iterations", max_iterations as f64, "in 1..=1000"));
        }
        if max_halvings > 30 {
            return Err(bad("max_halvings", max_halvings as f64, "<= 30"));
        }
        Ok(Self { dt, force_tolerance, displacement_tolerance, max_iterations, max_halvings, line_search, record_history, terminal_reset: TerminalReset::default(), adaptive: None, full_newton: false })
    }
    /// Time step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Force tolerance (kN, ∞-norm).
    pub fn force_tolerance(&self) -> f64 {
        self.force_tolerance
    }
    /// Displacement-increment tolerance (m or rad, ∞-norm).
    pub fn displacement_tolerance(&self) -> f64 {
        self.displacement_tolerance
    }
    /// Newton iterations per attempt.
    pub fn max_iterations(&self) -> usize {
        self.max_iterations
    }
    /// Maximum step halvings.
    pub fn max_halvings(&self) -> usize {
        self.max_halvings
    }
    /// Line search enabled.
    pub fn line_search(&self) -> bool {
        self.line_search
    }
    /// Whether [`FibreResponse::history`] is recorded.
    pub fn record_history(&self) -> bool {
        self.record_history
    }
    /// Same settings with history recording switched.
    pub fn with_history(mut self, record: bool) -> Self {
        self.record_history = record;
        self
    }
    /// The acceleration given to a reset fused inerter terminal.
    pub fn terminal_reset(&self) -> TerminalReset {
        self.terminal_reset
    }
    /// Same settings with another terminal reset rule.
    pub fn with_terminal_reset(mut self, rule: TerminalReset) -> Self {
        self.terminal_reset = rule;
        self
    }
    /// Adaptive time stepping, if selected (`None`: fixed steps of [`Self::dt`], the default).
    pub fn adaptive(&self) -> Option<&AdaptiveStepping> {
        self.adaptive.as_ref()
    }
    /// Same settings with adaptive time stepping (`Some`) or fixed steps of [`Self::dt`] (`None`).
    pub fn with_adaptive(mut self, adaptive: Option<AdaptiveStepping>) -> Self {
        self.adaptive = adaptive;
        self
    }
    /// Whether every Newton iteration reassembles and refactorises the tangent (plain full
    /// Newton). `false` (the default): the modified Newton of [`integrate`], which reuses the
    /// factorised tangent while convergence is fast and no material branch has changed.
    pub fn full_newton(&self) -> bool {
        self.full_newton
    }
    /// Same settings with plain full Newton (`true`) or the default modified Newton (`false`).
    pub fn with_full_newton(mut self, full: bool) -> Self {
        self.full_newton = full;
        self
    }
}

/// Outcome of a transient run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TransientStatus {
    /// The whole record was integrated.
    Completed,
    /// A step failed after all fallbacks.
    Failed {
        /// 1-based index of the step that failed.
        step: usize,
        /// Time at the start of that step (s).
        time: f64,
        /// Why.
        reason: String,
    },
}

/// Solver statistics: the counters of a run's work (steps, Newton iterations, factorisations,
/// rejections) and its extreme step sizes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SolverStatistics {
    /// Full steps completed.
    pub steps: usize,
    /// Newton iterations (all attempts).
    pub newton_iterations: usize,
    /// Sub-steps taken after halving.
    pub substeps: usize,
    /// Line-search backtracks.
    pub line_searches: usize,
    /// Tangent factorisations.
    pub factorizations: usize,
    /// Deepest halving level used.
    pub max_halving_depth: usize,
    /// Clutch state changes.
    pub clutch_switches: usize,
    /// Rayleigh on/off switches.
    pub damping_switches: usize,
    /// Adaptive stepping: steps rejected by the local error estimate.
    #[serde(default)]
    pub error_rejections: usize,
    /// Adaptive stepping: steps rejected to bisect a clutch or contact event.
    #[serde(default)]
    pub event_rejections: usize,
    /// Newton iterations accepted without a final solve, because the bound on the correction
    /// they would produce was below the displacement tolerance (see [`integrate`]).
    #[serde(default)]
    pub bounded_convergences: usize,
    /// Newton solves with the rocking section's current tangent applied to the cached
    /// factorisation as a rank-2 update instead of a refactorisation (see [`integrate`]).
    #[serde(default)]
    pub section_updates: usize,
    /// Smallest step taken (s).
    #[serde(default)]
    pub min_step: f64,
    /// Largest step taken (s).
    #[serde(default)]
    pub max_step: f64,
}

/// State after a converged full step, handed to an observer.
#[derive(Debug)]
pub struct StepView<'a> {
    /// Time (s).
    pub time: f64,
    /// Ground acceleration (m/s², scaled).
    pub ground_acceleration: f64,
    /// Relative displacements.
    pub u: &'a [f64],
    /// Relative velocities.
    pub v: &'a [f64],
    /// Relative accelerations.
    pub a: &'a [f64],
    /// Total mass per DOF used in this step (structure + engaged inerters).
    pub mass: &'a [f64],
    /// Whether Rayleigh damping is active for the next step.
    pub rayleigh_active: bool,
}

impl SolverStatistics {
    fn record_step(&mut self, h: f64) {
        self.min_step = if self.steps <= 1 { h } else { self.min_step.min(h) };
        self.max_step = self.max_step.max(h);
    }
}

struct Workspace {
    n: usize,
    /// Displacements and accelerations one accepted step back, and that step (0 before the
    /// first), for the predictor.
    u_prev: Vec<f64>,
    a_prev: Vec<f64>,
    h_prev: f64,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    ut: Vec<f64>,
    vt: Vec<f64>,
    at: Vec<f64>,
    f: Vec<f64>,
    r: Vec<f64>,
    du: Vec<f64>,
    mass: Vec<f64>,
    kt: DMatrix<f64>,
    keff: DMatrix<f64>,
    /// Structural pattern of `c`, row by row with columns ascending (CSR).
    c_start: Vec<usize>,
    c_col: Vec<usize>,
    /// Values of `C` on that pattern, and where each soil, beam-column and diagonal entry goes.
    c_val: Vec<f64>,
    soil_pos: Vec<[usize; 9]>,
    beam_pos: Vec<[usize; 36]>,
    diag_pos: Vec<usize>,
    /// Nonzero entries of the soil-only `c` (CSR, columns ascending): the damping product `C·v`
    /// while Rayleigh damping is off.
    cz_start: Vec<usize>,
    cz_col: Vec<usize>,
    cz_val: Vec<f64>,
    /// The soil dashpots' (constant) entries on the pattern of `c`.
    c_soil: Vec<f64>,
    /// Whether `c` currently holds the Rayleigh-free (soil-only, constant) damping matrix.
    c_without_rayleigh: bool,
    /// The beam-columns at the last converged state (Rayleigh's β·K_beams is their tangent),
    /// and whether `c_val` is older than that state (rebuilt only when `K_eff` is factorised).
    beam_snapshot: Vec<TimoshenkoBeam>,
    damping_stale: bool,
    /// Scratch: the damping force `C·v` of the trial velocities.
    cv: Vec<f64>,
    /// Cached factorisations, one per step level and clutch state (index `2·level + slot`,
    /// slot 1 = all inerters engaged); fixed steps use level 0 only.
    lu: Vec<DenseLu>,
    factor_valid: Vec<bool>,
    factor_dt: Vec<f64>,
    /// Per cache: the region signature of every element but the rocking section, and of the
    /// section, when it was factorised.
    factor_sig: Vec<u64>,
    factor_section_sig: Vec<u64>,
    /// The rocking section's rank-2 tangent update (see [`SectionUpdate`]), if the structure has
    /// exactly one fibre section.
    section: Option<SectionUpdate>,
    slot: usize,
    level: usize,
    /// DOFs of the adaptive local error estimate: horizontal with mass (the EDPs' DOFs).
    horizontal: Vec<bool>,
    rayleigh_active: bool,
    constrained: Vec<usize>,
    /// The elements' DOF numbers padded for [`Structure::evaluate_padded`] (`ut` and `f` have
    /// `n + 1` entries; `ut[n]` stays 0).
    index: DofIndex,
}

/// The rocking section's tangent as a rank-2 update of a factorised `K_eff` (Woodbury).
///
/// The fibre section's tangent is `Σ k_i b_i b_iᵀ` with `b_i = d₁ + y_i d₂` on
/// `(v_f, θ_f, v_b, θ_b)`, `d₁ = (−1, 0, 1, 0)`, `d₂ = (0, −1, 0, 1)`: always `V S Vᵀ` with
/// the fixed `V = [d₁ d₂]` (scattered to the global DOFs) and `S = [[Σk, Σky], [Σky, Σky²]]`.
/// A fibre changing branch (contact, gap, crushing) changes only `S`, so
/// `K_new = K_f + V ΔS Vᵀ` (every other element's tangent as factorised) and
/// `K_new⁻¹ r = y − W ΔS (I + G ΔS)⁻¹ Vᵀ y` with `y = K_f⁻¹ r`, `W = K_f⁻¹ V`, `G = Vᵀ W`
/// (Sherman–Morrison–Woodbury, valid for singular `ΔS`; Golub & Van Loan, *Matrix
/// Computations*, 4th ed., §2.1.4): the Newton solve with the section's current tangent
/// costs one solve with the cached factors plus O(n), instead of a refactorisation.
struct SectionUpdate {
    /// Global DOFs of (v_f, θ_f, v_b, θ_b).
    dofs: [Option<usize>; 4],
    n: usize,
    /// Per cache: `W = K_f⁻¹ V` (two columns of `n`), `G = Vᵀ W` (row-major 2×2) and the
    /// section's `S` (Σk, Σky, Σky²) when factorised.
    w: Vec<f64>,
    g: Vec<[f64; 4]>,
    s: Vec<[f64; 3]>,
    /// Per cache: `‖W‖∞`.
    w_norm: Vec<f64>,
}

impl SectionUpdate {
    fn new(dofs: [Option<usize>; 4], n: usize, caches: usize) -> Self {
        Self { dofs, n, w: vec![0.0; 2 * n * caches], g: vec![[0.0; 4]; caches], s: vec![[0.0; 3]; caches], w_norm: vec![0.0; caches] }
    }

    /// The section's `S` now (from its trial tangent).
    fn stiffness(section: &crate::fibre_section::FibreSection) -> [f64; 3] {
        let k = section.tangent();
        [k[0][0], k[0][1], k[1][1]]
    }

    /// After a factorisation of cache `c`: `W`, `G` and `S` of that factorisation.
    fn factorised(&mut self, c: usize, lu: &mut DenseLu, section: &crate::fibre_section::FibreSection) {
        let n = self.n;
        let w = &mut self.w[2 * n * c..2 * n * (c + 1)];
        w.fill(0.0);
        for (col, (minus, plus)) in [(0usize, 2usize), (1, 3)].into_iter().enumerate() {
            let wc = &mut w[col * n..(col + 1) * n];
            if let Some(i) = self.dofs[minus] {
                wc[i] -= 1.0;
            }
            if let Some(i) = self.dofs[plus] {
                wc[i] += 1.0;
            }
            lu.solve(wc);
        }
        let (w0, w1) = w.split_at(n);
        let (g0, g1) = (project(&self.dofs, w0), project(&self.dofs, w1));
        self.g[c] = [g0[0], g1[0], g0[1], g1[1]];
        self.w_norm[c] = w0.iter().zip(w1).fold(0.0f64, |m, (a, b)| m.max(a.abs() + b.abs()));
        self.s[c] = Self::stiffness(section);
    }

    /// The update for the section's current `S` against cache `c`: `ΔS (I + G ΔS)⁻¹`
    /// (row-major 2×2), or `None` if `I + G ΔS` is numerically singular.
    fn prepare(&self, c: usize, section: &crate::fibre_section::FibreSection) -> Option<[f64; 4]> {
        let now = Self::stiffness(section);
        let f = self.s[c];
        let d = [now[0] - f[0], now[1] - f[1], now[2] - f[2]];
        let g = self.g[c];
        // M = I + G·ΔS (ΔS symmetric [[d0, d1], [d1, d2]])
        let m = [1.0 + g[0] * d[0] + g[1] * d[1], g[0] * d[1] + g[1] * d[2], g[2] * d[0] + g[3] * d[1], 1.0 + g[2] * d[1] + g[3] * d[2]];
        let det = m[0] * m[3] - m[1] * m[2];
        let scale = m.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if !(det.is_finite() && det.abs() > 1e-12 * scale * scale) {
            return None;
        }
        let inv = [m[3] / det, -m[1] / det, -m[2] / det, m[0] / det];
        Some([d[0] * inv[0] + d[1] * inv[2], d[0] * inv[1] + d[1] * inv[3], d[1] * inv[0] + d[2] * inv[2], d[1] * inv[1] + d[2] * inv[3]])
    }

    /// A factor `a` with `‖K_new⁻¹‖∞ ≤ a·‖K_f⁻¹‖∞` for the update `p` of cache `c`:
    /// `K_new⁻¹ r = y − W p Vᵀ y` with `‖Vᵀ y‖∞ ≤ 2‖y‖∞`, so `a = 1 + 2‖W‖∞‖p‖∞`.
    fn amplification(&self, c: usize, p: &[f64; 4]) -> f64 {
        let p_norm = (p[0].abs() + p[1].abs()).max(p[2].abs() + p[3].abs());
        1.0 + 2.0 * self.w_norm[c] * p_norm
    }

    /// `y ← K_new⁻¹ r` from `y = K_f⁻¹ r` with the update `p` of cache `c`.
    fn apply(&self, c: usize, p: &[f64; 4], y: &mut [f64]) {
        let n = self.n;
        let z = project(&self.dofs, y);
        let u = [p[0] * z[0] + p[1] * z[1], p[2] * z[0] + p[3] * z[1]];
        let w = &self.w[2 * n * c..2 * n * (c + 1)];
        let (w0, w1) = w.split_at(n);
        for ((yi, a), b) in y[..n].iter_mut().zip(w0).zip(w1) {
            *yi -= a * u[0] + b * u[1];
        }
    }
}

/// `Vᵀ x` of a section on `dofs` = (v_f, θ_f, v_b, θ_b): (x_vb − x_vf, x_θb − x_θf).
fn project(dofs: &[Option<usize>; 4], x: &[f64]) -> [f64; 2] {
    let at = |k: usize| dofs[k].map(|i| x[i]).unwrap_or(0.0);
    [at(2) - at(0), at(3) - at(1)]
}

impl Workspace {
    fn new(s: &Structure, levels: usize) -> Self {
        let n = s.n_dof;
        let caches = 2 * (levels + 1);
        Self {
            n,
            u: s.u.clone(),
            v: vec![0.0; n],
            a: vec![0.0; n],
            u_prev: s.u.clone(),
            a_prev: vec![0.0; n],
            h_prev: 0.0,
            ut: vec![0.0; n + 1],
            vt: vec![0.0; n],
            at: vec![0.0; n],
            f: vec![0.0; n + 1],
            r: vec![0.0; n],
            du: vec![0.0; n],
            mass: vec![0.0; n],
            kt: DMatrix::zeros(n, n),
            keff: DMatrix::zeros(n, n),
            c_start: Vec::with_capacity(n + 1),
            c_col: Vec::with_capacity(n * n),
            c_val: Vec::with_capacity(n * n),
            soil_pos: Vec::new(),
            beam_pos: Vec::new(),
            diag_pos: vec![0; n],
            cz_start: Vec::with_capacity(n + 1),
            cz_col: Vec::with_capacity(n * n),
            cz_val: Vec::with_capacity(n * n),
            c_soil: Vec::new(),
            c_without_rayleigh: false,
            beam_snapshot: s.beams.clone(),
            damping_stale: true,
            cv: vec![0.0; n],
            lu: (0..caches).map(|_| DenseLu::new(n)).collect(),
            factor_valid: vec![false; caches],
            factor_dt: vec![0.0; caches],
            factor_sig: vec![0; caches],
            factor_section_sig: vec![0; caches],
            section: (s.sections.len() == 1).then(|| SectionUpdate::new(s.sections[0].dofs, n, caches)),
            slot: 1,
            level: 0,
            horizontal: s.horizontal.clone(),
            rayleigh_active: true,
            constrained: Vec::with_capacity(4),
            index: DofIndex::new(s),
        }
    }

    /// Fix the (structural) sparsity pattern of `C` from the element connectivity: the diagonal
    /// (α·M), the soil dashpot blocks and the beam-column blocks (β·K) — a superset of every
    /// entry [`Structure::damping_matrix`] can write. Rows are stored with columns ascending.
    fn build_damping_pattern(&mut self, s: &Structure) {
        let n = self.n;
        let mut mask = vec![false; n * n];
        for i in 0..n {
            mask[i * n + i] = true;
        }
        let mut mark = |dofs: &[Option<usize>]| {
            for i in dofs.iter().flatten() {
                for j in dofs.iter().flatten() {
                    mask[i * n + j] = true;
                }
            }
        };
        for soil in &s.soils {
            mark(&soil.dofs);
        }
        for b in &s.beams {
            mark(&b.dofs);
        }
        self.c_start.clear();
        self.c_col.clear();
        for i in 0..n {
            self.c_start.push(self.c_col.len());
            self.c_col.extend((0..n).filter(|&j| mask[i * n + j]));
        }
        self.c_start.push(self.c_col.len());
        self.c_val.clear();
        self.c_val.resize(self.c_col.len(), 0.0);
        let (start, col) = (&self.c_start, &self.c_col);
        let pos = |i: usize, j: usize| start[i] + col[start[i]..start[i + 1]].partition_point(|&c| c < j);
        for i in 0..n {
            self.diag_pos[i] = pos(i, i);
        }
        fn block<const N: usize, const M: usize>(dofs: &[Option<usize>; N], pos: &dyn Fn(usize, usize) -> usize) -> [usize; M] {
            let mut out = [usize::MAX; M];
            for (a, da) in dofs.iter().enumerate() {
                for (b, db) in dofs.iter().enumerate() {
                    if let (Some(i), Some(j)) = (da, db) {
                        out[a * N + b] = pos(*i, *j);
                    }
                }
            }
            out
        }
        self.soil_pos = s.soils.iter().map(|soil| block::<3, 9>(&soil.dofs, &pos)).collect();
        self.c_soil.clear();
        self.beam_pos = s.beams.iter().map(|b| block::<6, 36>(&b.dofs, &pos)).collect();
        self.c_without_rayleigh = false;
    }

    /// Rebuild `c` (used only in `K_eff`) for the converged state of [`Self::snapshot_damping`].
    /// The soil dashpots are constant: their entries (`c_soil`, and its nonzeros `cz_*` for
    /// [`Self::damping_force`]) are gathered once; with Rayleigh damping
    /// `c = c_soil + α·M + β·K_beams` is summed entry by entry in [`Structure::damping_matrix`]'s
    /// order. Without Rayleigh damping `C` holds only the soil dashpots, so it is not rebuilt
    /// while it stays off.
    fn rebuild_damping(&mut self, s: &Structure) {
        self.damping_stale = false;
        if !self.rayleigh_active && self.c_without_rayleigh {
            return;
        }
        if self.c_soil.len() != self.c_val.len() {
            // the entries of Structure::damping_matrix, summed in its order (bit-identical)
            self.c_soil.clear();
            self.c_soil.resize(self.c_val.len(), 0.0);
            for (soil, pos) in s.soils.iter().zip(&self.soil_pos) {
                let d = soil.damping_matrix();
                for (k, &p) in pos.iter().enumerate() {
                    if p != usize::MAX {
                        self.c_soil[p] += d[k / 3][k % 3];
                    }
                }
            }
            self.cz_start.clear();
            self.cz_col.clear();
            self.cz_val.clear();
            for i in 0..self.n {
                self.cz_start.push(self.cz_col.len());
                for k in self.c_start[i]..self.c_start[i + 1] {
                    let v = self.c_soil[k];
                    if v != 0.0 {
                        self.cz_col.push(self.c_col[k]);
                        self.cz_val.push(v);
                    }
                }
            }
            self.cz_start.push(self.cz_col.len());
        }
        self.c_val.copy_from_slice(&self.c_soil);
        if self.rayleigh_active {
            let (alpha, beta) = s.rayleigh;
            if alpha != 0.0 {
                for i in 0..self.n {
                    self.c_val[self.diag_pos[i]] += alpha * s.mass[i];
                }
            }
            if beta != 0.0 {
                for (b, pos) in self.beam_snapshot.iter().zip(&self.beam_pos) {
                    let kb = b.tangent();
                    for (k, &p) in pos.iter().enumerate() {
                        if p != usize::MAX {
                            self.c_val[p] += beta * kb[k / 6][k % 6];
                        }
                    }
                }
            }
        }
        self.c_without_rayleigh = !self.rayleigh_active;
    }

    /// Record the converged state's damping (after every accepted step): the beams whose tangent
    /// gives Rayleigh's `β·K_beams` while Rayleigh damping is on. `c` itself is rebuilt from them
    /// only when `K_eff` is next factorised ([`Self::rebuild_damping`]); the residual's damping
    /// force is computed element by element ([`Self::damping_force`]).
    fn snapshot_damping(&mut self, s: &Structure) {
        if self.rayleigh_active {
            self.beam_snapshot.clone_from_slice(&s.beams);
            self.damping_stale = true;
        } else if !self.c_without_rayleigh {
            self.damping_stale = true;
        }
    }

    /// The damping of the state a run starts from (once `rayleigh_active` is set): its
    /// snapshot and `c`.
    fn start_damping(&mut self, s: &Structure) {
        self.snapshot_damping(s);
        self.rebuild_damping(s);
    }

    /// `cv ← C·vt` for the damping of the last converged state: the soil dashpots' nonzeros,
    /// plus, while Rayleigh damping is on, `α·M·v` and `β·K_b·v_b` of every beam-column
    /// ([`TimoshenkoBeam::tangent_product`], without forming `K_b`).
    fn damping_force(&mut self, s: &Structure) {
        let n = self.n;
        let vt = &self.vt[..n];
        let cv = &mut self.cv[..n];
        if self.cz_start.len() == n + 1 {
            for (i, out) in cv.iter_mut().enumerate() {
                let (lo, hi) = (self.cz_start[i], self.cz_start[i + 1]);
                let mut sum = 0.0;
                for (&j, &c) in self.cz_col[lo..hi].iter().zip(&self.cz_val[lo..hi]) {
                    sum += c * vt[j];
                }
                *out = sum;
            }
        } else {
            cv.fill(0.0);
        }
        if !self.rayleigh_active {
            return;
        }
        let (alpha, beta) = s.rayleigh;
        if alpha != 0.0 {
            for ((out, &m), &v) in cv.iter_mut().zip(&s.mass[..n]).zip(vt) {
                *out += alpha * m * v;
            }
        }
        if beta != 0.0 {
            for (b, dofs) in self.beam_snapshot.iter().zip(self.index.beams()) {
                let mut x = [0.0; 6];
                for (x, &i) in x.iter_mut().zip(dofs) {
                    if i < n {
                        *x = vt[i];
                    }
                }
                let f = b.tangent_product(&x);
                for (fk, &i) in f.iter().zip(dofs) {
                    if i < n {
                        cv[i] += beta * fk;
                    }
                }
            }
        }
    }

    /// Index of the factorisation cache of the current level and clutch state.
    fn cache(&self) -> usize {
        2 * self.level + self.slot
    }

    fn refresh_constraints(&mut self, s: &Structure) {
        self.constrained.clear();
        for ine in &s.inerters {
            if let Some((t, _)) = &ine.fuse {
                if !ine.engaged {
                    self.constrained.push(*t);
                }
            }
        }
        s.total_mass(&mut self.mass);
        self.slot = usize::from(s.inerters.iter().all(|i| i.engaged));
    }

    /// Residual at trial `ut` for step `dt`, load `P_static − M_g ü_g`; returns ‖R‖∞ (NaN if
    /// any entry is not finite).
    fn residual(&mut self, s: &mut Structure, dt: f64, ag: f64, tangent: bool) -> f64 {
        let n = self.n;
        if tangent {
            s.evaluate(&self.ut[..n], &mut self.f[..n], Some(&mut self.kt));
        } else {
            // padded vectors (ut[n] = 0): the same forces without branches on fixed DOFs
            s.evaluate_padded(&self.index, &self.ut, &mut self.f);
        }
        let (c1, c2) = (4.0 / (dt * dt), 2.0 / dt);
        let c3 = 4.0 / dt;
        for (((at, vt), (&ut, &u)), (&v, &a)) in self.at[..n].iter_mut().zip(&mut self.vt[..n]).zip(self.ut[..n].iter().zip(&self.u[..n])).zip(self.v[..n].iter().zip(&self.a[..n])) {
            let d = ut - u;
            *at = c1 * d - c3 * v - a;
            *vt = c2 * d - v;
        }
        self.damping_force(s);
        let (at, f, cv) = (&self.at[..n], &self.f[..n], &self.cv[..n]);
        let (p, mg, mass) = (&s.static_load[..n], &s.ground_mass[..n], &self.mass[..n]);
        for (i, r) in self.r[..n].iter_mut().enumerate() {
            *r = p[i] - mg[i] * ag - mass[i] * at[i] - cv[i] - f[i];
        }
        for &t in &self.constrained {
            self.r[t] = 0.0;
        }
        // ‖R‖∞, NaN if any entry is NaN or infinite (a plain comparison skips NaN, so the sum —
        // NaN or ±∞ as soon as one entry is — flags them)
        let mut norm = 0.0f64;
        let mut sum = 0.0f64;
        for &r in &self.r[..n] {
            let a = r.abs();
            sum += a;
            if a > norm {
                norm = a;
            }
        }
        if sum.is_finite() {
            norm
        } else {
            f64::NAN
        }
    }

    fn factorise(&mut self, s: &Structure, sig: (u64, u64), dt: f64, stats: &mut SolverStatistics) -> Result<(), String> {
        let n = self.n;
        let (c1, c2) = (4.0 / (dt * dt), 2.0 / dt);
        if self.damping_stale {
            self.rebuild_damping(s);
        }
        // K_eff = K_t + 2/Δt·C + 4/Δt²·M: C only on its (sparse) pattern
        self.keff.as_mut_slice().copy_from_slice(self.kt.as_slice());
        for i in 0..n {
            for k in self.c_start[i]..self.c_start[i + 1] {
                self.keff[(i, self.c_col[k])] += c2 * self.c_val[k];
            }
        }
        for j in 0..n {
            self.keff[(j, j)] += c1 * self.mass[j];
        }
        for &t in &self.constrained {
            for k in 0..n {
                self.keff[(t, k)] = 0.0;
                self.keff[(k, t)] = 0.0;
            }
            self.keff[(t, t)] = 1.0;
        }
        stats.factorizations += 1;
        let k = self.cache();
        self.lu[k].factor(&self.keff).map_err(|(row, pivot)| format!("singular effective stiffness at row {row} (pivot {pivot:e})"))?;
        self.factor_valid[k] = true;
        (self.factor_sig[k], self.factor_section_sig[k]) = sig;
        if let Some(section) = self.section.as_mut() {
            section.factorised(k, &mut self.lu[k], &s.sections[0]);
        }
        self.factor_dt[k] = dt;
        Ok(())
    }

    /// One Newton solve of the step `dt` ending at ground acceleration `ag`. On success the trial
    /// vectors hold the converged state (not committed).
    fn attempt(&mut self, s: &mut Structure, dt: f64, ag: f64, settings: &TransientSettings, stats: &mut SolverStatistics) -> Result<(), String> {
        let n = self.n;
        // Predictor: Newmark's displacement update with the end acceleration extrapolated
        // linearly from the last two steps (`a_{n+1} ≈ a_n + r(a_n − a_{n−1})`, r = h/h_prev) on
        // DOFs with mass; massless DOFs (whose trapezoidal velocities may ring after contact
        // changes) are extrapolated linearly from their last two displacements.
        let r = if self.h_prev > 0.0 { dt / self.h_prev } else { 0.0 };
        let q = 0.25 * dt * dt;
        {
            let (ut, mass, u, v, a, a_prev, u_prev) = (&mut self.ut[..n], &self.mass[..n], &self.u[..n], &self.v[..n], &self.a[..n], &self.a_prev[..n], &self.u_prev[..n]);
            for i in 0..n {
                ut[i] = if mass[i] > 0.0 { u[i] + dt * v[i] + q * ((2.0 + r) * a[i] - r * a_prev[i]) } else { u[i] + r * (u[i] - u_prev[i]) };
            }
        }
        for &t in &self.constrained {
            self.ut[t] = self.u[t];
        }
        let mut prev_norm = f64::INFINITY;
        let mut du_norm = f64::INFINITY;
        let mut backtracks = 0;
        for it in 0..settings.max_iterations {
            stats.newton_iterations += 1;
            // A refactorisation known to be needed before the residual is evaluated (no valid
            // factorisation for this clutch state and step) assembles the tangent in the same pass.
            let c = self.cache();
            let stale = settings.full_newton || !self.factor_valid[c] || self.factor_dt[c] != dt;
            let norm = self.residual(s, dt, ag, stale);
            if !norm.is_finite() {
                return Err(format!("non-finite residual at iteration {it}"));
            }
            if it > 0 && norm <= settings.force_tolerance && du_norm <= settings.displacement_tolerance {
                return Ok(());
            }
            if settings.line_search && it > 0 && norm > prev_norm && backtracks < 6 && norm > settings.force_tolerance {
                // backtrack half of the last correction
                stats.line_searches += 1;
                backtracks += 1;
                for i in 0..n {
                    self.du[i] *= 0.5;
                    self.ut[i] -= self.du[i];
                }
                du_norm *= 0.5;
                self.factor_valid[c] = false;
                continue;
            }
            backtracks = 0;
            // Reuse the factorised tangent while it keeps converging fast (ratio < 1/8).
            // ... and refactorise as soon as a material branch differs from the factorised one
            // (yield, slack, fuse, clutch): the stale tangent would converge slowly there. A
            // change of the rocking section's fibres (contact, gap, crushing) is applied to the
            // cached factors as a rank-2 update instead ([`SectionUpdate`]).
            let (sig, section_sig) = match &self.section {
                Some(_) => (s.region_signature_without_sections(), s.sections[0].region_signature()),
                None => (s.region_signature(), 0),
            };
            let section_changed = section_sig != self.factor_section_sig[c];
            let slow = (it > 0 && norm > 0.125 * prev_norm) || sig != self.factor_sig[c];
            let update = match &self.section {
                Some(u) if section_changed && !stale && !slow => u.prepare(c, &s.sections[0]),
                _ => None,
            };
            let refactorise = stale || slow || (section_changed && update.is_none());
            let amplification = match (&self.section, &update) {
                (Some(u), Some(p)) => u.amplification(c, p),
                _ => 1.0,
            };
            // Converged without the solve when the correction it would produce is bounded below
            // the tolerance: ‖Δu‖∞ ≤ a·‖K_f⁻¹‖∞·‖R‖∞ with the factorisation's bound on ‖K_f⁻¹‖∞
            // and the section update's amplification `a` (the factors the solve would use: not
            // stale, not slow). The accepted state is the one the solve-and-check below would
            // accept, except when the correction is within round-off of the tolerance.
            if !refactorise && norm <= settings.force_tolerance && amplification * self.lu[c].inverse_norm_bound() * norm <= settings.displacement_tolerance * (1.0 - 1e-9) {
                stats.bounded_convergences += 1;
                return Ok(());
            }
            if stale {
                self.factorise(s, (sig, section_sig), dt, stats)?;
            } else if refactorise {
                // the elements hold the trial state of this iterate: assemble their tangent (the
                // residual and its norm are those just computed)
                s.assemble_tangent(&mut self.kt);
                self.factorise(s, (sig, section_sig), dt, stats)?;
            }
            self.du.copy_from_slice(&self.r);
            self.lu[c].solve(&mut self.du);
            if let (Some(u), Some(p)) = (&self.section, &update) {
                u.apply(c, p, &mut self.du);
                stats.section_updates += 1;
            }
            du_norm = self.du[..n].iter().fold(0.0f64, |m, x| if x.abs() > m { x.abs() } else { m });
            // Also converged at the current iterate if its residual is small and so is the Newton
            // correction it would still produce (the trial state, velocities and accelerations
            // stay those of the evaluated iterate): saves the confirming evaluation.
            if norm <= settings.force_tolerance && du_norm <= settings.displacement_tolerance {
                return Ok(());
            }
            for (ut, du) in self.ut[..n].iter_mut().zip(&self.du[..n]) {
                *ut += du;
            }
            prev_norm = norm;
        }
        Err(format!("no convergence in {} Newton iterations", settings.max_iterations))
    }

    /// Local error estimate of the trial step `h` (Zienkiewicz & Xie 1991, β = ¼):
    /// `‖h²/12·(a_{n+1} − a_n)‖∞` over the unconstrained horizontal DOFs with mass.
    fn local_error(&self, h: f64) -> f64 {
        let mut e = 0.0f64;
        for i in 0..self.n {
            if self.mass[i] > 0.0 && !self.constrained.contains(&i) && self.horizontal[i] {
                e = e.max((self.at[i] - self.a[i]).abs());
            }
        }
        e * h * h / 12.0
    }

    /// Whether accepting the trial state would switch a clutch (eq 6.8) or open/close a rocking
    /// interface (the Rayleigh switch of spec item 6).
    fn event_pending(&self, s: &Structure) -> bool {
        s.uplifted() == self.rayleigh_active || s.inerters.iter().any(|ine| ine.clutch_rule(self.vt[ine.structure_dof], self.at[ine.structure_dof]) != ine.engaged)
    }

    /// Accept the trial state: commit materials, clutch, terminal reset, damping switch, C.
    fn accept(&mut self, s: &mut Structure, h: f64, terminal_reset: TerminalReset, stats: &mut SolverStatistics) {
        s.commit(&self.ut[..self.n]);
        std::mem::swap(&mut self.u_prev, &mut self.u);
        std::mem::swap(&mut self.a_prev, &mut self.a);
        self.h_prev = h;
        self.u.copy_from_slice(&self.ut[..self.n]);
        self.v.copy_from_slice(&self.vt);
        self.a.copy_from_slice(&self.at);
        let mut changed = false;
        for ine in &mut s.inerters {
            let j = ine.structure_dof;
            let stepped_disengaged = !ine.engaged;
            let engage = ine.clutch_rule(self.v[j], self.a[j]);
            if engage != ine.engaged {
                ine.engaged = engage;
                stats.clutch_switches += 1;
                changed = true;
            }
            if let Some((t, fuse)) = &mut ine.fuse {
                // Terminal reset (spec item 7). During a disengaged step the terminal is held
                // (constrained, no mass, no fuse force), so its Newmark trial state is
                // meaningless; after such a step — *including the step after which the clutch
                // re-engages* — and whenever the clutch is released, the terminal is put where
                // the fuse is unstressed, moving with floor 1: x_t = u_1 − δ_p, ẋ_t = u̇_1, and
                // ẍ_t = ü_1 (TerminalReset::FloorAcceleration, spec item 7 and the thesis'
                // OpenSees model) or ẍ_t = F_fuse/m_r = 0 (TerminalReset::Equilibrium).
                if stepped_disengaged || !ine.engaged {
                    let t = *t;
                    self.u[t] = self.u[j] - fuse.material().plastic_offset();
                    self.v[t] = self.v[j];
                    self.a[t] = match terminal_reset {
                        TerminalReset::FloorAcceleration => self.a[j],
                        TerminalReset::Equilibrium => 0.0,
                    };
                    s.u[t] = self.u[t];
                    let mut uf = [0.0; 4];
                    for (x, d) in uf.iter_mut().zip(&fuse.dofs) {
                        if let Some(i) = d {
                            *x = self.u[*i];
                        }
                    }
                    fuse.set_trial(&uf); // the fuse's trial state (force 0) matches the reset
                }
            }
        }
        if changed {
            // the other clutch state's cached factorisation is reused if still valid; it is
            // refactorised as soon as it converges slowly
            self.refresh_constraints(s);
        }
        let active = !s.uplifted();
        if active != self.rayleigh_active {
            self.rayleigh_active = active;
            stats.damping_switches += 1;
            self.factor_valid.iter_mut().for_each(|v| *v = false);
        }
        self.snapshot_damping(s);
    }

    /// Advance from `t0` by `dt`, halving on failure up to `depth_left` times.
    #[allow(clippy::too_many_arguments)]
    fn advance(&mut self, s: &mut Structure, t0: f64, dt: f64, depth: usize, ground: &Ground, settings: &TransientSettings, stats: &mut SolverStatistics) -> Result<(), String> {
        let ag = ground.at(t0 + dt);
        match self.attempt(s, dt, ag, settings, stats) {
            Ok(()) => {
                self.accept(s, dt, settings.terminal_reset(), stats);
                Ok(())
            }
            Err(reason) => {
                if depth >= settings.max_halvings {
                    return Err(format!("{reason} (after {depth} halvings, dt = {dt:e} s)"));
                }
                stats.max_halving_depth = stats.max_halving_depth.max(depth + 1);
                let h = 0.5 * dt;
                stats.substeps += 2;
                self.advance(s, t0, h, depth + 1, ground, settings, stats)?;
                self.advance(s, t0 + h, h, depth + 1, ground, settings, stats)
            }
        }
    }
}

struct Ground<'a> {
    samples: &'a [f64],
    dt: f64,
    scale: f64,
}

impl Ground<'_> {
    fn at(&self, t: f64) -> f64 {
        if self.samples.is_empty() {
            return 0.0;
        }
        let x = t / self.dt;
        if x <= 0.0 {
            return self.scale * self.samples[0];
        }
        let i = x.floor() as usize;
        if i + 1 >= self.samples.len() {
            return self.scale * self.samples[self.samples.len() - 1];
        }
        let w = x - i as f64;
        self.scale * ((1.0 - w) * self.samples[i] + w * self.samples[i + 1])
    }
}

/// Integrate `structure` (from its committed state, at rest) through the ground acceleration
/// `ground_acceleration_m_s2 × scale` sampled at `record_dt`, with steps `settings.dt()` over the
/// record's duration `(len − 1)·record_dt`. `observer` is called at t = 0 and after every full
/// step. Never panics or errors: failure is a [`TransientStatus::Failed`].
pub fn integrate(
    structure: &mut Structure,
    ground_acceleration_m_s2: &[f64],
    record_dt: f64,
    scale: f64,
    settings: &TransientSettings,
    observer: &mut dyn FnMut(&StepView, &Structure),
) -> (TransientStatus, SolverStatistics) {
    let mut stats = SolverStatistics::default();
    if !(record_dt.is_finite() && record_dt > 0.0 && scale.is_finite()) || ground_acceleration_m_s2.iter().any(|x| !x.is_finite()) {
        return (TransientStatus::Failed { step: 0, time: 0.0, reason: format!("invalid record (record_dt = {record_dt}, scale = {scale}, or non-finite samples)") }, stats);
    }
    let ground = Ground { samples: ground_acceleration_m_s2, dt: record_dt, scale };
    let duration = record_dt * (ground_acceleration_m_s2.len().saturating_sub(1)) as f64;
    let mut w = Workspace::new(structure, settings.adaptive().map(|a| a.levels()).unwrap_or(0));
    w.build_damping_pattern(structure);
    w.refresh_constraints(structure);
    // initial state: at rest, a0 = M⁻¹(−M_g ü_g(0)) on massive DOFs
    let ag0 = ground.at(0.0);
    for i in 0..w.n {
        w.a[i] = if w.mass[i] > 0.0 { -structure.ground_mass[i] * ag0 / w.mass[i] } else { 0.0 };
    }
    let u0 = structure.u.clone();
    structure.evaluate(&u0, &mut w.f[..w.n], None);
    w.rayleigh_active = !structure.uplifted();
    w.start_damping(structure);
    observer(&StepView { time: 0.0, ground_acceleration: ag0, u: &w.u, v: &w.v, a: &w.a, mass: &w.mass, rayleigh_active: w.rayleigh_active }, structure);
    if let Some(adaptive) = settings.adaptive() {
        let status = integrate_adaptive(&mut w, structure, &ground, duration, adaptive, settings, &mut stats, observer);
        return (status, stats);
    }
    let dt = settings.dt();
    let n_steps = (duration / dt - 1e-9).ceil().max(0.0) as usize;
    for k in 1..=n_steps {
        let t0 = (k - 1) as f64 * dt;
        let h = if k == n_steps { duration - t0 } else { dt };
        if let Err(reason) = w.advance(structure, t0, h, 0, &ground, settings, &mut stats) {
            return (TransientStatus::Failed { step: k, time: t0, reason }, stats);
        }
        stats.steps += 1;
        stats.record_step(h);
        let t1 = t0 + h;
        observer(&StepView { time: t1, ground_acceleration: ground.at(t1), u: &w.u, v: &w.v, a: &w.a, mass: &w.mass, rayleigh_active: w.rayleigh_active }, structure);
    }
    (TransientStatus::Completed, stats)
}

/// The adaptive loop of [`integrate`] (see [`AdaptiveStepping`]): time is counted in ticks of
/// the smallest step so that the dyadic grid is exact and the run deterministic.
#[allow(clippy::too_many_arguments)]
fn integrate_adaptive(
    w: &mut Workspace,
    structure: &mut Structure,
    ground: &Ground,
    duration: f64,
    adaptive: &AdaptiveStepping,
    settings: &TransientSettings,
    stats: &mut SolverStatistics,
    observer: &mut dyn FnMut(&StepView, &Structure),
) -> TransientStatus {
    let levels = adaptive.levels();
    let h_max = adaptive.effective_max_step(ground.dt);
    let tick = h_max / (1u64 << levels) as f64;
    let total_ticks = (duration / tick - 1e-9).ceil().max(0.0) as u64;
    let ticks_of = |level: usize| 1u64 << (levels - level);
    let tolerance = adaptive.error_tolerance();
    let mut now = 0u64;
    let mut calm = 0usize;
    w.level = adaptive.event_level();
    while now < total_ticks {
        // the step must start on its level's grid and not pass the end of the record
        let mut level = w.level;
        while level < levels && (now % ticks_of(level) != 0 || now + ticks_of(level) > total_ticks) {
            level += 1;
        }
        w.level = level;
        let end = now + ticks_of(level);
        let t0 = now as f64 * tick;
        // h exactly the level's step (the factorisation cache is keyed on it), except at the end
        let (t1, h) = if end >= total_ticks { (duration, duration - t0) } else { (end as f64 * tick, ticks_of(level) as f64 * tick) };
        let outcome = w.attempt(structure, h, ground.at(t1), settings, stats);
        let error = if outcome.is_ok() { w.local_error(h) } else { f64::INFINITY };
        if level < levels && error > tolerance {
            // not converged, or too large a local error: retry finer (by the h³ law when known)
            let drop = if error.is_finite() { ((error / tolerance).log2() / 3.0).ceil().max(1.0) as usize } else { 1 };
            w.level = (level + drop).min(levels);
            if error.is_finite() {
                stats.error_rejections += 1;
            } else {
                stats.substeps += 1;
            }
            calm = 0;
            continue;
        }
        if level < adaptive.event_level() && outcome.is_ok() && w.event_pending(structure) {
            // a clutch or contact switch inside the step: bisect to land within the event step
            stats.event_rejections += 1;
            w.level = level + 1;
            calm = 0;
            continue;
        }
        match outcome {
            Ok(()) => w.accept(structure, h, settings.terminal_reset(), stats),
            Err(_) => {
                // smallest level and still no convergence: the fixed-step fallbacks (halving)
                if let Err(reason) = w.advance(structure, t0, h, 0, ground, settings, stats) {
                    return TransientStatus::Failed { step: stats.steps + 1, time: t0, reason };
                }
            }
        }
        stats.steps += 1;
        stats.record_step(h);
        now = end;
        observer(&StepView { time: t1, ground_acceleration: ground.at(t1), u: &w.u, v: &w.v, a: &w.a, mass: &w.mass, rayleigh_active: w.rayleigh_active }, structure);
        calm = if error <= tolerance / 8.0 { calm + 1 } else { 0 };
        if calm >= adaptive.grow_after() && level > 0 && now % ticks_of(level - 1) == 0 {
            w.level = level - 1;
            calm = 0;
        }
    }
    TransientStatus::Completed
}

/// Time histories of a wall run (one sample per full step, t = 0 first).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FibreHistory {
    /// Time (s).
    pub time: Vec<f64>,
    /// Roof drift ratio (u_roof − u_f)/H.
    pub roof_drift: Vec<f64>,
    /// Base rotation θ_b − θ_f (rad).
    pub base_rotation: Vec<f64>,
    /// Absolute floor-1 acceleration (g).
    pub floor1_acceleration_g: Vec<f64>,
    /// Inerter force (kN) on floor 1.
    pub inerter_force_kn: Vec<f64>,
}

/// Engineering demand parameters of a wall run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FibreResponse {
    /// Completed or failed (with step, time and reason).
    pub status: TransientStatus,
    /// Peak |inter-storey drift ratio| per storey (total, including the rocking rotation).
    pub peak_interstorey_drift: Vec<f64>,
    /// Max over storeys of [`Self::peak_interstorey_drift`].
    pub max_interstorey_drift: f64,
    /// Peak |roof drift ratio|.
    pub peak_roof_drift: f64,
    /// Peak |absolute floor acceleration| per floor (g).
    pub peak_floor_acceleration_g: Vec<f64>,
    /// Max over floors.
    pub max_floor_acceleration_g: f64,
    /// Peak |θ_b − θ_f| (rad).
    pub peak_base_rotation_rad: f64,
    /// Peak |shear| per storey element (kN).
    pub peak_storey_shear_kn: Vec<f64>,
    /// Peak |moment at the bottom of each storey| (kN·m).
    pub peak_storey_moment_kn_m: Vec<f64>,
    /// Peak |inerter force| (kN).
    pub peak_inerter_force_kn: f64,
    /// Whether the fuse yielded.
    pub fuse_yielded: bool,
    /// Fraction of the duration with an open base edge (each step weighted by its length).
    pub uplift_fraction: f64,
    /// Solver statistics.
    pub stats: SolverStatistics,
    /// Histories if `settings.record_history()`.
    pub history: Option<FibreHistory>,
}

/// Force the inerter applies on the structure's DOF side (kN): `m_r·ü_1` (rigid) or the fuse
/// force, zero while disengaged.
pub fn inerter_force(s: &Structure, a: &[f64]) -> f64 {
    s.inerters
        .iter()
        .map(|ine| {
            if !ine.engaged {
                0.0
            } else if let Some((_, fuse)) = &ine.fuse {
                fuse.force()
            } else {
                ine.inertance * a[ine.structure_dof]
            }
        })
        .sum()
}

/// Run a wall through `ground_acceleration_m_s2 × scale` (m/s², sampled at `record_dt`) from its
/// gravity + prestress state. Never errors: see [`FibreResponse::status`].
pub fn run_transient(wall: &FibreWall, ground_acceleration_m_s2: &[f64], record_dt: f64, scale: f64, settings: &TransientSettings) -> FibreResponse {
    let mut s = wall.structure().clone();
    let d = wall.dofs();
    let n = d.floors.len();
    let heights = wall.floor_heights();
    let storey: Vec<f64> = wall.archetype().geometry().storey_heights_m.clone();
    let h_total = wall.archetype().total_height();
    // floor accelerations in g: the standard gravity the records are converted with, not the
    // archetype's `loads.g_m_s2` (which only turns its weights into masses)
    let g = rockfrag_records::STANDARD_GRAVITY;
    let mut drift = vec![0.0f64; n];
    let mut acc = vec![0.0f64; n];
    let mut shear = vec![0.0f64; n];
    let mut moment = vec![0.0f64; n];
    let (mut roof, mut rot, mut fin) = (0.0f64, 0.0f64, 0.0f64);
    let (mut uplift_time, mut total_time, mut last_time) = (0.0f64, 0.0f64, 0.0f64);
    let mut history = if settings.record_history() { Some(FibreHistory::default()) } else { None };
    let val = |u: &[f64], i: Option<usize>| i.map(|i| u[i]).unwrap_or(0.0);
    let _ = heights;
    let mut observer = |v: &StepView, st: &Structure| {
        let uf = val(v.u, d.foundation[0]);
        let mut below = uf;
        for (i, f) in d.floors.iter().enumerate() {
            drift[i] = drift[i].max(((v.u[f[0]] - below) / storey[i]).abs());
            below = v.u[f[0]];
            acc[i] = acc[i].max(((v.a[f[0]] + v.ground_acceleration) / g).abs());
        }
        for (i, b) in st.beams.iter().enumerate().take(n) {
            shear[i] = shear[i].max(b.shear().abs());
            moment[i] = moment[i].max(b.basic_force()[1].abs());
        }
        let rd = (v.u[d.floors[n - 1][0]] - uf) / h_total;
        roof = roof.max(rd.abs());
        let br = val(v.u, d.base[2]) - val(v.u, d.foundation[2]);
        rot = rot.max(br.abs());
        let fi = inerter_force(st, v.a);
        fin = fin.max(fi.abs());
        if v.time > 0.0 {
            let h = v.time - last_time;
            last_time = v.time;
            total_time += h;
            if st.uplifted() {
                uplift_time += h;
            }
        }
        if let Some(h) = history.as_mut() {
            h.time.push(v.time);
            h.roof_drift.push(rd);
            h.base_rotation.push(br);
            h.floor1_acceleration_g.push((v.a[d.floors[0][0]] + v.ground_acceleration) / g);
            h.inerter_force_kn.push(fi);
        }
    };
    let (status, stats) = integrate(&mut s, ground_acceleration_m_s2, record_dt, scale, settings, &mut observer);
    let fuse_yielded = s.inerters.iter().any(|ine| ine.fuse.as_ref().map(|(_, f)| f.material().ever_yielded()).unwrap_or(false));
    FibreResponse {
        status,
        max_interstorey_drift: drift.iter().fold(0.0, |m: f64, x| m.max(*x)),
        peak_interstorey_drift: drift,
        peak_roof_drift: roof,
        max_floor_acceleration_g: acc.iter().fold(0.0, |m: f64, x| m.max(*x)),
        peak_floor_acceleration_g: acc,
        peak_base_rotation_rad: rot,
        peak_storey_shear_kn: shear,
        peak_storey_moment_kn_m: moment,
        peak_inerter_force_kn: fin,
        fuse_yielded,
        uplift_fraction: if total_time > 0.0 { uplift_time / total_time } else { 0.0 },
        stats,
        history,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::archetype::WallArchetype;

    /// `check(storeys, configuration, wall)` for every thesis wall and configuration.
    fn every_thesis_wall(mut check: impl FnMut(usize, &str, &crate::FibreWall)) {
        for storeys in [3, 6, 9] {
            let archetype = WallArchetype::thesis(storeys).unwrap();
            for configuration in archetype.configurations().iter().map(|c| c.name.clone()).collect::<Vec<_>>() {
                check(storeys, &configuration, &crate::FibreWall::new(&archetype, &configuration).unwrap());
            }
        }
    }

    /// The rank-2 section update of a factorised `K_eff` solves the system with the section's
    /// new tangent: against `K_f + V ΔS Vᵀ` assembled densely and solved by nalgebra's LU (an
    /// independent factorisation), after the base rotates far enough to open a gap under part
    /// of the section and to crush the other edge, on every thesis wall and configuration;
    /// tolerance 1e-9 of the largest solution entry. The amplification factor makes
    /// `amplification·inverse_norm_bound` an upper bound of `‖(K_f + V ΔS Vᵀ)⁻¹‖∞` (checked
    /// against the norm of nalgebra's inverse, 1e-9 relative round-off allowance).
    #[test]
    fn section_update_solves_with_the_new_section_tangent() {
        every_thesis_wall(|storeys, configuration, wall| {
            let mut s = wall.structure().clone();
            let n = s.n_dof;
            let mut w = Workspace::new(&s, 0);
            w.build_damping_pattern(&s);
            w.refresh_constraints(&s);
            w.start_damping(&s);
            let u0 = s.u.clone();
            let mut f = vec![0.0; n];
            s.evaluate(&u0, &mut f, Some(&mut w.kt));
            let mut stats = SolverStatistics::default();
            w.factorise(&s, (0, 0), 1e-3, &mut stats).unwrap();
            let c = w.cache();
            let keff = w.keff.clone();
            let before = SectionUpdate::stiffness(&s.sections[0]);
            for rotation in [2e-4, 3e-3, -1e-2] {
                let mut u = u0.clone();
                u[wall.dofs().base[2].unwrap()] += rotation;
                s.evaluate(&u, &mut f, None);
                let after = SectionUpdate::stiffness(&s.sections[0]);
                assert_ne!(before, after, "{storeys} {configuration} {rotation}: the section tangent must change");
                let update = w.section.as_ref().unwrap();
                let p = update.prepare(c, &s.sections[0]).unwrap();
                let r: Vec<f64> = (0..n).map(|i| ((i as f64) * 0.7).sin() * 10.0).collect();
                let mut du = r.clone();
                w.lu[c].solve(&mut du);
                update.apply(c, &p, &mut du);
                // reference: K_f + V ΔS Vᵀ with V = [d1 d2] on (v_f, θ_f, v_b, θ_b)
                let d = [after[0] - before[0], after[1] - before[1], after[2] - before[2]];
                let dofs = s.sections[0].dofs;
                let mut v = DMatrix::<f64>::zeros(n, 2);
                for (col, (minus, plus)) in [(0usize, 2usize), (1, 3)].into_iter().enumerate() {
                    if let Some(i) = dofs[minus] {
                        v[(i, col)] -= 1.0;
                    }
                    if let Some(i) = dofs[plus] {
                        v[(i, col)] += 1.0;
                    }
                }
                let ds = DMatrix::from_row_slice(2, 2, &[d[0], d[1], d[1], d[2]]);
                let knew: DMatrix<f64> = &keff + &v * &ds * v.transpose();
                let expected = knew.clone().lu().solve(&nalgebra::DVector::from_column_slice(&r)).unwrap();
                let scale = expected.amax();
                for i in 0..n {
                    assert!((du[i] - expected[i]).abs() <= 1e-9 * scale, "{storeys} {configuration} {rotation}: dof {i}: {} vs {}", du[i], expected[i]);
                }
                let inverse = knew.lu().try_inverse().unwrap();
                let norm = (0..n).map(|i| inverse.row(i).iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max);
                let bound = update.amplification(c, &p) * w.lu[c].inverse_norm_bound();
                assert!(bound >= norm * (1.0 - 1e-9), "{storeys} {configuration} {rotation}: bound {bound:e} < norm {norm:e}");
            }
        });
    }

    /// The residual's element-by-element damping force equals the assembled damping matrix
    /// ([`Structure::damping_matrix`], an independent dense assembly) times the velocities, with
    /// and without Rayleigh damping, on every thesis wall and configuration, also after the
    /// state has moved away from the initial one (deflected beams: the tangent's geometric
    /// terms). Tolerance 1e-12 of the largest entry of `C·v` (summation order differs).
    #[test]
    fn damping_force_equals_assembled_damping_matrix_product() {
        every_thesis_wall(|storeys, configuration, wall| {
            let mut s = wall.structure().clone();
            let n = s.n_dof;
            // a deflected state: 1 % roof drift shape plus some vertical and rotational motion
            let u: Vec<f64> = (0..n).map(|i| s.u[i] + 1e-3 * ((i as f64) * 0.37).sin()).collect();
            let mut f = vec![0.0; n];
            s.evaluate(&u, &mut f, None);
            for rayleigh in [true, false] {
                let mut w = Workspace::new(&s, 0);
                w.build_damping_pattern(&s);
                w.rayleigh_active = rayleigh;
                w.start_damping(&s);
                for (i, v) in w.vt.iter_mut().enumerate() {
                    *v = ((i as f64) * 1.3).cos() * 0.2;
                }
                w.damping_force(&s);
                let mut c = DMatrix::zeros(n, n);
                s.damping_matrix(rayleigh, &mut c);
                let expected = &c * nalgebra::DVector::from_column_slice(&w.vt);
                let scale = expected.amax();
                assert!(scale > 0.0);
                for i in 0..n {
                    assert!((w.cv[i] - expected[i]).abs() <= 1e-12 * scale, "{storeys} storeys {configuration} rayleigh {rayleigh}: dof {i}: {} vs {}", w.cv[i], expected[i]);
                }
            }
        });
    }
}
