//! The simulation driver: rest / rocking phases, uplift, impacts, clutch switches, overturning.
//!
//! Phases:
//! * **Rest** (full contact): the state is `(0, 0)` and nothing is integrated. The excitation is
//!   scanned interval by interval (never across a breakpoint, never longer than
//!   [`Excitation::max_scan_step`]); the maxima of `a_g` and `−a_g` on each interval are found by
//!   golden-section search (endpoints only for piecewise-linear records), and the first crossing of
//!   the uplift threshold is located by regula falsi to `event_tol`. Uplift is strict: `|a_g| >`
//!   threshold. `a_g > 0` rocks the body towards `θ < 0`, and vice versa.
//! * **Rocking**: Dormand–Prince 5(4) on `(θ, θ̇)` with the event functions `sgnθ·θ` (impact),
//!   `π/2 − |θ|` (overturning) and, for a clutched pair, `θ̇` and the load `Q` (the clutch condition
//!   `θ̇·θ̈ > 0` of eq 3.11 changes only where one of them changes sign, because `θ̈ = k·Q`, `k > 0`).
//! * **Simultaneous events**: every event that crosses within the location tolerance of the
//!   earliest one is applied at that instant before integration resumes
//!   ([`SegmentEnd::Event`]'s `fired`), in this order: overturning (ends the run), clutch
//!   switches (one toggle per switch event), impact (after which the clutch is re-evaluated).
//! * **Impact**: `θ̇₂ = e·θ̇₁` with the model's velocity factor, pivot switches. The body is set to
//!   rest when `|θ̇₂| < 10⁻⁵·p·α` (post-impact kinetic energy below ~10⁻¹⁰ of the uplift scale
//!   `(pα)²`; the largest free-rocking excursion it could still produce is below `10⁻¹⁰·α`), or when two
//!   impacts are less than `10⁻⁹/p` apart (an accumulation of impacts). A body at rest re-uplifts
//!   as soon as `|a_g|` exceeds the threshold again.

use crate::dopri5::{DenseStep, DormandPrince5, SegmentEnd};
use crate::solver::sign;
use crate::excitation::Excitation;
use crate::model::{InitialState, Model, SdofRocking, OVERTURNING_ROTATION};
use crate::response::{EventKind, EventRecord, History, Response, Simulation};
use crate::roots::{before, golden_max, locate_crossing};
use crate::solver::{EventDirection, HybridSystem, SolveStats, SolveStatus, SolverSettings};

/// Post-impact `|θ̇|` below this fraction of `p·α` sets the body to rest.
pub const REST_VELOCITY_FRACTION: f64 = 1e-5;
/// Two impacts closer than this many `1/p` set the body to rest.
pub const REST_IMPACT_INTERVAL: f64 = 1e-9;

struct RockingPhase<'a> {
    model: &'a dyn SdofRocking,
    excitation: &'a dyn Excitation,
    side: f64,
    engaged: bool,
    clutched: bool,
}

impl HybridSystem<2> for RockingPhase<'_> {
    fn derivatives(&self, t: f64, y: &[f64; 2], dydt: &mut [f64; 2]) {
        dydt[0] = y[1];
        dydt[1] = self.model.angular_acceleration(y[0], self.excitation.acceleration(t), self.side, self.engaged);
    }
    fn event_count(&self) -> usize {
        if self.clutched {
            4
        } else {
            2
        }
    }
    fn events(&self, t: f64, y: &[f64; 2], values: &mut [f64]) {
        values[0] = self.side * y[0];
        values[1] = OVERTURNING_ROTATION - self.side * y[0];
        if self.clutched {
            values[2] = y[1];
            values[3] = self.model.load(y[0], self.excitation.acceleration(t), self.side);
        }
    }
    fn event_direction(&self, index: usize) -> EventDirection {
        match index {
            0 | 1 => EventDirection::Falling,
            _ => EventDirection::Either,
        }
    }
    fn initial_event_sign(&self, index: usize, value: f64) -> f64 {
        if (index == 0 && value == 0.0) || value > 0.0 {
            1.0
        } else if value < 0.0 {
            -1.0
        } else {
            0.0
        }
    }
}

struct Peaks {
    rotation: f64,
    velocity: f64,
    acceleration: f64,
    inerter: f64,
    shear: Option<f64>,
}

fn max_opt(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.max(y)),
        (x, None) => x,
        (None, y) => y,
    }
}

