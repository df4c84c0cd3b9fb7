//! Rigid rectangular rocking block with an optional inerter (thesis Ch. 3, eq 3.1–3.29).

use serde::{Deserialize, Serialize};

use crate::error::{in_range, positive, RockingError};
use crate::model::{Formulation, InerterConfiguration, RestitutionConvention, SdofRocking, GRAVITY};

/// Coefficient of restitution of the block at impact on `θ = 0`.
///
/// The default is the thesis' `r_σ` of eq 3.29 ([`BlockRestitution::InerterCorrected`]), which is
/// Housner's eq 3.4 for a bare block (σ = 0) bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", content = "value", rename_all = "snake_case")]
pub enum BlockRestitution {
    /// Housner's `r = (1 − 3/2·sin²α)²` (eq 3.4), an energy ratio: `θ̇₂ = (1 − 3/2·sin²α)·θ̇₁`
    /// whatever the convention (it follows from conservation of angular momentum). Ignores the
    /// inerter.
    Housner,
    /// The inerter-corrected `r_σ` of eq 3.29 (energy ratio by construction; the thesis' choice,
    /// default); equals Housner's for σ = 0. As in eq 3.29, a clutched pair uses `r_σ` with its σ
    /// at every impact, whatever the clutch state just before it.
    #[default]
    InerterCorrected,
    /// A documented alternative to eq 3.29 for a clutched pair (not the thesis'): `r_σ` if the
    /// clutch is engaged just before impact and Housner's `r` otherwise, on the argument that a
    /// disengaged flywheel exchanges no momentum with the block. Same as
    /// [`BlockRestitution::InerterCorrected`] for a single inerter or a bare block.
    InerterCorrectedIfEngaged,
    /// A given coefficient `r ∈ (0, 1]`, read according to the block's [`RestitutionConvention`].
    Coefficient(f64),
}

/// Parameters of a [`RigidBlock`] (plain data; validated by [`RigidBlock::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigidBlockParameters {
    /// Slenderness α (rad), `0 < α < π/2`: `tan α = b/h`.
    pub slenderness: f64,
    /// Half-diagonal R (m), > 0; the frequency parameter is `p = √(3g/(4R))`.
    pub half_diagonal: f64,
    /// Inerter arrangement (apparent mass ratio σ = m_r/m).
    pub inerter: InerterConfiguration,
    /// Nonlinear (eq 3.16–3.17) or linearised (eq 3.18–3.19) equations.
    pub formulation: Formulation,
    /// Restitution model at impact.
    pub restitution: BlockRestitution,
    /// Reading of a given restitution coefficient.
    pub restitution_convention: RestitutionConvention,
}

impl RigidBlockParameters {
    /// A bare nonlinear block with the thesis' restitution `r_σ` (eq 3.29; Housner's eq 3.4 while
    /// bare).
    pub fn new(slenderness: f64, half_diagonal: f64) -> Self {
        Self {
            slenderness,
            half_diagonal,
            inerter: InerterConfiguration::None,
            formulation: Formulation::Nonlinear,
            restitution: BlockRestitution::InerterCorrected,
            restitution_convention: RestitutionConvention::EnergyRatio,
        }
    }
    /// A bare nonlinear block of frequency parameter `p` (rad/s): `R = 3g/(4p²)`.
    pub fn from_frequency_parameter(slenderness: f64, frequency_parameter: f64) -> Self {
        Self::new(slenderness, 3.0 * GRAVITY / (4.0 * frequency_parameter * frequency_parameter))
    }
    /// Sets the inerter.
    pub fn with_inerter(mut self, inerter: InerterConfiguration) -> Self {
        self.inerter = inerter;
        self
    }
    /// Sets the formulation.
    pub fn with_formulation(mut self, formulation: Formulation) -> Self {
        self.formulation = formulation;
        self
    }
    /// Sets the restitution model and convention.
    pub fn with_restitution(mut self, restitution: BlockRestitution, convention: RestitutionConvention) -> Self {
        self.restitution = restitution;
        self.restitution_convention = convention;
        self
    }
}

