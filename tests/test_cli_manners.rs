//! Command-line manners: output into a closed pipe ends quietly; `--version` lists the code
//! version of every stage; `--help` names the input-file reference, which `rockfrag schemas` prints.
//!
//! Reference values: a pipe whose read end is closed before the command writes (so every write
//! fails with EPIPE); the stage `NAME`/`VERSION` constants read from the sources
//! `pipeline/src/stages/*.rs` (independent of the `GRAPH` the binary
//! prints from); `pipeline/SCHEMAS.md` as committed. Exact comparisons, no tolerance.
mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Stdio};

/// Run rockfrag with stdout a pipe whose read end is closed at once.
fn with_closed_stdout(args: &[&str]) -> (std::process::ExitStatus, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rockfrag")).args(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    (out.status, String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn a_closed_stdout_pipe_ends_every_command_quietly() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/block_sine_pulse.toml");
    let tmp = tempfile::tempdir().unwrap();
    let commands: Vec<Vec<String>> = vec![
        vec!["simulate".into(), case.display().to_string()],
        vec!["catalogue".into()],
        vec!["schemas".into()],
        vec!["--version".into()],
        vec!["--help".into()],
        vec!["ims".into(), shipped().join("RSN1063_NORTHR_RRS228.AT2.gz").display().to_string(), "--out".into(), tmp.path().join("o").display().to_string(), "-q".into(), "--periods".into(), "1.0".into()],
    ];
    for args in commands {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (status, stderr) = with_closed_stdout(&args);
        assert!(!stderr.contains("panicked") && !stderr.contains("Broken pipe") && !stderr.contains("backtrace"), "{args:?}: {stderr}");
        assert!(status.success(), "{args:?}: {status:?} {stderr}");
    }
}

/// (name, version) of every stage, from the sources: a `NAME … = "x"` literal followed by the
/// next `VERSION: u32 = N` in the same file (one stage per file).
fn stage_versions_from_sources() -> Vec<(String, u32)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut found = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(root.join("stages")).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    for f in files {
        let src = std::fs::read_to_string(&f).unwrap();
        let Some(at) = src.find("const NAME: &").filter(|&i| src[i..].split('\n').next().unwrap().contains('"')) else { continue };
        let line = src[at..].split('\n').next().unwrap();
        let name = line.split('"').nth(1).unwrap().to_owned();
        let v_at = src[at..].find("VERSION: u32 = ").unwrap() + at + "VERSION: u32 = ".len();
        let digits: String = src[v_at..].chars().take_while(|c| c.is_ascii_digit()).collect();
        found.push((name, digits.parse().unwrap()));
    }
    found
}

#[test]
fn version_lists_every_stage_code_version() {
    let o = rockfrag(&["--version"]);
    assert!(o.status.success());
    let (stdout, _) = text(&o);
    assert!(stdout.starts_with(&format!("rockfrag {}\n", env!("CARGO_PKG_VERSION"))), "{stdout}");
    let listed: Vec<(String, u32)> = stdout
        .lines()
        .filter(|l| l.starts_with("  "))
        .map(|l| {
            let mut parts = l.split_whitespace();
            (parts.next().unwrap().to_owned(), parts.next().unwrap().parse().unwrap())
        })
        .collect();
    let mut expected = stage_versions_from_sources();
    assert!(expected.len() >= 10, "{expected:?}");
    expected.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    assert_eq!(sorted, expected, "--version must list exactly the stages and their VERSION constants");
    // the order is the stage graph's
    assert_eq!(listed.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), rockfrag::stages::GRAPH.iter().map(|n| n.name()).collect::<Vec<_>>());
    let sha = rockfrag::plan::catalogue_sha256();
    assert!(stdout.contains(&format!("pulse-like catalogue sha256: {sha}")), "{stdout}");
}

#[test]
fn help_names_the_schema_reference_and_schemas_prints_it() {
    let (stdout, _) = text(&rockfrag(&["--help"]));
    assert!(stdout.contains("pipeline/SCHEMAS.md") && stdout.contains("rockfrag schemas"), "{stdout}");
    let o = rockfrag(&["schemas"]);
    assert!(o.status.success());
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("SCHEMAS.md")).unwrap();
    assert_eq!(text(&o).0, doc);
}

/// Documented keys per section of pipeline/SCHEMAS.md: each `###`/`####` heading names one or
/// more sections in backticks (`` `[study]` ``, `` `[[ims.t_uni]]` ``) or is `top level`; the
/// first cell of each `| `key` |` row below it is a key.
fn documented_sections() -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("SCHEMAS.md")).unwrap();
    let mut out: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    let mut current: Vec<String> = Vec::new();
    for line in doc.lines() {
        if line.starts_with("### ") || line.starts_with("#### ") {
            current = line
                .split('`')
                .skip(1)
                .step_by(2)
                .map(|s| s.trim_matches(|c| c == '[' || c == ']').to_owned())
                .collect();
            if line.contains("top level") {
                current = vec!["top level".to_owned()];
            }
            continue;
        }
        if line.starts_with("## ") {
            current.clear();
        }
        if let Some(rest) = line.strip_prefix("| `") {
            let key = rest.split('`').next().unwrap().to_owned();
            for s in &current {
                out.entry(s.clone()).or_default().insert(key.clone());
            }
        }
    }
    out
}

