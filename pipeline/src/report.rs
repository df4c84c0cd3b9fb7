//! `report.html`: one self-contained page of a finished run folder (issue 13 §4), written at the
//! end of `rockfrag run` and by `rockfrag report OUT`.
//!
//! The page is built from the folder alone — `manifest.json` (the study: name, SHA-256, code
//! version, inputs, stages, resolved parameters), `summary.md` (fragility medians, the
//! comparison with the thesis' published values, the findings), the tables of [`REPORT_TABLES`]
//! that the manifest lists (first [`MAX_ROWS`] rows each, the page says when a table is longer and
//! names its Parquet file) and every plot under `plots/` (the SVG, or the PNG when there is no
//! SVG) — and rendered by [`rockfrag_outputs::report::render_report`]: deterministic bytes, no
//! network, written atomically and only when its bytes change.
use anyhow::Context;
use rockfrag_outputs::report::{PlotGroup, PlotImage, Report, ReportPlot, ReportTable};
use rockfrag_outputs::RunManifest;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The tables the report shows, in display order (when the run wrote them): the statistics, then
/// the wall studies, then the record set.
pub const REPORT_TABLES: &[&str] = &[
    "fragilities",
    "fragility_comparison",
    "demand_models",
    "hazard_results",
    "annual_losses",
    "demand_hazard",
    "vulnerability",
    "ida_capacities",
    "msa_stripes",
    "wall_selection",
    "wall_profiles",
    "records",
    "rejected_records",
    "missing_records",
];

/// Rows shown per table (the full table is in its Parquet file).
pub const MAX_ROWS: usize = 200;

/// Plot groups by file-name prefix (see `plots.rs`), in display order.
const PLOT_GROUPS: &[(&str, &str)] = &[
    ("fragility_", "Fragility curves"),
    ("comparison_", "Fragility methods compared"),
    ("cloud_", "Cloud analyses"),
    ("ida_", "IDA curves"),
    ("profile_", "Wall profiles"),
    ("flexible_", "Flexible rocking oscillator spectra"),
];

/// The `<title>` text of an SVG (XML entities of the five predefined kinds decoded).
fn svg_title(svg: &str) -> Option<String> {
    let start = svg.find("<title>")? + "<title>".len();
    let end = start + svg[start..].find("</title>")?;
    let t = svg[start..end].replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'").replace("&amp;", "&");
    Some(t)
}

/// The plots of `<out>/plots`, grouped: per file stem the SVG, or else the PNG; file-name order.
fn plot_groups(out: &Path) -> anyhow::Result<Vec<PlotGroup>> {
    let dir = out.join("plots");
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut stems: BTreeMap<String, (bool, bool)> = BTreeMap::new();
    for entry in std::fs::read_dir(&dir).with_context(|| format!("reading {}", dir.display()))? {
        let name = entry?.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') {
            continue; // temporary files of atomic writes
        }
        if let Some(stem) = name.strip_suffix(".svg") {
            stems.entry(stem.to_owned()).or_default().0 = true;
        } else if let Some(stem) = name.strip_suffix(".png") {
            stems.entry(stem.to_owned()).or_default().1 = true;
        }
    }
    let mut groups: Vec<PlotGroup> = PLOT_GROUPS.iter().map(|(_, t)| PlotGroup { title: (*t).to_owned(), plots: Vec::new() }).collect();
    groups.push(PlotGroup { title: "Other plots".to_owned(), plots: Vec::new() });
    for (stem, (svg, _png)) in stems {
        let (file, image, title) = if svg {
            let file = format!("{stem}.svg");
            let text = std::fs::read_to_string(dir.join(&file)).with_context(|| format!("reading {}", dir.join(&file).display()))?;
            let title = svg_title(&text).unwrap_or_else(|| stem.clone());
            (file, PlotImage::Svg(text), title)
        } else {
            let file = format!("{stem}.png");
            let bytes = std::fs::read(dir.join(&file)).with_context(|| format!("reading {}", dir.join(&file).display()))?;
            (file, PlotImage::Png(bytes), stem.clone())
        };
        let k = PLOT_GROUPS.iter().position(|(p, _)| stem.starts_with(p)).unwrap_or(PLOT_GROUPS.len());
        groups[k].plots.push(ReportPlot { file: format!("plots/{file}"), title, image });
    }
    groups.retain(|g| !g.plots.is_empty());
    Ok(groups)
}

/// The report of the run folder `out` (which must hold a `manifest.json`).
pub fn build_report(out: &Path) -> anyhow::Result<Report> {
    let manifest_path = out.join("manifest.json");
    let manifest = RunManifest::read(&manifest_path).with_context(|| format!("{} is not a finished rockfrag run folder (no readable manifest.json)", out.display()))?;
    let mut by_status: BTreeMap<&str, usize> = BTreeMap::new();
    for i in &manifest.inputs {
        *by_status.entry(i.status.as_str()).or_default() += 1;
    }
    let inputs = by_status.iter().map(|(s, n)| format!("{n} {s}")).collect::<Vec<_>>().join(", ");
    let study = vec![
        ("study".to_owned(), manifest.study.clone()),
        ("study file SHA-256".to_owned(), manifest.study_sha256.clone()),
        ("rockfrag version".to_owned(), manifest.rockfrag_version.clone()),
        ("record files".to_owned(), format!("{} ({inputs})", manifest.inputs.len())),
        ("stages".to_owned(), manifest.stages.iter().map(|s| s.name.as_str()).collect::<Vec<_>>().join(", ")),
        ("tables".to_owned(), format!("{} Parquet files (units in each column's metadata; outputs/README.md)", manifest.tables.len())),
    ];
    let study_details = serde_json::to_string_pretty(&manifest.parameters).ok();
    let summary_path = out.join("summary.md");
    let summary_markdown = if summary_path.is_file() {
        Some(std::fs::read_to_string(&summary_path).with_context(|| format!("reading {}", summary_path.display()))?)
    } else {
        None
    };
    let mut tables = Vec::new();
    for name in REPORT_TABLES {
        let file = format!("{name}.parquet");
        if !manifest.tables.iter().any(|t| t.file == file) {
            continue;
        }
        let path = out.join(&file);
        let table = rockfrag_outputs::read_table(&path).with_context(|| format!("reading {}", path.display()))?;
        if table.num_rows() == 0 && (*name == "rejected_records" || *name == "missing_records") {
            continue;
        }
        tables.push(ReportTable::from_table(&table, &file, MAX_ROWS));
    }
    Ok(Report {
        title: format!("rockfrag report: study {}", manifest.study),
        study,
        study_details,
        summary_markdown,
        tables,
        plots: plot_groups(out)?,
    })
}

/// Write `<out>/report.html` (atomically, only when its bytes change); returns its path.
pub fn write_report(out: &Path) -> anyhow::Result<PathBuf> {
    let html = rockfrag_outputs::report::render_report(&build_report(out)?);
    let path = out.join("report.html");
    crate::plots::write_if_changed(&path, html.as_bytes())?;
    Ok(path)
}
