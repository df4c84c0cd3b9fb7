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
pub mod missing_records;
pub mod records;
pub mod rejected;
pub mod responses;
pub mod spectra;
pub mod wall_profiles;
pub mod wall_responses;
pub mod sweep;
pub mod fragility_comparison;
pub mod msa_stripes;
pub mod stripe_demands;
pub mod vulnerability;

/// The unit metadata of a column whose unit is given row by row in column `unit_column`: the
/// common unit when every row has the same one, else `per row (<unit_column>)` (also for an
/// empty table, whose schema the README documents).
pub(crate) fn per_row_unit<'a>(mut units: impl Iterator<Item = &'a str>, unit_column: &str) -> String {
    match units.next() {
        Some(first) if units.all(|u| u == first) => first.to_owned(),
        _ => format!("per row ({unit_column})"),
    }
}
