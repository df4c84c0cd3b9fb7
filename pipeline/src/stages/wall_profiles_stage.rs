//! The `wall_profiles` stage: the thesis' first Ch. 7 study (§7.5 design validation and §7.7
//! preliminary assessment, Figs 7.11–7.24).
//!
//! For every `[wall_profiles]` entry (a `[[walls]]` wall and the building whose design it is):
//! 1. **Record selection** (§7.5): k = 7 of the study's selected record components (for the
//!    default study: the shipped thesis-set horizontal components), unscaled, whose mean
//!    S_d(T, 2 %) best matches the building site's 2 %-damped EN 1998-1 displacement spectrum
//!    S_De(T, 2 %) over 0.1–2.5 s by relative MSE (tolerance 1 %), with
//!    [`crate::design::select_among`]: exhaustive when C(n, k) is small, else a multi-start swap
//!    search whose optimality gap (MSE − a proven lower bound) is reported. §7.5 says nothing of
//!    amplitude scaling ("records are chosen so the mean spectral displacement demand is
//!    consistent with the … spectrum"), so the records are run unscaled, as selected.
//! 2. **Runs**: every configuration of the wall (those of its `[[walls]]` entry; for the shipped
//!    archetypes bare, inerter σ = 1/2/2, clutched σ = 0.5/1/1 with fuses) under each selected
//!    record, through the fibre model's transient ([`rockfrag_fibre::integrate`]) with the
//!    wall's solver settings. One cached unit per (wall, record) under `cache/wall_profiles/`,
//!    keyed like a `wall_responses` unit (archetype, configurations, solver settings, record
//!    bytes). The `wall_responses` cache cannot be reused: its runs
//!    ([`rockfrag_fibre::FibreResponse`]) carry no peak floor displacements, which Figs 7.11 and
//!    7.17 need; the observer here records them together with the quantities `run_transient`
//!    records (floor accelerations, storey shears and moments, by the same formulas).
//! 3. **Profiles** (what the figures plot): per storey, the mean over the records of the peak
//!    floor displacement relative to the foundation, peak absolute floor acceleration (and
//!    PFA/PGA, Fig 7.14), peak storey shear and peak moment at the storey's bottom; failed runs
//!    are excluded from the means (`n_completed`). The DDBD design values of the building
//!    (Δ_i, Σ F_j, Σ F_j (h_j − h_bottom)) are given beside them (Figs 7.11–7.13).
//!
//! `rockfrag run --wall-records N` (the reduced CI run) still selects 7 records (cheap), but runs
//! only the first N of them (record-id order); N = 0 writes the selection and empty profiles.
//!
//! The stage key covers the records stage key (every record's bytes and the study's selection),
//! the selection settings, the buildings and the walls' run parameters.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{execute, ExecutionCounts, PerRecordUnits, RecordsStage, Unit};
use crate::plan::Planned;
use crate::state::StageState;
use crate::design::{record_spectrum_m, relative_mse, select_among, selection_periods, RecordSelection, SelectionCandidate, SELECTION_DAMPING};
use crate::walls::WallStructure;
use anyhow::Context;
use rayon::prelude::*;
use rockfrag_design::{BuildingSpec, SelectionSettings};
use rockfrag_outputs::tables::wall_profiles::{WallProfileRecordRow, WallProfileRow, WallSelectionRow};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Stage name (also the cache folder of its runs).
pub const NAME: &str = "wall_profiles";
/// Code version.
pub const VERSION: u32 = 1;
/// Tables written.
pub const OUTPUTS: &[&str] = &["wall_selection.parquet", "wall_profile_records.parquet", "wall_profiles.parquet"];

