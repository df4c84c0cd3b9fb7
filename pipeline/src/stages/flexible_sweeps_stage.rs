//! The `flexible_sweeps` stage: thesis study 4 (Ch. 5 §5.5, Fig 5.15) — the flexible rocking
//! oscillator of `rockfrag-rocking` (eq 5.1–5.58) under the records of Table 5.1, bare and with
//! inerters, over a grid of natural frequencies ω_n (the abscissa ω_n/p of Fig 5.15).
//!
//! ```toml
//! [[flexible_sweeps]]
//! name = "flexible_table51"
//! # p = 1 rad/s (the thesis' "p = 1 Hz", spec README), alpha = 0.15 rad, xi = 0.02; omega_n is swept
//! model = { type = "flexible_oscillator", alpha_rad = 0.15, frequency_parameter_rad_s = 1.0, damping = 0.02 }
//! omega_n_over_p = { min = 2.0, max = 50.0, count = 15 }   # log-spaced; or a list [2.0, 5.0, …]
//! configurations = [{ name = "bare" }, { name = "clutched_s0p5", inerter = "clutched", sigma = 0.5 }]
//! rsn = [879, 1063, 184, 723, 529]      # records (every selected component of these RSNs); [] = all
//! free_rocking_s = 10.0                 # still ground after the record (default 10 s)
//! rtol = 1e-9                           # solver relative tolerance (atol = rtol·1e-3)
//! ```
//! One cached unit per record component (key: the sweep, chained on the record's bytes); a run
//! that does not complete is a row with its status. A listed RSN with no selected component is
//! reported in `summary.md`, never an error. Records are used unscaled (as in the thesis).
//!
//! MODELLING CHOICE (the thesis does not say how long its rocking spectra run): each run lasts
//! the record plus `free_rocking_s` of still ground, so that an oscillator leaning beyond α when
//! the record ends is seen to overturn (Parachute Test Site 225°, ω_n/p = 3.17: θ = 1.37 rad
//! and still rising at the record's end, 22.34 s, overturned at 22.50 s) instead of being
//! reported as a safe θ_max of 9α. The ground acceleration goes from the record's last sample
//! to 0 linearly over one time step (one sample of 0 appended), not by a jump: with a jump the
//! clutched oscillator's step size underflowed at the record's end (Lucerne, 5 of 120 runs).
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{Configuration, ExecutionCounts, PerRecordUnits};
use crate::plan::{Planned, RecordsPlan};
use crate::state::StageState;
use crate::structures::ModelSpec;
use rockfrag_outputs::tables::flexible_responses::FlexibleResponseRow;
use rockfrag_rocking::{simulate, InitialState, Model, SampledMotion, SolverSettings};
use serde::{Deserialize, Serialize};
use std::fmt::Write;
use std::path::Path;

/// Name of the stage (cache folder, state entry).
pub const NAME: &str = "flexible_sweeps";
/// Code version.
pub const VERSION: u32 = 2;
/// Table the stage writes.
pub const OUTPUT: &str = "flexible_responses.parquet";
/// Default still-ground time after each record (s; see the module's modelling choice).
pub const DEFAULT_FREE_ROCKING_S: f64 = 10.0;

/// The ω_n/p grid as written: a list, or `{ min, max, count }` log-spaced (both ends included).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RatioGrid {
    /// Explicit values.
    List(Vec<f64>),
    /// `count` log-spaced values from `min` to `max`.
    Log {
        /// Smallest ω_n/p.
        min: f64,
        /// Largest ω_n/p.
        max: f64,
        /// Number of values (≥ 2).
        count: usize,
    },
}

/// A `[[flexible_sweeps]]` entry as written in a study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlexibleSweepEntry {
    name: String,
    model: ModelSpec,
    omega_n_over_p: RatioGrid,
    #[serde(default)]
    configurations: Vec<Configuration>,
    #[serde(default)]
    rsn: Vec<u32>,
    free_rocking_s: Option<f64>,
    rtol: Option<f64>,
}

