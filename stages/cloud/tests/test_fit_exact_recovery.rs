//! Exact recovery of the power law and of known residuals.
//!
//! Sources: constructed data. Zero noise: `EDP = a·IM^b` exactly, so
//! `a`, `b` are recovered to 1e-12 relative, `β < 1e-12`, `R² = 1` to 1e-12.
//! Known residuals: `ln EDP_i = c + d·x_i + s·r_i` with `x = (−2,−1,0,1,2)`
//! and `r = (1,−2,0,2,−1)`, orthogonal to `1` and `x`, so OLS returns `c`,
//! `d` exactly, `SS_res = 10 s²`, `β = s·√(10/3)` and
//! `R² = d²/(d² + s²)` (`SS_tot = 10 d² + 10 s²`); tolerance 1e-12.

use rockfrag_cloud::{fit_power_law, CloudPoint};

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

#[test]
fn zero_noise_recovers_a_b_with_unit_r_squared() {
    for &(a, b) in &[(0.37, 1.7), (12.5, -0.4), (1e-3, 0.05), (2.0, 3.0)] {
        let points: Vec<_> = (0..25)
            .map(|i| {
                let im = 0.01 * 1.37f64.powi(i);
                CloudPoint::new(im, a * im.powf(b))
            })
            .collect();
        let m = fit_power_law(&points).unwrap();
        assert!(rel(m.a, a) < 1e-12, "a: {} vs {a}", m.a);
        assert!(rel(m.b, b) < 1e-12, "b: {} vs {b}", m.b);
        assert!(m.beta < 1e-12, "beta {}", m.beta);
        assert!((m.r_squared - 1.0).abs() < 1e-12, "R² {}", m.r_squared);
        assert_eq!(m.n, 25);
        assert!(rel(m.median(0.3), a * 0.3f64.powf(b)) < 1e-12);
        assert!(rel(m.im_at_edp(a * 0.3f64.powf(b)), 0.3) < 1e-11);
    }
}

#[test]
fn known_orthogonal_residuals_give_exact_beta_and_r_squared() {
    let x = [-2.0, -1.0, 0.0, 1.0, 2.0];
    let r = [1.0, -2.0, 0.0, 2.0, -1.0];
    for &(c, d, s) in &[(0.3, 1.2, 0.25), (-1.0, 0.5, 1.0), (2.0, -2.0, 0.01)] {
        let points: Vec<_> = x
            .iter()
            .zip(&r)
            .map(|(&xi, &ri)| CloudPoint::new(f64::exp(xi), f64::exp(c + d * xi + s * ri)))
            .collect();
        let m = fit_power_law(&points).unwrap();
        assert!((m.a.ln() - c).abs() < 1e-12, "ln a {} vs {c}", m.a.ln());
        assert!((m.b - d).abs() < 1e-12, "b {} vs {d}", m.b);
        let beta = s * (10.0f64 / 3.0).sqrt();
        assert!(rel(m.beta, beta) < 1e-12, "beta {} vs {beta}", m.beta);
        let r2 = d * d / (d * d + s * s);
        assert!((m.r_squared - r2).abs() < 1e-12, "R² {} vs {r2}", m.r_squared);
    }
}

#[test]
fn constant_demand_has_zero_slope_and_unit_r_squared() {
    let points: Vec<_> = [0.1, 0.2, 0.4, 0.8]
        .iter()
        .map(|&im| CloudPoint::new(im, 0.7))
        .collect();
    let m = fit_power_law(&points).unwrap();
    assert!(m.b.abs() < 1e-14 && rel(m.a, 0.7) < 1e-14 && m.beta < 1e-14);
    assert_eq!(m.r_squared, 1.0);
}
