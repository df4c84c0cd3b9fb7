//! Uniform simulation results.

use serde::{Deserialize, Serialize};

use crate::solver::{SolveStats, SolveStatus};

/// Peak demands of one simulation, uniform across models (fields a model does not define are `None`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// How the simulation ended.
    pub status: SolveStatus,
    /// Integration statistics.
    pub stats: SolveStats,
    /// The body left full contact at least once (or started rotated/moving).
    pub uplifted: bool,
    /// `|θ|` reached [`crate::OVERTURNING_ROTATION`].
    pub overturned: bool,
    /// Peak `|θ|` (rad), located at `θ̇ = 0` on the dense output.
    pub peak_rotation_rad: f64,
    /// Peak `|θ̇|` (rad/s).
    pub peak_angular_velocity_rad_s: f64,
    /// Peak `|θ̈|` (rad/s²) between impacts (the impulsive velocity jump at impact is excluded, as
    /// in thesis §3.3.3); sampled at step ends and three interior points per step, refined by
    /// golden-section search when an interior sample is the largest.
    pub peak_angular_acceleration_rad_s2: f64,
    /// Number of impacts at `θ = 0`.
    pub impacts: u64,
    /// Peak `|F_r|` of the inerter per unit mass (N/kg = m/s²): per unit block mass `m` for the
    /// block (`F_r/m = σRθ̈cosφ`, eq 3.13), per unit seismic mass `m_sis` for the wall (eq 4.25).
    /// Multiply by `m_ratio/g` for the wall's `F_r/W` of Fig 4.13b. Flexible oscillator:
    /// `|σẌ|` per unit mass `m` (eq 5.43). 0 without inerter.
    pub peak_inerter_force: f64,
    /// Wall only: peak base shear per unit weight, `V_b/W = M_r(θ)/(W·R)` (eq 4.31) while rocking,
    /// and the overturning-moment demand `m_ratio·|ü_g|·cosα/g` while in full contact.
    pub peak_base_shear: Option<f64>,
    /// Flexible oscillator only: peak `|u|`, elastic deformation of the column (m).
    pub peak_deformation_m: Option<f64>,
    /// Flexible oscillator only: peak total drift `max|X|/H`, where `X` is the relative horizontal
    /// displacement of the mass (eq 5.2; `X ≈ u + Hθ` for small θ), the `x/H` of Fig 5.6.
    pub peak_drift: Option<f64>,
    /// Flexible oscillator only: peak absolute horizontal acceleration of the mass `|Ẍ + ü_g|/g`.
    pub peak_abs_acceleration_g: Option<f64>,
    /// Time at which the simulation ended (s).
    pub end_time_s: f64,
}

/// Kind of a located event.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum EventKind {
    /// Uplift from full contact (threshold crossing of `|a_g|`).
    Uplift,
    /// Impact at `θ = 0`.
    Impact,
    /// Clutch engaged (inertance switched on).
    ClutchEngaged,
    /// Clutch released (inertance switched off).
    ClutchReleased,
    /// Set to rest by the at-rest criterion after an impact.
    SetToRest,
    /// Overturned.
    Overturned,
}

/// One located event.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EventRecord {
    /// Time (s).
    pub t: f64,
    /// Kind.
    pub kind: EventKind,
    /// θ̇ just before (rad/s).
    pub angular_velocity_before: f64,
    /// θ̇ just after (rad/s).
    pub angular_velocity_after: f64,
}

/// Time history, recorded at every accepted step end and at every event (both sides of a jump).
/// For the flexible oscillator `angular_acceleration` is 0 in full contact, `inerter_force` is
/// `σ_e Ẍ`, and `deformation`/`deformation_velocity` hold `u`, `u̇`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    /// Time (s).
    pub t: Vec<f64>,
    /// θ (rad).
    pub rotation: Vec<f64>,
    /// θ̇ (rad/s).
    pub angular_velocity: Vec<f64>,
    /// θ̈ (rad/s²).
    pub angular_acceleration: Vec<f64>,
    /// Inerter force per unit mass (m/s²), signed.
    pub inerter_force: Vec<f64>,
    /// Flexible oscillator only (empty otherwise): column deformation `u` (m).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub deformation: Vec<f64>,
    /// Flexible oscillator only (empty otherwise): deformation rate `u̇` (m/s).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub deformation_velocity: Vec<f64>,
    /// Located events in order.
    pub events: Vec<EventRecord>,
}

impl History {
    pub(crate) fn push(&mut self, t: f64, rotation: f64, angular_velocity: f64, angular_acceleration: f64, inerter_force: f64) {
        self.t.push(t);
        self.rotation.push(rotation);
        self.angular_velocity.push(angular_velocity);
        self.angular_acceleration.push(angular_acceleration);
        self.inerter_force.push(inerter_force);
    }
}

/// Result of [`crate::simulate()`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulation {
    /// Peak demands.
    pub response: Response,
    /// Time history, if requested.
    pub history: Option<History>,
}
