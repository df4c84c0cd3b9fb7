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
//! A **fibre-wall case** (thesis Ch. 6–7, `rockfrag-fibre`) has a `[fibre_wall]` table instead
//! of `[model]`, and a record excitation:
//!
//! ```toml
//! [fibre_wall]
//! archetype = "pt_clt_3"       # pt_clt_3 | pt_clt_6 | pt_clt_9, or an archetype TOML (relative to the case file)
//! configuration = "clutched"   # a configuration of the archetype (bare, inerter, clutched, ...)
//! dt_s = 0.001                 # Newmark step (default 1e-3 s); optional solver keys:
//! # force_tolerance_kn, displacement_tolerance_m, max_iterations, max_halvings, line_search
//! # history = "history.parquet" # write the FibreHistory (relative to the case file; --history overrides)
//!
//! [excitation]
//! type = "record"
//! file = "@shipped/RSN1063_NORTHR_RRS228.AT2.gz"   # or a path relative to the case file
//! scale = 1.0
//! duration_s = 10.0            # optional: only the first 10 s of the record
//! ```
//! See [`load_case`], [`FibreCase`] and [`FibreCaseResult`] (peak EDPs of
//! [`rockfrag_fibre::FibreResponse`], periods, solver statistics, wall time).
//!
//! In record excitations `file = "@shipped/NAME"` names a shipped record
//! (`catalogue/data/records/NAME`).
//!
//! The result JSON of an analytical case has `uplifted`, `overturned`, `peak_rotation_rad`,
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
        Self::from_text(&CaseText::read(path)?)
    }

    fn from_text(file: &CaseText) -> anyhow::Result<Case> {
        Case::build(file.parse()?, &file.base).with_context(|| format!("{}: invalid case", file.shown))
    }

    fn build(case: CaseFile, base: &Path) -> anyhow::Result<Case> {
        let model = case.model.to_model().map_err(|e| anyhow::anyhow!("[model]: {e}"))?;
        let p = model.frequency_parameter();
        let threshold = model.uplift_threshold();
        let e = &case.excitation;
        let allowed: &[&str] = match e.kind.as_str() {
            "sine_pulse" | "cosine_pulse" => &["frequency_ratio", "circular_frequency_rad_s", "amplitude_ratio", "amplitude_g", "duration_s"],
            "ricker" => &["frequency_ratio", "circular_frequency_rad_s", "amplitude_ratio", "amplitude_g", "duration_s", "center_time_s"],
            "harmonic" => &["frequency_ratio", "circular_frequency_rad_s", "amplitude_ratio", "amplitude_g", "duration_s", "phase_rad"],
            "free_vibration" => &["duration_s"],
            "record" => &["file", "scale", "duration_s"],
            other => bail!("excitation type `{other}`: expected sine_pulse, cosine_pulse, ricker, harmonic, free_vibration or record"),
        };
        if let Some(key) = e.given_keys().into_iter().find(|k| !allowed.contains(k)) {
            bail!("`excitation.{key}` does not apply to a `{}` excitation{}", e.kind, if e.kind == "record" { " (use `scale`)" } else { "" });
        }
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
                let record = read_record(&record_path(file, base))?;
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

/// Reads a record file. The error's message already names the file and its cause, so it is
/// returned flat (as one message): with its source chain kept, `{:#}` printed the cause twice.
fn read_record(path: &Path) -> anyhow::Result<rockfrag_records::Record> {
    rockfrag_records::read_file(path).map_err(|e| anyhow::anyhow!("{e}"))
}

impl ExcitationSpec {
    /// The optional keys given in the `[excitation]` table.
    fn given_keys(&self) -> Vec<&'static str> {
        [
            ("frequency_ratio", self.frequency_ratio.is_some()),
            ("circular_frequency_rad_s", self.circular_frequency_rad_s.is_some()),
            ("amplitude_ratio", self.amplitude_ratio.is_some()),
            ("amplitude_g", self.amplitude_g.is_some()),
            ("duration_s", self.duration_s.is_some()),
            ("center_time_s", self.center_time_s.is_some()),
            ("phase_rad", self.phase_rad.is_some()),
            ("file", self.file.is_some()),
            ("scale", self.scale.is_some()),
        ]
        .into_iter()
        .filter_map(|(k, given)| given.then_some(k))
        .collect()
    }
}

