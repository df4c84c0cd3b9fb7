//! The unit travels in the Arrow field metadata under the literal key `"unit"` (and the
//! description under `"description"`), where pyarrow (`schema.field(name).metadata[b"unit"]`)
//! and polars look for it — checked without pyarrow/polars and without this crate's reader: the
//! Parquet footer is opened with the low-level Parquet reader, the `ARROW:schema` entry is
//! base64-decoded by hand and the Arrow IPC flatbuffer is searched for the key strings.
//!
//! Tolerance: none — exact bytes. Reference values: the Arrow IPC format (flatbuffer strings are
//! a little-endian u32 length, the UTF-8 bytes and a NUL; `KeyValue{key, value}` of
//! Schema.fbs) and parquet-format's `ARROW:schema` key convention.
use parquet::file::reader::{FileReader, SerializedFileReader};
use rockfrag_outputs::{write_table, Column, ColumnData, Table, DESCRIPTION_KEY, UNIT_KEY};

/// Standard base64 (RFC 4648 §4, with padding), written here to stay independent of the writer.
fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let clean: Vec<u8> = text.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    let mut out = Vec::new();
    for chunk in clean.chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let mut n = 0u32;
        for &c in chunk {
            n = (n << 6) | if c == b'=' { 0 } else { value(c) };
        }
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&bytes[..3 - pad]);
    }
    out
}

/// A flatbuffer string: u32 LE length, bytes, NUL terminator.
fn fb_string(s: &str) -> Vec<u8> {
    let mut v = (s.len() as u32).to_le_bytes().to_vec();
    v.extend_from_slice(s.as_bytes());
    v.push(0);
    v
}

fn count(haystack: &[u8], needle: &[u8]) -> usize {
    haystack.windows(needle.len()).filter(|w| *w == needle).count()
}

#[test]
fn metadata_keys_are_literally_unit_and_description() {
    // Tolerance: exact. Reference: the constants' documented values.
    assert_eq!(UNIT_KEY, "unit");
    assert_eq!(DESCRIPTION_KEY, "description");

    // Reference: the 3 columns written here, each with both keys.
    let table = Table::new("intensity_measures")
        .with(Column::new("pga_g", "g", "peak ground acceleration", ColumnData::F64(vec![0.5])))
        .with(Column::new("pgv_m_s", "m/s", "peak ground velocity", ColumnData::F64(vec![0.4])))
        .with(Column::new("record_id", "", "record id", ColumnData::Str(vec!["A".into()])));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("intensity_measures.parquet");
    write_table(&table, &path).unwrap();

    let reader = SerializedFileReader::new(std::fs::File::open(&path).unwrap()).unwrap();
    let kv = reader.metadata().file_metadata().key_value_metadata().expect("footer key-value metadata");
    let encoded = kv
        .iter()
        .find(|e| e.key == "ARROW:schema")
        .and_then(|e| e.value.clone())
        .expect("ARROW:schema entry in the Parquet footer");
    let ipc = base64_decode(&encoded);

    // one "unit" and one "description" key per field, nothing under other spellings
    assert_eq!(count(&ipc, &fb_string("unit")), 3, "key `unit` once per field");
    assert_eq!(count(&ipc, &fb_string("description")), 3, "key `description` once per field");
    for wrong in ["units", "Unit", "UNIT", "arrow.unit"] {
        assert_eq!(count(&ipc, &fb_string(wrong)), 0, "unexpected key `{wrong}`");
    }
    // the values are there as flatbuffer strings too
    for value in ["g", "m/s", "", "peak ground velocity", "intensity_measures"] {
        assert!(count(&ipc, &fb_string(value)) >= 1, "value `{value}` missing from the Arrow schema");
    }
    // and the table name is also a plain Parquet key-value entry (pyarrow: schema.metadata)
    assert!(
        kv.iter().any(|e| e.key == "rockfrag.table" && e.value.as_deref() == Some("intensity_measures")),
        "{kv:?}"
    );
}
