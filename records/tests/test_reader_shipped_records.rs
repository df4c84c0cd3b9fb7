//! Every record shipped in `catalogue/data/records` parses, and agrees with
//! `catalogue/data/shipped_records_manifest.csv` (the per-file facts recorded when the copies were
//! made from PEER's files).
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use rockfrag_records::{read_file, Dialect, Quantity, Record, STANDARD_GRAVITY};

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data")
}

fn records_dir() -> PathBuf {
    data_dir().join("records")
}

/// Minimal CSV reader (RFC 4180 quoting; no newlines inside fields in the manifest).
fn split_csv_line(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    fields.push(cur);
    fields
}

fn manifest() -> Vec<HashMap<String, String>> {
    let text = std::fs::read_to_string(data_dir().join("shipped_records_manifest.csv"))
        .expect("manifest readable");
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let names = split_csv_line(lines.next().expect("manifest has a header row"));
    lines
        .map(|l| {
            let fields = split_csv_line(l);
            assert_eq!(fields.len(), names.len(), "manifest row {l}");
            names.iter().cloned().zip(fields).collect()
        })
        .collect()
}

/// Line 2's component agrees with the manifest's `component` / `component_azimuth_deg` (see the
/// use site for the two manifest conventions).
fn component_agrees(line2: &str, component: &str, azimuth: &str) -> bool {
    if line2 == component {
        return true;
    }
    match azimuth.parse::<u32>() {
        Ok(az) => line2.parse::<u32>() == Ok(az),
        Err(_) => {
            let last = component.rsplit('-').next().unwrap_or_default();
            !line2.is_empty() && last.starts_with(line2) && line2.chars().all(|c| c.is_ascii_alphabetic())
        }
    }
}

