//! The thesis' first Ch. 7 study in the default study (`[wall_profiles]`, §7.5 and §7.7, Figs
//! 7.11–7.24), reduced to the first selected record (`rockfrag run --wall-records 1`).
//!
//! Checks, each against an independent value:
//! * the selection: 7 records per wall, the thesis buildings share one (same site); its
//!   `selection_mse` equals the relative MSE recomputed here from `rockfrag_ims` 2 % spectral
//!   displacements of the 7 records (periods 0.02·250^(j/99)) against the EN 1998-1 eq 3.2–3.7
//!   displacement spectrum written out below (ground B Table 3.2, a_g = 0.4·9.81 m/s², η for
//!   ξ = 2 % from thesis eq 7.12) over 0.1–2.5 s — relative 1e-9 (same spectra, summation order
//!   and period rounding differ); lower bound ≤ MSE and gap = MSE − bound (exact);
//! * the profiles: every mean equals the mean of the per-record peaks of
//!   `wall_profile_records` recomputed here (completed runs, record-id order) — exact;
//! * the per-record peaks against a second code path, `rockfrag_fibre::run_transient` of the
//!   same archetype, configuration, record and time step: floor accelerations, storey shears and
//!   moments bit-identical; the top floor's displacement / total height equals `peak_roof_drift`
//!   — relative 1e-15;
//! * `pga_g` equals `intensity_measures.pga_g` of the record (exact);
//! * the DDBD reference columns equal `rockfrag design @thesis-N`'s Δ_i and Σ F_j (1e-12);
//! * the profile plots exist; a second run computes nothing (`wall_profiles` fresh), `status`
//!   says fresh, and after deleting `wall_profiles.parquet` the stage is rebuilt from cached
//!   units (0 computed).
mod common;
use common::*;
use std::collections::BTreeMap;

