//! Dormand–Prince 5(4) explicit Runge–Kutta integrator with embedded error estimate, Hairer's
//! 4th-order dense output, breakpoint-aware stepping and event location on the dense output.
//!
//! References: J. R. Dormand & P. J. Prince (1980), "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6; E. Hairer, S. P. Nørsett & G. Wanner, *Solving Ordinary Differential
//! Equations I*, 2nd ed., §II.4–II.6 (code DOPRI5, dense output `CONTD5`).
//!
//! Breakpoints: the caller supplies `next_breakpoint(t)`. A step is clamped to end exactly on the
//! next breakpoint `t_b`; in that step the stages at `c = 1` are evaluated at the largest float
//! below `t_b` (the left limit of a right-continuous forcing), and the first stage of the next step
//! is re-evaluated at `t_b` instead of reusing the FSAL stage. A jump of the forcing therefore never
//! contaminates an error estimate.
//!
//! Events: after every accepted step each event function is sampled at 5 interior points of the
//! dense output and at the step end; the earliest sign change in the prescribed direction is
//! bracketed and located with Illinois regula falsi to `event_tol` relative precision in time.
//! Every other event whose crossing lies within that tolerance of the earliest one is reported
//! with it ([`SegmentEnd::Event`]'s `fired` set): e.g. with ξ_up = 0 the flexible oscillator's
//! uplift-rate event is proportional to `u̇` and crosses at the very instant of the clutch switch
//! on `Ẋ = u̇`; handling only the first one silently lost the switch.

use crate::roots::{before, locate_crossing};
use crate::solver::{sign, EventDirection, HybridSystem, SolveStats, SolverSettings, MAX_EVENTS};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

const EVENT_SAMPLES: usize = 5;

/// The dense-output interpolant of one accepted step on `[t_start, t_end]`.
#[derive(Debug, Clone, Copy)]
pub struct DenseStep<const N: usize> {
    t0: f64,
    h: f64,
    /// Last time at which the step is valid (an event may cut it short).
    t_stop: f64,
    rcont: [[f64; N]; 5],
    /// Derivative at the step start (right limit) and at the step end (left limit).
    f0: [f64; N],
    f1: [f64; N],
}

impl<const N: usize> DenseStep<N> {
    /// Step start (s).
    pub fn t_start(&self) -> f64 {
        self.t0
    }
    /// End of the valid part of the step (s): the step end, or the event time if an event cut it.
    pub fn t_end(&self) -> f64 {
        self.t_stop
    }
    /// Nominal step size (s).
    pub fn step_size(&self) -> f64 {
        self.h
    }
    /// Interpolated state at `t` (4th-order accurate, continuous across steps).
    pub fn state_at(&self, t: f64) -> [f64; N] {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let mut y = [0.0; N];
        for (i, yi) in y.iter_mut().enumerate() {
            let r = &self.rcont;
            *yi = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * r[4][i])));
        }
        y
    }
    /// Derivative `f(t, y)` at the step start (right limit).
    pub fn derivative_at_start(&self) -> &[f64; N] {
        &self.f0
    }
    /// Derivative at the nominal step end (left limit); not meaningful if an event cut the step.
    pub fn derivative_at_end(&self) -> &[f64; N] {
        &self.f1
    }
}

/// How a segment ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SegmentEnd {
    /// The end time was reached.
    Reached,
    /// Event `index` was located; the returned state is on the post-crossing side of every
    /// event in `fired`.
    Event {
        /// Index of the earliest located event function (the lowest index among equals).
        index: usize,
        /// Every event function that crossed at this instant, `index` included: those whose
        /// located crossing lies within the location tolerance (`event_tol·max(|t|, 1 s)`) of the
        /// earliest one. The segment ends at the latest of these crossings, so that none of them
        /// fires again on restart. Drivers must apply all of them (in the model's documented
        /// order) before integrating on.
        fired: EventSet,
    },
    /// The step budget is exhausted.
    MaxSteps,
    /// The step size underflowed.
    StepSizeUnderflow,
}

impl SegmentEnd {
    /// The final status of a simulation whose segment ended this way at time `t`, or `None` for
    /// an event (the driver handles it and continues).
    pub fn terminal_status(self, t: f64, stats: &crate::solver::SolveStats) -> Option<crate::solver::SolveStatus> {
        use crate::solver::SolveStatus;
        match self {
            SegmentEnd::Reached => Some(SolveStatus::Completed),
            SegmentEnd::MaxSteps => Some(SolveStatus::MaxStepsExceeded { t, steps: stats.steps + stats.rejected }),
            SegmentEnd::StepSizeUnderflow => Some(SolveStatus::StepSizeUnderflow { t }),
            SegmentEnd::Event { .. } => None,
        }
    }
}

