//! Hazard convolution (eq 7.50) against the Cornell et al. (2002) closed form.
//!
//! Source: for a power-law hazard `λ(im) = k₀·im^{−k}` (exactly log-log
//! linear, so the interpolation adds no error) and a lognormal fragility
//! `Φ(ln(im/θ)/β)`,
//!
//! ```text
//! ∫₀^∞ Φ(ln(im/θ)/β)|dλ| = k₀·θ^{−k}·exp(k²β²/2)          (Cornell et al. 2002)
//! ```
//!
//! and, with `u = ln im`, `μ = ln θ`, `w(u) = (u − μ + kβ²)/β`, integration
//! by parts gives the truncated integral on `[u_a, u_b]`:
//!
//! ```text
//! I = k₀[e^{−k u_a}Φ(z_a) − e^{−k u_b}Φ(z_b)] + k₀θ^{−k}e^{k²β²/2}[Φ(w_b) − Φ(w_a)],
//! ```
//!
//! `z = (u − μ)/β`. The crate adds the tail `Φ(z_b)·λ(im_max)`, so its
//! total equals `k₀e^{−k u_a}Φ(z_a) + k₀θ^{−k}e^{k²β²/2}[Φ(w_b) − Φ(w_a)]`.
//!
//! Truncation accounted for: on the wide range `[1e-4, 1e4]·θ` the terms
//! `e^{−k u_a}Φ(z_a)` (Φ(z_a) < 1e-40 for β <= 0.6) and `1 − Φ(w_b)`,
//! `Φ(w_a)` are below 1e-30 relative, so the infinite closed form applies
//! directly; on narrow ranges the exact truncated form above is used.
//! Tolerance: 1e-8 relative (stricter than the 1e-6 required; Simpson with
//! h <= 1e-3 in ln IM has error ~(h/β)⁴/180 < 1e-10).

use rockfrag_cloud::{
    demand_hazard, mean_annual_frequency, mean_annual_frequency_parts, standard_normal_cdf,
    CloudError, DemandModel, HazardCurve, DEFAULT_MAX_LN_IM_STEP,
};

fn power_law_curve(k0: f64, k: f64, lo: f64, hi: f64, nodes: usize) -> HazardCurve {
    let im: Vec<f64> = (0..nodes)
        .map(|i| lo * (hi / lo).powf(i as f64 / (nodes - 1) as f64))
        .collect();
    let mafe = im.iter().map(|&x| k0 * x.powf(-k)).collect();
    HazardCurve::new(im, mafe).unwrap()
}

fn lognormal(theta: f64, beta: f64) -> impl Fn(f64) -> f64 {
    move |im| standard_normal_cdf((im / theta).ln() / beta)
}

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

const CASES: &[(f64, f64, f64, f64)] = &[
    // (k0, k, θ, β)
    (1e-4, 2.5, 0.5, 0.3),
    (3e-3, 1.2, 0.08, 0.6),
    (2e-5, 4.0, 1.7, 0.15),
    (1e-3, 3.0, 0.3, 0.05),
];

#[test]
fn power_law_hazard_with_lognormal_fragility_matches_cornell_2002() {
    for &(k0, k, theta, beta) in CASES {
        let want = k0 * theta.powf(-k) * (k * k * beta * beta / 2.0).exp();
        for &nodes in &[2usize, 7, 40] {
            let h = power_law_curve(k0, k, 1e-4 * theta, 1e4 * theta, nodes);
            let got = mean_annual_frequency(&h, lognormal(theta, beta));
            let e = rel(got, want);
            eprintln!("k={k} θ={theta} β={beta} nodes={nodes}: relative error {e:e}");
            assert!(e < 1e-8, "k={k} θ={theta} β={beta} nodes={nodes}: {got} vs {want} ({e:e})");
        }
    }
}

