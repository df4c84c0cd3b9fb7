//! The thesis' first Ch. 7 study (§7.5, §7.7; Figs 7.11–7.24): `wall_selection.parquet` (the
//! spectrum-compatible records of each wall), `wall_profile_records.parquet` (per record and
//! storey peaks) and `wall_profiles.parquet` (their means, with the DDBD design values).
use crate::{Column, ColumnData as D, Table};

/// One storey of one wall configuration: means over the selected records' completed runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallProfileRow {
    /// Structure (wall) name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Apparent mass ratio σ (0 = bare).
    pub sigma: f64,
    /// Clutched inerter.
    pub clutched: bool,
    /// Design target (building reference) of the record selection.
    pub building: String,
    /// Storey (1 = ground storey); its top floor has the same number.
    pub storey: u64,
    /// Height of the storey's top floor (m).
    pub floor_height_m: f64,
    /// Height of the storey's bottom (m).
    pub storey_bottom_height_m: f64,
    /// Records run.
    pub n_records: u64,
    /// Completed runs averaged.
    pub n_completed: u64,
    /// Mean peak floor displacement relative to the foundation (m).
    pub mean_peak_floor_displacement_m: f64,
    /// Mean peak absolute floor acceleration (g).
    pub mean_peak_floor_acceleration_g: f64,
    /// Mean of PFA/PGA per record.
    pub mean_floor_acceleration_magnification: f64,
    /// Mean peak storey shear (kN).
    pub mean_peak_storey_shear_kn: f64,
    /// Mean peak moment at the storey's bottom (kN·m).
    pub mean_peak_storey_moment_kn_m: f64,
    /// DDBD floor displacement Δ_i (m).
    pub design_floor_displacement_m: f64,
    /// DDBD storey shear Σ_{j≥i} F_j (kN).
    pub design_storey_shear_kn: f64,
    /// DDBD moment at the storey's bottom Σ_{j≥i} F_j (h_j − h_{i−1}) (kN·m).
    pub design_storey_moment_kn_m: f64,
}

/// One storey of one run.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallProfileRecordRow {
    /// Structure (wall) name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Record id.
    pub record_id: String,
    /// Storey.
    pub storey: u64,
    /// `completed` or `failed`.
    pub status: String,
    /// PGA of the record (g = 9.80665 m/s²).
    pub pga_g: f64,
    /// Peak floor displacement relative to the foundation (m).
    pub peak_floor_displacement_m: f64,
    /// Peak absolute floor acceleration (g).
    pub peak_floor_acceleration_g: f64,
    /// Peak storey shear (kN).
    pub peak_storey_shear_kn: f64,
    /// Peak moment at the storey's bottom (kN·m).
    pub peak_storey_moment_kn_m: f64,
}

/// One selected record of one wall's selection.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallSelectionRow {
    /// Structure (wall) name.
    pub structure: String,
    /// Design target (building reference).
    pub building: String,
    /// Record id.
    pub record_id: String,
    /// Catalogue RSN.
    pub rsn: u64,
    /// Earthquake (catalogue).
    pub earthquake: String,
    /// Station (catalogue).
    pub station: String,
    /// Component (header).
    pub component: String,
    /// Run in this study (false: beyond the `--wall-records` limit).
    pub run: bool,
    /// This record's own relative MSE.
    pub record_mse: f64,
    /// Relative MSE of the selection's mean.
    pub selection_mse: f64,
    /// Tolerance.
    pub tolerance: f64,
    /// selection_mse ≤ tolerance.
    pub within_tolerance: bool,
    /// MSE of the greedy start's local optimum.
    pub greedy_swap_mse: f64,
    /// Proven lower bound of the best subset's MSE.
    pub lower_bound_mse: f64,
    /// selection_mse − lower_bound_mse.
    pub optimality_gap_mse: f64,
    /// Local-search starts.
    pub starts: u64,
    /// Starts reaching selection_mse.
    pub starts_at_best: u64,
    /// Search name.
    pub search: String,
    /// Candidates.
    pub n_candidates: u64,
    /// Lower period bound (s).
    pub period_min_s: f64,
    /// Upper period bound (s).
    pub period_max_s: f64,
    /// Damping ratio of spectra and target.
    pub damping: f64,
}