#[test]
fn seven_record_profiles_match_their_records_and_are_cached() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "1", "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));

    // --- the selection
    let sel = table(&out, "wall_selection");
    let (ss, sr, run) = (strings(&sel, "structure"), strings(&sel, "record_id"), bools(&sel, "run"));
    let (mse, lb, gap) = (floats(&sel, "selection_mse"), floats(&sel, "lower_bound_mse"), floats(&sel, "optimality_gap_mse"));
    assert_eq!(sel.num_rows(), 21, "7 records x 3 walls");
    let ids = |w: &str| -> Vec<String> { (0..sel.num_rows()).filter(|&k| ss[k] == w).map(|k| sr[k].clone()).collect() };
    assert_eq!(ids("wall_3"), ids("wall_6"), "same site, same selection");
    assert_eq!(ids("wall_3"), ids("wall_9"));
    assert_eq!((0..21).filter(|&k| run[k]).count(), 3, "--wall-records 1: the first selected record of each wall");
    let inputs = rockfrag::inputs::load_inputs(&[shipped()]).unwrap();
    let by_id: BTreeMap<&str, &rockfrag::inputs::InputFile> = inputs.iter().map(|i| (i.file.record_id.as_str(), i)).collect();
    let periods: Vec<f64> = (0..100).map(|j| 0.02 * 250f64.powf(j as f64 / 99.0)).collect();
    let ag = 0.4 * 9.81;
    let eta = (0.07f64 / (0.02 + 0.02)).sqrt();
    let settings = rockfrag_ims::SpectrumSettings::new(periods.clone(), 0.02).unwrap();
    let chosen = ids("wall_3");
    let sd: Vec<Vec<f64>> = chosen
        .iter()
        .map(|id| {
            let r = by_id[id.as_str()].record().unwrap();
            rockfrag_ims::response_spectrum(&rockfrag_ims::GroundMotion::new(&r.values, r.dt).unwrap(), &settings).sd
        })
        .collect();
    let used: Vec<usize> = (0..periods.len()).filter(|&j| periods[j] >= 0.1 && periods[j] <= 2.5).collect();
    let e = used
        .iter()
        .map(|&j| {
            let mean = sd.iter().map(|s| s[j]).sum::<f64>() / 7.0;
            let target = ec8_type1_displacement(periods[j], ag, "B", eta);
            ((mean - target) / target).powi(2)
        })
        .sum::<f64>()
        / used.len() as f64;
    println!("selection {chosen:?}: MSE recomputed {e:.6e}, reported {:.6e}, bound {:.3e}, gap {:.3e}", mse[0], lb[0], gap[0]);
    for k in 0..21 {
        assert!((mse[k] - e).abs() <= 1e-9 * e, "row {k}: reported {} vs recomputed {e}", mse[k]);
        assert!(lb[k] >= 0.0 && lb[k] <= mse[k] && gap[k] == mse[k] - lb[k]);
    }

    // --- the profiles are the means of the per-record rows
    let rec = table(&out, "wall_profile_records");
    let (rs, rc, rr, rst, rstatus) = (strings(&rec, "structure"), strings(&rec, "configuration"), strings(&rec, "record_id"), floats(&rec, "storey"), strings(&rec, "status"));
    let (rd, ra, rv, rm, rpga) = (floats(&rec, "peak_floor_displacement_m"), floats(&rec, "peak_floor_acceleration_g"), floats(&rec, "peak_storey_shear_kn"), floats(&rec, "peak_storey_moment_kn_m"), floats(&rec, "pga_g"));
    assert_eq!(rec.num_rows(), 3 * (3 + 6 + 9), "one record x 3 configurations x storeys");
    assert!(rstatus.iter().all(|s| s == "completed"), "{rstatus:?}");
    let p = table(&out, "wall_profiles");
    let (ps, pc, pst, pn) = (strings(&p, "structure"), strings(&p, "configuration"), floats(&p, "storey"), floats(&p, "n_completed"));
    let cols = [
        ("mean_peak_floor_displacement_m", &rd),
        ("mean_peak_floor_acceleration_g", &ra),
        ("mean_peak_storey_shear_kn", &rv),
        ("mean_peak_storey_moment_kn_m", &rm),
    ];
    let fam = floats(&p, "mean_floor_acceleration_magnification");
    assert_eq!(p.num_rows(), 3 * 18);
    for (name, per_record) in cols {
        let means = floats(&p, name);
        for i in 0..p.num_rows() {
            let rows: Vec<usize> = (0..rec.num_rows()).filter(|&k| rs[k] == ps[i] && rc[k] == pc[i] && rst[k] == pst[i] && rstatus[k] == "completed").collect();
            assert_eq!(rows.len() as f64, pn[i]);
            let mean = rows.iter().map(|&k| per_record[k]).sum::<f64>() / rows.len() as f64;
            assert_eq!(means[i], mean, "{name} row {i}");
            let fam_mean = rows.iter().map(|&k| ra[k] / rpga[k]).sum::<f64>() / rows.len() as f64;
            assert_eq!(fam[i], fam_mean);
        }
    }

    // --- the per-record peaks against rockfrag_fibre::run_transient (a second code path)
    let record_id = &chosen[0];
    let record = by_id[record_id.as_str()].record().unwrap();
    let walls = rockfrag::study::Study::builtin_default().unwrap().walls;
    let wall = walls.iter().find(|w| w.name == "wall_3").unwrap();
    let archetype = &wall.archetype;
    for conf in ["bare", "clutched"] {
        let model = rockfrag_fibre::FibreWall::new(archetype, conf).unwrap();
        let r = rockfrag_fibre::run_transient(&model, &record.values, record.dt, 1.0, &wall.settings);
        let rows: Vec<usize> = (0..rec.num_rows()).filter(|&k| rs[k] == "wall_3" && rc[k] == conf && &rr[k] == record_id).collect();
        assert_eq!(rows.len(), 3);
        for (s, &k) in rows.iter().enumerate() {
            assert_eq!(ra[k], r.peak_floor_acceleration_g[s], "{conf} storey {}", s + 1);
            assert_eq!(rv[k], r.peak_storey_shear_kn[s]);
            assert_eq!(rm[k], r.peak_storey_moment_kn_m[s]);
        }
        let roof = rd[rows[2]] / archetype.total_height();
        assert!((roof / r.peak_roof_drift - 1.0).abs() <= 1e-15, "{conf}: {roof} vs {}", r.peak_roof_drift);
    }

    let ims = table(&out, "intensity_measures");
    let pga: BTreeMap<String, f64> = strings(&ims, "record_id").into_iter().zip(floats(&ims, "pga_g")).collect();
    for k in 0..rec.num_rows() {
        assert_eq!(rpga[k], pga[&rr[k]], "pga of {}", rr[k]);
    }

    // --- DDBD reference values
    let (dd, dv) = (floats(&p, "design_floor_displacement_m"), floats(&p, "design_storey_shear_kn"));
    for (wall, n) in [("wall_3", 3usize), ("wall_6", 6), ("wall_9", 9)] {
        let d = rockfrag_design::design(&rockfrag_design::BuildingSpec::thesis(n).unwrap()).unwrap();
        let rows: Vec<usize> = (0..p.num_rows()).filter(|&k| ps[k] == wall && pc[k] == "bare").collect();
        for (s, &k) in rows.iter().enumerate() {
            assert!((dd[k] - d.sdof.floor_displacements[s]).abs() <= 1e-12 * dd[k].abs());
            let v: f64 = d.sdof.floor_forces[s..].iter().sum();
            assert!((dv[k] - v).abs() <= 1e-12 * v.abs());
        }
    }
    for q in ["displacement", "acceleration", "shear", "moment"] {
        assert!(out.join("plots").join(format!("profile_wall_9_{q}.svg")).is_file(), "{q}");
    }

    // --- cached
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "1"]);
    let (stdout, _) = text(&o);
    assert!(o.status.success());
    assert!(stdout.lines().any(|l| l.contains("wall_profiles") && l.contains("fresh")), "{stdout}");
    let o = rockfrag(&["status", "--out", out.to_str().unwrap(), "--wall-records", "1"]);
    let (stdout, _) = text(&o);
    assert!(stdout.lines().any(|l| l.starts_with("wall_profiles") && l.contains("fresh")), "{stdout}");
    std::fs::remove_file(out.join("wall_profiles.parquet")).unwrap();
    let o = rockfrag(&["run", "--out", out.to_str().unwrap(), "--wall-records", "1"]);
    let (stdout, _) = text(&o);
    assert!(stdout.lines().any(|l| l.contains("wall_profiles") && l.contains("(0 computed, 3 cached)")), "{stdout}");
}
