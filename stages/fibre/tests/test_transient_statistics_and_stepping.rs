//! The 3-storey thesis wall (bare) under a 4-s two-cycle sine pulse that makes it rock, checked
//! on the solver statistics and on the step options of issue 14:
//! (a) fixed steps: `steps` = ⌈duration/dt⌉, min/max step = dt (1e-12 s), iterations ≥ steps,
//! 1 ≤ factorisations ≤ iterations, no adaptive rejections, the wall uplifts (damping switches);
//! (b) the default tolerances (force 1e-2 kN, displacement 1e-8 m) give the peaks of the strict
//! ones (1e-6 kN, 1e-10 m) to 1e-4 relative (measured ≤ 3e-6) with fewer iterations;
//! (c) the adaptive option against the converged fixed-step solution (dt = 1e-4 s): peak roof
//! drift, inter-storey drift and base rotation within 2 % (measured 0.09–0.66 %; fixed 1e-3:
//! 0.08–0.27 %), fewer steps than fixed 1e-3 (measured 2003 vs 4000), step sizes within [h_min, h_max], and two runs
//! bit-identical (deterministic).
use rockfrag_fibre::{run_transient, AdaptiveStepping, FibreResponse, FibreWall, TransientSettings, TransientStatus, WallArchetype};

mod common;
use common::{pulse, RDT};

fn peaks(r: &FibreResponse) -> [f64; 3] {
    [r.peak_roof_drift, r.max_interstorey_drift, r.peak_base_rotation_rad]
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn fixed_step_statistics_tolerances_and_adaptive_option() {
    let wall = FibreWall::new(&WallArchetype::thesis(3).unwrap(), "bare").unwrap();
    let rec = pulse();
    // (a)
    let fixed = run_transient(&wall, &rec, RDT, 1.0, &TransientSettings::default());
    assert_eq!(fixed.status, TransientStatus::Completed);
    let st = fixed.stats;
    assert_eq!(st.steps, 4000);
    assert!((st.min_step - 1e-3).abs() < 1e-12 && (st.max_step - 1e-3).abs() < 1e-12, "{st:?}");
    assert!(st.newton_iterations >= st.steps && st.factorizations >= 1 && st.factorizations <= st.newton_iterations, "{st:?}");
    assert_eq!(st.error_rejections + st.event_rejections, 0);
    assert!(st.damping_switches > 0 && fixed.uplift_fraction > 0.0, "the pulse must make the wall rock: {st:?}");
    // (b)
    let strict = run_transient(&wall, &rec, RDT, 1.0, &TransientSettings::new(1e-3, 1e-6, 1e-10, 50, 8, true, false).unwrap());
    assert_eq!(strict.status, TransientStatus::Completed);
    for (a, b) in peaks(&fixed).iter().zip(peaks(&strict)) {
        eprintln!("default vs strict tolerances: {:.3e}", rel(*a, b));
        assert!(rel(*a, b) <= 1e-4, "default {a} vs strict {b}");
    }
    assert!(fixed.stats.newton_iterations < strict.stats.newton_iterations);
    // (c)
    let reference = run_transient(&wall, &rec, RDT, 1.0, &TransientSettings::new(1e-4, 1e-6, 1e-10, 50, 8, true, false).unwrap());
    assert_eq!(reference.status, TransientStatus::Completed);
    let adaptive_settings = TransientSettings::default().with_adaptive(Some(AdaptiveStepping::default()));
    let adaptive = run_transient(&wall, &rec, RDT, 1.0, &adaptive_settings);
    assert_eq!(adaptive.status, TransientStatus::Completed);
    for ((a, f), r) in peaks(&adaptive).iter().zip(peaks(&fixed)).zip(peaks(&reference)) {
        eprintln!("adaptive {:.3e}, fixed 1e-3 {:.3e} relative to dt = 1e-4", rel(*a, r), rel(f, r));
        assert!(rel(*a, r) <= 0.02, "adaptive {a} vs reference {r}");
    }
    let ad = AdaptiveStepping::default();
    let h_max = ad.effective_max_step(RDT);
    let h_min = h_max / (1 << ad.levels()) as f64;
    let sa = adaptive.stats;
    eprintln!("adaptive: {sa:?}");
    assert!(sa.steps < st.steps, "{} adaptive steps vs {} fixed", sa.steps, st.steps);
    assert!(sa.min_step >= h_min * (1.0 - 1e-12) && sa.max_step <= h_max * (1.0 + 1e-12), "{sa:?}");
    assert!(sa.newton_iterations >= sa.steps);
    let again = run_transient(&wall, &rec, RDT, 1.0, &adaptive_settings);
    assert_eq!(again, adaptive, "adaptive runs must be deterministic");
}
