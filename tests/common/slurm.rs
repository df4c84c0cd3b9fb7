//! A real single-node Slurm cluster started on the machine itself, for the tests of issue 12
//! (`rockfrag run --shard K/N`, waves as array jobs, `rockfrag slurm`).
//!
//! [`SlurmCluster::start`] generates a `slurm.conf` in a fresh temporary folder (the short
//! hostname is both controller and the only node, `CPUs=2`, `ProctrackType=proctrack/linuxproc`,
//! `TaskPlugin=task/none`, no accounting, state/spool/log/pid files under the folder, ports
//! probed free per instance), starts `munged`, `slurmctld` and `slurmd` in the foreground as
//! child processes and waits until `sinfo` reports the node `idle`. Dropping the value cancels
//! the remaining jobs, stops the three daemons by their process ids (never by name), waits for
//! them and removes the folder. A watchdog shell (also stopped by pid) kills the daemons by pid
//! if the test process dies without dropping the cluster.
//!
//! Without accounting, finished jobs are only visible through `scontrol show job` until
//! `MinJobAge` expires; the generated configuration sets `MinJobAge=600` so that final states
//! (`COMPLETED`, `FAILED`, `CANCELLED`, …) can be read back by [`SlurmCluster::wait_for`].
//! `DependencyParameters=kill_invalid_depend` makes jobs whose dependency can never be
//! satisfied end as `CANCELLED` instead of pending forever.
//!
//! Clusters are serialised through an exclusive lock on a file in the system temp folder, so
//! tests in parallel threads or processes never run two of them at once.
use std::collections::BTreeMap;
use std::fs::{self, File};
use std::io::{Read, Seek, SeekFrom};
use std::net::TcpListener;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Programs the cluster needs, with the Debian package that ships each.
const PROGRAMS: [(&str, &str); 10] = [
    ("munged", "munge"),
    ("munge", "munge"),
    ("slurmctld", "slurm-wlm (slurmctld)"),
    ("slurmd", "slurm-wlm (slurmd)"),
    ("sbatch", "slurm-wlm (slurm-client)"),
    ("squeue", "slurm-wlm (slurm-client)"),
    ("scontrol", "slurm-wlm (slurm-client)"),
    ("scancel", "slurm-wlm (slurm-client)"),
    ("sinfo", "slurm-wlm (slurm-client)"),
    ("sh", "dash"),
];

/// Job states after which a job (or array task) never changes again.
const TERMINAL: [&str; 10] = [
    "COMPLETED",
    "FAILED",
    "CANCELLED",
    "TIMEOUT",
    "NODE_FAIL",
    "PREEMPTED",
    "OUT_OF_MEMORY",
    "BOOT_FAIL",
    "DEADLINE",
    "SPECIAL_EXIT",
];

/// One record of `scontrol show job -o`: a plain job, one array task, or the still-pending
/// remainder of an array (`array_task` then holds a range such as `2-3` or `[2-3%1]`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct JobRecord {
    /// `JobId` (for an array task, the task's own job id).
    pub job_id: String,
    /// `ArrayJobId`, when the record belongs to an array.
    pub array_job: Option<String>,
    /// `ArrayTaskId` (a single index, or a range for the pending remainder).
    pub array_task: Option<String>,
    /// `JobState`, e.g. `COMPLETED`.
    pub state: String,
    /// `ExitCode`, `status:signal`.
    pub exit_code: String,
    /// `Reason` (why it is pending, or `None`).
    pub reason: String,
}

impl JobRecord {
    /// `A_i` for an array task, the job id otherwise.
    pub fn key(&self) -> String {
        match (&self.array_job, &self.array_task) {
            (Some(a), Some(t)) => format!("{a}_{t}"),
            _ => self.job_id.clone(),
        }
    }

    /// Whether the state can no longer change.
    pub fn is_terminal(&self) -> bool {
        TERMINAL.contains(&self.state.as_str())
    }
}

