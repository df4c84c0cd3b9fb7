//! The analysts' tables: one module per table, each a row type and a builder.
pub mod demand_hazard;
pub mod demand_models;
pub mod flexible_responses;
pub mod fragilities;
pub mod hazard_results;
pub mod history;
pub mod ida_capacities;
pub mod ida_points;
pub mod intensity_measures;
pub mod records;
pub mod rejected;
pub mod responses;
pub mod spectra;
pub mod wall_profiles;
pub mod wall_responses;
pub mod sweep;
