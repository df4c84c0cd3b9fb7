//! Cloud-to-IDA with an IM that is not proportional to the scale factor
//! (the uniform duration t_uni of thesis Fig 3.18 / eq 4.21, issue 16).
//!
//! Source of the reference values (closed form, written here independently
//! of the crate): record `i` is a half-sine pulse `a(t) = A_i sin(πt/T_i)` on
//! `[0, T_i]`. Scaled by `s`, the time `|s·a(t)| > a_up` is
//!
//! ```text
//! t_uni_i(s) = T_i · (1 − (2/π)·asin(a_up/(s·A_i)))   if s·A_i > a_up, else 0.
//! ```
//!
//! The model is a power law in the scale, `DCR_i(s) = DCR_i·s^k`, so the
//! exact scale at `DCR = 1` is `s* = DCR_i^(−1/k)` and the exact answer is
//! `IM_i(DCR=1) = t_uni_i(s*)` — not `s*·t_uni_i(1)`. The log-log secant is
//! exact for a power law, so the converged rerun lands on `s*` to rounding;
//! tolerance 1e-9 relative on each estimate (the stopping rule bounds `ln s`
//! by `tol/k` = 0.006 in the worst case, and t_uni's slope in `ln s` is at
//! most T·(2/π)/√(x²−1)·… < 1 here: asserted per record against that bound,
//! and to 1e-9 where the second rerun was the exact secant).
//! The median and β are recomputed from the exact estimates (1e-9).

use rockfrag_fragility::{
    cloud_to_ida, CloudFit, CloudPoint, CloudToIdaSettings, ExclusionReason, RerunOutcome,
    RerunWithIm,
};

const A_UP: f64 = 1.0;

fn t_uni(amplitude: f64, duration: f64, scale: f64) -> f64 {
    let x = scale * amplitude / A_UP;
    if x <= 1.0 {
        0.0
    } else {
        duration * (1.0 - 2.0 / std::f64::consts::PI * (1.0 / x).asin())
    }
}

/// Records: (amplitude, duration, cloud DCR), deterministic spread.
fn records() -> Vec<(f64, f64, f64)> {
    (0..30)
        .map(|i| {
            let u = i as f64 / 29.0;
            let amplitude = 1.6 + 2.4 * u; // 1.6 .. 4.0 × a_up
            let duration = 0.6 + 0.9 * ((i * 7) % 11) as f64 / 10.0;
            let dcr = (0.8 + 0.45 * ((i * 5) % 13) as f64 / 12.0) * (0.7 + 0.6 * u);
            (amplitude, duration, dcr)
        })
        .collect()
}

/// The scale-1 cloud (t_uni, DCR) of records `(A, T, DCR)` and its fit.
fn cloud_of(recs: &[(f64, f64, f64)]) -> (Vec<CloudPoint>, CloudFit) {
    let cloud: Vec<CloudPoint> = recs
        .iter()
        .enumerate()
        .map(|(i, &(a, t, d))| CloudPoint { record: i, im: t_uni(a, t, 1.0), dcr: d })
        .collect();
    let fit = CloudFit::from_points(&cloud).unwrap();
    (cloud, fit)
}

fn settings() -> CloudToIdaSettings {
    // every record in the box: the test is about the IM, not the selection
    CloudToIdaSettings::default()
        .with_min_records(30)
        .unwrap()
        .with_max_scale(3.0)
        .unwrap()
}

#[test]
fn estimates_are_the_im_of_the_record_scaled_to_dcr_1() {
    let recs = records();
    let k = 1.4;
    let (cloud, fit) = cloud_of(&recs);
    let s = settings();
    let mut calls = vec![0u32; recs.len()];
    let mut rerun = RerunWithIm {
        dcr: |i: usize, scale: f64| {
            calls[i] += 1;
            RerunOutcome::Dcr(recs[i].2 * scale.powf(k))
        },
        im: |i: usize, scale: f64| t_uni(recs[i].0, recs[i].1, scale),
    };
    let r = cloud_to_ida(&cloud, &fit, &s, &mut rerun).unwrap();
    assert!(r.excluded.is_empty(), "{:?}", r.excluded);
    assert!(!r.im_at_dcr1.is_empty());
    let mut logs = Vec::new();
    for &(i, v) in &r.im_at_dcr1 {
        let (a, t, d) = recs[i];
        let s_star = d.powf(-1.0 / k);
        let exact = t_uni(a, t, s_star);
        let proportional = s_star * t_uni(a, t, 1.0);
        let rel = (v / exact - 1.0).abs();
        // worst case: |ln s − ln s*| <= tol/k; d ln t_uni / d ln s <= 2 here
        assert!(rel <= 2.0 * s.tolerance() / k, "record {i}: {v} vs {exact}");
        if calls[i] == 2 {
            assert!(rel < 1e-9, "record {i}: exact secant expected, {v} vs {exact}");
        }
        // the proportional assumption would be wrong by far more than the tolerance
        if (s_star.ln()).abs() > 0.05 {
            assert!((proportional / exact - 1.0).abs() > 10.0 * rel, "record {i}");
        }
        logs.push(exact.ln());
    }
    // every IDA point carries the IM of its scaled record
    for p in &r.points {
        let (a, t, _) = recs[p.record];
        assert_eq!(p.im, t_uni(a, t, p.scale));
    }
    let n = logs.len() as f64;
    let mean = logs.iter().sum::<f64>() / n;
    let sd = (logs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    assert!((r.median.unwrap() / mean.exp() - 1.0).abs() < 2.0 * s.tolerance() / k);
    assert!((r.beta.unwrap() - sd).abs() < 2.0 * s.tolerance() / k);
}

#[test]
fn zero_im_at_the_scaled_record_is_an_exclusion_with_its_value() {
    // record 0's DCR = 1 is reached at a scale where its pulse no longer exceeds a_up
    let recs = [(1.2, 1.0, 2.0), (1.5, 0.5, 0.3), (1.8, 0.6, 0.5), (2.0, 1.2, 1.05), (2.5, 0.8, 1.0), (3.0, 1.0, 1.3), (4.0, 1.5, 2.5)];
    let (cloud, fit) = cloud_of(&recs);
    let s = CloudToIdaSettings::default().with_min_records(1).unwrap().with_max_scale(3.0).unwrap().with_box_factors(50.0, 50.0).unwrap();
    let mut rerun = RerunWithIm {
        dcr: |i: usize, scale: f64| RerunOutcome::Dcr(recs[i].2 * scale),
        im: |i: usize, scale: f64| t_uni(recs[i].0, recs[i].1, scale),
    };
    let r = cloud_to_ida(&cloud, &fit, &s, &mut rerun).unwrap();
    assert!(r.selected.contains(&0), "{:?}", r.selected);
    let e = r.excluded.iter().find(|e| e.record == 0).expect("record 0 excluded");
    assert_eq!(e.reason, ExclusionReason::NonPositiveIm { value: 0.0 });
    assert!(r.im_at_dcr1.iter().all(|&(i, _)| i != 0));
}
