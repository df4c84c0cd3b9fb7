//! The Cloud-to-IDA procedure (Miano et al. 2018; thesis §7.9.3): rerun the
//! selected records at `1/DCR_i`, interpolate the IDA curve in log-log to
//! its first crossing of `DCR = 1`, refine by secant (or bisection) reruns
//! that never repeat a scale, fit a lognormal to `IM(DCR=1)`, and record a
//! [`RecordTrace`] per selected record.

use serde::{Deserialize, Serialize};

use crate::cloud_fit::{validate_points, CloudFit, CloudPoint};
use crate::error::FragilityError;
use crate::lognormal::fit_sample;
use crate::selection::{select, BoxHalfWidths};
use crate::settings::CloudToIdaSettings;

/// What a rerun of a record at a scale factor produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RerunOutcome {
    /// The analysis completed with this critical DCR (must be finite, `> 0`).
    Dcr(f64),
    /// The structure collapsed / overturned (DCR unbounded).
    Collapse,
    /// The analysis did not converge; the message says why.
    NotConverged(String),
}

/// The structural analysis that Cloud-to-IDA drives: run record `record`
/// (a [`CloudPoint::record`]) scaled by `scale` and return its critical DCR.
///
/// Implemented for every `FnMut(usize, f64) -> RerunOutcome` (an
/// amplitude-proportional IM); [`RerunWithIm`] adds the IM of a scaled record
/// for IMs that are not proportional to the scale (t_uni).
pub trait Rerun {
    /// Runs `record` scaled by `scale` (> 0).
    fn dcr(&mut self, record: usize, scale: f64) -> RerunOutcome;

    /// The IM of `record` scaled by `scale`. `None` (the default) means the
    /// IM is amplitude-proportional: `IM(s) = s·IM(1)` (PGA, PGV, Sa).
    /// Return `Some` for an IM that is not, such as the uniform duration
    /// t_uni (the time `|s·a_g| > a_up`, which grows with `s` but not in
    /// proportion); the procedure then uses these values for every rerun and
    /// for `IM(DCR=1)`.
    fn im(&mut self, record: usize, scale: f64) -> Option<f64> {
        let _ = (record, scale);
        None
    }
}

impl<F: FnMut(usize, f64) -> RerunOutcome> Rerun for F {
    fn dcr(&mut self, record: usize, scale: f64) -> RerunOutcome {
        self(record, scale)
    }
}

/// A [`Rerun`] for an IM that is not proportional to the scale factor:
/// `dcr(record, scale)` runs the model, `im(record, scale)` returns the IM of
/// the scaled record (computed exactly as for the cloud, e.g. t_uni above the
/// structure's uplift acceleration).
pub struct RerunWithIm<D, I> {
    /// The structural analysis.
    pub dcr: D,
    /// The IM of a scaled record.
    pub im: I,
}

impl<D, I> Rerun for RerunWithIm<D, I>
where
    D: FnMut(usize, f64) -> RerunOutcome,
    I: FnMut(usize, f64) -> f64,
{
    fn dcr(&mut self, record: usize, scale: f64) -> RerunOutcome {
        (self.dcr)(record, scale)
    }
    fn im(&mut self, record: usize, scale: f64) -> Option<f64> {
        Some((self.im)(record, scale))
    }
}

/// One rerun: record `record` at `scale` had intensity `im` (= scale × cloud
/// IM for a proportional IM, else [`Rerun::im`]) and DCR `dcr`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IdaPoint {
    /// Record index.
    pub record: usize,
    /// Scale factor applied to the record.
    pub scale: f64,
    /// Intensity measure of the scaled record.
    pub im: f64,
    /// Critical DCR of the rerun.
    pub dcr: f64,
}

