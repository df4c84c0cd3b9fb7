//! Ground excitations: analytical pulses, harmonic motion, free vibration and sampled records.
//!
//! Every excitation is a horizontal ground acceleration `a_g(t)` in m/s², defined for `t >= 0`,
//! right-continuous (at a jump the value *after* the jump is returned), and zero outside its
//! support. The [`Excitation`] trait also exposes where `a_g` or its first derivative is
//! discontinuous, so that the integrator never steps across such a point (an explicit Runge–Kutta
//! step across a kink loses its order and its error estimate becomes meaningless).
//!
//! Sampled records ([`SampledMotion`]) are piecewise linear: every sample is a kink. Listing every
//! sample as a breakpoint would allocate a vector of the record's length per call, so instead the
//! trait's [`Excitation::next_breakpoint`] is overridden to compute the next sample time
//! arithmetically; the integrator asks for the next breakpoint before every step and clamps the
//! step onto it. Steps therefore never straddle a sample interval, at no allocation cost.

use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, positive, RockingError};

/// A horizontal ground acceleration history.
pub trait Excitation {
    /// Ground acceleration at time `t` (s), in m/s². Right-continuous at jumps; zero for `t < 0`.
    fn acceleration(&self, t: f64) -> f64;
    /// Duration of the analysis window (s): simulations run from 0 to this time.
    fn duration(&self) -> f64;
    /// Isolated times (s, ascending) where `a_g` or its derivative is discontinuous.
    ///
    /// Sampled records return only their end time; their per-sample kinks are served by
    /// [`Excitation::next_breakpoint`].
    fn breakpoints(&self) -> Vec<f64>;
    /// The first breakpoint strictly after `t`, if any. The default searches [`Excitation::breakpoints`].
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.breakpoints().into_iter().find(|&b| b > t)
    }
    /// Largest scanning step (s) such that, between breakpoints, `a_g` has at most one local
    /// extremum per step. Used to detect uplift of a body at rest (threshold crossings of `|a_g|`)
    /// without missing short exceedances.
    fn max_scan_step(&self) -> f64;
    /// Whether `a_g` is linear between consecutive breakpoints (so its extrema over an interval are
    /// at the interval ends). Default `false`.
    fn is_piecewise_linear(&self) -> bool {
        false
    }
}

fn pulse_period(circular_frequency: f64) -> f64 {
    2.0 * std::f64::consts::PI / circular_frequency
}

/// One full cycle of a sine: `a_g(t) = a·sin(ω_g t)` for `0 <= t < 2π/ω_g`, zero afterwards
/// (thesis §3.4–3.5, "single sine pulse" of amplitude `a_g` and circular frequency `ω_g`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SinePulseRaw")]
pub struct SinePulse {
    amplitude: f64,
    circular_frequency: f64,
    duration: f64,
}
validated_serde!(SinePulse, SinePulseRaw { amplitude: f64, circular_frequency: f64, duration: f64 }, SinePulse::new);

impl SinePulse {
    /// Pulse of amplitude `amplitude` (m/s², any sign), circular frequency `circular_frequency`
    /// (rad/s, > 0), analysed over `[0, duration]` (s, > 0; may exceed the pulse period to follow
    /// the free rocking after the pulse).
    pub fn new(amplitude: f64, circular_frequency: f64, duration: f64) -> Result<Self, RockingError> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            circular_frequency: positive("circular_frequency", circular_frequency)?,
            duration: positive("duration", duration)?,
        })
    }
    /// Amplitude `a_g` (m/s²).
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }
    /// Circular frequency `ω_g` (rad/s).
    pub fn circular_frequency(&self) -> f64 {
        self.circular_frequency
    }
    /// Pulse period `2π/ω_g` (s).
    pub fn period(&self) -> f64 {
        pulse_period(self.circular_frequency)
    }
}

