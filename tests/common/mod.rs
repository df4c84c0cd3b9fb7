//! Helpers shared by the end-to-end tests: run the binary, make record folders, read tables.
#![allow(dead_code)]
use flate2::read::GzDecoder;
use rockfrag_outputs::{read_table, ColumnData, Table};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A real single-node Slurm cluster for the tests of `rockfrag slurm` (issue 12).
pub mod slurm;

/// The shipped records folder.
pub fn shipped() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data/records")
}

/// Run the rockfrag binary with `args`.
pub fn rockfrag(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rockfrag"))
        .args(args)
        .output()
        .expect("rockfrag binary runs")
}

/// stdout + stderr as text.
pub fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Decompressed text of a shipped record.
pub fn shipped_text(file: &str) -> String {
    let bytes = std::fs::read(shipped().join(format!("{file}.gz"))).expect("shipped record");
    let mut s = String::new();
    GzDecoder::new(&bytes[..]).read_to_string(&mut s).expect("gzip");
    s
}

/// Copy shipped records (names without .gz) into `dir` as plain files.
pub fn copy_plain(dir: &Path, files: &[&str]) {
    std::fs::create_dir_all(dir).unwrap();
    for f in files {
        std::fs::write(dir.join(f), shipped_text(f)).unwrap();
    }
}

/// Read a table written by a run.
pub fn table(dir: &Path, name: &str) -> Table {
    read_table(&dir.join(format!("{name}.parquet"))).expect("table readable")
}

/// A float column.
pub fn floats(t: &Table, name: &str) -> Vec<f64> {
    match &t.column(name).unwrap_or_else(|| panic!("column {name}")).data {
        ColumnData::F64(v) => v.clone(),
        ColumnData::OptF64(v) => v.iter().map(|x| x.unwrap_or(f64::NAN)).collect(),
        ColumnData::U64(v) => v.iter().map(|&x| x as f64).collect(),
        other => panic!("{name} is not a numeric column: {other:?}"),
    }
}

/// A string column.
pub fn strings(t: &Table, name: &str) -> Vec<String> {
    match &t.column(name).unwrap_or_else(|| panic!("column {name}")).data {
        ColumnData::Str(v) => v.clone(),
        ColumnData::OptStr(v) => v.iter().map(|x| x.clone().unwrap_or_default()).collect(),
        other => panic!("{name} is not a string column: {other:?}"),
    }
}

/// All files (relative path → bytes) of the published outputs of `dir` (not the cache).
pub fn published(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap()))
        .map(|(name, bytes)| if name == "manifest.json" { (name, without_timings(&bytes)) } else { (name, bytes) })
        .collect();
    files.sort();
    files
}

/// A manifest without its stage timings (`stages[].seconds`, the one field that differs between
/// two runs of the same study), re-serialised.
pub fn without_timings(manifest: &[u8]) -> Vec<u8> {
    let mut m: serde_json::Value = serde_json::from_slice(manifest).expect("manifest.json parses");
    for stage in m["stages"].as_array_mut().expect("manifest.json has stages") {
        stage.as_object_mut().expect("a stage entry is an object").remove("seconds");
    }
    serde_json::to_vec_pretty(&m).unwrap()
}

/// A study TOML over `records` (absolute path) with the given extra TOML.
pub fn study(dir: &Path, records: &Path, extra: &str) -> PathBuf {
    let path = dir.join("study.toml");
    let text = format!(
        "[study]\nname = \"test\"\nrecords = [{:?}]\n\n[selection]\ncomponents = \"all\"\ninclude_uncatalogued = true\n\n{extra}",
        records.display().to_string()
    );
    std::fs::write(&path, text).unwrap();
    path
}

/// A boolean column.
pub fn bools(t: &Table, name: &str) -> Vec<bool> {
    match &t.column(name).unwrap_or_else(|| panic!("column {name}")).data {
        ColumnData::Bool(v) => v.clone(),
        other => panic!("{name} is not boolean: {other:?}"),
    }
}

/// (S, T_B, T_C, T_D) of the EN 1998-1 Type 1 spectrum (Table 3.2), written out for the tests.
pub fn ec8_type1_shape(ground: &str) -> (f64, f64, f64, f64) {
    match ground {
        "A" => (1.0, 0.15, 0.4, 2.0),
        "B" => (1.2, 0.15, 0.5, 2.0),
        "C" => (1.15, 0.20, 0.6, 2.0),
        "D" => (1.35, 0.20, 0.8, 2.0),
        "E" => (1.4, 0.15, 0.5, 2.0),
        other => panic!("ground type {other}"),
    }
}

/// EN 1998-1 eq 3.2–3.5 and 3.7 with damping correction η: S_De in a_g's length unit — an
/// independent reference for the design crate's spectra.
pub fn ec8_type1_displacement(t: f64, ag: f64, ground: &str, eta: f64) -> f64 {
    let (s, tb, tc, td) = ec8_type1_shape(ground);
    let se = if t <= tb {
        ag * s * (1.0 + t / tb * (2.5 * eta - 1.0))
    } else if t <= tc {
        ag * s * eta * 2.5
    } else if t <= td {
        ag * s * eta * 2.5 * tc / t
    } else {
        ag * s * eta * 2.5 * tc * td / (t * t)
    };
    se * (t / (2.0 * std::f64::consts::PI)).powi(2)
}

/// RFC 4180 fields of one CSV line (quoted fields may hold commas and doubled quotes; no line
/// breaks inside a field).
pub fn csv_fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted, mut chars) = (Vec::new(), String::new(), false, line.chars().peekable());
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// Every row of a CSV file, split by [`csv_fields`].
pub fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path).unwrap().lines().map(csv_fields).collect()
}
