//! `rockfrag design`: direct displacement-based design of a post-tensioned CLT rocking wall
//! with inerters (thesis §7.2–7.8, [`rockfrag_design::design`]) and its outputs.
//!
//! Writes, into the output folder, atomically and only after the whole design succeeded and its
//! archetype validated against the fibre model's schema:
//! * `design_<table>.parquet` for every [`rockfrag_design::DesignTable`] (Tables 7.2, 7.3,
//!   7.5–7.9, 7.11, the floors and the checks), units in the column metadata;
//! * `design_report.md`: every table as a markdown table with units, the limit checks and the
//!   convergence of the fixed-point iteration (a status, never an error);
//! * `archetype.toml`: the fibre-model archetype (bare + every inerter configuration), ready for
//!   `rockfrag pushover --archetype DIR/archetype.toml` and `[fibre_wall]` cases;
//! * with `--select-records K` (thesis §7.5, [`select_for_building`]): `design_record_selection.parquet`
//!   (one row per candidate record, `selected`, the selection's relative MSE) and a "Record
//!   selection" section in `design_report.md`. The candidates are the horizontal acceleration
//!   components of the catalogue's thesis set among the shipped records (the membership and
//!   orientation rules of the study's records stage, `plan.rs`); as in thesis §7.5 the records'
//!   mean spectral displacement S_d(T, 2 %) is matched to the building site's 2 %-damped EN 1998-1
//!   displacement spectrum S_De(T, 2 %) = S_e(T, 2 %)·(T/2π)² (η of the site's damping correction,
//!   thesis eq 7.12 by default), in metres; the search's optimality gap is reported.
use anyhow::{bail, Context};
use rayon::prelude::*;
use rockfrag_design::{BuildingSpec, ColumnValues, DesignTable, ElasticSpectrum, Selection, SelectionSettings, WallDesign};
use rockfrag_outputs::{Column, ColumnData, Table};
use std::path::{Path, PathBuf};

/// Shortest period of the selection's spectrum grid [s].
pub const SELECTION_PERIOD_MIN: f64 = 0.02;
/// Longest period of the selection's spectrum grid [s].
pub const SELECTION_PERIOD_MAX: f64 = 5.0;
/// Number of log-spaced periods of the selection's spectrum grid.
pub const SELECTION_PERIOD_COUNT: usize = 100;
/// Damping ratio ξ of the target and the record spectra (2 %, thesis §7.5).
pub const SELECTION_DAMPING: f64 = 0.02;
/// Name of the selection table.
pub const SELECTION_TABLE: &str = "design_record_selection";

/// Resolve a building reference: `@thesis-3 | @thesis-6 | @thesis-9` are the shipped thesis
/// buildings, anything else a building TOML file. Errors name the file and (through the design
/// crate's messages) the field.
pub fn load_building(reference: &str) -> anyhow::Result<BuildingSpec> {
    let thesis = match reference {
        "@thesis-3" => Some(3),
        "@thesis-6" => Some(6),
        "@thesis-9" => Some(9),
        _ => None,
    };
    if let Some(n) = thesis {
        return Ok(BuildingSpec::thesis(n)?);
    }
    let path = Path::new(reference);
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read building file (the shipped buildings are @thesis-3, @thesis-6, @thesis-9)", path.display()))?;
    BuildingSpec::from_toml_str(&text).with_context(|| format!("{}: invalid building", path.display()))
}

/// Everything `rockfrag design` writes, in memory.
#[derive(Debug, Clone)]
pub struct DesignOutputs {
    /// The design.
    pub design: WallDesign,
    /// The tables, converted (name `design_<table>`).
    pub tables: Vec<Table>,
    /// `design_report.md`.
    pub report: String,
    /// `archetype.toml`.
    pub archetype_toml: String,
    /// The record selection, when requested (its table is also in `tables`, its section in
    /// `report`).
    pub record_selection: Option<RecordSelection>,
}

/// Design `spec` and prepare the outputs (nothing written). `label` names the spec in errors.
pub fn prepare(spec: &BuildingSpec, label: &str) -> anyhow::Result<DesignOutputs> {
    prepare_with_selection(spec, label, None)
}

