//! Reruns of a structure's records at a scale factor, shared by every fragility method that
//! scales records (cloud-to-IDA, multiple-stripe analysis, IDA): the model of a configuration is
//! built once, and every run is cached under `reruns` (analytical) or `wall_reruns` (walls)
//! with a key of the structure, configuration, record unit key and the scale's bits — so the
//! same record at the same scale is computed once whichever method asks for it.
use super::demand_models_stage::Run;
use super::wall_responses_stage::run_wall;
use super::{run_one, solver_settings, LimitState, PerRecordUnits, StructureRuns, Structure, WallRuns};
use crate::cache::Cache;
use crate::hash::stage_key;
use crate::inputs::InputFile;
use crate::plan::SelectedRecord;
use crate::walls::WallStructure;
use rockfrag_fragility::RerunOutcome;
use rockfrag_outputs::tables::responses::ResponseRow;
use rockfrag_outputs::tables::wall_responses::WallResponseRow;
use std::collections::HashMap;

/// A structure whose records can be rerun at a scale factor: analytical or a fibre wall.
pub(crate) enum Subject<'a> {
    /// An analytical rocking structure.
    Analytical { structure: &'a Structure, settings: rockfrag_rocking::SolverSettings, params: serde_json::Value },
    /// A fibre wall.
    Wall { wall: &'a WallStructure, params: serde_json::Value },
}

/// The model of one configuration, built once per configuration.
pub(crate) enum Built {
    /// Analytical model.
    Analytical(rockfrag_rocking::Model),
    /// Fibre wall.
    Wall(rockfrag_fibre::FibreWall),
}

/// A rerun's row, cached under `reruns` (analytical) or `wall_reruns` (walls).
pub(crate) enum Rerun {
    /// Analytical run.
    Analytical(ResponseRow),
    /// Wall run.
    Wall(WallResponseRow),
    /// Not cached, and owned by another shard of this wave (never seen by a plain run, whose
    /// process owns every unit): the record's trace stops here in this shard.
    LeftToOtherShard,
}

impl Rerun {
    /// The rerun as the fragility procedures see it for limit state `ls`.
    pub(crate) fn outcome(&self, ls: &LimitState) -> RerunOutcome {
        match self {
            Rerun::Analytical(r) if r.overturned => RerunOutcome::Collapse,
            Rerun::Analytical(r) if r.status != "completed" => RerunOutcome::NotConverged(r.status_detail.clone().unwrap_or(r.status.clone())),
            Rerun::Analytical(r) => RerunOutcome::Dcr(ls.edp_of(r).unwrap_or(f64::NAN) / ls.capacity),
            Rerun::Wall(r) if r.status != "completed" => RerunOutcome::NotConverged(r.status_detail.clone().unwrap_or(r.status.clone())),
            Rerun::Wall(r) => RerunOutcome::Dcr(wall_edp(r, &ls.edp) / ls.capacity),
            Rerun::LeftToOtherShard => RerunOutcome::NotConverged("left to another shard".to_owned()),
        }
    }
}

/// An EDP of a wall run by its `wall_responses` column name.
fn wall_edp(r: &WallResponseRow, edp: &str) -> f64 {
    match edp {
        "max_interstorey_drift" => r.max_interstorey_drift,
        "max_floor_acceleration_g" => r.max_floor_acceleration_g,
        "peak_roof_drift" => r.peak_roof_drift,
        "peak_base_rotation_rad" => r.peak_base_rotation_rad,
        _ => f64::NAN,
    }
}

impl<'a> Subject<'a> {
    /// The subject of an analytical structure.
    pub(crate) fn analytical(structure: &'a Structure) -> anyhow::Result<Self> {
        let params = StructureRuns { structure: structure.clone() }.params();
        Ok(Subject::Analytical { structure, settings: solver_settings(structure)?, params })
    }

    /// The subject of a wall.
    pub(crate) fn wall(wall: &'a WallStructure) -> Self {
        Subject::Wall { wall, params: WallRuns::new(wall.clone()).params() }
    }

    /// Structure name.
    pub(crate) fn name(&self) -> &str {
        match self {
            Subject::Analytical { structure, .. } => &structure.name,
            Subject::Wall { wall, .. } => &wall.name,
        }
    }

    /// Configuration names.
    pub(crate) fn configurations(&self) -> Vec<String> {
        match self {
            Subject::Analytical { structure, .. } => structure.configurations.iter().map(|c| c.name.clone()).collect(),
            Subject::Wall { wall, .. } => wall.configurations.clone(),
        }
    }

    /// Limit states.
    pub(crate) fn limit_states(&self) -> &[LimitState] {
        match self {
            Subject::Analytical { structure, .. } => &structure.limit_states,
            Subject::Wall { wall, .. } => &wall.limit_states,
        }
    }

    /// True for a fibre wall.
    pub(crate) fn is_wall(&self) -> bool {
        matches!(self, Subject::Wall { .. })
    }

    /// IMs of the plain cloud fragilities.
    pub(crate) fn cloud_ims(&self) -> &'static [(&'static str, &'static str)] {
        match self {
            Subject::Analytical { .. } => &[("t_uni_s", "s"), ("pga_g", "g")],
            Subject::Wall { .. } => &crate::walls::WALL_IMS,
        }
    }

    /// Build the model of configuration `index`.
    pub(crate) fn build(&self, index: usize) -> anyhow::Result<Built> {
        Ok(match self {
            Subject::Analytical { structure, .. } => Built::Analytical(structure.model_of(&structure.configurations[index]).map_err(anyhow::Error::msg)?),
            Subject::Wall { wall, .. } => Built::Wall(rockfrag_fibre::FibreWall::new(&wall.archetype, &wall.configurations[index])?),
        })
    }
}

