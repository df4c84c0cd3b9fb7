//! Helpers shared by the end-to-end tests: run the binary, make record folders, read tables.
#![allow(dead_code)]
use flate2::read::GzDecoder;
use rockfrag_outputs::{read_table, ColumnData, Table};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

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
        .collect();
    files.sort();
    files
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
