//! Bad input: every malformed-file case exits non-zero, names the file and line, writes nothing;
//! `--keep-going` processes the good files and tabulates the bad ones.
//!
//! Reference: the malformed files are constructed here from a real record, so the offending
//! line number is known exactly (header = lines 1–4, values from line 5).
mod common;
use common::*;
use std::path::Path;

const GOOD: &str = "RSN1063_NORTHR_RRS228.AT2";

/// (file name, contents, expected text in the error, expected line)
fn cases() -> Vec<(&'static str, String, &'static str, Option<usize>)> {
    let good = shipped_text("RSN1003_NORTHR_STN020.AT2");
    let lines: Vec<&str> = good.lines().collect();
    let with_line = |i: usize, new: &str| {
        let mut l = lines.clone();
        l[i] = new;
        l.join("\n")
    };
    let npts_line = lines[3];
    vec![
        ("EMPTY.AT2", String::new(), "empty", None),
        ("NPTS_MISMATCH.AT2", format!("{}\n   .1000000E-02", good.trim_end()), "NPTS", Some(lines.len() + 1)),
        ("TRUNCATED.AT2", lines[..lines.len() - 40].join("\n"), "", Some(lines.len() - 40)),
        ("NO_DT.AT2", with_line(3, "NPTS=   3159, SEC"), "DT", Some(4)),
        ("ZERO_DT.AT2", with_line(3, &npts_line.replace(".0100", ".0000")), "DT", Some(4)),
        ("NEG_DT.AT2", with_line(3, &npts_line.replace(".0100", "-.0100")), "DT", Some(4)),
        ("NON_NUMERIC.AT2", with_line(9, "   .6212155E-03   abc   .6189260E-03   .6170667E-03   .6145422E-03"), "abc", Some(10)),
        ("NAN.AT2", with_line(9, "   .6212155E-03   NaN   .6189260E-03   .6170667E-03   .6145422E-03"), "NaN", Some(10)),
        ("INF.AT2", with_line(9, "   .6212155E-03   inf   .6189260E-03   .6170667E-03   .6145422E-03"), "inf", Some(10)),
        ("SHORT_HEADER.AT2", lines[..2].join("\n"), "", None),
    ]
}

fn no_tables(out: &Path) -> bool {
    !out.exists() || std::fs::read_dir(out).unwrap().all(|e| !e.unwrap().file_name().to_string_lossy().ends_with(".parquet"))
}

#[test]
fn each_malformed_file_rejects_the_folder_naming_file_and_line() {
    for (name, contents, needle, line) in cases() {
        let tmp = tempfile::tempdir().unwrap();
        let records = tmp.path().join("records");
        copy_plain(&records, &[GOOD]);
        std::fs::write(records.join(name), &contents).unwrap();
        let out = tmp.path().join("out");
        let o = rockfrag(&["ims", records.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
        let (_, stderr) = text(&o);
        assert!(!o.status.success(), "{name}: must fail");
        assert!(stderr.contains(name), "{name}: error must name the file: {stderr}");
        assert!(stderr.contains(needle), "{name}: error must say `{needle}`: {stderr}");
        if let Some(line) = line {
            assert!(stderr.contains(&format!("line {line}")), "{name}: error must name line {line}: {stderr}");
        }
        assert!(no_tables(&out), "{name}: nothing may be written");
        assert!(!out.join(".rockfrag").exists(), "{name}: not even the cache");
    }
}

#[test]
fn keep_going_processes_good_files_and_tabulates_bad_ones() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("records");
    copy_plain(&records, &[GOOD, "NST-N.AT2"]);
    let all = cases();
    for (name, contents, _, _) in &all {
        std::fs::write(records.join(name), contents).unwrap();
    }
    let out = tmp.path().join("out");
    let o = rockfrag(&["ims", records.to_str().unwrap(), "--out", out.to_str().unwrap(), "--keep-going", "-q"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    for (name, _, _, _) in &all {
        assert!(stderr.contains(&format!("rejected: ")) && stderr.contains(name), "{name} not listed: {stderr}");
    }
    let rejected = table(&out, "rejected_records");
    assert_eq!(rejected.num_rows(), all.len());
    let mut files = strings(&rejected, "file");
    files.sort();
    let mut expected: Vec<String> = all.iter().map(|c| c.0.to_owned()).collect();
    expected.sort();
    assert_eq!(files, expected);
    assert_eq!(table(&out, "intensity_measures").num_rows(), 2);
}

#[test]
fn bad_study_file_names_file_and_line() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("bad.toml");
    std::fs::write(&path, "[study]\nname = \"x\"\nrecords = [\"@shipped\"]\n\n[ims.spectrum]\ndamping = [0.05\n").unwrap();
    let o = rockfrag(&["run", "--study", path.to_str().unwrap(), "--out", tmp.path().join("out").to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("bad.toml") && stderr.contains("line 6"), "{stderr}");

    std::fs::write(&path, "[study]\nname = \"x\"\nrecords = [\"@shipped\"]\n\n[[ims.t_uni]]\nname = \"w\"\nrule = \"post_tensioned_wall\"\nalpha_deg = 10.0\np0_over_w = 5.0\nm_ratio = 0.0\n").unwrap();
    let o = rockfrag(&["run", "--study", path.to_str().unwrap(), "--out", tmp.path().join("out").to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("bad.toml") && stderr.contains("ims.t_uni[0]") && stderr.contains("m_ratio"), "{stderr}");
    assert!(!tmp.path().join("out").exists());

    let o = rockfrag(&["ims", tmp.path().join("does-not-exist").to_str().unwrap(), "--out", tmp.path().join("out").to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("does-not-exist"), "{stderr}");
}
