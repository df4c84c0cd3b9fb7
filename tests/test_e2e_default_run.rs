//! The README's main job: `rockfrag run` with the built-in default study on the shipped records.
//!
//! References: the expected record count is computed independently from
//! `catalogue/data/shipped_records_manifest.csv` (thesis-set horizontal acceleration files);
//! table shapes follow from the default study (100 periods × 1 damping). Exact counts, no
//! tolerance. The no-work rerun is checked by the run's own report and unchanged file bytes.
mod common;
use common::*;
use std::path::Path;

fn manifest_thesis_horizontal_acceleration() -> usize {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data/shipped_records_manifest.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (orientation, quantity, thesis) = (col("orientation"), col("quantity"), col("in_thesis_set"));
    lines
        .filter(|l| {
            // quoted fields contain commas; the three columns we need are unquoted, count from the end
            let f: Vec<&str> = l.split(',').collect();
            let from_end = |i: usize| f[f.len() - (header.len() - i)];
            from_end(orientation) == "H" && from_end(quantity) == "acceleration_g" && from_end(thesis) == "yes"
        })
        .count()
}

/// Thesis-set horizontal acceleration files of the manifest whose RSN is in `rsns`.
fn manifest_rows_with_rsn(rsns: &[u32]) -> usize {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data/shipped_records_manifest.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (rsn, orientation, quantity, thesis) = (col("rsn"), col("orientation"), col("quantity"), col("in_thesis_set"));
    lines
        .filter(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let from_end = |i: usize| f[f.len() - (header.len() - i)];
            // `rsn` (column 2) precedes every quoted field
            rsns.iter().any(|r| f[rsn] == r.to_string()) && from_end(orientation) == "H" && from_end(quantity) == "acceleration_g" && from_end(thesis) == "yes"
        })
        .count()
}