/// A running single-node Slurm cluster; stopped again on drop.
pub struct SlurmCluster {
    dir: Option<tempfile::TempDir>,
    conf: PathBuf,
    /// `(name, child)` in start order: munged, slurmctld, slurmd.
    daemons: Vec<(&'static str, Child)>,
    watchdog: Option<Child>,
    _lock: File,
    /// Wall time from the start of [`SlurmCluster::start`] until the node was idle.
    pub startup: Duration,
    /// The short hostname used as controller and node name.
    pub host: String,
    /// `slurmctld -V`, e.g. `slurm-wlm 22.05.8`.
    pub version: String,
}

fn which(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .chain(["/usr/sbin", "/sbin", "/usr/bin", "/bin"].iter().map(PathBuf::from))
        .map(|d| d.join(program))
        .find(|p| p.metadata().map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0).unwrap_or(false))
}

fn short_hostname() -> Result<String, String> {
    let raw = fs::read_to_string("/proc/sys/kernel/hostname")
        .map_err(|e| format!("cannot read /proc/sys/kernel/hostname: {e}"))?;
    let short = raw.trim().split('.').next().unwrap_or("").to_string();
    if short.is_empty() {
        return Err(format!("empty hostname in /proc/sys/kernel/hostname ({raw:?})"));
    }
    Ok(short)
}

/// Memory to declare for the node: half of `MemTotal`, at most 4096 MB, at least 64 MB
/// (slurmd drains a node whose declared `RealMemory` exceeds the real one).
fn real_memory_mb() -> u64 {
    let kb = fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse::<u64>().ok()))
        })
        .unwrap_or(2 * 1024 * 1024);
    (kb / 1024 / 2).clamp(64, 4096)
}

/// Two distinct TCP ports that were free a moment ago (bound to port 0 and released).
fn free_ports() -> Result<(u16, u16), String> {
    let a = TcpListener::bind("0.0.0.0:0").map_err(|e| format!("port probe: {e}"))?;
    let b = TcpListener::bind("0.0.0.0:0").map_err(|e| format!("port probe: {e}"))?;
    let pa = a.local_addr().map_err(|e| format!("port probe: {e}"))?.port();
    let pb = b.local_addr().map_err(|e| format!("port probe: {e}"))?.port();
    Ok((pa, pb))
}

/// The last `n` lines of a file (or a note that it is missing).
fn tail(path: &Path, n: usize) -> String {
    let mut f = match File::open(path) {
        Ok(f) => f,
        Err(e) => return format!("--- {} (unreadable: {e})\n", path.display()),
    };
    let len = f.metadata().map(|m| m.len()).unwrap_or(0);
    let _ = f.seek(SeekFrom::Start(len.saturating_sub(16 * 1024)));
    let mut s = String::new();
    let mut buf = Vec::new();
    let _ = f.read_to_end(&mut buf);
    s.push_str(&String::from_utf8_lossy(&buf));
    let lines: Vec<&str> = s.lines().collect();
    let start = lines.len().saturating_sub(n);
    format!("--- {} (last {} lines)\n{}\n", path.display(), lines.len() - start, lines[start..].join("\n"))
}

/// Parse `scontrol show job -o` output: one record per line, `Key=Value` fields.
pub fn parse_show_job(text: &str) -> Vec<JobRecord> {
    text.lines()
        .filter(|l| l.contains("JobId="))
        .map(|line| {
            let mut fields = BTreeMap::new();
            for tok in line.split_whitespace() {
                if let Some((k, v)) = tok.split_once('=') {
                    fields.entry(k.to_string()).or_insert_with(|| v.to_string());
                }
            }
            let get = |k: &str| fields.get(k).cloned();
            JobRecord {
                job_id: get("JobId").unwrap_or_default(),
                array_job: get("ArrayJobId"),
                array_task: get("ArrayTaskId"),
                state: get("JobState").unwrap_or_default(),
                exit_code: get("ExitCode").unwrap_or_default(),
                reason: get("Reason").unwrap_or_default(),
            }
        })
        .collect()
}

