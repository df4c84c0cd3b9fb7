//! `flexible_responses.parquet`: one row per run of a flexible rocking oscillator sweep (thesis
//! Ch. 5 §5.5, Fig 5.15): sweep × configuration × record component × natural frequency ω_n.
use crate::{Column, ColumnData as D, Table};

/// One run of the flexible oscillator (thesis §5.2–5.3) under one record component.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FlexibleResponseRow {
    /// Sweep name (study).
    pub sweep: String,
    /// Configuration name (bare, single_s0p5, …).
    pub configuration: String,
    /// Record id.
    pub record_id: String,
    /// NGA-West2 record sequence number of the record.
    pub rsn: Option<i64>,
    /// Slenderness α (rad).
    pub alpha_rad: f64,
    /// Frequency parameter p = √(g/R₀) (rad/s).
    pub p_rad_s: f64,
    /// Natural circular frequency ω_n of the fixed-base oscillator (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Damping ratio in full contact ξ.
    pub damping: f64,
    /// Damping ratio while uplifted ξ_up.
    pub uplifted_damping: f64,
    /// none | single | clutched.
    pub inerter: String,
    /// Apparent mass ratio σ.
    pub sigma: f64,
    /// Solver outcome: completed, overturned, max_steps_exceeded, step_size_underflow.
    pub status: String,
    /// Human-readable detail of a non-completed status.
    pub status_detail: Option<String>,
    /// The base uplifted.
    pub uplifted: bool,
    /// The oscillator overturned (|θ| ≥ π/2).
    pub overturned: bool,
    /// Peak |θ| (rad).
    pub peak_rotation_rad: f64,
    /// Peak |u|, elastic deformation of the column (m).
    pub peak_deformation_m: f64,
    /// Static critical deformation u_cr,0 = gB/(ω_n²H + g) (m, eq 5.5 with u̇ = 0).
    pub critical_deformation_m: f64,
    /// Peak total drift max|X|/H (eq 5.2).
    pub peak_drift: f64,
    /// Peak absolute horizontal acceleration of the mass (g).
    pub peak_abs_acceleration_g: f64,
    /// Peak inerter force per unit mass (N/kg).
    pub peak_inerter_force_n_per_kg: f64,
    /// Impacts.
    pub impacts: u64,
    /// Accepted integration steps.
    pub steps: u64,
    /// Quasi-static uplift acceleration ω_n²·u_cr,0 (g).
    pub uplift_acceleration_g: f64,
}

/// Build the `flexible_responses` table.
pub fn flexible_responses_table(rows: &[FlexibleResponseRow]) -> Table {
    let f = |g: &dyn Fn(&FlexibleResponseRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&FlexibleResponseRow) -> String| D::Str(rows.iter().map(g).collect());
    let u = |g: &dyn Fn(&FlexibleResponseRow) -> u64| D::U64(rows.iter().map(g).collect());
    Table::new("flexible_responses")
        .with(Column::new("sweep", "", "flexible-oscillator sweep name (study file)", s(&|r| r.sweep.clone())))
        .with(Column::new("configuration", "", "inerter configuration name (study file)", s(&|r| r.configuration.clone())))
        .with(Column::new("record_id", "", "record id (records.record_id)", s(&|r| r.record_id.clone())))
        .with(Column::new("rsn", "", "NGA-West2 record sequence number", D::OptI64(rows.iter().map(|r| r.rsn).collect())))
        .with(Column::new("alpha_rad", "rad", "slenderness alpha", f(&|r| r.alpha_rad)))
        .with(Column::new("p_rad_s", "rad/s", "frequency parameter p = sqrt(g/R0)", f(&|r| r.p_rad_s)))
        .with(Column::new("natural_frequency_rad_s", "rad/s", "natural circular frequency omega_n of the fixed-base oscillator", f(&|r| r.natural_frequency_rad_s)))
        .with(Column::new("omega_n_over_p", "1", "frequency ratio omega_n / p (abscissa of thesis Fig 5.15)", f(&|r| r.natural_frequency_rad_s / r.p_rad_s)))
        .with(Column::new("damping", "1", "damping ratio xi in full contact", f(&|r| r.damping)))
        .with(Column::new("uplifted_damping", "1", "damping ratio xi_up while uplifted", f(&|r| r.uplifted_damping)))
        .with(Column::new("inerter", "", "none | single | clutched", s(&|r| r.inerter.clone())))
        .with(Column::new("sigma", "1", "apparent mass ratio sigma of the inerter (0 = bare)", f(&|r| r.sigma)))
        .with(Column::new("status", "", "completed | overturned | max_steps_exceeded | step_size_underflow", s(&|r| r.status.clone())))
        .with(Column::new("status_detail", "", "detail of a non-completed status", D::OptStr(rows.iter().map(|r| r.status_detail.clone()).collect())))
        .with(Column::new("uplifted", "", "the base uplifted", D::Bool(rows.iter().map(|r| r.uplifted).collect())))
        .with(Column::new("overturned", "", "the oscillator overturned (|theta| >= pi/2)", D::Bool(rows.iter().map(|r| r.overturned).collect())))
        .with(Column::new("peak_rotation_rad", "rad", "peak |theta| of the base", f(&|r| r.peak_rotation_rad)))
        .with(Column::new("peak_rotation_over_alpha", "1", "peak |theta| / alpha", f(&|r| r.peak_rotation_rad / r.alpha_rad)))
        .with(Column::new("peak_deformation_m", "m", "peak |u|, elastic deformation of the column", f(&|r| r.peak_deformation_m)))
        .with(Column::new("critical_deformation_m", "m", "static critical deformation u_cr,0 = gB/(omega_n^2 H + g) (eq 5.5, u' = 0)", f(&|r| r.critical_deformation_m)))
        .with(Column::new("peak_deformation_over_ucr", "1", "peak |u| / u_cr,0 (eq 5.60)", f(&|r| r.peak_deformation_m / r.critical_deformation_m)))
        .with(Column::new("peak_drift", "1", "peak total drift max|X|/H (eq 5.2)", f(&|r| r.peak_drift)))
        .with(Column::new("peak_abs_acceleration_g", "g", "peak absolute horizontal acceleration of the mass", f(&|r| r.peak_abs_acceleration_g)))
        .with(Column::new("peak_inerter_force_n_per_kg", "N/kg", "peak inerter force per unit oscillator mass", f(&|r| r.peak_inerter_force_n_per_kg)))
        .with(Column::new("impacts", "1", "number of impacts", u(&|r| r.impacts)))
        .with(Column::new("steps", "1", "accepted integration steps", u(&|r| r.steps)))
        .with(Column::new("uplift_acceleration_g", "g", "quasi-static uplift acceleration omega_n^2 u_cr,0 (eq 5.5)", f(&|r| r.uplift_acceleration_g)))
}