#[test]
fn default_run_writes_all_tables_with_units_and_reruns_for_free() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let started = std::time::Instant::now();
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"]);
    let wall_clock = started.elapsed().as_secs_f64();
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "run failed: {stdout}\n{stderr}");

    let expected = manifest_thesis_horizontal_acceleration();
    assert!(expected > 120, "the shipped set holds 128 thesis horizontal components, got {expected}");
    let records = table(&out, "records");
    assert_eq!(records.num_rows(), expected);
    assert!(strings(&records, "orientation").iter().all(|o| o == "H"));
    let ims = table(&out, "intensity_measures");
    assert_eq!(ims.num_rows(), expected);
    assert_eq!(strings(&ims, "record_id"), strings(&records, "record_id"));
    for c in ["pga_g", "pgv_m_s", "pgd_m", "arias_m_s", "cav_m_s", "d5_95_s", "t_uni_block_alpha10_s", "t_uni_pt_wall_alpha10_s"] {
        let v = floats(&ims, c);
        assert!(v.iter().all(|x| x.is_finite() && *x >= 0.0), "{c} has invalid values");
    }
    // the PT-wall threshold (6·tan10°/5 g = 0.212 g) is above the block's (tan10° = 0.176 g):
    // t_uni is non-increasing in the threshold, record by record (exact)
    let block = floats(&ims, "t_uni_block_alpha10_s");
    let wall = floats(&ims, "t_uni_pt_wall_alpha10_s");
    assert!(block.iter().zip(&wall).all(|(b, w)| w <= b));
    assert_eq!(ims.column("pga_g").unwrap().unit, "g");
    assert_eq!(ims.column("pgv_m_s").unwrap().unit, "m/s");
    let spectra = table(&out, "spectra");
    assert_eq!(spectra.num_rows(), expected * 100);
    assert_eq!(spectra.column("sa_g").unwrap().unit, "g");
    assert_eq!(table(&out, "rejected_records").num_rows(), 0);
    for t in [&records, &ims, &spectra] {
        for c in &t.columns {
            assert!(!c.description.is_empty(), "{}.{} lacks a description", t.name, c.name);
        }
    }
    let manifest: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    let inputs = manifest["inputs"].as_array().unwrap();
    assert_eq!(inputs.iter().filter(|i| i["status"] == "used").count(), expected);
    assert!(inputs.iter().all(|i| i["sha256"].as_str().unwrap().len() == 64));
    // every table of these stages is listed (other stages of the default study add theirs)
    let listed: Vec<&str> = manifest["tables"].as_array().unwrap().iter().map(|t| t["file"].as_str().unwrap()).collect();
    // every stage's time is recorded (issue 14); the stages run one after the other inside the
    // process, so their sum cannot exceed the process' wall-clock time measured here (exact bound)
    let seconds: Vec<f64> = manifest["stages"].as_array().unwrap().iter().map(|s| s["seconds"].as_f64().unwrap_or_else(|| panic!("no seconds: {s}"))).collect();
    assert!(seconds.iter().all(|t| t.is_finite() && *t >= 0.0), "{seconds:?}");
    assert!(seconds.iter().sum::<f64>() <= wall_clock, "{seconds:?} vs {wall_clock} s");
    for t in ["records", "rejected_records", "intensity_measures", "spectra", "responses", "flexible_responses", "wall_responses", "wall_storey_peaks", "demand_models", "fragilities", "ida_points", "ida_capacities"] {
        assert!(listed.contains(&format!("{t}.parquet").as_str()), "{t} missing from {listed:?}");
    }

    // study 4: every shipped horizontal component of the Table 5.1 records (RSN 879, 1063, 184,
    // 723; 529 is not shipped) x 3 configurations x 15 omega_n (counted from the manifest, exact)
    let table51 = manifest_rows_with_rsn(&[879, 1063, 184, 723, 529]);
    assert_eq!(table51, 8);
    let flexible = table(&out, "flexible_responses");
    assert_eq!(flexible.num_rows(), table51 * 3 * 15);
    assert!(strings(&flexible, "status").iter().all(|s| s == "completed" || s == "overturned"));

    // responses: 3 + 5 + 2 configurations per record; uplift of a rigid block from rest happens
    // iff PGA > g·tanα (thesis eq 3.1) and of the PT wall iff PGA > (P0/W + 1)·g·tanα/m_ratio
    // (eq 4.21) — checked against the independently computed PGA of intensity_measures (exact:
    // the peak of a piecewise-linear record is at a sample).
    let responses = table(&out, "responses");
    assert_eq!(responses.num_rows(), expected * 10);
    let pga: std::collections::HashMap<String, f64> = strings(&ims, "record_id").into_iter().zip(floats(&ims, "pga_g")).collect();
    let uplifted = match &responses.column("uplifted").unwrap().data {
        rockfrag_outputs::ColumnData::Bool(v) => v.clone(),
        other => panic!("{other:?}"),
    };
    let (structure, record) = (strings(&responses, "structure"), strings(&responses, "record_id"));
    let status = strings(&responses, "status");
    let tan10 = 10f64.to_radians().tan();
    for i in 0..responses.num_rows() {
        let threshold = if structure[i] == "pt_wall" { 6.0 * tan10 / 5.0 } else { tan10 };
        assert_eq!(uplifted[i], pga[&record[i]] > threshold, "{} {}", structure[i], record[i]);
        assert!(["completed", "overturned"].contains(&status[i].as_str()), "{} {}: {}", structure[i], record[i], status[i]);
    }
    // t_uni at each model's own uplift acceleration equals the ims stage's t_uni at the same
    // threshold computed from the study (1e-12 relative: the two thresholds are computed by
    // different code, g·tanα in rockfrag-rocking and the study's rule, and may differ by an ulp)
    let t_uni = floats(&responses, "t_uni_s");
    let block_t: std::collections::HashMap<String, f64> = strings(&ims, "record_id").into_iter().zip(floats(&ims, "t_uni_block_alpha10_s")).collect();
    let wall_t: std::collections::HashMap<String, f64> = strings(&ims, "record_id").into_iter().zip(floats(&ims, "t_uni_pt_wall_alpha10_s")).collect();
    for i in 0..responses.num_rows() {
        let want = if structure[i] == "pt_wall" { wall_t[&record[i]] } else { block_t[&record[i]] };
        assert!((t_uni[i] - want).abs() <= 1e-12 * want.max(1e-3), "{} {}: {} vs {want}", structure[i], record[i], t_uni[i]);
    }

    // second run: nothing to do, nothing rewritten (the manifest, timings included, untouched)
    let before = published(&out);
    let manifest_bytes = std::fs::read(out.join("manifest.json")).unwrap();
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"]);
    let (stdout, _) = text(&o);
    assert!(o.status.success());
    // records, ims, spectra, flexible_sweeps, responses, wall_responses, wall_profiles, demand_models, fragilities
    assert_eq!(stdout.matches("fresh (nothing to do)").count(), 9, "{stdout}");
    assert_eq!(published(&out), before);
    assert_eq!(std::fs::read(out.join("manifest.json")).unwrap(), manifest_bytes);
    let o = rockfrag(&["status", "--out", out.to_str().unwrap(), "--wall-records", "0"]);
    let (stdout, _) = text(&o);
    assert_eq!(stdout.matches(" fresh").count(), 9, "{stdout}");
    assert_eq!(stdout.matches("[last written in ").count(), 9, "every stage's last time is shown: {stdout}");
}

#[test]
fn catalogue_command_reports_thesis_coverage() {
    let o = rockfrag(&["catalogue"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    assert!(stdout.contains("thesis set: 101 records"), "{stdout}");
    assert!(stdout.contains("missing (RSN):"), "{stdout}");
}
