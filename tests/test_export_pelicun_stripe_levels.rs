//! Demand samples at intensity levels (issue 15, item 4): `stripe_demands.parquet` and the
//! pelicun demand files per MSA stripe and per hazard return period.
//!
//! A tiny study (the 3-storey Ch. 7 wall, bare, and the Ch. 4 post-tensioned wall on 3 shipped
//! records; 2 stripes on PGA and on Sa(T1); a 6-point hazard curve on PGA written here) is run
//! and exported. Checks, each against an independent value:
//! * file names carry the IM and the level (`…_PGA_at_0p100g.csv`, `…_SA_<T1>_at_…`,
//!   `…_PGA_rp475yr_at_…`), the stripe levels being the ladder formula first + k·step
//!   (+ k(k−1)/2·increment) evaluated here;
//! * closed form: a record scaled to a level hits it, so every row of a PGA file has PGA =
//!   the level and every row of an Sa file Sa(T1) = the level (1e-9 relative: scale × IM(1)
//!   rounds within a few ulp);
//! * the per-storey columns equal the `stripe_demands` rows of the same record and storey
//!   (bit for bit: the export only copies them), and the stripe runs are the MSA's runs: the
//!   drift limit state's DCR in `ida_points` (method msa) × capacity = the max storey drift
//!   (1e-12 relative);
//! * the return-period level = an independent piecewise log-log interpolation of the hazard CSV
//!   at λ = 1/T, computed here (1e-12 relative);
//! * `demand_levels.json`: one entry per level file with its IM level, unit, count of records
//!   (= rows of the file) and the sampling note; the scale-1 files are still written.
mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::Path;

const RECORDS: [&str; 3] = ["RSN143_TABAS_TAB-T1.AT2", "RSN828_CAPEMEND_PET090.AT2", "RSN372_COALINGA_A-ATC360.AT2"];
/// Hazard curve (PGA g, MAFE 1/yr): not a power law, so the segments differ.
const HAZARD: [(f64, f64); 6] = [(0.05, 5e-2), (0.1, 1.5e-2), (0.2, 4e-3), (0.4, 8e-4), (0.8, 1.2e-4), (1.6, 1e-5)];

/// (header, rows) of a CSV file.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines().map(csv_fields);
    let header = lines.next().expect("header");
    (header, lines.collect())
}

/// Columns (label → values) and run ids of a pelicun demand file.
fn demand(path: &Path) -> (BTreeMap<String, Vec<f64>>, Vec<String>) {
    let (h, rows) = csv(path);
    assert_eq!(rows[0][0], "Units", "{}", path.display());
    let cols = h.iter().enumerate().skip(1).map(|(j, l)| (l.clone(), rows[1..].iter().map(|r| r[j].parse::<f64>().unwrap()).collect())).collect();
    (cols, rows[1..].iter().map(|r| r[0].clone()).collect())
}