/// [`prepare`], plus the record selection of thesis §7.5 when `selection` is given (nothing
/// written either way).
pub fn prepare_with_selection(spec: &BuildingSpec, label: &str, selection: Option<&SelectionSettings>) -> anyhow::Result<DesignOutputs> {
    let design = rockfrag_design::design(spec).with_context(|| format!("{label}: design failed"))?;
    let archetype_toml = design.archetype_toml().map_err(|e| anyhow::anyhow!("{label}: archetype: {e}"))?;
    rockfrag_fibre::WallArchetype::from_toml_str(&archetype_toml)
        .with_context(|| format!("{label}: the designed archetype is not a valid fibre-model archetype"))?;
    let design_tables = design.tables();
    let mut tables: Vec<Table> = design_tables.iter().map(table_of).collect();
    let mut report = report_markdown(&design, &design_tables);
    let record_selection = match selection {
        Some(settings) => {
            let chosen = select_for_building(spec, settings).with_context(|| format!("{label}: record selection failed"))?;
            tables.push(chosen.table());
            report.push_str(&chosen.report_section());
            Some(chosen)
        }
        None => None,
    };
    Ok(DesignOutputs { design, tables, report, archetype_toml, record_selection })
}

/// Settings of `--select-records K [--period-range MIN,MAX] [--tolerance X]`: the thesis values
/// ([`SelectionSettings::thesis`]) where an option is absent. Errors name the option.
pub fn selection_settings(k: usize, period_range: Option<&[f64]>, tolerance: Option<f64>) -> anyhow::Result<SelectionSettings> {
    let thesis = SelectionSettings::thesis();
    if k == 0 {
        bail!("--select-records 0: the number of records to select must be at least 1");
    }
    let (period_min, period_max) = match period_range {
        None => (thesis.period_min, thesis.period_max),
        Some(&[a, b]) => (a, b),
        Some(other) => bail!("--period-range {other:?}: expected two periods MIN,MAX in seconds, e.g. 0.1,2.5"),
    };
    if !(period_min.is_finite() && period_max.is_finite() && period_min > 0.0 && period_max >= period_min) {
        bail!("--period-range {period_min},{period_max}: expected 0 < MIN <= MAX (seconds)");
    }
    if period_max < SELECTION_PERIOD_MIN || period_min > SELECTION_PERIOD_MAX {
        bail!(
            "--period-range {period_min},{period_max}: no period of the spectrum grid ({SELECTION_PERIOD_MIN}-{SELECTION_PERIOD_MAX} s) lies inside"
        );
    }
    let tolerance = tolerance.unwrap_or(thesis.tolerance);
    if !(tolerance.is_finite() && tolerance > 0.0) {
        bail!("--tolerance {tolerance}: expected a relative mean squared error > 0 (the thesis uses 0.01)");
    }
    SelectionSettings::new(k, period_min, period_max, tolerance, thesis.exhaustive_limit)
        .with_context(|| format!("--select-records {k} --period-range {period_min},{period_max} --tolerance {tolerance}"))
}

/// One candidate record of the selection.
#[derive(Debug, Clone, PartialEq)]
pub struct SelectionCandidate {
    /// Record id (file name without extension).
    pub record_id: String,
    /// Catalogue RSN.
    pub rsn: u32,
    /// Earthquake (catalogue).
    pub earthquake: String,
    /// Station (catalogue).
    pub station: String,
    /// Component (header), empty when the header has none.
    pub component: String,
    /// 2 %-damped spectral displacement S_d(T_j) on [`RecordSelection::periods`] [m].
    pub spectrum_m: Vec<f64>,
}

/// The outcome of `--select-records`.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordSelection {
    /// Settings used.
    pub settings: SelectionSettings,
    /// Spectrum periods T_j [s].
    pub periods: Vec<f64>,
    /// Target S_De(T_j, 2 %) [m].
    pub target_m: Vec<f64>,
    /// Candidates, in record-id order.
    pub candidates: Vec<SelectionCandidate>,
    /// The selection (indices into `candidates`).
    pub selection: Selection,
}

