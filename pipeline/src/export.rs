//! `rockfrag export pelicun|openquake`: a finished run's demands and fragilities in the formats
//! of the loss tools (writers in `rockfrag_outputs::exports`, which cite the formats).
//!
//! * **pelicun** (`--to DIR`):
//!   - `demand_<structure>_<configuration>.csv` — one realisation per record component at scale
//!     factor 1 that completed: fibre walls give `1-PID-k-1` (storey k, rad), `1-PFA-k-1`
//!     (floor k, g; floor 0 = the record's PGA), `1-PRD-1-1` (roof drift, rad),
//!     `1-PGA-0-1` and `1-SA_<T1>-0-1` (g); analytical post-tensioned walls give `1-PID-1-1`
//!     (rocking rotation θ, rad = drift ratio of a rigid wall), `1-PFA-1-1` (R·θ̈, g) and
//!     `1-PGA-0-1`. Rigid blocks have no storey demand and are not exported as demands.
//!   - `fragility.csv` (+ `fragility.json` metadata), two kinds of components:
//!     - **storey components** `<structure>.edp.<limit state>` — one per limit state on a
//!       storey EDP of a structure with demand files (drift → `Peak Interstory Drift Ratio`,
//!       rad; floor acceleration → `Peak Floor Acceleration`, g, `Demand-Offset` 1 so that with
//!       pelicun's default `DemandOffset` PFA −1 a component at storey k reads floor k):
//!       `Theta_0` = the study capacity, `Theta_1` = `--capacity-dispersion` (default
//!       [`DEFAULT_CAPACITY_DISPERSION`]); place them at locations 1..n, direction 1, and the
//!       demand samples drive damage at every storey (FEMA P-58 style);
//!     - **whole-structure components** `<structure>.<configuration>.<limit state>` with an
//!       IM-based lognormal fragility (cloud-to-IDA, the method the thesis reports; MLE for
//!       overturning, converted from p·PGV/(g·tanα) to PGV), Demand-Type `Peak Ground
//!       Acceleration`, `Spectral Acceleration|<T1>` or `Peak Ground Velocity` (location 0).
//!       A fit whose status is not `complete`, `converged` or `fitted` is `Incomplete = 1`
//!       (pelicun drops it unless the analyst clears the flag) with the reason in
//!       `Incomplete-Reason` and the metadata.
//!
//!     Every component states its limit state's EDP, capacity and unit, and the method and
//!     status of its parameters, in its own columns and in the JSON metadata.
//!   - `empirical_check.csv` — per whole-structure component with a demand file: the share of
//!     the exported records whose EDP reached the capacity beside the fragility's mean
//!     prediction at the same records, with the binomial standard error
//!     ([`rockfrag_outputs::exports::EmpiricalCheck`]); a difference beyond 2 standard errors
//!     is a `WARNING` on stderr.
//! * **OpenQuake** (`--to DIR`): `fragility_<structure>_<limit state>.xml`, an NRML 0.5
//!   `fragilityModel` (continuous, logncdf) per structure and limit state, one fragility function
//!   per configuration (taxonomy `<structure>/<configuration>`); IML range θ·e^(±4β).
//!
//! Fragilities without a finite median and β (not fitted, too few records) are skipped and
//! listed on stderr, as are the written files. Nothing is written unless everything converts.
//! Numbers are written in the shortest decimal that parses back to the same f64.
use crate::frames::Frame;
use anyhow::{bail, Context};
use rockfrag_outputs::exports::{
    empirical_check_csv, openquake_fragility_nrml, pelicun_demand_csv, pelicun_fragility_csv, pelicun_fragility_metadata_json, DemandColumn, EmpiricalCheck,
    EmpiricalCheckSubject, FragilityComponent, ImtUnit, IntensityMeasure, LimitStateFragility, OqFragilityFunction, OqFragilityModel, OqLimitStateParams,
    EMPIRICAL_CHECK_Z_LIMIT,
};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

/// Files an export wrote, and the fragilities it skipped.
#[derive(Debug, Default)]
pub struct ExportReport {
    /// Written files (names in the target folder).
    pub written: Vec<String>,
    /// Skipped fragilities and why.
    pub skipped: Vec<String>,
    /// Disagreements worth a `WARNING` line (empirical vs fitted exceedance).
    pub warnings: Vec<String>,
}

fn table(from: &Path, name: &str) -> anyhow::Result<Frame> {
    let path = from.join(format!("{name}.parquet"));
    crate::frames::read_file(&path).with_context(|| format!("reading {} (is {} the output folder of a finished `rockfrag run`?)", path.display(), from.display()))
}

/// An exportable fragility row.
struct Fragility {
    structure: String,
    configuration: String,
    limit_state: String,
    /// EDP, capacity (NaN for overturning) and unit of the limit state.
    edp: String,
    capacity: f64,
    capacity_unit: String,
    im: String,
    method: String,
    median: f64,
    beta: f64,
    status: String,
    status_detail: String,
}

