//! The `responses` stage: every analytical structure × configuration × scale factor under each
//! selected record component (thesis Ch. 3–4 cloud analyses).
//!
//! One set of units per structure ([`StructureRuns`]), so editing one structure reruns only its
//! runs; the unit key covers the structure, its configurations, scale factors and solver
//! settings, chained on the record's bytes. A run that does not converge is a row with its
//! status, never an error.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{execute_parts, ExecutionCounts, PerRecordUnits};
use crate::plan::{plan_structures, Planned};
use crate::state::StageState;
use crate::study::Study;
use rockfrag_outputs::tables::responses::responses_table;
use rockfrag_outputs::Table;
use crate::structures::ModelSpec;
use rockfrag_outputs::tables::responses::ResponseRow;
use rockfrag_rocking::{simulate, InitialState, Model, SampledMotion, SolveStatus, SolverSettings};
use crate::study::G;
use serde::{Deserialize, Serialize};

/// One inerter configuration of a structure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    /// Name (column `configuration`).
    pub name: String,
    /// `none`, `single` or `clutched`.
    #[serde(default = "default_inerter")]
    pub inerter: String,
    /// Apparent mass ratio σ.
    #[serde(default)]
    pub sigma: f64,
}

fn default_inerter() -> String {
    "none".to_owned()
}

/// A structure of the study with its configurations, validated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    /// Name (column `structure`).
    pub name: String,
    /// The model (inerter fields overridden per configuration).
    pub model: ModelSpec,
    /// Configurations.
    pub configurations: Vec<Configuration>,
    /// Amplitude scale factors applied to every record.
    pub scale_factors: Vec<f64>,
    /// Solver relative tolerance.
    pub rtol: f64,
    /// Limit states for cloud and cloud-to-IDA fragilities (DCR = EDP / capacity).
    #[serde(default)]
    pub limit_states: Vec<LimitState>,
}

/// A demand limit state: `edp` (a responses column) reaching `capacity`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitState {
    /// EDP: `peak_rotation_rad`, `peak_r_theta_ddot_g`, `peak_rotation_over_alpha` or
    /// `peak_angular_acceleration_over_p2_alpha`.
    pub edp: String,
    /// Capacity in the EDP's unit.
    pub capacity: f64,
    /// IMs of the cloud-to-IDA fragilities, one name or a list (`im = "pga_g"` or
    /// `im = ["t_uni_s", "pga_g"]`), one cloud-to-IDA fragility each. Analytical structures:
    /// `pga_g`, `pgv_m_s` or `t_uni_s` (thesis Fig 4.16 uses t_uni, which is not proportional to
    /// the scale factor: every rerun's t_uni is that of the scaled record); `pga_g` when absent.
    /// Walls: `pga_g`, `pgv_m_s`, `sa_t1_g` (default `sa_t1_g` for drift, `pga_g` for PFA).
    #[serde(default, deserialize_with = "one_or_many", serialize_with = "one_or_many_ser", skip_serializing_if = "Vec::is_empty")]
    pub im: Vec<String>,
    /// Modelling dispersion β_U of the limit state (FEMA P-695 §7.3, P-58): every fragility of
    /// the limit state reports β_total = √(β_RR² + β_U²). Absent: 0 (the thesis considers
    /// record-to-record variability only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_modelling: Option<f64>,
    /// With `beta_modelling`: keep the IM at this non-exceedance probability when widening β
    /// (fragility rotation, Porter 2017); absent: the median is kept (rotation about 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation_percentile: Option<f64>,
}

/// `"a"` or `["a", "b"]` as a list.
fn one_or_many<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum OneOrMany {
        One(String),
        Many(Vec<String>),
    }
    Ok(match OneOrMany::deserialize(d)? {
        OneOrMany::One(s) => vec![s],
        OneOrMany::Many(v) => v,
    })
}

/// A one-element list is written as its element, so a single IM hashes as it always did.
fn one_or_many_ser<S: serde::Serializer>(v: &[String], s: S) -> Result<S::Ok, S::Error> {
    match v {
        [one] => s.serialize_str(one),
        many => many.serialize(s),
    }
}

