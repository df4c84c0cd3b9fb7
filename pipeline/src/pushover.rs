//! `rockfrag pushover`: the capacity curve of a fibre wall (thesis §7.4, Fig 7.8).
//!
//! A monotonic displacement-controlled pushover to a roof drift, or a push-pull through a list of
//! amplitudes `0 → a_1 → −a_1 → a_2 → … → 0` ([`rockfrag_fibre::pushover()`],
//! [`rockfrag_fibre::push_pull`]), from the gravity + prestress state, with the inverted-triangular
//! (`p_i ∝ m_i h_i`) or uniform (`p_i ∝ m_i`) lateral load pattern. The summary gives the
//! first-mode periods (with soil and fixed base) and:
//! * monotonic: the base overturning moment `M = Σ F_i h_i` and shear `V = Σ F_i` at the target;
//! * push-pull, per amplitude `a_k` ([`CycleSummary`]): the moments and shears at the peaks
//!   `±a_k` *of cycle k* (so read after the k − 1 smaller cycles before it, which leave plastic
//!   offsets in the dissipaters), the moment of a separate monotonic pushover to `+a_k` (the
//!   envelope without cycling), and Jacobsen's equivalent damping of cycle k (eq 7.11,
//!   `ξ = A_h/(2π F_max Δ_max)` on the base-shear / roof-drift loop, [`cycle_loop`]).
//!
//! The loop of cycle k runs from the zero-drift crossing on the way up to `+a_k`, through `+a_k`
//! and `−a_k`, to the zero-drift crossing on the way to `+a_(k+1)` (or to the final 0); the
//! crossings are interpolated linearly between steps, and a segment that starts at zero drift
//! (the gravity state, whose roof drift is ±1e-21 rather than 0) starts there. The loop's
//! identification uses the sequence of targets the analysis passes through, never the sign of a
//! round-off drift.
use anyhow::{bail, Context};
use rockfrag_fibre::{jacobsen_damping, push_pull, pushover, FibreWall, LoadPattern, PushoverResult, PushoverStatus, PushoverStep, WallArchetype};
use rockfrag_outputs::{Column, ColumnData, Table};
use std::path::Path;

/// What to push.
#[derive(Debug, Clone)]
pub struct PushoverRequest {
    /// Configuration name of the archetype (`bare`, …); a static analysis: the inerter carries no
    /// force, only the configuration's mass distribution would differ (it does not).
    pub configuration: String,
    /// Lateral load pattern.
    pub pattern: LoadPattern,
    /// Target roof drift of a monotonic pushover (ratio, either sign).
    pub drift: f64,
    /// Push-pull amplitudes (roof drift ratios); `None` = monotonic to [`Self::drift`].
    pub cycles: Option<Vec<f64>>,
    /// Steps to the target drift (monotonic) or per largest amplitude (push-pull).
    pub steps: usize,
}

/// One push-pull cycle `+a_k → −a_k` (cycle k, 1-based, of the amplitude list).
#[derive(Debug, Clone, PartialEq)]
pub struct CycleSummary {
    /// Cycle number k (1-based, in the order of `--cycles`).
    pub cycle: usize,
    /// Amplitude |a_k| (roof drift ratio).
    pub amplitude: f64,
    /// The step at `+a_k` of this cycle (after cycles 1 … k − 1), if reached.
    pub at_positive: Option<PushoverStep>,
    /// The step at `−a_k` of this cycle, if reached.
    pub at_negative: Option<PushoverStep>,
    /// Base moment Σ F_i h_i of a monotonic pushover from the gravity state to `+a_k` (kN·m),
    /// same step size; `None` if it did not reach `+a_k`.
    pub monotonic_moment_kn_m: Option<f64>,
    /// Jacobsen ξ (eq 7.11) of this cycle's loop; `None` if the loop is incomplete.
    pub jacobsen_damping: Option<f64>,
}

