//! Rocking-spectrum and overturning-map sweeps over a grid of dimensionless pulse parameters.
//!
//! Pure computation, one grid point at a time and no threads: the pipeline parallelises over
//! [`SweepGrid::points`] (rayon) and reassembles the results in the grid's fixed order.
//!
//! ## Axes (thesis §3.4–3.6, §4.2.2, §4.4.1, §5.4.3)
//! * **Frequency ratio** `ω_g/p`: pulse circular frequency over the *bare* frequency parameter of
//!   the model — `p = √(3g/(4R))` for the block (eq 3.2, the `ω_g/p` axis of Figs 3.13, 3.15–3.17
//!   and eq 3.33–3.36), `p_w = √(g/(R·m_ratio))` for the wall (eq 4.4, the `ω_g/p_w` axis of
//!   Figs 4.4 and 4.12). The inerter's reduced `p_σ` (eq 3.17, 4.28) is *not* used: the thesis
//!   compares configurations on the same axis, on which the inerter "translates the overturning
//!   regions to the lower frequency region" (§3.5). For the Ricker wavelet (eq 4.8) `ω_g = 2π/T_g`.
//! * **Amplitude ratio** `a_g / a_up`, where `a_up` is the model's uplift threshold
//!   ([`Model::uplift_threshold`]):
//!   - nonlinear block: `a_up = g·tanα` (eq 3.1), so the ratio is exactly the thesis'
//!     `a_g/(g tanα)` (axes of Figs 3.13, 3.15–3.17; the dimensionless-orientationless group of
//!     eq 3.34–3.36 is its inverse);
//!   - linearised block: `a_up = g·α` (the value at which eq 3.18 itself predicts uplift; the
//!     thesis' slender-block `a_g/(gα)` of Fig 3.14b);
//!   - wall: `a_up = (1 + P0/W)·g·tanα/m_ratio` (eq 4.21). Without prestress this is eq 4.7's
//!     `a_g·m_ratio/(g tanα)`; with it, the ratio is that group divided by `1 + P0/W`. Fig 4.12's
//!     `a_g = 9 g tanα/m_ratio` with `P0/W = 5` is amplitude ratio 1.5 ("1.5 times the amplitude
//!     required to trigger the rocking motion", §4.4.1).
//!
//!   - flexible oscillator (Ch. 5): its quasi-static threshold
//!     (`FlexibleOscillator::static_uplift_threshold`), the `a_g/(g tanα)` axis of Fig 5.11 if that
//!     threshold is `g tanα` (not re-checked here).
//!
//!   With this choice amplitude ratio ≤ 1 never uplifts the rigid block or the wall, whatever the
//!   formulation (tested); the flexible oscillator may, by dynamic amplification of its deformation.
//! * **Normalised demands** (§3.6 and §3.7.2: "the dimensionless peak rotation `θ_max/α`, and the
//!   dimensionless peak angular acceleration `θ̈_max/p²α`", the contour variables of Figs
//!   3.15–3.16, 3.17 and 4.12): `θ_max/α` and `θ̈_max/(p²α)` with the same bare `p` as the
//!   frequency axis. `θ̈_max` excludes the impulsive jump at impact (see [`crate::Response`]).
//!
//! ## Pulses and analysis window
//! * [`PulseKind::Sine`]: one cycle `a_g sin ω_g t` on `[0, T_g)`, `T_g = 2π/ω_g` ([`SinePulse`]).
//! * [`PulseKind::Cosine`]: one cycle `a_g cos ω_g t` on `[0, T_g)` ([`CosinePulse`]).
//! * [`PulseKind::Ricker`]: symmetric Ricker wavelet (eq 4.8) of peak `a_g`, centred at `1.5 T_g`
//!   ([`RickerWavelet::centred`]); its support is taken as `[0, 3 T_g]` (the tails beyond are below
//!   `10⁻⁸ a_g`).
//!
//! All pulses have positive amplitude (they first push the body towards `θ < 0`). The simulation
//! runs from rest over the pulse plus `free_time_periods` periods `2π/p` of free rocking
//! ([`SweepSettings::free_time_periods`], default [`DEFAULT_FREE_TIME_PERIODS`]), so that overturning
//! after impact (Region 2 of Fig 3.13) and peaks reached after the pulse are captured. Both the
//! pulse and the free time scale with `1/p`, so the sweep respects the self-similarity of
//! eq 3.34–3.36: two blocks with the same α, σ, restitution and grid point give the same
//! [`SweepResult`] (up to solver tolerance; the solver's `max_step` is in seconds and is the only
//! non-scaling setting).
//!
//! ## Grid order
//! [`SweepGrid::points`] is row-major with the amplitude ratio as the row (slow) index and the
//! frequency ratio as the column (fast) index: point `k = j·n_f + i` has frequency ratio `i` and
//! amplitude ratio `j`. This is the layout of a contour plot's `z` with `x = frequency_ratios` and
//! `y = amplitude_ratios` (as in the thesis figures: `ω_g/p` horizontal, `a_g/(g tanα)` vertical).

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, RockingError};
use crate::excitation::{CosinePulse, Excitation, RickerWavelet, SinePulse};
use crate::model::{InitialState, Model};
use crate::simulate::simulate;
use crate::solver::{SolveStatus, SolverSettings};

