//! `outputs/README.md` documents every table exactly as the builders make it: each column (the
//! dynamic `t_uni_<name>_s` / `sa_<name>_g` ones as patterns) with its type and unit, nothing
//! documented that the builders do not produce, and every `manifest.json` field. Every column
//! carries `unit` and `description` metadata in the written file, and every float column a
//! non-empty unit.
//!
//! Tolerance: none — exact string comparison. Reference values: the builders of
//! `rockfrag_outputs::tables` (one threshold and one period column; `responses` and `history`
//! built empty, as their schema does not depend on the rows) and the README's markdown
//! tables (`| column | type | unit | description |`, `—` for an empty unit).
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use rockfrag_outputs::tables::intensity_measures::{intensity_measures_table, ImRow, ImValues, PeriodColumn, ThresholdColumn};
use rockfrag_outputs::tables::records::{records_table, CatalogueFields, RecordRow};
use rockfrag_outputs::tables::history::{history_table, HistoryColumns};
use rockfrag_outputs::tables::rejected::{rejected_table, RejectedRow};
use rockfrag_outputs::tables::responses::responses_table;
use rockfrag_outputs::tables::spectra::{spectra_table, SpectrumRow};
use rockfrag_outputs::{write_table, ColumnData, InputEntry, RunManifest, StageEntry, Table, TableEntry, DESCRIPTION_KEY, UNIT_KEY};
use std::collections::{BTreeMap, BTreeSet};

const THRESHOLD_NAME: &str = "block_alpha10";
const PERIOD_NAME: &str = "t1p0";

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).expect("outputs/README.md")
}

/// Split a markdown table row into trimmed cells (`\|` is a literal bar inside a cell).
fn cells(row: &str) -> Vec<String> {
    let inner = row.trim().trim_start_matches('|').trim_end_matches('|');
    let mut out = vec![String::new()];
    let mut chars = inner.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                out.last_mut().unwrap().push('|');
                chars.next();
            }
            '|' => out.push(String::new()),
            c => out.last_mut().unwrap().push(c),
        }
    }
    out.into_iter().map(|c| c.trim().to_owned()).collect()
}

/// Documented rows (column → (type, unit)) of the section whose heading is `` ## `<file>` ``.
fn documented(readme: &str, file: &str) -> BTreeMap<String, (String, String)> {
    let heading = format!("## `{file}`");
    let mut rows = BTreeMap::new();
    let mut inside = false;
    for line in readme.lines() {
        if line.starts_with("## ") {
            inside = line.trim() == heading;
            continue;
        }
        if inside && line.trim_start().starts_with("| `") {
            let c = cells(line);
            assert!(c.len() >= 4, "{file}: row with fewer than 4 cells: {line}");
            let name = c[0].trim_matches('`').to_owned();
            let unit = if c[2] == "—" { String::new() } else { c[2].trim_matches('`').to_owned() };
            assert!(!c[3].is_empty(), "{file}: `{name}` has no description");
            assert!(rows.insert(name.clone(), (c[1].clone(), unit)).is_none(), "{file}: `{name}` documented twice");
        }
    }
    assert!(!rows.is_empty(), "README has no column table under {heading}");
    rows
}

fn type_name(data: &ColumnData) -> &'static str {
    match data {
        ColumnData::F64(_) => "float64",
        ColumnData::OptF64(_) => "float64?",
        ColumnData::OptI64(_) => "int64?",
        ColumnData::U64(_) => "uint64",
        ColumnData::Str(_) => "string",
        ColumnData::OptStr(_) => "string?",
        ColumnData::Bool(_) => "bool",
        ColumnData::OptBool(_) => "bool?",
    }
}

/// The documented name a column answers to: itself, or `t_uni_<name>_s` / `sa_<name>_g` when it
/// is the dynamic column built from the test's threshold / period.
fn documented_name(column: &str) -> String {
    if column == format!("t_uni_{THRESHOLD_NAME}_s") {
        "t_uni_<name>_s".to_owned()
    } else if column == format!("sa_{PERIOD_NAME}_g") {
        "sa_<name>_g".to_owned()
    } else {
        column.to_owned()
    }
}