/// Runs `model` under `excitation` from `initial` over `[0, excitation.duration()]`.
///
/// Never panics and never fails: the outcome is in [`Response::status`]. With `record_history` the
/// time history and the list of located events are returned too.
pub fn simulate(model: &Model, excitation: &dyn Excitation, initial: &InitialState, settings: &SolverSettings, record_history: bool) -> Simulation {
    match model {
        Model::RigidBlock(b) => run_sdof(b, excitation, initial, settings, record_history),
        Model::PostTensionedWall(w) => run_sdof(w, excitation, initial, settings, record_history),
        Model::FlexibleOscillator(o) => crate::flexible::run(o, excitation, initial, settings, record_history),
    }
}


fn engaged_for(model: &dyn SdofRocking, clutched: bool, t: f64, theta: f64, velocity: f64, side: f64, excitation: &dyn Excitation) -> bool {
    if !clutched {
        return true;
    }
    let q = model.load(theta, excitation.acceleration(t), side);
    let prod = velocity * q;
    prod > 0.0 || velocity == 0.0 || q == 0.0
}

/// Scans a rest phase from `t0` for the first uplift before `t_end`. Returns the uplift time and
/// side (or `None`), and the peak `|a_g|` over the scanned part.
fn scan_rest(excitation: &dyn Excitation, threshold: f64, t0: f64, t_end: f64, event_tol: f64) -> (Option<(f64, f64)>, f64) {
    let a0 = excitation.acceleration(t0);
    let mut peak = a0.abs();
    if a0.abs() > threshold {
        return (Some((t0, -sign(a0))), peak);
    }
    let scan = excitation.max_scan_step();
    let linear = excitation.is_piecewise_linear();
    let mut t = t0;
    while t < t_end {
        let mut t1 = if scan.is_finite() { t + scan } else { t_end };
        let mut on_bp = false;
        if let Some(b) = excitation.next_breakpoint(t) {
            if b <= t1 {
                t1 = b;
                on_bp = true;
            }
        }
        if t1 >= t_end {
            t1 = t_end;
            on_bp = false;
        }
        let tl = if on_bp { before(t1) } else { t1 };
        if tl <= t {
            t = t1;
            continue;
        }
        let tol = 1e-10 * (tl - t);
        let mut best: Option<(f64, f64)> = None;
        for s in [1.0f64, -1.0] {
            let f = |x: f64| s * excitation.acceleration(x.min(tl));
            let (tm, fm) = if linear {
                let (fa, fb) = (f(t), f(tl));
                if fa >= fb {
                    (t, fa)
                } else {
                    (tl, fb)
                }
            } else {
                golden_max(f, t, tl, tol)
            };
            peak = peak.max(fm.abs());
            if fm > threshold {
                // First crossing of s·a_g = threshold in [t, tm]: g = s·a − thr goes − → +.
                let tc = if f(t) > threshold {
                    t
                } else {
                    locate_crossing(|x| f(x) - threshold, t, tm, -1.0, event_tol * tm.abs().max(1.0))
                };
                if best.is_none() || best.is_some_and(|(tb, _)| tc < tb) {
                    best = Some((tc, -s));
                }
            }
        }
        if let Some(b) = best {
            return (Some(b), peak);
        }
        // The right limit at a breakpoint may jump above the threshold.
        if on_bp {
            let a = excitation.acceleration(t1);
            peak = peak.max(a.abs());
            if a.abs() > threshold {
                return (Some((t1, -sign(a))), peak);
            }
        }
        t = t1;
    }
    (None, peak)
}