/// Why a selected record contributes no `IM(DCR=1)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum ExclusionReason {
    /// The rerun collapsed.
    Collapse,
    /// The rerun did not converge.
    NotConverged {
        /// The analysis' message.
        message: String,
    },
    /// The rerun returned a DCR that is not finite and `> 0`.
    InvalidDcr {
        /// The returned value.
        value: f64,
    },
    /// The IDA points cannot be interpolated (equal DCRs or equal scales).
    DegenerateSegment,
    /// The IM of the record scaled to `DCR = 1` is not finite and `> 0`
    /// (a non-proportional IM such as t_uni can be 0 at a small scale).
    NonPositiveIm {
        /// The IM value.
        value: f64,
    },
}

/// A selected record excluded from the lognormal fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Exclusion {
    /// Record index.
    pub record: usize,
    /// Scale of the rerun that failed (or of the last rerun for
    /// [`ExclusionReason::DegenerateSegment`]).
    pub scale: f64,
    /// Why.
    pub reason: ExclusionReason,
}

/// Overall outcome of the procedure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum CloudToIdaStatus {
    /// At least `min_records` selected and at least 2 estimates fitted.
    Complete,
    /// The widest box held fewer than `min_records` eligible records; the
    /// fit uses those it held.
    TooFewSelected {
        /// Records selected.
        selected: usize,
        /// `min_records`.
        required: usize,
    },
    /// Fewer than 2 usable `IM(DCR=1)` values: no `β` (and no median if 0).
    TooFewEstimates {
        /// Usable estimates.
        usable: usize,
    },
}

impl CloudToIdaStatus {
    /// What the analyst can do about a status other than
    /// [`CloudToIdaStatus::Complete`] (`None` for it).
    ///
    /// `TooFewSelected` is a documented fallback (the widest box is used),
    /// not a failure; the advice names the settings that admit more records.
    /// [`eligible_with_max_scale`](crate::eligible_with_max_scale) counts the
    /// records a larger `max_scale` would admit.
    #[must_use]
    pub fn advice(&self) -> Option<String> {
        match *self {
            Self::Complete => None,
            Self::TooFewSelected { selected, required } => Some(format!(
                "the widest selection box held {selected} of the {required} records \
                 required (the fit uses those {selected}); to admit more, raise \
                 `max_widenings` or `widening_factor` (a wider box around IM(DCR=1)), \
                 raise `max_scale` (records need 1/max_scale < 1/DCR_i < max_scale; \
                 `eligible_with_max_scale` counts what a given value admits), add \
                 records to the cloud, or lower `min_records`"
            )),
            Self::TooFewEstimates { usable } => Some(format!(
                "only {usable} usable IM(DCR=1) estimate(s) (at least 2 are needed for \
                 beta): see `excluded` for the reruns that collapsed, did not converge \
                 or were degenerate; widen the selection (`max_widenings`, \
                 `widening_factor`, `max_scale`) to rerun more records"
            )),
        }
    }
}

/// How the reruns of one selected record went.
///
/// `converged` is true iff a rerun reached `|ln DCR| < tolerance`; the
/// record's estimate is then the IM at that rerun's scale. (One edge case:
/// a cloud point with `DCR_i = 1` to 1e-12 relative is its own first rerun
/// — `reruns = 0`, `converged = true`, estimate at scale 1.) An unconverged
/// record with an estimate took it from the final interpolation (or
/// extrapolation) of its IDA nodes, and is also listed in
/// [`CloudToIdaResult::not_within_tolerance`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RecordTrace {
    /// Record index.
    pub record: usize,
    /// Calls to [`Rerun::dcr`] for this record (including a failed last one).
    pub reruns: u32,
    /// `|ln DCR|` of the last completed run of the record (the scale-1 cloud
    /// run if no rerun completed).
    pub final_abs_ln_dcr: f64,
    /// A rerun reached `|ln DCR| < tolerance`.
    pub converged: bool,
    /// Scale factor of the record's `IM(DCR=1)` estimate; `None` when the
    /// record is excluded.
    pub estimate_scale: Option<f64>,
}

