//! Analytical structures as written in study and case files, and their rocking models.
//!
//! The TOML form uses degrees and thesis symbols (α in degrees, R, σ, m_ratio, EA/W, P0/W, r);
//! it is turned into a validated [`rockfrag_rocking::Model`].
//!
//! ```toml
//! [model]
//! type = "rigid_block"         # or "post_tensioned_wall"
//! alpha_deg = 10.0             # slenderness α
//! half_diagonal_m = 3.0        # R (or frequency_parameter_rad_s = p)
//! inerter = "clutched"         # none | single | clutched
//! sigma = 1.0                  # apparent mass ratio σ
//! restitution = "housner"      # housner | inerter (r_σ, eq 3.29) | a number r
//! restitution_convention = "energy_ratio"   # or velocity_ratio (how a given r is read)
//! formulation = "nonlinear"    # or linearised
//! # post_tensioned_wall only:
//! m_ratio = 5.0                # seismic/gravity mass ratio
//! ea_over_w = 48.4             # EA/W, or ea_over_w_tan2_alpha = 1.5 meaning EA/W = 1.5/tan²α
//! p0_over_w = 5.0              # P0/W
//! ```
use rockfrag_rocking::{
    BlockRestitution, Formulation, InerterConfiguration, Model, PostTensionedWall, PostTensionedWallParameters,
    RestitutionConvention, RigidBlock, RigidBlockParameters,
};
use serde::{Deserialize, Serialize};

/// A restitution entry: a named rule or a number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RestitutionSpec {
    /// `housner` (eq 3.4) or `inerter` (r_σ, eq 3.29).
    Rule(String),
    /// A given coefficient r.
    Value(f64),
}

/// A structure's model as written in TOML (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// `rigid_block` or `post_tensioned_wall`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Slenderness α (degrees); or give `alpha_rad`.
    #[serde(default = "nan")]
    pub alpha_deg: f64,
    /// Half-diagonal R (m).
    pub half_diagonal_m: Option<f64>,
    /// Frequency parameter p (rad/s), alternative to R for a block.
    pub frequency_parameter_rad_s: Option<f64>,
    /// `none`, `single` or `clutched`.
    #[serde(default = "none")]
    pub inerter: String,
    /// Apparent mass ratio σ.
    #[serde(default)]
    pub sigma: f64,
    /// Restitution.
    pub restitution: Option<RestitutionSpec>,
    /// `energy_ratio` (default) or `velocity_ratio`.
    #[serde(default)]
    pub restitution_convention: Option<RestitutionConvention>,
    /// `nonlinear` (default) or `linearised`.
    #[serde(default)]
    pub formulation: Option<Formulation>,
    /// Wall: seismic/gravity mass ratio.
    pub m_ratio: Option<f64>,
    /// Wall: EA/W.
    pub ea_over_w: Option<f64>,
    /// Wall: EA/W·tan²α (so EA/W = value/tan²α).
    pub ea_over_w_tan2_alpha: Option<f64>,
    /// Wall: P0/W.
    pub p0_over_w: Option<f64>,
    /// Flexible oscillator: slenderness α in radians (alternative to `alpha_deg`, as Table 5.1 gives it).
    #[serde(default)]
    pub alpha_rad: Option<f64>,
    /// Flexible oscillator: natural circular frequency ω_n of the fixed-base oscillator (rad/s).
    pub natural_frequency_rad_s: Option<f64>,
    /// Flexible oscillator: damping ξ_fc in full contact.
    pub damping: Option<f64>,
    /// Flexible oscillator: damping ξ_up while uplifted (default 0).
    pub uplifted_damping: Option<f64>,
    /// Flexible oscillator: impact model `vvel` (default) or `adapted_adj`.
    pub impact_model: Option<rockfrag_rocking::FlexibleImpactModel>,
}

fn nan() -> f64 {
    f64::NAN
}

fn none() -> String {
    "none".to_owned()
}

/// Why a model spec is invalid (the caller adds file and key).
pub type SpecError = String;

impl ModelSpec {
    /// A copy with another inerter configuration (for study configurations).
    pub fn with_inerter(&self, inerter: &str, sigma: f64) -> ModelSpec {
        ModelSpec { inerter: inerter.to_owned(), sigma, ..self.clone() }
    }

