//! Elastic response spectra (Sd, PSV, pseudo-Sa) by the exact recurrence.

use serde::{Deserialize, Serialize};

use crate::error::ImsError;
use crate::ground_motion::GroundMotion;
use crate::peaks::pga;
use crate::sdof::{check_damping, check_period, coefficients_for_period, NjCoefficients};

/// Number of oscillators advanced together through the record. The
/// per-period recurrences are independent, so interleaving them hides the
/// latency of the serial dependency chain and lets the compiler vectorise.
const LANES: usize = 4;

/// Validated spectrum settings: the periods (s) and one damping ratio.
///
/// Invariant (enforced by [`SpectrumSettings::new`] and by deserialisation):
/// every period is finite and `>= 0` (0 = rigid oscillator), and
/// `0 <= damping < 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawSpectrumSettings")]
pub struct SpectrumSettings {
    periods: Vec<f64>,
    damping: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpectrumSettings {
    periods: Vec<f64>,
    damping: f64,
}

impl TryFrom<RawSpectrumSettings> for SpectrumSettings {
    type Error = ImsError;
    fn try_from(raw: RawSpectrumSettings) -> Result<Self, ImsError> {
        Self::new(raw.periods, raw.damping)
    }
}

impl SpectrumSettings {
    /// Validates the periods (s) and the damping ratio (fraction of critical).
    ///
    /// The periods are kept in the given order (no sorting, duplicates
    /// allowed); an empty list is allowed and yields an empty spectrum.
    ///
    /// # Errors
    /// [`ImsError::InvalidPeriod`] for the first period that is negative or
    /// not finite; [`ImsError::InvalidDamping`] if `damping ∉ [0, 1)`.
    pub fn new(periods: Vec<f64>, damping: f64) -> Result<Self, ImsError> {
        for (index, &value) in periods.iter().enumerate() {
            check_period(index, value)?;
        }
        check_damping(damping)?;
        Ok(Self { periods, damping })
    }

    /// The periods (s).
    #[must_use]
    pub fn periods(&self) -> &[f64] {
        &self.periods
    }

    /// The damping ratio.
    #[must_use]
    pub fn damping(&self) -> f64 {
        self.damping
    }
}

/// An elastic response spectrum of one record at one damping ratio.
///
/// All four vectors have the length of `periods` and share its order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Damping ratio (fraction of critical).
    pub damping: f64,
    /// Natural periods (s).
    pub periods: Vec<f64>,
    /// Spectral displacement `Sd = max_i |u_i|` (m).
    pub sd: Vec<f64>,
    /// Pseudo-spectral velocity `PSV = ω·Sd` (m/s).
    pub psv: Vec<f64>,
    /// Pseudo-spectral acceleration `Sa = ω²·Sd` (m/s²); equals PGA at `T = 0`.
    pub sa: Vec<f64>,
}

/// Elastic response spectrum of `gm` for the given settings.
///
/// Peaks are maxima over the samples `t_i = i·dt` (the response between
/// samples is not searched). A period of 0 (or one so short that `ω`
/// overflows) is a rigid oscillator: `Sd = PSV = 0`, `Sa = PGA`.
///
/// Cost: `O(n_periods · n_samples)` multiply–adds; the recurrence
/// coefficients are computed once per period and the only allocations are
/// the four output vectors.
#[must_use]
pub fn response_spectrum(gm: &GroundMotion<'_>, settings: &SpectrumSettings) -> Spectrum {
    response_spectrum_with_pga(gm, settings, None)
}

/// As [`response_spectrum`], reusing an already computed PGA.
pub(crate) fn response_spectrum_with_pga(
    gm: &GroundMotion<'_>,
    settings: &SpectrumSettings,
    known_pga: Option<f64>,
) -> Spectrum {
    let periods = settings.periods();
    let xi = settings.damping();
    let dt = gm.dt();
    let np = periods.len();
    let mut sd = vec![0.0; np];
    let mut psv = vec![0.0; np];
    let mut sa = vec![0.0; np];
    let mut rigid_pga = known_pga;

    for (chunk_index, chunk) in periods.chunks(LANES).enumerate() {
        let mut coeffs = [NjCoefficients::ZERO; LANES];
        let mut rigid = [true; LANES];
        for (lane, &t) in chunk.iter().enumerate() {
            if let Some(c) = coefficients_for_period(t, xi, dt) {
                coeffs[lane] = c;
                rigid[lane] = false;
            }
        }
        let peaks = if rigid[..chunk.len()].iter().all(|&r| r) {
            [0.0; LANES]
        } else {
            peak_displacements(gm.accel(), &Lanes::from(&coeffs))
        };
        for (lane, &t) in chunk.iter().enumerate() {
            let k = chunk_index * LANES + lane;
            if rigid[lane] {
                let p = *rigid_pga.get_or_insert_with(|| pga(gm));
                sa[k] = p;
            } else {
                let omega = 2.0 * std::f64::consts::PI / t;
                sd[k] = peaks[lane];
                psv[k] = omega * peaks[lane];
                sa[k] = omega * omega * peaks[lane];
            }
        }
    }
    Spectrum {
        damping: xi,
        periods: periods.to_vec(),
        sd,
        psv,
        sa,
    }
}

/// Structure-of-arrays copy of [`LANES`] coefficient sets.
struct Lanes {
    a11: [f64; LANES],
    a12: [f64; LANES],
    a21: [f64; LANES],
    a22: [f64; LANES],
    b11: [f64; LANES],
    b12: [f64; LANES],
    b21: [f64; LANES],
    b22: [f64; LANES],
}