/// Everything Cloud-to-IDA produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CloudToIdaResult {
    /// Median of `IM(DCR=1)`, `exp(mean ln)`; `None` with no estimate.
    pub median: Option<f64>,
    /// Sample standard deviation of `ln IM(DCR=1)` (`N − 1`); `None` with
    /// fewer than 2 estimates.
    pub beta: Option<f64>,
    /// `(record, IM(DCR=1))` of every usable selected record, selection order.
    pub im_at_dcr1: Vec<(usize, f64)>,
    /// Every rerun, in call order.
    pub points: Vec<IdaPoint>,
    /// Selected records (record indices), in cloud-input order.
    pub selected: Vec<usize>,
    /// Half-widths of the final selection box.
    pub box_half_widths: BoxHalfWidths,
    /// Number of widening steps applied (0 = the thesis' box).
    pub widenings: u32,
    /// `IM(DCR=1) = (1/a)^(1/b)` of the cloud fit (the box centre).
    pub cloud_im_at_dcr1: f64,
    /// Selected records excluded from the fit, with reasons.
    pub excluded: Vec<Exclusion>,
    /// `(record, |ln DCR|)` of records whose reruns were exhausted before
    /// `|ln DCR| < tolerance`: their estimate is the final log-log
    /// interpolation (still used in the fit); the value is the smallest
    /// `|ln DCR|` among their reruns.
    pub not_within_tolerance: Vec<(usize, f64)>,
    /// One trace per selected record, selection order.
    pub traces: Vec<RecordTrace>,
    /// Outcome.
    pub status: CloudToIdaStatus,
}

impl CloudToIdaResult {
    /// Records whose estimate is used in the fit although no rerun reached
    /// `|ln DCR| < tolerance` (= `not_within_tolerance.len()`). Excluded
    /// records are counted in [`CloudToIdaResult::excluded`] instead.
    #[must_use]
    pub fn unconverged(&self) -> usize {
        self.traces
            .iter()
            .filter(|t| t.estimate_scale.is_some() && !t.converged)
            .count()
    }

    /// [`CloudToIdaStatus::advice`], followed by a note on unconverged
    /// estimates when there are any (`None` when there is nothing to say).
    #[must_use]
    pub fn advice(&self) -> Option<String> {
        let unconverged = self.unconverged();
        let note = (unconverged > 0).then(|| {
            format!(
                "{unconverged} of {} estimates did not reach the tolerance (see \
                 `traces`/`not_within_tolerance`); raise `max_refinements` for more \
                 reruns per record",
                self.im_at_dcr1.len()
            )
        });
        match (self.status.advice(), note) {
            (Some(a), Some(n)) => Some(format!("{a}; {n}")),
            (a, n) => a.or(n),
        }
    }
}

/// Runs Cloud-to-IDA on validated cloud points with a given cloud fit.
///
/// See the crate documentation for the procedure. Only selected records are
/// passed to `rerun`, each at most `1 + max_refinements` times and never
/// twice at the same scale (nor at the cloud's scale 1).
///
/// # Errors
/// [`FragilityError::EmptyData`], [`FragilityError::NonPositiveIm`],
/// [`FragilityError::NonPositiveDcr`] or [`FragilityError::DuplicateRecord`]
/// for invalid cloud points. Failures of reruns are never errors.
pub fn cloud_to_ida<R: Rerun + ?Sized>(
    points: &[CloudPoint],
    fit: &CloudFit,
    settings: &CloudToIdaSettings,
    rerun: &mut R,
) -> Result<CloudToIdaResult, FragilityError> {
    cloud_to_ida_with(points, fit, settings, |selected| {
        selected
            .iter()
            .map(|p| trace_record(*p, settings, rerun))
            .collect()
    })
}

/// One selected record's rerun trace, as [`trace_record`] returns it for
/// [`cloud_to_ida_with`] (opaque).
#[derive(Debug)]
pub struct TracedRecord {
    trace: RecordTrace,
    points: Vec<IdaPoint>,
    outcome: Trace,
    /// Smallest `|ln DCR|` among its reruns (reported when it did not converge).
    min_abs_ln_dcr: f64,
}

