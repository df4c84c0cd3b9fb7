//! The shipped Shahi & Baker (2014) catalogue: 243 rows, the 101-record thesis set equals its
//! stated rule, per-earthquake counts add up, −999 values are `None`, every row parses back
//! identical to the CSV.
//!
//! Tolerance: none — exact counts and exact equality of parsed numbers with the CSV text parsed
//! by `str::parse::<f64>`. Reference values: `catalogue/data/pulse_like_records.csv` read with
//! the test's own CSV reader (tests/common), the thesis rule as stated in the crate docs and
//! thesis §3.1 (directivity_effect = 1, RSN ≤ 3551, Tp ≤ 12 s → 101 records, Table 3.1).
mod common;
use rockfrag_catalogue::Catalogue;
use std::collections::{BTreeMap, BTreeSet};

#[test]
fn shipped_catalogue_has_243_rows_and_101_in_thesis_set() {
    // Tolerance: exact. Reference: Shahi & Baker (2014) list 243 pulse-like records; thesis
    // Table 3.1 has 101.
    let cat = Catalogue::shipped().unwrap();
    assert_eq!(cat.len(), 243);
    assert_eq!(cat.thesis_set().count(), 101);
    assert_eq!(cat.entries().filter(|e| e.in_thesis_set).count(), 101);
    assert_eq!(common::read_csv("pulse_like_records.csv").len(), 243);
}

#[test]
fn thesis_set_equals_the_stated_rule_computed_from_the_csv() {
    // Tolerance: exact set equality. Reference: the rule applied by this test to the raw CSV.
    let rows = common::read_csv("pulse_like_records.csv");
    let by_rule: BTreeSet<u32> = rows
        .iter()
        .filter(|r| {
            r["directivity_effect"] == "1"
                && r["rsn"].parse::<u32>().unwrap() <= 3551
                && r["tp_s"].parse::<f64>().unwrap() <= 12.0
        })
        .map(|r| r["rsn"].parse().unwrap())
        .collect();
    assert_eq!(by_rule.len(), 101);
    let cat = Catalogue::shipped().unwrap();
    let flagged: BTreeSet<u32> = cat.thesis_set().map(|e| e.rsn).collect();
    assert_eq!(flagged, by_rule);
    // thesis_set() iterates in RSN order
    let order: Vec<u32> = cat.thesis_set().map(|e| e.rsn).collect();
    assert!(order.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn per_earthquake_thesis_counts_sum_to_101() {
    // Tolerance: exact. Reference: counts by `earthquake` in the raw CSV (`in_thesis_set = yes`);
    // Chi-Chi (main shock) is the largest group of Table 3.1 with 36 records.
    let rows = common::read_csv("pulse_like_records.csv");
    let mut expected: BTreeMap<String, usize> = BTreeMap::new();
    for r in rows.iter().filter(|r| r["in_thesis_set"] == "yes") {
        *expected.entry(r["earthquake"].clone()).or_default() += 1;
    }
    let cat = Catalogue::shipped().unwrap();
    let mut got: BTreeMap<String, usize> = BTreeMap::new();
    for e in cat.thesis_set() {
        *got.entry(e.earthquake.clone()).or_default() += 1;
    }
    assert_eq!(got, expected);
    assert_eq!(got.values().sum::<usize>(), 101);
    assert_eq!(got["Chi-Chi, Taiwan"], 36);
    // the coverage report of no files groups the same way
    let coverage = cat.coverage(&[]);
    assert_eq!(coverage.by_earthquake.len(), expected.len());
    for (eq, n) in &expected {
        assert_eq!(coverage.by_earthquake[eq].in_thesis_set, *n, "{eq}");
        assert_eq!(coverage.by_earthquake[eq].missing, *n, "{eq}");
    }
    assert_eq!(coverage.missing.len(), 101);
}

#[test]
fn minus_999_values_are_none_and_every_field_matches_the_csv() {
    // Tolerance: exact (f64 equality with `str::parse`). Reference: raw CSV fields; −999 is the
    // catalogue's "not given" code (RSN 1054, Pardee - SCE, gives it for both orientations and
    // the fault-normal flag).
    let rows = common::read_csv("pulse_like_records.csv");
    let cat = Catalogue::shipped().unwrap();
    let mut nones = 0;
    let opt = |s: &str| if s == "-999" { None } else { Some(s.parse::<f64>().unwrap()) };
    let flag = |s: &str| match s {
        "1" => Some(true),
        "0" => Some(false),
        "-999" => None,
        other => panic!("flag {other}"),
    };
    for r in &rows {
        let rsn: u32 = r["rsn"].parse().unwrap();
        let e = cat.get(rsn).unwrap_or_else(|| panic!("RSN {rsn} missing"));
        assert_eq!(e.earthquake, r["earthquake"]);
        assert_eq!(e.year, r["year"].parse::<i32>().unwrap());
        assert_eq!(e.station, r["station"]);
        assert_eq!(e.magnitude, r["magnitude"].parse::<f64>().unwrap());
        assert_eq!(e.rrup_km, r["rrup_km"].parse::<f64>().unwrap());
        assert_eq!(e.rhypo_km, r["rhypo_km"].parse::<f64>().unwrap());
        assert_eq!(e.tp_s, r["tp_s"].parse::<f64>().unwrap());
        assert_eq!(e.pgv_cm_s, r["pgv_cm_s"].parse::<f64>().unwrap());
        assert_eq!(e.orientation_wrt_north_deg, opt(&r["orientation_wrt_north_deg"]));
        assert_eq!(e.orientation_wrt_fault_parallel_deg, opt(&r["orientation_wrt_fault_parallel_deg"]));
        assert_eq!(e.fault_normal_pulse, flag(&r["fault_normal_pulse"]));
        assert_eq!(e.directivity_effect, flag(&r["directivity_effect"]));
        assert_eq!(e.in_thesis_set, r["in_thesis_set"] == "yes");
        nones += r.values().filter(|v| v.as_str() == "-999").count();
    }
    assert_eq!(nones, 3);
    let pardee = cat.get(1054).unwrap();
    assert_eq!(pardee.station, "Pardee - SCE");
    assert_eq!(pardee.orientation_wrt_north_deg, None);
    assert_eq!(pardee.orientation_wrt_fault_parallel_deg, None);
    assert_eq!(pardee.fault_normal_pulse, None);
    // no number anywhere is the sentinel
    for e in cat.entries() {
        for x in [e.magnitude, e.rrup_km, e.rhypo_km, e.tp_s, e.pgv_cm_s]
            .into_iter()
            .chain(e.orientation_wrt_north_deg)
            .chain(e.orientation_wrt_fault_parallel_deg)
        {
            assert_ne!(x, -999.0, "RSN {}", e.rsn);
        }
    }
    // quoted names with commas are one field
    assert_eq!(cat.get(143).unwrap().earthquake, "Tabas, Iran");
    assert!(cat.get(0).is_none());
}
