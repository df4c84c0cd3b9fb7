//! Limiting behaviour of the elastic spectrum against closed-form results.
//!
//! * T = 0 → Sa = PGA exactly (definition of the rigid oscillator).
//! * T = 0.001 s → Sa ≈ PGA, within a rigorous a-priori bound derived below
//!   (source: particular solution of the SDOF under a linear ramp).
//! * T ≫ duration → Sd ≈ PGD, within the rigorous bound
//!   PGD·((ωt_d)²/2 + 2ξωt_d/√(1−ξ²)) (source: equation of the absolute
//!   motion).
//! * Harmonic input → steady-state amplitude A/ω²/√((1−β²)² + (2ξβ)²)
//!   (Chopra, Dynamics of Structures, §3.2), to 1e-4 relative.
//! * Undamped free vibration conserves u̇² + ω²u² to 1e-10 relative.

mod common;

use nalgebra::Matrix2;
use rockfrag_ims::{
    peak_ground_motion, response_spectrum, sa_at_period, sdof_history, GroundMotion,
    SpectrumSettings,
};
use std::f64::consts::PI;

#[test]
fn period_zero_is_exactly_pga() {
    for rec in common::load_all() {
        let gm = GroundMotion::new(&rec.accel, rec.dt).unwrap();
        let pga = peak_ground_motion(&gm).pga;
        for &xi in &[0.0, 0.05, 0.5] {
            let s = response_spectrum(&gm, &SpectrumSettings::new(vec![0.0], xi).unwrap());
            assert_eq!(s.sa[0], pga);
            assert_eq!(s.sd[0], 0.0);
            assert_eq!(s.psv[0], 0.0);
            assert_eq!(sa_at_period(&gm, 0.0, xi).unwrap(), pga);
        }
    }
}

/// Spectral norm of a 2×2 matrix.
fn norm2(m: &Matrix2<f64>) -> f64 {
    let g = m.transpose() * m;
    let (a, b, d) = (g[(0, 0)], g[(0, 1)], g[(1, 1)]);
    let tr = a + d;
    let det = a * d - b * b;
    (0.5 * (tr + (tr * tr - 4.0 * det).max(0.0).sqrt())).sqrt()
}

/// Very short period: Sa(0.001 s) vs PGA.
///
/// Tolerance (rigorous, computed per record): on step k the exact solution
/// is u = u_p + w with u_p = −a(t)/ω² + 2ξ s_k/ω³ (s_k the slope of a) and w
/// a free vibration. At each kink w jumps by Δw = −2ξΔs/ω³, Δẇ = Δs/ω², so
/// N = √(ẇ² + ω²w²) grows by at most |Δs|(1 + 2ξ)/ω² and otherwise
/// contracts by ρ = ‖exp(F Δt)‖₂ per step (F the free-vibration matrix in
/// the [ωw, ẇ] coordinates; ρ < 1 for ξ > 0). Hence
/// |Sa − PGA| ≤ 2ξ·max|s|/ω + ω·(N₀ + max|Δs|(1 + 2ξ)/ω²/(1 − ρ)),
/// N₀ from the start from rest. For the records used this is < 2 % of PGA,
/// which the test also asserts so that the check is meaningful.
#[test]
fn very_short_period_sa_tends_to_pga() {
    let t = 0.001;
    let w = 2.0 * PI / t;
    for &xi in &[0.05, 0.2] {
        for rec in common::load_all() {
            let gm = GroundMotion::new(&rec.accel, rec.dt).unwrap();
            let pga = peak_ground_motion(&gm).pga;
            let sa = sa_at_period(&gm, t, xi).unwrap();
            let a = &rec.accel;
            let dt = rec.dt;
            let slopes: Vec<f64> = a.windows(2).map(|p| (p[1] - p[0]) / dt).collect();
            let max_s = slopes.iter().fold(0.0_f64, |m, s| m.max(s.abs()));
            let max_ds = slopes
                .windows(2)
                .fold(0.0_f64, |m, s| m.max((s[1] - s[0]).abs()));
            let f = Matrix2::new(0.0, w * dt, -w * dt, -2.0 * xi * w * dt);
            let rho = norm2(&f.exp());
            assert!(rho < 1.0);
            let w0 = a[0] / (w * w) - 2.0 * xi * slopes[0] / (w * w * w);
            let wd0 = slopes[0] / (w * w);
            let n0 = ((w * w0).powi(2) + wd0 * wd0).sqrt();
            let bound =
                2.0 * xi * max_s / w + w * (n0 + max_ds * (1.0 + 2.0 * xi) / (w * w) / (1.0 - rho));
            let err = (sa - pga).abs();
            eprintln!(
                "{} xi={xi}: |Sa(0.001)-PGA| = {err:.3e} m/s2, bound {bound:.3e} ({:.3} % of PGA)",
                rec.name,
                100.0 * bound / pga
            );
            assert!(err <= bound * (1.0 + 1e-9), "{}: {err} > {bound}", rec.name);
            assert!(
                bound <= 0.02 * pga,
                "bound not informative for {}",
                rec.name
            );
        }
    }
}