/// Relative mean squared error of one spectrum (or mean spectrum) against the target over the
/// periods inside `[period_min, period_max]` (the criterion of [`rockfrag_design::select_records`]).
pub fn relative_mse(spectrum: &[f64], target: &[f64], periods: &[f64], period_min: f64, period_max: f64) -> f64 {
    let (sum, n) = periods
        .iter()
        .zip(spectrum.iter().zip(target))
        .filter(|(t, _)| **t >= period_min && **t <= period_max)
        .fold((0.0, 0usize), |(s, n), (_, (x, y))| (s + ((x - y) / y).powi(2), n + 1));
    if n == 0 {
        f64::NAN
    } else {
        sum / n as f64
    }
}

impl RecordSelection {
    /// Whether candidate `i` is selected.
    pub fn is_selected(&self, i: usize) -> bool {
        self.selection.records.contains(&i)
    }

    /// The chosen candidates, ascending record id.
    pub fn chosen(&self) -> Vec<&SelectionCandidate> {
        self.selection.records.iter().filter_map(|&i| self.candidates.get(i)).collect()
    }

    /// Mean spectrum of the chosen records [m].
    pub fn mean_spectrum_m(&self) -> Vec<f64> {
        let chosen = self.chosen();
        let k = chosen.len().max(1) as f64;
        (0..self.periods.len()).map(|j| chosen.iter().map(|c| c.spectrum_m[j]).sum::<f64>() / k).collect()
    }

