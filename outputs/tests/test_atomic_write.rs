//! Atomic writing: a failed (or panicking) write leaves the target as it was — old content or no
//! file — and no temporary file; parent directories are created; a ragged table is refused with
//! the table and column named, before anything touches the disk.
//!
//! Tolerance: none — exact file contents and exact directory listings. Reference values: the
//! contents written by the test itself.
use rockfrag_outputs::{write_atomic, write_atomic_with, write_table, Column, ColumnData, OutputError, Table};
use std::io::Write;
use std::path::Path;

fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

fn failure(path: &Path) -> OutputError {
    OutputError::Io {
        path: path.to_path_buf(),
        action: "write",
        source: std::io::Error::other("simulated failure"),
    }
}

#[test]
fn failing_fill_keeps_old_content_and_leaves_no_temp_file() {
    // Tolerance: exact bytes and listing. Reference: the content written before the failure.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("records.parquet");
    write_atomic(&target, b"old complete content").unwrap();
    let err = write_atomic_with(&target, |file| {
        file.write_all(b"new partial").unwrap();
        Err(failure(&target))
    })
    .unwrap_err();
    assert!(err.to_string().contains("simulated failure"), "{err}");
    assert_eq!(std::fs::read(&target).unwrap(), b"old complete content");
    assert_eq!(listing(dir.path()), ["records.parquet"]);
}

#[test]
fn failing_fill_without_old_file_creates_nothing() {
    // Tolerance: exact listing. Reference: an empty directory.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("spectra.parquet");
    assert!(write_atomic_with(&target, |file| {
        file.write_all(&[0u8; 4096]).unwrap();
        Err(failure(&target))
    })
    .is_err());
    assert!(!target.exists());
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

#[test]
fn panicking_fill_leaves_no_temp_file() {
    // Tolerance: exact bytes and listing. Reference: the content written before the panic.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("manifest.json");
    write_atomic(&target, b"{}\n").unwrap();
    let result = std::panic::catch_unwind(|| {
        let _ = write_atomic_with(&target, |file| {
            file.write_all(b"{\"half\":").unwrap();
            panic!("fill panicked");
        });
    });
    assert!(result.is_err());
    assert_eq!(std::fs::read(&target).unwrap(), b"{}\n");
    assert_eq!(listing(dir.path()), ["manifest.json"]);
}

#[test]
fn success_replaces_whole_content_and_creates_parents() {
    // Tolerance: exact bytes. Reference: the second content (shorter than the first, so a
    // non-truncating overwrite would leave a tail).
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("a/b/c/out.bin");
    write_atomic(&target, b"0123456789").unwrap();
    write_atomic(&target, b"abc").unwrap();
    assert_eq!(std::fs::read(&target).unwrap(), b"abc");
    assert_eq!(listing(&dir.path().join("a/b/c")), ["out.bin"]);
}

#[test]
fn uncreatable_parent_is_an_io_error_naming_the_path() {
    // Tolerance: exact. Reference: the path given; its "parent" is a regular file.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("file"), b"x").unwrap();
    let target = dir.path().join("file/out.parquet");
    match write_atomic(&target, b"data").unwrap_err() {
        OutputError::Io { path, action, .. } => {
            assert_eq!(path, target);
            assert_eq!(action, "create directory");
        }
        other => panic!("expected Io, got {other:?}"),
    }
    assert_eq!(listing(dir.path()), ["file"]);
}

#[test]
fn ragged_table_names_table_and_column_and_writes_nothing() {
    // Tolerance: exact. Reference: the table built here — `pgv_m_s` has 1 row where the first
    // column has 2.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("intensity_measures.parquet");
    write_atomic(&target, b"previous").unwrap();
    let table = Table::new("intensity_measures")
        .with(Column::new("pga_g", "g", "", ColumnData::F64(vec![0.1, 0.2])))
        .with(Column::new("pgv_m_s", "m/s", "", ColumnData::F64(vec![0.3])));
    let err = write_table(&table, &target).unwrap_err();
    match &err {
        OutputError::RaggedColumns { table, column, expected, found } => {
            assert_eq!(table, "intensity_measures");
            assert_eq!(column, "pgv_m_s");
            assert_eq!((*expected, *found), (2, 1));
        }
        other => panic!("expected RaggedColumns, got {other:?}"),
    }
    let message = err.to_string();
    assert!(message.contains("intensity_measures") && message.contains("pgv_m_s"), "{message}");
    assert_eq!(std::fs::read(&target).unwrap(), b"previous");
    assert_eq!(listing(dir.path()), ["intensity_measures.parquet"]);
}

#[test]
fn concurrent_writers_of_one_target_never_mix() {
    // Tolerance: exact. Reference: the 8 contents written; the file must equal one of them in
    // full, and no temporary file may remain.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("t.bin");
    let contents: Vec<Vec<u8>> = (0..8u8).map(|i| vec![i; 100_000 + usize::from(i)]).collect();
    std::thread::scope(|s| {
        for c in &contents {
            let target = &target;
            s.spawn(move || write_atomic(target, c).unwrap());
        }
    });
    let got = std::fs::read(&target).unwrap();
    assert!(contents.contains(&got));
    assert_eq!(listing(dir.path()), ["t.bin"]);
}
