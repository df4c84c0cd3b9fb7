//! Post-tensioned rigid rocking wall with an optional inerter (thesis Ch. 4, eq 4.1–4.31).

use serde::{Deserialize, Serialize};

use crate::error::{in_range, non_negative, positive, RockingError};
use crate::model::{Formulation, InerterConfiguration, RestitutionConvention, SdofRocking, GRAVITY};

/// Parameters of a [`PostTensionedWall`] (plain data; validated by [`PostTensionedWall::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PostTensionedWallParameters {
    /// Slenderness α (rad), `0 < α < π/2`.
    pub slenderness: f64,
    /// Half-diagonal R (m), > 0: distance from the pivot to the lumped seismic mass (point C).
    pub half_diagonal: f64,
    /// Seismic-to-gravity mass ratio `m_ratio = m_sis/m_g` (> 0); `p_w = √(g/(R·m_ratio))` (eq 4.4).
    pub mass_ratio: f64,
    /// Normalised tendon axial stiffness `EA/W` (>= 0); the tendon stiffness is `EA/(R cos α)` (eq 4.10).
    pub axial_stiffness_ratio: f64,
    /// Normalised initial post-tensioning force `P0/W` (>= 0).
    pub prestress_ratio: f64,
    /// Inerter (σ = m_r/m_sis) connected at point C (Fig 4.11).
    pub inerter: InerterConfiguration,
    /// Nonlinear (eq 4.27–4.28) or linearised (eq 4.29–4.30) equations.
    pub formulation: Formulation,
    /// Given coefficient of restitution `r ∈ (0, 1]` (thesis: 0.85, §4.2 and §4.4).
    pub restitution: f64,
    /// Reading of `restitution`.
    pub restitution_convention: RestitutionConvention,
}