/// Outcome of [`run_pushover`].
#[derive(Debug, Clone)]
pub struct PushoverSummary {
    /// Archetype name.
    pub archetype: String,
    /// Configuration.
    pub configuration: String,
    /// First-mode period with the model's (soil) base, s.
    pub period_soil_s: f64,
    /// First-mode period with the wall clamped at its base, s.
    pub period_fixed_base_s: f64,
    /// Target drift: `drift` (monotonic) or the largest amplitude (push-pull).
    pub target_drift: f64,
    /// Monotonic: the step at the target drift, if reached. Push-pull: `None` (see `cycles`).
    pub at_target: Option<PushoverStep>,
    /// Push-pull: one entry per amplitude, in order. Monotonic: empty.
    pub cycles: Vec<CycleSummary>,
    /// Push-pull (true) or monotonic.
    pub cyclic: bool,
    /// The curve.
    pub result: PushoverResult,
}

impl PushoverSummary {
    /// Jacobsen ξ of the last cycle (push-pull), if complete.
    pub fn last_cycle_damping(&self) -> Option<f64> {
        self.cycles.last().and_then(|c| c.jacobsen_damping)
    }
}

/// Parse `triangular | uniform`.
pub fn parse_pattern(name: &str) -> anyhow::Result<LoadPattern> {
    match name {
        "triangular" | "inverted_triangular" => Ok(LoadPattern::InvertedTriangular),
        "uniform" => Ok(LoadPattern::Uniform),
        other => bail!("--pattern `{other}`: expected triangular or uniform"),
    }
}

fn pattern_name(p: LoadPattern) -> &'static str {
    match p {
        LoadPattern::InvertedTriangular => "triangular",
        LoadPattern::Uniform => "uniform",
    }
}

/// Run the analysis on `archetype`.
pub fn run_pushover(archetype: &WallArchetype, request: &PushoverRequest) -> anyhow::Result<PushoverSummary> {
    let wall = FibreWall::new(archetype, &request.configuration).with_context(|| format!("archetype `{}`", archetype.name()))?;
    let (result, target, cycles) = match &request.cycles {
        None => {
            let r = pushover(&wall, request.pattern, request.drift, request.steps)?;
            (r, request.drift, Vec::new())
        }
        Some(amplitudes) => {
            let r = push_pull(&wall, request.pattern, amplitudes, request.steps)?;
            let largest = amplitudes.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            let cycles = cycle_summaries(&wall, request, &r, amplitudes, largest)?;
            (r, largest, cycles)
        }
    };
    let at_target = if request.cycles.is_none() { result.steps.iter().find(|s| near(s.roof_drift, target, target)).copied() } else { None };
    Ok(PushoverSummary {
        archetype: archetype.name().to_owned(),
        configuration: request.configuration.clone(),
        period_soil_s: wall.periods().first().copied().unwrap_or(f64::NAN),
        period_fixed_base_s: wall.fixed_base_periods().first().copied().unwrap_or(f64::NAN),
        target_drift: target,
        at_target,
        cycles,
        cyclic: request.cycles.is_some(),
        result,
    })
}

fn near(x: f64, target: f64, scale: f64) -> bool {
    (x - target).abs() <= 1e-9 * scale.abs().max(1e-12)
}

fn cycle_summaries(wall: &FibreWall, request: &PushoverRequest, r: &PushoverResult, amplitudes: &[f64], largest: f64) -> anyhow::Result<Vec<CycleSummary>> {
    let peaks = target_indices(r, amplitudes);
    let step = largest / request.steps as f64;
    let mut out = Vec::with_capacity(amplitudes.len());
    for (k, a) in amplitudes.iter().map(|a| a.abs()).enumerate() {
        let n = ((a / step).round() as usize).max(1);
        let mono = pushover(wall, request.pattern, a, n)?;
        let monotonic_moment_kn_m = mono.steps.iter().find(|s| near(s.roof_drift, a, a)).map(|s| s.base_moment_kn_m);
        let at = |i: usize| peaks.get(i).copied().flatten().map(|j| r.steps[j]);
        let jacobsen_damping = cycle_loop(r, amplitudes, k).map(|(d, v)| jacobsen_damping(&d, &v));
        out.push(CycleSummary { cycle: k + 1, amplitude: a, at_positive: at(2 * k), at_negative: at(2 * k + 1), monotonic_moment_kn_m, jacobsen_damping });
    }
    Ok(out)
}