fn tables() -> Vec<Table> {
    let record = RecordRow {
        record_id: "RSN1063_NORTHR_RRS228".into(),
        file: "RSN1063_NORTHR_RRS228.AT2.gz".into(),
        file_sha256: "00".repeat(32),
        quantity: "acceleration".into(),
        dialect: "NgaWest2".into(),
        rsn: Some(1063),
        event: Some("Northridge-01".into()),
        date: Some("1/17/1994".into()),
        station: Some("Rinaldi Receiving Sta".into()),
        component: Some("228".into()),
        orientation: "H".into(),
        dt_s: 0.01,
        npts: 1991,
        duration_s: 19.9,
        catalogue: Some(CatalogueFields { in_thesis_set: true, ..CatalogueFields::default() }),
        scale_factor_applied: 1.0,
        peer: Some(rockfrag_outputs::tables::records::PeerReportFields::default()),
    };
    let im = ImRow {
        record_id: "RSN1063_NORTHR_RRS228".into(),
        values: ImValues {
            pga_g: 0.87,
            pgv_m_s: 1.48,
            pgd_m: 0.42,
            arias_m_s: 7.5,
            cav_m_s: 17.8,
            d5_95_s: 6.0,
            t_uni_s: vec![2.9],
            sa_g: vec![1.8],
        },
    };
    let spectrum = SpectrumRow { record_id: "X".into(), damping: 0.05, period_s: 1.0, sa_g: 1.8, sd_m: 0.45, psv_m_s: 2.8 };
    vec![
        records_table(&[record]),
        intensity_measures_table(
            &[im],
            &[ThresholdColumn { name: THRESHOLD_NAME.into(), threshold_g: 0.176 }],
            &[PeriodColumn { name: PERIOD_NAME.into(), period_s: 1.0, damping: 0.05 }],
        ),
        spectra_table(&[spectrum]),
        rejected_table(&[RejectedRow { file: "bad.AT2".into(), line: Some(4), reason: "bad DT".into() }]),
        rockfrag_outputs::tables::missing_records::missing_records_table(&[]),
        // built empty: the schema does not depend on the rows
        responses_table(&[]),
        history_table(&HistoryColumns::default()),
        rockfrag_outputs::tables::sweep::sweep_table(&[]),
        rockfrag_outputs::tables::demand_models::demand_models_table(&[]),
        rockfrag_outputs::tables::fragilities::fragilities_table(&[]),
        rockfrag_outputs::tables::ida_points::ida_points_table(&[]),
        rockfrag_outputs::tables::ida_capacities::ida_capacities_table(&[]),
        rockfrag_outputs::tables::msa_stripes::msa_stripes_table(&[]),
        rockfrag_outputs::tables::stripe_demands::stripe_demands_table(&[]),
        rockfrag_outputs::tables::fragility_comparison::fragility_comparison_table(&[]),
        rockfrag_outputs::tables::vulnerability::vulnerability_table(&[]),
        rockfrag_outputs::tables::hazard_results::hazard_results_table(&[]),
        rockfrag_outputs::tables::demand_hazard::demand_hazard_table(&[]),
        rockfrag_outputs::tables::hazard_results::annual_losses_table(&[]),
        rockfrag_outputs::tables::wall_responses::wall_responses_table(&[]),
        rockfrag_outputs::tables::wall_responses::wall_storey_peaks_table(&[]),
        rockfrag_outputs::tables::flexible_responses::flexible_responses_table(&[]),
        rockfrag_outputs::tables::wall_profiles::wall_selection_table(&[]),
        rockfrag_outputs::tables::wall_profiles::wall_profile_records_table(&[]),
        rockfrag_outputs::tables::wall_profiles::wall_profiles_table(&[]),
    ]
}

#[test]
fn every_table_column_type_and_unit_is_documented() {
    // Tolerance: exact. Reference: builders vs README tables, both directions.
    let readme = readme();
    let built = tables();
    let names: Vec<&str> = built.iter().map(|t| t.name.as_str()).collect();
    assert_eq!(names, ["records", "intensity_measures", "spectra", "rejected_records", "missing_records", "responses", "history", "sweep", "demand_models", "fragilities", "ida_points", "ida_capacities", "msa_stripes", "stripe_demands", "fragility_comparison", "vulnerability", "hazard_results", "demand_hazard", "annual_losses", "wall_responses", "wall_storey_peaks", "flexible_responses", "wall_selection", "wall_profile_records", "wall_profiles"]);
    for table in &built {
        let file = format!("{}.parquet", table.name);
        let docs = documented(&readme, &file);
        let mut seen = BTreeSet::new();
        for c in &table.columns {
            let doc_name = documented_name(&c.name);
            let Some((doc_type, doc_unit)) = docs.get(&doc_name) else {
                panic!("{file}: column `{}` is not documented in outputs/README.md", c.name)
            };
            assert_eq!(doc_type, type_name(&c.data), "{file}: type of `{}`", c.name);
            assert_eq!(doc_unit, &c.unit, "{file}: unit of `{}`", c.name);
            seen.insert(doc_name);
        }
        let stale: Vec<_> = docs.keys().filter(|k| !seen.contains(*k)).collect();
        assert!(stale.is_empty(), "{file}: documented but not built: {stale:?}");
    }
    // the dynamic columns really exist under the documented pattern
    let ims = &built[1];
    assert!(ims.column(&format!("t_uni_{THRESHOLD_NAME}_s")).is_some());
    assert!(ims.column(&format!("sa_{PERIOD_NAME}_g")).is_some());
}

