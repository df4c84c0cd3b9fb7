//! Every shipped record file matches the RSN its provenance manifest gives, the 5 old-dialect
//! Chi-Chi files match by header (station + year), `orientation_of` agrees with the manifest's
//! H/V, and the coverage of the shipped set agrees with counts made from the manifest.
//!
//! Tolerance: none — exact RSNs, orientations and counts. Reference values:
//! `catalogue/data/shipped_records_manifest.csv` (columns `file`, `rsn`, `component_azimuth_deg`,
//! `orientation`, `quantity`) and `pulse_like_records.csv`, both read with the test's own CSV
//! reader; headers read with `rockfrag_records::read_file`.
mod common;
use rockfrag_catalogue::{discover, orientation_of, shipped_records_dir, Catalogue, FoundRecord, MatchOutcome, Orientation};
use std::collections::{BTreeMap, BTreeSet};

const OLD_DIALECT: [&str; 5] = ["NST-N", "TCU014-N", "TCU094-N", "TCU096-N", "WGK-N"];

/// Rows of the manifest whose `orientation` column is wrong: RSN 615's Downey (`A-DWN`) station
/// components 180° and 270° are horizontal (their `component_azimuth_deg` is 180/270 and their
/// header component `180`/`270`); the manifest's V came from reading the station code `DWN` as
/// "down". Everything else in the manifest is taken as truth.
const MANIFEST_ORIENTATION_ERRATA: [(&str, &str); 2] =
    [("RSN615_WHITTIER.A_A-DWN180.AT2", "H"), ("RSN615_WHITTIER.A_A-DWN270.AT2", "H")];

fn manifest_orientation(row: &BTreeMap<String, String>) -> Orientation {
    let code = MANIFEST_ORIENTATION_ERRATA
        .iter()
        .find(|(f, _)| *f == row["file"])
        .map_or(row["orientation"].as_str(), |(_, o)| o);
    match code {
        "H" => Orientation::Horizontal,
        "V" => Orientation::Vertical,
        other => panic!("{}: orientation {other}", row["file"]),
    }
}

/// One shipped file as the crate sees it.
struct Found {
    /// File name without `.gz` (the manifest's `file`).
    file: String,
    record_id: String,
    outcome: MatchOutcome,
    orientation: Orientation,
    component: Option<String>,
    is_acceleration: bool,
}

struct Shipped {
    manifest: BTreeMap<String, BTreeMap<String, String>>, // by `file`
    found: Vec<Found>,
}

/// The shipped files, read once per test binary (reading all 289 takes about a second).
fn shipped() -> &'static Shipped {
    static SHIPPED: std::sync::OnceLock<Shipped> = std::sync::OnceLock::new();
    SHIPPED.get_or_init(read_shipped)
}

fn read_shipped() -> Shipped {
    let manifest: BTreeMap<String, BTreeMap<String, String>> =
        common::read_csv("shipped_records_manifest.csv").into_iter().map(|r| (r["file"].clone(), r)).collect();
    let catalogue = Catalogue::shipped().unwrap();
    let files = discover(&[shipped_records_dir()]).unwrap();
    let found = files
        .iter()
        .map(|f| {
            let record = rockfrag_records::read_file(&f.path).unwrap();
            let outcome = catalogue.match_record(f.rsn_from_name, Some(&record.header));
            let orientation = orientation_of(record.header.component.as_deref(), &f.record_id);
            Found {
                file: f.file_name.trim_end_matches(".gz").to_owned(),
                record_id: f.record_id.clone(),
                outcome,
                orientation,
                component: record.header.component.clone(),
                is_acceleration: f.quantity == rockfrag_records::Quantity::Acceleration,
            }
        })
        .collect();
    Shipped { manifest, found }
}

#[test]
fn shipped_files_match_their_manifest_rsn_and_orientation() {
    // Tolerance: exact. Reference: manifest `rsn` and `orientation` per file (with the 2 errata
    // above, which are checked against the manifest's own azimuth column).
    let s = shipped();
    assert_eq!(s.found.len(), s.manifest.len(), "every manifest row has a file and vice versa");
    assert_eq!(s.found.len(), 289);
    let mut by_header = BTreeSet::new();
    let mut accelerations = 0;
    for Found { file, record_id: id, outcome, orientation, component, is_acceleration } in &s.found {
        let row = s.manifest.get(file).unwrap_or_else(|| panic!("{file} is not in the manifest"));
        let expected: u32 = row["rsn"].parse().unwrap();
        assert_eq!(outcome.rsn(), Some(expected), "{id}: {outcome:?}");
        if *is_acceleration {
            accelerations += 1;
            assert_eq!(row["quantity"], "acceleration_g", "{id}");
            match outcome {
                MatchOutcome::ByFileName(r) => assert!(id.starts_with(&format!("RSN{r}_")), "{id}"),
                MatchOutcome::ByHeader(_) => {
                    by_header.insert(id.clone());
                }
                other => panic!("{id}: {other:?} (every shipped RSN is catalogued)"),
            }
        }
        assert_eq!(*orientation, manifest_orientation(row), "{id}: component {component:?}");
    }
    assert_eq!(accelerations, 283);
    assert_eq!(by_header, OLD_DIALECT.iter().map(|s| s.to_string()).collect::<BTreeSet<_>>());
    for (file, _) in MANIFEST_ORIENTATION_ERRATA {
        let row = &s.manifest[file];
        assert_eq!(row["orientation"], "V", "erratum no longer needed for {file}");
        assert!(row["component_azimuth_deg"].parse::<f64>().is_ok(), "{file}: a horizontal azimuth");
    }
}

