//! Analytical structures as written in study and case files, and their rocking models.
//!
//! The TOML form uses degrees and thesis symbols (α in degrees, R, σ, m_ratio, EA/W, P0/W, r);
//! it is turned into a validated [`rockfrag_rocking::Model`].
//!
//! ```toml
//! [model]
//! type = "rigid_block"         # or "post_tensioned_wall", "flexible_oscillator"
//! alpha_deg = 10.0             # slenderness α (or alpha_rad)
//! half_diagonal_m = 3.0        # R (or frequency_parameter_rad_s = p)
//! inerter = "clutched"         # none | single | clutched
//! sigma = 1.0                  # apparent mass ratio σ (required with an inerter, an error without)
//! restitution = "inerter"      # block: inerter (r_σ, eq 3.29; the default) | housner (eq 3.4)
//!                              #   | inerter_if_engaged (r_σ only if the clutch is engaged) | a number r
//! restitution_convention = "energy_ratio"   # or velocity_ratio (how a given number r is read)
//! formulation = "nonlinear"    # or linearised
//! # post_tensioned_wall only (restitution: a number, default 0.85):
//! m_ratio = 5.0                # seismic/gravity mass ratio
//! ea_over_w = 48.4             # EA/W, or ea_over_w_tan2_alpha = 1.5 meaning EA/W = 1.5/tan²α
//! p0_over_w = 5.0              # P0/W
//! # flexible_oscillator only (thesis Ch. 5; p instead of R, no restitution or formulation):
//! natural_frequency_rad_s = 10.0   # ω_n
//! damping = 0.02               # ξ_fc in full contact (default 0.02, thesis §5.5 / Fig 5.15)
//! uplifted_damping = 0.0       # ξ_up while uplifted (default 0, thesis §5.2.3)
//! impact_model = "vvel"        # vvel (eq 5.55–5.58, default) | adapted_adj (eq 5.44–5.54)
//! ```
//! A key that does not apply to the model type (or to the inerter: `sigma` with `inerter =
//! "none"`) is an error naming the key, never silently ignored.
use rockfrag_rocking::{
    BlockRestitution, Formulation, InerterConfiguration, Model, PostTensionedWall, PostTensionedWallParameters,
    RestitutionConvention, RigidBlock, RigidBlockParameters, RockingError,
};
use serde::{Deserialize, Serialize};

/// Default full-contact damping ratio ξ_fc of the flexible oscillator: 0.02 (thesis §5.5,
/// Fig 5.15–5.17, "ξ = 0.02").
pub const FLEXIBLE_DEFAULT_DAMPING: f64 = 0.02;

/// A restitution entry: a named rule or a number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RestitutionSpec {
    /// `inerter` (r_σ, eq 3.29), `housner` (eq 3.4) or `inerter_if_engaged` (r_σ only while the
    /// clutch is engaged before impact; not the thesis).
    Rule(String),
    /// A given coefficient r.
    Value(f64),
}

/// A structure's model as written in TOML (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// `rigid_block`, `post_tensioned_wall` or `flexible_oscillator`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Slenderness α (degrees; NaN when not given); or give `alpha_rad`.
    #[serde(default = "nan")]
    pub alpha_deg: f64,
    /// Half-diagonal R (m): block and wall.
    pub half_diagonal_m: Option<f64>,
    /// Frequency parameter p (rad/s): alternative to R for a block; required for the flexible
    /// oscillator.
    pub frequency_parameter_rad_s: Option<f64>,
    /// `none`, `single` or `clutched`.
    #[serde(default = "none")]
    pub inerter: String,
    /// Apparent mass ratio σ (only with an inerter).
    pub sigma: Option<f64>,
    /// Restitution: block and wall.
    pub restitution: Option<RestitutionSpec>,
    /// `energy_ratio` (default) or `velocity_ratio`: how a numeric `restitution` is read.
    pub restitution_convention: Option<RestitutionConvention>,
    /// `nonlinear` (default) or `linearised`: block and wall.
    pub formulation: Option<Formulation>,
    /// Wall: seismic/gravity mass ratio.
    pub m_ratio: Option<f64>,
    /// Wall: EA/W.
    pub ea_over_w: Option<f64>,
    /// Wall: EA/W·tan²α (so EA/W = value/tan²α).
    pub ea_over_w_tan2_alpha: Option<f64>,
    /// Wall: P0/W.
    pub p0_over_w: Option<f64>,
    /// Slenderness α in radians (alternative to `alpha_deg`, as Table 5.1 gives it).
    pub alpha_rad: Option<f64>,
    /// Flexible oscillator: natural circular frequency ω_n of the fixed-base oscillator (rad/s).
    pub natural_frequency_rad_s: Option<f64>,
    /// Flexible oscillator: damping ξ_fc in full contact (default [`FLEXIBLE_DEFAULT_DAMPING`]).
    pub damping: Option<f64>,
    /// Flexible oscillator: damping ξ_up while uplifted (default 0, thesis §5.2.3).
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

