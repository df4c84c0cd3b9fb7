//! Issue 12: a study spread over a real (single-node) Slurm cluster's array jobs gives the same
//! bytes as a single-machine run; a task cancelled mid-run loses only its own units; two shards
//! of one wave writing one cache folder at once leave no corrupt unit.
//! Reference: a local `rockfrag run` of the same reduced default study (`--wall-records 2`);
//! every output file (tables, manifest, summary, report, plots) compared byte for byte (no
//! tolerance).
mod common;
use common::slurm::SlurmCluster;
use common::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

const WALL_RECORDS: &str = "2";

/// Every output file under `dir` (relative path → bytes), without the cache, shard scratch and
/// Slurm folders.
fn outputs(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let name = e.file_name();
            if name == ".rockfrag" || name == "slurm" {
                continue;
            }
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let bytes = std::fs::read(&p).unwrap();
                // the stage timings are the one field of the manifest that differs between runs
                let bytes = if name == "manifest.json" { common::without_timings(&bytes) } else { bytes };
                out.insert(p.strip_prefix(root).unwrap().to_path_buf(), bytes);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn assert_same_outputs(reference: &BTreeMap<PathBuf, Vec<u8>>, dir: &Path, what: &str) {
    let other = outputs(dir);
    assert_eq!(reference.keys().collect::<Vec<_>>(), other.keys().collect::<Vec<_>>(), "{what}: not the same files");
    for (name, bytes) in reference {
        assert!(bytes == &other[name], "{what}: {} differs from the local run", name.display());
    }
}

/// `rockfrag slurm --submit` against `cluster`; the job ids of wave 0, wave 1 and the merge.
fn submit(cluster: &SlurmCluster, out: &Path) -> Vec<String> {
    let o = Command::new(env!("CARGO_BIN_EXE_rockfrag"))
        .envs(cluster.env())
        .args(["slurm", "--out", out.to_str().unwrap(), "--tasks", "4", "--wall-records", WALL_RECORDS, "--submit"])
        .output()
        .unwrap();
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "rockfrag slurm --submit: {stdout}{stderr}");
    let ids: Vec<String> = stdout.lines().map(|l| l.split_whitespace().nth(1).unwrap().to_owned()).collect();
    assert_eq!(stdout.lines().map(|l| l.split_whitespace().next().unwrap()).collect::<Vec<_>>(), ["wave0", "wave1", "merge"], "{stdout}");
    ids
}

fn marker(out: &Path, wave: u32, task: usize) -> serde_json::Value {
    let path = out.join(format!(".rockfrag/shards/wave{wave}/task{task}of4.json"));
    serde_json::from_slice(&std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))).unwrap()
}

/// Units of every stage folder of the cache, each checked to be whole JSON. A writer killed
/// mid-write (a cancelled task) may leave its temporary file (`.<key>.json.tmp-<pid>-<n>`): it is
/// never read as a unit, and allowed only with `killed_writers`.
fn cache_units(out: &Path, killed_writers: bool) -> usize {
    let mut n = 0;
    let root = out.join(".rockfrag/cache");
    for stage in std::fs::read_dir(&root).unwrap().flatten() {
        for shard in std::fs::read_dir(stage.path()).unwrap().flatten() {
            for e in std::fs::read_dir(shard.path()).unwrap().flatten() {
                let p = e.path();
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                if name.starts_with('.') {
                    assert!(killed_writers && name.contains(".tmp-"), "a temporary file was left in the cache: {}", p.display());
                    continue;
                }
                let bytes = std::fs::read(&p).unwrap();
                serde_json::from_slice::<serde_json::Value>(&bytes).unwrap_or_else(|e| panic!("corrupt unit {}: {e}", p.display()));
                n += 1;
            }
        }
    }
    n
}

