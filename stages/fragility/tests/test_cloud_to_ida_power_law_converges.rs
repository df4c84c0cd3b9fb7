//! Cloud-to-IDA on nonlinear IDA curves.
//!
//! Source: for `DCR(i, s) = DCR_i·s^k` the exact answer is
//! `IM_i(DCR=1) = IM_i·DCR_i^(−1/k)`. The log-log secant is exact for a
//! power law, so the second rerun (if the first is not already within
//! tolerance) lands on DCR = 1 to rounding (asserted to 1e-12).
//! Tolerance: the stopping rule `|ln DCR| < tol` with local log-log slope
//! `k` bounds the error in `ln IM` by `tol/k` (asserted); in fact it is ~1e-12.
//! A curved IDA `ln DCR = ln DCR_i + k ln s + c (ln s)²` is also checked
//! against its exact root, with the same `tol/slope` bound.

mod common;

use std::collections::BTreeMap;

use rockfrag_fragility::{cloud_to_ida, CloudFit, CloudToIdaSettings, RerunOutcome};

fn run(k: f64, c: f64) {
    let cloud = common::synthetic_cloud(7, 150);
    let fit = CloudFit::from_points(&cloud).unwrap();
    let settings = CloudToIdaSettings::default();
    let tol = settings.tolerance();
    let by_record: BTreeMap<usize, (f64, f64)> =
        cloud.iter().map(|p| (p.record, (p.im, p.dcr))).collect();
    let mut calls: BTreeMap<usize, u32> = BTreeMap::new();
    let mut model = |record: usize, scale: f64| {
        *calls.entry(record).or_default() += 1;
        let l = scale.ln();
        RerunOutcome::Dcr(by_record[&record].1 * (k * l + c * l * l).exp())
    };
    let r = cloud_to_ida(&cloud, &fit, &settings, &mut model).unwrap();
    assert!(r.selected.len() >= 20);
    assert!(r.excluded.is_empty());
    assert!(
        r.not_within_tolerance.is_empty(),
        "{:?}",
        r.not_within_tolerance
    );
    assert!(calls
        .values()
        .all(|&n| n >= 1 && n <= 1 + settings.max_refinements()));
    for &(rec, v) in &r.im_at_dcr1 {
        let (im, dcr) = by_record[&rec];
        // Root of ln DCR_i + k x + c x² = 0 nearest 0 (x = ln s).
        let d0 = dcr.ln();
        let x = if c == 0.0 {
            -d0 / k
        } else {
            (-k + (k * k - 4.0 * c * d0).sqrt()) / (2.0 * c)
        };
        let exact = im * x.exp();
        let slope = k + 2.0 * c * x;
        let err = (v / exact).ln().abs();
        assert!(err <= tol / slope, "k={k} c={c} record {rec}: err {err}");
        if c == 0.0 {
            // Either the first rerun (at 1/DCR_i, DCR' = DCR_i^(1−k)) was
            // already within tolerance, or the secant's second rerun is exact.
            match calls[&rec] {
                1 => assert!(((1.0 - k) * d0).abs() < tol),
                2 => assert!(err < 1e-12, "power law should be exact: {err}"),
                n => panic!("record {rec}: {n} reruns for a power law"),
            }
        }
    }
}

#[test]
fn power_law_k_1_7() {
    run(1.7, 0.0);
}

#[test]
fn power_law_k_0_6() {
    run(0.6, 0.0);
}

#[test]
fn curved_ida_converges_within_tolerance() {
    run(1.3, 0.8);
}