/// `[wall_profiles]` as written in a study.
///
/// ```toml
/// [wall_profiles]
/// walls = [
///   { wall = "wall_3", building = "@thesis-3" },   # a [[walls]] name; @thesis-N or a building TOML
/// ]
/// records = 7                      # k (thesis §7.5)
/// period_range_s = [0.1, 2.5]      # matching range (thesis §7.5)
/// tolerance = 0.01                 # on the relative MSE (thesis §7.5)
/// restarts = 1000                  # random restarts of the swap search (rockfrag's effort)
/// seed = 75                        # their generator's seed
/// ```
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallProfilesEntry {
    walls: Vec<ProfileWallEntry>,
    records: Option<usize>,
    period_range_s: Option<Vec<f64>>,
    tolerance: Option<f64>,
    restarts: Option<usize>,
    seed: Option<u64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileWallEntry {
    wall: String,
    building: String,
}

/// One wall of the profiles study, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileWall {
    /// `[[walls]]` name.
    pub wall: String,
    /// Building reference as written.
    pub building_ref: String,
    /// The building (design target of the selection, DDBD reference values).
    pub building: BuildingSpec,
}

/// `[wall_profiles]`, resolved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WallProfiles {
    /// Walls and their buildings.
    pub walls: Vec<ProfileWall>,
    /// Selection settings.
    pub selection: SelectionSettings,
}

impl WallProfilesEntry {
    /// Validate against the study's walls; `base` resolves relative building paths. Errors are
    /// (key, message).
    pub fn resolve(&self, walls: &[WallStructure], base: &std::path::Path) -> Result<WallProfiles, (String, String)> {
        let err = |k: &str, m: String| (format!("wall_profiles.{k}"), m);
        if self.walls.is_empty() {
            return Err(err("walls", "list at least one { wall, building }".to_owned()));
        }
        let mut resolved = Vec::new();
        for (i, w) in self.walls.iter().enumerate() {
            if !walls.iter().any(|s| s.name == w.wall) {
                let names: Vec<&str> = walls.iter().map(|s| s.name.as_str()).collect();
                return Err(err(&format!("walls[{i}].wall"), format!("`{}` is not a [[walls]] name ({names:?})", w.wall)));
            }
            if resolved.iter().any(|r: &ProfileWall| r.wall == w.wall) {
                return Err(err(&format!("walls[{i}].wall"), format!("`{}` listed twice", w.wall)));
            }
            let reference = if w.building.starts_with('@') { w.building.clone() } else { base.join(&w.building).display().to_string() };
            let building = crate::design::load_building(&reference).map_err(|e| err(&format!("walls[{i}].building"), format!("{e:#}")))?;
            resolved.push(ProfileWall { wall: w.wall.clone(), building_ref: w.building.clone(), building });
        }
        let thesis = SelectionSettings::thesis();
        let k = self.records.unwrap_or(thesis.k);
        let (lo, hi) = match self.period_range_s.as_deref() {
            None => (thesis.period_min, thesis.period_max),
            Some(&[a, b]) => (a, b),
            Some(other) => return Err(err("period_range_s", format!("expected [min, max] in seconds, got {other:?}"))),
        };
        let grid = selection_periods().map_err(|e| err("period_range_s", format!("{e:#}")))?;
        if !grid.iter().any(|t| *t >= lo && *t <= hi) {
            return Err(err("period_range_s", format!("[{lo}, {hi}] contains no period of the 0.02-5 s selection grid")));
        }
        let selection = SelectionSettings::new(k, lo, hi, self.tolerance.unwrap_or(thesis.tolerance), thesis.exhaustive_limit)
            .map_err(|e| err("records / period_range_s / tolerance", e.to_string()))?
            .with_restarts(self.restarts.unwrap_or(thesis.restarts))
            .with_seed(self.seed.unwrap_or(thesis.seed));
        Ok(WallProfiles { walls: resolved, selection })
    }
}

/// Peaks of one run of one configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProfileRun {
    /// Configuration name.
    pub configuration: String,
    /// σ.
    pub sigma: f64,
    /// Clutched.
    pub clutched: bool,
    /// `completed` or `failed`.
    pub status: String,
    /// Step, time and reason of a failure.
    pub status_detail: Option<String>,
    /// PGA of the record (g = 9.80665 m/s², as `intensity_measures.pga_g`).
    pub pga_g: f64,
    /// Peak |u_i − u_f| per floor (m).
    pub floor_displacement_m: Vec<f64>,
    /// Peak |ü_i + ü_g|/g per floor (g).
    pub floor_acceleration_g: Vec<f64>,
    /// Peak |shear| per storey element (kN).
    pub storey_shear_kn: Vec<f64>,
    /// Peak |moment at the bottom of each storey| (kN·m).
    pub storey_moment_kn_m: Vec<f64>,
}