/// Traces one selected record (its cloud point `point`) by reruns, as
/// [`cloud_to_ida`] does for each selected record in turn. A record's trace
/// depends on its own reruns only, so the selected records may be traced in
/// any order or at the same time (each with its own `rerun`).
pub fn trace_record<R: Rerun + ?Sized>(point: CloudPoint, settings: &CloudToIdaSettings, rerun: &mut R) -> TracedRecord {
    let mut record = RecordRun::new(point);
    let mut points = Vec::new();
    let outcome = record.trace(settings, rerun, &mut points);
    let trace = RecordTrace {
        record: point.record,
        reruns: record.reruns,
        final_abs_ln_dcr: record.last_abs_ln_dcr(),
        converged: record.converged,
        estimate_scale: None,
    };
    TracedRecord { trace, points, outcome, min_abs_ln_dcr: record.min_abs_ln_dcr() }
}

/// [`cloud_to_ida`] with the selected records traced by `trace_all`: it gets
/// the selected cloud points (selection order) and returns
/// [`trace_record`]'s result for each, in that order — sequentially, as
/// [`cloud_to_ida`] does, or in parallel; the result is the same.
///
/// # Errors
/// Those of [`cloud_to_ida`]; a `trace_all` that returns another number of
/// traces than it was given points is [`FragilityError::TraceCountMismatch`].
pub fn cloud_to_ida_with<F>(
    points: &[CloudPoint],
    fit: &CloudFit,
    settings: &CloudToIdaSettings,
    trace_all: F,
) -> Result<CloudToIdaResult, FragilityError>
where
    F: FnOnce(&[CloudPoint]) -> Vec<TracedRecord>,
{
    validate_points(points)?;
    let selection = select(points, fit, settings);
    let mut result = CloudToIdaResult {
        median: None,
        beta: None,
        im_at_dcr1: Vec::new(),
        points: Vec::new(),
        selected: selection
            .indices
            .iter()
            .map(|&i| points[i].record)
            .collect(),
        box_half_widths: selection.half_widths,
        widenings: selection.widenings,
        cloud_im_at_dcr1: fit.im_at_dcr1(),
        excluded: Vec::new(),
        not_within_tolerance: Vec::new(),
        traces: Vec::with_capacity(selection.indices.len()),
        status: CloudToIdaStatus::Complete,
    };
    let selected: Vec<CloudPoint> = selection.indices.iter().map(|&i| points[i]).collect();
    let traced = trace_all(&selected);
    if traced.len() != selected.len() {
        return Err(FragilityError::TraceCountMismatch { selected: selected.len(), traced: traced.len() });
    }
    for (p, t) in selected.iter().zip(traced) {
        let TracedRecord { mut trace, points: record_points, outcome, min_abs_ln_dcr } = t;
        result.points.extend(record_points);
        match outcome {
            Trace::Estimate { im, scale } => {
                result.im_at_dcr1.push((p.record, im));
                trace.estimate_scale = Some(scale);
                if !trace.converged {
                    result.not_within_tolerance.push((p.record, min_abs_ln_dcr));
                }
            }
            Trace::Excluded { scale, reason } => result.excluded.push(Exclusion {
                record: p.record,
                scale,
                reason,
            }),
        }
        result.traces.push(trace);
    }
    let values: Vec<f64> = result.im_at_dcr1.iter().map(|&(_, v)| v).collect();
    let (median, beta) = fit_sample(&values);
    result.median = median;
    result.beta = beta;
    result.status = if values.len() < 2 {
        CloudToIdaStatus::TooFewEstimates {
            usable: values.len(),
        }
    } else if result.selected.len() < settings.min_records() {
        CloudToIdaStatus::TooFewSelected {
            selected: result.selected.len(),
            required: settings.min_records(),
        }
    } else {
        CloudToIdaStatus::Complete
    };
    Ok(result)
}

