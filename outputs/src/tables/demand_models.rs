//! `demand_models.parquet`: cloud power-law fits ln EDP = ln a + b ln IM (thesis eq 3.37–3.38,
//! 4.32, 7.51–7.52), one row per structure × configuration × EDP × IM.
use crate::{Column, ColumnData as D, Table};

/// One fitted demand model (or a failed fit with its reason).
#[derive(Debug, Clone, PartialEq)]
pub struct DemandModelRow {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// EDP column of `responses`.
    pub edp: String,
    /// IM name.
    pub im: String,
    /// Unit of the IM.
    pub im_unit: String,
    /// Coefficient a.
    pub a: f64,
    /// Exponent b.
    pub b: f64,
    /// Log standard error β (N − 2).
    pub beta: f64,
    /// R² in log space.
    pub r_squared: f64,
    /// Points used.
    pub n: u64,
    /// Excluded: overturned.
    pub excluded_overturned: u64,
    /// Excluded: not converged.
    pub excluded_not_converged: u64,
    /// Excluded: EDP or IM not positive (e.g. no uplift).
    pub excluded_non_positive: u64,
    /// `fitted` or the reason the fit failed.
    pub status: String,
}

/// Build the `demand_models` table.
pub fn demand_models_table(rows: &[DemandModelRow]) -> Table {
    let f = |g: &dyn Fn(&DemandModelRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&DemandModelRow) -> String| D::Str(rows.iter().map(g).collect());
    let u = |g: &dyn Fn(&DemandModelRow) -> u64| D::U64(rows.iter().map(g).collect());
    Table::new("demand_models")
        .with(Column::new("structure", "", "structure name (study file)", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "configuration name (study file)", s(&|r| r.configuration.clone())))
        .with(Column::new("edp", "", "engineering demand parameter (a responses column)", s(&|r| r.edp.clone())))
        .with(Column::new("im", "", "intensity measure", s(&|r| r.im.clone())))
        .with(Column::new("im_unit", "", "unit of the intensity measure", s(&|r| r.im_unit.clone())))
        .with(Column::new("a", "edp_unit/im_unit^b", "coefficient a of median EDP = a IM^b (unit: EDP unit / IM unit^b)", f(&|r| r.a)))
        .with(Column::new("b", "1", "exponent b", f(&|r| r.b)))
        .with(Column::new("beta", "1", "log standard deviation of EDP given IM (N - 2)", f(&|r| r.beta)))
        .with(Column::new("r_squared", "1", "coefficient of determination in log space", f(&|r| r.r_squared)))
        .with(Column::new("n", "1", "runs used in the fit", u(&|r| r.n)))
        .with(Column::new("excluded_overturned", "1", "runs excluded because the body overturned", u(&|r| r.excluded_overturned)))
        .with(Column::new("excluded_not_converged", "1", "runs excluded because the solver did not complete", u(&|r| r.excluded_not_converged)))
        .with(Column::new("excluded_non_positive", "1", "runs excluded because EDP or IM is not positive (e.g. no uplift)", u(&|r| r.excluded_non_positive)))
        .with(Column::new("status", "", "fitted, or why the fit failed", s(&|r| r.status.clone())))
}
