//! Exact Nigam–Jennings (1969) stepping of a linear SDOF oscillator under a
//! piecewise-linear ground acceleration.
//!
//! For `ü + 2ξωu̇ + ω²u = −a_g(t)` with `a_g` linear on `[t_i, t_i + Δt]`,
//!
//! ```text
//! [u_{i+1}]   [a11 a12] [u_i]   [b11 b12] [a_i    ]
//! [v_{i+1}] = [a21 a22] [v_i] + [b21 b22] [a_{i+1}]
//! ```
//!
//! The coefficients are written here in terms of the impulse response
//! `h(τ) = e^{−ξωτ} sin(ω_d τ)/ω_d` (`ω_d = ω√(1−ξ²)`) and its first two
//! moments over one step, `I0 = ∫₀^Δt h dτ`, `I1 = ∫₀^Δt τ h dτ`:
//!
//! ```text
//! a11 = h'(Δt) + 2ξω h(Δt)   a12 = h(Δt)
//! a21 = −ω² h(Δt)            a22 = h'(Δt)
//! b11 = −I1/Δt               b12 = I1/Δt − I0
//! b21 = I0/Δt − h(Δt)        b22 = −I0/Δt
//! ```
//!
//! which is algebraically identical to the closed-form table of Nigam &
//! Jennings (1969) (checked in this module's unit tests), with
//! `I0 = (1 − a11)/ω²` and `I1 = Δt·I0 − (Δt − h − 2ξω I0)/ω²`.
//!
//! The textbook closed form subtracts terms of size `1/(ω³Δt)` to produce
//! results of size `Δt²`, which loses about `log10((ωΔt)^-2)` digits for
//! long periods / fine sampling. When `ωΔt < 1` the four quantities `h`,
//! `h'`, `I0`, `I1` are therefore evaluated from the (entire, rapidly
//! converging) Taylor series of `h` instead, summed to machine precision.
//! Both branches are exact representations of the same coefficients.

use serde::{Deserialize, Serialize};

use crate::error::ImsError;
use crate::ground_motion::GroundMotion;

/// Below this value of `ω·Δt` the series branch is used.
const SERIES_LIMIT: f64 = 1.0;
/// Hard cap on series terms (convergence needs ≈ 20 for `ωΔt < 1`).
const MAX_TERMS: usize = 64;

/// Step coefficients of the exact recurrence for one `(ω, ξ, Δt)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NjCoefficients {
    pub a11: f64,
    pub a12: f64,
    pub a21: f64,
    pub a22: f64,
    pub b11: f64,
    pub b12: f64,
    pub b21: f64,
    pub b22: f64,
}

impl NjCoefficients {
    /// All-zero coefficients: a state that stays at rest (used for padding
    /// and for rigid oscillators).
    pub(crate) const ZERO: Self = Self {
        a11: 0.0,
        a12: 0.0,
        a21: 0.0,
        a22: 0.0,
        b11: 0.0,
        b12: 0.0,
        b21: 0.0,
        b22: 0.0,
    };

    /// Coefficients for circular frequency `omega > 0`, damping `0 <= xi < 1`
    /// and time step `dt > 0`. Returns `None` if the frequency is so high
    /// that a coefficient is not representable (the oscillator is then
    /// rigid to machine precision).
    pub(crate) fn new(omega: f64, xi: f64, dt: f64) -> Option<Self> {
        let x = omega * dt;
        let (h, hp, i0, i1) = if x < SERIES_LIMIT {
            series_moments(omega, xi, dt)
        } else {
            closed_form_moments(omega, xi, dt)
        };
        let w2 = omega * omega;
        let c = Self {
            a11: hp + 2.0 * xi * omega * h,
            a12: h,
            a21: -w2 * h,
            a22: hp,
            b11: -i1 / dt,
            b12: i1 / dt - i0,
            b21: i0 / dt - h,
            b22: -i0 / dt,
        };
        let all_finite = [c.a11, c.a12, c.a21, c.a22, c.b11, c.b12, c.b21, c.b22]
            .iter()
            .all(|v| v.is_finite());
        all_finite.then_some(c)
    }
}