impl LimitState {
    /// The EDP value of a run.
    pub fn edp_of(&self, r: &ResponseRow) -> Option<f64> {
        Some(match self.edp.as_str() {
            "peak_rotation_rad" => r.peak_rotation_rad,
            "peak_r_theta_ddot_g" => r.half_diagonal_m * r.peak_angular_acceleration_rad_s2 / G,
            "peak_rotation_over_alpha" => r.peak_rotation_rad / r.alpha_rad,
            "peak_angular_acceleration_over_p2_alpha" => r.peak_angular_acceleration_rad_s2 / (r.p_rad_s * r.p_rad_s * r.alpha_rad),
            _ => return None,
        })
    }

    /// The cloud-to-IDA IMs: [`LimitState::im`], or `pga_g` when none is given (a wall's limit
    /// states always name theirs: `WallEntry::resolve` fills its default).
    pub fn cloud_to_ida_ims(&self) -> Vec<&str> {
        if self.im.is_empty() {
            vec!["pga_g"]
        } else {
            self.im.iter().map(String::as_str).collect()
        }
    }

    /// Check the modelling-uncertainty keys: β_U ≥ 0 finite, percentile in (0, 1) and only
    /// with β_U.
    pub fn validate_uncertainty(&self) -> Result<(), String> {
        if let Some(b) = self.beta_modelling {
            if !(b.is_finite() && b >= 0.0) {
                return Err(format!("beta_modelling must be finite and >= 0; got {b}"));
            }
        }
        match (self.rotation_percentile, self.beta_modelling) {
            (Some(p), _) if !(p > 0.0 && p < 1.0) => Err(format!("rotation_percentile must be in (0, 1); got {p}")),
            (Some(_), None) => Err("rotation_percentile needs beta_modelling".to_owned()),
            _ => Ok(()),
        }
    }

    /// Name in tables, e.g. `peak_rotation_rad>=0.0075`.
    pub fn name(&self) -> String {
        format!("{}>={}", self.edp, self.capacity)
    }
}

impl Structure {
    /// The model of one configuration.
    pub fn model_of(&self, c: &Configuration) -> Result<Model, String> {
        self.model.with_inerter(&c.inerter, c.sigma).to_model()
    }
}

/// The `responses` stage: the units of every analytical structure ([`StructureRuns`]) over the
/// selected records, one table (`responses`).
#[derive(Debug, Clone, Copy, Default)]
pub struct ResponsesStage;

impl ResponsesStage {
    fn parts(ctx_study: &Study, records: &crate::plan::RecordsPlan) -> Vec<(StructureRuns, crate::plan::RecordsPlan)> {
        ctx_study.structures.iter().map(|s| (StructureRuns { structure: s.clone() }, records.clone())).collect()
    }
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: StructureRuns::NAME,
    version: StructureRuns::VERSION,
    depends_on: &[super::RecordsStage::NAME],
    outputs: &["responses.parquet"],
    wave: Wave::PerRecord,
};

impl Stage for ResponsesStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &Study) -> bool {
        super::has_structures(study)
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(plan_structures(&Self::parts(ctx.study, ctx.records), |s| s.structure.name.as_str(), ctx.records))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        let mut rows: Vec<ResponseRow> = Vec::new();
        execute_parts(&Self::parts(ctx.study, ctx.records), ctx, counts, |s, runs| {
            rows.extend(runs.into_iter().map(|mut r| {
                r.record_id = s.record_id.clone();
                r
            }))
        })?;
        Ok(vec![responses_table(&rows)])
    }
}

/// The units of the responses stage for one structure.
#[derive(Debug, Clone)]
pub struct StructureRuns {
    /// The structure.
    pub structure: Structure,
}

/// Name of a solver status in tables, and its detail.
pub fn status_name(status: &SolveStatus) -> (&'static str, Option<String>) {
    match status {
        SolveStatus::Completed => ("completed", None),
        SolveStatus::Overturned { t } => ("overturned", Some(format!("overturned at t = {t:.4} s"))),
        SolveStatus::MaxStepsExceeded { t, steps } => ("max_steps_exceeded", Some(format!("{steps} steps exhausted at t = {t:.4} s"))),
        SolveStatus::StepSizeUnderflow { t } => ("step_size_underflow", Some(format!("step size underflow at t = {t:.6} s"))),
        #[allow(unreachable_patterns)]
        other => ("other", Some(format!("{other:?}"))),
    }
}

