//! Test-only helpers: a minimal PEER AT2 reader for the gzipped records that
//! ship with the catalogue (so the tests need not depend on rockfrag-records).
#![allow(dead_code)]

use std::io::Read;
use std::path::PathBuf;

/// g → m/s² (same value as `rockfrag_ims::STANDARD_GRAVITY`).
pub const G: f64 = 9.80665;

/// Four real records with different lengths and time steps:
/// Northridge Rinaldi (1991 pts, 0.01 s), Northridge Saturn St (3159 pts,
/// 0.01 s), Chi-Chi NST (12000 pts, 0.005 s), Kobe KJMA (7500 pts, 0.02 s).
pub const RECORDS: [&str; 4] = [
    "RSN1063_NORTHR_RRS228.AT2.gz",
    "RSN1003_NORTHR_STN020.AT2.gz",
    "NST-N.AT2.gz",
    "RSN1106_KOBE_KJM000.AT2.gz",
];

pub fn records_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../catalogue/data/records")
}

/// A parsed record: acceleration in m/s² and time step in s.
pub struct Record {
    pub name: String,
    pub accel: Vec<f64>,
    pub dt: f64,
}

/// Reads a gzipped PEER AT2 file: 3 free-text lines, a 4th line holding
/// `NPTS= n, DT= dt SEC, ...` (spacing around `=` varies), then the samples
/// in g, whitespace separated.
pub fn load(name: &str) -> Record {
    let path = records_dir().join(name);
    let file = std::fs::File::open(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut text = String::new();
    flate2::read::GzDecoder::new(file)
        .read_to_string(&mut text)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines
        .nth(3)
        .expect("AT2 header line 4")
        .to_ascii_uppercase();
    let (mut npts, mut dt) = (None, None);
    for field in header.split(',') {
        if let Some((key, value)) = field.split_once('=') {
            let value = value.split_whitespace().next().unwrap_or("");
            match key.trim() {
                "NPTS" => npts = value.parse::<usize>().ok(),
                "DT" => dt = value.parse::<f64>().ok(),
                _ => {}
            }
        }
    }
    let npts = npts.expect("NPTS in header");
    let dt = dt.expect("DT in header");
    let accel: Vec<f64> = lines
        .flat_map(str::split_whitespace)
        .map(|v| v.parse::<f64>().expect("numeric sample") * G)
        .collect();
    assert_eq!(accel.len(), npts, "{name}: sample count");
    Record {
        name: name.to_string(),
        accel,
        dt,
    }
}

pub fn load_all() -> Vec<Record> {
    RECORDS.iter().map(|n| load(n)).collect()
}

/// `|a − b| / max(|b|, floor)`.
pub fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}