/// Build `wall_profiles`.
pub fn wall_profiles_table(rows: &[WallProfileRow]) -> Table {
    let f = |g: &dyn Fn(&WallProfileRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&WallProfileRow) -> String| D::Str(rows.iter().map(g).collect());
    let u = |g: &dyn Fn(&WallProfileRow) -> u64| D::U64(rows.iter().map(g).collect());
    Table::new("wall_profiles")
        .with(Column::new("structure", "", "wall name (study [[walls]])", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "archetype configuration (bare, inerter, clutched, ...)", s(&|r| r.configuration.clone())))
        .with(Column::new("sigma", "1", "apparent mass ratio sigma of the inerter (0 = bare)", f(&|r| r.sigma)))
        .with(Column::new("clutched", "", "the inerter is clutched (eq 6.8)", D::Bool(rows.iter().map(|r| r.clutched).collect())))
        .with(Column::new("building", "", "design target of the record selection (building reference)", s(&|r| r.building.clone())))
        .with(Column::new("storey", "1", "storey (1 = ground storey); its top floor has the same number", u(&|r| r.storey)))
        .with(Column::new("floor_height_m", "m", "height of the storey's top floor above the base", f(&|r| r.floor_height_m)))
        .with(Column::new("storey_bottom_height_m", "m", "height of the storey's bottom above the base", f(&|r| r.storey_bottom_height_m)))
        .with(Column::new("n_records", "1", "selected records run", u(&|r| r.n_records)))
        .with(Column::new("n_completed", "1", "completed runs averaged (failed runs are excluded)", u(&|r| r.n_completed)))
        .with(Column::new("mean_peak_floor_displacement_m", "m", "mean over records of the peak floor displacement relative to the foundation (Figs 7.11, 7.17)", f(&|r| r.mean_peak_floor_displacement_m)))
        .with(Column::new("mean_peak_floor_acceleration_g", "g", "mean over records of the peak absolute floor acceleration (Fig 7.20)", f(&|r| r.mean_peak_floor_acceleration_g)))
        .with(Column::new("mean_floor_acceleration_magnification", "1", "mean over records of PFA/PGA (Fig 7.14)", f(&|r| r.mean_floor_acceleration_magnification)))
        .with(Column::new("mean_peak_storey_shear_kn", "kN", "mean over records of the peak storey shear (Figs 7.12, 7.18)", f(&|r| r.mean_peak_storey_shear_kn)))
        .with(Column::new("mean_peak_storey_moment_kn_m", "kN m", "mean over records of the peak moment at the storey's bottom (Figs 7.13, 7.19)", f(&|r| r.mean_peak_storey_moment_kn_m)))
        .with(Column::new("design_floor_displacement_m", "m", "DDBD design floor displacement Delta_i of the building (eq 7.7-7.8)", f(&|r| r.design_floor_displacement_m)))
        .with(Column::new("design_storey_shear_kn", "kN", "DDBD storey shear: sum of the design floor forces F_j above (eq 7.6)", f(&|r| r.design_storey_shear_kn)))
        .with(Column::new("design_storey_moment_kn_m", "kN m", "DDBD moment at the storey's bottom: sum of F_j (h_j - h_bottom) above", f(&|r| r.design_storey_moment_kn_m)))
}

/// Build `wall_profile_records`.
pub fn wall_profile_records_table(rows: &[WallProfileRecordRow]) -> Table {
    let f = |g: &dyn Fn(&WallProfileRecordRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&WallProfileRecordRow) -> String| D::Str(rows.iter().map(g).collect());
    Table::new("wall_profile_records")
        .with(Column::new("structure", "", "wall name (study [[walls]])", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "archetype configuration", s(&|r| r.configuration.clone())))
        .with(Column::new("record_id", "", "record id (records.record_id)", s(&|r| r.record_id.clone())))
        .with(Column::new("storey", "1", "storey (1 = ground storey); its top floor has the same number", D::U64(rows.iter().map(|r| r.storey).collect())))
        .with(Column::new("status", "", "completed | failed (peaks of a failed run stop at the failure)", s(&|r| r.status.clone())))
        .with(Column::new("pga_g", "g", "peak ground acceleration of the unscaled record (as intensity_measures.pga_g)", f(&|r| r.pga_g)))
        .with(Column::new("peak_floor_displacement_m", "m", "peak displacement of the storey's top floor relative to the foundation", f(&|r| r.peak_floor_displacement_m)))
        .with(Column::new("peak_floor_acceleration_g", "g", "peak absolute acceleration of the storey's top floor", f(&|r| r.peak_floor_acceleration_g)))
        .with(Column::new("peak_storey_shear_kn", "kN", "peak shear of the storey", f(&|r| r.peak_storey_shear_kn)))
        .with(Column::new("peak_storey_moment_kn_m", "kN m", "peak moment at the bottom of the storey", f(&|r| r.peak_storey_moment_kn_m)))
}