impl Excitation for SinePulse {
    fn acceleration(&self, t: f64) -> f64 {
        if (0.0..self.period()).contains(&t) {
            self.amplitude * (self.circular_frequency * t).sin()
        } else {
            0.0
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        vec![self.period()]
    }
    fn max_scan_step(&self) -> f64 {
        self.period() / 16.0
    }
}

/// One full cycle of a cosine: `a_g(t) = a·cos(ω_g t)` for `0 <= t < 2π/ω_g`, zero afterwards
/// (thesis §3.4–3.5, "single cosine pulse"). The acceleration jumps from 0 to `a` at `t = 0` and
/// from `a` to 0 at the end of the pulse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "CosinePulseRaw")]
pub struct CosinePulse {
    amplitude: f64,
    circular_frequency: f64,
    duration: f64,
}
validated_serde!(CosinePulse, CosinePulseRaw { amplitude: f64, circular_frequency: f64, duration: f64 }, CosinePulse::new);

impl CosinePulse {
    /// See [`SinePulse::new`]; same arguments and validation.
    pub fn new(amplitude: f64, circular_frequency: f64, duration: f64) -> Result<Self, RockingError> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            circular_frequency: positive("circular_frequency", circular_frequency)?,
            duration: positive("duration", duration)?,
        })
    }
    /// Amplitude `a_g` (m/s²).
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }
    /// Circular frequency `ω_g` (rad/s).
    pub fn circular_frequency(&self) -> f64 {
        self.circular_frequency
    }
    /// Pulse period `2π/ω_g` (s).
    pub fn period(&self) -> f64 {
        pulse_period(self.circular_frequency)
    }
}

impl Excitation for CosinePulse {
    fn acceleration(&self, t: f64) -> f64 {
        if (0.0..self.period()).contains(&t) {
            self.amplitude * (self.circular_frequency * t).cos()
        } else {
            0.0
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        vec![self.period()]
    }
    fn max_scan_step(&self) -> f64 {
        self.period() / 16.0
    }
}

/// Symmetric Ricker wavelet, thesis eq 4.8, centred at `t_0`:
/// `a_g(t) = a·(1 − 2π²τ²/T_g²)·exp(−π²τ²/T_g²)`, `τ = t − t_0`, `T_g = 2π/ω_g`.
///
/// Eq 4.8 is centred at `t = 0`; a simulation starts at 0, so the centre must be shifted. With
/// `t_0 >= 1.5·T_g` the truncated head is below `2·10⁻⁹·a`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RickerRaw")]
pub struct RickerWavelet {
    amplitude: f64,
    circular_frequency: f64,
    center_time: f64,
    duration: f64,
}
validated_serde!(RickerWavelet, RickerRaw { amplitude: f64, circular_frequency: f64, center_time: f64, duration: f64 }, RickerWavelet::new);

impl RickerWavelet {
    /// Wavelet of peak `amplitude` (m/s²) at `center_time` (s, >= 0), dominant circular frequency
    /// `circular_frequency` (rad/s), analysed over `[0, duration]`.
    pub fn new(amplitude: f64, circular_frequency: f64, center_time: f64, duration: f64) -> Result<Self, RockingError> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            circular_frequency: positive("circular_frequency", circular_frequency)?,
            center_time: non_negative("center_time", center_time)?,
            duration: positive("duration", duration)?,
        })
    }
    /// Same, centred at `1.5·T_g` (the head truncated at `t = 0` is below `2·10⁻⁹·a`).
    pub fn centred(amplitude: f64, circular_frequency: f64, duration: f64) -> Result<Self, RockingError> {
        let tg = pulse_period(positive("circular_frequency", circular_frequency)?);
        Self::new(amplitude, circular_frequency, 1.5 * tg, duration)
    }
    /// `T_g = 2π/ω_g` (s).
    pub fn period(&self) -> f64 {
        pulse_period(self.circular_frequency)
    }
    /// Centre time `t_0` (s).
    pub fn center_time(&self) -> f64 {
        self.center_time
    }
}