/// Runs the records of one configuration of a subject at scale factors, cache-first: what every
/// rerunning fragility method needs.
pub(crate) struct RecordRunner<'a> {
    /// The structure.
    pub subject: &'a Subject<'a>,
    /// Configuration index.
    pub index: usize,
    /// Configuration name.
    pub configuration: &'a str,
    /// Its model.
    pub built: &'a Built,
    /// The configuration's scale-1 runs (record `i` of the methods is `group[i]`).
    pub group: &'a [&'a Run],
    /// Selected records by id.
    pub selected: &'a HashMap<&'a str, &'a SelectedRecord>,
    /// Inputs.
    pub inputs: &'a [InputFile],
    /// Cache.
    pub cache: &'a Cache,
    /// The stage's progress, counted in record traces ([`super::fragility_methods::trace_units`]).
    pub progress: Option<&'a crate::progress::StageProgress>,
}

impl RecordRunner<'_> {
    /// One more record trace (or fit) done.
    pub fn traced(&self) {
        if let Some(p) = self.progress {
            p.inc(1);
        }
    }

    fn selected_of(&self, i: usize) -> anyhow::Result<&SelectedRecord> {
        let id = self.group[i].record_id.as_str();
        self.selected.get(id).copied().ok_or_else(|| anyhow::anyhow!("record `{id}` not selected"))
    }

    /// Whether this process computes record `i`'s reruns: always, unless it is a shard of a
    /// wave and another shard owns the record's trace (see [`crate::shard`]).
    fn owns(&self, i: usize) -> bool {
        self.cache.share().is_none_or(|s| s.owns(&format!("{}/{}", self.subject.name(), self.configuration), i))
    }

    /// Record `i` of the group run at `scale`, cache-first.
    pub(crate) fn run(&self, i: usize, scale: f64) -> anyhow::Result<Rerun> {
        let sel = self.selected_of(i)?;
        let record_id = &self.group[i].record_id;
        let scale_key = format!("{:016x}", scale.to_bits());
        let owned = |stage: &str, key: &str| {
            let Some(s) = self.cache.share() else { return true };
            match (self.cache.contains(stage, key), self.owns(i)) {
                (true, _) => s.cached(),
                (false, true) => s.computed(),
                (false, false) => {
                    s.left();
                    return false;
                }
            }
            true
        };
        match (self.subject, self.built) {
            (Subject::Analytical { structure, settings, params }, Built::Analytical(model)) => {
                let c = &structure.configurations[self.index];
                let key = stage_key("reruns", StructureRuns::VERSION, &serde_json::json!({ "structure": params, "configuration": c }), &[&sel.unit_key, &scale_key]);
                if !owned("reruns", &key) {
                    return Ok(Rerun::LeftToOtherShard);
                }
                self.cache
                    .get_or_put("reruns", &key, || {
                        let mut r = run_one(structure, c, model, self.inputs[sel.input].record()?, scale, settings)?;
                        r.record_id = record_id.to_owned();
                        Ok(r)
                    })
                    .map(Rerun::Analytical)
            }
            (Subject::Wall { wall, params }, Built::Wall(model)) => {
                let c = &wall.configurations[self.index];
                let key = stage_key("wall_reruns", WallRuns::VERSION, &serde_json::json!({ "wall": params, "configuration": c }), &[&sel.unit_key, &scale_key]);
                if !owned("wall_reruns", &key) {
                    return Ok(Rerun::LeftToOtherShard);
                }
                self.cache
                    .get_or_put("wall_reruns", &key, || {
                        let mut r = run_wall(wall, model, c, self.inputs[sel.input].record()?, scale)?;
                        r.record_id = record_id.to_owned();
                        Ok(r)
                    })
                    .map(Rerun::Wall)
            }
            _ => anyhow::bail!("internal: model kind does not match structure `{}`", self.subject.name()),
        }
    }

    /// The IM `im` of record `i` scaled by `scale`: `scale × IM(1)` for an amplitude-proportional
    /// IM; for `t_uni_s` the uniform duration of the scaled record above the model's uplift
    /// acceleration (eq 4.21), computed as for the cloud.
    pub(crate) fn im_at(&self, i: usize, im: &str, scale: f64) -> anyhow::Result<f64> {
        if im == "t_uni_s" {
            let Built::Analytical(model) = self.built else {
                anyhow::bail!("t_uni of a scaled record is available for analytical structures only (`{}`)", self.subject.name());
            };
            let sel = self.selected_of(i)?;
            return super::responses_stage::t_uni(self.inputs[sel.input].record()?, scale, model.uplift_threshold());
        }
        Ok(scale * self.group[i].ims.get(im).copied().unwrap_or(f64::NAN))
    }
}
