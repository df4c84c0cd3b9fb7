//! `write_table` → `read_table` returns exactly the table written: every `ColumnData` variant
//! (with nulls, extreme and special floats, unicode text), an empty table, the unit and
//! description field metadata and the table name.
//!
//! Tolerance: none — exact equality; floats are compared bit for bit (`f64::to_bits`), so NaN,
//! −0.0, infinities and subnormals must survive unchanged. Reference values: the tables written
//! by the test itself (a round trip is its own reference).
use rockfrag_outputs::{read_table, write_table, Column, ColumnData, Table, DESCRIPTION_KEY, UNIT_KEY};

/// Bit-exact comparison of two tables (ColumnData's `PartialEq` treats NaN ≠ NaN).
fn assert_identical(written: &Table, read: &Table) {
    assert_eq!(written.name, read.name, "table name");
    let names = |t: &Table| t.columns.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(written), names(read), "column names and order");
    for (w, r) in written.columns.iter().zip(&read.columns) {
        assert_eq!(w.unit, r.unit, "unit of `{}`", w.name);
        assert_eq!(w.description, r.description, "description of `{}`", w.name);
        match (&w.data, &r.data) {
            (ColumnData::F64(a), ColumnData::F64(b)) => {
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(a), bits(b), "values of `{}`", w.name);
            }
            (ColumnData::OptF64(a), ColumnData::OptF64(b)) => {
                let bits = |v: &[Option<f64>]| v.iter().map(|x| x.map(f64::to_bits)).collect::<Vec<_>>();
                assert_eq!(bits(a), bits(b), "values of `{}`", w.name);
            }
            (a, b) => assert_eq!(a, b, "values (and variant) of `{}`", w.name),
        }
    }
}

fn roundtrip(table: &Table) -> Table {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("{}.parquet", table.name));
    write_table(table, &path).unwrap();
    read_table(&path).unwrap()
}

fn every_variant() -> Table {
    Table::new("all_variants")
        .with(Column::new(
            "f64_col",
            "m/s",
            "non-null floats incl. specials",
            ColumnData::F64(vec![
                0.0,
                -0.0,
                1.5,
                -2.25e-300,
                f64::MAX,
                f64::MIN_POSITIVE,
                5e-324, // smallest subnormal
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
                0.1 + 0.2,
            ]),
        ))
        .with(Column::new(
            "opt_f64_col",
            "g",
            "nullable floats",
            ColumnData::OptF64(vec![Some(1.0), None, Some(f64::NAN), Some(-0.0), None, Some(9.80665), Some(f64::MIN), None, Some(1e-9), Some(3.0), None]),
        ))
        .with(Column::new(
            "opt_i64_col",
            "",
            "nullable signed integers",
            ColumnData::OptI64(vec![Some(i64::MIN), Some(i64::MAX), None, Some(0), Some(-1), Some(1), None, Some(3551), Some(1994), None, Some(42)]),
        ))
        .with(Column::new(
            "u64_col",
            "1",
            "unsigned integers",
            ColumnData::U64(vec![0, 1, u64::MAX, u64::MAX - 1, 1 << 63, 12000, 7, 8, 9, 10, 11]),
        ))
        .with(Column::new(
            "str_col",
            "",
            "text: unicode, empty, separators",
            ColumnData::Str(
                [
                    "RSN1063_NORTHR_RRS228",
                    "",
                    "Kōbe, Japan",
                    "千葉 — Chiba",
                    "🌍 rocking",
                    "quote \" comma , semicolon ;",
                    "line\nbreak\ttab",
                    "Ünïcödé ÆØÅ",
                    "\u{0}nul inside",
                    "ملف",
                    "a very long string ".repeat(50).as_str(),
                ]
                .iter()
                .map(|s| s.to_string())
                .collect(),
            ),
        ))
        .with(Column::new(
            "opt_str_col",
            "",
            "nullable text: None differs from empty",
            ColumnData::OptStr(vec![
                Some("Chi-Chi, Taiwan".into()),
                None,
                Some(String::new()),
                Some("Düzce".into()),
                None,
                Some("x".into()),
                Some("ß".into()),
                None,
                Some("Ελλάδα".into()),
                Some("   ".into()),
                None,
            ]),
        ))
        .with(Column::new(
            "bool_col",
            "",
            "booleans",
            ColumnData::Bool(vec![true, false, true, true, false, false, true, false, true, false, true]),
        ))
        .with(Column::new(
            "opt_bool_col",
            "",
            "nullable booleans",
            ColumnData::OptBool(vec![Some(true), None, Some(false), None, Some(true), Some(false), None, None, Some(true), Some(false), None]),
        ))
}