/// Fit statuses that need no flag; any other marks the exported component `Incomplete = 1`.
const UNFLAGGED_STATUSES: [&str; 3] = ["complete", "converged", "fitted"];

impl Fragility {
    /// The reason to mark the export of a flagged fit incomplete (`None` for a clean fit).
    fn incomplete(&self) -> Option<String> {
        (!UNFLAGGED_STATUSES.contains(&self.status.as_str())).then(|| {
            if self.status_detail.is_empty() {
                format!("{} fit status `{}`", self.method, self.status)
            } else {
                format!("{} fit status `{}`: {}", self.method, self.status, self.status_detail)
            }
        })
    }
}

/// A limit-state name as a token (`max_interstorey_drift>=0.0075` → `max_interstorey_drift_ge_0p0075`):
/// OpenQuake limit states are letters, digits, `-` and `_`; pelicun ids avoid operators.
fn token(limit_state: &str) -> String {
    limit_state.replace(">=", "_ge_").replace('.', "p")
}

/// The period label of Sa(T1) (`0.25` s → `0.25`), as pelicun and OpenQuake read it.
fn period_label(t1: f64) -> String {
    format!("{:.3}", t1).trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// First fixed-base period of each wall structure.
fn wall_periods(walls: &Frame) -> anyhow::Result<HashMap<String, f64>> {
    let (s, t1) = (walls.strs("structure")?, walls.f64s("t1_s")?);
    Ok(s.into_iter().zip(t1).collect())
}

/// Cloud-to-IDA and MLE fragilities with finite parameters (others go to `skipped`); the MLE
/// overturning median on p·PGV/(g·tanα) is converted to PGV (m/s) with the block's p and α.
fn fragilities(from: &Path, skipped: &mut Vec<String>) -> anyhow::Result<Vec<Fragility>> {
    let t = table(from, "fragilities")?;
    let (s, c, l, im, m) = (t.strs("structure")?, t.strs("configuration")?, t.strs("limit_state")?, t.strs("im_name")?, t.strs("method")?);
    // with modelling uncertainty (beta_total, median_total: the record-to-record values when the
    // study gives no beta_modelling); the fragilities of every record, not of a methods subset
    let (median, beta, set) = (t.f64s("median_total")?, t.f64s("beta_total")?, t.strs("record_set")?);
    let (edp, capacity, capacity_unit) = (t.strs("edp")?, t.f64s("capacity")?, t.strs("capacity_unit")?);
    let (status, detail) = (t.strs("status")?, t.strs("status_detail")?);
    let responses = table(from, "responses")?;
    let (rs, rc, p, alpha) = (responses.strs("structure")?, responses.strs("configuration")?, responses.f64s("p_rad_s")?, responses.f64s("alpha_rad")?);
    let block: HashMap<(String, String), (f64, f64)> = rs.into_iter().zip(rc).zip(p.into_iter().zip(alpha)).collect();
    let mut out = Vec::new();
    for k in 0..t.num_rows() {
        if !(m[k] == "cloud_to_ida" || m[k] == "mle") || set[k] != "all" {
            continue;
        }
        if !(median[k].is_finite() && median[k] > 0.0 && beta[k].is_finite() && beta[k] > 0.0) {
            skipped.push(format!("{} / {} / {} ({}): no fitted lognormal", s[k], c[k], l[k], m[k]));
            continue;
        }
        let (im_name, theta) = if im[k] == "p_pgv_over_g_tan_alpha" {
            let Some(&(p, alpha)) = block.get(&(s[k].clone(), c[k].clone())) else {
                skipped.push(format!("{} / {} / {}: no block parameters", s[k], c[k], l[k]));
                continue;
            };
            ("pgv_m_s".to_owned(), median[k] * rockfrag_outputs::STANDARD_GRAVITY * alpha.tan() / p)
        } else {
            (im[k].clone(), median[k])
        };
        out.push(Fragility {
            structure: s[k].clone(),
            configuration: c[k].clone(),
            limit_state: l[k].clone(),
            edp: edp[k].clone(),
            capacity: capacity[k],
            capacity_unit: capacity_unit[k].clone(),
            im: im_name,
            method: m[k].clone(),
            median: theta,
            beta: beta[k],
            status: status[k].clone(),
            status_detail: detail[k].clone(),
        });
    }
    Ok(out)
}

/// pelicun demand type and unit of an IM name, with the Sa period of `structure`.
fn pelicun_im(im: &str, t1: Option<f64>) -> Option<(String, &'static str)> {
    match (im, t1) {
        ("pga_g", _) => Some(("PGA".to_owned(), "g")),
        ("pgv_m_s", _) => Some(("PGV".to_owned(), "mps")),
        ("sa_t1_g", Some(t)) => Some((format!("SA|{}", period_label(t)), "g")),
        _ => None,
    }
}

fn write_all(to: &Path, files: &[(String, String)]) -> anyhow::Result<()> {
    std::fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for (name, text) in files {
        rockfrag_outputs::write_atomic(&to.join(name), text.as_bytes()).with_context(|| format!("writing {}", to.join(name).display()))?;
    }
    Ok(())
}

/// Run ids and demand columns of each structure × configuration.
type DemandSamples = BTreeMap<(String, String), (Vec<String>, Vec<DemandColumn>)>;

/// Peaks (storey, drift, floor acceleration) of each structure × configuration × record.
type StoreyPeaks<'a> = HashMap<(&'a str, &'a str, &'a str), Vec<(usize, f64, f64)>>;

