//! `rockfrag slurm`: the sbatch scripts that spread a study over a Slurm cluster.
//!
//! One array job per wave (see [`crate::shard`]), each task one shard
//! (`rockfrag run --shard $SLURM_ARRAY_TASK_ID/N --wave W`), chained with
//! `--dependency=afterok`, then a one-task merge (`rockfrag run`, which finds every unit in the
//! cache and writes the tables, plots and summary once). Slurm is the scheduler: rockfrag
//! writes scripts, and with `--submit` hands them to `sbatch`; it has no worker protocol or
//! server of its own. Each task's log is `<out>/slurm/logs/wave<W>_<array job>_<task>.out`.
//! The dependent jobs carry `--kill-on-invalid-dep=yes`, so that a failed or cancelled task
//! cancels what depends on it instead of leaving it pending forever; resubmitting the same
//! scripts then computes exactly the units that are missing.
use anyhow::{bail, Context};
use std::path::{Path, PathBuf};
use std::process::Command;

/// What `rockfrag slurm` is asked for.
#[derive(Debug, Clone)]
pub struct SlurmOptions {
    /// Study file (`None`: the built-in default study).
    pub study: Option<PathBuf>,
    /// Output folder (shared by every node).
    pub out: PathBuf,
    /// Array tasks per wave (shards).
    pub tasks: usize,
    /// `--wall-records N` of the study.
    pub wall_records: Option<usize>,
    /// `#SBATCH --partition`.
    pub partition: Option<String>,
    /// `#SBATCH --time`.
    pub time: Option<String>,
    /// `#SBATCH --cpus-per-task` (also rockfrag's `--jobs` in each task).
    pub cpus_per_task: Option<usize>,
    /// `#SBATCH --account`.
    pub account: Option<String>,
    /// Further `#SBATCH` options, passed through as written (e.g. `--mem=4G`, `--qos=normal`).
    pub sbatch: Vec<String>,
    /// The rockfrag executable the tasks run (default: this one).
    pub executable: PathBuf,
}

/// One script: its file name and text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Script {
    /// File name under `<out>/slurm/`.
    pub name: String,
    /// Text.
    pub text: String,
}

