//! Solver settings, status and statistics, and the hybrid-system interface the integrators solve.
//!
//! A *hybrid system* is a smooth ODE `y' = f(t, y)` plus a set of scalar event functions `g_i(t, y)`.
//! The integrator ([`crate::dopri5::DormandPrince5`]) advances the ODE until the end time or until
//! the first event function changes sign in its prescribed direction; the crossing is located by
//! root finding on the dense output (not by step-size luck), and control returns to the caller,
//! which applies the jump (impact, clutch switch, …) and restarts.

use serde::{Deserialize, Serialize};

use crate::error::{positive, RockingError};

/// Maximum number of event functions a hybrid system may expose.
pub const MAX_EVENTS: usize = 8;

/// A smooth ODE with event functions, of fixed dimension `N`.
pub trait HybridSystem<const N: usize> {
    /// Evaluates `dydt = f(t, y)`.
    fn derivatives(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]);
    /// Number of event functions (at most [`MAX_EVENTS`]).
    fn event_count(&self) -> usize;
    /// Evaluates the event functions `g_i(t, y)` into `values[..event_count()]`.
    fn events(&self, t: f64, y: &[f64; N], values: &mut [f64]);
    /// Which sign changes of event `index` stop the integration.
    fn event_direction(&self, index: usize) -> EventDirection;
    /// Reference sign of event `index` at the segment start, given its value there. The default is
    /// the sign of the value (0 = no reference yet: the event cannot trigger until the function
    /// takes a non-zero value). A system whose segment starts exactly on a surface it is known to
    /// leave in a given direction (e.g. `θ = 0` just after an impact) returns that direction, so
    /// that an immediate return is still detected.
    fn initial_event_sign(&self, index: usize, value: f64) -> f64 {
        let _ = index;
        sign(value)
    }
}

/// Sign change of an event function that counts as an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum EventDirection {
    /// From `g > 0` to `g <= 0`.
    Falling,
    /// From `g < 0` to `g >= 0`.
    Rising,
    /// Any strict sign change.
    Either,
}

/// Integrator settings, validated on construction.
///
/// * `rtol`, `atol`: relative and absolute local error tolerances (per component, mixed norm
///   `atol + rtol·|y|`; `y = (θ [rad], θ̇ [rad/s])` for the rocking models).
/// * `max_step`: largest step (s).
/// * `max_steps`: largest number of attempted steps (accepted + rejected) over a whole simulation.
/// * `event_tol`: relative time precision of event location: the bracket around a crossing is
///   shrunk to `event_tol·max(|t|, 1 s)` (plus a few ulps), or until the event function is exactly 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SolverSettingsRaw")]
pub struct SolverSettings {
    rtol: f64,
    atol: f64,
    max_step: f64,
    max_steps: u64,
    event_tol: f64,
}

validated_serde!(SolverSettings, SolverSettingsRaw { rtol: f64, atol: f64, max_step: f64, max_steps: u64, event_tol: f64 }, SolverSettings::new);

impl Default for SolverSettings {
    /// `rtol = 1e-9`, `atol = 1e-12`, `max_step = 0.05 s`, `max_steps = 2 000 000`, `event_tol = 1e-15`.
    fn default() -> Self {
        Self { rtol: 1e-9, atol: 1e-12, max_step: 0.05, max_steps: 2_000_000, event_tol: 1e-15 }
    }
}

impl SolverSettings {
    /// Validated settings: `rtol`, `atol`, `max_step`, `event_tol` finite and > 0 (`rtol >= 1e-14`),
    /// `max_steps >= 1`. `max_step` may be `+∞`.
    pub fn new(rtol: f64, atol: f64, max_step: f64, max_steps: u64, event_tol: f64) -> Result<Self, RockingError> {
        let rtol = positive("rtol", rtol)?;
        if rtol < 1e-14 {
            return Err(RockingError::OutOfRange { name: "rtol", value: rtol, min: 1e-14, max: 1.0 });
        }
        let atol = positive("atol", atol)?;
        if max_step.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(RockingError::NotPositive { name: "max_step", value: max_step });
        }
        if max_steps == 0 {
            return Err(RockingError::ZeroMaxSteps { value: max_steps });
        }
        let event_tol = positive("event_tol", event_tol)?;
        Ok(Self { rtol, atol, max_step, max_steps, event_tol })
    }
    /// Default settings with the given tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Result<Self, RockingError> {
        let d = Self::default();
        Self::new(rtol, atol, d.max_step, d.max_steps, d.event_tol)
    }
    /// Relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }
    /// Absolute tolerance.
    pub fn atol(&self) -> f64 {
        self.atol
    }
    /// Largest step (s).
    pub fn max_step(&self) -> f64 {
        self.max_step
    }
    /// Largest number of attempted steps per simulation.
    pub fn max_steps(&self) -> u64 {
        self.max_steps
    }
    /// Relative time precision of event location.
    pub fn event_tol(&self) -> f64 {
        self.event_tol
    }
}

/// How a simulation ended. Never an error: non-convergence is a status.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum SolveStatus {
    /// Reached the end of the excitation's duration.
    Completed,
    /// `|θ|` reached the overturning rotation at time `t` (s).
    Overturned {
        /// Time of overturning (s).
        t: f64,
    },
    /// The step budget [`SolverSettings::max_steps`] was exhausted at time `t`.
    MaxStepsExceeded {
        /// Time reached (s).
        t: f64,
        /// Attempted steps.
        steps: u64,
    },
    /// The step size fell below the floating-point resolution of `t`.
    StepSizeUnderflow {
        /// Time reached (s).
        t: f64,
    },
}

/// Integration statistics of one simulation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SolveStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Impacts at `θ = 0`.
    pub impacts: u64,
    /// Located events of any kind (uplift, impact, clutch switch, rest, overturning).
    pub events: u64,
}

/// The sign of `x` with `sign(0) = 0` (unlike `f64::signum`): the side of an event surface.
pub(crate) fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
