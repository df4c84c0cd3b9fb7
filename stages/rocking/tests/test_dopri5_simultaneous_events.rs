//! Simultaneous events (issue 10, part 2): the integrator reports every event function that
//! crosses within the location tolerance of the earliest one, and ends the segment on the post
//! side of all of them, so that none fires again on restart.
//!
//! System: `y' = 1` from `y(0) = −1` (exact solution `y = t − 1`), event functions
//! `g0 = y − ½`, `g1 = 3(y − ½)` (the same crossing at t = 1.5, scaled, as the flexible
//! oscillator's uplift-rate event `∝ u̇` and its clutch event `u̇`), `g2 = y − 0.501`
//! (t = 1.501) and `g3 = ½ − y`, which counts only rising crossings and so would fire (at
//! t = 1.5) only if directions were ignored.
//! Reference: the closed form.
//! Tolerances: crossing times within 1e-14 s (event_tol 1e-15 relative); exact set membership.
use rockfrag_rocking::dopri5::{EventSet, SegmentEnd};
use rockfrag_rocking::solver::{EventDirection, HybridSystem};
use rockfrag_rocking::{DormandPrince5, SolveStats, SolverSettings};

struct Ramp;

impl HybridSystem<1> for Ramp {
    fn derivatives(&self, _t: f64, _y: &[f64; 1], dydt: &mut [f64; 1]) {
        dydt[0] = 1.0;
    }
    fn event_count(&self) -> usize {
        4
    }
    fn events(&self, _t: f64, y: &[f64; 1], values: &mut [f64]) {
        values[0] = y[0] - 0.5;
        values[1] = 3.0 * (y[0] - 0.5);
        values[2] = y[0] - 0.501;
        values[3] = 0.5 - y[0];
    }
    fn event_direction(&self, index: usize) -> EventDirection {
        match index {
            3 => EventDirection::Rising,
            _ => EventDirection::Either,
        }
    }
}

#[test]
fn coinciding_events_are_reported_together() {
    let integrator = DormandPrince5::new(SolverSettings::default());
    let mut stats = SolveStats::default();
    let no_bp = |_t: f64| None;
    let mut observer = |_s: &rockfrag_rocking::dopri5::DenseStep<1>| {};
    let seg = integrator.integrate(&Ramp, 0.0, [-1.0], 2.0, None, &no_bp, &mut stats, &mut observer);
    let SegmentEnd::Event { index, fired } = seg.end else { panic!("{:?}", seg.end) };
    assert!((seg.t - 1.5).abs() < 1e-14, "t = {}", seg.t);
    assert!(index <= 1);
    assert!(fired.contains(0) && fired.contains(1), "{fired:?}");
    assert!(!fired.contains(2) && !fired.contains(3), "{fired:?}");
    assert_eq!(fired.len(), 2);
    assert_eq!(fired.count_in(0..2), 2);
    // On the post side of both crossings: a restart sees the next event only.
    assert!(seg.y[0] >= 0.5);
    let seg2 = integrator.integrate(&Ramp, seg.t, seg.y, 2.0, Some(seg.h_next), &no_bp, &mut stats, &mut observer);
    let SegmentEnd::Event { index, fired } = seg2.end else { panic!("{:?}", seg2.end) };
    assert_eq!(index, 2);
    assert_eq!(fired, EventSet::only(2));
    assert!((seg2.t - 1.501).abs() < 1e-14, "t = {}", seg2.t);
}
