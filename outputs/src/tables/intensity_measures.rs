//! `intensity_measures.parquet`: one row per acceleration record component.
use crate::{Column, ColumnData as D, Table};

/// A named uniform-duration threshold (column `t_uni_<name>_s`).
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdColumn {
    /// Column name part.
    pub name: String,
    /// Threshold acceleration (g).
    pub threshold_g: f64,
}

/// A named spectral ordinate at a structure's period (column `sa_<name>_g`).
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodColumn {
    /// Column name part.
    pub name: String,
    /// Period (s).
    pub period_s: f64,
    /// Damping ratio.
    pub damping: f64,
}

/// Intensity measures of one record component, in table units (also what the pipeline caches).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ImValues {
    /// Peak ground acceleration (g).
    pub pga_g: f64,
    /// Peak ground velocity (m/s).
    pub pgv_m_s: f64,
    /// Peak ground displacement (m).
    pub pgd_m: f64,
    /// Arias intensity (m/s).
    pub arias_m_s: f64,
    /// Cumulative absolute velocity (m/s).
    pub cav_m_s: f64,
    /// 5–95 % significant duration (s).
    pub d5_95_s: f64,
    /// Uniform duration per configured threshold (s), in threshold order.
    pub t_uni_s: Vec<f64>,
    /// Sa(T) per configured period (g), in period order.
    pub sa_g: Vec<f64>,
}

/// One row: a record id and its intensity measures.
#[derive(Debug, Clone, PartialEq)]
pub struct ImRow {
    /// Record id (see `records`).
    pub record_id: String,
    /// The measures.
    pub values: ImValues,
}

/// Build the `intensity_measures` table.
pub fn intensity_measures_table(
    rows: &[ImRow],
    thresholds: &[ThresholdColumn],
    periods: &[PeriodColumn],
) -> Table {
    let f = |g: &dyn Fn(&ImValues) -> f64| D::F64(rows.iter().map(|r| g(&r.values)).collect());
    let mut table = Table::new("intensity_measures")
        .with(Column::new("record_id", "", "record id (records.record_id)", D::Str(rows.iter().map(|r| r.record_id.clone()).collect())))
        .with(Column::new("pga_g", "g", "peak ground acceleration", f(&|r| r.pga_g)))
        .with(Column::new("pgv_m_s", "m/s", "peak ground velocity (trapezoidal integration of the record)", f(&|r| r.pgv_m_s)))
        .with(Column::new("pgd_m", "m", "peak ground displacement (exact for piecewise-linear acceleration)", f(&|r| r.pgd_m)))
        .with(Column::new("arias_m_s", "m/s", "Arias intensity pi/(2g) * integral of a^2 dt", f(&|r| r.arias_m_s)))
        .with(Column::new("cav_m_s", "m/s", "cumulative absolute velocity, integral of |a| dt", f(&|r| r.cav_m_s)))
        .with(Column::new("d5_95_s", "s", "significant duration between 5 % and 95 % of Arias intensity", f(&|r| r.d5_95_s)));
    for (i, t) in thresholds.iter().enumerate() {
        table = table.with(Column::new(
            &format!("t_uni_{}_s", t.name),
            "s",
            &format!("uniform duration: total time |a_g| > {} g", t.threshold_g),
            D::F64(rows.iter().map(|r| r.values.t_uni_s.get(i).copied().unwrap_or(f64::NAN)).collect()),
        ));
    }
    for (i, p) in periods.iter().enumerate() {
        table = table.with(Column::new(
            &format!("sa_{}_g", p.name),
            "g",
            &format!("pseudo-spectral acceleration at T = {} s, damping {}", p.period_s, p.damping),
            D::F64(rows.iter().map(|r| r.values.sa_g.get(i).copied().unwrap_or(f64::NAN)).collect()),
        ));
    }
    table
}
