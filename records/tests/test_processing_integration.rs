//! Integration against closed forms, against PEER's own velocity files, and amplitude scaling.
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use rockfrag_records::processing::{
    acceleration_to_velocity, integrate_piecewise_linear, integrate_trapezoid, to_displacement,
};
use rockfrag_records::{parse_str, read_file, Quantity, Record, RecordError};

fn records_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data/records")
}

/// A synthetic acceleration record (m/s²) built through the reader, so it is a genuine `Record`.
fn acceleration_record(values_mps2: &[f64], dt: f64) -> Record {
    let mut text = format!(
        "PEER NGA STRONG MOTION DATABASE RECORD\nSynthetic, 1/1/2000, None, 0\n\
ACCELERATION TIME SERIES IN UNITS OF G\nNPTS= {}, DT= {dt:e} SEC\n",
        values_mps2.len()
    );
    for v in values_mps2 {
        // Rust's shortest round-trip formatting: parses back to the same f64.
        text.push_str(&format!(" {:e}\n", v / rockfrag_records::STANDARD_GRAVITY));
    }
    let mut rec = parse_str(Path::new("synthetic.AT2"), &text).expect("synthetic record parses");
    rec.values = values_mps2.to_vec(); // exact, free of the g round trip
    rec
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn constant_acceleration_is_integrated_exactly() {
    // a = c: v = c·t, d = c·t²/2 (analytic). Both schemes are exact for a piecewise-linear a, so
    // the tolerance is round-off only: 1e-12 relative to the final value.
    let (c, dt, n) = (2.5, 0.01, 1001);
    let a = vec![c; n];
    let v = integrate_trapezoid(&a, dt, 0.0);
    let d = integrate_piecewise_linear(&a, &v, dt, 0.0);
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let v_exact: Vec<f64> = t.iter().map(|t| c * t).collect();
    let d_exact: Vec<f64> = t.iter().map(|t| c * t * t / 2.0).collect();
    assert!(max_abs_diff(&v, &v_exact) <= 1e-12 * v_exact[n - 1]);
    assert!(max_abs_diff(&d, &d_exact) <= 1e-12 * d_exact[n - 1]);
}

#[test]
fn linear_acceleration_is_integrated_exactly() {
    // a = a0 + k·t: v = a0·t + k·t²/2, d = a0·t²/2 + k·t³/6 (analytic), with initial values
    // v(0) = v0, d(0) = d0 added. Exact schemes: tolerance 1e-12 relative (round-off).
    let (a0, k, v0, d0, dt, n) = (-1.0, 0.75, 0.2, -0.1, 0.005, 2001);
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let a: Vec<f64> = t.iter().map(|t| a0 + k * t).collect();
    let v = integrate_trapezoid(&a, dt, v0);
    let d = integrate_piecewise_linear(&a, &v, dt, d0);
    let v_exact: Vec<f64> = t.iter().map(|t| v0 + a0 * t + k * t * t / 2.0).collect();
    let d_exact: Vec<f64> = t
        .iter()
        .map(|t| d0 + v0 * t + a0 * t * t / 2.0 + k * t * t * t / 6.0)
        .collect();
    let vmax = v_exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let dmax = d_exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(max_abs_diff(&v, &v_exact) <= 1e-12 * vmax);
    assert!(max_abs_diff(&d, &d_exact) <= 1e-12 * dmax);
}

#[test]
fn sine_acceleration_within_the_interpolation_error_bound() {
    // a = A·sin(ωt): v = (A/ω)(1 − cos ωt), d = (A/ω)(t − sin(ωt)/ω) (analytic, from rest).
    // Both schemes integrate the piecewise-linear interpolant of a exactly, whose error is
    // |a_h − a| ≤ dt²·max|a''|/8 = dt²·A·ω²/8 (standard linear-interpolation bound). Hence the
    // tolerances |v_h − v| ≤ T·dt²·A·ω²/8 and |d_h − d| ≤ T²/2·dt²·A·ω²/8 over a duration T.
    let (amp, f) = (3.0, 1.0);
    let omega = 2.0 * PI * f;
    let duration = 10.0;
    let mut errors = Vec::new();
    for dt in [0.01, 0.005] {
        let n = (duration / dt) as usize + 1;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let a: Vec<f64> = t.iter().map(|t| amp * (omega * t).sin()).collect();
        let rec = acceleration_record(&a, dt);
        let v = rec.velocity().expect("velocity");
        let d = rec.displacement().expect("displacement");
        let v_exact: Vec<f64> = t
            .iter()
            .map(|t| amp / omega * (1.0 - (omega * t).cos()))
            .collect();
        let d_exact: Vec<f64> = t
            .iter()
            .map(|t| amp / omega * (t - (omega * t).sin() / omega))
            .collect();
        let bound_a = dt * dt * amp * omega * omega / 8.0;
        let (ev, ed) = (max_abs_diff(&v, &v_exact), max_abs_diff(&d, &d_exact));
        assert!(ev <= duration * bound_a, "dt {dt}: v error {ev}");
        assert!(
            ed <= duration * duration / 2.0 * bound_a,
            "dt {dt}: d error {ed}"
        );
        errors.push((ev, ed));
    }
    // Second-order convergence: halving dt divides the errors by ≈ 4 (accept 3.5–4.5).
    for (e1, e2) in [(errors[0].0, errors[1].0), (errors[0].1, errors[1].1)] {
        let ratio = e1 / e2;
        assert!((3.5..=4.5).contains(&ratio), "convergence ratio {ratio}");
    }
}

/// The 6 AT2/VT2 pairs shipped (same PEER record, both files from PEER).
const PAIRS: [&str; 6] = [
    "RSN614_WHITTIER.A_A-BIR090",
    "RSN614_WHITTIER.A_A-BIR180",
    "RSN1106_KOBE_KJM090",
    "RSN2734_CHICHI.04_CHY074E",
    "RSN2734_CHICHI.04_CHY074V",
    "RSN6928_DARFIELD_LPCCN80E",
];

fn read_pair(stem: &str) -> (Record, Record) {
    let read = |ext: &str| {
        read_file(&records_dir().join(format!("{stem}.{ext}.gz"))).unwrap_or_else(|e| panic!("{e}"))
    };
    (read("AT2"), read("VT2"))
}

#[test]
fn pgv_from_at2_matches_peer_vt2() {
    // Reference: PEER's own .VT2 of the same record (max |value|, converted to m/s by the reader).
    // Tolerance 1 %. Observed: +0.017 % for all six, which is the ratio 980.665/980.5, i.e. PEER's
    // velocity is consistent with g ≈ 980.5 cm/s² where this crate uses 980.665 cm/s².
    for stem in PAIRS {
        let (acc, vel) = read_pair(stem);
        assert_eq!(
            (acc.quantity, vel.quantity),
            (Quantity::Acceleration, Quantity::Velocity)
        );
        assert_eq!(acc.values.len(), vel.values.len(), "{stem}");
        assert_eq!(acc.dt, vel.dt, "{stem}");
        let v = acceleration_to_velocity(&acc).expect("velocity");
        assert_eq!(v.quantity, Quantity::Velocity);
        let pgv_at2 = v.peak_abs();
        let pgv_vt2 = vel.peak_abs();
        let rel = (pgv_at2 - pgv_vt2).abs() / pgv_vt2;
        assert!(rel < 0.01, "{stem}: PGV {pgv_at2} vs {pgv_vt2} ({rel})");
        // The whole waveform, not just its peak: max |v_AT2 − v_VT2| < 0.1 % of PGV
        // (observed 0.017 %, the g ratio above).
        let err = max_abs_diff(&v.values, &vel.values) / pgv_vt2;
        assert!(err < 1e-3, "{stem}: waveform differs by {err} of PGV");

        // Displacement: AT2 integrated twice (exact piecewise-linear scheme) vs the VT2
        // integrated once (trapezoid). Tolerance 1 % of PGD over the whole waveform
        // (observed ≤ 0.13 %, RSN1106).
        let d_acc = to_displacement(&acc).expect("displacement");
        let d_vel = to_displacement(&vel).expect("displacement");
        let pgd = d_vel.peak_abs();
        let errd = max_abs_diff(&d_acc.values, &d_vel.values) / pgd;
        assert!(errd < 0.01, "{stem}: displacement differs by {errd} of PGD");
    }
}

#[test]
fn scaling_is_linear_and_rejects_non_finite_factors() {
    // Reference: linearity of scaling and of integration. Tolerance: scaled values exactly
    // factor·value (one multiplication); integrated quantities to 1e-12 relative to their peak.
    let (acc, _) = read_pair("RSN1106_KOBE_KJM090");
    for k in [2.0, -0.5, 0.0, 1.7] {
        let s = acc.scaled(k).expect("finite factor");
        assert_eq!(s.header, acc.header);
        assert_eq!(s.quantity, acc.quantity);
        for (x, y) in s.values.iter().zip(&acc.values) {
            assert_eq!(*x, k * y);
        }
        assert_eq!(s.peak_abs(), k.abs() * acc.peak_abs());
        let (vs, v) = (s.velocity().expect("v"), acc.velocity().expect("v"));
        let vk: Vec<f64> = v.iter().map(|x| k * x).collect();
        let peak = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(max_abs_diff(&vs, &vk) <= 1e-12 * k.abs() * peak);
    }
    let twice = acc
        .scaled(3.0)
        .and_then(|r| r.scaled(0.25))
        .expect("scaled");
    let once = acc.scaled(0.75).expect("scaled");
    assert!(max_abs_diff(&twice.values, &once.values) <= 1e-15 * acc.peak_abs());

    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = acc.scaled(bad).expect_err("non-finite factor");
        assert!(matches!(e, RecordError::InvalidScaleFactor { .. }), "{e:?}");
        assert!(e.to_string().starts_with(&acc.path.display().to_string()));
    }
}

