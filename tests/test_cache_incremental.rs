//! Caching at per-record granularity, and `status` explanations.
//!
//! Reference: the run report's computed/cached counts are exact consequences of the key design
//! (a unit key depends on the stage version, its parameters and the record's bytes only).
mod common;
use common::*;

const FILES: [&str; 4] = [
    "RSN1063_NORTHR_RRS228.AT2",
    "RSN1003_NORTHR_STN020.AT2",
    "NST-N.AT2",
    "RSN1106_KOBE_KJM000.AT2",
];

fn run(study: &std::path::Path, out: &std::path::Path) -> String {
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    stdout
}

fn status(study: &std::path::Path, out: &std::path::Path) -> String {
    let o = rockfrag(&["status", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success());
    text(&o).0
}

#[test]
fn adding_a_record_recomputes_only_that_record_and_parameters_rerun_only_their_stage() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("records");
    let out = tmp.path().join("out");
    copy_plain(&records, &FILES[..3]);
    let spectrum = "[ims.spectrum]\nperiods_s = [0.1, 0.5, 1.0]\n";
    let threshold = "[[ims.t_uni]]\nname = \"a10\"\nrule = \"rigid_block\"\nalpha_deg = 10.0\n";
    let study = study(tmp.path(), &records, &format!("{spectrum}damping = [0.05]\n\n{threshold}"));

    assert!(status(&study, &out).contains("never read"));
    let first = run(&study, &out);
    assert!(first.contains("ims      written (3 computed, 0 cached)"), "{first}");

    // one more record: only it is computed
    copy_plain(&records, &FILES[3..]);
    let why = status(&study, &out);
    assert!(why.contains("new, changed or never read: RSN1106_KOBE_KJM000.AT2"), "{why}");
    let second = run(&study, &out);
    assert!(second.contains("ims      written (1 computed, 3 cached)"), "{second}");
    assert!(second.contains("spectra  written (1 computed, 3 cached)"), "{second}");
    assert_eq!(table(&out, "intensity_measures").num_rows(), 4);

    // a spectra parameter: spectra stale with the reason, ims untouched
    let study = common::study(tmp.path(), &records, &format!("{spectrum}damping = [0.02]\n\n{threshold}"));
    let why = status(&study, &out);
    assert!(why.contains("records  fresh") && why.contains("ims      fresh"), "{why}");
    assert!(why.contains("spectra  stale") && why.contains("parameter `damping` changed: [0.05] -> [0.02]"), "{why}");
    let third = run(&study, &out);
    assert!(third.contains("ims      fresh"), "{third}");
    assert!(third.contains("spectra  written (4 computed, 0 cached)"), "{third}");

    // back to the old value: everything is in the cache
    let study = common::study(tmp.path(), &records, &format!("{spectrum}damping = [0.05]\n\n{threshold}"));
    let fourth = run(&study, &out);
    assert!(fourth.contains("spectra  written (0 computed, 4 cached)"), "{fourth}");

    // one record edited: exactly that record is recomputed
    let path = records.join(FILES[0]);
    let text = std::fs::read_to_string(&path).unwrap().replacen("E-03", "E-02", 1);
    std::fs::write(&path, text).unwrap();
    let fifth = run(&study, &out);
    assert!(fifth.contains("ims      written (1 computed, 3 cached)"), "{fifth}");

    // a modified output is detected and rewritten
    std::fs::write(out.join("spectra.parquet"), b"garbage").unwrap();
    let why = status(&study, &out);
    assert!(why.contains("output `spectra.parquet` was modified"), "{why}");
    let sixth = run(&study, &out);
    assert!(sixth.contains("spectra  written (0 computed, 4 cached)"), "{sixth}");
    assert_eq!(table(&out, "spectra").num_rows(), 12);
}
