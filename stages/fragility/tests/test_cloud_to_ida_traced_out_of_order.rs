//! `cloud_to_ida_with`: the selected records traced by the caller — here in reverse order, each
//! with its own rerun closure, as a parallel caller would — give the result of the sequential
//! `cloud_to_ida` exactly (second method: the sequential procedure; exact equality of every
//! field, no tolerance).
//!
//! Model: the curved IDA `ln DCR = ln DCR_i + k ln s + c (ln s)²` of
//! `test_cloud_to_ida_power_law_converges`, with one selected record collapsing, so that an
//! exclusion is covered too.

mod common;

use std::collections::BTreeMap;

use rockfrag_fragility::{cloud_to_ida, cloud_to_ida_with, trace_record, CloudFit, CloudToIdaSettings, RerunOutcome};

#[test]
fn traces_in_any_order_give_the_sequential_result() {
    let cloud = common::synthetic_cloud(7, 150);
    let fit = CloudFit::from_points(&cloud).unwrap();
    let settings = CloudToIdaSettings::default();
    let by_record: BTreeMap<usize, f64> = cloud.iter().map(|p| (p.record, p.dcr)).collect();
    // the first selected record collapses at every rerun (its selection does not depend on
    // the reruns)
    let mut plain = |record: usize, scale: f64| RerunOutcome::Dcr(by_record[&record] * scale.powf(0.8));
    let collapsing = cloud_to_ida(&cloud, &fit, &settings, &mut plain).unwrap().selected[0];
    let model = |record: usize, scale: f64| {
        if record == collapsing {
            return RerunOutcome::Collapse;
        }
        let l = scale.ln();
        RerunOutcome::Dcr(by_record[&record] * (0.8 * l + 0.05 * l * l).exp())
    };
    let mut sequential_model = model;
    let sequential = cloud_to_ida(&cloud, &fit, &settings, &mut sequential_model).unwrap();
    let out_of_order = cloud_to_ida_with(&cloud, &fit, &settings, |selected| {
        let mut traced: Vec<_> = selected
            .iter()
            .rev()
            .map(|p| {
                let mut own = model;
                trace_record(*p, &settings, &mut own)
            })
            .collect();
        traced.reverse();
        traced
    })
    .unwrap();
    assert!(sequential.selected.len() >= 20);
    assert_eq!(sequential.excluded.len(), 1, "{:?}", sequential.excluded);
    assert_eq!(sequential, out_of_order);
}
