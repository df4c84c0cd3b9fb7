//! The selection box: thesis widths when they suffice, documented widening
//! otherwise, capped widening reported as `TooFewSelected`.
//!
//! Source: thesis §7.9.3 (±¼β/b in ln IM around IM(DCR=1), ±½β in ln DCR,
//! ≥ 20 records with scale factors < 1.5); crate docs for the widening
//! (×1.25 per step, ≤ 10 steps). Tolerances: exact comparisons of the
//! half-widths up to 1e-12 relative.

mod common;

use rockfrag_fragility::{
    cloud_to_ida, CloudFit, CloudPoint, CloudToIdaSettings, CloudToIdaStatus, RerunOutcome,
};

#[test]
fn half_widths_follow_the_thesis_and_the_widening_rule() {
    let cloud = common::synthetic_cloud(11, 200);
    let fit = CloudFit::from_points(&cloud).unwrap();
    let s = CloudToIdaSettings::default();
    let mut model = |_: usize, _: f64| RerunOutcome::Dcr(1.0);
    let r = cloud_to_ida(&cloud, &fit, &s, &mut model).unwrap();
    let w = 1.25f64.powi(r.widenings as i32);
    assert!((r.box_half_widths.ln_im / (0.25 * fit.beta() / fit.b() * w) - 1.0).abs() < 1e-12);
    assert!((r.box_half_widths.ln_dcr / (0.5 * fit.beta() * w) - 1.0).abs() < 1e-12);
    assert!((r.cloud_im_at_dcr1 - (1.0 / fit.ln_a().exp()).powf(1.0 / fit.b())).abs() < 1e-12);
    // The box is the smallest that holds min_records eligible points.
    assert!(r.selected.len() >= 20);
    if r.widenings > 0 {
        let narrower = w / 1.25;
        let centre = r.cloud_im_at_dcr1.ln();
        let n = cloud
            .iter()
            .filter(|p| {
                (p.im.ln() - centre).abs() <= 0.25 * fit.beta() / fit.b() * narrower
                    && p.dcr.ln().abs() <= 0.5 * fit.beta() * narrower
                    && p.dcr.ln().abs() < 1.5f64.ln()
            })
            .count();
        assert!(n < 20, "a narrower box already held {n}");
    }
}

#[test]
fn small_cloud_caps_the_widening_and_reports_it() {
    let cloud: Vec<CloudPoint> = (0..8)
        .map(|i| {
            let im = 0.1 * (1.0 + i as f64);
            CloudPoint {
                record: i,
                im,
                dcr: im * (1.0 + 0.2 * ((i % 3) as f64 - 1.0)),
            }
        })
        .collect();
    let fit = CloudFit::from_points(&cloud).unwrap();
    let s = CloudToIdaSettings::default();
    let mut model = |_: usize, sc: f64| RerunOutcome::Dcr(sc);
    let r = cloud_to_ida(&cloud, &fit, &s, &mut model).unwrap();
    assert_eq!(r.widenings, s.max_widenings());
    assert!(r.selected.len() < 20);
    match r.status {
        CloudToIdaStatus::TooFewSelected { selected, required } => {
            assert_eq!((selected, required), (r.selected.len(), 20));
        }
        CloudToIdaStatus::TooFewEstimates { usable } => assert!(usable < 2),
        other => panic!("unexpected {other:?}"),
    }
    // Scale limit: nothing selected needs a factor >= 1.5 either way.
    for rec in &r.selected {
        let d = cloud[*rec].dcr;
        assert!(d < 1.5 && 1.0 / d < 1.5);
    }
}
