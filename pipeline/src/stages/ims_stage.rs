//! The `ims` stage: scalar intensity measures of each acceleration record.
use super::PerRecordStage;
use crate::study::{ImsParameters, G};
use anyhow::Context;
use rockfrag_ims::{GroundMotion, ImSettings, SpectrumSettings};
pub use rockfrag_outputs::tables::intensity_measures::ImValues;

/// The ims stage with its parameters.
#[derive(Debug, Clone)]
pub struct ImsStage {
    /// Parameters.
    pub params: ImsParameters,
}

impl PerRecordStage for ImsStage {
    const NAME: &'static str = "ims";
    const VERSION: u32 = 1;
    type Output = ImValues;

    fn params(&self) -> serde_json::Value {
        serde_json::to_value(&self.params).unwrap_or_default()
    }

    fn compute(&self, record: &rockfrag_records::Record) -> anyhow::Result<ImValues> {
        let motion = GroundMotion::new(&record.values, record.dt).context("invalid ground motion")?;
        let thresholds = self.params.t_uni.iter().map(|t| t.threshold_g * G).collect();
        let settings = ImSettings::new(thresholds, SpectrumSettings::new(Vec::new(), 0.05)?)?;
        let im = rockfrag_ims::compute(&motion, &settings);
        let sa_g = self
            .params
            .sa
            .iter()
            .map(|s| Ok(rockfrag_ims::sa_at_period(&motion, s.period_s, s.damping)? / G))
            .collect::<Result<Vec<f64>, rockfrag_ims::ImsError>>()?;
        Ok(ImValues {
            pga_g: im.pga / G,
            pgv_m_s: im.pgv,
            pgd_m: im.pgd,
            arias_m_s: im.arias,
            cav_m_s: im.cav,
            d5_95_s: im.d5_95,
            t_uni_s: im.t_uni,
            sa_g,
        })
    }
}