/// An empty pelicun demand column (direction 1).
fn demand_column(demand_type: &str, location: u32, unit: &str) -> DemandColumn {
    DemandColumn { demand_type: demand_type.to_owned(), location, direction: 1, unit: unit.to_owned(), values: Vec::new() }
}

/// Demand columns of one wall structure × configuration (scale-1, completed runs).
fn wall_demands(from: &Path, pga: &HashMap<String, f64>) -> anyhow::Result<DemandSamples> {
    let w = table(from, "wall_responses")?;
    let p = table(from, "wall_storey_peaks")?;
    let (s, c, r, status) = (w.strs("structure")?, w.strs("configuration")?, w.strs("record_id")?, w.strs("status")?);
    let (scale, roof, sa, t1, n) = (w.f64s("scale_factor")?, w.f64s("peak_roof_drift")?, w.f64s("sa_t1_g")?, w.f64s("t1_s")?, w.f64s("n_storeys")?);
    let (ps, pc, pr, pscale, storey) = (p.strs("structure")?, p.strs("configuration")?, p.strs("record_id")?, p.f64s("scale_factor")?, p.f64s("storey")?);
    let (drift, accel) = (p.f64s("interstorey_drift")?, p.f64s("floor_acceleration_g")?);
    let mut peaks = StoreyPeaks::new();
    for k in (0..p.num_rows()).filter(|&k| pscale[k] == 1.0) {
        peaks.entry((&ps[k], &pc[k], &pr[k])).or_default().push((storey[k] as usize, drift[k], accel[k]));
    }
    let mut out = DemandSamples::new();
    for i in (0..w.num_rows()).filter(|&i| scale[i] == 1.0 && status[i] == "completed") {
        let storeys = n[i] as usize;
        let entry = out.entry((s[i].clone(), c[i].clone())).or_insert_with(|| {
            let mut cols = Vec::new();
            cols.extend((1..=storeys).map(|k| demand_column("PID", k as u32, "rad")));
            cols.extend((0..=storeys).map(|k| demand_column("PFA", k as u32, "g")));
            cols.push(demand_column("PRD", 1, "rad"));
            cols.push(demand_column("PGA", 0, "g"));
            cols.push(demand_column(&format!("SA_{}", period_label(t1[i])), 0, "g"));
            (Vec::new(), cols)
        });
        let Some(rows) = peaks.get(&(s[i].as_str(), c[i].as_str(), r[i].as_str())) else {
            bail!("wall_storey_peaks has no rows for {} / {} / {}", s[i], c[i], r[i]);
        };
        let ground = *pga.get(&r[i]).with_context(|| format!("record `{}` has no intensity measures", r[i]))?;
        let mut values = vec![f64::NAN; 2 * storeys + 4];
        for &(k, d, a) in rows {
            if (1..=storeys).contains(&k) {
                values[k - 1] = d;
                values[storeys + k] = a;
            }
        }
        values[storeys] = ground;
        values[2 * storeys + 1] = roof[i];
        values[2 * storeys + 2] = ground;
        values[2 * storeys + 3] = sa[i];
        entry.0.push(r[i].clone());
        for (col, v) in entry.1.iter_mut().zip(values) {
            col.values.push(v);
        }
    }
    Ok(out)
}

/// Demand columns of the analytical post-tensioned walls (scale-1, completed runs).
fn analytical_demands(from: &Path, pga: &HashMap<String, f64>) -> anyhow::Result<DemandSamples> {
    let t = table(from, "responses")?;
    let (s, c, r, model, status) = (t.strs("structure")?, t.strs("configuration")?, t.strs("record_id")?, t.strs("model")?, t.strs("status")?);
    let (scale, theta, accel) = (t.f64s("scale_factor")?, t.f64s("peak_rotation_rad")?, t.f64s("peak_r_theta_ddot_g")?);
    let overturned = t.bools("overturned")?;
    let mut out = DemandSamples::new();
    for i in (0..t.num_rows()).filter(|&i| scale[i] == 1.0 && status[i] == "completed" && !overturned[i] && model[i] == "post_tensioned_wall") {
        let entry = out
            .entry((s[i].clone(), c[i].clone()))
            .or_insert_with(|| (Vec::new(), vec![demand_column("PID", 1, "rad"), demand_column("PFA", 1, "g"), demand_column("PGA", 0, "g")]));
        let ground = *pga.get(&r[i]).with_context(|| format!("record `{}` has no intensity measures", r[i]))?;
        entry.0.push(r[i].clone());
        for (col, v) in entry.1.iter_mut().zip([theta[i], accel[i], ground]) {
            col.values.push(v);
        }
    }
    Ok(out)
}

