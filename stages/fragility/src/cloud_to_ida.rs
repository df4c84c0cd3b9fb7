//! The Cloud-to-IDA procedure (Miano et al. 2018; thesis §7.9.3): rerun the
//! selected records at `1/DCR_i`, interpolate the IDA segments in log-log to
//! `DCR = 1`, refine by secant reruns, fit a lognormal to `IM(DCR=1)`.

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
    /// Outcome.
    pub status: CloudToIdaStatus,
}

/// Runs Cloud-to-IDA on validated cloud points with a given cloud fit.
///
/// See the crate documentation for the procedure. Only selected records are
/// passed to `rerun`, each at most `1 + max_refinements` times.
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
        status: CloudToIdaStatus::Complete,
    };
    for &i in &selection.indices {
        let p = points[i];
        match trace_record(p, settings, rerun, &mut result.points) {
            Trace::Estimate { im, residual } => {
                result.im_at_dcr1.push((p.record, im));
                if let Some(r) = residual {
                    result.not_within_tolerance.push((p.record, r));
                }
            }
            Trace::Excluded { scale, reason } => result.excluded.push(Exclusion {
                record: p.record,
                scale,
                reason,
            }),
        }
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

enum Trace {
    /// `residual` is `Some(min |ln DCR|)` when the tolerance was not met.
    Estimate {
        im: f64,
        residual: Option<f64>,
    },
    Excluded {
        scale: f64,
        reason: ExclusionReason,
    },
}

/// A point of one record's IDA curve in `(ln scale, ln DCR)`.
#[derive(Clone, Copy)]
struct Node {
    ln_s: f64,
    ln_d: f64,
}

fn trace_record<R: Rerun + ?Sized>(
    p: CloudPoint,
    s: &CloudToIdaSettings,
    rerun: &mut R,
    log: &mut Vec<IdaPoint>,
) -> Trace {
    let mut nodes = vec![Node {
        ln_s: 0.0,
        ln_d: p.dcr.ln(),
    }];
    let mut scale = 1.0 / p.dcr;
    let mut reruns: u32 = 0;
    loop {
        let outcome = rerun.dcr(p.record, scale);
        reruns += 1;
        let dcr = match outcome {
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
        nodes.push(Node {
            ln_s: scale.ln(),
            ln_d,
        });
        if ln_d.abs() < s.tolerance() {
            return estimate(im_at(p, rerun, scale), scale, None);
        }
        let Some(ln_next) = secant(&nodes) else {
            return Trace::Excluded {
                scale,
                reason: ExclusionReason::DegenerateSegment,
            };
        };
        if reruns > s.max_refinements() {
            let residual = nodes[1..]
                .iter()
                .map(|n| n.ln_d.abs())
                .fold(f64::INFINITY, f64::min);
            let s_final = ln_next.exp();
            return estimate(im_at(p, rerun, s_final), s_final, Some(residual));
        }
        scale = ln_next.exp();
    }
}

/// The IM of record `p` scaled by `scale`: [`Rerun::im`] when the rerun
/// provides it, else `scale × IM(1)`.
fn im_at<R: Rerun + ?Sized>(p: CloudPoint, rerun: &mut R, scale: f64) -> f64 {
    rerun.im(p.record, scale).unwrap_or(p.im * scale)
}

/// An estimate `IM(DCR=1) = im`, or an exclusion when `im` is not usable.
fn estimate(im: f64, scale: f64, residual: Option<f64>) -> Trace {
    if im.is_finite() && im > 0.0 {
        Trace::Estimate { im, residual }
    } else {
        Trace::Excluded {
            scale,
            reason: ExclusionReason::NonPositiveIm { value: im },
        }
    }
}

/// `ln s` at which the log-log line through two IDA nodes reaches
/// `ln DCR = 0`. The nodes are the nearest bracketing pair (largest
/// `ln DCR < 0` and smallest `ln DCR > 0`) when one exists — interpolation —
/// otherwise the two nodes closest to `ln DCR = 0` with distinct scales —
/// extrapolation. `None` when the line is flat or vertical or the result is
/// not finite.
fn secant(nodes: &[Node]) -> Option<f64> {
    let below = nodes
        .iter()
        .filter(|n| n.ln_d < 0.0)
        .max_by(|a, b| a.ln_d.total_cmp(&b.ln_d));
    let above = nodes
        .iter()
        .filter(|n| n.ln_d > 0.0)
        .min_by(|a, b| a.ln_d.total_cmp(&b.ln_d));
    let (a, b) = match (below, above) {
        (Some(a), Some(b)) => (*a, *b),
        _ => {
            let mut sorted = nodes.to_vec();
            sorted.sort_by(|x, y| x.ln_d.abs().total_cmp(&y.ln_d.abs()));
            let a = *sorted.first()?;
            let b = *sorted.iter().skip(1).find(|n| n.ln_s != a.ln_s)?;
            (a, b)
        }
    };
    let dd = b.ln_d - a.ln_d;
    let ds = b.ln_s - a.ln_s;
    if dd == 0.0 || ds == 0.0 {
        return None;
    }
    let ln_s = a.ln_s - a.ln_d * ds / dd;
    ln_s.is_finite().then_some(ln_s)
}
