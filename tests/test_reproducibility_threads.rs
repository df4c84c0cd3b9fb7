//! Determinism: the same study gives bit-identical Parquet, manifest, summary and plots whatever
//! the thread count, and whatever the cache held. Reference: byte equality (no tolerance).
mod common;
use common::*;

#[test]
fn one_and_two_threads_give_identical_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let dirs: Vec<_> = ["j1", "j2", "j2-again"].iter().map(|d| tmp.path().join(d)).collect();
    for (dir, jobs) in dirs.iter().zip(["1", "2", "2"]) {
        let o = rockfrag(&["run", "--out", dir.to_str().unwrap(), "-j", jobs, "--wall-records", "2", "-q"]);
        assert!(o.status.success(), "{:?}", text(&o));
    }
    let reference = published(&dirs[0]);
    // every table the manifest lists, plus manifest.json, summary.md and report.html (counted
    // from the manifest so that a stage added to the default study does not need this number edited)
    let manifest: serde_json::Value = serde_json::from_slice(&std::fs::read(dirs[0].join("manifest.json")).unwrap()).unwrap();
    let tables = manifest["tables"].as_array().unwrap().len();
    assert!(tables >= 12, "{tables} tables");
    assert_eq!(reference.len(), tables + 3, "tables + manifest + summary.md + report.html");
    assert!(reference.iter().any(|(n, _)| n == "flexible_responses.parquet"));
    for dir in &dirs[1..] {
        let other = published(dir);
        for ((name, a), (other_name, b)) in reference.iter().zip(&other) {
            assert_eq!(name, other_name);
            assert!(a == b, "{name} differs between thread counts");
        }
        // the plots (SVG and PNG) too
        let (pa, pb) = (published(&dirs[0].join("plots")), published(&dir.join("plots")));
        assert!(pa.len() > 10 && pa.len() == pb.len());
        for ((name, a), (_, b)) in pa.iter().zip(&pb) {
            assert!(a == b, "plots/{name} differs between thread counts");
        }
    }
}