/// Default free-rocking time after the pulse, in periods `2π/p` of the model's bare frequency
/// parameter (an analysis choice; the thesis does not state its window).
pub const DEFAULT_FREE_TIME_PERIODS: f64 = 10.0;

/// Support of the Ricker wavelet used by the sweep, in `T_g`: centred at `1.5 T_g`, ends at `3 T_g`.
pub const RICKER_SUPPORT_PERIODS: f64 = 3.0;

/// Shape of the analytical pulse of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PulseKind {
    /// One-cycle sine pulse (thesis §3.5–3.6, Figs 3.13, 3.16, 3.17b).
    Sine,
    /// One-cycle cosine pulse (thesis §3.5–3.6, Figs 3.13, 3.15, 3.17a).
    Cosine,
    /// Symmetric Ricker wavelet, eq 4.8 (thesis §4.2.2, §4.4.1, Figs 4.4, 4.12).
    Ricker,
}

/// One point of a sweep grid: `ω_g/p` and `a_g/a_up` (see the [module documentation](self)).
/// Both finite and > 0 (validated by [`SweepPoint::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SweepPointRaw")]
pub struct SweepPoint {
    frequency_ratio: f64,
    amplitude_ratio: f64,
}

validated_serde!(SweepPoint, SweepPointRaw { frequency_ratio: f64, amplitude_ratio: f64 }, SweepPoint::new);

impl SweepPoint {
    /// A validated point: both ratios finite and > 0.
    pub fn new(frequency_ratio: f64, amplitude_ratio: f64) -> Result<Self, RockingError> {
        Ok(Self {
            frequency_ratio: positive("frequency_ratio", frequency_ratio)?,
            amplitude_ratio: positive("amplitude_ratio", amplitude_ratio)?,
        })
    }
    /// `ω_g/p`.
    pub fn frequency_ratio(&self) -> f64 {
        self.frequency_ratio
    }
    /// `a_g/a_up` (`a_g/(g tanα)` for the nonlinear block).
    pub fn amplitude_ratio(&self) -> f64 {
        self.amplitude_ratio
    }
}

/// A rectangular grid of frequency ratios (`ω_g/p`, columns) and amplitude ratios
/// (`a_g/a_up`, rows). Validated on construction: both axes non-empty, every value finite and
/// > 0, strictly increasing (so that the results can be contoured directly).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SweepGridRaw")]
pub struct SweepGrid {
    frequency_ratios: Vec<f64>,
    amplitude_ratios: Vec<f64>,
}

