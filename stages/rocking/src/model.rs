//! Types shared by the rocking models, the [`Model`] enum and the internal single-degree-of-freedom
//! interface the simulation driver solves.

use serde::{Deserialize, Serialize};

use crate::block::RigidBlock;
use crate::error::{finite, non_negative, RockingError};
use crate::flexible::FlexibleOscillator;
use crate::wall::PostTensionedWall;

/// Standard acceleration of gravity (m/s²), used throughout.
pub const GRAVITY: f64 = 9.80665;

/// Rotation at which a body is declared overturned: `|θ| >= π/2` (the centre of mass can no longer
/// return for any model in this crate; stocky 20° blocks do survive `θ = 2α`, so `θ >= α` is not
/// used). See the spec README, "Choices any implementation must state".
pub const OVERTURNING_ROTATION: f64 = std::f64::consts::FRAC_PI_2;

/// Inerter arrangement (thesis §3.2.2–3.3.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum InerterConfiguration {
    /// No inerter (σ = 0).
    #[default]
    None,
    /// A single inerter, always engaged: it both resists and drives the motion (eq 3.13–3.19).
    Single {
        /// Apparent mass ratio σ = m_r/m (block) or m_r/m_sis (wall); σ >= 0.
        apparent_mass_ratio: f64,
    },
    /// A pair of parallel clutched inerters (eq 3.11): the inertance acts only while the relative
    /// motion of the terminal is speeding up, `ü/u̇ > 0`, i.e. `θ̇·θ̈ > 0`.
    ClutchedPair {
        /// Apparent mass ratio σ of the engaged device.
        apparent_mass_ratio: f64,
    },
}

impl InerterConfiguration {
    /// σ (0 for [`InerterConfiguration::None`]).
    pub fn apparent_mass_ratio(&self) -> f64 {
        match *self {
            Self::None => 0.0,
            Self::Single { apparent_mass_ratio } | Self::ClutchedPair { apparent_mass_ratio } => apparent_mass_ratio,
        }
    }
    /// Whether a clutch switches the inertance on and off (and σ > 0).
    pub fn is_clutched(&self) -> bool {
        matches!(self, Self::ClutchedPair { apparent_mass_ratio } if *apparent_mass_ratio > 0.0)
    }
    pub(crate) fn validate(self) -> Result<Self, RockingError> {
        non_negative("apparent_mass_ratio", self.apparent_mass_ratio())?;
        Ok(self)
    }
}

/// Full nonlinear or linearised (slender-body, small `α − θ`) equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Formulation {
    /// Eq 3.16–3.17 (block), eq 4.27–4.28 (wall).
    #[default]
    Nonlinear,
    /// Eq 3.18–3.19 (block), eq 4.29–4.30 (wall).
    Linearised,
}

/// How a restitution coefficient `r` maps the pre-impact angular velocity to the post-impact one.
///
/// The thesis defines `r` as a kinetic-energy ratio (eq 3.3, 3.28) but quotes unsquared values
/// (Fig 3.8); the given `r = 0.85` of Ch. 4 is ambiguous (spec README). Applies to a *given*
/// coefficient only: Housner's eq 3.4 and the inerter's eq 3.29 are energy ratios by construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RestitutionConvention {
    /// `r = (θ̇₂/θ̇₁)²`, so `θ̇₂ = √r·θ̇₁` (eq 3.3; the default).
    #[default]
    EnergyRatio,
    /// `r = θ̇₂/θ̇₁`.
    VelocityRatio,
}

impl RestitutionConvention {
    /// The velocity factor `θ̇₂/θ̇₁` for a coefficient `r` read in this convention.
    pub fn velocity_factor(&self, r: f64) -> f64 {
        match self {
            Self::EnergyRatio => r.sqrt(),
            Self::VelocityRatio => r,
        }
    }
}