fn run_sdof(model: &dyn SdofRocking, excitation: &dyn Excitation, initial: &InitialState, settings: &SolverSettings, record: bool) -> Simulation {
    let t_end = excitation.duration();
    let integrator = DormandPrince5::new(*settings);
    let mut stats = SolveStats::default();
    let mut history = if record { Some(History::default()) } else { None };
    let threshold = model.uplift_threshold();
    let p = model.frequency_parameter();
    let alpha = model.slenderness();
    let clutched = model.inerter().is_clutched();
    let rest_velocity = REST_VELOCITY_FRACTION * p * alpha;
    let rest_interval = REST_IMPACT_INTERVAL / p;

    let mut peaks = Peaks {
        rotation: initial.rotation_rad().abs(),
        velocity: initial.angular_velocity_rad_s().abs(),
        acceleration: 0.0,
        inerter: 0.0,
        shear: None,
    };
    let mut uplifted = false;
    let mut t = 0.0;
    let mut y = [initial.rotation_rad(), initial.angular_velocity_rad_s()];
    let mut rocking = y[0] != 0.0 || y[1] != 0.0;
    let mut side = if y[0] != 0.0 { sign(y[0]) } else { sign(y[1]) };
    let mut engaged = true;
    if rocking {
        uplifted = true;
        engaged = engaged_for(model, clutched, 0.0, y[0], y[1], side, excitation);
    }
    let mut h_next: Option<f64> = None;
    let mut last_impact = f64::NEG_INFINITY;
    let next_bp = |tt: f64| excitation.next_breakpoint(tt);
    let status;

    loop {
        if t >= t_end {
            status = SolveStatus::Completed;
            break;
        }
        if !rocking {
            if let Some(h) = history.as_mut() {
                h.push(t, 0.0, 0.0, 0.0, 0.0);
            }
            let (found, peak_ag) = scan_rest(excitation, threshold, t, t_end, settings.event_tol());
            peaks.shear = max_opt(peaks.shear, model.base_shear_at_rest(peak_ag));
            match found {
                None => {
                    t = t_end;
                    if let Some(h) = history.as_mut() {
                        h.push(t, 0.0, 0.0, 0.0, 0.0);
                    }
                    status = SolveStatus::Completed;
                    break;
                }
                Some((tu, s)) => {
                    t = tu;
                    side = s;
                    y = [0.0, 0.0];
                    rocking = true;
                    uplifted = true;
                    engaged = true;
                    h_next = None;
                    stats.events += 1;
                    peaks.shear = max_opt(peaks.shear, model.base_shear_rocking(0.0));
                    if let Some(h) = history.as_mut() {
                        h.events.push(EventRecord { t, kind: EventKind::Uplift, angular_velocity_before: 0.0, angular_velocity_after: 0.0 });
                    }
                    continue;
                }
            }
        }

        if let Some(h) = history.as_mut() {
            let a = model.angular_acceleration(y[0], excitation.acceleration(t), side, engaged);
            h.push(t, y[0], y[1], a, model.inerter_force_per_mass(y[0], a, side, engaged));
        }
        let phase = RockingPhase { model, excitation, side, engaged, clutched };
        let mut observer = |step: &DenseStep<2>| observe(model, excitation, side, engaged, step, &mut peaks, history.as_mut());
        let seg = integrator.integrate(&phase, t, y, t_end, h_next, &next_bp, &mut stats, &mut observer);
        t = seg.t;
        y = seg.y;
        h_next = Some(seg.h_next);
        if let Some(end) = seg.end.terminal_status(t, &stats) {
            status = end;
            break;
        }
        let SegmentEnd::Event { fired, .. } = seg.end else {
            status = SolveStatus::Completed; // unreachable: every other end is terminal above
            break;
        };
        // All events that fired at this instant, in a defined order: overturning (terminal),
        // then clutch switches (no state jump), then the impact.
        if fired.contains(1) {
            stats.events += 1;
            peaks.rotation = peaks.rotation.max(OVERTURNING_ROTATION);
            if let Some(h) = history.as_mut() {
                h.events.push(EventRecord { t, kind: EventKind::Overturned, angular_velocity_before: y[1], angular_velocity_after: y[1] });
            }
            status = SolveStatus::Overturned { t };
            break;
        }
        // Clutch switches (θ̇ or Q changed sign): each sign change flips the sign of θ̇·Q, so the
        // clutch toggles once per fired switch event (θ̇ and Q together leave it unchanged).
        for index in 2..4 {
            if fired.contains(index) {
                stats.events += 1;
                engaged = !engaged;
                if let Some(h) = history.as_mut() {
                    let kind = if engaged { EventKind::ClutchEngaged } else { EventKind::ClutchReleased };
                    h.events.push(EventRecord { t, kind, angular_velocity_before: y[1], angular_velocity_after: y[1] });
                }
            }
        }
        if fired.contains(0) {
            stats.events += 1;
            stats.impacts += 1;
            let v1 = y[1];
            let v2 = model.impact_velocity_factor(engaged) * v1;
            let accumulating = t - last_impact < rest_interval;
            last_impact = t;
            y = [0.0, v2];
            if v2.abs() < rest_velocity || accumulating {
                rocking = false;
                if let Some(h) = history.as_mut() {
                    h.events.push(EventRecord { t, kind: EventKind::Impact, angular_velocity_before: v1, angular_velocity_after: v2 });
                    h.events.push(EventRecord { t, kind: EventKind::SetToRest, angular_velocity_before: v2, angular_velocity_after: 0.0 });
                }
                stats.events += 1;
                continue;
            }
            side = if v2 != 0.0 { sign(v2) } else { -side };
            engaged = engaged_for(model, clutched, t, 0.0, v2, side, excitation);
            if let Some(h) = history.as_mut() {
                h.events.push(EventRecord { t, kind: EventKind::Impact, angular_velocity_before: v1, angular_velocity_after: v2 });
            }
        }
    }

    let overturned = matches!(status, SolveStatus::Overturned { .. });
    let response = Response {
        status,
        stats,
        uplifted,
        overturned,
        peak_rotation_rad: peaks.rotation,
        peak_angular_velocity_rad_s: peaks.velocity,
        peak_angular_acceleration_rad_s2: peaks.acceleration,
        impacts: stats.impacts,
        peak_inerter_force: peaks.inerter,
        peak_base_shear: peaks.shear,
        peak_deformation_m: None,
        peak_drift: None,
        peak_abs_acceleration_g: None,
        end_time_s: t,
    };
    Simulation { response, history }
}