/// One run: the fibre transient of `model` under the unscaled `record` with an observer that
/// records the profile peaks (the floor accelerations, shears and moments by the formulas of
/// `rockfrag_fibre::run_transient`, plus floor displacements relative to the foundation).
pub fn run_profile(model: &rockfrag_fibre::FibreWall, record: &rockfrag_records::Record, settings: &rockfrag_fibre::TransientSettings) -> ProfileRun {
    let mut structure = model.structure().clone();
    let d = model.dofs();
    let n = d.floors.len();
    // accelerations in g of the standard gravity the records are converted with (as
    // `run_transient` reports them), not the archetype's `loads.g_m_s2` (weights → masses)
    let g = rockfrag_records::STANDARD_GRAVITY;
    let (mut disp, mut acc, mut shear, mut moment) = (vec![0.0f64; n], vec![0.0f64; n], vec![0.0f64; n], vec![0.0f64; n]);
    let mut observer = |v: &rockfrag_fibre::StepView, st: &rockfrag_fibre::Structure| {
        let uf = d.foundation[0].map(|i| v.u[i]).unwrap_or(0.0);
        for (i, f) in d.floors.iter().enumerate() {
            disp[i] = disp[i].max((v.u[f[0]] - uf).abs());
            acc[i] = acc[i].max(((v.a[f[0]] + v.ground_acceleration) / g).abs());
        }
        for (i, b) in st.beams.iter().enumerate().take(n) {
            shear[i] = shear[i].max(b.shear().abs());
            moment[i] = moment[i].max(b.basic_force()[1].abs());
        }
    };
    let (status, _) = rockfrag_fibre::integrate(&mut structure, &record.values, record.dt, 1.0, settings, &mut observer);
    let (status, status_detail) = match &status {
        rockfrag_fibre::TransientStatus::Completed => ("completed", None),
        rockfrag_fibre::TransientStatus::Failed { step, time, reason } => ("failed", Some(format!("step {step} at t = {time:.4} s: {reason}"))),
        #[allow(unreachable_patterns)]
        other => ("failed", Some(format!("{other:?}"))),
    };
    let c = model.configuration();
    ProfileRun {
        configuration: c.name.clone(),
        sigma: c.apparent_mass_ratio,
        clutched: c.clutched,
        status: status.to_owned(),
        status_detail,
        pga_g: rockfrag_ims::GroundMotion::new(&record.values, record.dt).map(|gm| rockfrag_ims::pga(&gm)).unwrap_or(f64::NAN) / g,
        floor_displacement_m: disp,
        floor_acceleration_g: acc,
        storey_shear_kn: shear,
        storey_moment_kn_m: moment,
    }
}

/// The per-record runs of one wall (every configuration under one record).
#[derive(Debug)]
pub struct WallProfileRuns {
    /// The wall.
    pub wall: WallStructure,
    models: std::sync::OnceLock<Result<Vec<(String, rockfrag_fibre::FibreWall)>, String>>,
}

impl WallProfileRuns {
    /// The runs of `wall`.
    pub fn new(wall: WallStructure) -> Self {
        Self { wall, models: std::sync::OnceLock::new() }
    }
}

impl PerRecordUnits for WallProfileRuns {
    const NAME: &'static str = NAME;
    // the fibre runs are those of `wall_responses`: its version (the transient's behaviour) is
    // part of this unit's version, so a change to the wall model refreshes the profiles too
    const VERSION: u32 = 100 * <super::WallRuns as PerRecordUnits>::VERSION + VERSION;
    type Output = Vec<ProfileRun>;

    fn params(&self) -> serde_json::Value {
        // as a wall_responses unit: limit states, the record limit and scale factors (profiles
        // run unscaled records) do not change a record's runs
        let wall = WallStructure { limit_states: Vec::new(), max_records: None, scale_factors: vec![1.0], ..self.wall.clone() };
        serde_json::to_value(&wall).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<Vec<ProfileRun>> {
        let models = self
            .models
            .get_or_init(|| super::wall_responses_stage::models(&self.wall).map_err(|e| format!("{e:#}")))
            .as_deref()
            .map_err(|e| anyhow::anyhow!("wall `{}`: {e}", self.wall.name))?;
        Ok(models.iter().map(|(_, m)| run_profile(m, record, &self.wall.settings)).collect())
    }
}

fn wall_of<'a>(study: &'a crate::study::Study, name: &str) -> anyhow::Result<&'a WallStructure> {
    study.walls.iter().find(|w| w.name == name).with_context(|| format!("[wall_profiles]: no wall `{name}`"))
}

