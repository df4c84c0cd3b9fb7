//! The single-node Slurm cluster used by the `rockfrag slurm` tests (issue 12) really runs
//! array jobs, `afterok` dependencies, per-task cancellation and reports failures.
//! Reference: the behaviour Slurm documents for `--array`, `--dependency=afterok` and
//! `scancel <job>_<task>` (sbatch(1), scancel(1)); the expected task outputs are the task
//! indices themselves, compared exactly (no tolerance).
mod common;
use common::slurm::SlurmCluster;
use std::fs;
use std::time::{Duration, Instant};

#[test]
fn single_node_cluster_runs_arrays_dependencies_and_cancellation() {
    let cluster = SlurmCluster::start().unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{} started on node {} in {:.2?}", cluster.version, cluster.host, cluster.startup);
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();

    // a 4-task array writing its index, then an afterok job concatenating the outputs
    let array = d.join("array.sh");
    fs::write(
        &array,
        format!(
            "#!/bin/sh\n#SBATCH --array=0-3\n#SBATCH --output={d}/%A_%a.out\n#SBATCH --ntasks=1\n\
             echo \"$SLURM_ARRAY_TASK_ID\" > {d}/task_$SLURM_ARRAY_TASK_ID.txt\n\
             echo \"task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_JOB_ID\"\n",
            d = d.display()
        ),
    )
    .unwrap();
    let gather = d.join("gather.sh");
    fs::write(
        &gather,
        format!(
            "#!/bin/sh\n#SBATCH --output={d}/gather.out\n\
             for i in 0 1 2 3; do cat {d}/task_$i.txt; done > {d}/all.txt\n",
            d = d.display()
        ),
    )
    .unwrap();
    let t0 = Instant::now();
    let a = cluster.sbatch(&array, &[]).unwrap_or_else(|e| panic!("{e}"));
    let g = cluster
        .sbatch(&gather, &[&format!("--dependency=afterok:{a}")])
        .unwrap_or_else(|e| panic!("{e}"));
    let tasks = cluster.wait_for(&a, Duration::from_secs(40)).unwrap_or_else(|e| panic!("{e}"));
    let gathered = cluster.wait_for(&g, Duration::from_secs(40)).unwrap_or_else(|e| panic!("{e}"));
    let turnaround = t0.elapsed();
    let keys: Vec<String> = tasks.iter().map(|r| r.key()).collect();
    assert_eq!(keys, (0..4).map(|i| format!("{a}_{i}")).collect::<Vec<_>>(), "{tasks:?}");
    assert!(tasks.iter().all(|r| r.state == "COMPLETED" && r.exit_code == "0:0"), "{tasks:?}");
    assert_eq!(gathered.len(), 1, "{gathered:?}");
    assert_eq!(gathered[0].state, "COMPLETED", "{gathered:?}");
    assert_eq!(fs::read_to_string(d.join("all.txt")).unwrap(), "0\n1\n2\n3\n");
    for i in 0..4 {
        let out = fs::read_to_string(d.join(format!("{a}_{i}.out"))).unwrap();
        assert_eq!(out, format!("task {i} of {a}\n"));
    }
    eprintln!("4-task array + afterok job: {turnaround:.2?} from submission to both finished");

    // a sleeping 2-task array; cancelling running task 1 leaves task 0 to complete
    let sleepy = d.join("sleepy.sh");
    fs::write(
        &sleepy,
        format!("#!/bin/sh\n#SBATCH --array=0-1\n#SBATCH --output={}/sleepy_%A_%a.out\nsleep 4\n", d.display()),
    )
    .unwrap();
    let t1 = Instant::now();
    let s = cluster.sbatch(&sleepy, &[]).unwrap_or_else(|e| panic!("{e}"));
    // both tasks run at once (2 CPUs); a task cancelled while pending would leave no record
    cluster.wait_running(&s, 2, Duration::from_secs(30)).unwrap_or_else(|e| panic!("{e}"));
    cluster.scancel(&format!("{s}_1")).unwrap_or_else(|e| panic!("{e}"));
    let tasks = cluster.wait_for(&s, Duration::from_secs(40)).unwrap_or_else(|e| panic!("{e}"));
    let states: Vec<(String, String)> = tasks.iter().map(|r| (r.key(), r.state.clone())).collect();
    assert_eq!(
        states,
        vec![(format!("{s}_0"), "COMPLETED".to_string()), (format!("{s}_1"), "CANCELLED".to_string())],
        "{tasks:?}"
    );
    eprintln!("2-task array with one task cancelled: {:.2?}", t1.elapsed());

    // a failing job, and an afterok job on it, which kill_invalid_depend cancels
    let failing = d.join("failing.sh");
    fs::write(&failing, format!("#!/bin/sh\n#SBATCH --output={}/failing.out\nexit 3\n", d.display())).unwrap();
    let t3 = Instant::now();
    let f = cluster.sbatch(&failing, &[]).unwrap_or_else(|e| panic!("{e}"));
    let after = cluster
        .sbatch(&gather, &[&format!("--dependency=afterok:{f}")])
        .unwrap_or_else(|e| panic!("{e}"));
    let failed = cluster.wait_for(&f, Duration::from_secs(30)).unwrap_or_else(|e| panic!("{e}"));
    let never = cluster.wait_for(&after, Duration::from_secs(30)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((failed[0].state.as_str(), failed[0].exit_code.as_str()), ("FAILED", "3:0"), "{failed:?}");
    assert_eq!(never[0].state, "CANCELLED", "{never:?}");
    eprintln!("failing job + never-satisfied dependant: {:.2?} ({never:?})", t3.elapsed());

    let t2 = Instant::now();
    drop(cluster);
    eprintln!("cluster stopped in {:.2?}", t2.elapsed());
}