validated_serde!(SweepGrid, SweepGridRaw { frequency_ratios: Vec<f64>, amplitude_ratios: Vec<f64> }, SweepGrid::new);

fn validate_axis(name: &'static str, values: &[f64]) -> Result<(), RockingError> {
    if values.is_empty() {
        // "Number of values" out of range [1, ∞).
        return Err(RockingError::OutOfRange { name, value: 0.0, min: 1.0, max: f64::INFINITY });
    }
    let mut previous = 0.0;
    for &v in values {
        positive(name, v)?;
        if v <= previous {
            return Err(RockingError::OutOfRange { name, value: v, min: previous, max: f64::INFINITY });
        }
        previous = v;
    }
    Ok(())
}

fn axis_count(n: usize) -> Result<(), RockingError> {
    if n == 0 {
        return Err(RockingError::OutOfRange { name: "axis point count", value: 0.0, min: 1.0, max: f64::INFINITY });
    }
    Ok(())
}

impl SweepGrid {
    /// Validated grid. Errors: an empty axis (`OutOfRange` with value 0 = the count), a value
    /// that is not finite and > 0 (`NotPositive`), or not strictly increasing (`OutOfRange` with
    /// `min` = the previous value).
    pub fn new(frequency_ratios: Vec<f64>, amplitude_ratios: Vec<f64>) -> Result<Self, RockingError> {
        validate_axis("frequency_ratios", &frequency_ratios)?;
        validate_axis("amplitude_ratios", &amplitude_ratios)?;
        Ok(Self { frequency_ratios, amplitude_ratios })
    }
    /// `n` linearly spaced values from `start` to `end` inclusive (`n = 1` gives `[start]`; the
    /// last value is exactly `end`). `start`, `end` finite and > 0, `start < end` when `n > 1`.
    pub fn linear_axis(start: f64, end: f64, n: usize) -> Result<Vec<f64>, RockingError> {
        let (a, b) = (positive("start", start)?, positive("end", end)?);
        axis_count(n)?;
        if n == 1 {
            return Ok(vec![a]);
        }
        if b <= a {
            return Err(RockingError::OutOfRange { name: "end", value: b, min: a, max: f64::INFINITY });
        }
        let step = (b - a) / (n - 1) as f64;
        let mut v: Vec<f64> = (0..n).map(|k| a + step * k as f64).collect();
        v[n - 1] = b;
        Ok(v)
    }
    /// `n` logarithmically spaced values from `start` to `end` inclusive (`start·(end/start)^(k/(n−1))`;
    /// the first and last values are exactly `start` and `end`). Same validation as
    /// [`SweepGrid::linear_axis`].
    pub fn log_axis(start: f64, end: f64, n: usize) -> Result<Vec<f64>, RockingError> {
        let (a, b) = (positive("start", start)?, positive("end", end)?);
        axis_count(n)?;
        if n == 1 {
            return Ok(vec![a]);
        }
        if b <= a {
            return Err(RockingError::OutOfRange { name: "end", value: b, min: a, max: f64::INFINITY });
        }
        let (la, lb) = (a.ln(), b.ln());
        let mut v: Vec<f64> = (0..n).map(|k| (la + (lb - la) * k as f64 / (n - 1) as f64).exp()).collect();
        v[0] = a;
        v[n - 1] = b;
        Ok(v)
    }
    /// Frequency ratios `ω_g/p` (the x axis, fast index).
    pub fn frequency_ratios(&self) -> &[f64] {
        &self.frequency_ratios
    }
    /// Amplitude ratios `a_g/a_up` (the y axis, slow index).
    pub fn amplitude_ratios(&self) -> &[f64] {
        &self.amplitude_ratios
    }
    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.frequency_ratios.len() * self.amplitude_ratios.len()
    }
    /// Always `false` (both axes are non-empty); provided for API symmetry with [`Self::len`].
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Row-major index of (frequency index `i`, amplitude index `j`): `j·n_f + i`.
    pub fn index(&self, frequency_index: usize, amplitude_index: usize) -> usize {
        amplitude_index * self.frequency_ratios.len() + frequency_index
    }
    /// All points in row-major order: amplitude ratio outer (rows), frequency ratio inner
    /// (columns). Deterministic; `points()[grid.index(i, j)]` has `frequency_ratios[i]`,
    /// `amplitude_ratios[j]`.
    pub fn points(&self) -> Vec<SweepPoint> {
        let mut v = Vec::with_capacity(self.len());
        for &a in &self.amplitude_ratios {
            for &f in &self.frequency_ratios {
                v.push(SweepPoint { frequency_ratio: f, amplitude_ratio: a });
            }
        }
        v
    }
}