/// Step index of each target `+|a_1|, −|a_1|, …, +|a_n|, −|a_n|, 0` of a push-pull, found in
/// order (each at or after the previous); `None` from the first target not reached.
fn target_indices(r: &PushoverResult, amplitudes: &[f64]) -> Vec<Option<usize>> {
    let scale = amplitudes.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let mut targets: Vec<f64> = amplitudes.iter().flat_map(|a| [a.abs(), -a.abs()]).collect();
    targets.push(0.0);
    let mut from = Some(0usize);
    targets
        .iter()
        .map(|&t| {
            let found = from.and_then(|i0| r.steps.iter().skip(i0).position(|s| near(s.roof_drift, t, scale)).map(|p| p + i0));
            from = found;
            found
        })
        .collect()
}

/// Zero-drift point of the monotonic segment `steps[s..=e]`: (index of the first step on the far
/// side, interpolated point (drift 0, base shear), whether the point is step `index` itself).
fn zero_crossing(steps: &[PushoverStep], s: usize, e: usize, scale: f64) -> (usize, f64, bool) {
    let dir = if steps[e].roof_drift >= steps[s].roof_drift { 1.0 } else { -1.0 };
    let tol = 1e-9 * scale;
    for j in s..=e {
        let x = dir * steps[j].roof_drift;
        if x >= -tol {
            if j == s || x.abs() <= tol {
                return (j, steps[j].base_shear_kn, true);
            }
            let (d0, d1) = (steps[j - 1].roof_drift, steps[j].roof_drift);
            let t = -d0 / (d1 - d0);
            let v = steps[j - 1].base_shear_kn + t * (steps[j].base_shear_kn - steps[j - 1].base_shear_kn);
            return (j, v, false);
        }
    }
    (e, steps[e].base_shear_kn, true)
}

/// The closed loop of cycle `k` (0-based) of a push-pull through `amplitudes`: roof drifts and
/// base shears from the zero crossing before `+|a_k|` to the zero crossing after `−|a_k|` (see
/// the module docs); `None` when a target of the cycle was not reached.
pub fn cycle_loop(r: &PushoverResult, amplitudes: &[f64], k: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    if k >= amplitudes.len() {
        return None;
    }
    let idx = target_indices(r, amplitudes);
    let scale = amplitudes.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let before = if k == 0 { 0 } else { idx[2 * k - 1]? };
    let peak_pos = idx[2 * k]?;
    let peak_neg = idx[2 * k + 1]?;
    let after = idx[2 * k + 2]?;
    let steps = &r.steps;
    let (js, vs, exact_s) = zero_crossing(steps, before, peak_pos, scale);
    let (je, ve, _) = zero_crossing(steps, peak_neg, after, scale);
    let first = if exact_s { js + 1 } else { js };
    let mut drifts = vec![0.0];
    let mut shears = vec![vs];
    for st in &steps[first..je] {
        drifts.push(st.roof_drift);
        shears.push(st.base_shear_kn);
    }
    drifts.push(0.0);
    shears.push(ve);
    Some((drifts, shears))
}