/// Initial state of a simulation: rotation θ₀ (rad, `|θ₀| < π/2`) and angular velocity θ̇₀ (rad/s).
/// Both zero means "at rest in full contact". The flexible oscillator also reads an initial column
/// deformation `u₀` (m) and rate `u̇₀` (m/s) (default 0; ignored by the rigid models).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(try_from = "InitialStateRaw")]
pub struct InitialState {
    rotation_rad: f64,
    angular_velocity_rad_s: f64,
    #[serde(skip_serializing_if = "is_zero")]
    deformation_m: f64,
    #[serde(skip_serializing_if = "is_zero")]
    deformation_velocity_m_s: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

#[derive(Deserialize)]
struct InitialStateRaw {
    rotation_rad: f64,
    angular_velocity_rad_s: f64,
    #[serde(default)]
    deformation_m: f64,
    #[serde(default)]
    deformation_velocity_m_s: f64,
}

impl TryFrom<InitialStateRaw> for InitialState {
    type Error = RockingError;
    fn try_from(r: InitialStateRaw) -> Result<Self, Self::Error> {
        InitialState::new(r.rotation_rad, r.angular_velocity_rad_s)?.with_deformation(r.deformation_m, r.deformation_velocity_m_s)
    }
}

impl InitialState {
    /// Validated initial state.
    pub fn new(rotation_rad: f64, angular_velocity_rad_s: f64) -> Result<Self, RockingError> {
        let rotation_rad = finite("rotation_rad", rotation_rad)?;
        if rotation_rad.abs() >= OVERTURNING_ROTATION {
            return Err(RockingError::OutOfRange {
                name: "rotation_rad",
                value: rotation_rad,
                min: -OVERTURNING_ROTATION,
                max: OVERTURNING_ROTATION,
            });
        }
        Ok(Self {
            rotation_rad,
            angular_velocity_rad_s: finite("angular_velocity_rad_s", angular_velocity_rad_s)?,
            deformation_m: 0.0,
            deformation_velocity_m_s: 0.0,
        })
    }
    /// Sets the flexible oscillator's initial deformation `u₀` (m) and rate `u̇₀` (m/s), both finite.
    pub fn with_deformation(mut self, deformation_m: f64, deformation_velocity_m_s: f64) -> Result<Self, RockingError> {
        self.deformation_m = finite("deformation_m", deformation_m)?;
        self.deformation_velocity_m_s = finite("deformation_velocity_m_s", deformation_velocity_m_s)?;
        Ok(self)
    }
    /// u₀ (m), flexible oscillator only.
    pub fn deformation_m(&self) -> f64 {
        self.deformation_m
    }
    /// u̇₀ (m/s), flexible oscillator only.
    pub fn deformation_velocity_m_s(&self) -> f64 {
        self.deformation_velocity_m_s
    }
    /// At rest in full contact.
    pub fn at_rest() -> Self {
        Self::default()
    }
    /// Released from rest at rotation θ₀ (rad).
    pub fn released_from(rotation_rad: f64) -> Result<Self, RockingError> {
        Self::new(rotation_rad, 0.0)
    }
    /// θ₀ (rad).
    pub fn rotation_rad(&self) -> f64 {
        self.rotation_rad
    }
    /// θ̇₀ (rad/s).
    pub fn angular_velocity_rad_s(&self) -> f64 {
        self.angular_velocity_rad_s
    }
}

/// A rocking model the simulation driver can run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case")]
pub enum Model {
    /// Rigid rectangular block (thesis Ch. 3).
    RigidBlock(RigidBlock),
    /// Post-tensioned rigid rocking wall (thesis Ch. 4).
    PostTensionedWall(PostTensionedWall),
    /// Flexible rocking oscillator (thesis Ch. 5, §5.2–5.3).
    FlexibleOscillator(FlexibleOscillator),
}

impl From<FlexibleOscillator> for Model {
    fn from(o: FlexibleOscillator) -> Self {
        Model::FlexibleOscillator(o)
    }
}

impl From<RigidBlock> for Model {
    fn from(b: RigidBlock) -> Self {
        Model::RigidBlock(b)
    }
}

impl From<PostTensionedWall> for Model {
    fn from(w: PostTensionedWall) -> Self {
        Model::PostTensionedWall(w)
    }
}

impl Model {
    /// Ground acceleration magnitude (m/s²) above which the body uplifts from rest. For the
    /// flexible oscillator, the quasi-static value [`FlexibleOscillator::static_uplift_threshold`]
    /// (its uplift is decided by the deformation criterion of eq 5.5, not by `|ü_g|`).
    pub fn uplift_threshold(&self) -> f64 {
        self.sdof().uplift_threshold()
    }
    /// The single-degree-of-freedom interface. For the flexible oscillator it is its rigid limit
    /// (a point-mass block, used only for parameter queries: p, α, threshold); the simulation of
    /// the flexible model never goes through it.
    /// Bare frequency parameter p (rad/s): `√(3g/4R)` for a block (eq 3.2), `p_w` for a wall
    /// (eq 4.4), `√(g/R₀)` for the flexible oscillator (eq 5.60).
    pub fn frequency_parameter(&self) -> f64 {
        self.sdof().frequency_parameter()
    }