/// A set of event-function indices (below [`MAX_EVENTS`]): the events that fired at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EventSet(u32);

impl EventSet {
    /// The empty set.
    pub const EMPTY: EventSet = EventSet(0);
    /// The set holding only `index`.
    pub fn only(index: usize) -> EventSet {
        EventSet(1 << index)
    }
    /// Adds `index`.
    pub fn insert(&mut self, index: usize) {
        self.0 |= 1 << index;
    }
    /// Whether `index` is in the set.
    pub fn contains(&self, index: usize) -> bool {
        index < 32 && self.0 & (1 << index) != 0
    }
    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.0 == 0
    }
    /// Number of events in the set.
    pub fn len(&self) -> usize {
        self.0.count_ones() as usize
    }
    /// How many of the indices in `range` are in the set.
    pub fn count_in(&self, range: std::ops::Range<usize>) -> usize {
        range.filter(|&i| self.contains(i)).count()
    }
}

/// Result of [`DormandPrince5::integrate`].
#[derive(Debug, Clone, Copy)]
pub struct Segment<const N: usize> {
    /// How the segment ended.
    pub end: SegmentEnd,
    /// Final time (s).
    pub t: f64,
    /// Final state.
    pub y: [f64; N],
    /// Suggested next step size (s).
    pub h_next: f64,
}

/// The Dormand–Prince 5(4) integrator.
#[derive(Debug, Clone, Copy)]
pub struct DormandPrince5 {
    settings: SolverSettings,
}


fn triggered(direction: EventDirection, reference: f64, value: f64) -> bool {
    match direction {
        EventDirection::Falling => reference > 0.0 && value <= 0.0,
        EventDirection::Rising => reference < 0.0 && value >= 0.0,
        EventDirection::Either => reference != 0.0 && value != 0.0 && sign(value) != reference,
    }
}

impl DormandPrince5 {
    /// An integrator with the given settings.
    pub fn new(settings: SolverSettings) -> Self {
        Self { settings }
    }

    /// The settings.
    pub fn settings(&self) -> &SolverSettings {
        &self.settings
    }

    fn error_scale(&self, y0: &[f64], y1: &[f64], i: usize) -> f64 {
        self.settings.atol() + self.settings.rtol() * y0[i].abs().max(y1[i].abs())
    }