impl Excitation for RickerWavelet {
    fn acceleration(&self, t: f64) -> f64 {
        if t < 0.0 || t > self.duration {
            return 0.0;
        }
        let tg = self.period();
        let x = std::f64::consts::PI * (t - self.center_time) / tg;
        let x2 = x * x;
        self.amplitude * (1.0 - 2.0 * x2) * (-x2).exp()
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
    fn max_scan_step(&self) -> f64 {
        self.period() / 32.0
    }
}

/// Harmonic motion `a_g(t) = a·sin(ω_g t + φ)` for `0 <= t <= duration`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "HarmonicRaw")]
pub struct Harmonic {
    amplitude: f64,
    circular_frequency: f64,
    phase: f64,
    duration: f64,
}
validated_serde!(Harmonic, HarmonicRaw { amplitude: f64, circular_frequency: f64, phase: f64, duration: f64 }, Harmonic::new);

impl Harmonic {
    /// Amplitude (m/s²), circular frequency (rad/s, > 0), phase φ (rad), duration (s, > 0).
    pub fn new(amplitude: f64, circular_frequency: f64, phase: f64, duration: f64) -> Result<Self, RockingError> {
        Ok(Self {
            amplitude: finite("amplitude", amplitude)?,
            circular_frequency: positive("circular_frequency", circular_frequency)?,
            phase: finite("phase", phase)?,
            duration: positive("duration", duration)?,
        })
    }
}

impl Excitation for Harmonic {
    fn acceleration(&self, t: f64) -> f64 {
        if (0.0..=self.duration).contains(&t) {
            self.amplitude * (self.circular_frequency * t + self.phase).sin()
        } else {
            0.0
        }
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
    fn max_scan_step(&self) -> f64 {
        pulse_period(self.circular_frequency) / 16.0
    }
}

/// No ground motion over `[0, duration]`; the motion comes from the initial state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "FreeVibrationRaw")]
pub struct FreeVibration {
    duration: f64,
}
validated_serde!(FreeVibration, FreeVibrationRaw { duration: f64 }, FreeVibration::new);

impl FreeVibration {
    /// Free vibration lasting `duration` (s, > 0).
    pub fn new(duration: f64) -> Result<Self, RockingError> {
        Ok(Self { duration: positive("duration", duration)? })
    }
}

impl Excitation for FreeVibration {
    fn acceleration(&self, _t: f64) -> f64 {
        0.0
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
    fn max_scan_step(&self) -> f64 {
        f64::INFINITY
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
}

/// A sampled acceleration record: `scale·accel[k]` at `t = k·dt`, linear interpolation between
/// samples, zero after the last sample (so a record ending on a non-zero sample has a jump there).
///
/// The analysis window defaults to the record length `(n − 1)·dt`; [`SampledMotion::with_duration`]
/// extends it with zero ground motion (free rocking after the record).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SampledMotionRaw")]
pub struct SampledMotion {
    accel: Vec<f64>,
    dt: f64,
    scale: f64,
    duration: f64,
}

#[derive(Deserialize)]
struct SampledMotionRaw {
    accel: Vec<f64>,
    dt: f64,
    scale: f64,
    duration: f64,
}

impl TryFrom<SampledMotionRaw> for SampledMotion {
    type Error = RockingError;
    fn try_from(raw: SampledMotionRaw) -> Result<Self, Self::Error> {
        SampledMotion::new(raw.accel, raw.dt, raw.scale)?.with_duration(raw.duration)
    }
}

impl SampledMotion {
    /// Samples `accel` (m/s², finite, at least 2), time step `dt` (s, > 0), scale factor `scale`
    /// (finite; multiplies every sample).
    pub fn new(accel: Vec<f64>, dt: f64, scale: f64) -> Result<Self, RockingError> {
        if accel.len() < 2 {
            return Err(RockingError::TooFewSamples { len: accel.len() });
        }
        if let Some((index, &value)) = accel.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(RockingError::NonFiniteSample { index, value });
        }
        let dt = positive("dt", dt)?;
        let scale = finite("scale", scale)?;
        let duration = (accel.len() - 1) as f64 * dt;
        Ok(Self { accel, dt, scale, duration })
    }
    /// Sets the analysis window (s, > 0); beyond the record the ground is still.
    pub fn with_duration(mut self, duration: f64) -> Result<Self, RockingError> {
        self.duration = positive("duration", duration)?;
        Ok(self)
    }
    /// Unscaled samples (m/s²).
    pub fn samples(&self) -> &[f64] {
        &self.accel
    }
    /// Sample interval (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Scale factor.
    pub fn scale(&self) -> f64 {
        self.scale
    }
    /// Time of the last sample, `(n − 1)·dt` (s).
    pub fn record_end(&self) -> f64 {
        (self.accel.len() - 1) as f64 * self.dt
    }
}

impl Excitation for SampledMotion {
    fn acceleration(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let last = self.accel.len() - 1;
        let x = t / self.dt;
        let k = x.floor();
        if k >= last as f64 {
            // Right-continuous: at and after the last sample the ground is still (the left limit at
            // the record end is the last sample).
            return 0.0;
        }
        let i = k as usize;
        let frac = x - k;
        self.scale * (self.accel[i] + (self.accel[i + 1] - self.accel[i]) * frac)
    }
    fn duration(&self) -> f64 {
        self.duration
    }
    fn breakpoints(&self) -> Vec<f64> {
        vec![self.record_end()]
    }
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        let end = self.record_end();
        if t >= end {
            return None;
        }
        if t < 0.0 {
            return Some(0.0);
        }
        let mut k = (t / self.dt).floor();
        loop {
            k += 1.0;
            let candidate = k * self.dt;
            if candidate > t {
                return Some(candidate.min(end));
            }
        }
    }
    fn max_scan_step(&self) -> f64 {
        self.dt
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
}
