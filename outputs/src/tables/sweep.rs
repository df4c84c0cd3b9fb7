//! `sweep.parquet` of `rockfrag sweep`: one row per point of the (ω_g/p, a_g/a_uplift) plane.
use crate::{Column, ColumnData as D, Table};

/// One grid point of a rocking spectrum / overturning map.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// ω_g/p.
    pub frequency_ratio: f64,
    /// a_g / uplift acceleration (a_g/(g tanα) for a nonlinear block).
    pub amplitude_ratio: f64,
    /// Uplifted.
    pub uplifted: bool,
    /// Overturned.
    pub overturned: bool,
    /// θmax/α.
    pub peak_rotation_over_alpha: f64,
    /// θ̈max/(p²α).
    pub peak_angular_acceleration_over_p2_alpha: f64,
    /// Impacts.
    pub impacts: u64,
    /// Solver status name.
    pub status: String,
}

/// Build the `sweep` table.
pub fn sweep_table(rows: &[SweepRow]) -> Table {
    let f = |g: &dyn Fn(&SweepRow) -> f64| D::F64(rows.iter().map(g).collect());
    Table::new("sweep")
        .with(Column::new("frequency_ratio", "1", "pulse frequency over frequency parameter, omega_g / p", f(&|r| r.frequency_ratio)))
        .with(Column::new("amplitude_ratio", "1", "pulse amplitude over the model's uplift acceleration (a_g / (g tan alpha) for a block)", f(&|r| r.amplitude_ratio)))
        .with(Column::new("uplifted", "", "the body uplifted", D::Bool(rows.iter().map(|r| r.uplifted).collect())))
        .with(Column::new("overturned", "", "the body overturned (|theta| >= pi/2)", D::Bool(rows.iter().map(|r| r.overturned).collect())))
        .with(Column::new("peak_rotation_over_alpha", "1", "peak |theta| / alpha", f(&|r| r.peak_rotation_over_alpha)))
        .with(Column::new("peak_angular_acceleration_over_p2_alpha", "1", "peak |theta''| / (p^2 alpha)", f(&|r| r.peak_angular_acceleration_over_p2_alpha)))
        .with(Column::new("impacts", "1", "number of impacts", D::U64(rows.iter().map(|r| r.impacts).collect())))
        .with(Column::new("status", "", "solver outcome", D::Str(rows.iter().map(|r| r.status.clone()).collect())))
}
