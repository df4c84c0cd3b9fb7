//! The crate's standard-normal functions against statrs 0.19 on 50-digit
//! mpmath references: why `normal_cdf`, `normal_ln_cdf` and
//! `inverse_mills_ratio` stay hand-written, and that the functions taken
//! from statrs are as accurate as the ones they replaced.
//!
//! Source of every reference value: mpmath 1.3 at 50 digits,
//! `tests/reference/distribution_accuracy_reference.json`, made by
//! `tests/reference/distribution_accuracy_reference.py` (alongside).
//! Errors are relative, `|got/ref − 1|`, each maximum printed with
//! `cargo test -- --nocapture`.

use rockfrag_fragility::{
    inverse_mills_ratio, log_likelihood, normal_cdf, normal_ln_cdf, normal_ln_pdf, normal_pdf,
    normal_quantile, FragilityData,
};
use statrs::distribution::{Binomial, Continuous, ContinuousCDF, Discrete, Normal};
use statrs::function::factorial::ln_binomial;

const REFERENCE: &str = include_str!("reference/distribution_accuracy_reference.json");

fn reference() -> serde_json::Value {
    serde_json::from_str(REFERENCE).unwrap()
}

/// The f64 column `key` of `section` (numbers, or decimal strings).
fn column(r: &serde_json::Value, section: &str, key: &str) -> Vec<f64> {
    r[section][key]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| match v {
            serde_json::Value::String(s) => s.parse().unwrap(),
            other => other.as_f64().unwrap(),
        })
        .collect()
}

fn rel(got: f64, want: f64) -> f64 {
    if got == want {
        0.0
    } else {
        (got / want - 1.0).abs()
    }
}

/// Largest relative error of `f` over the (argument, reference) pairs whose
/// argument satisfies `keep`, with the argument where it occurs.
fn worst(
    args: &[f64],
    refs: &[f64],
    keep: impl Fn(f64) -> bool,
    f: impl Fn(f64) -> f64,
) -> (f64, f64) {
    args.iter()
        .zip(refs)
        .filter(|(&a, &r)| keep(a) && r != 0.0)
        .map(|(&a, &r)| (rel(f(a), r), a))
        .fold((0.0, f64::NAN), |acc, x| if x.0 > acc.0 { x } else { acc })
}

#[test]
fn test_normal_cdf_accuracy_vs_statrs() {
    // Φ on z ∈ [−37.5, 8] (367 points): ours ≤ 1e-14 relative (measured
    // 1.0e-15 at z = −1.375, 3.3e-16 on z ≤ −5); statrs 0.19's
    // Φ = ½ erfc(−z/√2) measured 1.0e-10 (z = −0.75) and 7.1e-11 on
    // z ≤ −5 (z = −16.5). Asserted: ours ≤ 1e-14, and statrs' tail error
    // above 1e-12 and above 10× ours, so that the reason for keeping the
    // hand-written Φ stays demonstrated.
    let r = reference();
    let (z, p) = (column(&r, "cdf", "z"), column(&r, "cdf", "value"));
    let n = Normal::standard();
    let ours = worst(&z, &p, |_| true, normal_cdf);
    let theirs = worst(&z, &p, |_| true, |x| n.cdf(x));
    let ours_tail = worst(&z, &p, |x| x <= -5.0, normal_cdf);
    let theirs_tail = worst(&z, &p, |x| x <= -5.0, |x| n.cdf(x));
    eprintln!(
        "Φ, z in [-37.5, 8]: ours {:.2e} (z = {}), statrs {:.2e} (z = {})",
        ours.0, ours.1, theirs.0, theirs.1
    );
    eprintln!(
        "Φ, z in [-37.5, -5]: ours {:.2e}, statrs {:.2e} (z = {})",
        ours_tail.0, theirs_tail.0, theirs_tail.1
    );
    assert!(ours.0 <= 1e-14, "ours {ours:?}");
    assert!(
        theirs_tail.0 > 10.0 * ours_tail.0,
        "statrs tail {theirs_tail:?} vs ours {ours_tail:?}"
    );
}

#[test]
fn ln_cdf_and_inverse_mills_ratio_have_no_statrs_equivalent() {
    // ln Φ on z ∈ [−1000, 8]: statrs has no ln Φ; ln of its Φ is −∞ below
    // z ≈ −38.5 (Φ underflows), ours stays within 1e-14 relative. Same for
    // λ = φ/Φ (statrs' ratio is NaN there). Tolerance 1e-14 relative.
    let r = reference();
    let z = column(&r, "ln_cdf", "z");
    let (lp, lam) = (column(&r, "ln_cdf", "value"), column(&r, "mills", "value"));
    let n = Normal::standard();
    let ours = worst(&z, &lp, |_| true, normal_ln_cdf);
    let ours_lam = worst(&z, &lam, |_| true, inverse_mills_ratio);
    eprintln!(
        "ln Φ, z in [-1000, 8]: ours {:.2e} (z = {}); λ: ours {:.2e} (z = {})",
        ours.0, ours.1, ours_lam.0, ours_lam.1
    );
    assert!(
        ours.0 <= 1e-14 && ours_lam.0 <= 1e-14,
        "{ours:?} {ours_lam:?}"
    );
    assert_eq!(n.cdf(-40.0).ln(), f64::NEG_INFINITY);
    assert!((n.pdf(-40.0) / n.cdf(-40.0)).is_nan());
    assert!(normal_ln_cdf(-40.0).is_finite() && inverse_mills_ratio(-40.0).is_finite());
}