/// A resolved, validated flexible-oscillator sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlexibleSweep {
    /// Name (column `sweep`).
    pub name: String,
    /// The oscillator without ω_n (set per grid point) and inerter (set per configuration).
    pub model: ModelSpec,
    /// ω_n/p values, increasing.
    pub omega_n_over_p: Vec<f64>,
    /// Configurations.
    pub configurations: Vec<Configuration>,
    /// RSNs of the records to run (empty: every selected record).
    pub rsn: Vec<u32>,
    /// Still ground after the record (s, ≥ 0): each run lasts the record plus this.
    pub free_rocking_s: f64,
    /// Solver relative tolerance (atol = rtol·1e-3).
    pub rtol: f64,
}

impl FlexibleSweepEntry {
    /// The sweep's name as written.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Validate and resolve; errors are `(key, message)` relative to `key`.
    pub fn resolve(&self, key: &str) -> Result<FlexibleSweep, (String, String)> {
        let bad = |k: &str, m: String| (format!("{key}{k}"), m);
        if self.model.kind != "flexible_oscillator" {
            return Err(bad(".model.type", format!("a flexible sweep needs type = \"flexible_oscillator\", got `{}`", self.model.kind)));
        }
        if self.model.natural_frequency_rad_s.is_some() {
            return Err(bad(".model.natural_frequency_rad_s", "omega_n is swept: give `omega_n_over_p`, not natural_frequency_rad_s".to_owned()));
        }
        let omega_n_over_p = match &self.omega_n_over_p {
            RatioGrid::List(v) => v.clone(),
            RatioGrid::Log { min, max, count } => {
                if !(min.is_finite() && max.is_finite() && *min > 0.0 && max > min && *count >= 2) {
                    return Err(bad(".omega_n_over_p", format!("need 0 < min < max and count >= 2, got min = {min}, max = {max}, count = {count}")));
                }
                (0..*count).map(|k| if k + 1 == *count { *max } else { min * (max / min).powf(k as f64 / (*count - 1) as f64) }).collect()
            }
        };
        if omega_n_over_p.is_empty() || omega_n_over_p.iter().any(|r| !(r.is_finite() && *r > 0.0)) || omega_n_over_p.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad(".omega_n_over_p", format!("values must be finite, > 0 and increasing, got {omega_n_over_p:?}")));
        }
        let configurations = if self.configurations.is_empty() {
            vec![Configuration { name: "bare".to_owned(), inerter: "none".to_owned(), sigma: 0.0 }]
        } else {
            self.configurations.clone()
        };
        let mut names = std::collections::BTreeSet::new();
        let rtol = self.rtol.unwrap_or(1e-9);
        if !(rtol.is_finite() && (1e-14..1e-2).contains(&rtol)) {
            return Err(bad(".rtol", format!("must be in [1e-14, 1e-2), got {rtol}")));
        }
        let free_rocking_s = self.free_rocking_s.unwrap_or(DEFAULT_FREE_ROCKING_S);
        if !(free_rocking_s.is_finite() && free_rocking_s >= 0.0) {
            return Err(bad(".free_rocking_s", format!("must be finite and >= 0, got {free_rocking_s}")));
        }
        let sweep = FlexibleSweep { name: self.name.clone(), model: self.model.clone(), omega_n_over_p, configurations, rsn: self.rsn.clone(), free_rocking_s, rtol };
        for (j, c) in sweep.configurations.iter().enumerate() {
            let valid = !c.name.is_empty() && c.name.chars().all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_');
            if !valid || !names.insert(c.name.clone()) {
                return Err(bad(&format!(".configurations[{j}]"), format!("name `{}` must be unique and use a-z, 0-9, _", c.name)));
            }
            for &r in [sweep.omega_n_over_p[0], sweep.omega_n_over_p[sweep.omega_n_over_p.len() - 1]].iter() {
                sweep.model_of(c, r).map_err(|e| bad(&format!(".configurations[{j}] (`{}`)", c.name), e))?;
            }
        }
        Ok(sweep)
    }
}