/// One run of a record scaled to an IM level (`stripe_demands` rows of one record).
struct LevelRun {
    record_id: String,
    status: String,
    status_detail: String,
    overturned: bool,
    /// (drift, floor acceleration) of storeys 1..n.
    storeys: Vec<(f64, f64)>,
    roof: f64,
    pga: f64,
    sa: f64,
}

/// The runs of one structure × configuration × IM × level (one demand file).
struct LevelSamples {
    structure: String,
    configuration: String,
    model: String,
    kind: String,
    im: String,
    im_unit: String,
    level: f64,
    return_period_yr: f64,
    mafe: f64,
    record_set: String,
    n_storeys: usize,
    t1: f64,
    runs: Vec<LevelRun>,
}

/// The samples of `stripe_demands.parquet` by level, in table order (`None`: a run folder made
/// before the table existed).
fn level_samples(from: &Path) -> anyhow::Result<Option<Vec<LevelSamples>>> {
    if !from.join("stripe_demands.parquet").is_file() {
        return Ok(None);
    }
    let t = table(from, "stripe_demands")?;
    let (s, c, model, kind, im, unit) = (t.strs("structure")?, t.strs("configuration")?, t.strs("model")?, t.strs("level_kind")?, t.strs("im_name")?, t.strs("im_unit")?);
    let (set, record, status, detail) = (t.strs("record_set")?, t.strs("record_id")?, t.strs("status")?, t.strs("status_detail")?);
    let (rp, mafe, level, n, storey) = (t.f64s("return_period_yr")?, t.f64s("mafe_per_yr")?, t.f64s("im_value")?, t.f64s("n_storeys")?, t.f64s("storey")?);
    let (drift, accel, roof, pga, sa, t1) = (t.f64s("interstorey_drift")?, t.f64s("floor_acceleration_g")?, t.f64s("peak_roof_drift")?, t.f64s("pga_g")?, t.f64s("sa_t1_g")?, t.f64s("t1_s")?);
    let overturned = t.bools("overturned")?;
    let mut out: Vec<LevelSamples> = Vec::new();
    let mut index: HashMap<(String, String, String, String, u64, u64), usize> = HashMap::new();
    for k in 0..t.num_rows() {
        let key = (s[k].clone(), c[k].clone(), im[k].clone(), kind[k].clone(), rp[k].to_bits(), level[k].to_bits());
        let g = *index.entry(key).or_insert_with(|| {
            out.push(LevelSamples {
                structure: s[k].clone(),
                configuration: c[k].clone(),
                model: model[k].clone(),
                kind: kind[k].clone(),
                im: im[k].clone(),
                im_unit: unit[k].clone(),
                level: level[k],
                return_period_yr: rp[k],
                mafe: mafe[k],
                record_set: set[k].clone(),
                n_storeys: n[k] as usize,
                t1: t1[k],
                runs: Vec::new(),
            });
            out.len() - 1
        });
        let samples = &mut out[g];
        // a run's storey rows are consecutive
        if samples.runs.last().is_none_or(|r| r.record_id != record[k]) {
            samples.runs.push(LevelRun {
                record_id: record[k].clone(),
                status: status[k].clone(),
                status_detail: detail[k].clone(),
                overturned: overturned[k],
                storeys: vec![(f64::NAN, f64::NAN); samples.n_storeys],
                roof: roof[k],
                pga: pga[k],
                sa: sa[k],
            });
        }
        if let Some(run) = samples.runs.last_mut() {
            if let Some(slot) = (storey[k] as usize).checked_sub(1).and_then(|j| run.storeys.get_mut(j)) {
                *slot = (drift[k], accel[k]);
            }
        }
    }
    Ok(Some(out))
}

/// A level as a file-name token with `decimals` decimals (`0.3` → `0p300`).
fn level_token(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}").replace('.', "p")
}