/// The record file of an excitation: `@shipped/NAME` is a shipped record, anything else a path
/// relative to the case file's folder `base` (absolute paths stay as they are).
pub fn record_path(file: &Path, base: &Path) -> PathBuf {
    match file.to_str().and_then(|f| f.strip_prefix("@shipped/")) {
        Some(name) => rockfrag_catalogue::shipped_records_dir().join(name),
        None => base.join(file),
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FibreCaseFile {
    fibre_wall: FibreWallSpec,
    excitation: ExcitationSpec,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FibreWallSpec {
    archetype: String,
    configuration: String,
    dt_s: Option<f64>,
    force_tolerance_kn: Option<f64>,
    displacement_tolerance_m: Option<f64>,
    max_iterations: Option<usize>,
    max_halvings: Option<usize>,
    line_search: Option<bool>,
    history: Option<PathBuf>,
}

/// A loaded fibre-wall case: the wall at its gravity + prestress state, the (possibly
/// truncated) record and the transient settings.
pub struct FibreCase {
    /// Archetype reference as written (`pt_clt_3` or a path).
    pub archetype_ref: String,
    /// The wall model (archetype + configuration).
    pub wall: rockfrag_fibre::FibreWall,
    /// Record file as written in the case.
    pub record_file: String,
    /// Ground acceleration samples (m/s², unscaled), truncated to `duration_s` if given.
    pub ground_acceleration_m_s2: Vec<f64>,
    /// Record time step (s).
    pub record_dt: f64,
    /// Amplitude scale factor.
    pub scale: f64,
    /// Solver settings.
    pub settings: rockfrag_fibre::TransientSettings,
    /// History file the case asks for (resolved against the case folder).
    pub history: Option<PathBuf>,
}

/// The JSON result of a fibre-wall case.
#[derive(Debug, Clone, Serialize)]
pub struct FibreCaseResult {
    /// Archetype name.
    pub archetype: String,
    /// Configuration name.
    pub configuration: String,
    /// Record file as written in the case.
    pub record: String,
    /// Scale factor.
    pub scale: f64,
    /// Newmark step (s).
    pub dt_s: f64,
    /// Simulated record duration (s).
    pub duration_s: f64,
    /// First-mode period with the soil (s).
    pub period_soil_s: f64,
    /// First-mode fixed-base period (s) — the T1 of Sa(T1).
    pub period_fixed_base_s: f64,
    /// `completed` or `failed`.
    pub status: String,
    /// Failure detail (step, time, reason).
    pub status_detail: Option<String>,
    /// Max inter-storey drift ratio.
    pub max_interstorey_drift: f64,
    /// Max peak floor acceleration (g).
    pub max_floor_acceleration_g: f64,
    /// Peak roof drift ratio.
    pub peak_roof_drift: f64,
    /// Peak base rotation (rad).
    pub peak_base_rotation_rad: f64,
    /// Peak inerter force (kN).
    pub peak_inerter_force_kn: f64,
    /// Fraction of steps with an open base edge.
    pub uplift_fraction: f64,
    /// Wall-clock time of the transient analysis (s); the only non-deterministic field.
    pub wall_time_s: f64,
    /// Units of the fields above.
    pub units: std::collections::BTreeMap<&'static str, &'static str>,
    /// The full response of the fibre crate (per-storey peaks, statistics), without history.
    pub response: rockfrag_fibre::FibreResponse,
}

/// Either kind of case file.
pub enum AnyCase {
    /// `[model]` + `[excitation]`: an analytical model of `rockfrag-rocking`.
    Analytical(Case),
    /// `[fibre_wall]` + record `[excitation]`: a fibre wall of `rockfrag-fibre`.
    FibreWall(Box<FibreCase>),
}

/// Load a case file of either kind (a `[fibre_wall]` table makes it a fibre-wall case).
pub fn load_case(path: &Path) -> anyhow::Result<AnyCase> {
    let file = CaseText::read(path)?;
    let value: toml::Table = file.parse()?;
    if value.contains_key("fibre_wall") {
        Ok(AnyCase::FibreWall(Box::new(FibreCase::from_text(&file)?)))
    } else {
        Ok(AnyCase::Analytical(Case::from_text(&file)?))
    }
}

/// A case file's text, read once, with the name shown in errors and the folder paths are
/// relative to.
struct CaseText {
    text: String,
    shown: String,
    base: std::path::PathBuf,
}

impl CaseText {
    fn read(path: &Path) -> anyhow::Result<CaseText> {
        let text = std::fs::read_to_string(path).with_context(|| format!("{}: cannot read case file", path.display()))?;
        Ok(CaseText { text, shown: path.display().to_string(), base: path.parent().map(Path::to_path_buf).unwrap_or_default() })
    }

    /// The text as `T`; a TOML or schema error names the file.
    fn parse<T: serde::de::DeserializeOwned>(&self) -> anyhow::Result<T> {
        toml::from_str(&self.text).map_err(|e| anyhow::anyhow!("{}: {}", self.shown, e.to_string().trim_end()))
    }
}

impl FibreCase {
    /// Load a fibre-wall case file; errors name the file and the offending field.
    pub fn load(path: &Path) -> anyhow::Result<FibreCase> {
        Self::from_text(&CaseText::read(path)?)
    }

    fn from_text(file: &CaseText) -> anyhow::Result<FibreCase> {
        FibreCase::build(file.parse()?, &file.base).with_context(|| format!("{}: invalid fibre-wall case", file.shown))
    }

    fn build(case: FibreCaseFile, base: &Path) -> anyhow::Result<FibreCase> {
        let w = &case.fibre_wall;
        let archetype = crate::archetypes::load_archetype(&w.archetype, base).context("[fibre_wall].archetype")?;
        let wall = rockfrag_fibre::FibreWall::new(&archetype, &w.configuration).context("[fibre_wall].configuration")?;
        let d = rockfrag_fibre::TransientSettings::default();
        let settings = rockfrag_fibre::TransientSettings::new(
            w.dt_s.unwrap_or(d.dt()),
            w.force_tolerance_kn.unwrap_or(d.force_tolerance()),
            w.displacement_tolerance_m.unwrap_or(d.displacement_tolerance()),
            w.max_iterations.unwrap_or(d.max_iterations()),
            w.max_halvings.unwrap_or(d.max_halvings()),
            w.line_search.unwrap_or(d.line_search()),
            false,
        )
        .context("[fibre_wall] solver settings")?;
        let e = &case.excitation;
        if e.kind != "record" {
            bail!("excitation type `{}`: a fibre-wall case takes a `record` excitation", e.kind);
        }
        for (name, given) in [
            ("frequency_ratio", e.frequency_ratio.is_some()),
            ("circular_frequency_rad_s", e.circular_frequency_rad_s.is_some()),
            ("amplitude_ratio", e.amplitude_ratio.is_some()),
            ("amplitude_g", e.amplitude_g.is_some()),
            ("center_time_s", e.center_time_s.is_some()),
            ("phase_rad", e.phase_rad.is_some()),
        ] {
            if given {
                bail!("`excitation.{name}` does not apply to a record excitation of a fibre wall (use `scale`)");
            }
        }
        let file = e.file.as_ref().context("`excitation.file` is required for a record")?;
        let record = read_record(&record_path(file, base))?;
        if record.quantity != rockfrag_records::Quantity::Acceleration {
            bail!("{}: a record excitation needs an acceleration (.AT2) file", file.display());
        }
        let scale = e.scale.unwrap_or(1.0);
        if !scale.is_finite() {
            bail!("`excitation.scale` = {scale}: must be finite");
        }
        let mut values = record.values;
        if let Some(duration) = e.duration_s {
            if !(duration.is_finite() && duration > 0.0) {
                bail!("`excitation.duration_s` = {duration}: must be finite and > 0");
            }
            values.truncate(truncated_len(duration, record.dt));
        }
        if values.len() < 2 {
            bail!("{}: the record has fewer than 2 samples", file.display());
        }
        Ok(FibreCase {
            archetype_ref: w.archetype.clone(),
            wall,
            record_file: file.display().to_string(),
            ground_acceleration_m_s2: values,
            record_dt: record.dt,
            scale,
            settings,
            history: w.history.as_ref().map(|h| base.join(h)),
        })
    }

    /// Run the case (`history`: record the [`rockfrag_fibre::FibreHistory`]).
    pub fn run(&self, history: bool) -> (FibreCaseResult, Option<rockfrag_fibre::FibreHistory>) {
        let t0 = std::time::Instant::now();
        let mut r = rockfrag_fibre::run_transient(&self.wall, &self.ground_acceleration_m_s2, self.record_dt, self.scale, &self.settings.with_history(history));
        let wall_time_s = t0.elapsed().as_secs_f64();
        let hist = r.history.take();
        let (status, status_detail) = match &r.status {
            rockfrag_fibre::TransientStatus::Completed => ("completed".to_owned(), None),
            rockfrag_fibre::TransientStatus::Failed { step, time, reason } => ("failed".to_owned(), Some(format!("step {step} at t = {time:.4} s: {reason}"))),
        };
        let units = std::collections::BTreeMap::from([
            ("dt_s", "s"),
            ("duration_s", "s"),
            ("period_soil_s", "s"),
            ("period_fixed_base_s", "s"),
            ("max_interstorey_drift", "1"),
            ("max_floor_acceleration_g", "g"),
            ("peak_roof_drift", "1"),
            ("peak_base_rotation_rad", "rad"),
            ("peak_inerter_force_kn", "kN"),
            ("uplift_fraction", "1"),
            ("wall_time_s", "s"),
        ]);
        let result = FibreCaseResult {
            archetype: self.wall.archetype().name().to_owned(),
            configuration: self.wall.configuration().name.clone(),
            record: self.record_file.clone(),
            scale: self.scale,
            dt_s: self.settings.dt(),
            duration_s: (self.ground_acceleration_m_s2.len() - 1) as f64 * self.record_dt,
            period_soil_s: self.wall.periods().first().copied().unwrap_or(f64::NAN),
            period_fixed_base_s: self.wall.fixed_base_periods().first().copied().unwrap_or(f64::NAN),
            status,
            status_detail,
            max_interstorey_drift: r.max_interstorey_drift,
            max_floor_acceleration_g: r.max_floor_acceleration_g,
            peak_roof_drift: r.peak_roof_drift,
            peak_base_rotation_rad: r.peak_base_rotation_rad,
            peak_inerter_force_kn: r.peak_inerter_force_kn,
            uplift_fraction: r.uplift_fraction,
            wall_time_s,
            units,
            response: r,
        };
        (result, hist)
    }
}

/// Samples of the first `duration` seconds of a record sampled at `dt` (t = 0 included).
fn truncated_len(duration: f64, dt: f64) -> usize {
    (duration / dt + 1e-9).floor() as usize + 1
}

/// The fibre-wall history as a unit-carrying table (`history`).
pub fn fibre_history_table(h: &rockfrag_fibre::FibreHistory) -> rockfrag_outputs::Table {
    use rockfrag_outputs::{Column, ColumnData as D, Table};
    Table::new("history")
        .with(Column::new("t_s", "s", "time", D::F64(h.time.clone())))
        .with(Column::new("roof_drift", "1", "roof drift ratio (u_roof - u_f)/H", D::F64(h.roof_drift.clone())))
        .with(Column::new("base_rotation_rad", "rad", "base rotation theta_b - theta_f", D::F64(h.base_rotation.clone())))
        .with(Column::new("floor1_acceleration_g", "g", "absolute floor-1 acceleration", D::F64(h.floor1_acceleration_g.clone())))
        .with(Column::new("inerter_force_kn", "kN", "inerter force on floor 1", D::F64(h.inerter_force_kn.clone())))
}

/// Human-readable summary of a fibre-wall result.
pub fn fibre_summary_text(r: &FibreCaseResult) -> String {
    let st = &r.response.stats;
    let mut s = format!("{} / {} under {} x {} ({:.2} s, dt {} s)\n", r.archetype, r.configuration, r.record, r.scale, r.duration_s, r.dt_s);
    s.push_str(&format!("  status                     {}{}\n", r.status, r.status_detail.as_deref().map(|d| format!(" ({d})")).unwrap_or_default()));
    s.push_str(&format!("  T1 with soil / fixed base  {:.4} / {:.4} s\n", r.period_soil_s, r.period_fixed_base_s));
    s.push_str(&format!("  max inter-storey drift     {:.5}\n", r.max_interstorey_drift));
    s.push_str(&format!("  max peak floor accel.      {:.4} g\n", r.max_floor_acceleration_g));
    s.push_str(&format!("  peak roof drift            {:.5}\n", r.peak_roof_drift));
    s.push_str(&format!("  peak base rotation         {:.5} rad\n", r.peak_base_rotation_rad));
    s.push_str(&format!("  peak inerter force         {:.2} kN{}\n", r.peak_inerter_force_kn, if r.response.fuse_yielded { " (fuse yielded)" } else { "" }));
    s.push_str(&format!("  uplift fraction            {:.4}\n", r.uplift_fraction));
    s.push_str(&format!(
        "  solver: {} steps, {} Newton iterations, {} factorisations, {} substeps (depth {}), {} line searches, {} clutch / {} damping switches\n",
        st.steps, st.newton_iterations, st.factorizations, st.substeps, st.max_halving_depth, st.line_searches, st.clutch_switches, st.damping_switches
    ));
    s.push_str(&format!("  wall time                  {:.3} s\n", r.wall_time_s));
    s
}
