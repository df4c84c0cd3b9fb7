//! `rockfrag design @thesis-3 --select-records K` (thesis §7.5, issue 6 item 4): the selection
//! table and report, checked against an independent recomputation.
//!
//! References and tolerances:
//! * target (thesis §7.5): the 2 %-damped EN 1998-1 §3.2.2.2 Type 1 displacement spectrum
//!   S_De = S_e (T/2π)² (eq 3.2–3.5, 3.7, Table 3.2) written out below from the standard, with the
//!   building's a_g (PGA·g) and ground type and η = (0.07/(0.02 + 0.02))^½ of thesis eq 7.12 (the
//!   building's damping correction), not through `rockfrag_design`; record spectra:
//!   `rockfrag_ims::response_spectrum` (2 %, S_d in m) on periods built here as 0.02·250^(j/99);
//!   the relative MSE of the chosen set's mean spectrum over 0.1 ≤ T ≤ 2.5 s then matches the
//!   reported `selection_mse` within 1e-9 relative (same spectra, only summation order and
//!   period rounding differ); the reported lower bound does not exceed it and the gap is their
//!   difference;
//! * local optimality (second method: brute force over the neighbourhood of the search):
//!   swapping any chosen record for any unchosen one does not lower the MSE by more than the
//!   search's own acceptance threshold, relative 1e-12, loosened here to 1e-9 for round-off.
//!   k = 3 is searched exhaustively (C(n, 3) ≤ the exhaustive limit), k = 7 by the multi-start
//!   swap search, so both searches are covered;
//! * `--select-records 0` and more records than candidates: non-zero exit, a message naming
//!   the option, nothing written.
mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::Path;

fn mse(mean: &[f64], target: &[f64], periods: &[f64]) -> f64 {
    let used: Vec<usize> = (0..periods.len()).filter(|&j| periods[j] >= 0.1 && periods[j] <= 2.5).collect();
    used.iter().map(|&j| ((mean[j] - target[j]) / target[j]).powi(2)).sum::<f64>() / used.len() as f64
}

fn mean_of(spectra: &[&Vec<f64>]) -> Vec<f64> {
    let k = spectra.len() as f64;
    (0..spectra[0].len()).map(|j| spectra.iter().map(|s| s[j]).sum::<f64>() / k).collect()
}

/// Run the selection for k and return (record ids, selected flags, reported MSE, report text).
fn run_selection(k: usize) -> (Vec<String>, Vec<bool>, f64, String) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("design");
    let o = rockfrag(&["design", "@thesis-3", "--out", out.to_str().unwrap(), "--select-records", &k.to_string()]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "k = {k}: {stdout}\n{stderr}");
    assert!(stdout.contains("record selection:"), "{stdout}");
    println!("k = {k}: {stdout}");
    let t = table(&out, "design_record_selection");
    for c in &t.columns {
        if matches!(c.data, rockfrag_outputs::ColumnData::F64(_)) {
            assert!(!c.unit.is_empty(), "float column {} has no unit", c.name);
        }
    }
    let ids = strings(&t, "record_id");
    let selected = bools(&t, "selected");
    let reported = floats(&t, "selection_mse");
    assert!(reported.iter().all(|&m| m == reported[0]));
    let (bound, gap) = (floats(&t, "lower_bound_mse")[0], floats(&t, "optimality_gap_mse")[0]);
    assert!(bound >= 0.0 && bound <= reported[0] && gap == reported[0] - bound, "bound {bound}, gap {gap}");
    assert_eq!(floats(&t, "damping")[0], 0.02);
    assert_eq!(floats(&t, "period_min")[0], 0.1);
    assert_eq!(floats(&t, "period_max")[0], 2.5);
    assert_eq!(floats(&t, "tolerance")[0], 0.01);
    let report = std::fs::read_to_string(out.join("design_report.md")).unwrap();
    (ids, selected, reported[0], report)
}