    /// Hairer's starting step heuristic (Solving ODEs I, §II.4).
    fn initial_step<S: HybridSystem<N>, const N: usize>(&self, sys: &S, t0: f64, y0: &[f64; N], f0: &[f64; N], stats: &mut SolveStats) -> f64 {
        let mut d0 = 0.0;
        let mut d1 = 0.0;
        for i in 0..N {
            let sc = self.settings.atol() + self.settings.rtol() * y0[i].abs();
            d0 += (y0[i] / sc).powi(2);
            d1 += (f0[i] / sc).powi(2);
        }
        let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
        let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = y0[i] + h0 * f0[i];
        }
        let mut f1 = [0.0; N];
        sys.derivatives(t0 + h0, &y1, &mut f1);
        stats.rhs_evaluations += 1;
        let mut d2 = 0.0;
        for i in 0..N {
            let sc = self.settings.atol() + self.settings.rtol() * y0[i].abs();
            d2 += ((f1[i] - f0[i]) / sc).powi(2);
        }
        let d2 = (d2 / N as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(0.2) };
        (100.0 * h0).min(h1).min(self.settings.max_step())
    }

    /// Integrates `sys` from `(t0, y0)` towards `t_end`, stopping at the first located event.
    ///
    /// * `h_guess`: step size to try first (e.g. the previous segment's `h_next`); `None` uses
    ///   Hairer's heuristic. The guess is capped by the heuristic so that a restart after a jump
    ///   does not begin with an overly long step.
    /// * `next_breakpoint(t)`: first forcing discontinuity strictly after `t`.
    /// * `observer(step)`: called for every accepted step (cut at the event time, if any).
    /// * `stats`: accumulated; `stats.steps + stats.rejected` is checked against `max_steps`.
    #[allow(clippy::too_many_arguments)]
    pub fn integrate<S: HybridSystem<N>, const N: usize>(
        &self,
        sys: &S,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        h_guess: Option<f64>,
        next_breakpoint: &dyn Fn(f64) -> Option<f64>,
        stats: &mut SolveStats,
        observer: &mut dyn FnMut(&DenseStep<N>),
    ) -> Segment<N> {
        let n_events = sys.event_count().min(MAX_EVENTS);
        let mut t = t0;
        let mut y = y0;
        let mut k1 = [0.0; N];
        sys.derivatives(t, &y, &mut k1);
        stats.rhs_evaluations += 1;
        let mut h = {
            let heuristic = self.initial_step(sys, t, &y, &k1, stats);
            match h_guess {
                Some(g) if g.is_finite() && g > 0.0 => g.min(heuristic),
                _ => heuristic,
            }
        };
        let mut reference = [0.0f64; MAX_EVENTS];
        {
            let mut g = [0.0f64; MAX_EVENTS];
            sys.events(t, &y, &mut g[..n_events]);
            for i in 0..n_events {
                reference[i] = sys.initial_event_sign(i, g[i]);
            }
        }
        let mut previous_rejected = false;
        loop {
            let remaining = t_end - t;
            if remaining <= 4.0 * f64::EPSILON * t_end.abs().max(1.0) {
                return Segment { end: SegmentEnd::Reached, t: t_end, y, h_next: h };
            }
            if stats.steps + stats.rejected >= self.settings.max_steps() {
                return Segment { end: SegmentEnd::MaxSteps, t, y, h_next: h };
            }
            h = h.min(self.settings.max_step());
            // Clamp onto the end time or the next breakpoint; stretch by up to 10 % to avoid slivers.
            let mut target = t_end;
            let mut on_breakpoint = false;
            if let Some(b) = next_breakpoint(t) {
                if b < t_end {
                    target = b;
                    on_breakpoint = true;
                }
            }
            let mut t_new = t + h;
            let mut hits_target = false;
            if t_new >= target - 0.1 * h {
                t_new = target;
                hits_target = true;
            }
            let h_step = t_new - t;
            if h_step <= 16.0 * f64::EPSILON * t.abs().max(1e-300) || !h_step.is_finite() {
                return Segment { end: SegmentEnd::StepSizeUnderflow, t, y, h_next: h };
            }
            let t_last = if hits_target && on_breakpoint { before(t_new) } else { t_new };
            let ts = |c: f64| (t + c * h_step).min(t_last);

            let mut yt = [0.0; N];
            let (mut k2, mut k3, mut k4, mut k5, mut k6, mut k7) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
            for i in 0..N {
                yt[i] = y[i] + h_step * A21 * k1[i];
            }
            sys.derivatives(ts(C2), &yt, &mut k2);
            for i in 0..N {
                yt[i] = y[i] + h_step * (A31 * k1[i] + A32 * k2[i]);
            }
            sys.derivatives(ts(C3), &yt, &mut k3);
            for i in 0..N {
                yt[i] = y[i] + h_step * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            sys.derivatives(ts(C4), &yt, &mut k4);
            for i in 0..N {
                yt[i] = y[i] + h_step * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            sys.derivatives(ts(C5), &yt, &mut k5);
            for i in 0..N {
                yt[i] = y[i] + h_step * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            sys.derivatives(t_last, &yt, &mut k6);
            let mut y_new = [0.0; N];
            for i in 0..N {
                y_new[i] = y[i] + h_step * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            sys.derivatives(t_last, &y_new, &mut k7);
            stats.rhs_evaluations += 6;

            let mut err = 0.0;
            for i in 0..N {
                let e = h_step * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                err += (e / self.error_scale(&y, &y_new, i)).powi(2);
            }
            let err = (err / N as f64).sqrt();
            if !err.is_finite() || err > 1.0 {
                stats.rejected += 1;
                let fac = if err.is_finite() { (0.9 * err.powf(-0.2)).clamp(0.1, 0.9) } else { 0.1 };
                h = h_step * fac;
                previous_rejected = true;
                continue;
            }
            stats.steps += 1;
            let mut fac = if err == 0.0 { 5.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 5.0) };
            if previous_rejected {
                fac = fac.min(1.0);
            }
            previous_rejected = false;
            let h_next = if hits_target { h.max(h_step * fac) } else { h_step * fac };

            // Dense output coefficients.
            let mut rcont = [[0.0; N]; 5];
            for i in 0..N {
                let ydiff = y_new[i] - y[i];
                let bspl = h_step * k1[i] - ydiff;
                rcont[0][i] = y[i];
                rcont[1][i] = ydiff;
                rcont[2][i] = bspl;
                rcont[3][i] = ydiff - h_step * k7[i] - bspl;
                rcont[4][i] = h_step * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            }
            let mut dense = DenseStep { t0: t, h: h_step, t_stop: t_new, rcont, f0: k1, f1: k7 };

            // Event detection: sample interior points and the end of the step.
            if n_events > 0 {
                let mut found: Option<(usize, f64)> = None;
                // Located crossing of every event triggered in the current sample interval.
                let mut located = [f64::NAN; MAX_EVENTS];
                let mut g = [0.0f64; MAX_EVENTS];
                let mut refs = reference;
                let mut prev_t = t;
                let mut simultaneous: Option<(usize, f64, EventSet)> = None;
                for j in 1..=EVENT_SAMPLES + 1 {
                    let tj = if j == EVENT_SAMPLES + 1 { t_new } else { t + h_step * j as f64 / (EVENT_SAMPLES + 1) as f64 };
                    let yj = if j == EVENT_SAMPLES + 1 { y_new } else { dense.state_at(tj) };
                    sys.events(tj.min(t_last), &yj, &mut g[..n_events]);
                    for i in 0..n_events {
                        if triggered(sys.event_direction(i), refs[i], g[i]) {
                            let pre = refs[i];
                            let tol = self.settings.event_tol() * tj.abs().max(1.0);
                            let g_i = |tt: f64| {
                                let yy = dense.state_at(tt);
                                let mut gg = [0.0f64; MAX_EVENTS];
                                sys.events(tt.min(t_last), &yy, &mut gg[..n_events]);
                                gg[i]
                            };
                            // The bracket start must lie strictly on the pre-crossing side. At a
                            // segment start the function may be exactly 0 there (e.g. θ = 0 just
                            // after an impact); then look for an early excursion geometrically.
                            let mut lo = prev_t;
                            if (pre * g_i(prev_t)).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                                for k in 1..=60 {
                                    let tk = prev_t + (tj - prev_t) * 0.5f64.powi(k);
                                    if tk <= prev_t {
                                        break;
                                    }
                                    if pre * g_i(tk) > 0.0 {
                                        lo = tk;
                                        break;
                                    }
                                }
                            }
                            let te = locate_crossing(g_i, lo, tj, pre, tol);
                            located[i] = te;
                            if found.is_none() || found.is_some_and(|(_, tf)| te < tf) {
                                found = Some((i, te));
                            }
                        }
                    }
                    if let Some((index, te_first)) = found {
                        // Simultaneous events: every crossing within the location tolerance of
                        // the earliest fires with it; the segment ends at the latest of them, and
                        // any other event already on its post side there (e.g. one that crossed
                        // within the location tolerance of that instant) fires too.
                        let tol = self.settings.event_tol() * tj.abs().max(1.0) + 4.0 * f64::EPSILON * tj.abs();
                        let mut fired = EventSet::EMPTY;
                        let mut te = te_first;
                        for (i, &tl) in located.iter().enumerate().take(n_events) {
                            if tl.is_finite() && tl <= te_first + tol {
                                fired.insert(i);
                                te = te.max(tl);
                            }
                        }
                        let ye = if te >= t_new { y_new } else { dense.state_at(te) };
                        let mut ge = [0.0f64; MAX_EVENTS];
                        sys.events(te.min(t_last), &ye, &mut ge[..n_events]);
                        for i in 0..n_events {
                            if !fired.contains(i) && triggered(sys.event_direction(i), refs[i], ge[i]) {
                                fired.insert(i);
                            }
                        }
                        simultaneous = Some((index, te, fired));
                        break;
                    }
                    for i in 0..n_events {
                        if g[i] != 0.0 {
                            refs[i] = sign(g[i]);
                        }
                    }
                    prev_t = tj;
                }
                if let Some((index, te, fired)) = simultaneous {
                    dense.t_stop = te;
                    observer(&dense);
                    let ye = if te >= t_new { y_new } else { dense.state_at(te) };
                    return Segment { end: SegmentEnd::Event { index, fired }, t: te, y: ye, h_next: h_step };
                }
                reference = refs;
            }
            observer(&dense);
            t = t_new;
            y = y_new;
            if hits_target && on_breakpoint {
                sys.derivatives(t, &y, &mut k1);
                stats.rhs_evaluations += 1;
            } else {
                k1 = k7;
            }
            h = h_next;
        }
    }
}