    /// Search name for tables and the report.
    pub fn search_name(&self) -> &'static str {
        match self.selection.search {
            rockfrag_design::selection::SelectionSearch::Exhaustive => "exhaustive",
            rockfrag_design::selection::SelectionSearch::GreedySwap => "greedy+swap",
            rockfrag_design::selection::SelectionSearch::MultiStartSwap => "multistart+swap",
        }
    }

    /// How far from the best subset the answer can be, in words (for reports).
    pub fn optimality_statement(&self) -> String {
        let sel = &self.selection;
        match sel.search {
            rockfrag_design::selection::SelectionSearch::Exhaustive => "every subset evaluated: the global optimum (gap 0)".to_owned(),
            _ => format!(
                "best of {} local searches (greedy start + {} seeded random restarts, pairwise swaps), reached by {} of them; \
                 the greedy start alone gives {:.5}; proven lower bound (continuous relaxation, Frank–Wolfe certificate) {:.3e}, \
                 so the answer is at most {:.5} above the best subset's MSE",
                sel.starts,
                sel.starts.saturating_sub(1),
                sel.starts_at_best,
                sel.greedy_swap_mean_squared_error,
                sel.lower_bound,
                sel.optimality_gap
            ),
        }
    }

    /// `design_record_selection`: one row per candidate.
    pub fn table(&self) -> Table {
        let n = self.candidates.len();
        let s = &self.settings;
        let own: Vec<f64> = self.candidates.iter().map(|c| relative_mse(&c.spectrum_m, &self.target_m, &self.periods, s.period_min, s.period_max)).collect();
        let sel = &self.selection;
        let per_row = |x: f64| ColumnData::F64(vec![x; n]);
        let c = &self.candidates;
        Table::new(SELECTION_TABLE)
            .with(Column::new("record_id", "", "candidate record (shipped, thesis set, horizontal acceleration component)", ColumnData::Str(c.iter().map(|c| c.record_id.clone()).collect())))
            .with(Column::new("rsn", "", "NGA record sequence number", ColumnData::U64(c.iter().map(|c| u64::from(c.rsn)).collect())))
            .with(Column::new("earthquake", "", "earthquake (catalogue)", ColumnData::Str(c.iter().map(|c| c.earthquake.clone()).collect())))
            .with(Column::new("station", "", "station (catalogue)", ColumnData::Str(c.iter().map(|c| c.station.clone()).collect())))
            .with(Column::new("component", "", "component (record header)", ColumnData::Str(c.iter().map(|c| c.component.clone()).collect())))
            .with(Column::new("selected", "", "chosen by the spectrum-compatible selection (thesis §7.5)", ColumnData::Bool((0..n).map(|i| self.is_selected(i)).collect())))
            .with(Column::new("record_mse", "1", "relative MSE of this record's 2 % spectral displacement alone against the target over the period range", ColumnData::F64(own)))
            .with(Column::new("selection_mse", "1", "relative MSE of the chosen records' mean 2 % spectral displacement against S_De(T, 2 %) (same for every row)", per_row(sel.mean_squared_error)))
            .with(Column::new("greedy_swap_mse", "1", "MSE of the greedy start's swap-local optimum (the single-start answer)", per_row(sel.greedy_swap_mean_squared_error)))
            .with(Column::new("lower_bound_mse", "1", "proven lower bound of the best subset's MSE (continuous relaxation; the optimum when exhaustive)", per_row(sel.lower_bound)))
            .with(Column::new("optimality_gap_mse", "1", "selection_mse - lower_bound_mse: the answer is at most this far above the best subset's MSE", per_row(sel.optimality_gap)))
            .with(Column::new("starts", "1", "local-search starts (greedy + seeded random restarts; 0 when exhaustive)", ColumnData::U64(vec![sel.starts as u64; n])))
            .with(Column::new("starts_at_best", "1", "starts whose local optimum has selection_mse", ColumnData::U64(vec![sel.starts_at_best as u64; n])))
            .with(Column::new("damping", "1", "damping ratio of the record spectra and the target", per_row(SELECTION_DAMPING)))
            .with(Column::new("tolerance", "1", "acceptance tolerance on the relative MSE", ColumnData::F64(vec![s.tolerance; n])))
            .with(Column::new("within_tolerance", "", "selection_mse <= tolerance", ColumnData::Bool(vec![self.selection.within_tolerance; n])))
            .with(Column::new("period_min", "s", "lower bound of the matching period range", ColumnData::F64(vec![s.period_min; n])))
            .with(Column::new("period_max", "s", "upper bound of the matching period range", ColumnData::F64(vec![s.period_max; n])))
            .with(Column::new("search", "", "search used: exhaustive, multistart+swap or greedy+swap", ColumnData::Str(vec![self.search_name().to_owned(); n])))
    }

    /// The `design_report.md` section.
    pub fn report_section(&self) -> String {
        let s = &self.settings;
        let sel = &self.selection;
        let mut r = String::from("\n## Record selection (thesis §7.5)\n\n");
        r.push_str(&format!(
            "{} of {} candidate records (the horizontal acceleration components of the catalogue's thesis set among the shipped records), \
             unscaled, whose mean 2 %-damped spectral displacement best matches the site's EN 1998-1 displacement spectrum \
             S_De(T, 2 %) = S_e(T, 2 %)·(T/2π)² over \
             {} ≤ T ≤ {} s ({} of {} log-spaced periods {}–{} s used). Criterion: relative MSE = (1/N) Σ_j ((S̄_d,j − S_De,j)/S_De,j)².\n\n",
            s.k,
            self.candidates.len(),
            format_number(s.period_min),
            format_number(s.period_max),
            self.periods.iter().filter(|t| **t >= s.period_min && **t <= s.period_max).count(),
            self.periods.len(),
            SELECTION_PERIOD_MIN,
            SELECTION_PERIOD_MAX,
        ));
        r.push_str(&format!(
            "Relative MSE = **{:.5}** ({:.2} %), tolerance {} → **{}**. Search: {} ({} evaluations): {}.\n\n",
            sel.mean_squared_error,
            100.0 * sel.mean_squared_error,
            format_number(s.tolerance),
            if sel.within_tolerance { "within tolerance" } else { "NOT within tolerance" },
            self.search_name(),
            sel.evaluations,
            self.optimality_statement()
        ));
        r.push_str("| record | RSN | earthquake | station | component | own relative MSE [1] |\n|---|---|---|---|---|---|\n");
        for &i in &sel.records {
            if let Some(c) = self.candidates.get(i) {
                r.push_str(&format!(
                    "| {} | {} | {} | {} | {} | {} |\n",
                    c.record_id,
                    c.rsn,
                    c.earthquake,
                    c.station,
                    c.component,
                    format_number(relative_mse(&c.spectrum_m, &self.target_m, &self.periods, s.period_min, s.period_max))
                ));
            }
        }
        r.push_str(&format!("\nEvery candidate with its own MSE: `{SELECTION_TABLE}.parquet`.\n"));
        r
    }

    /// One-line summary.
    pub fn summary_line(&self) -> String {
        let ids: Vec<&str> = self.chosen().iter().map(|c| c.record_id.as_str()).collect();
        format!(
            "record selection: {} of {} records, relative MSE {:.5} ({} tolerance {}), {} (gap <= {:.5}), {}-{} s: {}",
            self.settings.k,
            self.candidates.len(),
            self.selection.mean_squared_error,
            if self.selection.within_tolerance { "within" } else { "NOT within" },
            self.settings.tolerance,
            self.search_name(),
            self.selection.optimality_gap,
            self.settings.period_min,
            self.settings.period_max,
            ids.join(", ")
        )
    }
}