/// The curve as a unit-carrying table (one row per converged step, the gravity state first).
pub fn curve_table(result: &PushoverResult) -> Table {
    let s = &result.steps;
    let f = |g: fn(&rockfrag_fibre::PushoverStep) -> f64| ColumnData::F64(s.iter().map(g).collect());
    Table::new("pushover")
        .with(Column::new("step", "", "converged step (0 = gravity + prestress state)", ColumnData::U64((0..s.len() as u64).collect())))
        .with(Column::new("roof_drift", "1", "roof drift ratio (u_roof - u_f)/H", f(|x| x.roof_drift)))
        .with(Column::new("base_shear_kn", "kN", "base shear V = sum of lateral loads", f(|x| x.base_shear_kn)))
        .with(Column::new("base_moment_kn_m", "kN m", "base overturning moment of the lateral loads, sum F_i h_i", f(|x| x.base_moment_kn_m)))
        .with(Column::new("section_moment_kn_m", "kN m", "moment of the rocking-interface forces (fibres + dissipaters) about the centreline", f(|x| x.section_moment_kn_m)))
        .with(Column::new("base_rotation_rad", "rad", "base rotation theta_b - theta_f", f(|x| x.base_rotation_rad)))
        .with(Column::new("tendon_force_kn", "kN", "post-tensioning force", f(|x| x.tendon_force_kn)))
        .with(Column::new("uplift", "", "a base edge is open", ColumnData::Bool(s.iter().map(|x| x.uplift).collect())))
}

/// Check that `path` ends in `.csv`, `.parquet` (the curve) or `.json` (summary + curve), before
/// any computation.
pub fn check_table_path(path: &Path) -> anyhow::Result<()> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("csv") | Some("parquet") | Some("json") => Ok(()),
        _ => bail!("{}: the output must end in .csv, .parquet (the curve) or .json (summary and curve)", path.display()),
    }
}

/// Write the curve as CSV (header row, units row) or Parquet, or the summary and the curve as
/// JSON ([`summary_json`]), by extension, atomically.
pub fn write_output(summary: &PushoverSummary, path: &Path) -> anyhow::Result<()> {
    check_table_path(path)?;
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => {
            let mut text = serde_json::to_string_pretty(&summary_json(summary))?;
            text.push('\n');
            rockfrag_outputs::write_atomic(path, text.as_bytes())?;
        }
        _ => write_table_file(&curve_table(&summary.result), path)?,
    }
    Ok(())
}

/// Write `table` as CSV (header row, units row) or Parquet, by extension, atomically.
pub fn write_table_file(table: &Table, path: &Path) -> anyhow::Result<()> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("csv") => rockfrag_outputs::write_atomic(path, rockfrag_outputs::to_csv(table).as_bytes())?,
        Some("parquet") => rockfrag_outputs::write_table(table, path)?,
        _ => bail!("{}: the curve table must end in .csv or .parquet", path.display()),
    }
    Ok(())
}

fn step_json(p: &PushoverStep) -> serde_json::Value {
    serde_json::json!({
        "roof_drift": p.roof_drift,
        "base_moment_kn_m": p.base_moment_kn_m,
        "base_shear_kn": p.base_shear_kn,
        "section_moment_kn_m": p.section_moment_kn_m,
        "base_rotation_rad": p.base_rotation_rad,
        "tendon_force_kn": p.tendon_force_kn,
        "uplift": p.uplift,
    })
}

/// The summary as data (the printed values, unrounded) with the curve, column-wise. Units are in
/// the key names (`_s`, `_kn`, `_kn_m`, `_rad`; drifts and ξ are ratios).
pub fn summary_json(s: &PushoverSummary) -> serde_json::Value {
    let st = &s.result.steps;
    let status = match &s.result.status {
        PushoverStatus::Completed => serde_json::json!({ "completed": true }),
        PushoverStatus::Failed { roof_drift, residual } => serde_json::json!({ "completed": false, "failed_at_roof_drift": roof_drift, "residual_kn": residual }),
    };
    let cycles: Vec<serde_json::Value> = s
        .cycles
        .iter()
        .map(|c| {
            serde_json::json!({
                "cycle": c.cycle,
                "amplitude": c.amplitude,
                "at_positive": c.at_positive.as_ref().map(step_json),
                "at_negative": c.at_negative.as_ref().map(step_json),
                "monotonic_moment_kn_m": c.monotonic_moment_kn_m,
                "jacobsen_damping": c.jacobsen_damping,
            })
        })
        .collect();
    serde_json::json!({
        "archetype": s.archetype,
        "configuration": s.configuration,
        "analysis": if s.cyclic { "push-pull" } else { "monotonic" },
        "pattern": pattern_name(s.result.pattern),
        "period_soil_s": s.period_soil_s,
        "period_fixed_base_s": s.period_fixed_base_s,
        "target_drift": s.target_drift,
        "at_target": s.at_target.as_ref().map(step_json),
        "cycles": cycles,
        "status": status,
        "curve": {
            "roof_drift": st.iter().map(|x| x.roof_drift).collect::<Vec<_>>(),
            "base_shear_kn": st.iter().map(|x| x.base_shear_kn).collect::<Vec<_>>(),
            "base_moment_kn_m": st.iter().map(|x| x.base_moment_kn_m).collect::<Vec<_>>(),
            "section_moment_kn_m": st.iter().map(|x| x.section_moment_kn_m).collect::<Vec<_>>(),
            "base_rotation_rad": st.iter().map(|x| x.base_rotation_rad).collect::<Vec<_>>(),
            "tendon_force_kn": st.iter().map(|x| x.tendon_force_kn).collect::<Vec<_>>(),
            "uplift": st.iter().map(|x| x.uplift).collect::<Vec<_>>(),
        },
    })
}

