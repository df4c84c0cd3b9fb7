//! `rockfrag query`: SQL over a run's tables (polars SQL), checked against a second method.
//!
//! A small run (4 shipped records; the Ch. 4 analytical wall and a Ch. 3 block, 2 configurations
//! each; the 3-storey fibre wall on 2 records) is queried, and every answer is recomputed here
//! from the same Parquet files read by `rockfrag-outputs`' own reader (arrow-rs, not polars) with
//! hand-written loops:
//! * a GROUP BY count per structure × configuration — exact;
//! * a join of `responses` with `intensity_measures` on `record_id` (PGA × scale factor) — 1e-12
//!   relative (one IEEE multiplication either way, so in practice exact);
//! * a mean and a maximum per configuration (GROUP BY with AVG/MAX) — 1e-12 relative (the
//!   summation order may differ);
//! * `--out x.csv` and `--out x.parquet` hold the same rows;
//! * an unknown table exits non-zero naming the table, nothing is written.
mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::Path;

const FILES: [&str; 4] = ["RSN1063_NORTHR_RRS228.AT2", "RSN1003_NORTHR_STN020.AT2", "NST-N.AT2", "RSN1106_KOBE_KJM000.AT2"];

const STUDY: &str = "[[structures]]\nname = \"pt_wall\"\n\
model = { type = \"post_tensioned_wall\", alpha_deg = 10.0, half_diagonal_m = 9.0, m_ratio = 5.0, ea_over_w_tan2_alpha = 1.5, p0_over_w = 5.0, restitution = 0.85 }\n\
configurations = [ { name = \"bare\" }, { name = \"single_s1\", inerter = \"single\", sigma = 1.0 } ]\n\
limit_states = [ { edp = \"peak_rotation_rad\", capacity = 0.0075, im = [\"t_uni_s\", \"pga_g\"] } ]\n\n\
[[structures]]\nname = \"block_r3\"\n\
model = { type = \"rigid_block\", alpha_deg = 10.0, half_diagonal_m = 3.0, restitution = \"inerter\" }\n\
configurations = [ { name = \"bare\" }, { name = \"clutched_s1\", inerter = \"clutched\", sigma = 1.0 } ]\n\n\
[[walls]]\nname = \"wall_3\"\narchetype = \"pt_clt_3\"\ndt_s = 0.001\n\
limit_states = [ { edp = \"max_interstorey_drift\", capacity = 0.0075, im = \"sa_t1_g\" } ]\n";

fn query(run: &Path, sql: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["query", sql, "--run", run.to_str().unwrap()];
    args.extend_from_slice(extra);
    rockfrag(&args)
}