/// The demand files of the IM levels of `stripe_demands` (`demand_<structure>_<configuration>_
/// <IM>_at_<level><unit>.csv`, with `_rp<T>yr` before `_at` for a return period) and their
/// metadata file `demand_levels.json`; levels without an exportable run go to `skipped`.
fn level_demand_files(from: &Path, periods: &HashMap<String, f64>, skipped: &mut Vec<String>) -> anyhow::Result<Vec<(String, String)>> {
    let Some(levels) = level_samples(from)? else {
        skipped.push("no stripe_demands.parquet in the run folder (a run made before it existed): no demand files per IM level".to_owned());
        return Ok(Vec::new());
    };
    // (stem without the level, level, demand type, unit, samples, kept runs, columns)
    let mut made = Vec::new();
    for l in &levels {
        let what = format!("{} / {} / {} at {} {}", l.structure, l.configuration, l.im, l.level, l.im_unit);
        let t1 = if l.t1.is_finite() { Some(l.t1) } else { periods.get(&l.structure).copied() };
        let Some((demand_type, unit)) = pelicun_im(&l.im, t1) else {
            skipped.push(format!("{what}: IM `{}` has no pelicun demand type (no level demand file)", l.im));
            continue;
        };
        let columns_of: Vec<DemandColumn> = match l.model.as_str() {
            "fibre_wall" => {
                let mut cols: Vec<DemandColumn> = (1..=l.n_storeys).map(|k| demand_column("PID", k as u32, "rad")).collect();
                cols.extend((0..=l.n_storeys).map(|k| demand_column("PFA", k as u32, "g")));
                cols.push(demand_column("PRD", 1, "rad"));
                cols.push(demand_column("PGA", 0, "g"));
                cols.push(demand_column(&format!("SA_{}", period_label(l.t1)), 0, "g"));
                cols
            }
            "post_tensioned_wall" => vec![demand_column("PID", 1, "rad"), demand_column("PFA", 1, "g"), demand_column("PGA", 0, "g")],
            other => {
                skipped.push(format!("{what}: model `{other}` has no storey demand (no level demand file)"));
                continue;
            }
        };
        let mut columns = columns_of;
        let mut runs = Vec::new();
        // as the scale-1 files: completed runs only (a failed or overturned run has no peaks)
        for r in l.runs.iter().filter(|r| r.status == "completed" && !r.overturned) {
            let values: Vec<f64> = if l.model == "fibre_wall" {
                let n = l.n_storeys;
                let mut v: Vec<f64> = r.storeys.iter().map(|s| s.0).collect();
                v.push(r.pga);
                v.extend(r.storeys.iter().map(|s| s.1));
                v.extend([r.roof, r.pga, r.sa]);
                debug_assert_eq!(v.len(), 2 * n + 4);
                v
            } else {
                vec![r.storeys.first().map_or(f64::NAN, |s| s.0), r.storeys.first().map_or(f64::NAN, |s| s.1), r.pga]
            };
            runs.push(r.record_id.clone());
            for (col, v) in columns.iter_mut().zip(values) {
                col.values.push(v);
            }
        }
        if runs.is_empty() {
            skipped.push(format!("{what}: no completed run (no level demand file)"));
            continue;
        }
        let code = demand_type.replace('|', "_");
        let stem = if l.kind == "return_period" {
            let rp = l.return_period_yr.to_string().replace('.', "p");
            format!("demand_{}_{}_{code}_rp{rp}yr_at_", l.structure, l.configuration)
        } else {
            format!("demand_{}_{}_{code}_at_", l.structure, l.configuration)
        };
        made.push((stem, unit.to_owned(), demand_type, l, runs, columns));
    }
    // the fewest decimals (≥ 3) that keep every file name distinct
    let decimals = (3..=12)
        .find(|&d| {
            let names: BTreeSet<String> = made.iter().map(|m| format!("{}{}{}", m.0, level_token(m.3.level, d), m.1)).collect();
            names.len() == made.len()
        })
        .unwrap_or(17);
    let mut files = Vec::new();
    let mut entries = Vec::new();
    for (stem, unit_token, demand_type, l, runs, columns) in &made {
        let name = format!("{stem}{}{unit_token}.csv", level_token(l.level, decimals));
        let text = pelicun_demand_csv(1, runs, columns).with_context(|| format!("pelicun demands of {} / {} at {} = {}", l.structure, l.configuration, l.im, l.level))?;
        let excluded: Vec<serde_json::Value> = l
            .runs
            .iter()
            .filter(|r| !(r.status == "completed" && !r.overturned))
            .map(|r| serde_json::json!({ "record_id": r.record_id, "status": r.status, "status_detail": r.status_detail, "overturned": r.overturned }))
            .collect();
        let return_period = l.kind == "return_period";
        let samples = if return_period {
            format!(
                "each record of `{}` scaled in amplitude to {} = {} {} (scale = level / the record's {} at scale 1), the IM level with mean annual frequency of exceedance 1/T = {} /yr on the study hazard curve (piecewise log-log interpolation), and rerun through the model",
                l.record_set, l.im, l.level, l.im_unit, l.im, l.mafe
            )
        } else {
            format!("each record of `{}` scaled in amplitude to the MSA stripe {} = {} {} (scale = level / the record's {} at scale 1) and run through the model (the runs of the multiple-stripe analysis)", l.record_set, l.im, l.level, l.im_unit, l.im)
        };
        entries.push(serde_json::json!({
            "file": name,
            "structure": l.structure,
            "configuration": l.configuration,
            "model": l.model,
            "level_kind": l.kind,
            "im_name": l.im,
            "im_unit": l.im_unit,
            "im_demand_type": demand_type,
            "im_level": l.level,
            "return_period_yr": return_period.then_some(l.return_period_yr),
            "mafe_per_yr": return_period.then_some(l.mafe),
            "record_set": l.record_set,
            "n_records": runs.len(),
            "n_runs": l.runs.len(),
            "excluded": excluded,
            "samples": samples,
        }));
        files.push((name, text));
    }
    if !files.is_empty() {
        let meta = serde_json::json!({
            "description": "rockfrag demand samples at intensity levels: one pelicun demand file per structure, configuration, IM and level (multiple-stripe analysis stripes and, with a hazard curve, the IM level of each study return period)",
            "source": "stripe_demands.parquet",
            "exclusion": "as the scale-1 demand files: only runs that completed (and did not overturn) are samples; the others are listed under `excluded` with their status",
            "return_period_level": "the IM at which the hazard curve's mean annual frequency of exceedance is 1/T, on the curve's piecewise log-log interpolation (no extrapolation: a return period outside the curve has no file)",
            "rockfrag_version": env!("CARGO_PKG_VERSION"),
            "files": entries,
        });
        files.push(("demand_levels.json".to_owned(), format!("{}\n", serde_json::to_string_pretty(&meta)?)));
    }
    Ok(files)
}