/// The `wall_profiles` stage (only with `[wall_profiles]`): the record selection of every
/// profile building and the fibre runs of its wall under them ([`WallProfileRuns`], wave 1 of a
/// sharded run), three tables ([`OUTPUTS`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct WallProfilesStage;

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: NAME,
    version: VERSION,
    depends_on: &[RecordsStage::NAME],
    outputs: OUTPUTS,
    wave: Wave::Reruns,
};

impl Stage for WallProfilesStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &crate::study::Study) -> bool {
        study.wall_profiles.is_some()
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        planned_state(ctx.study, ctx.records)?.context("[wall_profiles] is missing")
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<rockfrag_outputs::Table>> {
        let profiles = ctx.study.wall_profiles.as_ref().context("[wall_profiles] is missing")?;
        let (tables, c) = tables(ctx.study, profiles, ctx.inputs, ctx.records, ctx.cache, ctx.progress)?;
        *counts = c;
        Ok(tables)
    }
}

/// The stage's expected state (no work done), or `None` without `[wall_profiles]`.
fn planned_state(study: &crate::study::Study, records: &crate::plan::RecordsPlan) -> anyhow::Result<Option<crate::state::StageState>> {
    let Some(profiles) = &study.wall_profiles else { return Ok(None) };
    let mut walls = Vec::new();
    for p in &profiles.walls {
        let wall = wall_of(study, &p.wall)?;
        walls.push(serde_json::json!({
            "wall": p.wall,
            "building_ref": p.building_ref,
            "building": p.building,
            "runs": WallProfileRuns::new(wall.clone()).params(),
            "max_records": wall.max_records,
        }));
    }
    let params = serde_json::json!({
        "selection": profiles.selection,
        "periods": selection_periods()?,
        "damping": SELECTION_DAMPING,
        "walls": walls,
        // the DDBD reference columns come from the design stage's equations
        "design_version": rockfrag_design::DESIGN_VERSION,
    });
    Ok(Some(crate::plan::plan_aggregate(NAME, VERSION, params, &[(RecordsStage::NAME, &records.state)])))
}

