//! `records.parquet`: one row per record component used by the study.
use crate::{Column, ColumnData as D, Table};

/// Catalogue fields joined to a record (Shahi & Baker 2014), when its RSN is catalogued.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CatalogueFields {
    /// Thesis record set membership (Table 3.1).
    pub in_thesis_set: bool,
    /// Earthquake name as catalogued.
    pub earthquake: String,
    /// Year of the event.
    pub year: i64,
    /// Station name as catalogued.
    pub station: String,
    /// Moment magnitude Mw.
    pub magnitude: f64,
    /// Closest distance to rupture (km).
    pub rrup_km: f64,
    /// Hypocentral distance (km).
    pub rhypo_km: f64,
    /// Pulse period Tp (s).
    pub tp_s: f64,
    /// PGV of the strongest-pulse orientation (m/s; the catalogue's cm/s ÷ 100).
    pub pulse_pgv_m_s: f64,
    /// Orientation of the strongest pulse w.r.t. north (deg), if given.
    pub pulse_orientation_north_deg: Option<f64>,
    /// Orientation of the strongest pulse w.r.t. fault parallel (deg), if given.
    pub pulse_orientation_fault_parallel_deg: Option<f64>,
    /// Fault-normal pulse flag, if given.
    pub fault_normal_pulse: Option<bool>,
    /// Directivity effect flag, if given.
    pub directivity_effect: Option<bool>,
}

/// One record component.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordRow {
    /// Stable id: file name without `.gz` and extension (e.g. `RSN1063_NORTHR_RRS228`).
    pub record_id: String,
    /// File name as found (no directory).
    pub file: String,
    /// SHA-256 of the file bytes as stored (hex).
    pub file_sha256: String,
    /// `acceleration`, `velocity` or `displacement`.
    pub quantity: String,
    /// Header dialect.
    pub dialect: String,
    /// NGA record sequence number, when known.
    pub rsn: Option<i64>,
    /// Event from header line 2.
    pub event: Option<String>,
    /// Date from header line 2.
    pub date: Option<String>,
    /// Station from header line 2.
    pub station: Option<String>,
    /// Component from header line 2.
    pub component: Option<String>,
    /// `H` (horizontal) or `V` (vertical).
    pub orientation: String,
    /// Time step (s).
    pub dt_s: f64,
    /// Number of samples.
    pub npts: u64,
    /// (npts − 1)·dt (s).
    pub duration_s: f64,
    /// Catalogue fields, when the RSN is catalogued.
    pub catalogue: Option<CatalogueFields>,
}

/// Build the `records` table.
pub fn records_table(rows: &[RecordRow]) -> Table {
    let cat = |f: &dyn Fn(&CatalogueFields) -> Option<f64>| -> D {
        D::OptF64(rows.iter().map(|r| r.catalogue.as_ref().and_then(f)).collect())
    };
    let opt_str = |f: &dyn Fn(&RecordRow) -> Option<String>| D::OptStr(rows.iter().map(f).collect());
    Table::new("records")
        .with(Column::new("record_id", "", "stable record id: file name without .gz and extension", D::Str(rows.iter().map(|r| r.record_id.clone()).collect())))
        .with(Column::new("file", "", "file name as found", D::Str(rows.iter().map(|r| r.file.clone()).collect())))
        .with(Column::new("file_sha256", "", "SHA-256 of the file bytes (hex)", D::Str(rows.iter().map(|r| r.file_sha256.clone()).collect())))
        .with(Column::new("quantity", "", "acceleration | velocity | displacement", D::Str(rows.iter().map(|r| r.quantity.clone()).collect())))
        .with(Column::new("dialect", "", "PEER header dialect", D::Str(rows.iter().map(|r| r.dialect.clone()).collect())))
        .with(Column::new("rsn", "", "NGA record sequence number", D::OptI64(rows.iter().map(|r| r.rsn).collect())))
        .with(Column::new("event", "", "event (header line 2)", opt_str(&|r| r.event.clone())))
        .with(Column::new("date", "", "date as written (header line 2)", opt_str(&|r| r.date.clone())))
        .with(Column::new("station", "", "station (header line 2)", opt_str(&|r| r.station.clone())))
        .with(Column::new("component", "", "component as recorded (header line 2)", opt_str(&|r| r.component.clone())))
        .with(Column::new("orientation", "", "H (horizontal) or V (vertical)", D::Str(rows.iter().map(|r| r.orientation.clone()).collect())))
        .with(Column::new("dt_s", "s", "time step", D::F64(rows.iter().map(|r| r.dt_s).collect())))
        .with(Column::new("npts", "1", "number of samples", D::U64(rows.iter().map(|r| r.npts).collect())))
        .with(Column::new("duration_s", "s", "(npts - 1) * dt", D::F64(rows.iter().map(|r| r.duration_s).collect())))
        .with(Column::new("in_thesis_set", "", "in the thesis' 101-record set (Table 3.1); null if not catalogued", D::OptBool(rows.iter().map(|r| r.catalogue.as_ref().map(|c| c.in_thesis_set)).collect())))
        .with(Column::new("catalogue_earthquake", "", "earthquake name (Shahi & Baker 2014)", D::OptStr(rows.iter().map(|r| r.catalogue.as_ref().map(|c| c.earthquake.clone())).collect())))
        .with(Column::new("catalogue_year", "", "event year", D::OptI64(rows.iter().map(|r| r.catalogue.as_ref().map(|c| c.year)).collect())))
        .with(Column::new("catalogue_station", "", "station name as catalogued", D::OptStr(rows.iter().map(|r| r.catalogue.as_ref().map(|c| c.station.clone())).collect())))
        .with(Column::new("magnitude", "1", "moment magnitude Mw", cat(&|c| Some(c.magnitude))))
        .with(Column::new("rrup_km", "km", "closest distance to rupture", cat(&|c| Some(c.rrup_km))))
        .with(Column::new("rhypo_km", "km", "hypocentral distance", cat(&|c| Some(c.rhypo_km))))
        .with(Column::new("tp_s", "s", "pulse period Tp", cat(&|c| Some(c.tp_s))))
        .with(Column::new("pulse_pgv_m_s", "m/s", "PGV in the strongest-pulse orientation", cat(&|c| Some(c.pulse_pgv_m_s))))
        .with(Column::new("pulse_orientation_north_deg", "deg", "strongest-pulse orientation w.r.t. north", cat(&|c| c.pulse_orientation_north_deg)))
        .with(Column::new("pulse_orientation_fault_parallel_deg", "deg", "strongest-pulse orientation w.r.t. fault parallel", cat(&|c| c.pulse_orientation_fault_parallel_deg)))
        .with(Column::new("fault_normal_pulse", "", "pulse is fault normal", D::OptBool(rows.iter().map(|r| r.catalogue.as_ref().and_then(|c| c.fault_normal_pulse)).collect())))
        .with(Column::new("directivity_effect", "", "pulse attributed to directivity", D::OptBool(rows.iter().map(|r| r.catalogue.as_ref().and_then(|c| c.directivity_effect)).collect())))
}