/// Default `Theta_1` of the EDP-based storey components (`--capacity-dispersion`): β = 0.4, a
/// typical dispersion of the FEMA P-58 non-structural component fragilities (FEMA P-58-1, 2018,
/// §3.8). The study's limit states have a capacity but no capacity dispersion (β_modelling is
/// a dispersion of the IM-based fragility, not of the EDP capacity), so the export assumes one.
pub const DEFAULT_CAPACITY_DISPERSION: f64 = 0.4;

/// pelicun demand code, unit and `Demand-Offset` of a storey-level limit-state EDP: drifts are
/// read at the component's storey (`PID-k`); floor accelerations at floor k for a component at
/// storey k (`Demand-Offset` 1 undoes pelicun's default `DemandOffset` PFA −1, which reads the
/// floor below — floor-mounted FEMA P-58 components — because the limit state is the peak
/// over floors 1..n). The analytical post-tensioned wall's θ and R·θ̈ are its storey-1 PID and
/// PFA columns.
fn storey_edp(edp: &str) -> Option<(&'static str, &'static str, i32)> {
    match edp {
        "max_interstorey_drift" | "peak_rotation_rad" => Some(("PID", "rad", 0)),
        "max_floor_acceleration_g" | "peak_r_theta_ddot_g" => Some(("PFA", "g", 1)),
        _ => None,
    }
}

/// Whether a rockfrag capacity unit is the pelicun unit `unit` (drift ratios are `1` or `rad`).
fn same_unit(rockfrag: &str, pelicun: &str) -> bool {
    rockfrag == pelicun || (pelicun == "rad" && rockfrag == "1")
}

/// A storey-level limit state of a structure with exported demands.
struct StoreyLimitState {
    structure: String,
    limit_state: String,
    edp: String,
    capacity: f64,
    capacity_unit: String,
}

/// The limit states on storey EDPs of the structures in `with_demands` (every limit state of
/// `fragilities.parquet`, fitted or not: the capacity is a study setting); others on stderr.
fn storey_limit_states(from: &Path, with_demands: &BTreeSet<String>, skipped: &mut Vec<String>) -> anyhow::Result<Vec<StoreyLimitState>> {
    let t = table(from, "fragilities")?;
    let (s, l, e, u) = (t.strs("structure")?, t.strs("limit_state")?, t.strs("edp")?, t.strs("capacity_unit")?);
    let capacity = t.f64s("capacity")?;
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for k in 0..t.num_rows() {
        if !with_demands.contains(&s[k]) || !seen.insert((s[k].clone(), l[k].clone())) {
            continue;
        }
        let Some((_, unit, _)) = storey_edp(&e[k]) else {
            skipped.push(format!("{} / {}: EDP `{}` has no storey demand column (no storey component)", s[k], l[k], e[k]));
            continue;
        };
        if !(capacity[k].is_finite() && capacity[k] > 0.0 && same_unit(&u[k], unit)) {
            skipped.push(format!("{} / {}: capacity {} {} is not a positive value in {unit} (no storey component)", s[k], l[k], capacity[k], u[k]));
            continue;
        }
        out.push(StoreyLimitState { structure: s[k].clone(), limit_state: l[k].clone(), edp: e[k].clone(), capacity: capacity[k], capacity_unit: unit.to_owned() });
    }
    Ok(out)
}