/// The stage's tables (computing or reading cached runs), and the unit counts.
fn tables(
    study: &crate::study::Study,
    profiles: &WallProfiles,
    inputs: &[crate::inputs::InputFile],
    records: &crate::plan::RecordsPlan,
    cache: &crate::cache::Cache,
    progress: &crate::progress::Progress,
) -> anyhow::Result<(Vec<rockfrag_outputs::Table>, ExecutionCounts)> {
    use rockfrag_outputs::tables::wall_profiles as t;
    let catalogue = rockfrag_catalogue::Catalogue::shipped()?;
    let periods = selection_periods()?;
    // 2 % spectral displacements of every candidate (parallel, record-id order kept)
    let candidates: Vec<SelectionCandidate> = records
        .selected
        .par_iter()
        .map(|s| -> anyhow::Result<SelectionCandidate> {
            let record = inputs[s.input].record()?;
            let entry = s.matched.rsn().and_then(|r| catalogue.get(r));
            Ok(SelectionCandidate {
                record_id: s.record_id.clone(),
                rsn: s.matched.rsn().unwrap_or(0),
                earthquake: entry.map(|e| e.earthquake.clone()).unwrap_or_default(),
                station: entry.map(|e| e.station.clone()).unwrap_or_default(),
                component: s.summary.component.clone().unwrap_or_default(),
                spectrum_m: record_spectrum_m(record, &periods).with_context(|| format!("{}: spectrum", s.record_id))?,
            })
        })
        .collect::<anyhow::Result<_>>()?;
    if profiles.selection.k > candidates.len() {
        anyhow::bail!("[wall_profiles]: {} records requested but the study selects only {} record components", profiles.selection.k, candidates.len());
    }
    let mut selections: BTreeMap<String, RecordSelection> = BTreeMap::new();
    // the DDBD reference values; a building whose design fails leaves them NaN (they are a
    // comparison, not an input of the runs)
    let mut designs: BTreeMap<String, Option<rockfrag_design::WallDesign>> = BTreeMap::new();
    let (mut selection_rows, mut record_rows, mut profile_rows) = (Vec::new(), Vec::new(), Vec::new());
    let mut counts = ExecutionCounts::default();
    let mut tally = crate::shard::LeftTally::default();
    for p in &profiles.walls {
        let wall = wall_of(study, &p.wall)?;
        // buildings with the same target spectrum (the three thesis buildings share their site)
        // share one selection
        let target = crate::design::target_spectrum_m(&p.building, &periods)?;
        let key = target.iter().map(|v| format!("{:016x}", v.to_bits())).collect::<String>();
        if !selections.contains_key(&key) {
            let chosen = select_among(&p.building, &profiles.selection, candidates.clone()).with_context(|| format!("[wall_profiles] {}: record selection", p.wall))?;
            selections.insert(key.clone(), chosen);
        }
        let sel = &selections[&key];
        let design_key = serde_json::to_string(&p.building).unwrap_or_default();
        if !designs.contains_key(&design_key) {
            designs.insert(design_key.clone(), rockfrag_design::design(&p.building).ok());
        }
        let design = designs[&design_key].as_ref();
        let chosen: Vec<usize> = sel.selection.records.clone();
        let limit = wall.max_records.unwrap_or(usize::MAX).min(chosen.len());
        let run_idx = &chosen[..limit];
        let s = &sel.settings;
        for (rank, &i) in chosen.iter().enumerate() {
            let c = &sel.candidates[i];
            selection_rows.push(WallSelectionRow {
                structure: p.wall.clone(),
                building: p.building_ref.clone(),
                record_id: c.record_id.clone(),
                rsn: u64::from(c.rsn),
                earthquake: c.earthquake.clone(),
                station: c.station.clone(),
                component: c.component.clone(),
                run: rank < limit,
                record_mse: relative_mse(&c.spectrum_m, &sel.target_m, &sel.periods, s.period_min, s.period_max),
                selection_mse: sel.selection.mean_squared_error,
                tolerance: s.tolerance,
                within_tolerance: sel.selection.within_tolerance,
                greedy_swap_mse: sel.selection.greedy_swap_mean_squared_error,
                lower_bound_mse: sel.selection.lower_bound,
                optimality_gap_mse: sel.selection.optimality_gap,
                starts: sel.selection.starts as u64,
                starts_at_best: sel.selection.starts_at_best as u64,
                search: sel.search_name().to_owned(),
                n_candidates: sel.candidates.len() as u64,
                period_min_s: s.period_min,
                period_max_s: s.period_max,
                damping: SELECTION_DAMPING,
            });
        }
        // the runs: one cached unit per (wall, record)
        let selected: Vec<&crate::plan::SelectedRecord> = run_idx
            .iter()
            .map(|&i| records.selected.iter().find(|r| r.record_id == sel.candidates[i].record_id).context("selected record not in the study"))
            .collect::<anyhow::Result<_>>()?;
        let units: Vec<Unit<'_>> = selected.iter().map(|s| Unit { record_id: &s.record_id, upstream_key: &s.unit_key, input: &inputs[s.input] }).collect();
        let stage = WallProfileRuns::new(wall.clone());
        let Some((values, c)) = tally.take(execute(&stage, &units, cache, progress))? else { continue };
        counts.cached += c.cached;
        counts.computed += c.computed;
        let runs: Vec<(&str, Vec<ProfileRun>)> = selected.iter().zip(values).map(|(s, (_, v))| (s.record_id.as_str(), v)).collect();
        // per record rows
        for (record_id, per_config) in &runs {
            for r in per_config {
                for k in 0..r.floor_displacement_m.len() {
                    record_rows.push(WallProfileRecordRow {
                        structure: p.wall.clone(),
                        configuration: r.configuration.clone(),
                        record_id: (*record_id).to_owned(),
                        storey: k as u64 + 1,
                        status: r.status.clone(),
                        pga_g: r.pga_g,
                        peak_floor_displacement_m: r.floor_displacement_m[k],
                        peak_floor_acceleration_g: r.floor_acceleration_g[k],
                        peak_storey_shear_kn: r.storey_shear_kn[k],
                        peak_storey_moment_kn_m: r.storey_moment_kn_m[k],
                    });
                }
            }
        }
        // means, per configuration and storey, over the completed runs in record-id order
        let heights = wall.archetype.floor_heights();
        let n = heights.len();
        let (design_shear, design_moment) = design.map(|d| design_forces(&d.sdof.floor_forces, &d.floor_heights)).unwrap_or_default();
        let design_displacement = design.map(|d| d.sdof.floor_displacements.clone()).unwrap_or_default();
        for (ci, configuration) in wall.configurations.iter().enumerate() {
            let c = wall.archetype.configuration(configuration)?;
            let done: Vec<&ProfileRun> = runs.iter().filter_map(|(_, v)| v.get(ci)).filter(|r| r.status == "completed").collect();
            let mean = |f: &dyn Fn(&ProfileRun) -> f64| if done.is_empty() { f64::NAN } else { done.iter().map(|r| f(r)).sum::<f64>() / done.len() as f64 };
            for k in 0..n {
                profile_rows.push(WallProfileRow {
                    structure: p.wall.clone(),
                    configuration: configuration.clone(),
                    sigma: c.apparent_mass_ratio,
                    clutched: c.clutched,
                    building: p.building_ref.clone(),
                    storey: k as u64 + 1,
                    floor_height_m: heights[k],
                    storey_bottom_height_m: if k == 0 { 0.0 } else { heights[k - 1] },
                    n_records: runs.len() as u64,
                    n_completed: done.len() as u64,
                    mean_peak_floor_displacement_m: mean(&|r| r.floor_displacement_m[k]),
                    mean_peak_floor_acceleration_g: mean(&|r| r.floor_acceleration_g[k]),
                    mean_floor_acceleration_magnification: mean(&|r| r.floor_acceleration_g[k] / r.pga_g),
                    mean_peak_storey_shear_kn: mean(&|r| r.storey_shear_kn[k]),
                    mean_peak_storey_moment_kn_m: mean(&|r| r.storey_moment_kn_m[k]),
                    design_floor_displacement_m: design_displacement.get(k).copied().unwrap_or(f64::NAN),
                    design_storey_shear_kn: design_shear.get(k).copied().unwrap_or(f64::NAN),
                    design_storey_moment_kn_m: design_moment.get(k).copied().unwrap_or(f64::NAN),
                });
            }
        }
    }
    tally.finish()?;
    Ok((
        vec![t::wall_selection_table(&selection_rows), t::wall_profile_records_table(&record_rows), t::wall_profiles_table(&profile_rows)],
        counts,
    ))
}