fn read_shipped(file: &str) -> Record {
    let path = records_dir().join(format!("{file}.gz"));
    read_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_shipped_file_matches_the_manifest() {
    let rows = manifest();
    // Reference: 289 rows in the manifest, one per shipped file (6 .VT2, 283 .AT2).
    assert_eq!(rows.len(), 289);
    let on_disk = std::fs::read_dir(records_dir())
        .expect("records dir")
        .filter(|e| {
            e.as_ref()
                .map(|e| e.file_name().to_string_lossy().ends_with(".gz"))
                .unwrap_or(false)
        })
        .count();
    assert_eq!(on_disk, rows.len(), "every shipped file has a manifest row");

    for row in &rows {
        let file = &row["file"];
        let rec = read_shipped(file);

        // npts and dt: manifest values, exact (dt to 1e-12 relative: both are the same decimal).
        let npts: usize = row["npts"].parse().expect("npts");
        let dt: f64 = row["dt"].parse().expect("dt");
        assert_eq!(rec.header.npts, npts, "{file}: npts");
        assert_eq!(rec.values.len(), npts, "{file}: number of values");
        assert!(
            (rec.dt - dt).abs() <= 1e-12 * dt,
            "{file}: dt {} vs {dt}",
            rec.dt
        );
        assert_eq!(rec.header.dt, rec.dt);

        let expected_quantity = match row["quantity"].as_str() {
            "acceleration_g" => Quantity::Acceleration,
            "velocity_cm_s" => Quantity::Velocity,
            other => panic!("{file}: unknown manifest quantity {other}"),
        };
        assert_eq!(rec.quantity, expected_quantity, "{file}");

        // Peak |value| in file units (g or cm/s). The manifest prints peak_abs rounded to 5
        // decimal places (e.g. 0.1065346 g -> 0.10653, 0.07834586 g -> 0.07835, 76.07051 cm/s), so
        // the tolerance is half a unit in the 5th decimal: 5e-6 absolute (plus 1e-12 for the
        // SI round trip). A 1e-5 *relative* test would be too strict for the small peaks.
        let peak_file_units = rec.quantity.from_si(rec.peak_abs());
        let peak_manifest: f64 = row["peak_abs"].parse().expect("peak_abs");
        assert!(
            (peak_file_units - peak_manifest).abs() <= 5e-6 + 1e-12,
            "{file}: peak {peak_file_units} vs manifest {peak_manifest}"
        );

        // Dialect from line 1 (manifest column header_line1 is line 1 as shipped).
        assert_eq!(rec.header.title, row["header_line1"].trim(), "{file}");
        let expected_dialect = if row["header_line1"].starts_with("PEER NGA") {
            Dialect::NgaWest2
        } else {
            Dialect::PeerPacificEngineering
        };
        assert_eq!(rec.header.dialect, expected_dialect, "{file}");

        // Component: line 2's component is the manifest's `component` (the first 260 rows), or,
        // in the rows added in issue 10 whose `component` is the file-name code (`LDM064`,
        // `TAB-L1`, `CHY006-W`), the azimuth written without leading zeros (`64` for azimuth
        // `064`) or, without an azimuth, the leading letter(s) of the code's last `-` part.
        let line2 = rec.header.component.as_deref().unwrap_or_else(|| panic!("{file}: no component"));
        assert!(
            component_agrees(line2, &row["component"], &row["component_azimuth_deg"]),
            "{file}: component {line2:?} vs manifest {:?} / azimuth {:?}",
            row["component"],
            row["component_azimuth_deg"]
        );
        assert!(
            rec.header.event.is_some() && rec.header.date.is_some(),
            "{file}"
        );
        assert!(rec.header.station.is_some(), "{file}");
    }
}

#[test]
fn old_dialect_files_are_the_five_expected() {
    // Reference: the brief / manifest: NST-N, TCU014-N, TCU094-N, TCU096-N, WGK-N use the
    // "PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING." header.
    let mut old: Vec<String> = manifest()
        .iter()
        .filter(|r| read_shipped(&r["file"]).header.dialect == Dialect::PeerPacificEngineering)
        .map(|r| r["file"].clone())
        .collect();
    old.sort();
    assert_eq!(
        old,
        [
            "NST-N.AT2",
            "TCU014-N.AT2",
            "TCU094-N.AT2",
            "TCU096-N.AT2",
            "WGK-N.AT2"
        ]
    );
}

#[test]
fn nga_west2_metadata() {
    // Reference: lines 1-4 of RSN1003_NORTHR_STN020.AT2 as shipped (zcat | head -4):
    //   PEER NGA STRONG MOTION DATABASE RECORD
    //   Northridge-01, 1/17/1994, LA - Saturn St, 20
    //   ACCELERATION TIME SERIES IN UNITS OF G
    //   NPTS=   3159, DT=   .0100 SEC,   0 POLE @    30.00000 HZ,  -5 POLE @      .12000
    // first value .6212155E-03 g. Tolerance: exact for strings; 1e-15 relative for the value.
    let rec = read_shipped("RSN1003_NORTHR_STN020.AT2");
    let h = &rec.header;
    assert_eq!(h.dialect, Dialect::NgaWest2);
    assert_eq!(h.title, "PEER NGA STRONG MOTION DATABASE RECORD");
    assert_eq!(h.line2, "Northridge-01, 1/17/1994, LA - Saturn St, 20");
    assert_eq!(h.event.as_deref(), Some("Northridge-01"));
    assert_eq!(h.date.as_deref(), Some("1/17/1994"));
    assert_eq!(h.station.as_deref(), Some("LA - Saturn St"));
    assert_eq!(h.component.as_deref(), Some("20"));
    assert_eq!(h.line3, "ACCELERATION TIME SERIES IN UNITS OF G");
    assert_eq!((h.npts, h.dt), (3159, 0.01));
    assert_eq!(rec.quantity, Quantity::Acceleration);
    let first = 0.6212155e-3 * STANDARD_GRAVITY;
    assert!((rec.values[0] - first).abs() <= 1e-15 * first.abs());
    // Duration (npts - 1)·dt = 31.58 s, to 1e-12 s.
    assert!((rec.duration() - 31.58).abs() < 1e-12);
}

#[test]
fn old_dialect_metadata() {
    // Reference: lines 1-4 of NST-N.AT2 as shipped:
    //   PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING.
    //   CHI-CHI 09/20/99, NST, N (CWB)
    //   ACCELERATION TIME HISTORY IN UNITS OF G. FILTER POINTS: HP=0.05 Hz LP=50.0 Hz
    //   NPTS= 12000, DT= .00500 SEC
    // first value .3871479E-05 g. Tolerance: exact for strings; 1e-15 relative for the value.
    let rec = read_shipped("NST-N.AT2");
    let h = &rec.header;
    assert_eq!(h.dialect, Dialect::PeerPacificEngineering);
    assert_eq!(h.event.as_deref(), Some("CHI-CHI"));
    assert_eq!(h.date.as_deref(), Some("09/20/99"));
    assert_eq!(h.station.as_deref(), Some("NST"));
    assert_eq!(h.component.as_deref(), Some("N (CWB)"));
    assert_eq!((h.npts, h.dt), (12000, 0.005));
    let first = 0.3871479e-5 * STANDARD_GRAVITY;
    assert!((rec.values[0] - first).abs() <= 1e-15 * first.abs());
}

#[test]
fn crlf_velocity_file_and_station_with_semicolon() {
    // Reference: RSN6928_DARFIELD_LPCCN80E.VT2 has CRLF line endings (cat -A shows ^M$), line 2
    // `Darfield New Zealand, 9/3/2010, LPCC, N80E`, values in cm/s; its last value is
    // -.5768417E-03 cm/s. Tolerance 1e-15 relative (cm/s -> m/s is a division by 100).
    let rec = read_shipped("RSN6928_DARFIELD_LPCCN80E.VT2");
    assert_eq!(rec.quantity, Quantity::Velocity);
    assert_eq!(rec.header.event.as_deref(), Some("Darfield New Zealand"));
    assert_eq!(rec.header.station.as_deref(), Some("LPCC"));
    assert_eq!(rec.header.component.as_deref(), Some("N80E"));
    let last = -0.5768417e-3 / 100.0;
    let got = *rec.values.last().expect("values");
    assert!((got - last).abs() <= 1e-15 * last.abs());

    // Reference: line 2 of RSN758_LOMAP_EMY260.AT2:
    //   Loma Prieta, 10/18/1989, Emeryville; Pacific Park #2 Free Field, 260
    let rec = read_shipped("RSN758_LOMAP_EMY260.AT2");
    assert_eq!(
        rec.header.station.as_deref(),
        Some("Emeryville; Pacific Park #2 Free Field")
    );
    assert_eq!(rec.header.component.as_deref(), Some("260"));
}