#[test]
fn every_column_variant_survives_exactly() {
    // Tolerance: bit-exact. Reference: the table written.
    let table = every_variant();
    assert_eq!(table.num_rows(), 11);
    assert_identical(&table, &roundtrip(&table));
}

#[test]
fn all_null_and_all_some_nullable_columns_keep_their_variant() {
    // Tolerance: exact. Reference: the table written — an OptF64 without nulls must not come
    // back as F64, and an all-null column must stay all null.
    let table = Table::new("nullability")
        .with(Column::new("all_some", "m", "", ColumnData::OptF64(vec![Some(1.0), Some(2.0)])))
        .with(Column::new("all_none", "m", "", ColumnData::OptF64(vec![None, None])))
        .with(Column::new("int_none", "", "", ColumnData::OptI64(vec![None, None])))
        .with(Column::new("str_none", "", "", ColumnData::OptStr(vec![None, None])))
        .with(Column::new("bool_none", "", "", ColumnData::OptBool(vec![None, None])));
    assert_identical(&table, &roundtrip(&table));
}

#[test]
fn empty_table_keeps_its_schema() {
    // Tolerance: exact. Reference: the table written — zero rows, every variant, units kept.
    let mut table = every_variant();
    table.name = "empty".to_owned();
    for c in &mut table.columns {
        c.data = match &c.data {
            ColumnData::F64(_) => ColumnData::F64(vec![]),
            ColumnData::OptF64(_) => ColumnData::OptF64(vec![]),
            ColumnData::OptI64(_) => ColumnData::OptI64(vec![]),
            ColumnData::U64(_) => ColumnData::U64(vec![]),
            ColumnData::Str(_) => ColumnData::Str(vec![]),
            ColumnData::OptStr(_) => ColumnData::OptStr(vec![]),
            ColumnData::Bool(_) => ColumnData::Bool(vec![]),
            ColumnData::OptBool(_) => ColumnData::OptBool(vec![]),
        };
    }
    let read = roundtrip(&table);
    assert_eq!(read.num_rows(), 0);
    assert_identical(&table, &read);
}

#[test]
fn table_without_columns_roundtrips() {
    // Tolerance: exact. Reference: the table written — a table with no columns (e.g. a stage
    // that produced nothing) still writes and reads back with its name.
    let table = Table::new("nothing");
    let read = roundtrip(&table);
    assert_eq!(read.num_rows(), 0);
    assert_identical(&table, &read);
}

#[test]
fn units_descriptions_and_name_survive() {
    // Tolerance: exact string equality. Reference: the metadata written; the table name comes
    // from the file's schema metadata, not the file name.
    let table = Table::new("intensity_measures")
        .with(Column::new("pga_g", "g", "peak ground acceleration", ColumnData::F64(vec![0.5])))
        .with(Column::new("pgv_m_s", "m/s", "peak ground velocity — trapezoid, ∫a dt", ColumnData::F64(vec![0.4])))
        .with(Column::new("record_id", "", "", ColumnData::Str(vec!["x".into()])));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("renamed_file.parquet");
    write_table(&table, &path).unwrap();
    let read = read_table(&path).unwrap();
    assert_eq!(read.name, "intensity_measures");
    assert_identical(&table, &read);
    // the Arrow schema of the batch carries the same keys
    let schema = read.schema();
    let field = schema.field_with_name("pgv_m_s").unwrap();
    assert_eq!(field.metadata().get(UNIT_KEY).map(String::as_str), Some("m/s"));
    assert_eq!(
        field.metadata().get(DESCRIPTION_KEY).map(String::as_str),
        Some("peak ground velocity — trapezoid, ∫a dt")
    );
}

#[test]
fn many_rows_roundtrip() {
    // Tolerance: bit-exact. Reference: the table written — enough rows for several data pages
    // and dictionary fallback (100 000 distinct floats and strings).
    let n = 100_000;
    let table = Table::new("big")
        .with(Column::new("x", "s", "", ColumnData::F64((0..n).map(|i| (i as f64).sin() * 1e3).collect())))
        .with(Column::new("id", "", "", ColumnData::Str((0..n).map(|i| format!("RSN{i}")).collect())))
        .with(Column::new("k", "1", "", ColumnData::U64((0..n as u64).map(|i| i * i).collect())));
    assert_identical(&table, &roundtrip(&table));
}