    fn inerter_configuration(&self) -> Result<InerterConfiguration, SpecError> {
        Ok(match self.inerter.as_str() {
            "none" => InerterConfiguration::None,
            "single" => InerterConfiguration::Single { apparent_mass_ratio: self.sigma },
            "clutched" => InerterConfiguration::ClutchedPair { apparent_mass_ratio: self.sigma },
            other => return Err(format!("inerter `{other}`: expected none, single or clutched")),
        })
    }

    /// Build the validated model.
    pub fn to_model(&self) -> Result<Model, SpecError> {
        let alpha = match (self.alpha_deg.is_nan(), self.alpha_rad) {
            (false, None) => self.alpha_deg.to_radians(),
            (true, Some(a)) => a,
            _ => return Err("give exactly one of alpha_deg and alpha_rad".to_owned()),
        };
        let inerter = self.inerter_configuration()?;
        let convention = self.restitution_convention.unwrap_or_default();
        let formulation = self.formulation.unwrap_or_default();
        match self.kind.as_str() {
            "rigid_block" => {
                let params = match (self.half_diagonal_m, self.frequency_parameter_rad_s) {
                    (Some(r), None) => RigidBlockParameters::new(alpha, r),
                    (None, Some(p)) => RigidBlockParameters::from_frequency_parameter(alpha, p),
                    _ => return Err("give exactly one of half_diagonal_m (R) and frequency_parameter_rad_s (p)".to_owned()),
                };
                let restitution = match &self.restitution {
                    None => BlockRestitution::Housner,
                    Some(RestitutionSpec::Rule(r)) if r == "housner" => BlockRestitution::Housner,
                    Some(RestitutionSpec::Rule(r)) if r == "inerter" => BlockRestitution::InerterCorrected,
                    Some(RestitutionSpec::Rule(r)) => return Err(format!("restitution `{r}`: expected housner, inerter or a number")),
                    Some(RestitutionSpec::Value(r)) => BlockRestitution::Coefficient(*r),
                };
                let params = params.with_inerter(inerter).with_formulation(formulation).with_restitution(restitution, convention);
                RigidBlock::new(params).map(Model::from).map_err(|e| e.to_string())
            }
            "post_tensioned_wall" => {
                let r = self.half_diagonal_m.ok_or("a post_tensioned_wall needs half_diagonal_m (R)")?;
                let m_ratio = self.m_ratio.ok_or("a post_tensioned_wall needs m_ratio")?;
                let p0 = self.p0_over_w.ok_or("a post_tensioned_wall needs p0_over_w (P0/W)")?;
                let ea = match (self.ea_over_w, self.ea_over_w_tan2_alpha) {
                    (Some(ea), None) => ea,
                    (None, Some(k)) => k / alpha.tan().powi(2),
                    _ => return Err("give exactly one of ea_over_w and ea_over_w_tan2_alpha".to_owned()),
                };
                let restitution = match &self.restitution {
                    Some(RestitutionSpec::Value(r)) => *r,
                    None => 0.85,
                    Some(RestitutionSpec::Rule(r)) => return Err(format!("restitution `{r}`: a wall takes a number r")),
                };
                let params = PostTensionedWallParameters::new(alpha, r, m_ratio, ea, p0)
                    .with_inerter(inerter)
                    .with_formulation(formulation)
                    .with_restitution(restitution, convention);
                PostTensionedWall::new(params).map(Model::from).map_err(|e| e.to_string())
            }
            "flexible_oscillator" => {
                let p = self.frequency_parameter_rad_s.ok_or("a flexible_oscillator needs frequency_parameter_rad_s (p)")?;
                let wn = self.natural_frequency_rad_s.ok_or("a flexible_oscillator needs natural_frequency_rad_s (omega_n)")?;
                let xi = self.damping.unwrap_or(0.0);
                let params = rockfrag_rocking::FlexibleOscillatorParameters::new(alpha, p, wn, xi)
                    .with_damping(xi, self.uplifted_damping.unwrap_or(0.0))
                    .with_inerter(inerter)
                    .with_impact_model(self.impact_model.unwrap_or_default());
                rockfrag_rocking::FlexibleOscillator::new(params).map(Model::from).map_err(|e| e.to_string())
            }
            other => Err(format!("model type `{other}`: expected rigid_block, post_tensioned_wall or flexible_oscillator")),
        }
    }
}