/// Peak tracking and history recording on one accepted (possibly event-cut) step.
fn observe(model: &dyn SdofRocking, excitation: &dyn Excitation, side: f64, engaged: bool, step: &DenseStep<2>, peaks: &mut Peaks, history: Option<&mut History>) {
    let t0 = step.t_start();
    let t1 = step.t_end();
    let nominal_end = t0 + step.step_size();
    let acc_at = |tt: f64, yy: &[f64; 2]| model.angular_acceleration(yy[0], excitation.acceleration(tt), side, engaged);
    let y0 = step.state_at(t0);
    let y1 = step.state_at(t1);
    let a0 = step.derivative_at_start()[1];
    let a1 = if t1 == nominal_end { step.derivative_at_end()[1] } else { acc_at(t1, &y1) };

    // Rotation and velocity.
    peaks.rotation = peaks.rotation.max(y1[0].abs());
    peaks.velocity = peaks.velocity.max(y1[1].abs()).max(y0[1].abs());
    if y0[1] != 0.0 && y0[1] * y1[1] < 0.0 {
        let tz = locate_crossing(|tt| step.state_at(tt)[1], t0, t1, sign(y0[1]), 1e-14 * t1.abs().max(1.0));
        let yz = step.state_at(tz);
        peaks.rotation = peaks.rotation.max(yz[0].abs());
        if let Some(v) = model.base_shear_rocking(yz[0]) {
            peaks.shear = max_opt(peaks.shear, Some(v));
        }
    }

    // Angular acceleration, inerter force, base shear at ends and interior samples.
    let mut samples = [(t0, a0, y0), (0.0, 0.0, y0), (0.0, 0.0, y0), (0.0, 0.0, y0), (t1, a1, y1)];
    for (j, s) in samples.iter_mut().enumerate().skip(1).take(3) {
        let tt = t0 + (t1 - t0) * j as f64 / 4.0;
        let yy = step.state_at(tt);
        *s = (tt, acc_at(tt, &yy), yy);
    }
    let mut best_j = 0;
    for (j, &(tt, a, yy)) in samples.iter().enumerate() {
        if a.abs() > samples[best_j].1.abs() {
            best_j = j;
        }
        peaks.inerter = peaks.inerter.max(model.inerter_force_per_mass(yy[0], a, side, engaged).abs());
        if let Some(v) = model.base_shear_rocking(yy[0]) {
            peaks.shear = max_opt(peaks.shear, Some(v));
        }
        let _ = tt;
    }
    let mut peak_acc = samples[best_j].1.abs();
    if (1..=3).contains(&best_j) && peak_acc > peaks.acceleration && t1 > t0 {
        let (lo, hi) = (samples[best_j - 1].0, samples[best_j + 1].0);
        let (tm, am) = golden_max(
            |tt| {
                let yy = step.state_at(tt);
                acc_at(tt, &yy).abs()
            },
            lo,
            hi,
            1e-10 * (hi - lo),
        );
        if am > peak_acc {
            peak_acc = am;
            let yy = step.state_at(tm);
            let a = acc_at(tm, &yy);
            peaks.inerter = peaks.inerter.max(model.inerter_force_per_mass(yy[0], a, side, engaged).abs());
        }
    }
    peaks.acceleration = peaks.acceleration.max(peak_acc);

    if let Some(h) = history {
        h.push(t1, y1[0], y1[1], a1, model.inerter_force_per_mass(y1[0], a1, side, engaged));
    }
}