#[test]
fn selection_matches_an_independent_recomputation_and_is_locally_optimal() {
    let spec = rockfrag_design::BuildingSpec::thesis(3).unwrap();
    assert_eq!(spec.site.spectrum_type, rockfrag_design::SpectrumType::Type1);
    let ground = format!("{:?}", spec.site.ground_type);
    assert_eq!(spec.site.damping_correction, rockfrag_design::DampingCorrection::ThesisEq712);
    let ag = spec.site.peak_ground_acceleration_g * spec.loads.g_m_s2;
    let eta = (0.07f64 / (0.02 + 0.02)).sqrt();
    let periods: Vec<f64> = (0..100).map(|j| 0.02 * 250f64.powf(j as f64 / 99.0)).collect();
    let target: Vec<f64> = periods.iter().map(|&t| ec8_type1_displacement(t, ag, &ground, eta)).collect();

    let runs = [3usize, 7].map(run_selection);
    let ids = &runs[0].0;
    assert_eq!(ids, &runs[1].0, "same candidates for every k");
    assert!(ids.len() >= 7);

    // spectra of every candidate, computed here
    let inputs = rockfrag::inputs::load_inputs(&[shipped()]).unwrap();
    let by_id: BTreeMap<&str, &rockfrag::inputs::InputFile> = inputs
        .iter()
        .filter(|i| i.file.quantity == rockfrag_records::Quantity::Acceleration)
        .map(|i| (i.file.record_id.as_str(), i))
        .collect();
    let settings = rockfrag_ims::SpectrumSettings::new(periods.clone(), 0.02).unwrap();
    let spectra: Vec<Vec<f64>> = ids
        .iter()
        .map(|id| {
            let r = by_id[id.as_str()].record().unwrap();
            assert!(r.header.component.as_deref().map_or(true, |c| !c.to_ascii_uppercase().contains("UP")), "{id} is vertical");
            let m = rockfrag_ims::GroundMotion::new(&r.values, r.dt).unwrap();
            rockfrag_ims::response_spectrum(&m, &settings).sd
        })
        .collect();

    for (k, (_, selected, reported, report)) in [3usize, 7].iter().zip(&runs) {
        let chosen: Vec<usize> = (0..ids.len()).filter(|&i| selected[i]).collect();
        assert_eq!(chosen.len(), *k, "k = {k}");
        let mean = mean_of(&chosen.iter().map(|&i| &spectra[i]).collect::<Vec<_>>());
        let e = mse(&mean, &target, &periods);
        println!("k = {k}: chosen {:?}, MSE recomputed {e:.6}, reported {reported:.6}", chosen.iter().map(|&i| &ids[i]).collect::<Vec<_>>());
        assert!((e - reported).abs() <= 1e-9 * reported.abs().max(1e-12), "k = {k}: recomputed {e} vs reported {reported}");
        for &i in &chosen {
            assert!(report.contains(&ids[i]), "report lists {}", ids[i]);
        }
        assert!(report.contains("## Record selection"));
        let mut best_swap = f64::INFINITY;
        for a in 0..chosen.len() {
            for u in (0..ids.len()).filter(|u| !selected[*u]) {
                let mut set = chosen.clone();
                set[a] = u;
                let m = mean_of(&set.iter().map(|&i| &spectra[i]).collect::<Vec<_>>());
                let es = mse(&m, &target, &periods);
                best_swap = best_swap.min(es);
                assert!(es >= reported * (1.0 - 1e-9), "k = {k}: swapping {} for {} lowers the MSE {reported} to {es}", ids[chosen[a]], ids[u]);
            }
        }
        println!("k = {k}: best single swap gives {best_swap:.6}");
    }
}

fn assert_rejected(k: &str, expect: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("design");
    let o = rockfrag(&["design", "@thesis-3", "--out", out.to_str().unwrap(), "--select-records", k]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success(), "--select-records {k} must fail");
    assert!(stderr.contains(&format!("--select-records {k}")) && stderr.contains(expect), "{stderr}");
    assert!(!Path::new(&out).exists() || std::fs::read_dir(&out).unwrap().next().is_none(), "nothing written for {k}");
}

#[test]
fn zero_or_too_many_records_are_rejected_and_nothing_is_written() {
    assert_rejected("0", "at least 1");
    assert_rejected("100000", "candidate records");
}