fn model_kind(model: &Model) -> &'static str {
    match model {
        Model::RigidBlock(_) => "rigid_block",
        Model::PostTensionedWall(_) => "post_tensioned_wall",
        Model::FlexibleOscillator(_) => "flexible_oscillator",
    }
}

/// One run of `model` (configuration `c` of `structure`) under `record` scaled by `scale`; the
/// row's `record_id` is left empty for the caller.
pub fn run_one(
    structure: &Structure,
    c: &Configuration,
    model: &Model,
    record: &rockfrag_records::Record,
    scale: f64,
    settings: &SolverSettings,
) -> anyhow::Result<ResponseRow> {
    let motion = SampledMotion::new(record.values.clone(), record.dt, scale)?;
    let sim = simulate(model, &motion, &InitialState::at_rest(), settings, false);
    let r = sim.response;
    let (status, status_detail) = status_name(&r.status);
    Ok(ResponseRow {
        structure: structure.name.clone(),
        configuration: c.name.clone(),
        record_id: String::new(),
        scale_factor: scale,
        model: model_kind(model).to_owned(),
        alpha_rad: model.slenderness(),
        p_rad_s: model.frequency_parameter(),
        half_diagonal_m: model.half_diagonal(),
        sigma: c.sigma,
        status: status.to_owned(),
        status_detail,
        uplifted: r.uplifted,
        overturned: r.overturned,
        peak_rotation_rad: r.peak_rotation_rad,
        peak_angular_acceleration_rad_s2: r.peak_angular_acceleration_rad_s2,
        impacts: r.impacts,
        peak_inerter_force_n_per_kg: r.peak_inerter_force,
        peak_base_shear_w: r.peak_base_shear,
        uplift_acceleration_g: model.uplift_threshold() / G,
        t_uni_s: t_uni(record, scale, model.uplift_threshold())?,
        pgv_m_s: scale * rockfrag_ims::pgv(&rockfrag_ims::GroundMotion::new(&record.values, record.dt)?),
    })
}

/// Solver settings of a structure.
pub fn solver_settings(structure: &Structure) -> anyhow::Result<SolverSettings> {
    Ok(SolverSettings::with_tolerances(structure.rtol, structure.rtol * 1e-3)?)
}

/// t_uni of the record scaled by `scale` at `threshold` (m/s²): |s·a| > T ⇔ |a| > T/s.
pub(crate) fn t_uni(record: &rockfrag_records::Record, scale: f64, threshold: f64) -> anyhow::Result<f64> {
    let motion = rockfrag_ims::GroundMotion::new(&record.values, record.dt)?;
    Ok(rockfrag_ims::uniform_duration(&motion, threshold / scale)?)
}

impl PerRecordUnits for StructureRuns {
    const NAME: &'static str = "responses";
    // 3: simultaneous events all applied (a clutch switch coinciding with another event was
    // lost); blocks default to r_σ (eq 3.29) at every impact, clutched or not.
    // 4: PGV of the scaled record in every row (p·PGV/(g·tanα) written to responses.parquet).
    const VERSION: u32 = 4;
    type Output = Vec<ResponseRow>;

    fn params(&self) -> serde_json::Value {
        // limit states do not change the responses: keep them out of the key
        let structure = Structure { limit_states: Vec::new(), ..self.structure.clone() };
        serde_json::to_value(&structure).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<Vec<ResponseRow>> {
        let settings = solver_settings(&self.structure)?;
        let mut rows = Vec::new();
        for c in &self.structure.configurations {
            let model = self.structure.model_of(c).map_err(anyhow::Error::msg)?;
            for &scale in &self.structure.scale_factors {
                rows.push(run_one(&self.structure, c, &model, record, scale, &settings)?);
            }
        }
        Ok(rows)
    }
}
