//! # rockfrag-outputs — the analysts' contract
//!
//! Every number rockfrag hands to a loss analyst leaves through this crate: as a Parquet table
//! whose columns carry their **unit** and a **description** in the Arrow field metadata
//! (keys [`UNIT_KEY`] = `"unit"` and [`DESCRIPTION_KEY`] = `"description"`), plus a
//! [`RunManifest`] (`manifest.json`) listing the inputs with their hashes, the resolved
//! parameters, the stage keys and the tables with their hashes.
//!
//! ## Principal types
//! * [`Table`], [`Column`], [`ColumnData`] — one column-oriented, unit-carrying table shape for
//!   every output, converted to an Arrow `RecordBatch` ([`Table::to_record_batch`]).
//! * [`write_table`] / [`read_table`] — Parquet I/O. Writes are **atomic** (temporary sibling file,
//!   `fsync`, rename: [`write_atomic_with`]), so a killed run never leaves a truncated table.
//! * [`tables`] — the table definitions (row type + builder), one module per table:
//!   `records`, `intensity_measures`, `spectra`, `rejected_records`. Column names end in their
//!   unit (`pga_g`, `pgv_m_s`, `d5_95_s`); the README of this crate documents every column.
//! * [`exports`] — loss-study exports as text: pelicun demand samples and fragility (damage
//!   model) CSVs, and OpenQuake NRML 0.5 continuous fragility models (median θ, β converted to
//!   the IM's mean and standard deviation); [`plots`] also draws cloud and fragility plots as
//!   SVG and PNG.
//! * [`report`] — `report.html`, one self-contained page of a run: the study, the tables that
//!   matter (sortable), every plot and `summary.md`.
//!
//! ## Invariants
//! * Determinism: the same table gives the same bytes (fixed writer properties, a fixed
//!   `created_by`, one row group, no timestamps), so reproducibility checks can compare files.
//! * Units: SI throughout except accelerations, which are in g (g = 9.80665 m/s²) because that is
//!   how PEER records and fragility studies state them; the unit is in every column's metadata.
//! * No partial output: a table exists complete or not at all.
//!
//! ## References
//! Apache Parquet format specification; Apache Arrow columnar format (field metadata).
#![deny(missing_docs)]

mod atomic;
mod error;
mod manifest;
mod parquet_io;
mod table;
mod xml;
pub mod tables;
pub mod plots;
pub mod exports;
pub mod report;

pub use atomic::{write_atomic, write_atomic_with};
pub use error::OutputError;
pub use manifest::{InputEntry, RunManifest, StageEntry, TableEntry};
pub use parquet_io::{read_table, table_to_parquet_bytes, write_table, CREATED_BY};
/// Standard gravity g = 9.80665 m/s² (the same constant as `rockfrag-records`).
pub const STANDARD_GRAVITY: f64 = 9.80665;

pub use table::{to_csv, Column, ColumnData, Table, DESCRIPTION_KEY, UNIT_KEY};