impl FlexibleSweep {
    /// Frequency parameter p (rad/s) of the oscillator.
    pub fn p(&self) -> f64 {
        self.model.frequency_parameter_rad_s.unwrap_or(f64::NAN)
    }

    /// The model spec of configuration `c` at ω_n = `ratio`·p (the form `rockfrag simulate` reads).
    pub fn spec_of(&self, c: &Configuration, ratio: f64) -> ModelSpec {
        ModelSpec { natural_frequency_rad_s: Some(ratio * self.p()), ..self.model.with_inerter(&c.inerter, c.sigma) }
    }

    /// The validated model of configuration `c` at ω_n = `ratio`·p.
    pub fn model_of(&self, c: &Configuration, ratio: f64) -> Result<Model, String> {
        self.spec_of(c, ratio).to_model()
    }

    /// Length of a run under `record` (s): the record, `(n − 1)·dt`, plus `free_rocking_s` (the
    /// first step of which ramps the ground acceleration to 0).
    pub fn duration_s(&self, record: &rockfrag_records::Record) -> f64 {
        (record.values.len().saturating_sub(1)) as f64 * record.dt + self.free_rocking_s
    }

    /// Whether a record of catalogue number `rsn` is in the sweep.
    pub fn takes(&self, rsn: Option<u32>) -> bool {
        self.rsn.is_empty() || rsn.is_some_and(|r| self.rsn.contains(&r))
    }

    /// The study's selected records this sweep runs (record-id order kept).
    pub fn records(&self, records: &RecordsPlan) -> RecordsPlan {
        let mut subset = records.clone();
        subset.selected.retain(|s| self.takes(s.matched.rsn()));
        subset
    }

}

/// The stage for one sweep.
#[derive(Debug, Clone)]
pub struct SweepRuns {
    /// The sweep.
    pub sweep: FlexibleSweep,
}

/// One run: configuration `c` of `sweep` at ω_n = `ratio`·p under the unscaled `record`; the
/// row's `record_id` and `rsn` are left for the caller.
pub fn run_one(sweep: &FlexibleSweep, c: &Configuration, ratio: f64, record: &rockfrag_records::Record) -> anyhow::Result<FlexibleResponseRow> {
    let model = sweep.model_of(c, ratio).map_err(anyhow::Error::msg)?;
    let Model::FlexibleOscillator(osc) = &model else { anyhow::bail!("sweep `{}`: not a flexible oscillator", sweep.name) };
    let settings = SolverSettings::with_tolerances(sweep.rtol, sweep.rtol * 1e-3)?;
    let motion = match sweep.free_rocking_s {
        f if f > 0.0 => {
            // still ground after the record, reached by a one-step ramp to 0 (a jump in ü_g at
            // the record's end would be unphysical and stalls the clutch's event location)
            let mut samples = record.values.clone();
            samples.push(0.0);
            SampledMotion::new(samples, record.dt, 1.0)?.with_duration(sweep.duration_s(record))?
        }
        _ => SampledMotion::new(record.values.clone(), record.dt, 1.0)?,
    };
    let r = simulate(&model, &motion, &InitialState::at_rest(), &settings, false).response;
    let (status, status_detail) = super::status_name(&r.status);
    let params = osc.parameters();
    Ok(FlexibleResponseRow {
        sweep: sweep.name.clone(),
        configuration: c.name.clone(),
        record_id: String::new(),
        rsn: None,
        alpha_rad: osc.slenderness(),
        p_rad_s: osc.frequency_parameter(),
        natural_frequency_rad_s: osc.natural_frequency(),
        damping: params.full_contact_damping,
        uplifted_damping: params.uplifted_damping,
        inerter: c.inerter.clone(),
        sigma: osc.apparent_mass_ratio(),
        status: status.to_owned(),
        status_detail,
        uplifted: r.uplifted,
        overturned: r.overturned,
        peak_rotation_rad: r.peak_rotation_rad,
        peak_deformation_m: r.peak_deformation_m.unwrap_or(f64::NAN),
        critical_deformation_m: osc.static_critical_deformation(),
        peak_drift: r.peak_drift.unwrap_or(f64::NAN),
        peak_abs_acceleration_g: r.peak_abs_acceleration_g.unwrap_or(f64::NAN),
        peak_inerter_force_n_per_kg: r.peak_inerter_force,
        impacts: r.impacts,
        steps: r.stats.steps,
        uplift_acceleration_g: osc.static_uplift_threshold() / crate::study::G,
    })
}

