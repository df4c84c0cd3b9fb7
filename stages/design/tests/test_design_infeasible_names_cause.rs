//! Regression (issue 10): an infeasible design names its cause and the input that drives it.
//! Before, the 3-storey thesis building at a_g = 0.6 g failed with "invalid `rotation` = 0.0"
//! (k_el clamped to 1 gave θ_imp = 0). A designer-chosen fuse too weak for E_d names the
//! configuration's `fuse_bars` and both forces. Behavioural tests (the messages), no tolerance.
use rockfrag_design::{design, BuildingSpec, DesignError};

#[test]
fn strong_demand_names_the_cause_and_the_driving_inputs() {
    // 0.6 g: the wall (a single candidate, 2 cables fixed) is designed and the violated limit is
    // reported (tendon stress ratio ≈ 2.8 > 0.9), not an error about `rotation`.
    let mut s = BuildingSpec::thesis(3).unwrap();
    s.site.peak_ground_acceleration_g = 0.6;
    let d = design(&s).unwrap();
    let v = d.checks.violation().expect("a violated limit at 0.6 g");
    assert!(v.starts_with("tendon stress ratio"), "{v}");
    // stronger demands: no section (0.8, 1.2 g) or μ ≤ 2/3 (1.0, 1.5 g) — an Infeasible error
    // with the cause and the driving inputs
    for pga in [0.8, 1.0, 1.2, 1.5] {
        let mut s = BuildingSpec::thesis(3).unwrap();
        s.site.peak_ground_acceleration_g = pga;
        let e = design(&s).unwrap_err();
        let text = e.to_string();
        println!("{pga} g: {text}");
        assert!(!text.contains("invalid `rotation`"), "{text}");
        assert!(text.contains(&format!("site.peak_ground_acceleration_g = {pga}")) && text.contains("wall.candidates"), "{text}");
        match e {
            DesignError::Infeasible { cause, .. } => assert!(cause.contains("design moment"), "{cause}"),
            other => panic!("{pga} g: unexpected error {other:?}"),
        }
    }
}

#[test]
fn a_chosen_fuse_below_the_design_force_is_an_error_naming_it() {
    let mut s = BuildingSpec::thesis(3).unwrap();
    s.inerter.configurations[0].fuse_bars = Some(rockfrag_design::building::FuseBarsSpec { count: 1, diameter_mm: 16.0 });
    let text = design(&s).unwrap_err().to_string();
    assert!(text.contains("inerter.configurations[inerter].fuse_bars") && text.contains("E_d"), "{text}");
}
