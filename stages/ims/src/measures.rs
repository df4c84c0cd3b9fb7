//! One-call evaluation of every intensity measure of a record.

use serde::{Deserialize, Serialize};

use crate::duration::{
    check_threshold, significant_duration_unchecked, uniform_duration_unchecked,
};
use crate::energy::{arias_intensity, cav};
use crate::error::ImsError;
use crate::ground_motion::GroundMotion;
use crate::peaks::peak_ground_motion;
use crate::spectrum::{response_spectrum_with_pga, Spectrum, SpectrumSettings};

/// Validated settings for [`compute`].
///
/// Invariant (enforced by [`ImSettings::new`] and by deserialisation): every
/// uniform-duration threshold is finite and `> 0` m/s².
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawImSettings")]
pub struct ImSettings {
    t_uni_thresholds_m_s2: Vec<f64>,
    spectrum: SpectrumSettings,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawImSettings {
    t_uni_thresholds_m_s2: Vec<f64>,
    spectrum: SpectrumSettings,
}

impl TryFrom<RawImSettings> for ImSettings {
    type Error = ImsError;
    fn try_from(raw: RawImSettings) -> Result<Self, ImsError> {
        Self::new(raw.t_uni_thresholds_m_s2, raw.spectrum)
    }
}

impl ImSettings {
    /// Validates the uniform-duration thresholds (m/s²), kept in the given
    /// order, and bundles them with already validated spectrum settings.
    ///
    /// # Errors
    /// [`ImsError::InvalidThreshold`] for the first threshold that is not
    /// finite and `> 0`.
    pub fn new(
        t_uni_thresholds_m_s2: Vec<f64>,
        spectrum: SpectrumSettings,
    ) -> Result<Self, ImsError> {
        for &t in &t_uni_thresholds_m_s2 {
            check_threshold(t)?;
        }
        Ok(Self {
            t_uni_thresholds_m_s2,
            spectrum,
        })
    }

    /// The uniform-duration thresholds (m/s²).
    #[must_use]
    pub fn t_uni_thresholds_m_s2(&self) -> &[f64] {
        &self.t_uni_thresholds_m_s2
    }

    /// The spectrum settings.
    #[must_use]
    pub fn spectrum(&self) -> &SpectrumSettings {
        &self.spectrum
    }
}

/// All intensity measures of one record (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntensityMeasures {
    /// Peak ground acceleration (m/s²).
    pub pga: f64,
    /// Peak ground velocity (m/s).
    pub pgv: f64,
    /// Peak ground displacement (m).
    pub pgd: f64,
    /// Arias intensity (m/s).
    pub arias: f64,
    /// Cumulative absolute velocity (m/s).
    pub cav: f64,
    /// Significant duration D5-95 (s).
    pub d5_95: f64,
    /// Uniform durations (s), one per threshold of
    /// [`ImSettings::t_uni_thresholds_m_s2`], same order.
    pub t_uni: Vec<f64>,
    /// Elastic response spectrum.
    pub spectrum: Spectrum,
}

/// Computes every intensity measure of `gm`. Infallible: the record and the
/// settings are validated by their constructors.
#[must_use]
pub fn compute(gm: &GroundMotion<'_>, settings: &ImSettings) -> IntensityMeasures {
    let peaks = peak_ground_motion(gm);
    IntensityMeasures {
        pga: peaks.pga,
        pgv: peaks.pgv,
        pgd: peaks.pgd,
        arias: arias_intensity(gm),
        cav: cav(gm),
        d5_95: significant_duration_unchecked(gm, 0.05, 0.95),
        t_uni: settings
            .t_uni_thresholds_m_s2
            .iter()
            .map(|&c| uniform_duration_unchecked(gm, c))
            .collect(),
        spectrum: response_spectrum_with_pga(gm, &settings.spectrum, Some(peaks.pga)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{pga, response_spectrum, significant_duration, uniform_duration};

    #[test]
    fn compute_matches_individual_functions() {
        let a: Vec<f64> = (0..300).map(|i| ((i as f64) * 0.21).sin() * 3.0).collect();
        let gm = GroundMotion::new(&a, 0.01).unwrap();
        let spec = SpectrumSettings::new(vec![0.0, 0.2, 1.0], 0.05).unwrap();
        let s = ImSettings::new(vec![1.0, 2.5], spec.clone()).unwrap();
        let im = compute(&gm, &s);
        assert_eq!(im.pga, pga(&gm));
        assert_eq!(im.t_uni[1], uniform_duration(&gm, 2.5).unwrap());
        assert_eq!(im.d5_95, significant_duration(&gm, 0.05, 0.95).unwrap());
        assert_eq!(im.spectrum, response_spectrum(&gm, &spec));
        assert_eq!(
            ImSettings::new(vec![1.0, -1.0], spec),
            Err(ImsError::InvalidThreshold { value: -1.0 })
        );
    }
}
