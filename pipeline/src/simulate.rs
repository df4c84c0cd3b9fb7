//! `rockfrag simulate CASE.toml`: one analytical model under one excitation.
//!
//! ```toml
//! [model]                      # see `structures` for every key
//! type = "rigid_block"
//! alpha_deg = 10.0
//! half_diagonal_m = 3.0
//! inerter = "single"
//! sigma = 1.0
//!
//! [excitation]
//! type = "sine_pulse"          # sine_pulse | cosine_pulse | ricker | harmonic | free_vibration | record
//! frequency_ratio = 4.0        # ω_g/p (or circular_frequency_rad_s)
//! amplitude_ratio = 2.0        # a_g / uplift acceleration of the model (or amplitude_g)
//! duration_s = 10.0            # total simulated time (pulse + free rocking)
//! # ricker: center_time_s (default 1.5 T_g); harmonic: phase_rad;
//! # record: file = "…/RSN….AT2[.gz]" (relative to the case file), scale = 1.0
//!
//! [initial]                    # optional
//! rotation_rad = 0.0
//! angular_velocity_rad_s = 0.0
//!
//! [solver]                     # optional
//! rtol = 1e-9
//! ```
//! The result JSON has `uplifted`, `overturned`, `peak_rotation_rad`,
//! `peak_angular_acceleration_rad_s2`, `impacts`, `peak_inerter_force_n` (**newtons per kilogram of
//! rocking mass**, i.e. m/s²; multiply by the mass for newtons), `peak_base_shear_w` (walls, V_b/W),
//! the solver status and statistics, and the model's p, α and uplift acceleration.
use crate::structures::ModelSpec;
use anyhow::{bail, Context};
use rockfrag_rocking::{
    simulate, CosinePulse, Excitation, FreeVibration, Harmonic, InitialState, Model, RickerWavelet, SampledMotion, SinePulse,
    SolverSettings,
};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    model: ModelSpec,
    excitation: ExcitationSpec,
    initial: Option<InitialSpec>,
    solver: Option<SolverSpec>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ExcitationSpec {
    #[serde(rename = "type")]
    kind: String,
    frequency_ratio: Option<f64>,
    circular_frequency_rad_s: Option<f64>,
    amplitude_ratio: Option<f64>,
    amplitude_g: Option<f64>,
    duration_s: Option<f64>,
    center_time_s: Option<f64>,
    phase_rad: Option<f64>,
    file: Option<PathBuf>,
    scale: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialSpec {
    #[serde(default)]
    rotation_rad: f64,
    #[serde(default)]
    angular_velocity_rad_s: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SolverSpec {
    rtol: Option<f64>,
    atol: Option<f64>,
}

/// The JSON result of a case.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    /// The body uplifted.
    pub uplifted: bool,
    /// The body overturned.
    pub overturned: bool,
    /// Peak |θ| (rad).
    pub peak_rotation_rad: f64,
    /// Peak |θ̈| (rad/s²).
    pub peak_angular_acceleration_rad_s2: f64,
    /// Impacts.
    pub impacts: u64,
    /// Peak inerter force per kg of rocking mass (N/kg).
    pub peak_inerter_force_n: f64,
    /// Peak base shear / weight (walls).
    pub peak_base_shear_w: Option<f64>,
    /// Peak deformation (flexible model).
    pub peak_deformation_m: Option<f64>,
    /// Peak drift (flexible model).
    pub peak_drift: Option<f64>,
    /// Peak absolute acceleration (flexible model, g).
    pub peak_abs_acceleration_g: Option<f64>,
    /// Solver status.
    pub status: String,
    /// Status detail.
    pub status_detail: Option<String>,
    /// Model frequency parameter p (rad/s).
    pub p_rad_s: f64,
    /// Slenderness α (rad).
    pub alpha_rad: f64,
    /// Uplift acceleration of the model (g).
    pub uplift_acceleration_g: f64,
    /// Units of the fields above.
    pub units: std::collections::BTreeMap<&'static str, &'static str>,
    /// Full response and solver statistics from the model crate.
    pub response: rockfrag_rocking::Response,
}

/// A loaded case: model, excitation, initial state, settings.
pub struct Case {
    /// The model.
    pub model: Model,
    /// The excitation.
    pub excitation: Box<dyn Excitation>,
    /// Initial state.
    pub initial: InitialState,
    /// Solver settings.
    pub settings: SolverSettings,
}

fn need(v: Option<f64>, what: &str) -> anyhow::Result<f64> {
    v.with_context(|| format!("`excitation.{what}` is required"))
}

impl Case {
    /// Load a case file.
    pub fn load(path: &Path) -> anyhow::Result<Case> {
        let text = std::fs::read_to_string(path).with_context(|| format!("{}: cannot read case file", path.display()))?;
        let shown = path.display().to_string();
        let case: CaseFile = toml::from_str(&text).map_err(|e| anyhow::anyhow!("{shown}: {}", e.to_string().trim_end()))?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Case::build(case, &base).with_context(|| format!("{shown}: invalid case"))
    }

    fn build(case: CaseFile, base: &Path) -> anyhow::Result<Case> {
        let model = case.model.to_model().map_err(|e| anyhow::anyhow!("[model]: {e}"))?;
        let p = model.frequency_parameter();
        let threshold = model.uplift_threshold();
        let e = &case.excitation;
        let omega = match (e.frequency_ratio, e.circular_frequency_rad_s) {
            (Some(r), None) => Some(r * p),
            (None, Some(w)) => Some(w),
            (None, None) => None,
            _ => bail!("give one of `excitation.frequency_ratio` and `excitation.circular_frequency_rad_s`"),
        };
        let amplitude = match (e.amplitude_ratio, e.amplitude_g) {
            (Some(r), None) => Some(r * threshold),
            (None, Some(a)) => Some(a * rockfrag_records::STANDARD_GRAVITY),
            (None, None) => None,
            _ => bail!("give one of `excitation.amplitude_ratio` and `excitation.amplitude_g`"),
        };
        let excitation: Box<dyn Excitation> = match e.kind.as_str() {
            "sine_pulse" => Box::new(SinePulse::new(need(amplitude, "amplitude_ratio")?, need(omega, "frequency_ratio")?, need(e.duration_s, "duration_s")?)?),
            "cosine_pulse" => Box::new(CosinePulse::new(need(amplitude, "amplitude_ratio")?, need(omega, "frequency_ratio")?, need(e.duration_s, "duration_s")?)?),
            "ricker" => {
                let (a, w, d) = (need(amplitude, "amplitude_ratio")?, need(omega, "frequency_ratio")?, need(e.duration_s, "duration_s")?);
                match e.center_time_s {
                    Some(c) => Box::new(RickerWavelet::new(a, w, c, d)?),
                    None => Box::new(RickerWavelet::centred(a, w, d)?),
                }
            }
            "harmonic" => Box::new(Harmonic::new(need(amplitude, "amplitude_ratio")?, need(omega, "frequency_ratio")?, e.phase_rad.unwrap_or(0.0), need(e.duration_s, "duration_s")?)?),
            "free_vibration" => Box::new(FreeVibration::new(need(e.duration_s, "duration_s")?)?),
            "record" => {
                let file = e.file.as_ref().context("`excitation.file` is required for a record")?;
                let record = rockfrag_records::read_file(&base.join(file))?;
                if record.quantity != rockfrag_records::Quantity::Acceleration {
                    bail!("{}: a record excitation needs an acceleration (.AT2) file", file.display());
                }
                let motion = SampledMotion::new(record.values, record.dt, e.scale.unwrap_or(1.0))?;
                match e.duration_s {
                    Some(d) => Box::new(motion.with_duration(d)?),
                    None => Box::new(motion),
                }
            }
            other => bail!("excitation type `{other}`: expected sine_pulse, cosine_pulse, ricker, harmonic, free_vibration or record"),
        };
        let initial = match &case.initial {
            Some(i) => InitialState::new(i.rotation_rad, i.angular_velocity_rad_s)?,
            None => InitialState::at_rest(),
        };
        let settings = match &case.solver {
            Some(s) => {
                let rtol = s.rtol.unwrap_or(1e-9);
                SolverSettings::with_tolerances(rtol, s.atol.unwrap_or(rtol * 1e-3))?
            }
            None => SolverSettings::default(),
        };
        Ok(Case { model, excitation, initial, settings })
    }

    /// Run the case.
    pub fn run(&self, history: bool) -> (CaseResult, Option<rockfrag_outputs::tables::history::HistoryColumns>) {
        let sim = simulate(&self.model, self.excitation.as_ref(), &self.initial, &self.settings, history);
        let r = sim.response;
        let (status, status_detail) = crate::stages::status_name(&r.status);
        let g = rockfrag_records::STANDARD_GRAVITY;
        let units = std::collections::BTreeMap::from([
            ("peak_rotation_rad", "rad"),
            ("peak_angular_acceleration_rad_s2", "rad/s^2"),
            ("peak_inerter_force_n", "N per kg of rocking mass (= m/s^2)"),
            ("peak_base_shear_w", "base shear / weight"),
            ("peak_deformation_m", "m"),
            ("peak_abs_acceleration_g", "g"),
            ("uplift_acceleration_g", "g"),
        ]);
        let result = CaseResult {
            uplifted: r.uplifted,
            overturned: r.overturned,
            peak_rotation_rad: r.peak_rotation_rad,
            peak_angular_acceleration_rad_s2: r.peak_angular_acceleration_rad_s2,
            impacts: r.impacts,
            peak_inerter_force_n: r.peak_inerter_force,
            peak_base_shear_w: r.peak_base_shear,
            peak_deformation_m: r.peak_deformation_m,
            peak_drift: r.peak_drift,
            peak_abs_acceleration_g: r.peak_abs_acceleration_g,
            status: status.to_owned(),
            status_detail,
            p_rad_s: self.model.frequency_parameter(),
            alpha_rad: self.model.slenderness(),
            uplift_acceleration_g: self.model.uplift_threshold() / g,
            units,
            response: r,
        };
        let history = sim.history.map(|h| rockfrag_outputs::tables::history::HistoryColumns {
            ground_acceleration_g: h.t.iter().map(|&t| self.excitation.acceleration(t) / g).collect(),
            t_s: h.t,
            rotation_rad: h.rotation,
            angular_velocity_rad_s: h.angular_velocity,
            angular_acceleration_rad_s2: h.angular_acceleration,
            inerter_force_n_per_kg: h.inerter_force,
        });
        (result, history)
    }
}
