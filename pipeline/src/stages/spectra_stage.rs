//! The `spectra` stage: elastic response spectra of each acceleration record.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{execute_parts, ExecutionCounts, PerRecordUnits};
use crate::plan::{plan_per_record, Planned};
use crate::state::StageState;
use crate::study::{SpectraParameters, Study, G};
use rockfrag_outputs::tables::spectra::{spectra_table, SpectrumRow};
use rockfrag_outputs::Table;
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

/// The `spectra` stage: one unit per selected record ([`SpectraUnits`]), one table (`spectra`,
/// a row per record × damping × period).
#[derive(Debug, Clone, Copy, Default)]
pub struct SpectraStage;

impl SpectraStage {
    fn units(study: &Study) -> SpectraUnits {
        SpectraUnits { params: study.spectra.clone() }
    }
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: SpectraUnits::NAME,
    version: SpectraUnits::VERSION,
    depends_on: &[super::RecordsStage::NAME],
    outputs: &["spectra.parquet"],
    wave: Wave::PerRecord,
};

impl Stage for SpectraStage {
    fn info(&self) -> &'static StageInfo {
        &INFO
    }
    fn in_study(&self, _study: &Study) -> bool {
        true
    }
    fn plan(&self, ctx: &PlanContext<'_>, _upstream: &Planned) -> anyhow::Result<StageState> {
        Ok(plan_per_record(&Self::units(ctx.study), ctx.records).1)
    }
    fn execute(&self, ctx: &StageContext<'_>, counts: &mut ExecutionCounts) -> anyhow::Result<Vec<Table>> {
        let mut rows = Vec::new();
        execute_parts(&[(Self::units(ctx.study), ctx.records.clone())], ctx, counts, |s, v| {
            for i in 0..v.period_s.len() {
                rows.push(SpectrumRow {
                    record_id: s.record_id.clone(),
                    damping: v.damping[i],
                    period_s: v.period_s[i],
                    sa_g: v.sa_g[i],
                    sd_m: v.sd_m[i],
                    psv_m_s: v.psv_m_s[i],
                });
            }
        })?;
        Ok(vec![spectra_table(&rows)])
    }
}

/// The units of the spectra stage: its parameters.
#[derive(Debug, Clone)]
pub struct SpectraUnits {
    /// Parameters.
    pub params: SpectraParameters,
}

impl PerRecordUnits for SpectraUnits {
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
