//! The cloud fragility and its lognormal-in-IM reading agree.
//!
//! Source: algebra of `Φ((ln a + b ln IM − ln C)/β)`: for `b > 0` it equals
//! `Φ(ln(IM/η)/(β/b))` with `η = (C/a)^{1/b}`; for `b < 0` it equals
//! `1 − Φ(ln(IM/η)/(β/|b|))`; `P = ½` at `IM = η`. Tolerance 1e-13
//! absolute. Degenerate `β = 0` is the documented step. Serde round trip
//! of the result records is exact.

use rockfrag_cloud::{standard_normal_cdf, CloudPoint, DemandModel, ExclusionReason};

fn model(a: f64, b: f64, beta: f64) -> DemandModel {
    DemandModel {
        a,
        b,
        beta,
        r_squared: 0.5,
        n: 10,
        excluded_overturned: 1,
        excluded_not_converged: 2,
        excluded_non_positive: 3,
    }
}

#[test]
fn prob_exceed_is_lognormal_in_im() {
    for &(a, b, beta, cap) in &[(0.02, 1.3, 0.45, 0.0075), (1.5, 0.8, 0.6, 1.0), (0.3, -0.7, 0.3, 0.1)] {
        let m = model(a, b, beta);
        let (eta, bim) = m.cloud_fragility_median_beta(cap);
        assert!(((eta - (cap / a).powf(1.0 / b)) / eta).abs() < 1e-15);
        assert_eq!(bim, beta / b.abs());
        assert!((m.prob_exceed(cap, eta) - 0.5).abs() < 1e-13);
        assert!((m.median(eta) - cap).abs() < 1e-13 * cap);
        for i in 0..50 {
            let im = eta * (0.02 * 1.2f64.powi(i));
            let z = (im / eta).ln() / bim;
            let want = if b > 0.0 { standard_normal_cdf(z) } else { 1.0 - standard_normal_cdf(z) };
            let got = m.prob_exceed(cap, im);
            assert!((got - want).abs() < 1e-13, "im={im}: {got} vs {want}");
            // DCR form: capacity 1 with a_DCR = a / C.
            let dcr = model(a / cap, b, beta);
            assert!((dcr.prob_exceed(1.0, im) - got).abs() < 1e-13);
        }
    }
}

#[test]
fn zero_dispersion_is_a_step() {
    let m = model(2.0, 1.0, 0.0);
    assert_eq!(m.prob_exceed(1.0, 0.4), 0.0);
    assert_eq!(m.prob_exceed(1.0, 0.6), 1.0);
    assert_eq!(m.prob_exceed(1.0, 0.5), 0.5);
    assert_eq!(model(2.0, 1.0, 0.3).prob_exceed(0.0, 0.5), 1.0);
}

#[test]
fn result_records_roundtrip_through_serde() {
    let m = model(0.02, 1.3, 0.45);
    let back: DemandModel = serde_json::from_str(&serde_json::to_string(&m).unwrap()).unwrap();
    assert_eq!(back, m);
    let p = CloudPoint::excluded(0.3, 2.0, ExclusionReason::NotConverged);
    let json = serde_json::to_string(&p).unwrap();
    assert_eq!(json, r#"{"im":0.3,"edp":2.0,"excluded":"not_converged"}"#);
    assert_eq!(serde_json::from_str::<CloudPoint>(&json).unwrap(), p);
}
