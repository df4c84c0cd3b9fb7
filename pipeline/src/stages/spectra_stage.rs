//! The `spectra` stage: elastic response spectra of each acceleration record.
use super::PerRecordStage;
use crate::study::{SpectraParameters, G};
use anyhow::Context;
use rockfrag_ims::{GroundMotion, SpectrumSettings};
use serde::{Deserialize, Serialize};

/// One record's spectra, damping-major, in table units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectrumValues {
    /// Damping of each ordinate.
    pub damping: Vec<f64>,
    /// Period (s) of each ordinate.
    pub period_s: Vec<f64>,
    /// Sa (g).
    pub sa_g: Vec<f64>,
    /// Sd (m).
    pub sd_m: Vec<f64>,
    /// PSV (m/s).
    pub psv_m_s: Vec<f64>,
}

/// The spectra stage with its parameters.
#[derive(Debug, Clone)]
pub struct SpectraStage {
    /// Parameters.
    pub params: SpectraParameters,
}

impl PerRecordStage for SpectraStage {
    const NAME: &'static str = "spectra";
    const VERSION: u32 = 1;
    type Output = SpectrumValues;

    fn params(&self) -> serde_json::Value {
        serde_json::to_value(&self.params).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<SpectrumValues> {
        let motion = GroundMotion::new(&record.values, record.dt).context("invalid ground motion")?;
        let mut out = SpectrumValues {
            damping: Vec::new(),
            period_s: Vec::new(),
            sa_g: Vec::new(),
            sd_m: Vec::new(),
            psv_m_s: Vec::new(),
        };
        for &xi in &self.params.damping {
            let settings = SpectrumSettings::new(self.params.periods_s.clone(), xi)?;
            let s = rockfrag_ims::response_spectrum(&motion, &settings);
            out.damping.extend(std::iter::repeat_n(xi, s.periods.len()));
            out.period_s.extend_from_slice(&s.periods);
            out.sa_g.extend(s.sa.iter().map(|a| a / G));
            out.sd_m.extend_from_slice(&s.sd);
            out.psv_m_s.extend_from_slice(&s.psv);
        }
        Ok(out)
    }
}