impl PerRecordUnits for SweepRuns {
    const NAME: &'static str = NAME;
    const VERSION: u32 = VERSION;
    type Output = Vec<FlexibleResponseRow>;

    fn params(&self) -> serde_json::Value {
        serde_json::to_value(&self.sweep).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<Vec<FlexibleResponseRow>> {
        let mut rows = Vec::with_capacity(self.sweep.configurations.len() * self.sweep.omega_n_over_p.len());
        for c in &self.sweep.configurations {
            for &ratio in &self.sweep.omega_n_over_p {
                rows.push(run_one(&self.sweep, c, ratio, record)?);
            }
        }
        Ok(rows)
    }
}

/// Ordinate of Fig 5.15a: θ_max/α, with overturned runs drawn at 1 (thesis §5.5) and runs that
/// did not complete as no data.
fn rotation_ordinate(status: &str, overturned: bool, theta_over_alpha: f64) -> f64 {
    match (overturned, status) {
        (true, _) => 1.0,
        (false, "completed") => theta_over_alpha,
        _ => f64::NAN,
    }
}

/// File-name token of a name.
fn token(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' || c == '.' || c == '-' { c } else { '_' }).collect()
}

/// One plot per sweep × record component: θ_max/α against ω_n/p per configuration (log ω_n/p
/// axis, overturned runs at θ/α = 1 with a reference line there), `plots/flexible_<sweep>_<record>.{svg,png}`.
/// Returns the number of files written or unchanged.
pub fn write_plots(out: &Path) -> anyhow::Result<usize> {
    use rockfrag_outputs::plots::{LinePlot, LineSeries};
    let t = crate::frames::read_file(&out.join(OUTPUT))?;
    let (sw, cf, rid, st) = (t.strs("sweep")?, t.strs("configuration")?, t.strs("record_id")?, t.strs("status")?);
    let (ratio, theta) = (t.f64s("omega_n_over_p")?, t.f64s("peak_rotation_over_alpha")?);
    let overturned = t.bools("overturned")?;
    let mut plots: Vec<((String, String), LinePlot)> = Vec::new();
    for k in 0..t.num_rows() {
        let key = (sw[k].clone(), rid[k].clone());
        let idx = match plots.iter().position(|(p, _)| *p == key) {
            Some(i) => i,
            None => {
                plots.push((key.clone(), LinePlot {
                    title: format!("{}: {} (Fig 5.15a)", sw[k], rid[k]),
                    x_label: "ω_{n}/p [–]".to_owned(),
                    y_label: "θ_{max}/α [–]".to_owned(),
                    series: Vec::new(),
                    log_x: true,
                    log_y: false,
                    reference: Some((1.0, "overturned".to_owned())),
                }));
                plots.len() - 1
            }
        };
        let plot = &mut plots[idx].1;
        let y = rotation_ordinate(&st[k], overturned[k], theta[k]);
        match plot.series.iter_mut().find(|s| s.name == cf[k]) {
            Some(s) => s.points.push((ratio[k], y)),
            None => plot.series.push(LineSeries { name: cf[k].clone(), points: vec![(ratio[k], y)] }),
        }
    }
    let dir = out.join("plots");
    std::fs::create_dir_all(&dir)?;
    let mut written = 0;
    for ((sweep, record), plot) in &plots {
        if plot.validate().is_err() {
            continue; // nothing drawable (every run failed): no plot
        }
        let stem = format!("flexible_{}_{}", token(sweep), token(record));
        for (ext, bytes) in [("svg", plot.to_svg()?.into_bytes()), ("png", plot.to_png()?)] {
            crate::plots::write_if_changed(&dir.join(format!("{stem}.{ext}")), &bytes)?;
            written += 1;
        }
    }
    Ok(written)
}

/// The plot files [`write_plots`] makes for the rows of `out`'s table (to tell whether they exist).
pub fn plot_files(out: &Path) -> Vec<std::path::PathBuf> {
    let Ok(t) = crate::frames::read_file(&out.join(OUTPUT)) else { return Vec::new() };
    let (Ok(sw), Ok(rid)) = (t.strs("sweep"), t.strs("record_id")) else { return Vec::new() };
    let mut files: Vec<std::path::PathBuf> = sw.iter().zip(&rid).map(|(s, r)| out.join("plots").join(format!("flexible_{}_{}.svg", token(s), token(r)))).collect();
    files.dedup();
    files
}

/// The Study 4 section of `summary.md`: per sweep, record component and configuration, the
/// overturned runs and the medians over the ω_n grid of θ_max/α (overturned at 1, as Fig 5.15a),
/// u_max/u_cr,0 and peak absolute acceleration (safe, completed runs); the listed RSNs without a
/// row (no selected component); and, per configuration, the overturning count beside the bare one's.
pub fn summary_section(sweeps: &[FlexibleSweep], out: &Path, md: &mut String) -> anyhow::Result<()> {
    if sweeps.is_empty() || !out.join(OUTPUT).is_file() {
        return Ok(());
    }
    let t = crate::frames::read_file(&out.join(OUTPUT))?;
    let (sw, cf, rid, st) = (t.strs("sweep")?, t.strs("configuration")?, t.strs("record_id")?, t.strs("status")?);
    let (theta, u, acc) = (t.f64s("peak_rotation_over_alpha")?, t.f64s("peak_deformation_over_ucr")?, t.f64s("peak_abs_acceleration_g")?);
    let overturned = t.bools("overturned")?;
    let rsn = t.opt_i64s("rsn")?;
    let median = |mut v: Vec<f64>| -> String {
        v.retain(|x| x.is_finite());
        if v.is_empty() {
            return "—".to_owned();
        }
        v.sort_by(f64::total_cmp);
        let n = v.len();
        format!("{:.3}", if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) })
    };
    let _ = writeln!(md, "\n## Study 4: flexible rocking oscillator (thesis §5.5, Fig 5.15)\n");
    for sweep in sweeps {
        let grid = &sweep.omega_n_over_p;
        let _ = writeln!(
            md,
            "Sweep `{}`: p = {} rad/s, α = {} rad, ξ = {}, ω_n/p = {:.3}…{:.3} ({} values); medians over the ω_n grid (θ/α with overturned runs at 1; u/u_cr,0 and acceleration over safe completed runs).\n",
            sweep.name,
            sweep.p(),
            sweep.model.alpha_rad.unwrap_or(sweep.model.alpha_deg.to_radians()),
            sweep.model.damping.unwrap_or(crate::structures::FLEXIBLE_DEFAULT_DAMPING),
            grid[0],
            grid[grid.len() - 1],
            grid.len()
        );
        let present: Vec<i64> = (0..t.num_rows()).filter(|&k| sw[k] == sweep.name).filter_map(|k| rsn[k]).collect();
        let missing: Vec<String> = sweep.rsn.iter().filter(|r| !present.contains(&i64::from(**r))).map(u32::to_string).collect();
        if !missing.is_empty() {
            let _ = writeln!(md, "Not among the study's records (no selected component): RSN {}.\n", missing.join(", "));
        }
        let _ = writeln!(md, "| record | configuration | runs | overturned | θ/α | u/u_cr,0 | abs. acc. (g) |\n|---|---|---|---|---|---|---|");
        let rows: Vec<usize> = (0..t.num_rows()).filter(|&k| sw[k] == sweep.name).collect();
        let mut records: Vec<&str> = rows.iter().map(|&k| rid[k].as_str()).collect();
        records.dedup();
        for rec in &records {
            for c in &sweep.configurations {
                let ks: Vec<usize> = rows.iter().copied().filter(|&k| rid[k] == *rec && cf[k] == c.name).collect();
                let safe: Vec<usize> = ks.iter().copied().filter(|&k| !overturned[k] && st[k] == "completed").collect();
                let n_over = ks.iter().filter(|&&k| overturned[k]).count();
                let _ = writeln!(
                    md,
                    "| {rec} | {} | {} | {n_over} | {} | {} | {} |",
                    c.name,
                    ks.len(),
                    median(ks.iter().map(|&k| rotation_ordinate(&st[k], overturned[k], theta[k])).collect()),
                    median(safe.iter().map(|&k| u[k]).collect()),
                    median(safe.iter().map(|&k| acc[k]).collect())
                );
            }
        }
        let count = |name: &str| rows.iter().filter(|&&k| cf[k] == name && overturned[k]).count();
        if let Some(bare) = sweep.configurations.iter().find(|c| c.inerter == "none") {
            let _ = writeln!(md);
            for c in sweep.configurations.iter().filter(|c| c.name != bare.name) {
                let _ = writeln!(md, "- `{}`: {} overturned runs of {} (bare `{}`: {}).", c.name, count(&c.name), rows.iter().filter(|&&k| cf[k] == c.name).count(), bare.name, count(&bare.name));
            }
        }
    }
    Ok(())
}

