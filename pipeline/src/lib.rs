//! # rockfrag — the pipeline
//!
//! `rockfrag` turns a folder of PEER ground-motion records into the tables a loss analyst needs,
//! through a staged, cached, reproducible dataflow. This crate is the only one that does
//! orchestration and I/O policy; the computations live in the stage crates (`rockfrag-ims`, …),
//! the record readers in `rockfrag-records`, the catalogue in `rockfrag-catalogue` and the table
//! contract in `rockfrag-outputs`.
//!
//! ## Principal types
//! * [`study::Study`] — a TOML study file, resolved (paths, period grids, uplift thresholds of
//!   thesis eq 3.1 and 4.21 computed from the structure they belong to).
//! * [`stages::GRAPH`] — the stage graph (`records → ims`, `records → spectra`), and the
//!   [`stages::PerRecordUnits`] trait with its parallel, cache-first executor.
//! * [`cache::Cache`] — content-addressed per-record results under `<out>/.rockfrag/cache`.
//! * [`state::RunState`] — what each stage last wrote under which key (`status` reads it).
//! * [`run::run`], [`status::status`], [`bench::bench`] — the commands.
//!
//! ## Cache keys
//! `key = SHA-256(canonical JSON {stage, version, params, upstream keys})`. The records stage's
//! unit key is a hash of the file *bytes*; downstream unit keys chain on it; a stage key covers
//! all its unit keys. Never mtimes, never absolute paths: moving the output or the records
//! folder keeps the cache valid, editing one byte of one record invalidates exactly that record.
//!
//! ## Invariants
//! * Validation before writing: by default one invalid file rejects the batch and nothing is
//!   written; `--keep-going` processes the valid files and tabulates the rejected ones.
//! * Atomic writes everywhere (temporary file + rename); a stage's key is recorded after its
//!   tables, so an interrupted run resumes from the completed per-record cache entries and its
//!   outputs equal those of an uninterrupted run.
//! * Determinism: results are collected in record-id order whatever the thread count; tables
//!   and the manifest carry no timestamps or absolute paths.
#![deny(missing_docs)]

pub mod archetypes;
pub mod bench;
pub mod bench_sharding;
pub mod bench_study;
pub mod cache;
pub mod export;
pub mod frames;
pub mod design;
pub mod hash;
pub mod inputs;
pub mod methods;
pub mod orphans;
pub mod plan;
pub mod plots;
pub mod plot_command;
pub mod progress;
pub mod pushover;
pub mod query;
pub mod report;
pub mod run;
pub mod schemas;
pub mod shard;
pub mod slurm;
pub mod stages;
pub mod simulate;
pub mod state;
pub mod status;
pub mod structures;
pub mod study;
pub mod summary;
pub mod sweep;
pub mod version;
pub mod walls;
