//! `rockfrag simulate`: every shipped example case runs and reports the documented fields; the
//! CLI result is the library's result (bit-identical), and the history table carries units.
//!
//! Reference: the library call `rockfrag::simulate::Case::load(..).run(..)` — this is a plumbing
//! test (exact equality); the physics is verified in stages/rocking/tests.
mod common;
use common::*;
use std::path::Path;

#[test]
fn every_example_case_runs_and_matches_the_library() {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
    let mut n = 0;
    for entry in std::fs::read_dir(&cases).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        n += 1;
        let tmp = tempfile::tempdir().unwrap();
        let json = tmp.path().join("result.json");
        let history = tmp.path().join("history.parquet");
        let o = rockfrag(&["simulate", path.to_str().unwrap(), "--out", json.to_str().unwrap(), "--history", history.to_str().unwrap()]);
        assert!(o.status.success(), "{}: {:?}", path.display(), text(&o));
        let got: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        for key in ["uplifted", "overturned", "peak_rotation_rad", "peak_angular_acceleration_rad_s2", "impacts", "peak_inerter_force_n", "status"] {
            assert!(got.get(key).is_some(), "{}: missing `{key}`", path.display());
        }
        let (lib, _) = rockfrag::simulate::Case::load(&path).unwrap().run(false);
        assert_eq!(got["peak_rotation_rad"].as_f64().unwrap(), lib.peak_rotation_rad, "{}", path.display());
        assert_eq!(got["impacts"].as_u64().unwrap(), lib.impacts);
        let h = rockfrag_outputs::read_table(&history).unwrap();
        assert!(h.num_rows() > 10);
        assert_eq!(h.column("rotation_rad").unwrap().unit, "rad");
        let theta = floats(&h, "rotation_rad");
        let peak = theta.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // the history is sampled at steps; the reported peak is located between them
        assert!(peak <= lib.peak_rotation_rad * (1.0 + 1e-12), "{}", path.display());
    }
    assert!(n >= 5, "{n} example cases");
}

#[test]
fn a_bad_case_file_names_the_file_and_problem() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("case.toml");
    std::fs::write(&path, "[model]\ntype = \"rigid_block\"\nalpha_deg = 10.0\n\n[excitation]\ntype = \"sine_pulse\"\nfrequency_ratio = 2.0\namplitude_ratio = 2.0\nduration_s = 5.0\n").unwrap();
    let o = rockfrag(&["simulate", path.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("case.toml") && stderr.contains("half_diagonal_m"), "{stderr}");
    std::fs::write(&path, "[model]\ntype = \"rigid_block\"\nalpha_deg = 10.0\nhalf_diagonal_m = 1.0\n\n[excitation]\ntype = \"sine\"\n").unwrap();
    let o = rockfrag(&["simulate", path.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("sine_pulse"), "{stderr}");
}