/// The TOML key of a model parameter named by [`RockingError`].
fn key_of(name: &str, alpha_key: &'static str) -> &'static str {
    match name {
        "slenderness" => alpha_key,
        "half_diagonal" => "half_diagonal_m",
        "frequency_parameter" => "frequency_parameter_rad_s",
        "natural_frequency" => "natural_frequency_rad_s",
        "apparent_mass_ratio" => "sigma",
        "full_contact_damping" => "damping",
        "uplifted_damping" => "uplifted_damping",
        "mass_ratio" => "m_ratio",
        "axial_stiffness_ratio" => "ea_over_w",
        "prestress_ratio" => "p0_over_w",
        "restitution" => "restitution",
        _ => "model",
    }
}

/// A model constructor's error in the TOML vocabulary: the key, and angles in the user's unit.
fn spec_error(e: RockingError, alpha_in_degrees: bool) -> SpecError {
    let alpha_key = if alpha_in_degrees { "alpha_deg" } else { "alpha_rad" };
    let angle = |name: &str, v: f64| if name == "slenderness" && alpha_in_degrees { v.to_degrees() } else { v };
    match e {
        RockingError::NotPositive { name, value } => format!("`{}` = {}: must be finite and > 0", key_of(name, alpha_key), angle(name, value)),
        RockingError::Negative { name, value } => format!("`{}` = {}: must be finite and >= 0", key_of(name, alpha_key), angle(name, value)),
        RockingError::NotFinite { name, value } => format!("`{}` = {}: must be finite", key_of(name, alpha_key), angle(name, value)),
        RockingError::OutOfRange { name, value, min, max } => {
            let unit = if name == "slenderness" { if alpha_in_degrees { " degrees" } else { " rad" } } else { "" };
            format!("`{}` = {}: outside the admissible range [{}, {}]{unit}", key_of(name, alpha_key), angle(name, value), angle(name, min), angle(name, max))
        }
        other => other.to_string(),
    }
}

impl ModelSpec {
    /// A copy with another inerter configuration (for study configurations); `sigma` is dropped
    /// for `inerter = "none"` with σ = 0 (a bare configuration), so that any other σ without an
    /// inerter is reported.
    pub fn with_inerter(&self, inerter: &str, sigma: f64) -> ModelSpec {
        let sigma = if inerter == "none" && sigma == 0.0 { None } else { Some(sigma) };
        ModelSpec { inerter: inerter.to_owned(), sigma, ..self.clone() }
    }

    fn inerter_configuration(&self) -> Result<InerterConfiguration, SpecError> {
        let sigma = |what: &str| self.sigma.ok_or_else(|| format!("`inerter = \"{what}\"` needs `sigma` (the apparent mass ratio)"));
        Ok(match self.inerter.as_str() {
            "none" => {
                if let Some(s) = self.sigma {
                    return Err(format!("`sigma` = {s} does not apply without an inerter (`inerter = \"single\"` or `\"clutched\"`)"));
                }
                InerterConfiguration::None
            }
            "single" => InerterConfiguration::Single { apparent_mass_ratio: sigma("single")? },
            "clutched" => InerterConfiguration::ClutchedPair { apparent_mass_ratio: sigma("clutched")? },
            other => return Err(format!("inerter `{other}`: expected none, single or clutched")),
        })
    }

    /// An error naming the first key given in this spec that is not in `allowed` for its type.
    fn check_keys(&self, allowed: &[&str]) -> Result<(), SpecError> {
        let given = [
            ("half_diagonal_m", self.half_diagonal_m.is_some()),
            ("frequency_parameter_rad_s", self.frequency_parameter_rad_s.is_some()),
            ("restitution", self.restitution.is_some()),
            ("restitution_convention", self.restitution_convention.is_some()),
            ("formulation", self.formulation.is_some()),
            ("m_ratio", self.m_ratio.is_some()),
            ("ea_over_w", self.ea_over_w.is_some()),
            ("ea_over_w_tan2_alpha", self.ea_over_w_tan2_alpha.is_some()),
            ("p0_over_w", self.p0_over_w.is_some()),
            ("natural_frequency_rad_s", self.natural_frequency_rad_s.is_some()),
            ("damping", self.damping.is_some()),
            ("uplifted_damping", self.uplifted_damping.is_some()),
            ("impact_model", self.impact_model.is_some()),
        ];
        for (key, present) in given {
            if present && !allowed.contains(&key) {
                return Err(format!("`{key}` does not apply to a {} model", self.kind));
            }
        }
        Ok(())
    }

    /// Build the validated model.
    pub fn to_model(&self) -> Result<Model, SpecError> {
        let alpha_deg = (!self.alpha_deg.is_nan()).then_some(self.alpha_deg);
        let (alpha, in_degrees) = match (alpha_deg, self.alpha_rad) {
            (Some(d), None) => {
                if !(d.is_finite() && d > 0.0 && d < 90.0) {
                    return Err(format!("`alpha_deg` = {d}: must be in (0, 90) degrees"));
                }
                (d.to_radians(), true)
            }
            (None, Some(a)) => (a, false),
            _ => return Err("give exactly one of alpha_deg and alpha_rad".to_owned()),
        };
        let err = |e: RockingError| spec_error(e, in_degrees);
        let inerter = self.inerter_configuration()?;
        let convention = self.restitution_convention.unwrap_or_default();
        let formulation = self.formulation.unwrap_or_default();
        match self.kind.as_str() {
            "rigid_block" => {
                self.check_keys(&["half_diagonal_m", "frequency_parameter_rad_s", "restitution", "restitution_convention", "formulation"])?;
                if self.restitution_convention.is_some() && !matches!(self.restitution, Some(RestitutionSpec::Value(_))) {
                    return Err("`restitution_convention` applies only to a numeric `restitution` (a given r)".to_owned());
                }
                let params = match (self.half_diagonal_m, self.frequency_parameter_rad_s) {
                    (Some(r), None) => RigidBlockParameters::new(alpha, r),
                    (None, Some(p)) => RigidBlockParameters::from_frequency_parameter(alpha, p),
                    _ => return Err("give exactly one of half_diagonal_m (R) and frequency_parameter_rad_s (p)".to_owned()),
                };
                // Default: the thesis' r_σ (eq 3.29), which is Housner's eq 3.4 for a bare block.
                let restitution = match &self.restitution {
                    None => BlockRestitution::InerterCorrected,
                    Some(RestitutionSpec::Rule(r)) if r == "inerter" => BlockRestitution::InerterCorrected,
                    Some(RestitutionSpec::Rule(r)) if r == "housner" => BlockRestitution::Housner,
                    Some(RestitutionSpec::Rule(r)) if r == "inerter_if_engaged" => BlockRestitution::InerterCorrectedIfEngaged,
                    Some(RestitutionSpec::Rule(r)) => return Err(format!("restitution `{r}`: expected inerter, housner, inerter_if_engaged or a number")),
                    Some(RestitutionSpec::Value(r)) => BlockRestitution::Coefficient(*r),
                };
                let params = params.with_inerter(inerter).with_formulation(formulation).with_restitution(restitution, convention);
                RigidBlock::new(params).map(Model::from).map_err(err)
            }
            "post_tensioned_wall" => {
                self.check_keys(&["half_diagonal_m", "restitution", "restitution_convention", "formulation", "m_ratio", "ea_over_w", "ea_over_w_tan2_alpha", "p0_over_w"])?;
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
                PostTensionedWall::new(params).map(Model::from).map_err(err)
            }
            "flexible_oscillator" => {
                self.check_keys(&["frequency_parameter_rad_s", "natural_frequency_rad_s", "damping", "uplifted_damping", "impact_model"])?;
                let p = self.frequency_parameter_rad_s.ok_or("a flexible_oscillator needs frequency_parameter_rad_s (p)")?;
                let wn = self.natural_frequency_rad_s.ok_or("a flexible_oscillator needs natural_frequency_rad_s (omega_n)")?;
                let xi = self.damping.unwrap_or(FLEXIBLE_DEFAULT_DAMPING);
                let params = rockfrag_rocking::FlexibleOscillatorParameters::new(alpha, p, wn, xi)
                    .with_damping(xi, self.uplifted_damping.unwrap_or(0.0))
                    .with_inerter(inerter)
                    .with_impact_model(self.impact_model.unwrap_or_default());
                rockfrag_rocking::FlexibleOscillator::new(params).map(Model::from).map_err(err)
            }
            other => Err(format!("model type `{other}`: expected rigid_block, post_tensioned_wall or flexible_oscillator")),
        }
    }
}