/// Very long period: Sd → PGD.
///
/// Tolerance (rigorous): the absolute displacement x = u + d_g obeys
/// ẍ + 2ξωẋ + ω²x = ω²d_g + 2ξω v_g from rest, so
/// x(t) = ∫₀ᵗ h(t−s)ω²d_g ds + 2ξω∫₀ᵗ h'(t−s) d_g ds (the v_g term integrated
/// by parts, h(0) = d_g(0) = 0). With |h(τ)| ≤ τ and |h'(τ)| ≤ 1/√(1−ξ²),
/// |Sd − PGD| ≤ max|x| ≤ PGD·((ωt_d)²/2 + 2ξωt_d/√(1−ξ²)), t_d the record
/// duration. (A 1 % margin covers the continuous-time peak of d_g exceeding
/// the sampled PGD by O(dt²).) For T ≥ 1000·t_d this bound is < 1 % of PGD
/// and is also asserted to be so; shorter multiples check the bound only.
#[test]
fn very_long_period_sd_tends_to_pgd() {
    for rec in common::load_all() {
        let gm = GroundMotion::new(&rec.accel, rec.dt).unwrap();
        let p = peak_ground_motion(&gm);
        let td = gm.duration();
        for &mult in &[10.0, 100.0, 1000.0, 10_000.0] {
            for &xi in &[0.0, 0.05, 0.2] {
                let t = mult * td;
                let wt = 2.0 * PI / t * td;
                let s = response_spectrum(&gm, &SpectrumSettings::new(vec![t], xi).unwrap());
                let rel_bound = 1.01 * (wt * wt / 2.0 + 2.0 * xi * wt / (1.0 - xi * xi).sqrt());
                let err = (s.sd[0] - p.pgd).abs() / p.pgd;
                assert!(
                    err <= rel_bound + 1e-12,
                    "{} T={t} xi={xi}: Sd {} PGD {} rel err {err:e} > bound {rel_bound:e}",
                    rec.name,
                    s.sd[0],
                    p.pgd
                );
                if mult >= 1000.0 {
                    assert!(rel_bound <= 0.01, "{}: bound {rel_bound}", rec.name);
                }
            }
        }
    }
}

/// Harmonic input a = A sin Ωt: the late-time amplitude of u equals the
/// closed-form steady state A/ω²/√((1−β²)² + (2ξβ)²), β = Ω/ω.
///
/// Tolerance 1e-4 relative. Error budget: the transient decays as
/// e^{−ξωt} (< 2e-7 at t = 50 s for every case); the piecewise-linear
/// interpolation of the sine scales its fundamental by
/// sinc²(ΩΔt/2) ≈ 1 − (ΩΔt)²/12 ≤ 2e-6 off; taking the peak over samples
/// costs ≤ (ΩΔt)²/8 ≤ 3e-6.
#[test]
fn harmonic_steady_state_amplitude() {
    let dt = 0.0005;
    let n = (60.0 / dt) as usize + 1;
    let amp = 2.5;
    // (T, ξ, forcing frequency in Hz)
    let cases = [
        (0.5, 0.05, 1.0),
        (1.0, 0.05, 1.0),
        (2.0, 0.2, 1.5),
        (0.2, 0.02, 1.0),
    ];
    for &(t, xi, f_hz) in &cases {
        let big_w = 2.0 * PI * f_hz;
        let a: Vec<f64> = (0..n)
            .map(|i| amp * (big_w * i as f64 * dt).sin())
            .collect();
        let gm = GroundMotion::new(&a, dt).unwrap();
        let h = sdof_history(&gm, t, xi).unwrap();
        let w = 2.0 * PI / t;
        let beta = big_w / w;
        let expected =
            amp / (w * w) / ((1.0 - beta * beta).powi(2) + (2.0 * xi * beta).powi(2)).sqrt();
        let start = (55.0 / dt) as usize;
        let peak = h.displacement[start..]
            .iter()
            .fold(0.0_f64, |m, u| m.max(u.abs()));
        let e = common::rel(peak, expected, 0.0);
        eprintln!("T={t} xi={xi} beta={beta:.3}: rel err {e:.2e}");
        assert!(e <= 1e-4, "T={t} xi={xi}: {peak} vs {expected} (rel {e:e})");
        // Velocity amplitude Ω·U as well.
        let vpeak = h.velocity[start..]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(common::rel(vpeak, big_w * expected, 0.0) <= 1e-4);
    }
}

/// Undamped free vibration after a pulse conserves E = u̇² + ω²u²
/// (source: energy integral of ü + ω²u = 0). Tolerance 1e-10 relative,
/// i.e. round-off accumulated over 2000 steps; covers both the series
/// (ωΔt < 1) and the closed-form (ωΔt ≥ 1) coefficient branches.
#[test]
fn undamped_free_vibration_conserves_energy() {
    let dt = 0.01;
    let pulse = 50; // 0.5 s half-sine, then 20 s of zeros
    let a: Vec<f64> = (0..pulse + 2000)
        .map(|i| {
            if i < pulse {
                (PI * i as f64 / pulse as f64).sin()
            } else {
                0.0
            }
        })
        .collect();
    let gm = GroundMotion::new(&a, dt).unwrap();
    for &t in &[0.005, 0.02, 0.3, 1.0, 5.0, 50.0] {
        let w = 2.0 * PI / t;
        let h = sdof_history(&gm, t, 0.0).unwrap();
        let energy = |i: usize| h.velocity[i].powi(2) + (w * h.displacement[i]).powi(2);
        let e0 = energy(pulse);
        assert!(e0 > 0.0);
        for i in pulse..a.len() {
            assert!(common::rel(energy(i), e0, 0.0) <= 1e-10, "T={t} step {i}");
        }
    }
}