/// Settings of a sweep evaluation: solver settings and the free-rocking window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SweepSettingsRaw")]
pub struct SweepSettings {
    solver: SolverSettings,
    free_time_periods: f64,
}

validated_serde!(SweepSettings, SweepSettingsRaw { solver: SolverSettings, free_time_periods: f64 }, SweepSettings::new);

impl Default for SweepSettings {
    /// Default [`SolverSettings`] and [`DEFAULT_FREE_TIME_PERIODS`].
    fn default() -> Self {
        Self { solver: SolverSettings::default(), free_time_periods: DEFAULT_FREE_TIME_PERIODS }
    }
}

impl SweepSettings {
    /// Validated settings: `free_time_periods` finite and >= 0 (in periods `2π/p` after the pulse).
    pub fn new(solver: SolverSettings, free_time_periods: f64) -> Result<Self, RockingError> {
        Ok(Self { solver, free_time_periods: non_negative("free_time_periods", free_time_periods)? })
    }
    /// Solver settings.
    pub fn solver(&self) -> &SolverSettings {
        &self.solver
    }
    /// Free-rocking time after the pulse, in periods `2π/p`.
    pub fn free_time_periods(&self) -> f64 {
        self.free_time_periods
    }
}

/// Result of one grid point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepResult {
    /// `ω_g/p`.
    pub frequency_ratio: f64,
    /// `a_g/a_up` (`a_g/(g tanα)` for the nonlinear block).
    pub amplitude_ratio: f64,
    /// `|θ|` reached π/2 ([`crate::OVERTURNING_ROTATION`]).
    pub overturned: bool,
    /// The body left full contact.
    pub uplifted: bool,
    /// `θ_max/α` (§3.6, Figs 3.15–3.17, 4.12). For an overturned body it is `>= π/(2α)` and is
    /// not a demand (see [`SweepResult::spectrum_rotation`]).
    pub normalised_peak_rotation: f64,
    /// `θ̈_max/(p²α)` with the bare `p` (§3.7.2, Figs 3.15–3.17, 4.12).
    pub normalised_peak_acceleration: f64,
    /// Number of impacts at `θ = 0`.
    pub impacts: u64,
    /// Solver status (times in seconds).
    pub status: SolveStatus,
}

impl SweepResult {
    /// Whether the simulation reached the end of its window or overturned (i.e. did not stop on
    /// a step-budget or step-size failure).
    pub fn converged(&self) -> bool {
        matches!(self.status, SolveStatus::Completed | SolveStatus::Overturned { .. })
    }
    /// `θ_max/α` for a rocking spectrum: `NaN` (no data) if overturned or not converged.
    pub fn spectrum_rotation(&self) -> f64 {
        if self.overturned || !self.converged() {
            f64::NAN
        } else {
            self.normalised_peak_rotation
        }
    }
    /// `θ̈_max/(p²α)` for a rocking spectrum: `NaN` (no data) if overturned or not converged.
    pub fn spectrum_acceleration(&self) -> f64 {
        if self.overturned || !self.converged() {
            f64::NAN
        } else {
            self.normalised_peak_acceleration
        }
    }
    /// Overturning-map value: 1 overturned, 0 safe, `NaN` if the simulation neither completed nor
    /// overturned.
    pub fn overturning_indicator(&self) -> f64 {
        match self.status {
            SolveStatus::Overturned { .. } => 1.0,
            SolveStatus::Completed => 0.0,
            _ => f64::NAN,
        }
    }
}

