//! The `ims` stage: scalar intensity measures of each acceleration record.
use super::stage::{PlanContext, Stage, StageContext, StageInfo, Wave};
use super::{execute_parts, ExecutionCounts, PerRecordUnits};
use crate::plan::{plan_per_record, Planned};
use crate::state::StageState;
use crate::study::{ImsParameters, Study, G};
use anyhow::Context;
use rockfrag_outputs::tables::intensity_measures::{intensity_measures_table, ImRow, PeriodColumn, ThresholdColumn};
use rockfrag_outputs::Table;
use rockfrag_ims::{GroundMotion, ImSettings, SpectrumSettings};
pub use rockfrag_outputs::tables::intensity_measures::ImValues;

/// The `ims` stage: one unit per selected record ([`ImsUnits`]), one table
/// (`intensity_measures`, with a t_uni column per `[[ims.t_uni]]` threshold and an Sa column per
/// `[[ims.sa]]` period).
#[derive(Debug, Clone, Copy, Default)]
pub struct ImsStage;

impl ImsStage {
    fn units(study: &Study) -> ImsUnits {
        ImsUnits { params: study.ims.clone() }
    }
}

/// What the graph knows of the stage.
const INFO: StageInfo = StageInfo {
    name: ImsUnits::NAME,
    version: ImsUnits::VERSION,
    depends_on: &[super::RecordsStage::NAME],
    outputs: &["intensity_measures.parquet"],
    wave: Wave::PerRecord,
};

impl Stage for ImsStage {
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
        execute_parts(&[(Self::units(ctx.study), ctx.records.clone())], ctx, counts, |s, values| rows.push(ImRow { record_id: s.record_id.clone(), values }))?;
        let thresholds: Vec<ThresholdColumn> = ctx.study.ims.t_uni.iter().map(|t| ThresholdColumn { name: t.name.clone(), threshold_g: t.threshold_g }).collect();
        let periods: Vec<PeriodColumn> = ctx.study.ims.sa.iter().map(|s| PeriodColumn { name: s.name.clone(), period_s: s.period_s, damping: s.damping }).collect();
        Ok(vec![intensity_measures_table(&rows, &thresholds, &periods)])
    }
}

/// The units of the ims stage: its parameters.
#[derive(Debug, Clone)]
pub struct ImsUnits {
    /// Parameters.
    pub params: ImsParameters,
}

impl PerRecordUnits for ImsUnits {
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
