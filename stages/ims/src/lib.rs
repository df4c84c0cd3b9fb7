//! # rockfrag-ims — ground-motion intensity measures
//!
//! Pure computation of the intensity measures (IMs) used by the rockfrag
//! fragility pipeline for rocking structures (Giouvanidis-type rocking
//! blocks, post-tensioned rocking walls and their inerter-protected
//! variants; see the 2020 thesis, §3.7 and §4.4.2). The crate performs no
//! I/O and depends on no other rockfrag crate: its input is a uniformly
//! sampled ground acceleration in m/s² and a time step in s, and every
//! output is in SI units.
//!
//! ## Principal types and functions
//!
//! * [`GroundMotion`] — a borrowed, validated record (`&[f64]` + `dt`).
//! * [`peak_ground_motion`] / [`pga`] / [`pgv`] / [`pgd`] — peak values.
//! * [`SpectrumSettings`], [`response_spectrum`] → [`Spectrum`] — elastic
//!   spectra (`Sd`, `PSV`, pseudo-`Sa`); [`sa_at_period`] for `Sa(T1)`;
//!   [`sdof_history`] → [`SdofHistory`]; [`log_spaced_periods`].
//! * [`uniform_duration`], [`dimensionless_uniform_duration`] — `t_uni`, `p·t_uni`.
//! * [`arias_intensity`], [`husid`], [`cav`], [`significant_duration`].
//! * [`ImSettings`], [`compute`] → [`IntensityMeasures`] — everything at once.
//! * [`ImsError`] — the single error type.
//!
//! ## Signal model
//!
//! The record `a_i = a(i·dt)`, `i = 0 … n−1`, is interpreted as the
//! **piecewise-linear** function through its samples, on `[0, (n−1)dt]`,
//! starting from rest. Every measure below is computed *exactly* for that
//! function (no additional discretisation error); peaks of response
//! quantities are maxima over the samples.
//!
//! ## Governing equations
//!
//! **Peaks.** `PGA = max|a_i|`, `PGV = max|v_i|`, `PGD = max|d_i|` with
//!
//! ```text
//! v_{i+1} = v_i + (a_i + a_{i+1})·dt/2
//! d_{i+1} = d_i + v_i·dt + (2a_i + a_{i+1})·dt²/6,   v_0 = d_0 = 0.
//! ```
//!
//! **Elastic spectra (Nigam & Jennings 1969).** The relative displacement
//! `u` of a linear oscillator of natural period `T` (`ω = 2π/T`) and damping
//! ratio `0 <= ξ < 1` obeys `ü + 2ξωu̇ + ω²u = −a(t)`, `u(0) = u̇(0) = 0`.
//! Because `a` is linear on each step the solution is advanced exactly by
//!
//! ```text
//! x_{i+1} = A·x_i + B·[a_i, a_{i+1}]ᵀ,     x = [u, u̇]ᵀ,
//! ```
//!
//! with `ω_d = ω√(1−ξ²)`, `E = e^{−ξωΔt}`, `S = sin ω_dΔt`, `C = cos ω_dΔt`:
//!
//! ```text
//! a11 = E(ξ/√(1−ξ²)·S + C)          a12 = E·S/ω_d
//! a21 = −ω/√(1−ξ²)·E·S              a22 = E(C − ξ/√(1−ξ²)·S)
//! b11 = E[((2ξ²−1)/(ω²Δt) + ξ/ω)·S/ω_d + (2ξ/(ω³Δt) + 1/ω²)·C] − 2ξ/(ω³Δt)
//! b12 = −E[(2ξ²−1)/(ω²Δt)·S/ω_d + 2ξ/(ω³Δt)·C] − 1/ω² + 2ξ/(ω³Δt)
//! b21 = E[((2ξ²−1)/(ω²Δt) + ξ/ω)(C − ξ/√(1−ξ²)·S)
//!         − (2ξ/(ω³Δt) + 1/ω²)(ω_d·S + ξω·C)] + 1/(ω²Δt)
//! b22 = −E[(2ξ²−1)/(ω²Δt)(C − ξ/√(1−ξ²)·S) − 2ξ/(ω³Δt)(ω_d·S + ξω·C)] − 1/(ω²Δt)
//! ```
//!
//! The implementation evaluates the same coefficients through the impulse
//! response `h(τ) = e^{−ξωτ} sin(ω_dτ)/ω_d` and its moments
//! `I0 = ∫₀^Δt h`, `I1 = ∫₀^Δt τh`
//! (`b11 = −I1/Δt`, `b12 = I1/Δt − I0`, `b21 = I0/Δt − h(Δt)`,
//! `b22 = −I0/Δt`), switching to the Taylor series of `h` when `ωΔt < 1`
//! to avoid the catastrophic cancellation of the `1/(ω³Δt)` terms at long
//! periods. Then `Sd = max_i|u_i|`, `PSV = ω·Sd`, `Sa = ω²·Sd`
//! (pseudo-acceleration). `T = 0` is a rigid oscillator: `Sd = 0`,
//! `Sa = PGA`.
//!
//! **Uniform duration** (Dimitrakopoulos & DeJong 2012; thesis §3.7.1,
//! Fig. 3.18, and §4.4.2): "the sum of the time intervals during which the
//! ground acceleration exceeds the limit to cause uplifting",
//!
//! ```text
//! t_uni(a_c) = |{t : |a(t)| > a_c}|,    a_c > 0,
//! ```
//!
//! with threshold crossings located exactly on the linear segments; the
//! dimensionless form is `p·t_uni` with `p` the rocking frequency parameter.
//!
//! **Arias intensity** (Arias 1970) and **Husid curve**:
//! `Ia = π/(2g)·∫₀^T a² dt`, `g` = [`STANDARD_GRAVITY`], with
//! `∫ a² dt = dt·(a_i² + a_i·a_{i+1} + a_{i+1}²)/3` per interval.
//!
//! **Cumulative absolute velocity** (EPRI 1988): `CAV = ∫₀^T |a| dt`, per
//! interval `dt(|a_i| + |a_{i+1}|)/2` without sign change and
//! `dt(a_i² + a_{i+1}²)/(2(|a_i| + |a_{i+1}|))` with one.
//!
//! **Significant duration** (Trifunac & Brady 1975):
//! `D_lo-hi = t(hi) − t(lo)`, `t(f) = min{t : Ia(t) >= f·Ia(T)}`; the Husid
//! curve is the exact cubic within each interval and is inverted exactly
//! (to machine precision), not linearly interpolated. `D5-95` uses
//! `lo = 0.05`, `hi = 0.95`.
//!
//! ## References
//!
//! * Nigam, N. C. & Jennings, P. C. (1969). Calculation of response spectra
//!   from strong-motion earthquake records. *Bull. Seismol. Soc. Am.* 59(2),
//!   909–922.
//! * Arias, A. (1970). A measure of earthquake intensity. In R. J. Hansen
//!   (ed.), *Seismic Design for Nuclear Power Plants*, MIT Press, 438–483.
//! * EPRI (1988). *A criterion for determining exceedance of the operating
//!   basis earthquake*. Report NP-5930, Electric Power Research Institute.
//! * Trifunac, M. D. & Brady, A. G. (1975). A study on the duration of strong
//!   earthquake ground motion. *Bull. Seismol. Soc. Am.* 65(3), 581–626.
//! * Dimitrakopoulos, E. G. & DeJong, M. J. (2012). Revisiting the rocking
//!   block: closed-form solutions and similarity laws. *Proc. R. Soc. A*
//!   468, 2294–2318; and Dimitrakopoulos & Paraskeva (2015), *EESD* 44,
//!   on dimensionless fragility curves and `t_uni`.
//! * Giouvanidis, A. I. & Dimitrakopoulos, E. G. (2017), rocking-structure
//!   intensity measures; the 2020 PhD thesis on rocking structures with
//!   inerters (§3.7, §4.4.2), which adopts `p·t_uni` as the demand IM.

#![deny(missing_docs)]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

mod duration;
mod energy;
mod error;
mod ground_motion;
mod measures;
mod peaks;
mod sdof;
mod spectrum;

pub use duration::{dimensionless_uniform_duration, significant_duration, uniform_duration};
pub use energy::{arias_intensity, cav, husid, integral_of_squared_acceleration};
pub use error::ImsError;
pub use ground_motion::GroundMotion;
pub use measures::{compute, ImSettings, IntensityMeasures};
pub use peaks::{
    ground_displacement, ground_velocity, peak_ground_motion, pga, pgd, pgv, PeakGroundMotion,
};
pub use sdof::{sdof_history, SdofHistory};
pub use spectrum::{
    log_spaced_periods, response_spectrum, sa_at_period, Spectrum, SpectrumSettings,
};

/// Standard acceleration of gravity (m/s²), used in the Arias intensity.
///
/// Equal to `rockfrag_records::STANDARD_GRAVITY` (9.80665 m/s², the CGPM
/// 1901 conventional value); duplicated here so that this crate has no
/// dependency on other rockfrag crates.
pub const STANDARD_GRAVITY: f64 = 9.80665;
