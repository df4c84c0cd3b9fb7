//! `hazard_results.parquet`: mean annual frequency of exceeding each limit state (eq 7.50).
use crate::{Column, ColumnData as D, Table};

/// One limit state convolved with the study's hazard curve.
#[derive(Debug, Clone, PartialEq)]
pub struct HazardResultRow {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Limit state.
    pub limit_state: String,
    /// Fragility method.
    pub method: String,
    /// IM of the fragility and the hazard curve.
    pub im: String,
    /// Fragility median (IM unit).
    pub median: f64,
    /// Fragility β.
    pub beta: f64,
    /// Mean annual frequency of exceeding the limit state (1/yr).
    pub mean_annual_frequency: f64,
}

/// Build the `hazard_results` table.
pub fn hazard_results_table(rows: &[HazardResultRow]) -> Table {
    let f = |g: &dyn Fn(&HazardResultRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&HazardResultRow) -> String| D::Str(rows.iter().map(g).collect());
    Table::new("hazard_results")
        .with(Column::new("structure", "", "structure name (study file)", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "configuration name (study file)", s(&|r| r.configuration.clone())))
        .with(Column::new("limit_state", "", "limit state", s(&|r| r.limit_state.clone())))
        .with(Column::new("method", "", "fragility method (fragilities.method)", s(&|r| r.method.clone())))
        .with(Column::new("im", "", "intensity measure of the fragility and of the hazard curve", s(&|r| r.im.clone())))
        .with(Column::new("median", "im_unit", "median of the fragility", f(&|r| r.median)))
        .with(Column::new("beta", "1", "log standard deviation of the fragility", f(&|r| r.beta)))
        .with(Column::new("mean_annual_frequency", "1/yr", "mean annual frequency of exceeding the limit state (eq 7.50)", f(&|r| r.mean_annual_frequency)))
}