/// A validated rigid rectangular block.
///
/// Equation of motion while rocking about the corner `sgn θ` (eq 3.16–3.17, with `φ = α·sgnθ − θ`):
/// `θ̈ = −p_σ²(φ)·(sin φ + (ü_g/g)·cos φ)`, `p_σ² = 3g/(R(4 + 3σ_e cos²φ))`, where `σ_e = σ` while the
/// inerter is engaged and 0 otherwise. Linearised (eq 3.18–3.19): `θ̈ = −p_σ²(α·sgnθ − θ + ü_g/g)`,
/// `p_σ² = 3g/(R(4 + 3σ_e))`. The inerter's centripetal term is neglected, as in the thesis (eq 3.12).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RigidBlockParameters", into = "RigidBlockParameters")]
pub struct RigidBlock {
    params: RigidBlockParameters,
    p2: f64,
}

impl From<RigidBlock> for RigidBlockParameters {
    fn from(b: RigidBlock) -> Self {
        b.params
    }
}

impl TryFrom<RigidBlockParameters> for RigidBlock {
    type Error = RockingError;
    fn try_from(p: RigidBlockParameters) -> Result<Self, Self::Error> {
        RigidBlock::new(p)
    }
}

impl RigidBlock {
    /// Validates the parameters: `0 < α < π/2` (open), `R > 0`, `σ >= 0`, a given `r ∈ (0, 1]`.
    pub fn new(params: RigidBlockParameters) -> Result<Self, RockingError> {
        let alpha = in_range("slenderness", params.slenderness, 0.0, std::f64::consts::FRAC_PI_2)?;
        if alpha == 0.0 || alpha == std::f64::consts::FRAC_PI_2 {
            return Err(RockingError::OutOfRange { name: "slenderness", value: alpha, min: 0.0, max: std::f64::consts::FRAC_PI_2 });
        }
        let r = positive("half_diagonal", params.half_diagonal)?;
        params.inerter.validate()?;
        if let BlockRestitution::Coefficient(c) = params.restitution {
            positive("restitution", c)?;
            in_range("restitution", c, 0.0, 1.0)?;
        }
        Ok(Self { params, p2: 3.0 * GRAVITY / (4.0 * r) })
    }
    /// The parameters.
    pub fn parameters(&self) -> &RigidBlockParameters {
        &self.params
    }
    /// Slenderness α (rad).
    pub fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    /// Frequency parameter p = √(3g/(4R)) (rad/s) of the bare block.
    pub fn frequency_parameter(&self) -> f64 {
        self.p2.sqrt()
    }
    /// Apparent mass ratio σ.
    pub fn apparent_mass_ratio(&self) -> f64 {
        self.params.inerter.apparent_mass_ratio()
    }
    /// Linearised reduced frequency parameter `p_σ = √(3g/(R(4 + 3σ)))` (eq 3.19).
    pub fn reduced_frequency_parameter(&self) -> f64 {
        (self.p2 * (4.0 / (4.0 + 3.0 * self.apparent_mass_ratio()))).sqrt()
    }
    /// Housner's energy-ratio restitution `r = (1 − 3/2·sin²α)²` (eq 3.4).
    pub fn housner_restitution(&self) -> f64 {
        inerter_restitution(self.params.slenderness, 0.0)
    }
    /// Inerter-corrected energy-ratio restitution `r_σ` (eq 3.29).
    pub fn inerter_restitution(&self) -> f64 {
        inerter_restitution(self.params.slenderness, self.apparent_mass_ratio())
    }
    /// Uplift threshold on `|ü_g|` (m/s²): `g·tanα` (eq 3.1) for the nonlinear equations; `g·α`
    /// for the linearised ones (the value at which eq 3.18 itself predicts `θ̈ ≠ 0` at `θ = 0`).
    /// The inerter does not change it: it carries no force before uplift (§3.3.1).
    pub fn uplift_threshold(&self) -> f64 {
        match self.params.formulation {
            Formulation::Nonlinear => GRAVITY * self.params.slenderness.tan(),
            Formulation::Linearised => GRAVITY * self.params.slenderness,
        }
    }
    /// Mechanical energy per unit `m·g·R`, measured from the upright rest position, with the inerter
    /// (if `engaged`) storing `½·m_r·(Rθ̇cosφ)²`:
    /// nonlinear `E = (4/3 + σ_e cos²φ)·Rθ̇²/(2g) + cos(α − |θ|) − cos α`;
    /// linearised `E = (4/3 + σ_e)·Rθ̇²/(2g) + α|θ| − θ²/2`.
    ///
    /// Conserved with `r = 1` and no forcing for the bare block and for the linearised block with a
    /// single inerter. With a nonlinear single inerter it is *not* exactly conserved, because the
    /// thesis' equation of motion neglects the centripetal term `m_r R²cosφ sinφ θ̇²`.
    pub fn energy(&self, rotation: f64, angular_velocity: f64, engaged: bool) -> f64 {
        let alpha = self.params.slenderness;
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let r = self.params.half_diagonal;
        let a = rotation.abs();
        match self.params.formulation {
            Formulation::Nonlinear => {
                let c = (alpha - a).cos();
                (4.0 / 3.0 + sigma * c * c) * r * angular_velocity * angular_velocity / (2.0 * GRAVITY) + c - alpha.cos()
            }
            Formulation::Linearised => {
                (4.0 / 3.0 + sigma) * r * angular_velocity * angular_velocity / (2.0 * GRAVITY) + alpha * a - 0.5 * a * a
            }
        }
    }
}

