//! Cloud-to-IDA exactness for a model linear in the scale factor.
//!
//! Source: if `DCR(record i, s) = s·DCR_i` then `IM_i(DCR=1) = IM_i/DCR_i`
//! exactly, and the first rerun at `s = 1/DCR_i` lands on `DCR = 1` (to
//! rounding), so the procedure must stop after one rerun per selected
//! record. Tolerance: 1e-12 relative (a few ulps of rounding in `1/DCR`).

mod common;

use std::collections::BTreeMap;

use rockfrag_fragility::{
    cloud_to_ida, CloudFit, CloudToIdaSettings, CloudToIdaStatus, RerunOutcome,
};

#[test]
fn linear_model_is_exact_after_the_first_rerun() {
    let cloud = common::synthetic_cloud(42, 200);
    let fit = CloudFit::from_points(&cloud).unwrap();
    let settings = CloudToIdaSettings::default();
    let by_record: BTreeMap<usize, (f64, f64)> =
        cloud.iter().map(|p| (p.record, (p.im, p.dcr))).collect();
    let mut calls: BTreeMap<usize, usize> = BTreeMap::new();
    let mut model = |record: usize, scale: f64| {
        *calls.entry(record).or_default() += 1;
        RerunOutcome::Dcr(scale * by_record[&record].1)
    };
    let r = cloud_to_ida(&cloud, &fit, &settings, &mut model).unwrap();

    assert_eq!(r.status, CloudToIdaStatus::Complete, "{r:?}");
    assert!(r.selected.len() >= 20, "selected {}", r.selected.len());
    // Only selected records are rerun, each exactly once.
    assert_eq!(calls.keys().copied().collect::<Vec<_>>(), {
        let mut s = r.selected.clone();
        s.sort_unstable();
        s
    });
    assert!(calls.values().all(|&c| c == 1), "{calls:?}");
    assert_eq!(r.points.len(), r.selected.len());
    assert!(r.excluded.is_empty() && r.not_within_tolerance.is_empty());

    // Every selected record lies in the box and within the scale limit.
    let centre = -fit.ln_a() / fit.b(); // ln IM(DCR=1)
    for rec in &r.selected {
        let (im, dcr) = by_record[rec];
        assert!((im.ln() - centre).abs() <= r.box_half_widths.ln_im * (1.0 + 1e-15));
        assert!(dcr.ln().abs() <= r.box_half_widths.ln_dcr * (1.0 + 1e-15));
        assert!((1.0 / dcr) < 1.5 && dcr < 1.5);
    }

    // Exact IM(DCR=1) values.
    assert_eq!(r.im_at_dcr1.len(), r.selected.len());
    let mut values = Vec::new();
    for &(rec, v) in &r.im_at_dcr1 {
        let (im, dcr) = by_record[&rec];
        let exact = im / dcr;
        assert!(
            ((v - exact) / exact).abs() < 1e-12,
            "record {rec}: {v} vs {exact}"
        );
        values.push(exact);
    }
    // The lognormal fit of them.
    let (median, beta) = common::lognormal_moments(&values);
    assert!((r.median.unwrap() / median - 1.0).abs() < 1e-12);
    assert!((r.beta.unwrap() / beta - 1.0).abs() < 1e-12);
}
