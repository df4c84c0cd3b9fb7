//! `rejected_records.parquet`: files skipped under `--keep-going`, with reasons.
use crate::{Column, ColumnData as D, Table};

/// One rejected file.
#[derive(Debug, Clone, PartialEq)]
pub struct RejectedRow {
    /// File path as given to the run.
    pub file: String,
    /// Offending line (1-based), when known.
    pub line: Option<i64>,
    /// Full reason.
    pub reason: String,
}

/// Build the `rejected_records` table.
pub fn rejected_table(rows: &[RejectedRow]) -> Table {
    Table::new("rejected_records")
        .with(Column::new("file", "", "file that was rejected", D::Str(rows.iter().map(|r| r.file.clone()).collect())))
        .with(Column::new("line", "", "offending line (1-based), when known", D::OptI64(rows.iter().map(|r| r.line).collect())))
        .with(Column::new("reason", "", "why the file was rejected", D::Str(rows.iter().map(|r| r.reason.clone()).collect())))
}
