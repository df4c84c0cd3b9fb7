//! `spectra.parquet`: elastic response spectra in long form.
use crate::{Column, ColumnData as D, Table};

/// One spectral ordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumRow {
    /// Record id (see `records`).
    pub record_id: String,
    /// Damping ratio ξ.
    pub damping: f64,
    /// Period (s).
    pub period_s: f64,
    /// Pseudo-spectral acceleration ω²·Sd (g).
    pub sa_g: f64,
    /// Spectral displacement (m).
    pub sd_m: f64,
    /// Pseudo-spectral velocity ω·Sd (m/s).
    pub psv_m_s: f64,
}

/// Build the `spectra` table.
pub fn spectra_table(rows: &[SpectrumRow]) -> Table {
    let f = |g: &dyn Fn(&SpectrumRow) -> f64| D::F64(rows.iter().map(g).collect());
    Table::new("spectra")
        .with(Column::new("record_id", "", "record id (records.record_id)", D::Str(rows.iter().map(|r| r.record_id.clone()).collect())))
        .with(Column::new("damping", "1", "viscous damping ratio", f(&|r| r.damping)))
        .with(Column::new("period_s", "s", "oscillator period", f(&|r| r.period_s)))
        .with(Column::new("sa_g", "g", "pseudo-spectral acceleration (2 pi / T)^2 Sd", f(&|r| r.sa_g)))
        .with(Column::new("sd_m", "m", "peak relative displacement", f(&|r| r.sd_m)))
        .with(Column::new("psv_m_s", "m/s", "pseudo-spectral velocity (2 pi / T) Sd", f(&|r| r.psv_m_s)))
}