impl From<&[NjCoefficients; LANES]> for Lanes {
    fn from(c: &[NjCoefficients; LANES]) -> Self {
        Self {
            a11: c.map(|c| c.a11),
            a12: c.map(|c| c.a12),
            a21: c.map(|c| c.a21),
            a22: c.map(|c| c.a22),
            b11: c.map(|c| c.b11),
            b12: c.map(|c| c.b12),
            b21: c.map(|c| c.b21),
            b22: c.map(|c| c.b22),
        }
    }
}

/// Peak |u| over the samples for [`LANES`] oscillators advanced in lockstep.
/// Lanes with all-zero coefficients stay at rest and report 0.
fn peak_displacements(accel: &[f64], c: &Lanes) -> [f64; LANES] {
    let mut u = [0.0_f64; LANES];
    let mut v = [0.0_f64; LANES];
    let mut peak = [0.0_f64; LANES];
    for w in accel.windows(2) {
        let (a0, a1) = (w[0], w[1]);
        for l in 0..LANES {
            let un = c.a11[l] * u[l] + c.a12[l] * v[l] + (c.b11[l] * a0 + c.b12[l] * a1);
            let vn = c.a21[l] * u[l] + c.a22[l] * v[l] + (c.b21[l] * a0 + c.b22[l] * a1);
            u[l] = un;
            v[l] = vn;
            peak[l] = peak[l].max(un.abs());
        }
    }
    peak
}

/// Pseudo-spectral acceleration `Sa(T) = ω²·Sd` (m/s²) at one period, e.g.
/// `Sa(T1)` at the fundamental period of a structure. `Sa(0) = PGA`.
///
/// # Errors
/// [`ImsError::InvalidPeriod`] (index 0) or [`ImsError::InvalidDamping`].
pub fn sa_at_period(gm: &GroundMotion<'_>, period: f64, damping: f64) -> Result<f64, ImsError> {
    let settings = SpectrumSettings::new(vec![period], damping)?;
    let s = response_spectrum(gm, &settings);
    Ok(s.sa.first().copied().unwrap_or(0.0))
}

/// `count` periods (s) spaced uniformly in `log T` from `t_min` to `t_max`
/// inclusive (the end points are returned exactly). `count == 1` returns
/// `[t_min]`.
///
/// # Errors
/// [`ImsError::InvalidPeriodRange`] unless `0 < t_min <= t_max`, both
/// finite, and `count >= 1`.
pub fn log_spaced_periods(t_min: f64, t_max: f64, count: usize) -> Result<Vec<f64>, ImsError> {
    let valid =
        t_min.is_finite() && t_max.is_finite() && t_min > 0.0 && t_max >= t_min && count >= 1;
    if !valid {
        return Err(ImsError::InvalidPeriodRange {
            t_min,
            t_max,
            count,
        });
    }
    if count == 1 {
        return Ok(vec![t_min]);
    }
    let (l0, l1) = (t_min.ln(), t_max.ln());
    let last = (count - 1) as f64;
    let mut out: Vec<f64> = (0..count)
        .map(|i| (l0 + (l1 - l0) * (i as f64) / last).exp())
        .collect();
    out[0] = t_min;
    out[count - 1] = t_max;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdof::sdof_history;

    #[test]
    fn lanes_match_single_history() {
        let a: Vec<f64> = (0..500)
            .map(|i| ((i as f64) * 0.37).sin() * (1.0 + (i % 7) as f64))
            .collect();
        let gm = GroundMotion::new(&a, 0.01).unwrap();
        let periods = vec![0.0, 0.05, 0.3, 1.0, 2.5, 0.0, 7.0];
        let s = response_spectrum(&gm, &SpectrumSettings::new(periods.clone(), 0.05).unwrap());
        for (k, &t) in periods.iter().enumerate() {
            let h = sdof_history(&gm, t, 0.05).unwrap();
            let sd = h.displacement.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
            assert_eq!(s.sd[k], sd, "period {t}");
            if t == 0.0 {
                assert_eq!(s.sa[k], pga(&gm));
                assert_eq!(s.psv[k], 0.0);
            }
        }
        assert_eq!(sa_at_period(&gm, 1.0, 0.05).unwrap(), s.sa[3]);
    }

    #[test]
    fn settings_validation_and_serde_shape() {
        assert_eq!(
            SpectrumSettings::new(vec![0.1, -0.2], 0.05),
            Err(ImsError::InvalidPeriod {
                index: 1,
                value: -0.2
            })
        );
        assert!(SpectrumSettings::new(vec![f64::INFINITY], 0.05).is_err());
        assert!(SpectrumSettings::new(vec![0.1], -0.01).is_err());
        assert!(SpectrumSettings::new(vec![], 0.0).is_ok());
    }

    #[test]
    fn log_spacing() {
        let p = log_spaced_periods(0.02, 10.0, 100).unwrap();
        assert_eq!(p.len(), 100);
        assert_eq!(p[0], 0.02);
        assert_eq!(p[99], 10.0);
        let r = p[1] / p[0];
        for w in p.windows(2) {
            assert!((w[1] / w[0] - r).abs() < 1e-12);
        }
        assert_eq!(log_spaced_periods(1.0, 1.0, 1).unwrap(), vec![1.0]);
        assert!(log_spaced_periods(0.0, 1.0, 3).is_err());
        assert!(log_spaced_periods(2.0, 1.0, 3).is_err());
        assert!(log_spaced_periods(1.0, 2.0, 0).is_err());
    }
}