/// Fits the cloud ([`CloudFit::from_points`]) and runs [`cloud_to_ida`].
///
/// # Errors
/// Those of [`CloudFit::from_points`].
pub fn cloud_to_ida_from_cloud<R: Rerun + ?Sized>(
    points: &[CloudPoint],
    settings: &CloudToIdaSettings,
    rerun: &mut R,
) -> Result<CloudToIdaResult, FragilityError> {
    let fit = CloudFit::from_points(points)?;
    cloud_to_ida(points, &fit, settings, rerun)
}

#[derive(Debug)]
enum Trace {
    Estimate { im: f64, scale: f64 },
    Excluded { scale: f64, reason: ExclusionReason },
}

/// Two scales closer than this in `ln s` (relative 1e-12 in `s`) are the
/// same scale: it is never rerun.
const SAME_LN_SCALE: f64 = 1e-12;

/// A point of one record's IDA curve in `(ln scale, ln DCR)`.
#[derive(Clone, Copy)]
struct Node {
    ln_s: f64,
    ln_d: f64,
}

/// The next step of a record's trace, from its nodes.
struct Proposal {
    /// `ln s` of the interpolated (or extrapolated) crossing of `ln DCR = 0`:
    /// the estimate if the reruns stop here.
    crossing: f64,
    /// `ln s` of the next rerun; `None` when every candidate was already run.
    next: Option<f64>,
}

/// The IDA nodes of one record: the cloud point at scale 1 first, then each
/// completed rerun.
struct RecordRun {
    point: CloudPoint,
    nodes: Vec<Node>,
    reruns: u32,
    /// A rerun (or, for `DCR_i = 1`, the cloud run) reached the tolerance.
    converged: bool,
}

impl RecordRun {
    fn new(point: CloudPoint) -> Self {
        Self {
            point,
            nodes: vec![Node {
                ln_s: 0.0,
                ln_d: point.dcr.ln(),
            }],
            reruns: 0,
            converged: false,
        }
    }

    fn last_abs_ln_dcr(&self) -> f64 {
        self.nodes.last().map_or(f64::NAN, |n| n.ln_d.abs())
    }

    /// Smallest `|ln DCR|` among the completed reruns (the cloud point if none).
    fn min_abs_ln_dcr(&self) -> f64 {
        let reruns = if self.nodes.len() > 1 {
            &self.nodes[1..]
        } else {
            &self.nodes[..]
        };
        reruns
            .iter()
            .map(|n| n.ln_d.abs())
            .fold(f64::INFINITY, f64::min)
    }

    fn was_run(&self, ln_s: f64) -> bool {
        self.nodes
            .iter()
            .any(|n| (n.ln_s - ln_s).abs() <= SAME_LN_SCALE)
    }

    fn trace<R: Rerun + ?Sized>(
        &mut self,
        s: &CloudToIdaSettings,
        rerun: &mut R,
        log: &mut Vec<IdaPoint>,
    ) -> Trace {
        let p = self.point;
        let mut ln_scale = -p.dcr.ln();
        if self.was_run(ln_scale) {
            // DCR_i = 1: the cloud run is the rerun at s₁ = 1/DCR_i.
            self.converged = true;
            return estimate(p.im, 1.0);
        }
        loop {
            let scale = ln_scale.exp();
            self.reruns += 1;
            let dcr = match rerun.dcr(p.record, scale) {
                RerunOutcome::Dcr(d) if d.is_finite() && d > 0.0 => d,
                RerunOutcome::Dcr(value) => {
                    return Trace::Excluded {
                        scale,
                        reason: ExclusionReason::InvalidDcr { value },
                    }
                }
                RerunOutcome::Collapse => {
                    return Trace::Excluded {
                        scale,
                        reason: ExclusionReason::Collapse,
                    }
                }
                RerunOutcome::NotConverged(message) => {
                    return Trace::Excluded {
                        scale,
                        reason: ExclusionReason::NotConverged { message },
                    }
                }
            };
            log.push(IdaPoint {
                record: p.record,
                scale,
                im: im_at(p, rerun, scale),
                dcr,
            });
            let ln_d = dcr.ln();
            self.nodes.push(Node {
                ln_s: scale.ln(),
                ln_d,
            });
            if ln_d.abs() < s.tolerance() {
                self.converged = true;
                return estimate(im_at(p, rerun, scale), scale);
            }
            let Some(proposal) = self.propose() else {
                return Trace::Excluded {
                    scale,
                    reason: ExclusionReason::DegenerateSegment,
                };
            };
            match proposal.next {
                Some(next) if self.reruns <= s.max_refinements() => ln_scale = next,
                _ => {
                    let s_final = proposal.crossing.exp();
                    return estimate(im_at(p, rerun, s_final), s_final);
                }
            }
        }
    }