/// The periods of the selection's spectra: 100 log-spaced, 0.02–5 s.
pub fn selection_periods() -> anyhow::Result<Vec<f64>> {
    Ok(rockfrag_ims::log_spaced_periods(SELECTION_PERIOD_MIN, SELECTION_PERIOD_MAX, SELECTION_PERIOD_COUNT)?)
}

/// Target S_De(T_j, 2 %) [m] of the building's site (EN 1998-1 §3.2.2.2 eq 3.2–3.7, the site's
/// damping correction — thesis eq 7.12 by default — and a_g = PGA·g with the building's g, as in
/// the design itself).
pub fn target_spectrum_m(spec: &BuildingSpec, periods: &[f64]) -> anyhow::Result<Vec<f64>> {
    let site = &spec.site;
    let spectrum = ElasticSpectrum::new(site.peak_ground_acceleration_g * spec.loads.g_m_s2, site.ground_type, site.spectrum_type, site.damping_correction)
        .with_context(|| format!("{}: site spectrum", spec.name))?;
    periods.iter().map(|&t| Ok(spectrum.displacement(t, SELECTION_DAMPING)?)).collect()
}

/// S_d(T_j, 2 %) [m] of a record on `periods` (exact Nigam–Jennings SDOF of rockfrag-ims).
pub fn record_spectrum_m(record: &rockfrag_records::Record, periods: &[f64]) -> anyhow::Result<Vec<f64>> {
    let settings = rockfrag_ims::SpectrumSettings::new(periods.to_vec(), SELECTION_DAMPING)?;
    let motion = rockfrag_ims::GroundMotion::new(&record.values, record.dt)?;
    Ok(rockfrag_ims::response_spectrum(&motion, &settings).sd)
}

/// Select `settings.k` of `candidates` (their `spectrum_m` filled on [`selection_periods`]) for
/// the building's target (thesis §7.5).
pub fn select_among(spec: &BuildingSpec, settings: &SelectionSettings, candidates: Vec<SelectionCandidate>) -> anyhow::Result<RecordSelection> {
    let periods = selection_periods()?;
    let target_m = target_spectrum_m(spec, &periods)?;
    let spectra: Vec<Vec<f64>> = candidates.iter().map(|c| c.spectrum_m.clone()).collect();
    let selection = rockfrag_design::select_records(&spectra, &periods, &target_m, settings)?;
    Ok(RecordSelection { settings: *settings, periods, target_m, candidates, selection })
}

/// The candidate records: shipped acceleration files, matched to the catalogue, kept when in
/// the thesis set and horizontal (same rules as a study with `thesis_set_only = true`,
/// `components = "horizontal"`), in record-id order, parsed.
fn candidate_records() -> anyhow::Result<Vec<(SelectionCandidate, rockfrag_records::Record)>> {
    let catalogue = rockfrag_catalogue::Catalogue::shipped()?;
    let filter = rockfrag_catalogue::Selection { thesis_set_only: true, ..Default::default() };
    let inputs = crate::inputs::load_inputs(&[rockfrag_catalogue::shipped_records_dir()])?;
    let parsed: Vec<Option<(SelectionCandidate, rockfrag_records::Record)>> = inputs
        .par_iter()
        .map(|input| -> anyhow::Result<_> {
            if input.file.quantity != rockfrag_records::Quantity::Acceleration {
                return Ok(None);
            }
            let record = input.record().with_context(|| format!("{}: shipped record is invalid", input.file.path.display()))?;
            let h = &record.header;
            let matched = catalogue.match_station(input.file.rsn_from_name, h.station.as_deref(), h.date.as_deref());
            let entry = matched.rsn().and_then(|r| catalogue.get(r));
            let orientation = rockfrag_catalogue::orientation_of(h.component.as_deref(), &input.file.record_id);
            match entry {
                Some(e) if filter.accepts(Some(e.rsn), Some(e.in_thesis_set), orientation) => Ok(Some((
                    SelectionCandidate {
                        record_id: input.file.record_id.clone(),
                        rsn: e.rsn,
                        earthquake: e.earthquake.clone(),
                        station: e.station.clone(),
                        component: h.component.clone().unwrap_or_default(),
                        spectrum_m: Vec::new(),
                    },
                    record.clone(),
                ))),
                _ => Ok(None),
            }
        })
        .collect::<anyhow::Result<_>>()?;
    Ok(parsed.into_iter().flatten().collect())
}

