//! Dimensionless IMs of §3.7.1 against hand computations.
//!
//! Source: the definitions `p·t_uni` and `p·PGV/(g·tanα)` with
//! g = 9.80665 m/s²; the block of study 2 (α = 10°, R = 1 m,
//! `p = √(3g/(4R))`). Tolerance: 1e-14 relative.

use rockfrag_cloud::{p_pgv_over_g_tan_alpha, p_t_uni, STANDARD_GRAVITY};

#[test]
fn p_t_uni_is_the_product() {
    assert_eq!(p_t_uni(2.0, 1.5), 3.0);
    assert_eq!(p_t_uni(0.0, 10.0), 0.0);
}

#[test]
fn p_pgv_over_g_tan_alpha_matches_hand_value() {
    assert_eq!(STANDARD_GRAVITY, 9.80665);
    let alpha = 10f64.to_radians();
    let p = (3.0 * STANDARD_GRAVITY / 4.0).sqrt(); // R = 1 m
    let pgv = 0.8;
    // tan 10° = 0.17632698070846498; p = 2.7120080199 rad/s; value 1.2547046568.
    let want = p * 0.8 / (9.80665 * 0.17632698070846498);
    let got = p_pgv_over_g_tan_alpha(p, pgv, alpha);
    assert!(((got - want) / want).abs() < 1e-14, "{got} vs {want}");
    assert!((got - 1.2547).abs() < 1e-4, "{got}");
    // 45°: tan = 1.
    let got = p_pgv_over_g_tan_alpha(1.0, STANDARD_GRAVITY, std::f64::consts::FRAC_PI_4);
    assert!((got - 1.0).abs() < 1e-15);
}