/// The records' peak over locations ≥ 1 of `demand_type` in a demand sample (the study's EDP
/// of a storey limit state: peak drift over storeys, peak acceleration over floors 1..n).
fn peak_over_storeys(columns: &[DemandColumn], demand_type: &str, n: usize) -> Option<Vec<f64>> {
    let cols: Vec<&DemandColumn> = columns.iter().filter(|c| c.demand_type == demand_type && c.location >= 1).collect();
    (!cols.is_empty()).then(|| (0..n).map(|i| cols.iter().map(|c| c.values[i]).fold(f64::NEG_INFINITY, f64::max)).collect())
}

/// `rockfrag export pelicun` with `Theta_1` = `capacity_dispersion` for the EDP-based storey
/// components.
pub fn export_pelicun(from: &Path, to: &Path, capacity_dispersion: f64) -> anyhow::Result<ExportReport> {
    if !(capacity_dispersion.is_finite() && capacity_dispersion > 0.0) {
        bail!("--capacity-dispersion {capacity_dispersion}: expected a finite β > 0");
    }
    let mut report = ExportReport::default();
    let ims = table(from, "intensity_measures")?;
    let pga: HashMap<String, f64> = ims.strs("record_id")?.into_iter().zip(ims.f64s("pga_g")?).collect();
    let periods = wall_periods(&table(from, "wall_responses")?)?;
    let mut files = Vec::new();
    let mut demands = wall_demands(from, &pga)?;
    demands.extend(analytical_demands(from, &pga)?);
    for ((s, c), (runs, columns)) in &demands {
        let text = pelicun_demand_csv(1, runs, columns).with_context(|| format!("pelicun demands of {s} / {c}"))?;
        files.push((format!("demand_{s}_{c}.csv"), text));
    }
    // demand samples at IM levels: MSA stripes and return periods (`stripe_demands`)
    files.extend(level_demand_files(from, &periods, &mut report.skipped)?);
    let mut components = Vec::new();
    // EDP-based storey components: one per structure and limit state, at every storey
    let with_demands: BTreeSet<String> = demands.keys().map(|(s, _)| s.clone()).collect();
    for ls in storey_limit_states(from, &with_demands, &mut report.skipped)? {
        let Some((code, unit, offset)) = storey_edp(&ls.edp) else { continue };
        components.push(FragilityComponent {
            id: format!("{}.edp.{}", ls.structure, token(&ls.limit_state)),
            demand_type: code.to_owned(),
            demand_unit: unit.to_owned(),
            demand_offset: offset,
            directional: true,
            limit_states: vec![LimitStateFragility { median: ls.capacity, beta: capacity_dispersion, description: format!("{} exceeded at the component's storey", ls.limit_state) }],
            description: format!(
                "rockfrag storey component of {}: limit state {} on {code} at each storey (place it at locations 1..n), capacity {} {unit}, assumed capacity dispersion {capacity_dispersion}",
                ls.structure, ls.limit_state, ls.capacity
            ),
            edp: ls.edp.clone(),
            capacity: Some(ls.capacity),
            capacity_unit: ls.capacity_unit.clone(),
            method: "edp_capacity".to_owned(),
            status: "complete".to_owned(),
            incomplete: None,
        });
    }
    // IM-based whole-structure components, each checked against the exported demands
    let mut checks = Vec::new();
    for f in fragilities(from, &mut report.skipped)? {
        let Some((demand_type, unit)) = pelicun_im(&f.im, periods.get(&f.structure).copied()) else {
            report.skipped.push(format!("{} / {} / {}: IM `{}` has no pelicun demand type", f.structure, f.configuration, f.limit_state, f.im));
            continue;
        };
        let id = format!("{}.{}.{}", f.structure, f.configuration, token(&f.limit_state));
        let incomplete = f.incomplete();
        if let (Some((runs, columns)), Some((code, _, _))) = (demands.get(&(f.structure.clone(), f.configuration.clone())), storey_edp(&f.edp)) {
            let im_code = demand_type.replace('|', "_");
            let im_values = columns.iter().find(|c| c.demand_type == im_code && c.location == 0).map(|c| c.values.clone());
            if let (Some(edp), Some(im)) = (peak_over_storeys(columns, code, runs.len()), im_values) {
                let subject = EmpiricalCheckSubject {
                    component: id.clone(),
                    structure: f.structure.clone(),
                    configuration: f.configuration.clone(),
                    limit_state: f.limit_state.clone(),
                    edp: f.edp.clone(),
                    capacity: f.capacity,
                    capacity_unit: f.capacity_unit.clone(),
                    im: demand_type.clone(),
                    median: f.median,
                    beta: f.beta,
                };
                checks.push(EmpiricalCheck::new(subject, &edp, &im).with_context(|| format!("empirical check of {id}"))?);
            }
        }
        let status_note = match &incomplete {
            Some(reason) => format!("; INCOMPLETE: {reason}"),
            None => String::new(),
        };
        components.push(FragilityComponent {
            id,
            demand_type,
            demand_unit: unit.to_owned(),
            demand_offset: 0,
            directional: true,
            limit_states: vec![LimitStateFragility { median: f.median, beta: f.beta, description: format!("{} exceeded", f.limit_state) }],
            description: format!("rockfrag fragility of {} ({}), limit state {}, IM {}, method {}{status_note}", f.structure, f.configuration, f.limit_state, f.im, f.method),
            edp: f.edp,
            capacity: f.capacity.is_finite().then_some(f.capacity),
            capacity_unit: f.capacity_unit,
            method: f.method,
            status: f.status,
            incomplete,
        });
    }
    if components.is_empty() {
        bail!("no fitted fragility or storey limit state to export in {}", from.display());
    }
    files.push(("fragility.csv".to_owned(), pelicun_fragility_csv(&components)?));
    files.push((
        "fragility.json".to_owned(),
        pelicun_fragility_metadata_json("rockfrag", "Fragilities of rocking structures with inerters computed by rockfrag", env!("CARGO_PKG_VERSION"), &components)?,
    ));
    if !checks.is_empty() {
        for c in checks.iter().filter(|c| c.flagged()) {
            report.warnings.push(format!(
                "{}: {} of the {} exported records reach {} (empirical {:.3}) but the fragility predicts {:.3} at the same records (z = {:.1}, more than {} standard errors; see empirical_check.csv)",
                c.subject.component, c.n_exceeding, c.n_records, c.subject.limit_state, c.empirical, c.predicted, c.z, EMPIRICAL_CHECK_Z_LIMIT
            ));
        }
        files.push(("empirical_check.csv".to_owned(), empirical_check_csv(&checks)?));
    }
    write_all(to, &files)?;
    report.written = files.into_iter().map(|(n, _)| n).collect();
    Ok(report)
}