#[test]
fn conversions_by_quantity() {
    // Reference: the conversion table of `Record::velocity` / `Record::displacement` docs.
    // Identity conversions are exact (same values); from rest means d[0] = 0 exactly.
    let (acc, vel) = read_pair("RSN614_WHITTIER.A_A-BIR090");
    // Velocity of a velocity record is itself; displacement of a displacement record is itself.
    assert_eq!(vel.velocity().expect("v"), vel.values);
    let disp = to_displacement(&vel).expect("d");
    assert_eq!(disp.quantity, Quantity::Displacement);
    assert_eq!(disp.values.len(), vel.values.len());
    assert_eq!(disp.displacement().expect("d"), disp.values);
    assert_eq!(disp.values[0], 0.0); // from rest
                                     // Derivation is not offered.
    let e = disp.velocity().expect_err("no differentiation");
    assert!(matches!(
        e,
        RecordError::UnsupportedConversion {
            from: Quantity::Displacement,
            to: Quantity::Velocity,
            ..
        }
    ));
    let e = acceleration_to_velocity(&vel).expect_err("needs acceleration");
    assert!(matches!(
        e,
        RecordError::UnsupportedConversion {
            from: Quantity::Velocity,
            ..
        }
    ));
    // Duration is (npts − 1)·dt: 5721·0.005 s (manifest npts 5722, dt 0.005), to 1e-9 s.
    assert!((acc.duration() - 5721.0 * 0.005).abs() < 1e-9);
}

#[test]
fn output_lengths_and_initial_values() {
    // Reference: definitions in `processing` — output length equals input length (the shorter
    // input for the two-input scheme), first sample is the initial value. Exact.
    assert!(integrate_trapezoid(&[], 0.01, 1.0).is_empty());
    assert_eq!(integrate_trapezoid(&[4.0], 0.01, 1.5), vec![1.5]);
    assert_eq!(integrate_trapezoid(&[1.0, 3.0], 0.5, 0.0), vec![0.0, 1.0]);
    assert!(integrate_piecewise_linear(&[], &[], 0.01, 0.0).is_empty());
    // a = [1, 3], v = [0, 1], dt = 0.5: d1 = 0 + 0·0.5 + (2·1 + 3)·0.25/6 = 5/24.
    let d = integrate_piecewise_linear(&[1.0, 3.0, 5.0], &[0.0, 1.0], 0.5, 0.0);
    assert_eq!(d.len(), 2);
    assert!((d[1] - 5.0 / 24.0).abs() < 1e-15);
}