/// The `flexible_sweeps` stage: one unit per sweep × record component ([`SweepRuns`], keyed
/// `sweep/record_id`), one table (`flexible_responses`) and its plots; only with
/// `[[flexible_sweeps]]`.
#[derive(Debug, Clone, Copy, Default)]
pub struct FlexibleSweepsStage;

impl FlexibleSweepsStage {
    fn parts(study: &crate::study::Study, records: &RecordsPlan) -> Vec<(SweepRuns, RecordsPlan)> {
        study.flexible_sweeps.iter().map(|s| (SweepRuns { sweep: s.clone() }, s.records(records))).collect()
    }
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: NAME,
    version: VERSION,
    depends_on: &[super::RecordsStage::NAME],
    outputs: &[OUTPUT],
    wave: Wave::PerRecord,
};

impl Stage for FlexibleSweepsStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, study: &crate::study::Study) -> bool {
        !study.flexible_sweeps.is_empty()
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(crate::plan::plan_structures(&Self::parts(ctx.study, ctx.records), |s| s.sweep.name.as_str(), ctx.records))
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<rockfrag_outputs::Table>> {
        let mut rows = Vec::new();
        super::execute_parts(&Self::parts(ctx.study, ctx.records), ctx, counts, |s, runs| {
            rows.extend(runs.into_iter().map(|mut r| {
                r.record_id = s.record_id.clone();
                r.rsn = s.matched.rsn().map(i64::from);
                r
            }))
        })?;
        Ok(vec![rockfrag_outputs::tables::flexible_responses::flexible_responses_table(&rows)])
    }
    /// The plots are a pure function of the table: redrawn when it was rewritten or a plot file
    /// is missing.
    fn after(&self, ctx: &StageContext<'_>, wrote: bool) -> anyhow::Result<()> {
        if wrote || plot_files(ctx.out).iter().any(|f| !f.is_file()) {
            write_plots(ctx.out)?;
        }
        Ok(())
    }
}
