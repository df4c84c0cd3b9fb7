//! The plots a run writes into `<out>/plots/` (SVG and PNG of the same scene, deterministic):
//!
//! * `cloud_<structure>_<edp>_<im>.{svg,png}` — every run's (IM, EDP) point per configuration,
//!   the fitted median `a·IM^b` and its ±β band, the limit-state capacity on that EDP (thesis
//!   Figs 3.19, 4.15, 7.31–7.33);
//! * `fragility_<structure>_<limit state>_<method>.{svg,png}` — the lognormal fragility of every
//!   configuration; cloud-to-IDA curves carry their IM(DCR = 1) sample at its empirical CDF,
//!   MLE curves their binary outcomes (Figs 3.21, 4.16, 7.35–7.36).
//!
//! * `ida_<structure>_<configuration>_<limit state>_<im>.{svg,png}` — with `[fragility_methods]`:
//!   every record's IDA curve (IM against DCR, hunt-and-fill runs), its capacity at the first
//!   crossing of DCR = 1 marked, collapses as flatlines;
//! * `comparison_<structure>_<im>.{svg,png}` — every method's median with its θ·exp(±β) bar per
//!   configuration × limit state, IDA's median dashed across its group
//!   (`fragility_comparison.parquet`).
//!
//! * `profile_<wall>_{displacement,acceleration,shear,moment}.{svg,png}` — with `[wall_profiles]`:
//!   mean peak profiles against height per configuration under the 7 spectrum-compatible
//!   records, the DDBD design values dashed (Figs 7.11–7.13, 7.17–7.20).
//!
//! Files are rewritten only when their bytes change, atomically.
use crate::stages::demand_models_stage::{cloud_point, groups, Run};
use crate::study::Study;
use rockfrag_outputs::plots::{CloudPlot, FragilityCurve, FragilityPlot, PowerLawFit, ScatterSeries};
use std::collections::BTreeMap;
use std::path::Path;

fn token(s: &str) -> String {
    s.replace(">=", "_ge_").chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' || c == '.' { c } else { '_' }).collect()
}

/// Write `bytes` to `path` atomically unless the file already holds exactly them (plots are
/// redrawn only when their bytes change).
pub(crate) fn write_if_changed(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    if std::fs::read(path).ok().as_deref() != Some(bytes) {
        rockfrag_outputs::write_atomic(path, bytes)?;
    }
    Ok(())
}

