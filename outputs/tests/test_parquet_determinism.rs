//! The same table always gives the same bytes (the reproducibility checks compare files), and any
//! change to data, units, descriptions or the name changes the bytes.
//!
//! Tolerance: none — byte-for-byte equality / inequality. Reference values: the bytes of the
//! first write of the same table in this test.
use rockfrag_outputs::{table_to_parquet_bytes, write_table, Column, ColumnData, Table};
use std::path::Path;

/// Built from scratch on every call, so no state (e.g. hash-map seeds) is shared between copies.
fn table() -> Table {
    Table::new("intensity_measures")
        .with(Column::new("record_id", "", "record id", ColumnData::Str(vec!["A".into(), "B".into(), "C".into()])))
        .with(Column::new("pga_g", "g", "peak ground acceleration", ColumnData::F64(vec![0.87, 0.39, f64::NAN])))
        .with(Column::new("rsn", "", "RSN", ColumnData::OptI64(vec![Some(1063), None, Some(1402)])))
        .with(Column::new("npts", "1", "samples", ColumnData::U64(vec![1991, 12000, 7500])))
        .with(Column::new("event", "", "event", ColumnData::OptStr(vec![Some("Kōbe".into()), None, Some(String::new())])))
        .with(Column::new("flag", "", "flag", ColumnData::OptBool(vec![Some(true), None, Some(false)])))
}

fn bytes(t: &Table) -> Vec<u8> {
    table_to_parquet_bytes(t, Path::new("mem.parquet")).unwrap()
}

#[test]
fn same_table_written_twice_gives_identical_files() {
    // Tolerance: byte-identical. Reference: the first file.
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.parquet"), dir.path().join("sub/b.parquet"));
    write_table(&table(), &a).unwrap();
    write_table(&table(), &b).unwrap();
    let (a, b) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert!(!a.is_empty());
    assert_eq!(a, b);
    // the file is exactly the in-memory encoding (the path only names errors)
    assert_eq!(a, bytes(&table()));
}

#[test]
fn same_table_encoded_on_other_threads_gives_identical_bytes() {
    // Tolerance: byte-identical. Reference: the bytes encoded on the main thread; each thread
    // builds its own table (own hash-map seeds).
    let reference = bytes(&table());
    let handles: Vec<_> = (0..4).map(|_| std::thread::spawn(|| bytes(&table()))).collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
}

#[test]
fn any_change_gives_different_bytes() {
    // Tolerance: bytes must differ. Reference: the bytes of the unchanged table.
    let reference = bytes(&table());
    let mut changed_value = table();
    changed_value.columns[1].data = ColumnData::F64(vec![0.87, 0.39000000000000007, f64::NAN]);
    let mut changed_null = table();
    changed_null.columns[2].data = ColumnData::OptI64(vec![Some(1063), Some(0), Some(1402)]);
    let mut changed_unit = table();
    changed_unit.columns[1].unit = "m/s2".to_owned();
    let mut changed_description = table();
    changed_description.columns[1].description = "PGA".to_owned();
    let mut changed_name = table();
    changed_name.name = "spectra".to_owned();
    let mut changed_order = table();
    changed_order.columns.swap(0, 1);
    for (what, t) in [
        ("one float by one ulp", changed_value),
        ("a null replaced by 0", changed_null),
        ("a unit", changed_unit),
        ("a description", changed_description),
        ("the table name", changed_name),
        ("the column order", changed_order),
    ] {
        assert_ne!(bytes(&t), reference, "changing {what} must change the bytes");
    }
}
