//! Which thesis records a directory provides, and which are missing.
use crate::{Catalogue, Orientation};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// Per-earthquake counts of the thesis set (thesis Table 3.1).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct EarthquakeCoverage {
    /// Thesis records of this earthquake.
    pub in_thesis_set: usize,
    /// Present with both horizontal components.
    pub complete: usize,
    /// Present with one horizontal component.
    pub partial: usize,
    /// Absent.
    pub missing: usize,
}

/// Coverage of the thesis set and the catalogue by a set of acceleration record files.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Coverage {
    /// Number of thesis records (101 for the shipped catalogue).
    pub thesis_records: usize,
    /// Thesis RSNs with both horizontal components present.
    pub complete: Vec<u32>,
    /// Thesis RSNs with exactly one horizontal component present.
    pub partial: Vec<u32>,
    /// Thesis RSNs with no horizontal component present.
    pub missing: Vec<u32>,
    /// Catalogued RSNs outside the thesis set that are present.
    pub other_catalogued: Vec<u32>,
    /// Record ids whose RSN is known but not a catalogued pulse-like record.
    pub not_catalogued: Vec<String>,
    /// Record ids that could not be tied to an RSN, with the reason.
    pub unmatched: Vec<(String, String)>,
    /// Counts by earthquake, keyed by catalogue earthquake name.
    pub by_earthquake: BTreeMap<String, EarthquakeCoverage>,
}

/// One acceleration record file as seen by the coverage report.
#[derive(Debug, Clone, PartialEq)]
pub struct FoundRecord {
    /// Record id.
    pub record_id: String,
    /// Matched RSN, if any.
    pub rsn: Option<u32>,
    /// Why no RSN, when `rsn` is `None`.
    pub unmatched_reason: Option<String>,
    /// Horizontal or vertical.
    pub orientation: Orientation,
}

impl Catalogue {
    /// Coverage report for these records.
    pub fn coverage(&self, found: &[FoundRecord]) -> Coverage {
        let mut horizontals: BTreeMap<u32, BTreeSet<&str>> = BTreeMap::new();
        let mut report = Coverage::default();
        let mut others = BTreeSet::new();
        for f in found {
            match f.rsn {
                None => report.unmatched.push((
                    f.record_id.clone(),
                    f.unmatched_reason.clone().unwrap_or_else(|| "no RSN".to_owned()),
                )),
                Some(rsn) => match self.get(rsn) {
                    None => report.not_catalogued.push(f.record_id.clone()),
                    Some(e) => {
                        if f.orientation == Orientation::Horizontal {
                            horizontals.entry(rsn).or_default().insert(&f.record_id);
                        }
                        if !e.in_thesis_set {
                            others.insert(rsn);
                        }
                    }
                },
            }
        }
        for e in self.thesis_set() {
            report.thesis_records += 1;
            let counts = report.by_earthquake.entry(e.earthquake.clone()).or_default();
            counts.in_thesis_set += 1;
            match horizontals.get(&e.rsn).map_or(0, BTreeSet::len) {
                0 => {
                    counts.missing += 1;
                    report.missing.push(e.rsn);
                }
                1 => {
                    counts.partial += 1;
                    report.partial.push(e.rsn);
                }
                _ => {
                    counts.complete += 1;
                    report.complete.push(e.rsn);
                }
            }
        }
        report.other_catalogued = others.into_iter().collect();
        report
    }
}

fn list(rsns: &[u32]) -> String {
    rsns.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
}

impl fmt::Display for Coverage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "thesis set: {} records; {} with both horizontal components, {} with one, {} missing",
            self.thesis_records,
            self.complete.len(),
            self.partial.len(),
            self.missing.len()
        )?;
        writeln!(f, "{:<34} {:>5} {:>8} {:>7} {:>7}", "earthquake", "set", "complete", "partial", "missing")?;
        for (name, c) in &self.by_earthquake {
            writeln!(f, "{:<34} {:>5} {:>8} {:>7} {:>7}", name, c.in_thesis_set, c.complete, c.partial, c.missing)?;
        }
        if !self.partial.is_empty() {
            writeln!(f, "one horizontal component only (RSN): {}", list(&self.partial))?;
        }
        if !self.missing.is_empty() {
            writeln!(f, "missing (RSN): {}", list(&self.missing))?;
        }
        writeln!(f, "other catalogued pulse-like records present: {}", self.other_catalogued.len())?;
        if !self.not_catalogued.is_empty() {
            writeln!(f, "records not in the pulse-like catalogue: {}", self.not_catalogued.join(" "))?;
        }
        for (id, why) in &self.unmatched {
            writeln!(f, "unmatched: {id}: {why}")?;
        }
        Ok(())
    }
}