#[test]
fn every_written_column_carries_unit_and_description_metadata() {
    // Tolerance: exact. Reference: the Arrow schema read back from each written file by the
    // Parquet crate's own Arrow reader (not `read_table`, which defaults missing keys to "").
    let dir = tempfile::tempdir().unwrap();
    for table in tables() {
        let path = dir.path().join(format!("{}.parquet", table.name));
        write_table(&table, &path).unwrap();
        let builder = ParquetRecordBatchReaderBuilder::try_new(std::fs::File::open(&path).unwrap()).unwrap();
        let schema = builder.schema();
        assert_eq!(schema.fields().len(), table.columns.len());
        for field in schema.fields() {
            let meta = field.metadata();
            let unit = meta.get(UNIT_KEY).unwrap_or_else(|| panic!("{}: `{}` has no unit metadata", table.name, field.name()));
            let description = meta.get(DESCRIPTION_KEY).unwrap_or_else(|| panic!("{}: `{}` has no description", table.name, field.name()));
            assert!(!description.is_empty(), "{}: `{}` has an empty description", table.name, field.name());
            if *field.data_type() == arrow_schema::DataType::Float64 {
                assert!(!unit.is_empty(), "{}: float column `{}` has no unit", table.name, field.name());
            }
            if field.name().ends_with("_id") || field.name() == "record_id" {
                assert!(unit.is_empty(), "{}: id `{}` has a unit", table.name, field.name());
            }
        }
    }
}

fn json_type(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::String(_) => "string",
        serde_json::Value::Number(n) if n.is_u64() || n.is_i64() => "integer",
        serde_json::Value::Number(_) => "number",
        serde_json::Value::Object(_) => "object",
        serde_json::Value::Array(_) => "array",
        serde_json::Value::Bool(_) => "bool",
        serde_json::Value::Null => "null",
    }
}

#[test]
fn every_manifest_field_is_documented() {
    // Tolerance: exact. Reference: the JSON keys of a serialized RunManifest with one entry in
    // each list (nested keys as `list[].key`; `parameters`/`versions` are free-form objects),
    // against the README's manifest table, both directions, with the JSON type.
    let manifest = RunManifest {
        rockfrag_version: "0.1.0".into(),
        study: "s".into(),
        study_sha256: "ab".into(),
        parameters: serde_json::json!({"selection": {}}),
        versions: BTreeMap::from([("rockfrag".to_owned(), "0.1.0".to_owned())]),
        stages: vec![StageEntry { name: "ims".into(), version: 1, key: "k".into(), seconds: Some(1.5) }],
        inputs: vec![InputEntry { file: "a.AT2".into(), sha256: "h".into(), bytes: 10, status: "used".into() }],
        tables: vec![TableEntry { file: "t.parquet".into(), rows: 1, sha256: "h".into(), stage_key: "k".into() }],
    };
    let value = serde_json::to_value(&manifest).unwrap();
    let mut fields = BTreeMap::new();
    for (k, v) in value.as_object().unwrap() {
        fields.insert(k.clone(), json_type(v));
        if let serde_json::Value::Array(items) = v {
            for (ik, iv) in items[0].as_object().unwrap() {
                fields.insert(format!("{k}[].{ik}"), json_type(iv));
            }
        }
    }
    let docs = documented(&readme(), "manifest.json");
    for (name, ty) in &fields {
        let (doc_type, _) = docs.get(name).unwrap_or_else(|| panic!("manifest field `{name}` is not documented"));
        assert_eq!(doc_type, ty, "manifest field `{name}`");
    }
    let stale: Vec<_> = docs.keys().filter(|k| !fields.contains_key(*k)).collect();
    assert!(stale.is_empty(), "manifest: documented but not serialized: {stale:?}");
}

#[test]
fn every_table_defined_in_the_crate_has_a_readme_section() {
    // Tolerance: exact. Reference: every `Table::new("<name>")` in outputs/src/tables/*.rs (so a
    // table added later cannot stay undocumented) against the README's `` ## `<name>.parquet` ``
    // headings. Column-level checks for new tables belong in the test above.
    let readme = readme();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/tables");
    let mut names = BTreeSet::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let source = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        for piece in source.split("Table::new(\"").skip(1) {
            names.insert(piece.split('"').next().unwrap().to_owned());
        }
    }
    for known in ["records", "intensity_measures", "spectra", "rejected_records"] {
        assert!(names.contains(known), "Table::new(\"{known}\") not found in src/tables");
    }
    let undocumented: Vec<_> =
        names.iter().filter(|n| !readme.lines().any(|l| l.trim() == format!("## `{n}.parquet`"))).collect();
    assert!(undocumented.is_empty(), "tables without a section in outputs/README.md: {undocumented:?}");
}
