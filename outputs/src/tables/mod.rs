//! The analysts' tables: one module per table, each a row type and a builder.
pub mod history;
pub mod intensity_measures;
pub mod records;
pub mod rejected;
pub mod responses;
pub mod spectra;
pub mod sweep;