/// Select `settings.k` shipped records for the building (thesis §7.5): target spectrum, 2 %
/// displacement spectra of every candidate (in parallel, results in record-id order), then
/// [`rockfrag_design::select_records`]. Fails before any spectrum is computed when k exceeds
/// the number of candidates.
pub fn select_for_building(spec: &BuildingSpec, settings: &SelectionSettings) -> anyhow::Result<RecordSelection> {
    let periods = selection_periods()?;
    target_spectrum_m(spec, &periods)?;
    let records = candidate_records()?;
    if settings.k > records.len() {
        bail!(
            "--select-records {}: only {} candidate records (horizontal acceleration components of the thesis set among the shipped records)",
            settings.k,
            records.len()
        );
    }
    let candidates: Vec<SelectionCandidate> = records
        .into_par_iter()
        .map(|(mut c, r)| -> anyhow::Result<SelectionCandidate> {
            c.spectrum_m = record_spectrum_m(&r, &periods).with_context(|| format!("{}: spectrum", c.record_id))?;
            Ok(c)
        })
        .collect::<anyhow::Result<_>>()?;
    select_among(spec, settings, candidates)
}

/// Write the outputs into `out` (created if needed); returns the files written.
pub fn write_outputs(outputs: &DesignOutputs, out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create the output folder", out.display()))?;
    let mut written = Vec::new();
    for t in &outputs.tables {
        let path = out.join(format!("{}.parquet", t.name));
        rockfrag_outputs::write_table(t, &path)?;
        written.push(path);
    }
    for (name, text) in [("design_report.md", &outputs.report), ("archetype.toml", &outputs.archetype_toml)] {
        let path = out.join(name);
        rockfrag_outputs::write_atomic(&path, text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

fn unit_of(unit: &str, numeric: bool) -> String {
    match (unit, numeric) {
        (_, false) => String::new(),
        ("-", true) | ("", true) => "1".to_owned(),
        (u, true) => u.to_owned(),
    }
}

/// A design table as an outputs [`Table`] named `design_<name>` (dimensionless `-` → `1`).
pub fn table_of(t: &DesignTable) -> Table {
    let mut table = Table::new(&format!("design_{}", t.name));
    for c in &t.columns {
        let (data, numeric) = match &c.values {
            ColumnValues::Numbers(v) => (ColumnData::F64(v.clone()), true),
            ColumnValues::Text(v) => (ColumnData::Str(v.clone()), false),
        };
        table = table.with(Column::new(&c.name, &unit_of(&c.unit, numeric), &format!("{} ({})", c.name.replace('_', " "), t.name), data));
    }
    table
}

fn cell(v: &ColumnValues, i: usize) -> String {
    match v {
        ColumnValues::Numbers(x) => format_number(x[i]),
        ColumnValues::Text(x) => x[i].clone(),
    }
}

fn format_number(x: f64) -> String {
    if x == 0.0 || x == x.trunc() && x.abs() < 1e9 {
        format!("{x}")
    } else if x.abs() >= 1e-3 && x.abs() < 1e6 {
        format!("{:.6}", x).trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        format!("{x:.4e}")
    }
}

fn rows(t: &DesignTable) -> usize {
    t.columns.first().map(|c| match &c.values {
        ColumnValues::Numbers(v) => v.len(),
        ColumnValues::Text(v) => v.len(),
    }).unwrap_or(0)
}

/// The markdown report: convergence, checks, every table with its units.
pub fn report_markdown(d: &WallDesign, tables: &[DesignTable]) -> String {
    let mut s = String::new();
    s.push_str(&format!("# Design of `{}`\n\n{}\n\n", d.name, d.description));
    s.push_str("Direct displacement-based design (thesis §7.2–7.8) by `rockfrag design`.\n\n");
    let spec = &d.spec;
    s.push_str(&format!(
        "Target roof drift θ_d = {} · PGA {} g, ground type {:?}, spectrum {:?} · {} storeys of {} m.\n\n",
        spec.performance.roof_drift, spec.site.peak_ground_acceleration_g, spec.site.ground_type, spec.site.spectrum_type, spec.geometry.storeys, spec.geometry.storey_height_m
    ));
    s.push_str("## Convergence\n\n");
    let c = &d.convergence;
    s.push_str(&format!(
        "Fixed point of k_el and ξ_eq (steps 3–9): **{}** after {} iterations (last |Δk_el| = {:.3e}, |Δξ_eq| = {:.3e}).\n\n",
        if c.converged { "converged" } else { "NOT converged" },
        c.iterations,
        c.k_el_change,
        c.damping_change
    ));
    if c.discrete_choices_frozen {
        s.push_str("The automatic cable count and dissipater fuse length cycled between neighbouring choices; they were frozen at the larger one.\n\n");
    }
    s.push_str(&format!(
        "Yield (eq 7.9): θ_y = {} rad at first dissipater yield, footing θ_f = {} rad, wall Δ_w,e = {} m at H_e ({:?}); Δ_y = {} m, μ = {}, yield roof drift {}.\n\n",
        format_number(d.sdof.yield_rotation),
        format_number(d.sdof.foundation_rotation),
        format_number(d.sdof.wall_elastic_deformation),
        d.spec.performance.wall_deformation,
        format_number(d.sdof.yield_displacement),
        format_number(d.sdof.ductility),
        format_number(d.sdof.yield_roof_drift)
    ));
    s.push_str("## Checks at θ_imp with the provided reinforcement\n\n| check | value | limit | |\n|---|---|---|---|\n");
    let k = &d.checks;
    for (name, (v, l)) in [
        ("tendon stress T_pt/(A_pt f_y,pt)", k.tendon_stress_ratio),
        ("timber service stress (T_pt,0 + N)/(A_w f_y,t)", k.timber_service_stress_ratio),
        ("dissipater strain ε_s", k.dissipater_strain),
        ("timber strain ε_c/ε_y,t", k.timber_strain_ratio),
    ] {
        s.push_str(&format!("| {name} | {} | {} | {} |\n", format_number(v), format_number(l), if v <= l { "ok" } else { "**exceeded**" }));
    }
    s.push('\n');
    match k.violation() {
        Some(v) => s.push_str(&format!("First violated limit: {v}.\n\n")),
        None => s.push_str("All limits met.\n\n"),
    }
    s.push_str("## Tables\n\nUnits in brackets; `1` = dimensionless.\n\n");
    for t in tables {
        s.push_str(&format!("### {}\n\n", t.name));
        let n = rows(t);
        let unit = |c: &rockfrag_design::DesignColumn| unit_of(&c.unit, matches!(c.values, ColumnValues::Numbers(_)));
        if n == 1 {
            s.push_str("| quantity | value | unit |\n|---|---|---|\n");
            for c in &t.columns {
                s.push_str(&format!("| {} | {} | {} |\n", c.name, cell(&c.values, 0), unit(c)));
            }
        } else if n == 0 {
            s.push_str("(no rows)\n");
        } else {
            let head: Vec<String> = t.columns.iter().map(|c| match unit(c).as_str() { "" => c.name.clone(), u => format!("{} [{u}]", c.name) }).collect();
            s.push_str(&format!("| {} |\n|{}\n", head.join(" | "), "---|".repeat(head.len())));
            for i in 0..n {
                let cells: Vec<String> = t.columns.iter().map(|c| cell(&c.values, i)).collect();
                s.push_str(&format!("| {} |\n", cells.join(" | ")));
            }
        }
        s.push('\n');
    }
    s.push_str("## Fibre-model archetype\n\n`archetype.toml` (this folder): the designed wall for `rockfrag pushover --archetype` and `[fibre_wall]` cases; configurations: ");
    let names: Vec<String> = std::iter::once("bare".to_owned()).chain(spec.inerter.configurations.iter().map(|c| c.name.clone())).collect();
    s.push_str(&names.join(", "));
    s.push_str(".\n");
    s
}
