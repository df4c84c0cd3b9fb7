//! Parquet writing and reading of [`Table`]s.
//!
//! Files are written atomically ([`crate::write_atomic_with`]) with fixed writer properties
//! (Snappy, one row group, a fixed `created_by`) so the same table always gives the same bytes.
use crate::{write_atomic_with, OutputError, Table};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::path::Path;

/// Writer identity stored in every file; fixed so that output bytes depend only on the data.
pub const CREATED_BY: &str = concat!("rockfrag-outputs ", env!("CARGO_PKG_VERSION"));

/// Schema-metadata key holding the table name (also a plain Parquet key-value entry, so readers
/// that ignore the embedded Arrow schema — DuckDB, `parquet-tools` — see it too).
pub(crate) const TABLE_NAME_KEY: &str = "rockfrag.table";

fn writer_properties(table_name: &str) -> WriterProperties {
    WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_created_by(CREATED_BY.to_owned())
        .set_max_row_group_row_count(Some(1 << 22))
        .set_key_value_metadata(Some(vec![KeyValue::new(TABLE_NAME_KEY.to_owned(), table_name.to_owned())]))
        .build()
}

/// Encode a table as Parquet bytes in memory.
pub fn table_to_parquet_bytes(table: &Table, path: &Path) -> Result<Vec<u8>, OutputError> {
    let batch = table.to_record_batch()?;
    let parquet = |source| OutputError::Parquet {
        path: path.to_path_buf(),
        source,
    };
    let mut buffer = Vec::new();
    let mut writer = ArrowWriter::try_new(&mut buffer, batch.schema(), Some(writer_properties(&table.name)))
        .map_err(parquet)?;
    writer.write(&batch).map_err(parquet)?;
    writer.close().map_err(parquet)?;
    Ok(buffer)
}

/// Write `table` to `path` as Parquet, atomically (temporary file + rename).
pub fn write_table(table: &Table, path: &Path) -> Result<(), OutputError> {
    let bytes = table_to_parquet_bytes(table, path)?;
    write_atomic_with(path, |file| {
        use std::io::Write;
        file.write_all(&bytes).map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            action: "write",
            source,
        })
    })
}

/// Read a Parquet file written by [`write_table`] (or any file with supported column types).
pub fn read_table(path: &Path) -> Result<Table, OutputError> {
    let file = std::fs::File::open(path).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        action: "open",
        source,
    })?;
    let parquet = |source| OutputError::Parquet {
        path: path.to_path_buf(),
        source,
    };
    let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(parquet)?;
    let schema = builder.schema().clone();
    let reader = builder.build().map_err(parquet)?;
    let mut batches = Vec::new();
    for batch in reader {
        batches.push(batch.map_err(|source| OutputError::Arrow {
            table: path.display().to_string(),
            source,
        })?);
    }
    let name = schema
        .metadata()
        .get(TABLE_NAME_KEY)
        .cloned()
        .or_else(|| path.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_default();
    Table::from_record_batches(&name, &schema, &batches, path)
}
