//! `fragilities.parquet`: lognormal fragility functions P(LS | IM) = Φ(ln(IM/median)/β).
use crate::{Column, ColumnData as D, Table};

/// One fragility function.
#[derive(Debug, Clone, PartialEq)]
pub struct FragilityRow {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Limit state, e.g. `overturning` or `peak_rotation_rad>=0.0075`.
    pub limit_state: String,
    /// IM name.
    pub im: String,
    /// Unit of the IM.
    pub im_unit: String,
    /// `mle` (eq 3.39), `cloud` (from the demand model) or `cloud_to_ida` (eq 7.54).
    pub method: String,
    /// Median IM θ.
    pub median: f64,
    /// Log standard deviation β.
    pub beta: f64,
    /// Records used.
    pub n_records: u64,
    /// `converged`/`fitted` or why not.
    pub status: String,
}

/// Build the `fragilities` table.
pub fn fragilities_table(rows: &[FragilityRow]) -> Table {
    let f = |g: &dyn Fn(&FragilityRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&FragilityRow) -> String| D::Str(rows.iter().map(g).collect());
    Table::new("fragilities")
        .with(Column::new("structure", "", "structure name (study file)", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "configuration name (study file)", s(&|r| r.configuration.clone())))
        .with(Column::new("limit_state", "", "limit state", s(&|r| r.limit_state.clone())))
        .with(Column::new("im", "", "intensity measure", s(&|r| r.im.clone())))
        .with(Column::new("im_unit", "", "unit of the intensity measure (and of the median)", s(&|r| r.im_unit.clone())))
        .with(Column::new("method", "", "mle (eq 3.39) | cloud (demand model) | cloud_to_ida (eq 7.54)", s(&|r| r.method.clone())))
        .with(Column::new("median", "im_unit", "median IM of the lognormal fragility (unit: im_unit)", f(&|r| r.median)))
        .with(Column::new("beta", "1", "log standard deviation of the lognormal fragility", f(&|r| r.beta)))
        .with(Column::new("n_records", "1", "records used", D::U64(rows.iter().map(|r| r.n_records).collect())))
        .with(Column::new("status", "", "converged / fitted, or why not", s(&|r| r.status.clone())))
}