/// The CSV the query prints (`--csv`), as rows of fields (header first).
fn csv(run: &Path, sql: &str) -> Vec<Vec<String>> {
    let o = query(run, sql, &["--csv"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{sql}\n{stdout}\n{stderr}");
    stdout.lines().map(csv_fields).collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn sql_answers_equal_a_second_reading_of_the_tables() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("records");
    copy_plain(&records, &FILES);
    let study = study(tmp.path(), &records, STUDY);
    let run = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", run.to_str().unwrap(), "--wall-records", "2", "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));

    let r = table(&run, "responses");
    let (rs, rc, rid) = (strings(&r, "structure"), strings(&r, "configuration"), strings(&r, "record_id"));
    let (scale, rot) = (floats(&r, "scale_factor"), floats(&r, "peak_rotation_rad"));
    let ims = table(&run, "intensity_measures");
    let pga_of: BTreeMap<String, f64> = strings(&ims, "record_id").into_iter().zip(floats(&ims, "pga_g")).collect();

    // 1. runs per structure x configuration (GROUP BY, COUNT)
    let rows = csv(&run, "SELECT structure, configuration, COUNT(*) AS runs FROM responses GROUP BY structure, configuration ORDER BY structure, configuration");
    assert_eq!(rows[0], ["structure", "configuration", "runs"]);
    let mut want: BTreeMap<(String, String), u64> = BTreeMap::new();
    for k in 0..r.num_rows() {
        *want.entry((rs[k].clone(), rc[k].clone())).or_default() += 1;
    }
    let got: Vec<((String, String), u64)> = rows[1..].iter().map(|f| ((f[0].clone(), f[1].clone()), f[2].parse().unwrap())).collect();
    assert_eq!(got, want.into_iter().collect::<Vec<_>>());
    assert_eq!(got.len(), 4, "2 structures x 2 configurations");

    // 2. a join with the IMs: PGA of the scaled record beside each run's peak rotation
    let sql = "SELECT r.configuration, r.record_id, r.peak_rotation_rad, i.pga_g * r.scale_factor AS pga FROM responses r JOIN intensity_measures i ON r.record_id = i.record_id WHERE r.structure = 'pt_wall' ORDER BY r.configuration, r.record_id";
    let rows = csv(&run, sql);
    let mut want: Vec<(String, String, f64, f64)> = (0..r.num_rows()).filter(|&k| rs[k] == "pt_wall").map(|k| (rc[k].clone(), rid[k].clone(), rot[k], pga_of[&rid[k]] * scale[k])).collect();
    want.sort_by(|a, b| (&a.0, &a.1).cmp(&(&b.0, &b.1)));
    assert_eq!(rows.len() - 1, want.len());
    assert_eq!(want.len(), 8, "2 configurations x 4 records");
    for (f, w) in rows[1..].iter().zip(&want) {
        assert_eq!((&f[0], &f[1]), (&w.0, &w.1));
        let (theta, pga): (f64, f64) = (f[2].parse().unwrap(), f[3].parse().unwrap());
        assert!(close(theta, w.2) && close(pga, w.3), "{f:?} vs {w:?}");
    }

    // 3. mean and maximum inter-storey drift of the fibre wall per configuration
    let w = table(&run, "wall_responses");
    let (wc, drift) = (strings(&w, "configuration"), floats(&w, "max_interstorey_drift"));
    let rows = csv(&run, "SELECT configuration, AVG(max_interstorey_drift) AS mean_drift, MAX(max_interstorey_drift) AS max_drift, COUNT(*) AS n FROM wall_responses WHERE structure = 'wall_3' GROUP BY configuration ORDER BY configuration");
    let mut by: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for k in 0..w.num_rows() {
        by.entry(wc[k].clone()).or_default().push(drift[k]);
    }
    assert_eq!(rows.len() - 1, by.len());
    assert!(by.len() >= 2, "the archetype's configurations");
    for (f, (conf, d)) in rows[1..].iter().zip(&by) {
        assert_eq!(&f[0], conf);
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        let max = d.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(close(f[1].parse().unwrap(), mean), "{f:?}: mean {mean}");
        assert_eq!(f[2].parse::<f64>().unwrap(), max, "{f:?}");
        assert_eq!(f[3].parse::<usize>().unwrap(), d.len());
    }

    // 4. --out: CSV and Parquet files with the same rows as the printed CSV
    let sql = "SELECT structure, configuration, limit_state, im_name, method, median, beta FROM fragilities ORDER BY structure, configuration, limit_state, im_name, method";
    let printed = csv(&run, sql);
    let (csv_out, pq_out) = (tmp.path().join("res/f.csv"), tmp.path().join("res/f.parquet"));
    for path in [&csv_out, &pq_out] {
        let o = query(&run, sql, &["--out", path.to_str().unwrap()]);
        assert!(o.status.success(), "{:?}", text(&o));
    }
    assert_eq!(csv_rows(&csv_out), printed);
    let f = table(&run, "fragilities");
    assert_eq!(printed.len() - 1, f.num_rows());
    let p = rockfrag_outputs::read_table(&pq_out).expect("the Parquet result is readable by arrow-rs");
    assert_eq!(p.num_rows(), f.num_rows());
    let (pm, pmed) = (strings(&p, "method"), floats(&p, "median"));
    for (k, row) in printed[1..].iter().enumerate() {
        assert_eq!(pm[k], row[4]);
        let v: f64 = row[5].parse().unwrap_or(f64::NAN);
        assert!(v.to_bits() == pmed[k].to_bits() || (v.is_nan() && pmed[k].is_nan()), "row {k}: {v} vs {}", pmed[k]);
    }

    // 5. an unknown table: non-zero exit, the message names it and the run folder
    let bad = tmp.path().join("res/bad.csv");
    let o = query(&run, "SELECT * FROM no_such_table", &["--out", bad.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("no_such_table") && stderr.contains(run.to_str().unwrap()), "{stderr}");
    assert!(!bad.exists());
}