/// DDBD storey shears V_i = Σ_{j≥i} F_j and moments at the storey bottoms
/// M_i = Σ_{j≥i} F_j (h_j − h_{i−1}) from the design floor forces F_j at heights h_j.
pub fn design_forces(forces: &[f64], heights: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = forces.len().min(heights.len());
    let shear = (0..n).map(|i| forces[i..n].iter().sum()).collect();
    let moment = (0..n)
        .map(|i| {
            let bottom = if i == 0 { 0.0 } else { heights[i - 1] };
            (i..n).map(|j| forces[j] * (heights[j] - bottom)).sum()
        })
        .collect();
    (shear, moment)
}

/// Profile plots of `wall_profiles.parquet` (if present): per wall, mean peak floor
/// displacement, floor acceleration, storey shear and storey moment against height, one series
/// per configuration, the DDBD design values dashed. Returns the files written.
pub fn write_plots(out: &std::path::Path, dir: &std::path::Path) -> anyhow::Result<usize> {
    use rockfrag_outputs::plots::{ProfilePlot, ProfileSeries};
    let path = out.join("wall_profiles.parquet");
    if !path.is_file() {
        return Ok(0);
    }
    let t = crate::frames::read_file(&path)?;
    let (s, c) = (t.strs("structure")?, t.strs("configuration")?);
    let (top, bottom) = (t.f64s("floor_height_m")?, t.f64s("storey_bottom_height_m")?);
    let cols = [
        ("displacement", "mean peak floor displacement [m]", "mean_peak_floor_displacement_m", Some("design_floor_displacement_m"), Kind::Floor0),
        ("acceleration", "mean peak floor acceleration [g]", "mean_peak_floor_acceleration_g", None, Kind::Floor),
        ("shear", "mean peak storey shear [kN]", "mean_peak_storey_shear_kn", Some("design_storey_shear_kn"), Kind::Step),
        ("moment", "mean peak storey moment [kN m]", "mean_peak_storey_moment_kn_m", Some("design_storey_moment_kn_m"), Kind::Moment),
    ];
    let mut structures: Vec<&String> = Vec::new();
    for x in &s {
        if !structures.contains(&x) {
            structures.push(x);
        }
    }
    let mut written = 0;
    for st in structures {
        let rows: Vec<usize> = (0..t.num_rows()).filter(|&k| &s[k] == st).collect();
        let mut configs: Vec<&String> = Vec::new();
        for &k in &rows {
            if !configs.contains(&&c[k]) {
                configs.push(&c[k]);
            }
        }
        for (stem, label, column, design, kind) in &cols {
            let v = t.f64s(column)?;
            let profile = |idx: &[usize], v: &[f64]| -> Vec<(f64, f64)> { kind.points(idx.iter().map(|&k| (v[k], bottom[k], top[k])).collect()) };
            let series: Vec<ProfileSeries> = configs
                .iter()
                .map(|cf| {
                    let idx: Vec<usize> = rows.iter().copied().filter(|&k| &c[k] == *cf).collect();
                    ProfileSeries { name: (*cf).clone(), points: profile(&idx, &v) }
                })
                .filter(|p| p.points.len() >= 2 && p.points.iter().all(|(x, _)| x.is_finite()))
                .collect();
            if series.is_empty() {
                continue;
            }
            let mut references = Vec::new();
            if let Some(d) = design {
                let dv = t.f64s(d)?;
                let idx: Vec<usize> = rows.iter().copied().filter(|&k| &c[k] == configs[0]).collect();
                let points = profile(&idx, &dv);
                if points.len() >= 2 && points.iter().all(|(x, _)| x.is_finite()) {
                    references.push(ProfileSeries { name: "DDBD design".to_owned(), points });
                }
            }
            let plot = ProfilePlot {
                title: format!("{st}: {label}, spectrum-compatible records"),
                x_label: (*label).to_owned(),
                y_label: "height [m]".to_owned(),
                series,
                references,
            };
            let name = format!("profile_{st}_{stem}");
            for (ext, bytes) in [("svg", plot.to_svg()?.into_bytes()), ("png", plot.to_png()?)] {
                crate::plots::write_if_changed(&dir.join(format!("{name}.{ext}")), &bytes)?;
                written += 1;
            }
        }
    }
    Ok(written)
}

/// How a per-storey quantity is drawn against height.
#[derive(Clone, Copy)]
enum Kind {
    /// At the floors, from (0, 0) at the base (displacements).
    Floor0,
    /// At the floors only (accelerations).
    Floor,
    /// Constant over each storey (shears).
    Step,
    /// At the storey bottoms, 0 at the roof (moments).
    Moment,
}

impl Kind {
    /// Vertices from (value, bottom, top) per storey, bottom to top.
    fn points(self, storeys: Vec<(f64, f64, f64)>) -> Vec<(f64, f64)> {
        match self {
            Kind::Floor0 => std::iter::once((0.0, 0.0)).chain(storeys.iter().map(|&(v, _, t)| (v, t))).collect(),
            Kind::Floor => storeys.iter().map(|&(v, _, t)| (v, t)).collect(),
            Kind::Step => storeys.iter().flat_map(|&(v, b, t)| [(v, b), (v, t)]).collect(),
            Kind::Moment => {
                let roof = storeys.last().map(|s| s.2);
                storeys.iter().map(|&(v, b, _)| (v, b)).chain(roof.map(|h| (0.0, h))).collect()
            }
        }
    }
}