impl NjCoefficients {
    /// One exact step: `(u_i, v_i, a_i, a_{i+1}) -> (u_{i+1}, v_{i+1})`.
    /// The spectrum kernel uses the same association of the sums, so both
    /// give bit-identical results.
    #[inline]
    pub(crate) fn step(&self, u: f64, v: f64, a0: f64, a1: f64) -> (f64, f64) {
        (
            self.a11 * u + self.a12 * v + (self.b11 * a0 + self.b12 * a1),
            self.a21 * u + self.a22 * v + (self.b21 * a0 + self.b22 * a1),
        )
    }
}

/// `(h(Δt), h'(Δt), I0, I1)` from the closed form (used for `ωΔt >= 1`).
fn closed_form_moments(omega: f64, xi: f64, dt: f64) -> (f64, f64, f64, f64) {
    let wd = omega * (1.0 - xi * xi).sqrt();
    let e = (-xi * omega * dt).exp();
    let (s, c) = (wd * dt).sin_cos();
    let h = e * s / wd;
    let hp = e * (c - xi * omega * s / wd);
    let g = hp + 2.0 * xi * omega * h;
    let w2 = omega * omega;
    let i0 = (1.0 - g) / w2;
    let i1 = dt * i0 - (dt - h - 2.0 * xi * omega * i0) / w2;
    (h, hp, i0, i1)
}

/// `(h(Δt), h'(Δt), I0, I1)` from the Taylor series of `h` (used for
/// `ωΔt < 1`). With `d_k = c_k Δt^k` the coefficients of `h(τ) = Σ c_k τ^k`
/// obey `d_0 = 0`, `d_1 = Δt` and
/// `d_{k+2} = −(2ξx(k+1) d_{k+1} + x² d_k)/((k+2)(k+1))`, `x = ωΔt`.
fn series_moments(omega: f64, xi: f64, dt: f64) -> (f64, f64, f64, f64) {
    let x = omega * dt;
    let (mut d_prev, mut d_cur) = (0.0_f64, dt); // d_{k-1}, d_k with k = 1
    let (mut h, mut hp_dt, mut i0_dt, mut i1_dt2) = (0.0, 0.0, 0.0, 0.0);
    let mut k = 1usize;
    loop {
        let kf = k as f64;
        h += d_cur;
        hp_dt += kf * d_cur;
        i0_dt += d_cur / (kf + 1.0);
        i1_dt2 += d_cur / (kf + 2.0);
        // Next coefficient: d_{k+1} from d_k and d_{k-1} (recurrence with k -> k-1).
        let d_next = -(2.0 * xi * x * kf * d_cur + x * x * d_prev) / ((kf + 1.0) * kf);
        d_prev = d_cur;
        d_cur = d_next;
        k += 1;
        let small = (d_cur.abs() + d_prev.abs()) * (k as f64) <= f64::EPSILON * 1e-3 * dt;
        if small || k >= MAX_TERMS {
            break;
        }
    }
    (h, hp_dt / dt, i0_dt * dt, i1_dt2 * dt * dt)
}

/// Relative displacement and velocity histories of one oscillator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SdofHistory {
    /// Relative displacement `u_i` at the samples (m).
    pub displacement: Vec<f64>,
    /// Relative velocity `u̇_i` at the samples (m/s).
    pub velocity: Vec<f64>,
}

pub(crate) fn check_period(index: usize, value: f64) -> Result<(), ImsError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ImsError::InvalidPeriod { index, value })
    }
}

pub(crate) fn check_damping(value: f64) -> Result<(), ImsError> {
    if (0.0..1.0).contains(&value) {
        Ok(())
    } else {
        Err(ImsError::InvalidDamping { value })
    }
}