/// Eq 3.29: `r_σ = ((1 − 3/2 sin²α + 3/4 σ cos²α)/(1 + 3/4 σ cos²α))²`; eq 3.4 for σ = 0.
pub fn inerter_restitution(slenderness: f64, apparent_mass_ratio: f64) -> f64 {
    let v = inerter_velocity_factor(slenderness, apparent_mass_ratio);
    v * v
}

fn inerter_velocity_factor(alpha: f64, sigma: f64) -> f64 {
    let s = alpha.sin();
    let c = alpha.cos();
    let q = 0.75 * sigma * c * c;
    (1.0 - 1.5 * s * s + q) / (1.0 + q)
}

impl SdofRocking for RigidBlock {
    fn uplift_threshold(&self) -> f64 {
        RigidBlock::uplift_threshold(self)
    }
    fn frequency_parameter(&self) -> f64 {
        RigidBlock::frequency_parameter(self)
    }
    fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    fn load(&self, theta: f64, ag: f64, side: f64) -> f64 {
        let alpha = self.params.slenderness;
        match self.params.formulation {
            Formulation::Nonlinear => {
                let phi = alpha * side - theta;
                -(phi.sin() + ag / GRAVITY * phi.cos())
            }
            Formulation::Linearised => -(alpha * side - theta + ag / GRAVITY),
        }
    }
    fn stiffness_factor(&self, theta: f64, side: f64, engaged: bool) -> f64 {
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let c2 = match self.params.formulation {
            Formulation::Nonlinear => {
                let c = (self.params.slenderness * side - theta).cos();
                c * c
            }
            Formulation::Linearised => 1.0,
        };
        self.p2 * (4.0 / (4.0 + 3.0 * sigma * c2))
    }
    fn inerter(&self) -> InerterConfiguration {
        self.params.inerter
    }
    fn impact_velocity_factor(&self, engaged: bool) -> f64 {
        let alpha = self.params.slenderness;
        match self.params.restitution {
            BlockRestitution::Housner => inerter_velocity_factor(alpha, 0.0),
            BlockRestitution::InerterCorrected => inerter_velocity_factor(alpha, self.apparent_mass_ratio()),
            BlockRestitution::InerterCorrectedIfEngaged => {
                let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
                inerter_velocity_factor(alpha, sigma)
            }
            BlockRestitution::Coefficient(r) => self.params.restitution_convention.velocity_factor(r),
        }
    }
    fn inerter_force_per_mass(&self, theta: f64, angular_acceleration: f64, side: f64, engaged: bool) -> f64 {
        if !engaged {
            return 0.0;
        }
        let c = match self.params.formulation {
            Formulation::Nonlinear => (self.params.slenderness * side - theta).cos(),
            Formulation::Linearised => 1.0,
        };
        self.apparent_mass_ratio() * self.params.half_diagonal * angular_acceleration * c
    }
    fn base_shear_rocking(&self, _theta: f64) -> Option<f64> {
        None
    }
    fn base_shear_at_rest(&self, _ag: f64) -> Option<f64> {
        None
    }
}