/// The keys the study parser accepts in a section: the list serde gives when the section holds
/// an unknown key (`unknown field `x`, expected one of `a`, `b``).
fn accepted_keys(toml: &str) -> Vec<String> {
    let err = rockfrag::study::Study::parse("probe.toml", toml, Path::new(".")).unwrap_err().to_string();
    let Some((_, expected)) = err.split_once("expected") else { panic!("no key list in: {err}") };
    let keys: Vec<String> = expected.split('`').skip(1).step_by(2).map(str::to_owned).collect();
    assert!(!keys.is_empty(), "no key list in: {err}");
    keys
}

#[test]
fn every_key_the_study_parser_accepts_is_documented() {
    // Reference: serde's own list of the accepted fields of each section (deny_unknown_fields),
    // against the key tables of pipeline/SCHEMAS.md. Exact.
    const HEAD: &str = "[study]\nname = \"x\"\nrecords = [\"@shipped\"]\n";
    let probes: Vec<(&str, String)> = vec![
        ("top level", format!("zz_not_a_key = 1\n{HEAD}")),
        ("study", "[study]\nzz_not_a_key = 1\n".to_owned()),
        ("selection", format!("{HEAD}[selection]\nzz_not_a_key = 1\n")),
        ("ims", format!("{HEAD}[ims]\nzz_not_a_key = 1\n")),
        ("ims.spectrum", format!("{HEAD}[ims.spectrum]\nzz_not_a_key = 1\n")),
        ("ims.spectrum.log_periods", format!("{HEAD}[ims.spectrum.log_periods]\nzz_not_a_key = 1\n")),
        ("ims.t_uni", format!("{HEAD}[[ims.t_uni]]\nzz_not_a_key = 1\n")),
        ("ims.sa", format!("{HEAD}[[ims.sa]]\nzz_not_a_key = 1\n")),
        ("structures", format!("{HEAD}[[structures]]\nzz_not_a_key = 1\n")),
        ("model", format!("{HEAD}[[structures]]\nname = \"a\"\n[structures.model]\nzz_not_a_key = 1\n")),
        ("structures.configurations", format!("{HEAD}[[structures]]\nname = \"a\"\n[[structures.configurations]]\nzz_not_a_key = 1\n")),
        ("structures.limit_states", format!("{HEAD}[[structures]]\nname = \"a\"\n[[structures.limit_states]]\nzz_not_a_key = 1\n")),
        ("walls", format!("{HEAD}[[walls]]\nzz_not_a_key = 1\n")),
        ("hazard", format!("{HEAD}[hazard]\nzz_not_a_key = 1\n")),
        ("summary", format!("{HEAD}[summary]\nzz_not_a_key = 1\n")),
        ("wall_profiles", format!("{HEAD}[wall_profiles]\nzz_not_a_key = 1\n")),
        ("wall_profiles.walls", format!("{HEAD}[[wall_profiles.walls]]\nzz_not_a_key = 1\n")),
        ("flexible_sweeps", format!("{HEAD}[[flexible_sweeps]]\nzz_not_a_key = 1\n")),
        ("thesis", format!("{HEAD}[[thesis]]\nzz_not_a_key = 1\n")),
        ("thesis_fit", format!("{HEAD}[[thesis_fit]]\nzz_not_a_key = 1\n")),
        ("thesis_ratios", format!("{HEAD}[[thesis_ratios]]\nzz_not_a_key = 1\n")),
        ("fragility_methods", format!("{HEAD}[fragility_methods]\nzz_not_a_key = 1\n")),
        ("cloud_to_ida", format!("{HEAD}[cloud_to_ida]\nzz_not_a_key = 1\n")),
        ("vulnerability", format!("{HEAD}[[vulnerability]]\nzz_not_a_key = 1\n")),
    ];
    let documented = documented_sections();
    let mut undocumented = Vec::new();
    for (section, toml) in &probes {
        let keys = accepted_keys(toml);
        let docs = documented.get(*section).unwrap_or_else(|| panic!("SCHEMAS.md has no table for `{section}`"));
        undocumented.extend(keys.iter().filter(|k| !docs.contains(*k)).map(|k| format!("{section}.{k}")));
    }
    assert!(undocumented.is_empty(), "keys the study parser accepts but pipeline/SCHEMAS.md does not document: {undocumented:?}");
    // and the documented study sections exist: every key documented for a probed section is accepted
    for (section, toml) in &probes {
        let keys = accepted_keys(toml);
        let shared = ["thesis", "thesis_fit", "thesis_ratios"]; // one table documents the three
        if shared.contains(section) {
            continue;
        }
        let stale: Vec<&String> = documented[*section].iter().filter(|k| !keys.contains(k)).collect();
        assert!(stale.is_empty(), "SCHEMAS.md documents keys `{section}` does not accept: {stale:?}");
    }
}