#[test]
fn sharded_slurm_run_equals_local_run_and_survives_a_cancelled_task() {
    let cluster = SlurmCluster::start().unwrap_or_else(|e| panic!("{e}"));
    let tmp = tempfile::tempdir().unwrap();

    // the reference: one process
    let local = tmp.path().join("local");
    let t0 = Instant::now();
    let o = rockfrag(&["run", "--out", local.to_str().unwrap(), "--wall-records", WALL_RECORDS, "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let local_time = t0.elapsed();
    let reference = outputs(&local);
    assert!(reference.len() > 30, "{} output files", reference.len());

    // 1. a 4-task array per wave, then the merge
    let out = tmp.path().join("slurm");
    let t0 = Instant::now();
    let ids = submit(&cluster, &out);
    for id in &ids {
        let recs = cluster.wait_for(id, Duration::from_secs(900)).unwrap_or_else(|e| panic!("{e}"));
        assert!(recs.iter().all(|r| r.state == "COMPLETED"), "job {id}: {recs:?}\n{}", logs(&out));
    }
    eprintln!("local run {local_time:.1?}; Slurm (2 waves × 4 tasks + merge on 2 CPUs) {:.1?}", t0.elapsed());
    assert_same_outputs(&reference, &out, "4-task Slurm run");
    let mut computed = [0u64; 2];
    for wave in 0..2 {
        for task in 0..4 {
            let m = marker(&out, wave, task);
            assert_eq!(m["state"], "completed", "{m}");
            computed[wave as usize] += m["counts"]["computed"].as_u64().unwrap();
        }
    }
    assert!(computed[0] > 0 && computed[1] > 0, "every wave computes units: {computed:?}");
    // the merge found every unit in the cache: its log reports no computed unit
    let merge_log = std::fs::read_to_string(out.join(format!("slurm/logs/merge_{}.out", ids[2]))).unwrap();
    for line in merge_log.lines().filter(|l| l.contains(" written (")) {
        assert!(line.contains("(0 computed") || line.contains("fragilities") || line.contains("demand_models") || line.contains("hazard"), "the merge computed units: {line}\n{merge_log}");
    }
    let units_once = cache_units(&out, false);

    // 2. cancel a running task of wave 0, then resubmit
    let out2 = tmp.path().join("slurm-cancelled");
    let ids = submit(&cluster, &out2);
    let wave0 = &ids[0];
    cluster.wait_running(wave0, 1, Duration::from_secs(120)).unwrap_or_else(|e| panic!("{e}"));
    let running = cluster.show_job(wave0).unwrap();
    let victim = running.iter().find(|r| r.state == "RUNNING").unwrap().array_task.clone().unwrap();
    let victim: usize = victim.parse().unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    cluster.scancel(&format!("{wave0}_{victim}")).unwrap();
    for id in &ids {
        cluster.wait_for(id, Duration::from_secs(900)).unwrap_or_else(|e| panic!("{e}"));
    }
    let recs = cluster.show_job(wave0).unwrap();
    let state = |r: &Vec<common::slurm::JobRecord>, t: usize| r.iter().find(|x| x.array_task.as_deref() == Some(&t.to_string())).map(|x| x.state.clone());
    assert_eq!(state(&recs, victim).as_deref(), Some("CANCELLED"), "the task must be cancelled mid-run: {recs:?}");
    assert_eq!(marker(&out2, 0, victim)["state"], "running", "a killed shard's marker stays `running`");
    // status names the killed task
    let o = Command::new(env!("CARGO_BIN_EXE_rockfrag")).args(["status", "--out", out2.to_str().unwrap(), "--wall-records", WALL_RECORDS]).output().unwrap();
    let (status, _) = text(&o);
    assert!(status.contains(&format!("task {victim}/4")) && status.contains("not finished"), "{status}");
    assert!(status.contains("units cached") && status.contains("missing"), "{status}");
    assert!(!out2.join("fragilities.parquet").exists(), "no aggregate is written before the merge");
    let ids = submit(&cluster, &out2);
    for id in &ids {
        let recs = cluster.wait_for(id, Duration::from_secs(900)).unwrap_or_else(|e| panic!("{e}"));
        assert!(recs.iter().all(|r| r.state == "COMPLETED"), "job {id}: {recs:?}\n{}", logs(&out2));
    }
    for task in (0..4).filter(|&t| t != victim) {
        let m = marker(&out2, 0, task);
        assert_eq!(m["counts"]["computed"], 0, "task {task} recomputed units after the resubmission: {m}");
    }
    let m = marker(&out2, 0, victim);
    assert_eq!(m["state"], "completed", "{m}");
    assert!(m["counts"]["computed"].as_u64().unwrap() > 0, "the cancelled task's missing units are computed again: {m}");
    assert_same_outputs(&reference, &out2, "cancelled and resubmitted Slurm run");
    assert_eq!(cache_units(&out2, true), units_once, "the same units as an uninterrupted sharded run");

    // 3. two shards of one wave (and a duplicate of one of them) at once on one cache folder
    let out3 = tmp.path().join("concurrent");
    let shard = |k: &str| {
        Command::new(env!("CARGO_BIN_EXE_rockfrag"))
            .args(["run", "--out", out3.to_str().unwrap(), "--wall-records", WALL_RECORDS, "-q", "-j", "1", "--shard", k, "--wave", "0"])
            .spawn()
            .unwrap()
    };
    let children = [shard("0/2"), shard("1/2"), shard("0/2")];
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    cache_units(&out3, false);
    let o = rockfrag(&["run", "--out", out3.to_str().unwrap(), "--wall-records", WALL_RECORDS, "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_same_outputs(&reference, &out3, "two concurrent shards, then a plain run");
}

fn logs(out: &Path) -> String {
    let mut s = String::new();
    if let Ok(entries) = std::fs::read_dir(out.join("slurm/logs")) {
        for e in entries.flatten() {
            let text = std::fs::read_to_string(e.path()).unwrap_or_default();
            let tail: Vec<&str> = text.lines().rev().take(10).collect();
            s.push_str(&format!("--- {}\n{}\n", e.path().display(), tail.into_iter().rev().collect::<Vec<_>>().join("\n")));
        }
    }
    s
}