fn opt(x: Option<f64>, decimals: usize) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{v:.decimals$}"),
        _ => "n/a".to_owned(),
    }
}

/// Human-readable summary.
pub fn summary_text(s: &PushoverSummary) -> String {
    let mut out = String::new();
    let kind = if s.cyclic { "push-pull" } else { "monotonic pushover" };
    out.push_str(&format!("{} / {} ({kind}, {} pattern)\n", s.archetype, s.configuration, pattern_name(s.result.pattern)));
    out.push_str(&format!("  T1 with soil          {:.4} s\n", s.period_soil_s));
    out.push_str(&format!("  T1 fixed base         {:.4} s\n", s.period_fixed_base_s));
    if s.cyclic {
        out.push_str("  cycle  amplitude   M(+a) kN m   M(-a) kN m   V(+a) kN   M monotonic(+a) kN m   Jacobsen xi_eq\n");
        for c in &s.cycles {
            out.push_str(&format!(
                "  {:>5}  {:>9.4}   {:>10}   {:>10}   {:>8}   {:>20}   {:>14}\n",
                c.cycle,
                c.amplitude,
                opt(c.at_positive.map(|p| p.base_moment_kn_m), 1),
                opt(c.at_negative.map(|p| p.base_moment_kn_m), 1),
                opt(c.at_positive.map(|p| p.base_shear_kn), 1),
                opt(c.monotonic_moment_kn_m, 1),
                opt(c.jacobsen_damping, 4),
            ));
        }
        out.push_str("  (M(±a), V(+a): at the peaks of that cycle, i.e. after the smaller cycles before it;\n");
        out.push_str("   M monotonic: a separate monotonic pushover to +a; xi_eq: eq 7.11 on that cycle's base-shear/roof-drift loop)\n");
        out.push_str(&format!("  Jacobsen xi_eq (eq 7.11, last cycle, ±{:.4}) {}\n", s.target_drift, opt(s.last_cycle_damping(), 4)));
    } else {
        match &s.at_target {
            Some(p) => {
                out.push_str(&format!("  at roof drift {:+.4}: base moment {:.1} kN m, base shear {:.1} kN\n", s.target_drift, p.base_moment_kn_m, p.base_shear_kn));
                out.push_str(&format!("                         section moment {:.1} kN m, base rotation {:.5} rad, tendon {:.1} kN, uplift {}\n", p.section_moment_kn_m, p.base_rotation_rad, p.tendon_force_kn, p.uplift));
            }
            None => out.push_str(&format!("  roof drift {:+.4} not reached\n", s.target_drift)),
        }
    }
    match &s.result.status {
        PushoverStatus::Completed => out.push_str(&format!("  status completed, {} steps\n", s.result.steps.len())),
        PushoverStatus::Failed { roof_drift, residual } => {
            out.push_str(&format!("  status FAILED at roof drift {roof_drift:+.5} (residual {residual:.3e} kN), {} steps\n", s.result.steps.len()))
        }
    }
    out
}