/// `rockfrag export openquake`.
pub fn export_openquake(from: &Path, to: &Path) -> anyhow::Result<ExportReport> {
    let mut report = ExportReport::default();
    let periods = wall_periods(&table(from, "wall_responses")?)?;
    let mut by_model: BTreeMap<(String, String), Vec<Fragility>> = BTreeMap::new();
    for f in fragilities(from, &mut report.skipped)? {
        by_model.entry((f.structure.clone(), f.limit_state.clone())).or_default().push(f);
    }
    let mut files = Vec::new();
    for ((structure, limit_state), fs) in by_model {
        let mut functions = Vec::new();
        for f in fs {
            let (imt, unit) = match f.im.as_str() {
                "pga_g" => (IntensityMeasure::Pga, ImtUnit::G),
                "pgv_m_s" => (IntensityMeasure::Pgv, ImtUnit::MetrePerSecond),
                "sa_t1_g" => match periods.get(&structure) {
                    Some(&t) => (IntensityMeasure::Sa { period: period_label(t).parse().unwrap_or(t) }, ImtUnit::G),
                    None => {
                        report.skipped.push(format!("{structure} / {} / {limit_state}: no T1", f.configuration));
                        continue;
                    }
                },
                other => {
                    report.skipped.push(format!("{structure} / {} / {limit_state}: IM `{other}` is not an OpenQuake IMT", f.configuration));
                    continue;
                }
            };
            let spread = (4.0 * f.beta).exp();
            functions.push(OqFragilityFunction {
                id: format!("{structure}/{}", f.configuration),
                imt,
                unit,
                min_iml: f.median / spread,
                max_iml: f.median * spread,
                no_damage_limit: None,
                params: vec![OqLimitStateParams { limit_state: token(&limit_state), median: f.median, beta: f.beta }],
            });
        }
        if functions.is_empty() {
            continue;
        }
        let safe = token(&limit_state);
        let model = OqFragilityModel {
            id: format!("rockfrag_{structure}_{safe}"),
            asset_category: "buildings".to_owned(),
            loss_category: "structural".to_owned(),
            description: format!("rockfrag fragilities of {structure}, limit state {limit_state}"),
            limit_states: vec![token(&limit_state)],
            functions,
        };
        files.push((format!("fragility_{structure}_{safe}.xml"), openquake_fragility_nrml(&model).with_context(|| format!("OpenQuake model of {structure} / {limit_state}"))?));
    }
    if files.is_empty() {
        bail!("no fitted fragility to export in {}", from.display());
    }
    write_all(to, &files)?;
    report.written = files.into_iter().map(|(n, _)| n).collect();
    Ok(report)
}