/// λ⁻¹ on the piecewise log-log curve, written out independently of rockfrag.
fn log_log_im(lambda: f64) -> f64 {
    for w in HAZARD.windows(2) {
        let ((x0, l0), (x1, l1)) = (w[0], w[1]);
        if lambda <= l0 && lambda >= l1 {
            return (x0.ln() + (lambda.ln() - l0.ln()) * (x1.ln() - x0.ln()) / (l1.ln() - l0.ln())).exp();
        }
    }
    panic!("λ = {lambda} outside the curve");
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn demand_files_per_stripe_and_return_period() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("r");
    copy_plain(&records, &RECORDS);
    let hazard: String = std::iter::once("im,mafe".to_owned()).chain(HAZARD.iter().map(|(x, l)| format!("{x},{l}"))).collect::<Vec<_>>().join("\n");
    std::fs::write(tmp.path().join("hazard.csv"), hazard + "\n").unwrap();
    let extra = "[[structures]]\nname = \"pt_wall\"\n\
        model = { type = \"post_tensioned_wall\", alpha_deg = 10.0, half_diagonal_m = 9.0, m_ratio = 5.0, ea_over_w_tan2_alpha = 1.5, p0_over_w = 5.0, restitution = 0.85 }\n\
        limit_states = [{ edp = \"peak_rotation_rad\", capacity = 0.0075, im = [\"pga_g\"] }]\n\n\
        [[walls]]\nname = \"wall_3\"\narchetype = \"pt_clt_3\"\ndt_s = 0.002\nconfigurations = [\"bare\"]\n\
        limit_states = [{ edp = \"max_interstorey_drift\", capacity = 0.0075, im = \"sa_t1_g\" }, { edp = \"max_floor_acceleration_g\", capacity = 1.0, im = \"pga_g\" }]\n\n\
        [cloud_to_ida]\nmax_refinements = 0\n\n\
        [fragility_methods]\nstructures = [\"pt_wall\", \"wall_3\"]\n\
        [fragility_methods.ladders]\npga_g = { first = 0.1, step = 0.2, increment = 0.0, stripes = 2, cap = 0.35 }\n\
        sa_t1_g = { first = 0.15, step = 0.25, increment = 0.0, stripes = 2, cap = 0.45 }\n\
        [fragility_methods.ida]\nmax_runs = 3\n\n\
        [hazard]\nfile = \"hazard.csv\"\nim = \"pga_g\"\nreturn_periods = [475, 2475]\n";
    let study = study(tmp.path(), &records, extra);
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let pel = tmp.path().join("pelicun");
    let o = rockfrag(&["export", "pelicun", "--from", out.to_str().unwrap(), "--to", pel.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));

    let t = table(&out, "stripe_demands");
    let (ts, tc, tk, ti, tr) = (strings(&t, "structure"), strings(&t, "configuration"), strings(&t, "level_kind"), strings(&t, "im_name"), strings(&t, "record_id"));
    let (tx, trp, tst, tdrift, tacc, tscale) = (floats(&t, "im_value"), floats(&t, "return_period_yr"), floats(&t, "storey"), floats(&t, "interstorey_drift"), floats(&t, "floor_acceleration_g"), floats(&t, "scale_factor"));
    let status = strings(&t, "status");
    let t1 = floats(&table(&out, "wall_responses"), "t1_s")[0];
    let sa_label = format!("{t1:.3}").trim_end_matches('0').trim_end_matches('.').to_owned();
    let meta: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(pel.join("demand_levels.json")).expect("demand_levels.json")).unwrap();
    let entries = meta["files"].as_array().unwrap();
    assert!(pel.join("demand_wall_3_bare.csv").is_file() && pel.join("demand_pt_wall_bare.csv").is_file(), "the scale-1 files are still written");

    // (structure, IM code, kind, T, level, storeys) of every file the export must write
    let mut expected = Vec::new();
    for (structure, storeys) in [("wall_3", 3usize), ("pt_wall", 1)] {
        for k in 0..2 {
            expected.push((structure, "pga_g", "PGA".to_owned(), "msa_stripe", f64::NAN, 0.1 + 0.2 * k as f64, storeys));
            if structure == "wall_3" {
                expected.push((structure, "sa_t1_g", format!("SA_{sa_label}"), "msa_stripe", f64::NAN, 0.15 + 0.25 * k as f64, storeys));
            }
        }
        for rp in [475.0, 2475.0] {
            expected.push((structure, "pga_g", "PGA".to_owned(), "return_period", rp, log_log_im(1.0 / rp), storeys));
        }
    }
    let mut checked_rows = 0;
    for (structure, im, code, kind, rp, level, storeys) in &expected {
        let rows: Vec<usize> = (0..t.num_rows()).filter(|&j| ts[j] == *structure && tc[j] == "bare" && ti[j] == *im && tk[j] == *kind && (trp[j] == *rp || (rp.is_nan() && trp[j].is_nan()))).collect();
        assert!(!rows.is_empty(), "{structure} {im} {kind} {rp}: no stripe_demands rows");
        let x = tx[rows[0]];
        // stripes exactly at the ladder's levels up to rounding of the formula; return
        // periods at the independent interpolation
        let rows: Vec<usize> = rows.into_iter().filter(|&j| rel(tx[j], *level) < 1e-12).collect();
        assert!(!rows.is_empty(), "{structure} {im} {kind}: no level {level} (first level {x})");
        assert_eq!(rows.len(), RECORDS.len() * storeys, "{structure} {im} {kind} {level}: a row per record and storey");
        let x = tx[rows[0]];
        let rp_part = if kind == &"return_period" { format!("rp{rp}yr_") } else { String::new() };
        let name = format!("demand_{structure}_bare_{code}_{rp_part}at_{}g.csv", format!("{x:.3}").replace('.', "p"));
        assert!(pel.join(&name).is_file(), "{name} not written; files: {:?}", std::fs::read_dir(&pel).unwrap().map(|e| e.unwrap().file_name()).collect::<Vec<_>>());
        let (cols, ids) = demand(&pel.join(&name));
        let completed: Vec<&String> = rows.iter().filter(|&&j| tst[j] == 1.0 && status[j] == "completed").map(|&j| &tr[j]).collect();
        assert_eq!(ids.iter().collect::<Vec<_>>(), completed, "{name}: the completed runs, in table order");
        assert!(!ids.is_empty(), "{name}: no sample");
        // closed form: the scaled record's IM is the level
        let im_col = if *im == "pga_g" { "1-PGA-0-1".to_owned() } else { format!("1-SA_{sa_label}-0-1") };
        for v in &cols[&im_col] {
            assert!(rel(*v, x) < 1e-9, "{name}: {im_col} = {v}, level {x}");
        }
        for (i, id) in ids.iter().enumerate() {
            for k in 1..=*storeys {
                let j = *rows.iter().find(|&&j| tr[j] == *id && tst[j] == k as f64).expect("storey row");
                assert_eq!(cols[&format!("1-PID-{k}-1")][i].to_bits(), tdrift[j].to_bits(), "{name}: PID-{k} of {id}");
                assert_eq!(cols[&format!("1-PFA-{k}-1")][i].to_bits(), tacc[j].to_bits(), "{name}: PFA-{k} of {id}");
                checked_rows += 1;
            }
        }
        let e = entries.iter().find(|e| e["file"] == name.as_str()).unwrap_or_else(|| panic!("{name}: no metadata entry"));
        assert_eq!(e["im_name"], *im);
        assert_eq!(e["im_unit"], "g");
        assert_eq!(e["level_kind"], *kind);
        assert_eq!(e["im_level"].as_f64().unwrap(), x);
        assert_eq!(e["n_records"].as_u64().unwrap() as usize, ids.len());
        assert_eq!(e["n_runs"].as_u64().unwrap() as usize, RECORDS.len());
        assert!(e["samples"].as_str().unwrap().contains("scaled in amplitude"));
        if kind == &"return_period" {
            assert_eq!(e["return_period_yr"].as_f64().unwrap(), *rp);
            assert!(rel(e["mafe_per_yr"].as_f64().unwrap(), 1.0 / rp) < 1e-15);
        }
    }
    assert_eq!(entries.len(), expected.len(), "one metadata entry per level file");
    assert!(checked_rows >= 30, "only {checked_rows} storey values checked");

    // the stripe runs are the MSA's runs: DCR of the drift limit state × capacity = max drift
    let p = table(&out, "ida_points");
    let (ps, pm, pl, pr, pphase) = (strings(&p, "structure"), strings(&p, "method"), strings(&p, "limit_state"), strings(&p, "record_id"), strings(&p, "phase"));
    let (pim, pdcr, pscale) = (floats(&p, "im_value"), floats(&p, "dcr"), floats(&p, "scale_factor"));
    let mut same = 0;
    for j in (0..p.num_rows()).filter(|&j| ps[j] == "wall_3" && pm[j] == "msa" && pphase[j] == "stripe" && pl[j].starts_with("max_interstorey_drift") && pdcr[j].is_finite()) {
        let rows: Vec<usize> = (0..t.num_rows()).filter(|&k| ts[k] == "wall_3" && tk[k] == "msa_stripe" && ti[k] == "sa_t1_g" && tr[k] == pr[j] && tx[k] == pim[j]).collect();
        assert_eq!(rows.len(), 3, "{}: stripe rows at {}", pr[j], pim[j]);
        assert_eq!(tscale[rows[0]].to_bits(), pscale[j].to_bits(), "the same scale as MSA's run");
        let max = rows.iter().map(|&k| tdrift[k]).fold(f64::NEG_INFINITY, f64::max);
        assert!(rel(pdcr[j] * 0.0075, max) < 1e-12, "{}: MSA DCR {} vs max drift {max}", pr[j], pdcr[j]);
        same += 1;
    }
    assert!(same >= 4, "only {same} MSA runs compared");
}