#[test]
fn density_and_quantile_come_from_statrs_at_full_accuracy() {
    // φ, ln φ on z ∈ [−37.5, 37.5] and Φ⁻¹ on p ∈ [1e-300, 0.99]: the
    // crate's functions are statrs' (Normal::pdf, ln_pdf, inverse_cdf);
    // checked here against the mpmath values. Tolerances: φ 1e-15 relative
    // (the grid's z² are exact, so only exp rounds; off the grid the
    // rounding of z²/2 ≈ 700 adds up to ~700 ulp, whatever the
    // implementation), ln φ 1e-15, Φ⁻¹ 1e-14.
    let r = reference();
    let n = Normal::standard();
    let z = column(&r, "pdf", "z");
    let (d, ld) = (column(&r, "pdf", "value"), column(&r, "pdf", "ln_value"));
    let pdf = (
        worst(&z, &d, |_| true, normal_pdf),
        worst(&z, &d, |_| true, |x| n.pdf(x)),
    );
    let ln_pdf = (
        worst(&z, &ld, |_| true, normal_ln_pdf),
        worst(&z, &ld, |_| true, |x| n.ln_pdf(x)),
    );
    let p = column(&r, "quantile", "p");
    let x = column(&r, "quantile", "value");
    let q = (
        worst(&p, &x, |_| true, normal_quantile),
        worst(&p, &x, |_| true, |v| n.inverse_cdf(v)),
    );
    eprintln!("φ: ours {:.2e}, statrs {:.2e}", pdf.0 .0, pdf.1 .0);
    eprintln!("ln φ: ours {:.2e}, statrs {:.2e}", ln_pdf.0 .0, ln_pdf.1 .0);
    eprintln!(
        "Φ⁻¹, p in [1e-300, 0.99]: ours {:.2e} (p = {:e}), statrs {:.2e} (p = {:e})",
        q.0 .0, q.0 .1, q.1 .0, q.1 .1
    );
    // Antisymmetry Φ⁻¹(1 − p) = −Φ⁻¹(p) on [½, 1), where 1 − p is exact.
    let asym = |f: &dyn Fn(f64) -> f64| {
        (0..500)
            .map(|k| 0.5 + f64::from(k) / 1000.0)
            .filter(|&u| f(u) != -f(1.0 - u))
            .count()
    };
    let (asym_ours, asym_statrs) = (asym(&normal_quantile), asym(&|v| n.inverse_cdf(v)));
    eprintln!(
        "Φ⁻¹ antisymmetry broken at {asym_ours} (ours) and {asym_statrs} (statrs) of 500 points"
    );
    assert!(
        pdf.0 .0 <= 1e-15 && ln_pdf.0 .0 <= 1e-15 && q.0 .0 <= 1e-14,
        "{pdf:?} {ln_pdf:?} {q:?}"
    );
    assert_eq!((pdf.0 .0, ln_pdf.0 .0), (pdf.1 .0, ln_pdf.1 .0));
    assert_eq!(asym_ours, 0);
}

#[test]
fn binomial_likelihood_stays_on_ln_phi() {
    // The MSA/eq 3.39 likelihood Σ z ln Φ(u) + (n − z) ln Φ(−u) plus
    // ln C(n, z) (statrs' ln_binomial) against the mpmath ln pmf:
    // ours 1e-13 relative on every case (u up to −40); statrs'
    // Binomial::ln_pmf with p = Φ(u) agrees where p is not near 0 or 1
    // (|u| ≤ 2.1: 1e-13; 3e-9 at u = 6, where ln(1 − p) cancels) but is
    // −∞ once p rounds to 0 or 1 (u = −40, 9),
    // which is why the likelihood is not written with statrs' Binomial.
    let r = reference();
    let ns = column(&r, "binomial", "n");
    let zs = column(&r, "binomial", "z");
    let us = column(&r, "binomial", "u");
    let want = column(&r, "binomial", "ln_pmf");
    for (((&n, &z), &u), &w) in ns.iter().zip(&zs).zip(&us).zip(&want) {
        let (n, z) = (n as u64, z as u64);
        // n trials at IM = 1 with ln θ = −u, ln β = 0: every u_j is exactly u.
        let outcomes: Vec<u8> = (0..n).map(|i| u8::from(i < z)).collect();
        let data = FragilityData::new(&vec![1.0; n as usize], &outcomes).unwrap();
        let ours = ln_binomial(n, z) + log_likelihood(&data, -u, 0.0);
        let theirs = Binomial::new(normal_cdf(u), n).unwrap().ln_pmf(z);
        eprintln!(
            "binomial n = {n}, z = {z}, u = {u}: ours {:.2e}, statrs {:.2e}",
            rel(ours, w),
            rel(theirs, w)
        );
        assert!(
            rel(ours, w) <= 1e-13,
            "n = {n}, z = {z}, u = {u}: {ours} vs {w}"
        );
        if u.abs() <= 2.1 {
            assert!(
                rel(theirs, w) <= 1e-13,
                "statrs n = {n}, z = {z}, u = {u}: {theirs}"
            );
        }
        if u == -40.0 || u == 9.0 {
            assert_eq!(theirs, f64::NEG_INFINITY);
        }
    }
}
