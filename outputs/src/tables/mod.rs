//! The analysts' tables: one module per table, each a row type and a builder.
pub mod intensity_measures;
pub mod records;
pub mod rejected;
pub mod spectra;
