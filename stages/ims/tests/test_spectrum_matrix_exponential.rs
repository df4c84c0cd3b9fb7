//! Independent reference for the response spectrum: the exact discrete state
//! transition of the SDOF under piecewise-linear forcing, obtained from
//! nalgebra's matrix exponential of the augmented (Van Loan) 4×4 matrix.
//!
//! Reference: for ẋ = F x + g a(t) with a linear on a step, the augmented
//! state y = [ω u, u̇, a, r] with r = a_{i+1} − a_i obeys ẏ = M y,
//!
//! ```text
//!        [  0     ω     0    0   ]
//!   M =  [ −ω  −2ξω    −1    0   ]      so  y_{i+1} = exp(M Δt) y_i
//!        [  0     0     0   1/Δt ]
//!        [  0     0     0    0   ]
//! ```
//!
//! (u is scaled by ω so that the matrix is well balanced for the Padé
//! scaling-and-squaring algorithm). This shares no code or formula with the
//! crate's Nigam–Jennings coefficients.
//!
//! Tolerance: 1e-6 relative (brief requirement) on Sd, PSV and Sa, at 100
//! log-spaced periods 0.02–10 s, damping 0, 2 %, 5 %, 20 %, on four real
//! PEER records (catalogue/data/records). Observed agreement is ~1e-12.

mod common;

use nalgebra::Matrix4;
use rockfrag_ims::{log_spaced_periods, response_spectrum, GroundMotion, SpectrumSettings};

/// Sd by the matrix-exponential reference.
fn reference_sd(accel: &[f64], dt: f64, period: f64, xi: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI / period;
    #[rustfmt::skip]
    let m = Matrix4::new(
        0.0,      w * dt,            0.0, 0.0,
        -w * dt, -2.0 * xi * w * dt, -dt, 0.0,
        0.0,      0.0,               0.0, 1.0,
        0.0,      0.0,               0.0, 0.0,
    );
    let phi = m.exp();
    let (p00, p01, p02, p03) = (phi[(0, 0)], phi[(0, 1)], phi[(0, 2)], phi[(0, 3)]);
    let (p10, p11, p12, p13) = (phi[(1, 0)], phi[(1, 1)], phi[(1, 2)], phi[(1, 3)]);
    let (mut wu, mut v, mut peak) = (0.0_f64, 0.0_f64, 0.0_f64);
    for s in accel.windows(2) {
        let (a, r) = (s[0], s[1] - s[0]);
        let wu_n = p00 * wu + p01 * v + p02 * a + p03 * r;
        let v_n = p10 * wu + p11 * v + p12 * a + p13 * r;
        wu = wu_n;
        v = v_n;
        peak = peak.max(wu.abs());
    }
    peak / w
}

#[test]
fn spectrum_matches_matrix_exponential_on_real_records() {
    let periods = log_spaced_periods(0.02, 10.0, 100).unwrap();
    let mut worst = 0.0_f64;
    for rec in common::load_all() {
        let gm = GroundMotion::new(&rec.accel, rec.dt).unwrap();
        for &xi in &[0.0, 0.02, 0.05, 0.20] {
            let settings = SpectrumSettings::new(periods.clone(), xi).unwrap();
            let s = response_spectrum(&gm, &settings);
            assert_eq!(s.periods, periods);
            assert_eq!(s.damping, xi);
            for (k, &t) in periods.iter().enumerate() {
                let w = 2.0 * std::f64::consts::PI / t;
                let sd_ref = reference_sd(&rec.accel, rec.dt, t, xi);
                assert!(sd_ref > 0.0);
                let e_sd = common::rel(s.sd[k], sd_ref, 0.0);
                let e_psv = common::rel(s.psv[k], w * sd_ref, 0.0);
                let e_sa = common::rel(s.sa[k], w * w * sd_ref, 0.0);
                let e = e_sd.max(e_psv).max(e_sa);
                assert!(
                    e <= 1e-6,
                    "{} xi={xi} T={t}: Sd {} vs {} (rel {e:e})",
                    rec.name,
                    s.sd[k],
                    sd_ref
                );
                worst = worst.max(e);
            }
        }
    }
    eprintln!("worst relative deviation from matrix-exponential reference: {worst:e}");
}
