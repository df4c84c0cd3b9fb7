//! The default transient solver's fast path — the modified Newton that reuses the factorised
//! effective stiffness across iterations and steps while convergence is fast and no material
//! branch changes — against plain full Newton (tangent reassembled and refactorised at every
//! iteration, `TransientSettings::with_full_newton(true)`, the second method), both at the default
//! tolerances (1e-2 kN, 1e-8 m), on the 3-storey thesis wall under a 4-s two-cycle 0.35 g sine
//! pulse that makes it rock: bare, with the rigid inerter and with the clutched inerter. The
//! peaks (roof drift, inter-storey drifts, base rotation, floor accelerations, storey shears and
//! moments) agree to 1e-3 relative (measured 1.8e-4, a peak floor acceleration or force at an
//! impact), the drift and base-rotation peaks to 1e-5 (measured 2.7e-6), the modified Newton factorises far
//! less often (full Newton: at least once per step), and both complete.
use rockfrag_fibre::{run_transient, FibreResponse, FibreWall, TransientSettings, TransientStatus, WallArchetype};

mod common;
use common::{pulse, RDT};

/// Relative agreement required of every peak (measured max over the three configurations: 1.8e-4).
const TOLERANCE: f64 = 1e-3;

fn peaks(r: &FibreResponse) -> Vec<f64> {
    let mut p = vec![r.peak_roof_drift, r.peak_base_rotation_rad];
    p.extend(&r.peak_interstorey_drift);
    p.extend(&r.peak_floor_acceleration_g);
    p.extend(&r.peak_storey_shear_kn);
    p.extend(&r.peak_storey_moment_kn_m);
    p
}

#[test]
fn modified_newton_matches_full_newton_on_a_rocking_wall() {
    let archetype = WallArchetype::thesis(3).unwrap();
    let rec = pulse();
    let fast = TransientSettings::default();
    let full = TransientSettings::default().with_full_newton(true);
    assert!(!fast.full_newton() && full.full_newton());
    let mut worst = 0.0f64;
    let mut worst_displacement = 0.0f64;
    for configuration in ["bare", "inerter", "clutched"] {
        let wall = FibreWall::new(&archetype, configuration).unwrap();
        let a = run_transient(&wall, &rec, RDT, 1.0, &fast);
        let b = run_transient(&wall, &rec, RDT, 1.0, &full);
        assert_eq!(a.status, TransientStatus::Completed, "{configuration}");
        assert_eq!(b.status, TransientStatus::Completed, "{configuration}");
        assert!(a.uplift_fraction > 0.0, "{configuration}: the pulse must make the wall rock");
        // full Newton factorises at every iteration that is not a line-search backtrack or the
        // convergence check of an iterate whose last correction was already small enough
        assert!(b.stats.factorizations + b.stats.line_searches <= b.stats.newton_iterations && b.stats.factorizations >= b.stats.steps, "{configuration}: {:?}", b.stats);
        eprintln!("{configuration}: modified {:?}\n  full {:?}", a.stats, b.stats);
        assert!(5 * a.stats.factorizations < b.stats.factorizations, "{configuration}: {:?} vs {:?}", a.stats, b.stats);
        for (k, (x, y)) in peaks(&a).iter().zip(peaks(&b)).enumerate() {
            let e = if y == 0.0 { x.abs() } else { (x / y - 1.0).abs() };
            worst = worst.max(e);
            if k < 2 + a.peak_interstorey_drift.len() {
                worst_displacement = worst_displacement.max(e);
            }
        }
    }
    assert!(worst_displacement <= 1e-5, "modified vs full Newton: max relative difference of the drift and rotation peaks {worst_displacement:e}");
    assert!(worst <= TOLERANCE, "modified vs full Newton: max relative difference of the peaks {worst:e}");
    eprintln!("modified vs full Newton: max relative difference of the peaks {worst:e}, of the drift and rotation peaks {worst_displacement:e}");
}