/// Build `wall_selection`.
pub fn wall_selection_table(rows: &[WallSelectionRow]) -> Table {
    let f = |g: &dyn Fn(&WallSelectionRow) -> f64| D::F64(rows.iter().map(g).collect());
    let s = |g: &dyn Fn(&WallSelectionRow) -> String| D::Str(rows.iter().map(g).collect());
    let u = |g: &dyn Fn(&WallSelectionRow) -> u64| D::U64(rows.iter().map(g).collect());
    let b = |g: &dyn Fn(&WallSelectionRow) -> bool| D::Bool(rows.iter().map(g).collect());
    Table::new("wall_selection")
        .with(Column::new("structure", "", "wall name (study [[walls]])", s(&|r| r.structure.clone())))
        .with(Column::new("building", "", "design target (building reference) whose 2 % displacement spectrum is matched", s(&|r| r.building.clone())))
        .with(Column::new("record_id", "", "selected record (records.record_id)", s(&|r| r.record_id.clone())))
        .with(Column::new("rsn", "", "NGA record sequence number", u(&|r| r.rsn)))
        .with(Column::new("earthquake", "", "earthquake (catalogue)", s(&|r| r.earthquake.clone())))
        .with(Column::new("station", "", "station (catalogue)", s(&|r| r.station.clone())))
        .with(Column::new("component", "", "component (record header)", s(&|r| r.component.clone())))
        .with(Column::new("run", "", "the record was run (false: beyond the --wall-records limit)", b(&|r| r.run)))
        .with(Column::new("record_mse", "1", "relative MSE of this record's 2 % spectral displacement alone against the target", f(&|r| r.record_mse)))
        .with(Column::new("selection_mse", "1", "relative MSE of the selected records' mean 2 % spectral displacement against S_De(T, 2 %)", f(&|r| r.selection_mse)))
        .with(Column::new("tolerance", "1", "acceptance tolerance on the relative MSE (thesis: 0.01)", f(&|r| r.tolerance)))
        .with(Column::new("within_tolerance", "", "selection_mse <= tolerance", b(&|r| r.within_tolerance)))
        .with(Column::new("greedy_swap_mse", "1", "MSE of the greedy start's swap-local optimum (the single-start answer)", f(&|r| r.greedy_swap_mse)))
        .with(Column::new("lower_bound_mse", "1", "proven lower bound of the best subset's MSE (continuous relaxation; the optimum when exhaustive)", f(&|r| r.lower_bound_mse)))
        .with(Column::new("optimality_gap_mse", "1", "selection_mse - lower_bound_mse: the selection is at most this far above the best subset", f(&|r| r.optimality_gap_mse)))
        .with(Column::new("starts", "1", "local-search starts (greedy + seeded random restarts; 0 when exhaustive)", u(&|r| r.starts)))
        .with(Column::new("starts_at_best", "1", "starts whose local optimum has selection_mse", u(&|r| r.starts_at_best)))
        .with(Column::new("search", "", "exhaustive | multistart+swap | greedy+swap", s(&|r| r.search.clone())))
        .with(Column::new("n_candidates", "1", "candidate records (the study's selected records)", u(&|r| r.n_candidates)))
        .with(Column::new("period_min_s", "s", "lower bound of the matching period range", f(&|r| r.period_min_s)))
        .with(Column::new("period_max_s", "s", "upper bound of the matching period range", f(&|r| r.period_max_s)))
        .with(Column::new("damping", "1", "damping ratio of the record spectra and the target", f(&|r| r.damping)))
}