/// Quote `s` for a POSIX shell.
fn quote(s: &str) -> String {
    if !s.is_empty() && s.bytes().all(|b| b.is_ascii_alphanumeric() || b"/._-=:,+@%".contains(&b)) {
        s.to_owned()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

impl SlurmOptions {
    fn absolute(p: &Path) -> anyhow::Result<PathBuf> {
        Ok(if p.is_absolute() { p.to_path_buf() } else { std::env::current_dir().context("reading the current directory")?.join(p) })
    }

    /// The scripts: one array job per wave, then the merge.
    pub fn scripts(&self) -> anyhow::Result<Vec<Script>> {
        if self.tasks == 0 {
            bail!("--tasks must be at least 1");
        }
        if self.cpus_per_task == Some(0) {
            bail!("--cpus-per-task must be at least 1");
        }
        for o in &self.sbatch {
            if !o.starts_with('-') || o.contains('\n') {
                bail!("--sbatch `{o}`: expected one sbatch option such as --mem=4G");
            }
        }
        let out = Self::absolute(&self.out)?;
        let logs = out.join("slurm").join("logs");
        let exe = quote(&self.executable.display().to_string());
        let mut common = vec!["run".to_owned()];
        if let Some(study) = &self.study {
            common.push("--study".to_owned());
            common.push(quote(&Self::absolute(study)?.display().to_string()));
        }
        common.push("--out".to_owned());
        common.push(quote(&out.display().to_string()));
        if let Some(n) = self.wall_records {
            common.push(format!("--wall-records {n}"));
        }
        let common = common.join(" ");
        let header = |name: &str, array: Option<usize>, log: &str| {
            let mut h = vec!["#!/bin/bash".to_owned(), format!("#SBATCH --job-name=rockfrag-{name}")];
            if let Some(n) = array {
                h.push(format!("#SBATCH --array=0-{}", n - 1));
            }
            h.push(format!("#SBATCH --output={}", quote(&logs.join(log).display().to_string())));
            if let Some(p) = &self.partition {
                h.push(format!("#SBATCH --partition={}", quote(p)));
            }
            if let Some(t) = &self.time {
                h.push(format!("#SBATCH --time={}", quote(t)));
            }
            h.push(format!("#SBATCH --cpus-per-task={}", self.cpus_per_task.unwrap_or(1)));
            if let Some(a) = &self.account {
                h.push(format!("#SBATCH --account={}", quote(a)));
            }
            h.extend(self.sbatch.iter().map(|o| format!("#SBATCH {o}")));
            h.push("set -euo pipefail".to_owned());
            h.join("\n")
        };
        let jobs = "--jobs \"${SLURM_CPUS_PER_TASK:-1}\"";
        let mut scripts = Vec::new();
        for (wave, what) in crate::shard::WAVES {
            scripts.push(Script {
                name: format!("wave{wave}.sbatch"),
                text: format!(
                    "{}\n# wave {wave}: {what}; task K computes shard K of {n}\nexec {exe} {jobs} {common} --shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" --wave {wave}\n",
                    header(&format!("wave{wave}"), Some(self.tasks), &format!("wave{wave}_%A_%a.out")),
                    n = self.tasks
                ),
            });
        }
        scripts.push(Script {
            name: "merge.sbatch".to_owned(),
            text: format!(
                "{}\n# the merge: every unit is in the cache; the tables, plots and summary are written once\nexec {exe} {jobs} {common}\n",
                header("merge", None, "merge_%j.out")
            ),
        });
        Ok(scripts)
    }

    /// Write the scripts under `<out>/slurm/` (and the logs folder); their paths.
    pub fn write(&self, scripts: &[Script]) -> anyhow::Result<Vec<PathBuf>> {
        let dir = Self::absolute(&self.out)?.join("slurm");
        std::fs::create_dir_all(dir.join("logs")).with_context(|| format!("creating {}", dir.join("logs").display()))?;
        let mut paths = Vec::new();
        for s in scripts {
            let path = dir.join(&s.name);
            rockfrag_outputs::write_atomic(&path, s.text.as_bytes())?;
            paths.push(path);
        }
        Ok(paths)
    }
}

/// Submit the written scripts in order, each after the previous one succeeded; the job ids.
pub fn submit(paths: &[PathBuf]) -> anyhow::Result<Vec<String>> {
    let mut ids: Vec<String> = Vec::new();
    for path in paths {
        let mut cmd = Command::new("sbatch");
        cmd.arg("--parsable");
        if let Some(previous) = ids.last() {
            cmd.arg(format!("--dependency=afterok:{previous}")).arg("--kill-on-invalid-dep=yes");
        }
        cmd.arg(path);
        let output = cmd.output().with_context(|| format!("running sbatch {} (is Slurm installed and on PATH?)", path.display()))?;
        if !output.status.success() {
            bail!("sbatch {} failed ({}): {}", path.display(), output.status, String::from_utf8_lossy(&output.stderr).trim());
        }
        let text = String::from_utf8_lossy(&output.stdout);
        // `--parsable` prints `jobid` or `jobid;cluster`
        let id = text.trim().split(';').next().unwrap_or_default().to_owned();
        if id.is_empty() || !id.bytes().all(|b| b.is_ascii_digit()) {
            bail!("sbatch {} printed no job id: `{}`", path.display(), text.trim());
        }
        ids.push(id);
    }
    Ok(ids)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options() -> SlurmOptions {
        SlurmOptions {
            study: None,
            out: PathBuf::from("/shared/run"),
            tasks: 4,
            wall_records: Some(3),
            partition: Some("normal".into()),
            time: Some("02:00:00".into()),
            cpus_per_task: Some(2),
            account: None,
            sbatch: vec!["--mem=4G".into()],
            executable: PathBuf::from("/opt/rockfrag"),
        }
    }

    #[test]
    fn one_array_per_wave_then_the_merge() {
        let s = options().scripts().unwrap();
        assert_eq!(s.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(), ["wave0.sbatch", "wave1.sbatch", "merge.sbatch"]);
        assert!(s[0].text.contains("#SBATCH --array=0-3\n"));
        assert!(s[0].text.contains("--shard \"${SLURM_ARRAY_TASK_ID}/4\" --wave 0\n"));
        assert!(s[1].text.contains("--wave 1\n"));
        assert!(!s[2].text.contains("--array") && !s[2].text.contains("--shard"));
        for t in &s {
            assert!(t.text.contains("#SBATCH --partition=normal\n#SBATCH --time=02:00:00\n#SBATCH --cpus-per-task=2\n#SBATCH --mem=4G\n"));
            assert!(t.text.contains("--out /shared/run --wall-records 3"));
        }
    }

    #[test]
    fn bad_options_are_rejected() {
        let mut o = options();
        o.tasks = 0;
        assert!(o.scripts().is_err());
        let mut o = options();
        o.sbatch = vec!["mem=4G".into()];
        assert!(o.scripts().is_err());
    }

    #[test]
    fn shell_quoting() {
        assert_eq!(quote("/a/b-c_1.toml"), "/a/b-c_1.toml");
        assert_eq!(quote("my study.toml"), "'my study.toml'");
        assert_eq!(quote("it's"), r"'it'\''s'");
    }
}