/// Write every cloud and fragility plot of a finished run.
pub fn write_plots(study: &Study, out: &Path, runs: &[Run]) -> anyhow::Result<usize> {
    let dir = out.join("plots");
    std::fs::create_dir_all(&dir)?;
    let mut written = 0;
    let capacity = crate::stages::hazard_stage::capacities_by_edp(&study.structures, &study.walls);

    // cloud plots, one per structure × EDP × IM
    let dm = crate::frames::read(out, "demand_models")?;
    let (s, c, e, im, status) = (dm.strs("structure")?, dm.strs("configuration")?, dm.strs("edp")?, dm.strs("im_name")?, dm.strs("status")?);
    let (a, b, beta) = (dm.f64s("a")?, dm.f64s("b")?, dm.f64s("beta")?);
    let im_unit = dm.strs("im_unit")?;
    let grouped = groups(runs);
    let mut plots: BTreeMap<(String, String, String), CloudPlot> = BTreeMap::new();
    for k in 0..dm.num_rows() {
        let Some((_, group)) = grouped.iter().find(|((gs, gc), _)| *gs == s[k] && *gc == c[k]) else { continue };
        let points: Vec<(f64, f64)> = group.iter().map(|r| cloud_point(r, &e[k], &im[k])).filter(|p| p.excluded.is_none()).map(|p| (p.im, p.edp)).collect();
        if points.len() < 2 {
            continue;
        }
        let plot = plots.entry((s[k].clone(), e[k].clone(), im[k].clone())).or_insert_with(|| CloudPlot {
            title: format!("{}: cloud of {} on {}", s[k], e[k], im[k]),
            x_label: format!("{} [{}]", im[k], im_unit[k]),
            y_label: e[k].clone(),
            series: Vec::new(),
            fits: Vec::new(),
            capacity: capacity.get(&(s[k].clone(), e[k].clone())).and_then(|c| c.first()).copied(),
        });
        let (x_min, x_max) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.0), hi.max(p.0)));
        if status[k] == "fitted" && a[k] > 0.0 && beta[k].is_finite() && x_max > x_min {
            plot.fits.push(PowerLawFit { name: c[k].clone(), a: a[k], b: b[k], beta: beta[k], x_min, x_max });
        }
        plot.series.push(ScatterSeries { name: c[k].clone(), points });
    }
    for ((st, edp, i), plot) in &plots {
        let stem = format!("cloud_{}_{}_{}", token(st), token(edp), token(i));
        write_if_changed(&dir.join(format!("{stem}.svg")), plot.to_svg()?.as_bytes())?;
        write_if_changed(&dir.join(format!("{stem}.png")), &plot.to_png()?)?;
        written += 2;
    }

    // fragility plots, one per structure × limit state × IM × method
    let f = crate::frames::read(out, "fragilities")?;
    let (fs, fc, fl, fi, fm, fu) = (f.strs("structure")?, f.strs("configuration")?, f.strs("limit_state")?, f.strs("im_name")?, f.strs("method")?, f.strs("im_unit")?);
    let (median, fbeta, fset) = (f.f64s("median")?, f.f64s("beta")?, f.strs("record_set")?);
    let caps = crate::frames::read(out, "ida_capacities")?;
    let (cs, cc, cl, ci, cx) = (caps.strs("structure")?, caps.strs("configuration")?, caps.strs("limit_state")?, caps.strs("im_name")?, caps.f64s("im_at_dcr1")?);
    let (cm, cstat, cset) = (caps.strs("method")?, caps.strs("status")?, caps.strs("record_set")?);
    let mut fplots: BTreeMap<(String, String, String, String), FragilityPlot> = BTreeMap::new();
    for k in 0..f.num_rows() {
        // one plot per method with per-record data (the other methods are in the comparison plots)
        if !(median[k].is_finite() && median[k] > 0.0 && fbeta[k].is_finite() && fbeta[k] > 0.0) || !["mle", "cloud_to_ida", "ida"].contains(&fm[k].as_str()) || fset[k] != "all" {
            continue;
        }
        let points: Vec<f64> = (0..caps.num_rows())
            .filter(|&j| cs[j] == fs[k] && cc[j] == fc[k] && cl[j] == fl[k] && ci[j] == fi[k] && cm[j] == fm[k] && cset[j] == fset[k] && (cstat[j] == "converged" || cstat[j] == "not_within_tolerance"))
            .map(|j| cx[j])
            .collect();
        let outcomes: Vec<(f64, bool)> = if fm[k] == "mle" {
            grouped
                .iter()
                .find(|((gs, gc), _)| *gs == fs[k] && *gc == fc[k])
                .map(|(_, g)| g.iter().filter(|r| r.overturned || r.status == "completed").filter_map(|r| r.ims.get(fi[k].as_str()).map(|x| (*x, r.overturned))).filter(|(x, _)| *x > 0.0).collect())
                .unwrap_or_default()
        } else {
            Vec::new()
        };
        let plot = fplots.entry((fs[k].clone(), fl[k].clone(), fi[k].clone(), fm[k].clone())).or_insert_with(|| FragilityPlot {
            title: format!("{}: P({} | {}) by {}", fs[k], fl[k], fi[k], fm[k]),
            x_label: format!("{} [{}]", fi[k], fu[k]),
            y_label: "probability of exceedance".to_owned(),
            series: Vec::new(),
            x_max: None,
            log_x: false,
        });
        plot.series.push(FragilityCurve { name: fc[k].clone(), median: median[k], beta: fbeta[k], points, outcomes });
    }
    for ((st, ls, i, m), plot) in &mut fplots {
        // log IM axis when the IMs to show span more than a decade (issue 13 §3)
        plot.log_x = plot.spans_decade();
        let stem = format!("fragility_{}_{}_{}_{}", token(st), token(ls), token(i), token(m));
        write_if_changed(&dir.join(format!("{stem}.svg")), plot.to_svg()?.as_bytes())?;
        write_if_changed(&dir.join(format!("{stem}.png")), &plot.to_png()?)?;
        written += 2;
    }
    written += ida_plots(out, &dir)?;
    written += comparison_plots(out, &dir)?;
    written += crate::stages::wall_profiles_stage::write_plots(out, &dir)?;
    Ok(written)
}

/// Label of an IM with its unit for an axis.
fn im_label(im: &str, unit: &str) -> String {
    let symbol = match im {
        "pga_g" => "PGA",
        "pgv_m_s" => "PGV",
        "sa_t1_g" => "Sa(T₁)",
        "t_uni_s" => "t_uni",
        other => other,
    };
    if unit == "1" { symbol.to_owned() } else { format!("{symbol} [{unit}]") }
}