impl SlurmCluster {
    /// Start munged, slurmctld and slurmd on a generated configuration and wait (≤ 60 s)
    /// until the node is idle. Errors name a missing program and its Debian package, or carry
    /// the daemons' log tails.
    pub fn start() -> Result<SlurmCluster, String> {
        let t0 = Instant::now();
        let missing: Vec<String> = PROGRAMS
            .iter()
            .filter(|(p, _)| which(p).is_none())
            .map(|(p, pkg)| format!("`{p}` (Debian package {pkg})"))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "cannot start a Slurm test cluster: missing {}; install with \
                 `apt-get install -y slurm-wlm munge` (.ci/run does this when they are missing)",
                missing.join(", ")
            ));
        }

        // slurmd must be root to launch jobs (SlurmdUser=root); say so rather than fail obscurely
        let status = fs::read_to_string("/proc/self/status").unwrap_or_default();
        let uid = status
            .lines()
            .find(|l| l.starts_with("Uid:"))
            .and_then(|l| l.split_whitespace().nth(1).map(str::to_string))
            .unwrap_or_default();
        if uid != "0" {
            return Err(format!(
                "cannot start a Slurm test cluster: slurmd needs root, this process runs as uid {uid:?}"
            ));
        }

        // one cluster at a time on this machine (threads of one test binary or other processes)
        let lock_path = std::env::temp_dir().join("rockfrag-slurm-test-cluster.lock");
        let lock = File::options()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(|e| format!("cannot open lock file {}: {e}", lock_path.display()))?;
        let deadline = Instant::now() + Duration::from_secs(300);
        loop {
            match lock.try_lock() {
                Ok(()) => break,
                Err(std::fs::TryLockError::WouldBlock) if Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(200))
                }
                Err(e) => {
                    return Err(format!(
                        "cannot lock {} (another Slurm test cluster running for 300 s?): {e}",
                        lock_path.display()
                    ))
                }
            }
        }

        let host = short_hostname()?;
        let version = Command::new("slurmctld")
            .arg("-V")
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .unwrap_or_default();
        let dir = tempfile::Builder::new()
            .prefix("rockfrag-slurm-")
            .tempdir()
            .map_err(|e| format!("cannot create temp dir: {e}"))?;
        let d = dir.path().to_path_buf();
        let mkdir = |p: &Path, mode: u32| -> Result<(), String> {
            fs::create_dir_all(p).map_err(|e| format!("cannot create {}: {e}", p.display()))?;
            fs::set_permissions(p, fs::Permissions::from_mode(mode))
                .map_err(|e| format!("cannot chmod {}: {e}", p.display()))
        };
        // munged insists on execute permission for all on the socket's folders, and on the
        // key file being readable by its owner only
        mkdir(&d, 0o755)?;
        for (sub, mode) in [("munge", 0o755), ("state", 0o700), ("spool", 0o755), ("log", 0o755)] {
            mkdir(&d.join(sub), mode)?;
        }
        let key = d.join("munge/munge.key");
        let mut bytes = vec![0u8; 1024];
        File::open("/dev/urandom")
            .and_then(|mut f| f.read_exact(&mut bytes))
            .map_err(|e| format!("cannot read /dev/urandom for the munge key: {e}"))?;
        fs::write(&key, &bytes).map_err(|e| format!("cannot write {}: {e}", key.display()))?;
        fs::set_permissions(&key, fs::Permissions::from_mode(0o400))
            .map_err(|e| format!("cannot chmod {}: {e}", key.display()))?;
        let socket = d.join("munge/munge.sock");

        let (ctld_port, slurmd_port) = free_ports()?;
        let conf = d.join("slurm.conf");
        let p = |s: &str| d.join(s).display().to_string();
        let text = format!(
            "# generated by tests/common/slurm.rs for one test run\n\
             ClusterName=rockfragtest\n\
             SlurmctldHost={host}\n\
             SlurmctldPort={ctld_port}\n\
             SlurmdPort={slurmd_port}\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={socket}\n\
             SlurmUser=root\n\
             SlurmdUser=root\n\
             StateSaveLocation={state}\n\
             SlurmdSpoolDir={spool}\n\
             SlurmctldPidFile={ctld_pid}\n\
             SlurmdPidFile={slurmd_pid}\n\
             SlurmctldLogFile={ctld_log}\n\
             SlurmdLogFile={slurmd_log}\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             JobCompType=jobcomp/none\n\
             SchedulerType=sched/backfill\n\
             SchedulerParameters=batch_sched_delay=0\n\
             DependencyParameters=kill_invalid_depend\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             MpiDefault=none\n\
             ReturnToService=2\n\
             MinJobAge=600\n\
             SlurmctldTimeout=30\n\
             SlurmdTimeout=30\n\
             NodeName={host} CPUs=2 RealMemory={mem} State=UNKNOWN\n\
             PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n",
            socket = socket.display(),
            state = p("state"),
            spool = p("spool"),
            ctld_pid = p("slurmctld.pid"),
            slurmd_pid = p("slurmd.pid"),
            ctld_log = p("log/slurmctld.log"),
            slurmd_log = p("log/slurmd.log"),
            mem = real_memory_mb(),
        );
        fs::write(&conf, text).map_err(|e| format!("cannot write {}: {e}", conf.display()))?;

        let mut cluster = SlurmCluster {
            dir: Some(dir),
            conf: conf.clone(),
            daemons: Vec::new(),
            watchdog: None,
            _lock: lock,
            startup: Duration::ZERO,
            host,
            version,
        };
        let munge_args: Vec<String> = vec![
            "-F".into(),
            format!("--socket={}", socket.display()),
            format!("--key-file={}", key.display()),
            format!("--pid-file={}", p("munge/munged.pid")),
            // with -F munged logs to stderr, captured in log/munged.stdout
            format!("--seed-file={}", p("munge/munged.seed")),
        ];
        cluster.spawn("munged", &munge_args)?;
        // munged must answer before slurmctld asks it for credentials
        let deadline = Instant::now() + Duration::from_secs(10);
        while !socket.exists() {
            cluster.check_alive()?;
            if Instant::now() > deadline {
                return Err(cluster.failure("munged did not create its socket within 10 s"));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let conf_s = conf.display().to_string();
        cluster.spawn("slurmctld", &["-D".into(), "-f".into(), conf_s.clone()])?;
        cluster.spawn("slurmd", &["-D".into(), "-f".into(), conf_s])?;
        cluster.start_watchdog()?;

        let deadline = Instant::now() + Duration::from_secs(60);
        let mut last = String::new();
        loop {
            cluster.check_alive()?;
            let o = cluster.command("sinfo").args(["-h", "-N", "-o", "%T"]).output();
            if let Ok(o) = &o {
                last = format!(
                    "{}{}",
                    String::from_utf8_lossy(&o.stdout).trim(),
                    String::from_utf8_lossy(&o.stderr).trim()
                );
                if o.status.success() && last == "idle" {
                    break;
                }
            }
            if Instant::now() > deadline {
                return Err(cluster.failure(&format!(
                    "the node did not become idle within 60 s (last sinfo: {last:?})"
                )));
            }
            std::thread::sleep(Duration::from_millis(250));
        }
        cluster.startup = t0.elapsed();
        Ok(cluster)
    }

    fn dir(&self) -> &Path {
        self.dir.as_ref().map(|d| d.path()).unwrap_or_else(|| Path::new("/nonexistent"))
    }

    fn spawn(&mut self, name: &'static str, args: &[String]) -> Result<(), String> {
        let log = self.dir().join(format!("log/{name}.stdout"));
        let out = File::create(&log).map_err(|e| format!("cannot create {}: {e}", log.display()))?;
        let err = out.try_clone().map_err(|e| format!("cannot dup {}: {e}", log.display()))?;
        let program = which(name).unwrap_or_else(|| PathBuf::from(name));
        let child = Command::new(program)
            .args(args)
            .env("SLURM_CONF", &self.conf)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .spawn()
            .map_err(|e| format!("cannot start {name}: {e}"))?;
        self.daemons.push((name, child));
        Ok(())
    }

    /// A shell that, should this process die without dropping the cluster, cancels the jobs,
    /// kills the daemons by their pids and removes the folder within a few seconds.
    fn start_watchdog(&mut self) -> Result<(), String> {
        let pids: Vec<String> = self.daemons.iter().map(|(_, c)| c.id().to_string()).collect();
        let pids = pids.join(" ");
        let script = format!(
            "while kill -0 {me} 2>/dev/null; do sleep 1; done; \
             SLURM_CONF='{conf}' timeout 5 scancel --partition=debug >/dev/null 2>&1; sleep 1; \
             kill -TERM {pids} 2>/dev/null; sleep 3; kill -KILL {pids} 2>/dev/null; rm -rf '{dir}'",
            me = std::process::id(),
            conf = self.conf.display(),
            dir = self.dir().display(),
        );
        let child = Command::new("sh")
            .args(["-c", &script])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot start the watchdog shell: {e}"))?;
        self.watchdog = Some(child);
        Ok(())
    }

    fn check_alive(&mut self) -> Result<(), String> {
        let mut dead = Vec::new();
        for (name, child) in &mut self.daemons {
            if let Ok(Some(status)) = child.try_wait() {
                dead.push(format!("{name} exited early ({status})"));
            }
        }
        if dead.is_empty() {
            Ok(())
        } else {
            Err(self.failure(&dead.join("; ")))
        }
    }

    /// An error message with the log tails of the daemons.
    fn failure(&self, what: &str) -> String {
        let mut s = format!("Slurm test cluster ({}) failed: {what}\n", self.version);
        for f in [
            "log/munged.stdout",
            "log/slurmctld.log",
            "log/slurmctld.stdout",
            "log/slurmd.log",
            "log/slurmd.stdout",
            "slurm.conf",
        ] {
            s.push_str(&tail(&self.dir().join(f), 15));
        }
        s
    }

    /// Environment that makes `sbatch`/`squeue`/`scancel`/`scontrol` (and `rockfrag slurm`)
    /// talk to this cluster. The munge socket is named in `slurm.conf` (`AuthInfo`).
    pub fn env(&self) -> Vec<(String, String)> {
        vec![("SLURM_CONF".to_string(), self.conf.display().to_string())]
    }

    /// Path of the generated `slurm.conf`.
    pub fn conf(&self) -> &Path {
        &self.conf
    }

    /// A command with this cluster's environment.
    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.envs(self.env());
        c
    }

    /// Run a Slurm client command; stdout on success, an error with stderr otherwise.
    pub fn run(&self, program: &str, args: &[&str]) -> Result<String, String> {
        let o = self
            .command(program)
            .args(args)
            .output()
            .map_err(|e| format!("cannot run {program}: {e}"))?;
        if o.status.success() {
            Ok(String::from_utf8_lossy(&o.stdout).into_owned())
        } else {
            Err(format!(
                "`{program} {}` failed ({}): {}{}",
                args.join(" "),
                o.status,
                String::from_utf8_lossy(&o.stdout),
                String::from_utf8_lossy(&o.stderr)
            ))
        }
    }

    /// Submit a batch script (`sbatch --parsable`) plus extra options; the job id.
    pub fn sbatch(&self, script: &Path, extra: &[&str]) -> Result<String, String> {
        let path = script.display().to_string();
        let mut args: Vec<&str> = vec!["--parsable"];
        args.extend_from_slice(extra);
        args.push(&path);
        let out = self.run("sbatch", &args)?;
        // --parsable prints `jobid[;cluster]`
        let id = out.trim().split(';').next().unwrap_or("").to_string();
        if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
            return Err(format!("sbatch {path}: unexpected output {out:?}"));
        }
        Ok(id)
    }

    /// `scancel` a job, an array task (`A_i`) or a whole array.
    pub fn scancel(&self, id: &str) -> Result<(), String> {
        self.run("scancel", &[id]).map(|_| ())
    }

    /// Current records of a job (all tasks for an array job id).
    pub fn show_job(&self, id: &str) -> Result<Vec<JobRecord>, String> {
        Ok(parse_show_job(&self.run("scontrol", &["show", "job", "-o", id])?))
    }

    /// Poll until every record of the job is terminal; records sorted by [`JobRecord::key`]
    /// (numerically by task index). Times out with the last records and the log tails.
    pub fn wait_for(&self, id: &str, timeout: Duration) -> Result<Vec<JobRecord>, String> {
        let deadline = Instant::now() + timeout;
        loop {
            let recs = self.show_job(id)?;
            if !recs.is_empty() && recs.iter().all(JobRecord::is_terminal) {
                let mut recs = recs;
                recs.sort_by_key(|r| {
                    let task = r.array_task.as_deref().and_then(|t| t.parse::<u64>().ok());
                    (task, r.job_id.parse::<u64>().unwrap_or(0))
                });
                return Ok(recs);
            }
            if Instant::now() > deadline {
                return Err(self.failure(&format!(
                    "job {id} not finished within {timeout:?}: {recs:?}"
                )));
            }
            std::thread::sleep(Duration::from_millis(250));
        }
    }

    /// Poll until at least `n` records of the job are `RUNNING`. Note that cancelling an
    /// array task that is still pending leaves no record at all (it is just removed from the
    /// array), so tests that expect a `CANCELLED` task cancel it once it runs.
    pub fn wait_running(&self, id: &str, n: usize, timeout: Duration) -> Result<Vec<JobRecord>, String> {
        let deadline = Instant::now() + timeout;
        loop {
            let recs = self.show_job(id)?;
            if recs.iter().filter(|r| r.state == "RUNNING").count() >= n {
                return Ok(recs);
            }
            if Instant::now() > deadline {
                return Err(self.failure(&format!(
                    "job {id}: fewer than {n} records running after {timeout:?}: {recs:?}"
                )));
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Cancel all jobs, stop the daemons by pid (slurmd, slurmctld, munged; SIGTERM, then
    /// SIGKILL after 10 s) and wait for them.
    fn stop(&mut self) {
        if self.daemons.len() == 3 {
            if let Ok(ids) = self.run("squeue", &["-h", "-o", "%A"]) {
                let ids: Vec<&str> = ids.split_whitespace().collect();
                if !ids.is_empty() {
                    let _ = self.run("scancel", &ids);
                    let deadline = Instant::now() + Duration::from_secs(10);
                    while Instant::now() < deadline {
                        match self.run("squeue", &["-h", "-t", "RUNNING,COMPLETING", "-o", "%A"]) {
                            Ok(s) if s.trim().is_empty() => break,
                            Err(_) => break,
                            _ => std::thread::sleep(Duration::from_millis(200)),
                        }
                    }
                }
            }
        }
        while let Some((_, mut child)) = self.daemons.pop() {
            if let Ok(None) = child.try_wait() {
                let _ = Command::new("kill").args(["-TERM", &child.id().to_string()]).status();
                let deadline = Instant::now() + Duration::from_secs(10);
                while let Ok(None) = child.try_wait() {
                    if Instant::now() > deadline {
                        let _ = child.kill();
                        break;
                    }
                    std::thread::sleep(Duration::from_millis(50));
                }
            }
            let _ = child.wait();
        }
        if let Some(mut w) = self.watchdog.take() {
            let _ = w.kill();
            let _ = w.wait();
        }
    }
}

impl Drop for SlurmCluster {
    fn drop(&mut self) {
        self.stop();
        if std::env::var_os("ROCKFRAG_KEEP_SLURM_DIR").is_some() {
            if let Some(d) = self.dir.take() {
                eprintln!("keeping Slurm test cluster folder {}", d.keep().display());
            }
        }
        // the TempDir (if still held) is removed here; the lock file is unlocked on close
    }
}