#[test]
fn old_dialect_files_match_by_header() {
    // Tolerance: exact. Reference: manifest RSNs NST 1402, TCU014 1470, TCU094 1523,
    // TCU096 1525, WGK 1595 (Chi-Chi 1999; the header gives `CHI-CHI 09/20/99, <station>, N (CWB)`).
    let s = shipped();
    for id in OLD_DIALECT {
        let f = s.found.iter().find(|f| f.record_id == id).unwrap();
        let row = &s.manifest[&format!("{id}.AT2")];
        let rsn: u32 = row["rsn"].parse().unwrap();
        assert_eq!(f.outcome, MatchOutcome::ByHeader(rsn), "{id}");
        assert_eq!(f.orientation, Orientation::Horizontal, "{id}");
        assert_eq!(f.orientation, manifest_orientation(row), "{id}");
    }
    let rsns: Vec<u32> = OLD_DIALECT.iter().map(|id| s.found.iter().find(|f| f.record_id == *id).unwrap().outcome.rsn().unwrap()).collect();
    assert_eq!(rsns, [1402, 1470, 1523, 1525, 1595]);
}

#[test]
fn orientation_from_the_record_id_alone_agrees_too() {
    // Tolerance: exact. Reference: manifest orientation (with errata). This is the fallback used
    // when a header has no component, e.g. `TCU076-V`, `RSN1063_NORTHR_RRS-UP`.
    let s = shipped();
    for f in &s.found {
        let expected = manifest_orientation(&s.manifest[&f.file]);
        assert_eq!(orientation_of(None, &f.record_id), expected, "{}", f.record_id);
        assert_eq!(orientation_of(Some("  "), &f.record_id), expected, "{}", f.record_id);
    }
    assert_eq!(orientation_of(Some("HNZ"), "x"), Orientation::Horizontal); // component decides
    assert_eq!(orientation_of(Some("Vert."), "x"), Orientation::Vertical);
    assert_eq!(orientation_of(Some("z"), "x"), Orientation::Vertical);
    assert_eq!(orientation_of(Some("N (CWB)"), "NST-N"), Orientation::Horizontal);
}

#[test]
fn coverage_of_the_shipped_set_agrees_with_the_manifest() {
    // Tolerance: exact. Reference: thesis RSNs from the catalogue CSV (`in_thesis_set = yes`),
    // and per RSN the number of horizontal acceleration files in the manifest: ≥ 2 complete,
    // 1 partial, 0 missing.
    let thesis: BTreeSet<u32> = common::read_csv("pulse_like_records.csv")
        .iter()
        .filter(|r| r["in_thesis_set"] == "yes")
        .map(|r| r["rsn"].parse().unwrap())
        .collect();
    let s = shipped();
    let mut horizontals: BTreeMap<u32, usize> = BTreeMap::new();
    for row in s.manifest.values() {
        if row["quantity"] == "acceleration_g" && manifest_orientation(row) == Orientation::Horizontal {
            *horizontals.entry(row["rsn"].parse().unwrap()).or_default() += 1;
        }
    }
    let count = |n: &dyn Fn(usize) -> bool| -> Vec<u32> {
        thesis.iter().copied().filter(|r| n(horizontals.get(r).copied().unwrap_or(0))).collect()
    };
    let (complete, partial, missing) = (count(&|n| n >= 2), count(&|n| n == 1), count(&|n| n == 0));

    let found: Vec<FoundRecord> = s
        .found
        .iter()
        .filter(|f| f.is_acceleration)
        .map(|f| FoundRecord {
            record_id: f.record_id.clone(),
            rsn: f.outcome.rsn(),
            unmatched_reason: None,
            orientation: f.orientation,
        })
        .collect();
    let coverage = Catalogue::shipped().unwrap().coverage(&found);
    assert_eq!(coverage.thesis_records, 101);
    assert_eq!(coverage.complete.len() + coverage.partial.len() + coverage.missing.len(), 101);
    assert_eq!(coverage.complete, complete);
    assert_eq!(coverage.partial, partial);
    assert_eq!(coverage.missing, missing);
    assert!(coverage.unmatched.is_empty() && coverage.not_catalogued.is_empty(), "{coverage:?}");
    let per_eq: usize = coverage.by_earthquake.values().map(|e| e.complete + e.partial + e.missing).sum();
    assert_eq!(per_eq, 101);
    // other catalogued (non-thesis) RSNs present, from the manifest
    let others: BTreeSet<u32> = s
        .manifest
        .values()
        .filter(|r| r["quantity"] == "acceleration_g")
        .map(|r| r["rsn"].parse().unwrap())
        .filter(|r| !thesis.contains(r))
        .collect();
    assert_eq!(coverage.other_catalogued, others.into_iter().collect::<Vec<_>>());
    println!("shipped coverage: {} complete, {} partial, {} missing", complete.len(), partial.len(), missing.len());
}
