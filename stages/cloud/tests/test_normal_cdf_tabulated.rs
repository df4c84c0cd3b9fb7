//! Φ against tabulated values.
//!
//! Source: 40-digit values of the standard normal CDF from mpmath
//! (`mpmath.ncdf`), rounded to 20 significant digits; the first few agree
//! with standard tables (Abramowitz & Stegun 26.2). Tolerance: 1e-12
//! absolute everywhere and 1e-12 relative in the lower tail (observed:
//! <= ~1e-15 relative). Values either side of the series/continued-fraction
//! switch at |x| = 2.5 check the seam.

// The reference digits are kept as printed by mpmath.
#![allow(clippy::excessive_precision)]

use rockfrag_cloud::standard_normal_cdf;

const TABLE: &[(f64, f64)] = &[
    (0.0, 0.5),
    (0.5, 0.69146246127401310364),
    (1.0, 0.84134474606854294859),
    (1.2815515655446004, 0.89999999999999998271),
    (1.6448536269514722, 0.94999999999999994607),
    (1.96, 0.97500210485177956379),
    (2.0, 0.9772498680518207928),
    (2.5, 0.99379033467422386483),
    (3.0, 0.99865010196836990547),
    (6.0, 0.99999999901341235496),
    (8.0, 0.9999999999999993779),
    (-1.0, 0.15865525393145705141),
    (-2.0, 0.0227501319481792072),
    (-3.0, 0.0013498980316300945267),
    (-5.0, 2.8665157187919391167e-7),
    (-8.0, 6.2209605742717841235e-16),
    (-10.0, 7.619853024160526066e-24),
    (-20.0, 2.7536241186062336951e-89),
    (-37.5, 4.6053530095819548438e-308),
    (0.25, 0.59870632568292372),
    (2.4999999, 0.9937903329213936),
    (-2.5, 0.0062096653257761352),
    (-2.5000001, 0.0062096635729463078),
    (-4.0, 3.1671241833119921e-5),
    (-6.0, 9.8658764503769814e-10),
    (-12.0, 1.776482112077679e-33),
];

#[test]
fn phi_matches_tabulated_values() {
    assert!((standard_normal_cdf(1.0) - 0.8413447460685429).abs() <= 2.0 * f64::EPSILON);
    let mut worst: f64 = 0.0;
    for &(x, want) in TABLE {
        let got = standard_normal_cdf(x);
        worst = worst.max(((got - want) / want).abs());
        assert!((got - want).abs() <= 1e-12, "Φ({x}) = {got}, want {want}");
        if x < 0.0 {
            let rel = ((got - want) / want).abs();
            assert!(rel <= 1e-12, "Φ({x}) relative error {rel}");
        }
    }
    eprintln!("worst relative error against the table: {worst:e}");
}

#[test]
fn phi_limits_and_symmetry() {
    assert_eq!(standard_normal_cdf(f64::INFINITY), 1.0);
    assert_eq!(standard_normal_cdf(f64::NEG_INFINITY), 0.0);
    assert!(standard_normal_cdf(f64::NAN).is_nan());
    for i in 0..200 {
        let x = -6.0 + 0.06 * i as f64;
        let s = standard_normal_cdf(x) + standard_normal_cdf(-x);
        assert!((s - 1.0).abs() < 1e-15, "Φ({x}) + Φ(−{x}) = {s}");
    }
}
