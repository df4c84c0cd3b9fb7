//! Collapse / non-convergence during reruns: excluded, reported, not fitted.
//!
//! Source: the procedure definition (brief and crate docs). Linear model
//! `DCR = s·DCR_i` for the surviving records, so their values are exact
//! (1e-12) and the fit equals the independent lognormal fit of them.

mod common;

use std::collections::BTreeMap;

use rockfrag_fragility::{
    cloud_to_ida_from_cloud, CloudToIdaSettings, CloudToIdaStatus, ExclusionReason, RerunOutcome,
};

#[test]
fn collapses_and_failures_are_excluded_and_reported() {
    let cloud = common::synthetic_cloud(42, 200);
    let by_record: BTreeMap<usize, (f64, f64)> =
        cloud.iter().map(|p| (p.record, (p.im, p.dcr))).collect();
    let mut calls = 0usize;
    let mut model = |record: usize, scale: f64| {
        calls += 1;
        match record % 5 {
            0 => RerunOutcome::Collapse,
            1 => RerunOutcome::NotConverged(format!("step size underflow for {record}")),
            _ => RerunOutcome::Dcr(scale * by_record[&record].1),
        }
    };
    let r = cloud_to_ida_from_cloud(&cloud, &CloudToIdaSettings::default(), &mut model).unwrap();
    assert_eq!(calls, r.selected.len(), "one call per selected record");
    let collapsed: Vec<usize> = r.selected.iter().copied().filter(|x| x % 5 == 0).collect();
    let failed: Vec<usize> = r.selected.iter().copied().filter(|x| x % 5 == 1).collect();
    assert!(
        !collapsed.is_empty() && !failed.is_empty(),
        "test needs both kinds"
    );
    assert_eq!(r.excluded.len(), collapsed.len() + failed.len());
    for e in &r.excluded {
        let (_, dcr) = by_record[&e.record];
        assert!((e.scale * dcr - 1.0).abs() < 1e-12);
        match &e.reason {
            ExclusionReason::Collapse => assert_eq!(e.record % 5, 0),
            ExclusionReason::NotConverged { message } => {
                assert_eq!(e.record % 5, 1);
                assert!(message.contains(&e.record.to_string()));
            }
            other => panic!("unexpected reason {other:?}"),
        }
    }
    assert_eq!(r.im_at_dcr1.len(), r.selected.len() - r.excluded.len());
    assert!(r.im_at_dcr1.iter().all(|(rec, _)| rec % 5 >= 2));
    let values: Vec<f64> = r.im_at_dcr1.iter().map(|&(_, v)| v).collect();
    let (median, beta) = common::lognormal_moments(&values);
    assert!((r.median.unwrap() / median - 1.0).abs() < 1e-12);
    assert!((r.beta.unwrap() / beta - 1.0).abs() < 1e-12);
    assert_eq!(r.status, CloudToIdaStatus::Complete);
    assert_eq!(
        r.points.len(),
        r.im_at_dcr1.len(),
        "failed reruns are not IDA points"
    );
}

#[test]
fn everything_collapsing_gives_no_fit_and_no_panic() {
    let cloud = common::synthetic_cloud(3, 100);
    let mut model = |_: usize, _: f64| RerunOutcome::Collapse;
    let r = cloud_to_ida_from_cloud(&cloud, &CloudToIdaSettings::default(), &mut model).unwrap();
    assert_eq!(r.status, CloudToIdaStatus::TooFewEstimates { usable: 0 });
    assert_eq!(r.median, None);
    assert_eq!(r.beta, None);
    assert_eq!(r.excluded.len(), r.selected.len());
}

#[test]
fn invalid_dcr_from_the_model_is_excluded() {
    let cloud = common::synthetic_cloud(3, 100);
    let mut model = |_: usize, _: f64| RerunOutcome::Dcr(f64::NAN);
    let r = cloud_to_ida_from_cloud(&cloud, &CloudToIdaSettings::default(), &mut model).unwrap();
    assert!(r
        .excluded
        .iter()
        .all(|e| matches!(e.reason, ExclusionReason::InvalidDcr { value } if value.is_nan())));
}
