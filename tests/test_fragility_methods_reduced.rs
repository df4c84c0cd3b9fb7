//! Issue 11: every fragility method on the same records of the Ch. 4 wall and the 3-storey Ch. 7
//! wall (reduced default run, `--wall-records 3`: the methods run on 3 records of each), checked
//! against recomputations from the run's own per-run tables:
//!
//! (1) IDA capacity = the first crossing of DCR = 1 along increasing scale, log-log interpolated
//!     between the bracketing runs of `ida_points` (recomputed here; tolerance 1e-9 relative), the
//!     final bracket within the 5 % tolerance for `converged` records, and for PGA / Sa(T1) the IM
//!     at capacity = scale × IM(1) (1e-12 relative);
//! (2) no record is run twice at the same scale within one IDA or cloud-to-IDA trace;
//! (3) MSA: each stripe's fraction is exceedances / trials (exact) and the fitted (θ, β) is a
//!     maximum of the binomial log-likelihood recomputed here (no 1 % perturbation of θ or β
//!     increases it; erfc of Numerical Recipes, 1.2e-7 relative);
//! (4) comparison: median_over_ida = median / IDA median (exact), every method present;
//! (5) statuses from the documented snake_case vocabulary only;
//! (6) vulnerability: E[L | IM] recomputed from the fragilities table (sequential damage states,
//!     P(DS ≥ k) = max over j ≥ k), tolerance 1e-12;
//! (7) the stage's progress (issue 12) counts record traces: its last line's done = total =
//!     cloud-to-IDA fits + MSA stripe runs + IDA record traces counted from the tables (exact).
mod common;
use common::*;
use std::collections::{BTreeMap, HashMap};

/// Complementary error function (Numerical Recipes `erfcc`, |relative error| < 1.2e-7).
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t * (-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277))))))))).exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