    /// Slenderness α (rad).
    pub fn slenderness(&self) -> f64 {
        self.sdof().slenderness()
    }

    /// Half-diagonal R (m) (R₀ for the flexible oscillator).
    pub fn half_diagonal(&self) -> f64 {
        match self {
            Model::RigidBlock(b) => b.parameters().half_diagonal,
            Model::PostTensionedWall(w) => w.parameters().half_diagonal,
            Model::FlexibleOscillator(o) => o.half_diagonal(),
        }
    }

    pub(crate) fn sdof(&self) -> &dyn SdofRocking {
        match self {
            Model::RigidBlock(b) => b,
            Model::PostTensionedWall(w) => w,
            Model::FlexibleOscillator(o) => o,
        }
    }
}

/// The interface of a single-degree-of-freedom rocking model with state `(θ, θ̇)`, pivot side
/// `s = sgn θ` and clutch state `engaged`; its equation of motion has the form
/// `θ̈ = k(θ, s, engaged)·Q(θ, a_g, s)` with `k > 0`.
pub(crate) trait SdofRocking {
    /// Uplift threshold on `|a_g|` (m/s²).
    fn uplift_threshold(&self) -> f64;
    /// Bare frequency parameter p (rad/s), used for non-dimensional criteria.
    fn frequency_parameter(&self) -> f64;
    /// Slenderness α (rad).
    fn slenderness(&self) -> f64;
    /// Generalised load `Q` (dimensionless).
    fn load(&self, theta: f64, ag: f64, side: f64) -> f64;
    /// Positive factor `k` (rad/s²).
    fn stiffness_factor(&self, theta: f64, side: f64, engaged: bool) -> f64;
    /// Inerter configuration.
    fn inerter(&self) -> InerterConfiguration;
    /// `θ̇₂/θ̇₁` at an impact with the clutch `engaged` just before it.
    fn impact_velocity_factor(&self, engaged: bool) -> f64;
    /// Inerter force per unit mass (m/s²), signed.
    fn inerter_force_per_mass(&self, theta: f64, angular_acceleration: f64, side: f64, engaged: bool) -> f64;
    /// Base shear per unit weight while rocking, if the model defines one.
    fn base_shear_rocking(&self, theta: f64) -> Option<f64>;
    /// Base shear per unit weight while at rest under `a_g`, if the model defines one.
    fn base_shear_at_rest(&self, ag: f64) -> Option<f64>;

    fn angular_acceleration(&self, theta: f64, ag: f64, side: f64, engaged: bool) -> f64 {
        self.stiffness_factor(theta, side, engaged) * self.load(theta, ag, side)
    }
}