impl PostTensionedWallParameters {
    /// A bare nonlinear wall with `r = 0.85` read as an energy ratio.
    pub fn new(slenderness: f64, half_diagonal: f64, mass_ratio: f64, axial_stiffness_ratio: f64, prestress_ratio: f64) -> Self {
        Self {
            slenderness,
            half_diagonal,
            mass_ratio,
            axial_stiffness_ratio,
            prestress_ratio,
            inerter: InerterConfiguration::None,
            formulation: Formulation::Nonlinear,
            restitution: 0.85,
            restitution_convention: RestitutionConvention::EnergyRatio,
        }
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
    /// Sets the restitution coefficient and its convention.
    pub fn with_restitution(mut self, restitution: f64, convention: RestitutionConvention) -> Self {
        self.restitution = restitution;
        self.restitution_convention = convention;
        self
    }
}

/// A validated post-tensioned rocking wall.
///
/// With `φ = α·sgnθ − θ`, `k_t = EA/W`, `P = P0/W`, `m = m_ratio`, the nonlinear equation (eq 4.27–4.28) is
/// `θ̈ = −p_{w,σ}²·(sin φ + m(ü_g/g)cos φ + sin α(k_t tan α sin θ + sgnθ·P·√((1 + cos θ)/2)))`,
/// `p_{w,σ}² = g/(m R (1 + σ_e cos²φ))`; the linearised one (eq 4.29–4.30) is
/// `θ̈ = −p_{w,σ}²·(α sgnθ (1 + P) + θ(k_t α² − 1) + m ü_g/g)`, `p_{w,σ}² = g/(m R (1 + σ_e))`.
/// The inerter force is `F_r = m_r R θ̈ cos φ` (eq 4.25, read with θ̈ as the spec notes), centripetal
/// term neglected.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PostTensionedWallParameters", into = "PostTensionedWallParameters")]
pub struct PostTensionedWall {
    params: PostTensionedWallParameters,
    p2: f64,
}

impl From<PostTensionedWall> for PostTensionedWallParameters {
    fn from(w: PostTensionedWall) -> Self {
        w.params
    }
}

impl TryFrom<PostTensionedWallParameters> for PostTensionedWall {
    type Error = RockingError;
    fn try_from(p: PostTensionedWallParameters) -> Result<Self, Self::Error> {
        PostTensionedWall::new(p)
    }
}

impl PostTensionedWall {
    /// Validates: `0 < α < π/2`, `R > 0`, `m_ratio > 0`, `EA/W >= 0`, `P0/W >= 0`, `σ >= 0`, `r ∈ (0, 1]`.
    pub fn new(params: PostTensionedWallParameters) -> Result<Self, RockingError> {
        let alpha = in_range("slenderness", params.slenderness, 0.0, std::f64::consts::FRAC_PI_2)?;
        if alpha == 0.0 || alpha == std::f64::consts::FRAC_PI_2 {
            return Err(RockingError::OutOfRange { name: "slenderness", value: alpha, min: 0.0, max: std::f64::consts::FRAC_PI_2 });
        }
        let r = positive("half_diagonal", params.half_diagonal)?;
        let m = positive("mass_ratio", params.mass_ratio)?;
        non_negative("axial_stiffness_ratio", params.axial_stiffness_ratio)?;
        non_negative("prestress_ratio", params.prestress_ratio)?;
        params.inerter.validate()?;
        positive("restitution", params.restitution)?;
        in_range("restitution", params.restitution, 0.0, 1.0)?;
        Ok(Self { params, p2: GRAVITY / (r * m) })
    }
    /// The parameters.
    pub fn parameters(&self) -> &PostTensionedWallParameters {
        &self.params
    }
    /// Frequency parameter `p_w = √(g/(R·m_ratio))` (rad/s), eq 4.4.
    pub fn frequency_parameter(&self) -> f64 {
        self.p2.sqrt()
    }
    /// Slenderness α (rad).
    pub fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    /// Apparent mass ratio σ = m_r/m_sis.
    pub fn apparent_mass_ratio(&self) -> f64 {
        self.params.inerter.apparent_mass_ratio()
    }
    /// Dimensionless post-uplift stiffness parameter `EA·α²/W` (eq 4.18–4.20).
    pub fn stiffness_parameter(&self) -> f64 {
        self.params.axial_stiffness_ratio * self.params.slenderness * self.params.slenderness
    }
    /// Uplift threshold on `|ü_g|` (m/s²): `(P0/W + 1)·g·tanα/m_ratio` (eq 4.21) for the nonlinear
    /// equations, `(P0/W + 1)·g·α/m_ratio` for the linearised ones (the value implied by eq 4.29 at
    /// `θ = 0`). Unchanged by the inerter, which carries no force before uplift (§4.4).
    pub fn uplift_threshold(&self) -> f64 {
        let a = match self.params.formulation {
            Formulation::Nonlinear => self.params.slenderness.tan(),
            Formulation::Linearised => self.params.slenderness,
        };
        (self.params.prestress_ratio + 1.0) * GRAVITY * a / self.params.mass_ratio
    }
    /// Restoring moment per unit `W·R` at rotation θ (eq 4.13, symmetric in θ); linearised: the
    /// moment consistent with eq 4.29, `α(1 + P0/W) + |θ|(EAα²/W − 1)`.
    pub fn restoring_moment(&self, rotation: f64) -> f64 {
        let a = self.params.slenderness;
        let t = rotation.abs();
        let kt = self.params.axial_stiffness_ratio;
        let pr = self.params.prestress_ratio;
        match self.params.formulation {
            Formulation::Nonlinear => {
                a.sin() * (t.cos() + pr * ((1.0 + t.cos()) / 2.0).sqrt() + t.sin() * (kt * a.tan() - 1.0 / a.tan()))
            }
            Formulation::Linearised => a * (1.0 + pr) + t * (self.stiffness_parameter() - 1.0),
        }
    }
    /// Mechanical energy per unit `W·R` from the upright position: kinetic
    /// `m_ratio·(1 + σ_e cos²φ)·Rθ̇²/(2g)` plus the integral of [`Self::restoring_moment`].
    /// Nonlinear: `sin α(sin|θ| + 2(P0/W) sin(|θ|/2) + (1 − cos θ)(k_t tan α − cot α))`; linearised:
    /// `α(1 + P0/W)|θ| + (EAα²/W − 1)θ²/2`.
    pub fn energy(&self, rotation: f64, angular_velocity: f64, engaged: bool) -> f64 {
        let a = self.params.slenderness;
        let t = rotation.abs();
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let kt = self.params.axial_stiffness_ratio;
        let pr = self.params.prestress_ratio;
        let kin = |c2: f64| self.params.mass_ratio * (1.0 + sigma * c2) * self.params.half_diagonal * angular_velocity * angular_velocity / (2.0 * GRAVITY);
        match self.params.formulation {
            Formulation::Nonlinear => {
                let c = (a - t).cos();
                kin(c * c) + a.sin() * (t.sin() + 2.0 * pr * (t / 2.0).sin() + (1.0 - t.cos()) * (kt * a.tan() - 1.0 / a.tan()))
            }
            Formulation::Linearised => kin(1.0) + a * (1.0 + pr) * t + (self.stiffness_parameter() - 1.0) * t * t / 2.0,
        }
    }
}

impl SdofRocking for PostTensionedWall {
    fn uplift_threshold(&self) -> f64 {
        PostTensionedWall::uplift_threshold(self)
    }
    fn frequency_parameter(&self) -> f64 {
        PostTensionedWall::frequency_parameter(self)
    }
    fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    fn load(&self, theta: f64, ag: f64, side: f64) -> f64 {
        let a = self.params.slenderness;
        let m = self.params.mass_ratio;
        let kt = self.params.axial_stiffness_ratio;
        let pr = self.params.prestress_ratio;
        match self.params.formulation {
            Formulation::Nonlinear => {
                let phi = a * side - theta;
                -(phi.sin()
                    + m * ag / GRAVITY * phi.cos()
                    + a.sin() * (kt * a.tan() * theta.sin() + side * pr * ((1.0 + theta.cos()) / 2.0).sqrt()))
            }
            Formulation::Linearised => -(a * side * (1.0 + pr) + theta * (self.stiffness_parameter() - 1.0) + m * ag / GRAVITY),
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
        self.p2 / (1.0 + sigma * c2)
    }
    fn inerter(&self) -> InerterConfiguration {
        self.params.inerter
    }
    fn impact_velocity_factor(&self, _engaged: bool) -> f64 {
        self.params.restitution_convention.velocity_factor(self.params.restitution)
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
    fn base_shear_rocking(&self, theta: f64) -> Option<f64> {
        Some(self.restoring_moment(theta))
    }
    fn base_shear_at_rest(&self, ag: f64) -> Option<f64> {
        // Overturning moment demand m_sis·|ü_g|·R·cos α per W·R (never above the uplift value).
        let c = match self.params.formulation {
            Formulation::Nonlinear => self.params.slenderness.cos(),
            Formulation::Linearised => 1.0,
        };
        Some((self.params.mass_ratio * ag.abs() / GRAVITY * c).min(self.restoring_moment(0.0)))
    }
}
