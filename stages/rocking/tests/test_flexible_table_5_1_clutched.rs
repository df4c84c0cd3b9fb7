//! Table 5.1 clutched cases (thesis §5.5, Fig 5.15): flexible oscillator p = 1 rad/s (the spec's
//! reading of "p = 1 Hz"), α = 0.15, ξ_fc = 0.02, ξ_up = 0, σ = 0.5 with a clutched pair
//! (eq 5.43), VVEL, ω_n/p ∈ {5, 10, 20}, under the first 20 s of the Table 5.1 records shipped
//! with rockfrag, unscaled: Lucerne LCN260, Rinaldi RRS228, Holtville P.O. HVP225 (Imperial
//! Valley-06; El Centro Diff. Array is not shipped) and Parachute Test Site PTS225 (N. Palm
//! Springs is not shipped).
//!
//! Reference: `tests/reference/flexible_table_5_1_clutched.json`, written by
//! `tests/reference/flexible_clutched_reference.py`, an independent integrator of the thesis'
//! equations (eq 5.3–5.5, rocking in the Lagrangian (R, β) of eq 5.31–5.32, eq 5.43, VVEL
//! eq 5.58) with scipy's DOP853 at rtol 1e-12 and all events within 1e-12 s applied together.
//! Tolerances (crate at rtol 1e-11, atol 1e-14): relative 1e-8 on peak θ and peak drift (both
//! located at zeros of θ̇ / Ẋ; measured agreement ≤ 7e-10), 1e-6 on peak u (≤ 5e-7) and 1e-5 on
//! peak absolute acceleration (a sampled maximum, refined differently by the two codes; ≤ 5e-7);
//! the number of impacts must be equal. Before the simultaneous-event fix these cases were off by
//! 1e-2 to 1.6e-1 on θ.
//!
//! The adapted-ADJ impact model (no reference here; see test_flexible_reference_rk4_comparison)
//! must run to completion under Rinaldi with consistent peaks.
mod common;
use common::{read_at2, rel};
use rockfrag_rocking::*;

fn records_dir() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../catalogue/data/records").to_owned()
}

fn motion(name: &str, duration: f64) -> SampledMotion {
    let (acc, dt) = read_at2(&format!("{}/{name}.AT2.gz", records_dir()));
    let n = ((duration / dt).round() as usize + 1).min(acc.len());
    SampledMotion::new(acc[..n].to_vec(), dt, 1.0).unwrap()
}

fn oscillator(ratio: f64, impact: FlexibleImpactModel) -> FlexibleOscillator {
    FlexibleOscillator::new(
        FlexibleOscillatorParameters::new(0.15, 1.0, ratio, 0.02)
            .with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 })
            .with_impact_model(impact),
    )
    .unwrap()
}

#[test]
fn clutched_record_cases_match_independent_reference() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/flexible_table_5_1_clutched.json")).unwrap();
    let reference: serde_json::Value = serde_json::from_str(&text).unwrap();
    let duration = reference["duration_s"].as_f64().unwrap();
    let cases = reference["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 12);
    let mut worst = [0.0f64; 4];
    for case in cases {
        let name = case["record"].as_str().unwrap();
        let ratio = case["omega_n_over_p"].as_f64().unwrap();
        let o = oscillator(ratio, FlexibleImpactModel::Vvel);
        let settings = SolverSettings::with_tolerances(1e-11, 1e-14).unwrap();
        let r = simulate(&Model::from(o), &motion(name, duration), &InitialState::at_rest(), &settings, false).response;
        let f = |k: &str| case[k].as_f64().unwrap();
        let e = [
            rel(r.peak_rotation_rad, f("peak_rotation_rad")),
            rel(r.peak_deformation_m.unwrap(), f("peak_deformation_m")),
            rel(r.peak_drift.unwrap(), f("peak_drift")),
            rel(r.peak_abs_acceleration_g.unwrap(), f("peak_abs_acceleration_g")),
        ];
        eprintln!(
            "{name} wn/p={ratio}: theta {:.9e} / ref {:.9e} (rel {:.1e}), u rel {:.1e}, drift rel {:.1e}, acc rel {:.1e}, impacts {} / {}",
            r.peak_rotation_rad,
            f("peak_rotation_rad"),
            e[0],
            e[1],
            e[2],
            e[3],
            r.impacts,
            case["impacts"]
        );
        assert_eq!(r.status, SolveStatus::Completed, "{name} {ratio}");
        assert!(!r.overturned && !case["overturned"].as_bool().unwrap());
        for (k, (name_q, tol)) in [("rotation", 1e-8), ("deformation", 1e-6), ("drift", 1e-8), ("absolute acceleration", 1e-5)].iter().enumerate() {
            assert!(e[k] < *tol, "{name} wn/p={ratio}: peak {name_q} rel error {:.2e}", e[k]);
            worst[k] = worst[k].max(e[k]);
        }
        assert_eq!(r.impacts, case["impacts"].as_u64().unwrap(), "{name} wn/p={ratio}: impacts");
    }
    eprintln!("worst relative errors: theta {:.1e}, u {:.1e}, drift {:.1e}, acc {:.1e}", worst[0], worst[1], worst[2], worst[3]);
}

#[test]
fn adapted_adj_rinaldi_runs_to_completion() {
    let exc = motion("RSN1063_NORTHR_RRS228", 20.0);
    for ratio in [5.0, 10.0, 20.0] {
        let o = oscillator(ratio, FlexibleImpactModel::AdaptedAdj);
        let sim = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &SolverSettings::default(), true);
        let r = &sim.response;
        let h = sim.history.as_ref().unwrap();
        let switches = h.events.iter().filter(|e| matches!(e.kind, EventKind::ClutchEngaged | EventKind::ClutchReleased)).count();
        assert!(matches!(r.status, SolveStatus::Completed | SolveStatus::Overturned { .. }), "{:?}", r.status);
        assert!(r.uplifted && switches > 0);
        for v in [r.peak_rotation_rad, r.peak_angular_acceleration_rad_s2, r.peak_inerter_force] {
            assert!(v.is_finite() && v > 0.0);
        }
        let (u, d, a) = (r.peak_deformation_m.unwrap(), r.peak_drift.unwrap(), r.peak_abs_acceleration_g.unwrap());
        assert!(u.is_finite() && u > 0.0 && d.is_finite() && d > 0.0 && a.is_finite() && a > 0.0);
        if !r.overturned {
            // Drift combines rotation and deformation: max|X|/H never exceeds θ_max + u_max/H (small angles, to 1 %).
            assert!(d <= (r.peak_rotation_rad + u / o.height()) * 1.01);
        }
    }
}