#[test]
fn truncated_curve_matches_exact_truncated_integral() {
    for &(k0, k, theta, beta) in CASES {
        for &(lo, hi) in &[(0.5, 2.0), (0.2, 1.1), (0.9, 30.0)] {
            let (lo, hi) = (lo * theta, hi * theta);
            let (ua, ub, mu) = (lo.ln(), hi.ln(), theta.ln());
            let phi = standard_normal_cdf;
            let c = k0 * theta.powf(-k) * (k * k * beta * beta / 2.0).exp();
            let w = |u: f64| (u - mu + k * beta * beta) / beta;
            let z = |u: f64| (u - mu) / beta;
            let body = k0 * ((-k * ua).exp() * phi(z(ua)) - (-k * ub).exp() * phi(z(ub)))
                + c * (phi(w(ub)) - phi(w(ua)));
            let tail = phi(z(ub)) * k0 * hi.powf(-k);
            let h = power_law_curve(k0, k, lo, hi, 5);
            let parts =
                mean_annual_frequency_parts(&h, lognormal(theta, beta), DEFAULT_MAX_LN_IM_STEP)
                    .unwrap();
            assert!(rel(parts.within_curve, body) < 1e-8, "{} vs {body}", parts.within_curve);
            assert!(rel(parts.above_curve, tail) < 1e-14);
            assert!(rel(parts.total(), body + tail) < 1e-8);
        }
    }
}

#[test]
fn certain_failure_gives_hazard_at_lowest_level() {
    // P ≡ 1: body = λ(im_min) − λ(im_max) (Simpson on an exponential), tail = λ(im_max).
    let h = HazardCurve::new(vec![0.01, 0.1, 0.5, 2.0], vec![0.2, 0.03, 2e-3, 1e-5]).unwrap();
    let got = mean_annual_frequency(&h, |_| 1.0);
    assert!(rel(got, 0.2) < 1e-12, "{got}");
    // Coarse step 0.1: Simpson's relative error on e^{s u} is ~(0.1)⁴/180 ≈ 6e-7.
    let parts = mean_annual_frequency_parts(&h, |_| 1.0, 0.1).unwrap();
    assert!(rel(parts.within_curve, 0.2 - 1e-5) < 1e-5, "{}", parts.within_curve);
    assert_eq!(parts.above_curve, 1e-5);
    assert_eq!(mean_annual_frequency(&h, |_| 0.0), 0.0);
}

#[test]
fn simpson_error_falls_with_the_step() {
    let (k0, k, theta, beta): (f64, f64, f64, f64) = (1e-4, 2.5, 0.5, 0.3);
    let want = k0 * theta.powf(-k) * (k * k * beta * beta / 2.0).exp();
    let h = power_law_curve(k0, k, 1e-4 * theta, 1e4 * theta, 2);
    let err = |step: f64| {
        rel(mean_annual_frequency_parts(&h, lognormal(theta, beta), step).unwrap().total(), want)
    };
    // Fourth-order convergence: halving the step divides the error by ~16
    // (coarse steps, well above the ~1e-11 rounding floor).
    let errs: Vec<f64> = [1.0, 0.5, 0.25].iter().map(|&s| err(s)).collect();
    eprintln!("errors at steps 1, 0.5, 0.25: {errs:?}");
    assert!(errs[0] > 1e-7, "{errs:?}");
    assert!(errs[1] < errs[0] / 8.0 && errs[2] < errs[1] / 8.0, "{errs:?}");
    assert!(matches!(
        mean_annual_frequency_parts(&h, |_| 1.0, 0.0),
        Err(CloudError::InvalidStep { value }) if value == 0.0
    ));
    assert!(mean_annual_frequency_parts(&h, |_| 1.0, f64::NAN).is_err());
}

#[test]
fn demand_hazard_matches_closed_form() {
    // λ(EDP > y) = k0·((y/a)^{1/b})^{−k}·exp(k²β²/(2b²)).
    let model = DemandModel {
        a: 0.02,
        b: 1.3,
        beta: 0.45,
        r_squared: 0.6,
        n: 100,
        excluded_overturned: 0,
        excluded_not_converged: 0,
        excluded_non_positive: 0,
    };
    let (k0, k) = (5e-4, 2.2);
    let h = power_law_curve(k0, k, 1e-5, 1e5, 3);
    let levels = [0.001, 0.0075, 0.02, 0.1];
    let got = demand_hazard(&model, &h, &levels);
    for (&y, &g) in levels.iter().zip(&got) {
        let theta = (y / model.a).powf(1.0 / model.b);
        let bim = model.beta / model.b;
        let want = k0 * theta.powf(-k) * (k * k * bim * bim / 2.0).exp();
        assert!(rel(g, want) < 1e-8, "y={y}: {g} vs {want}");
    }
    assert!(got.windows(2).all(|w| w[1] < w[0]));
}