/// IDA-curve plots of every IDA fragility (method `ida` of `ida_points`).
fn ida_plots(out: &Path, dir: &Path) -> anyhow::Result<usize> {
    use rockfrag_outputs::plots::{IdaCurve, IdaCurvesPlot};
    let path = out.join("ida_points.parquet");
    if !path.exists() {
        return Ok(0);
    }
    let t = crate::frames::read_file(&path)?;
    let (s, c, l, m, r, im, unit, outcome) = (
        t.strs("structure")?,
        t.strs("configuration")?,
        t.strs("limit_state")?,
        t.strs("method")?,
        t.strs("record_id")?,
        t.strs("im_name")?,
        t.strs("im_unit")?,
        t.strs("outcome")?,
    );
    let (x, dcr) = (t.f64s("im_value")?, t.f64s("dcr")?);
    let caps = crate::frames::read(out, "ida_capacities")?;
    let (cs, cc, cl, cm, ci, cr, cx, cstat) = (
        caps.strs("structure")?,
        caps.strs("configuration")?,
        caps.strs("limit_state")?,
        caps.strs("method")?,
        caps.strs("im_name")?,
        caps.strs("record_id")?,
        caps.f64s("im_at_dcr1")?,
        caps.strs("status")?,
    );
    // (structure, configuration, limit state, im) → record → (points, collapsed)
    let mut plots: BTreeMap<(String, String, String, String), (String, BTreeMap<String, (Vec<(f64, f64)>, bool)>)> = BTreeMap::new();
    for k in (0..t.num_rows()).filter(|&k| m[k] == "ida") {
        let entry = plots.entry((s[k].clone(), c[k].clone(), l[k].clone(), im[k].clone())).or_insert_with(|| (unit[k].clone(), BTreeMap::new()));
        let curve = entry.1.entry(r[k].clone()).or_default();
        if outcome[k] == "collapse" {
            curve.1 = true;
        } else if dcr[k] > 0.0 && x[k] > 0.0 {
            curve.0.push((dcr[k], x[k]));
        }
    }
    let mut written = 0;
    for ((st, cf, ls, i), (u, records)) in &plots {
        let curves = records
            .iter()
            .map(|(record, (points, collapsed))| {
                let mut points = points.clone();
                points.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
                points.dedup();
                let capacity_point = (0..caps.num_rows())
                    .find(|&j| cs[j] == *st && cc[j] == *cf && cl[j] == *ls && cm[j] == "ida" && ci[j] == *i && cr[j] == *record && cstat[j] == "converged" && cx[j] > 0.0)
                    .map(|j| (1.0, cx[j]));
                IdaCurve { name: record.clone(), points, capacity_point, collapsed: *collapsed }
            })
            .filter(|c| c.points.len() >= 2)
            .collect::<Vec<_>>();
        if curves.is_empty() {
            continue;
        }
        let plot = IdaCurvesPlot {
            title: format!("{st} / {cf}: IDA curves, {ls}"),
            x_label: "DCR = EDP / capacity".to_owned(),
            y_label: im_label(i, u),
            curves,
            capacity: Some(1.0),
            log_x: true,
            log_y: true,
        };
        let stem = format!("ida_{}_{}_{}_{}", token(st), token(cf), token(ls), token(i));
        write_if_changed(&dir.join(format!("{stem}.svg")), plot.to_svg()?.as_bytes())?;
        write_if_changed(&dir.join(format!("{stem}.png")), &plot.to_png()?)?;
        written += 2;
    }
    Ok(written)
}

/// Method-comparison plots from `fragility_comparison.parquet`, one per structure × IM × record set.
fn comparison_plots(out: &Path, dir: &Path) -> anyhow::Result<usize> {
    use rockfrag_outputs::plots::{ComparisonEntry, ComparisonGroup, MethodComparisonPlot};
    let path = out.join("fragility_comparison.parquet");
    if !path.exists() {
        return Ok(0);
    }
    let t = crate::frames::read_file(&path)?;
    let (s, c, l, im, unit, m, set) = (
        t.strs("structure")?,
        t.strs("configuration")?,
        t.strs("limit_state")?,
        t.strs("im_name")?,
        t.strs("im_unit")?,
        t.strs("method")?,
        t.strs("record_set")?,
    );
    let (median, beta) = (t.f64s("median")?, t.f64s("beta")?);
    let mut plots: BTreeMap<(String, String, String), (String, Vec<ComparisonGroup>)> = BTreeMap::new();
    for k in 0..t.num_rows() {
        let (_, groups) = plots.entry((s[k].clone(), im[k].clone(), set[k].clone())).or_insert_with(|| (unit[k].clone(), Vec::new()));
        let name = format!("{} / {}", c[k], l[k]);
        if groups.last().is_none_or(|g| g.name != name) {
            groups.push(ComparisonGroup { name: name.clone(), entries: Vec::new() });
        }
        if let Some(g) = groups.last_mut() {
            g.entries.push(ComparisonEntry { method: m[k].clone(), median: median[k], beta: if beta[k].is_finite() { beta[k] } else { 0.0 } });
        }
    }
    let mut written = 0;
    for ((st, i, rs), (u, groups)) in plots {
        let plot = MethodComparisonPlot {
            title: format!("{st}: fragility medians by method ({} records)", if rs == "all" { "all".to_owned() } else { rs.replace("first_", "first ") }),
            y_label: format!("median {}", im_label(&i, &u)),
            groups,
            reference_method: Some("ida".to_owned()),
        };
        let stem = format!("comparison_{}_{}", token(&st), token(&i));
        write_if_changed(&dir.join(format!("{stem}.svg")), plot.to_svg()?.as_bytes())?;
        write_if_changed(&dir.join(format!("{stem}.png")), &plot.to_png()?)?;
        written += 2;
    }
    Ok(written)
}
