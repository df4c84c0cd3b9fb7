//! Killing a run midway and rerunning gives outputs identical to an uninterrupted run.
//! Reference: byte equality with an uninterrupted run (no tolerance).
mod common;
use common::*;
use std::process::Command;
use std::time::Duration;

#[test]
fn killed_run_then_rerun_equals_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = tmp.path().join("clean");
    let o = rockfrag(&["run", "--out", clean.to_str().unwrap(), "--wall-records", "0", "-q"]);
    assert!(o.status.success());
    let reference = published(&clean);

    // kill at several points of a fresh run (whatever stage it is in), then finish it
    for delay_ms in [30u64, 120, 300] {
        let out = tmp.path().join(format!("killed-{delay_ms}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_rockfrag"))
            .args(["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"])
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(delay_ms));
        let _ = child.kill();
        let _ = child.wait();
        let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"]);
        assert!(o.status.success(), "{:?}", text(&o));
        let got = published(&out);
        let names: Vec<_> = got.iter().map(|(n, _)| n.clone()).collect();
        assert!(names.iter().all(|n| !n.contains(".tmp")), "temporary files left: {names:?}");
        assert_eq!(got, reference, "kill after {delay_ms} ms");
    }

    // a deterministic interruption: state lost, a table lost, half the cache lost, a stray temp file
    let out = tmp.path().join("damaged");
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"]);
    assert!(o.status.success());
    std::fs::remove_file(out.join(".rockfrag/state.json")).unwrap();
    std::fs::remove_file(out.join("intensity_measures.parquet")).unwrap();
    std::fs::write(out.join(".spectra.parquet.tmp-999"), b"partial").unwrap();
    let spectra_cache = out.join(".rockfrag/cache/spectra");
    for (i, shard) in std::fs::read_dir(&spectra_cache).unwrap().enumerate() {
        if i % 2 == 0 {
            std::fs::remove_dir_all(shard.unwrap().path()).unwrap();
        }
    }
    // a unit's temporary file of a writer killed two hours ago (an orphan: removed by the next
    // plain run; the fresh one above may belong to a live writer and stays)
    let first_shard = std::fs::read_dir(&spectra_cache).unwrap().next().unwrap().unwrap().path();
    let orphan = first_shard.join(".0123.json.tmp-4242-0");
    std::fs::write(&orphan, b"{\"half").unwrap();
    std::fs::File::options().write(true).open(&orphan).unwrap().set_modified(std::time::SystemTime::now() - Duration::from_secs(7200)).unwrap();
    let o = rockfrag(&["status", "--out", out.to_str().unwrap(), "--wall-records", "0"]);
    assert!(text(&o).0.contains("2 temporary file(s) of interrupted writers") && text(&o).0.contains("1 older than"), "{:?}", text(&o));
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "0", "-q"]);
    assert!(o.status.success());
    assert!(!orphan.exists(), "the orphaned temporary file is removed");
    assert!(text(&o).1.contains("removed 1 temporary file(s)"), "{:?}", text(&o));
    std::fs::remove_file(out.join(".spectra.parquet.tmp-999")).unwrap();
    assert_eq!(published(&out), reference);
}