/// Coefficients for `period` (s) or `None` if the oscillator is rigid
/// (`period == 0`, or so short that `ω` overflows the coefficients).
pub(crate) fn coefficients_for_period(period: f64, xi: f64, dt: f64) -> Option<NjCoefficients> {
    if period <= 0.0 {
        return None;
    }
    let omega = 2.0 * std::f64::consts::PI / period;
    if !omega.is_finite() {
        return None;
    }
    NjCoefficients::new(omega, xi, dt)
}

/// Relative displacement and velocity of the SDOF oscillator of natural
/// `period` (s) and damping ratio `damping`, starting from rest, at every
/// sample of `gm`, by the exact Nigam–Jennings recurrence.
///
/// A rigid oscillator (`period == 0`) has zero relative response.
///
/// # Errors
/// [`ImsError::InvalidPeriod`] (index 0) or [`ImsError::InvalidDamping`].
pub fn sdof_history(
    gm: &GroundMotion<'_>,
    period: f64,
    damping: f64,
) -> Result<SdofHistory, ImsError> {
    check_period(0, period)?;
    check_damping(damping)?;
    let n = gm.len();
    let Some(c) = coefficients_for_period(period, damping, gm.dt()) else {
        return Ok(SdofHistory {
            displacement: vec![0.0; n],
            velocity: vec![0.0; n],
        });
    };
    let mut displacement = Vec::with_capacity(n);
    let mut velocity = Vec::with_capacity(n);
    let (mut u, mut v) = (0.0_f64, 0.0_f64);
    displacement.push(u);
    velocity.push(v);
    for w in gm.accel().windows(2) {
        let (a0, a1) = (w[0], w[1]);
        (u, v) = c.step(u, v, a0, a1);
        displacement.push(u);
        velocity.push(v);
    }
    Ok(SdofHistory {
        displacement,
        velocity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coefficient table exactly as printed by Nigam & Jennings (1969)
    /// (also e.g. Chopra, *Dynamics of Structures*, §5.2, adapted to the
    /// forcing `−a_g`).
    fn nigam_jennings_literal(w: f64, xi: f64, dt: f64) -> NjCoefficients {
        let wd = w * (1.0 - xi * xi).sqrt();
        let r = xi / (1.0 - xi * xi).sqrt();
        let e = (-xi * w * dt).exp();
        let (s, c) = (wd * dt).sin_cos();
        let t1 = (2.0 * xi * xi - 1.0) / (w * w * dt);
        let t2 = 2.0 * xi / (w * w * w * dt);
        NjCoefficients {
            a11: e * (r * s + c),
            a12: e * s / wd,
            a21: -w / (1.0 - xi * xi).sqrt() * e * s,
            a22: e * (c - r * s),
            b11: e * ((t1 + xi / w) * s / wd + (t2 + 1.0 / (w * w)) * c) - t2,
            b12: -e * (t1 * s / wd + t2 * c) - 1.0 / (w * w) + t2,
            b21: e * ((t1 + xi / w) * (c - r * s) - (t2 + 1.0 / (w * w)) * (wd * s + xi * w * c))
                + 1.0 / (w * w * dt),
            b22: -e * (t1 * (c - r * s) - t2 * (wd * s + xi * w * c)) - 1.0 / (w * w * dt),
        }
    }

    fn close(a: f64, b: f64, scale: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * scale
    }

    fn assert_same(c: &NjCoefficients, r: &NjCoefficients, w: f64, dt: f64, tol: f64) {
        // Natural scales of the entries: A ~ (1, dt, ω, 1); B ~ (min(dt², 1/ω²), ..., dt or 1/(ω²dt)).
        let sb = (dt * dt).min(1.0 / (w * w));
        let sv = dt.min(1.0 / (w * w * dt));
        assert!(close(c.a11, r.a11, 1.0, tol), "a11 {} {}", c.a11, r.a11);
        assert!(close(c.a12, r.a12, dt.min(1.0 / w), tol), "a12");
        assert!(close(c.a21, r.a21, w.min(w * w * dt), tol), "a21");
        assert!(close(c.a22, r.a22, 1.0, tol), "a22");
        assert!(close(c.b11, r.b11, sb, tol), "b11 {} {}", c.b11, r.b11);
        assert!(close(c.b12, r.b12, sb, tol), "b12 {} {}", c.b12, r.b12);
        assert!(close(c.b21, r.b21, sv, tol), "b21 {} {}", c.b21, r.b21);
        assert!(close(c.b22, r.b22, sv, tol), "b22 {} {}", c.b22, r.b22);
    }

    #[test]
    fn matches_literal_nigam_jennings_table() {
        // Where the literal table is well conditioned (ωΔt from 0.3 to 60)
        // both branches must agree with it to ~1e-10 of the entry scale.
        for &xi in &[0.0, 0.02, 0.05, 0.2, 0.7, 0.95] {
            for &x in &[0.3, 0.7, 0.99, 1.0, 1.5, 3.0, 10.0, 60.0] {
                let dt = 0.01;
                let w = x / dt;
                let c = NjCoefficients::new(w, xi, dt).unwrap();
                let r = nigam_jennings_literal(w, xi, dt);
                assert_same(&c, &r, w, dt, 1e-10);
            }
        }
    }

    #[test]
    fn series_and_closed_form_agree_at_the_switch() {
        for &xi in &[0.0, 0.05, 0.5] {
            for &x in &[0.5, 1.0, 2.0] {
                let dt = 0.02;
                let w = x / dt;
                let (h1, hp1, a1, b1) = series_moments(w, xi, dt);
                let (h2, hp2, a2, b2) = closed_form_moments(w, xi, dt);
                assert!((h1 - h2).abs() <= 1e-13 * dt);
                assert!((hp1 - hp2).abs() <= 1e-13);
                assert!((a1 - a2).abs() <= 1e-12 * dt * dt);
                assert!((b1 - b2).abs() <= 1e-12 * dt * dt * dt);
            }
        }
    }

    #[test]
    fn free_mass_limit() {
        // ω → 0: u_{i+1} = u + vΔt − (2a_i + a_{i+1})Δt²/6, v_{i+1} = v − (a_i + a_{i+1})Δt/2.
        let dt = 0.01;
        let c = NjCoefficients::new(1e-9, 0.05, dt).unwrap();
        // Corrections are O(ξωΔt) = 5e-13 relative.
        assert!((c.a11 - 1.0).abs() < 1e-12);
        assert!((c.a12 - dt).abs() < 1e-12 * dt);
        assert!((c.b11 + dt * dt / 3.0).abs() < 1e-12 * dt * dt);
        assert!((c.b12 + dt * dt / 6.0).abs() < 1e-12 * dt * dt);
        assert!((c.b21 + dt / 2.0).abs() < 1e-12 * dt);
        assert!((c.b22 + dt / 2.0).abs() < 1e-12 * dt);
    }

    #[test]
    fn rigid_and_invalid() {
        let a = [0.0, 1.0, 0.0];
        let gm = GroundMotion::new(&a, 0.01).unwrap();
        let h = sdof_history(&gm, 0.0, 0.05).unwrap();
        assert_eq!(h.displacement, vec![0.0; 3]);
        assert!(coefficients_for_period(1e-320, 0.05, 0.01).is_none());
        assert_eq!(
            sdof_history(&gm, -1.0, 0.05),
            Err(ImsError::InvalidPeriod {
                index: 0,
                value: -1.0
            })
        );
        assert_eq!(
            sdof_history(&gm, 1.0, 1.0),
            Err(ImsError::InvalidDamping { value: 1.0 })
        );
        assert!(sdof_history(&gm, 1.0, f64::NAN).is_err());
    }
}