fn phi(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

#[test]
fn every_method_side_by_side_on_the_same_records() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    // without -q and without a terminal: progress lines on stderr
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "3"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let progress_done = text(&o).1.lines().filter(|l| l.starts_with("rockfrag: fragilities: done, ")).map(str::to_owned).collect::<Vec<_>>();

    let f = table(&out, "fragilities");
    let (fs, fc, fl, fi, fm, fset, fstatus) = (strings(&f, "structure"), strings(&f, "configuration"), strings(&f, "limit_state"), strings(&f, "im_name"), strings(&f, "method"), strings(&f, "record_set"), strings(&f, "status"));
    let (fmed, fbeta, fmt, fbt) = (floats(&f, "median"), floats(&f, "beta"), floats(&f, "median_total"), floats(&f, "beta_total"));
    // (5) one vocabulary
    let vocabulary = ["converged", "max_iterations", "stalled", "degenerate", "fitted", "complete", "too_few_selected", "too_few_estimates", "not_fitted", "not_applicable"];
    for k in 0..f.num_rows() {
        assert!(vocabulary.contains(&fstatus[k].as_str()), "status `{}` of {} {} {} {}", fstatus[k], fs[k], fc[k], fl[k], fm[k]);
    }
    // every method on both structures, on the methods' 3 records: the first 3 of the Ch. 4
    // wall's 128 (`first_3`, cloud and cloud-to-IDA fitted a second time on them), all 3 the
    // reduced wall ran
    for (st, set) in [("pt_wall", "first_3"), ("wall_3", "all")] {
        for method in ["cloud", "censored_cloud", "cloud_to_ida", "msa", "glm_probit", "glm_logit", "ida"] {
            assert!((0..f.num_rows()).any(|k| fs[k] == st && fm[k] == method && fset[k] == set), "{st}: no {method} row on {set}");
        }
    }

    // (1) and (2) IDA capacities from the IDA points
    let p = table(&out, "ida_points");
    let (ps, pc, pl, pm, pr, pn, pphase, pout) = (strings(&p, "structure"), strings(&p, "configuration"), strings(&p, "limit_state"), strings(&p, "method"), strings(&p, "record_id"), strings(&p, "im_name"), strings(&p, "phase"), strings(&p, "outcome"));
    let (pscale, pim, pdcr) = (floats(&p, "scale_factor"), floats(&p, "im_value"), floats(&p, "dcr"));
    let pset = strings(&p, "record_set");
    let mut traces: BTreeMap<(String, String, String, String, String, String, String), Vec<usize>> = BTreeMap::new();
    for k in 0..p.num_rows() {
        traces.entry((ps[k].clone(), pc[k].clone(), pl[k].clone(), pm[k].clone(), pn[k].clone(), pset[k].clone(), pr[k].clone())).or_default().push(k);
    }
    for (key, rows) in &traces {
        if key.3 == "msa" {
            continue;
        }
        let scales: Vec<u64> = rows.iter().filter(|&&k| pphase[k] != "cloud").map(|&k| pscale[k].to_bits()).collect();
        let mut unique = scales.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), scales.len(), "{key:?}: a scale run twice");
    }
    // (7) the fragilities stage's progress counts record traces: one per cloud-to-IDA fit (its
    // fragilities rows), one per MSA stripe run (its points) and one per IDA record trace (the
    // distinct records of its points), counted here from the tables; all of them done (exact)
    let c2ida_fits = (0..f.num_rows()).filter(|&k| fm[k] == "cloud_to_ida").count();
    let msa_runs = (0..p.num_rows()).filter(|&k| pm[k] == "msa").count();
    let ida_traces = traces.keys().filter(|k| k.3 == "ida").map(|k| (&k.0, &k.1, &k.2, &k.5, &k.6)).collect::<std::collections::BTreeSet<_>>().len();
    let expected = c2ida_fits + msa_runs + ida_traces;
    let want = format!("rockfrag: fragilities: done, {expected}/{expected} units (100 %)");
    assert!(progress_done.len() == 1 && progress_done[0].starts_with(&want), "{progress_done:?} vs {want}: c2IDA {c2ida_fits} + MSA {msa_runs} + IDA {ida_traces}");
    let caps = table(&out, "ida_capacities");
    let (cs, cc, cl, cm, cn, cr, cstatus) = (strings(&caps, "structure"), strings(&caps, "configuration"), strings(&caps, "limit_state"), strings(&caps, "method"), strings(&caps, "im_name"), strings(&caps, "record_id"), strings(&caps, "status"));
    let (cim, cscale, cset) = (floats(&caps, "im_at_dcr1"), floats(&caps, "scale_at_dcr1"), strings(&caps, "record_set"));
    let mut checked = 0;
    for j in (0..caps.num_rows()).filter(|&j| cm[j] == "ida" && cstatus[j] == "converged") {
        let rows = &traces[&(cs[j].clone(), cc[j].clone(), cl[j].clone(), "ida".to_owned(), cn[j].clone(), cset[j].clone(), cr[j].clone())];
        let mut runs: Vec<(f64, f64, bool)> = rows.iter().filter(|&&k| pphase[k] != "cloud").map(|&k| (pscale[k], pdcr[k], pout[k] == "collapse")).collect();
        runs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let first = runs.iter().position(|r| r.2 || r.1 >= 1.0).expect("a crossing");
        assert!(first > 0, "{}: the first run already exceeds", cr[j]);
        let (lo, hi) = (runs[first - 1], runs[first]);
        let want = if hi.2 {
            lo.0
        } else {
            let d0 = if lo.1 == 0.0 { 1e-12 } else { lo.1 };
            (lo.0.ln() + (0.0 - d0.ln()) * (hi.0.ln() - lo.0.ln()) / (hi.1.ln() - d0.ln())).exp()
        };
        assert!((cscale[j] / want - 1.0).abs() < 1e-9, "{} {} {}: scale {} vs first crossing {want}", cs[j], cc[j], cr[j], cscale[j]);
        assert!((hi.0 - lo.0) / lo.0 <= 0.05 + 1e-12, "{}: bracket {} .. {} wider than 5 %", cr[j], lo.0, hi.0);
        if cn[j] != "t_uni_s" {
            let cloud = rows.iter().find(|&&k| pphase[k] == "cloud").map(|&k| pim[k]).unwrap();
            assert!((cim[j] / (cscale[j] * cloud) - 1.0).abs() < 1e-12, "{}: IM at capacity", cr[j]);
        }
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} IDA capacities checked");

    // (3) MSA stripes and the binomial likelihood
    let ms = table(&out, "msa_stripes");
    let (ms_s, ms_c, ms_l, ms_i) = (strings(&ms, "structure"), strings(&ms, "configuration"), strings(&ms, "limit_state"), strings(&ms, "im_name"));
    let (mx, mn, mz, mfrac) = (floats(&ms, "im_value"), floats(&ms, "trials"), floats(&ms, "exceedances"), floats(&ms, "fraction"));
    let mut stripes: HashMap<(String, String, String, String), Vec<(f64, f64, f64)>> = HashMap::new();
    for k in 0..ms.num_rows() {
        if mn[k] > 0.0 {
            assert_eq!(mfrac[k], mz[k] / mn[k]);
        }
        stripes.entry((ms_s[k].clone(), ms_c[k].clone(), ms_l[k].clone(), ms_i[k].clone())).or_default().push((mx[k], mn[k], mz[k]));
    }
    let ll = |data: &[(f64, f64, f64)], theta: f64, beta: f64| -> f64 {
        data.iter().filter(|d| d.1 > 0.0).map(|&(x, n, z)| {
            let p = phi((x / theta).ln() / beta).clamp(1e-300, 1.0 - 1e-16);
            z * p.ln() + (n - z) * (1.0 - p).ln()
        }).sum()
    };
    let mut optimal = 0;
    for k in (0..f.num_rows()).filter(|&k| fm[k] == "msa" && fstatus[k] == "converged") {
        let data = &stripes[&(fs[k].clone(), fc[k].clone(), fl[k].clone(), fi[k].clone())];
        let best = ll(data, fmed[k], fbeta[k]);
        for (t, b) in [(1.01, 1.0), (0.99, 1.0), (1.0, 1.01), (1.0, 0.99)] {
            assert!(ll(data, fmed[k] * t, fbeta[k] * b) <= best + 1e-9, "{} {} {}: not a maximum", fs[k], fc[k], fl[k]);
        }
        optimal += 1;
    }
    assert!(optimal >= 1, "no converged MSA fit to check");

    // (4) the comparison table
    let cmp = table(&out, "fragility_comparison");
    let (xs, xc, xl, xi, xm) = (strings(&cmp, "structure"), strings(&cmp, "configuration"), strings(&cmp, "limit_state"), strings(&cmp, "im_name"), strings(&cmp, "method"));
    let (xmed, xratio) = (floats(&cmp, "median"), floats(&cmp, "median_over_ida"));
    for k in 0..cmp.num_rows() {
        let ida = (0..cmp.num_rows()).find(|&j| xs[j] == xs[k] && xc[j] == xc[k] && xl[j] == xl[k] && xi[j] == xi[k] && xm[j] == "ida").expect("IDA row");
        let want = xmed[k] / xmed[ida];
        assert!(xratio[k] == want || (xratio[k].is_nan() && want.is_nan()), "{} {} {}: {} vs {want}", xs[k], xl[k], xm[k], xratio[k]);
    }
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(summary.contains("## Fragility methods beside IDA"), "summary.md lacks the comparison");
    for plot in ["comparison_pt_wall_pga_g.png", "comparison_wall_3_sa_t1_g.png"] {
        assert!(out.join("plots").join(plot).exists(), "plot {plot} missing");
    }

    // (6) the study's consequence model on the pt_wall cloud-to-IDA PGA fragilities
    let v = table(&out, "vulnerability");
    let (vc, vx, vl) = (strings(&v, "configuration"), floats(&v, "im_value"), floats(&v, "mean_loss_ratio"));
    assert!(v.num_rows() > 0);
    let states = [("peak_r_theta_ddot_g>=0.5", 0.05), ("peak_rotation_rad>=0.0075", 0.3)];
    for k in 0..v.num_rows() {
        let probabilities: Vec<f64> = states
            .iter()
            .map(|(ls, _)| {
                let j = (0..f.num_rows()).find(|&j| fs[j] == "pt_wall" && fc[j] == vc[k] && fl[j] == *ls && fi[j] == "pga_g" && fm[j] == "cloud_to_ida" && fset[j] == "all").unwrap();
                phi((vx[k] / fmt[j]).ln() / fbt[j])
            })
            .collect();
        let at_least = [probabilities[0].max(probabilities[1]), probabilities[1]];
        let want = (at_least[0] - at_least[1]) * states[0].1 + at_least[1] * states[1].1;
        // erfc here is 1.2e-7 accurate: compare at that level
        assert!((vl[k] - want).abs() < 1e-6, "vulnerability at {}: {} vs {want}", vx[k], vl[k]);
    }
}