/// Bare frequency parameter `p` (block, eq 3.2) or `p_w` (wall, eq 4.4), rad/s.
pub fn frequency_parameter(model: &Model) -> f64 {
    model.frequency_parameter()
}

/// Slenderness α (rad).
pub fn slenderness(model: &Model) -> f64 {
    model.slenderness()
}

/// The pulse of `kind` at `point` for `model`: `ω_g = (ω_g/p)·p`, `a_g = (a_g/a_up)·a_up` with
/// `a_up` = [`Model::uplift_threshold`], analysed over the pulse (`T_g`, or `3 T_g` for the Ricker
/// wavelet) plus `free_time_periods·2π/p`.
///
/// Errors only if a derived value overflows (e.g. a ratio near `f64::MAX`) or `free_time_periods`
/// is negative or not finite.
pub fn excitation_for(model: &Model, kind: PulseKind, point: &SweepPoint, free_time_periods: f64) -> Result<Box<dyn Excitation>, RockingError> {
    let free_time_periods = non_negative("free_time_periods", free_time_periods)?;
    let p = frequency_parameter(model);
    let omega = positive("circular_frequency", point.frequency_ratio * p)?;
    let amplitude = positive("amplitude", point.amplitude_ratio * model.uplift_threshold())?;
    let tg = 2.0 * std::f64::consts::PI / omega;
    let free = free_time_periods * 2.0 * std::f64::consts::PI / p;
    Ok(match kind {
        PulseKind::Sine => Box::new(SinePulse::new(amplitude, omega, positive("duration", tg + free)?)?),
        PulseKind::Cosine => Box::new(CosinePulse::new(amplitude, omega, positive("duration", tg + free)?)?),
        PulseKind::Ricker => Box::new(RickerWavelet::centred(amplitude, omega, positive("duration", RICKER_SUPPORT_PERIODS * tg + free)?)?),
    })
}

/// Simulates `model` from rest under the pulse of `kind` at `point` ([`excitation_for`]) and
/// returns the normalised demands. Non-convergence is reported in [`SweepResult::status`]; an
/// error only as for [`excitation_for`].
pub fn evaluate(model: &Model, kind: PulseKind, point: &SweepPoint, settings: &SweepSettings) -> Result<SweepResult, RockingError> {
    let excitation = excitation_for(model, kind, point, settings.free_time_periods)?;
    let sim = simulate(model, excitation.as_ref(), &InitialState::at_rest(), &settings.solver, false);
    let r = sim.response;
    let p = frequency_parameter(model);
    let alpha = slenderness(model);
    Ok(SweepResult {
        frequency_ratio: point.frequency_ratio,
        amplitude_ratio: point.amplitude_ratio,
        overturned: r.overturned,
        uplifted: r.uplifted,
        normalised_peak_rotation: r.peak_rotation_rad / alpha,
        normalised_peak_acceleration: r.peak_angular_acceleration_rad_s2 / (p * p * alpha),
        impacts: r.impacts,
        status: r.status,
    })
}

/// Evaluates every point of `grid` serially, in [`SweepGrid::points`] order (a convenience for
/// tests and small grids; the pipeline parallelises [`evaluate`] itself).
pub fn evaluate_grid(model: &Model, kind: PulseKind, grid: &SweepGrid, settings: &SweepSettings) -> Result<Vec<SweepResult>, RockingError> {
    grid.points().iter().map(|pt| evaluate(model, kind, pt, settings)).collect()
}