    /// The crossing of `ln DCR = 0` and the next scale to run.
    ///
    /// With the nodes sorted by scale, the bracket is the *first* consecutive
    /// pair with `ln DCR < 0` then `>= 0` (the first crossing of the IDA
    /// curve); the crossing is the log-log secant within it, and the next
    /// rerun is there unless that scale was already run, in which case it is
    /// the bracket's midpoint in `ln s` (bisection). Without a bracket the
    /// crossing is extrapolated through the two nodes closest to
    /// `ln DCR = 0` with distinct scales, and there is no next rerun if it
    /// falls on a scale already run. `None` when the line is flat or the
    /// crossing is not finite.
    fn propose(&self) -> Option<Proposal> {
        let mut sorted = self.nodes.clone();
        sorted.sort_by(|x, y| x.ln_s.total_cmp(&y.ln_s));
        let bracket = sorted
            .windows(2)
            .find(|w| w[0].ln_d < 0.0 && w[1].ln_d >= 0.0)
            .map(|w| (w[0], w[1]));
        if let Some((a, b)) = bracket {
            let crossing = secant(a, b)?;
            let next = if !self.was_run(crossing) {
                Some(crossing)
            } else {
                let mid = 0.5 * (a.ln_s + b.ln_s);
                (!self.was_run(mid)).then_some(mid)
            };
            return Some(Proposal { crossing, next });
        }
        let mut by_residual = self.nodes.clone();
        by_residual.sort_by(|x, y| x.ln_d.abs().total_cmp(&y.ln_d.abs()));
        let a = *by_residual.first()?;
        let b = *by_residual
            .iter()
            .skip(1)
            .find(|n| (n.ln_s - a.ln_s).abs() > SAME_LN_SCALE)?;
        let crossing = secant(a, b)?;
        Some(Proposal {
            crossing,
            next: (!self.was_run(crossing)).then_some(crossing),
        })
    }
}

/// The IM of record `p` scaled by `scale`: [`Rerun::im`] when the rerun
/// provides it, else `scale × IM(1)`.
fn im_at<R: Rerun + ?Sized>(p: CloudPoint, rerun: &mut R, scale: f64) -> f64 {
    rerun.im(p.record, scale).unwrap_or(p.im * scale)
}

/// An estimate `IM(DCR=1) = im` at `scale`, or an exclusion when `im` is not
/// usable.
fn estimate(im: f64, scale: f64) -> Trace {
    if im.is_finite() && im > 0.0 {
        Trace::Estimate { im, scale }
    } else {
        Trace::Excluded {
            scale,
            reason: ExclusionReason::NonPositiveIm { value: im },
        }
    }
}

/// `ln s` at which the log-log line through two IDA nodes reaches
/// `ln DCR = 0`; `None` when the line is flat or vertical or the result is
/// not finite.
fn secant(a: Node, b: Node) -> Option<f64> {
    let dd = b.ln_d - a.ln_d;
    let ds = b.ln_s - a.ln_s;
    if dd == 0.0 || ds == 0.0 {
        return None;
    }
    let ln_s = a.ln_s - a.ln_d * ds / dd;
    ln_s.is_finite().then_some(ln_s)
}
