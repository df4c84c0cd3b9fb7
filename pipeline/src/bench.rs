//! `rockfrag bench`: the speed targets, measured (never asserted in tests).
use crate::inputs::load_inputs;
use rayon::prelude::*;
use rockfrag_ims::{GroundMotion, ImSettings, SpectrumSettings};
use std::time::{Duration, Instant};

/// One benchmark result.
#[derive(Debug, Clone)]
pub struct BenchResult {
    /// What was measured.
    pub name: String,
    /// Median wall time over the repeats.
    pub median: Duration,
    /// Fastest repeat.
    pub min: Duration,
    /// Units of work per repeat.
    pub units: usize,
}

fn time<F: FnMut()>(repeats: usize, mut f: F) -> (Duration, Duration) {
    let mut times: Vec<Duration> = (0..repeats.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    (times[times.len() / 2], times[0])
}

/// Run the benchmarks on the shipped records: full 5 % spectra at 100 periods of every shipped
/// acceleration component (parallel, rayon's pool), and one record's intensity measures.
pub fn bench(repeats: usize) -> anyhow::Result<Vec<BenchResult>> {
    let inputs = load_inputs(&[rockfrag_catalogue::shipped_records_dir()])?;
    let t = Instant::now();
    let records: Vec<_> = inputs
        .par_iter()
        .filter(|i| i.file.quantity == rockfrag_records::Quantity::Acceleration)
        .map(|i| i.record().cloned())
        .collect::<Result<_, _>>()?;
    let parse = t.elapsed();
    let periods = rockfrag_ims::log_spaced_periods(0.02, 5.0, 100)?;
    let settings = SpectrumSettings::new(periods.clone(), 0.05)?;
    let mut out = vec![BenchResult { name: "read + parse all shipped acceleration files".into(), median: parse, min: parse, units: records.len() }];
    let (median, min) = time(repeats, || {
        let total: f64 = records
            .par_iter()
            .filter_map(|r| GroundMotion::new(&r.values, r.dt).ok())
            .map(|m| rockfrag_ims::response_spectrum(&m, &settings).sa.iter().sum::<f64>())
            .sum();
        std::hint::black_box(total);
    });
    out.push(BenchResult { name: "spectra, 100 periods, 5 %, all shipped acceleration components".into(), median, min, units: records.len() });
    let longest = records.iter().max_by_key(|r| r.values.len());
    if let Some(r) = longest {
        let ims = ImSettings::new(vec![0.176 * rockfrag_records::STANDARD_GRAVITY], SpectrumSettings::new(periods, 0.05)?)?;
        let (median, min) = time(repeats, || {
            if let Ok(m) = GroundMotion::new(&r.values, r.dt) {
                std::hint::black_box(rockfrag_ims::compute(&m, &ims));
            }
        });
        out.push(BenchResult { name: format!("all IMs + 100-period spectrum of the longest record ({} samples)", r.values.len()), median, min, units: 1 });
    }
    // thesis Ch. 3 block (α = 10°, R = 3 m), bare and with a clutched pair σ = 1, on every
    // shipped acceleration component
    let spec: crate::structures::ModelSpec = toml::from_str("type = \"rigid_block\"\nalpha_deg = 10.0\nhalf_diagonal_m = 3.0\n")?;
    for (label, inerter, sigma) in [("bare", "none", 0.0), ("clutched pair σ = 1", "clutched", 1.0)] {
        let model = spec.with_inerter(inerter, sigma).to_model().map_err(anyhow::Error::msg)?;
        let settings = rockfrag_rocking::SolverSettings::default();
        let (median, min) = time(repeats, || {
            let impacts: u64 = records
                .par_iter()
                .filter_map(|r| rockfrag_rocking::SampledMotion::new(r.values.clone(), r.dt, 1.0).ok())
                .map(|m| rockfrag_rocking::simulate(&model, &m, &rockfrag_rocking::InitialState::at_rest(), &settings, false).response.impacts)
                .sum();
            std::hint::black_box(impacts);
        });
        out.push(BenchResult { name: format!("Ch. 3 block α = 10°, R = 3 m, {label}, all shipped acceleration components"), median, min, units: records.len() });
    }
    // a 50 × 50 rocking spectrum / overturning map of the Ch. 3 block with a single inerter σ = 1
    let model = spec.with_inerter("single", 1.0).to_model().map_err(anyhow::Error::msg)?;
    let grid = rockfrag_rocking::SweepGrid::new(
        rockfrag_rocking::SweepGrid::linear_axis(1.0, 12.0, 50)?,
        rockfrag_rocking::SweepGrid::linear_axis(1.0, 10.0, 50)?,
    )?;
    let sweep_settings = rockfrag_rocking::SweepSettings::default();
    let points = grid.points();
    let (median, min) = time(repeats, || {
        let n: usize = points
            .par_iter()
            .filter_map(|p| rockfrag_rocking::evaluate(&model, rockfrag_rocking::PulseKind::Sine, p, &sweep_settings).ok())
            .filter(|r| r.overturned)
            .count();
        std::hint::black_box(n);
    });
    out.push(BenchResult { name: "50 x 50 sine-pulse sweep, Ch. 3 block, single inerter σ = 1".into(), median, min, units: points.len() });
    Ok(out)
}

/// The fibre-wall benchmark's solver variants (issue 14): name and settings.
fn fibre_methods() -> anyhow::Result<Vec<(&'static str, rockfrag_fibre::TransientSettings)>> {
    let default = rockfrag_fibre::TransientSettings::default();
    Ok(vec![
        // the pre-issue-14 tolerances on today's algorithm
        ("fixed 1e-3, ftol 1e-4", rockfrag_fibre::TransientSettings::new(1e-3, 1e-4, 1e-8, 25, 8, true, false)?),
        ("fixed 1e-3 (default)", default),
        ("adaptive (option)", default.with_adaptive(Some(rockfrag_fibre::AdaptiveStepping::default()))),
    ])
}

/// The converged reference of the fibre benchmark: dt = 1e-4 s, force 1e-6 kN, displacement
/// 1e-10 m.
fn fibre_reference() -> anyhow::Result<rockfrag_fibre::TransientSettings> {
    Ok(rockfrag_fibre::TransientSettings::new(1e-4, 1e-6, 1e-10, 50, 8, true, false)?)
}

/// The fibre benchmark's records: 6 horizontal acceleration components of real (RSN-named)
/// shipped records, evenly spaced in record-id order (deterministic).
fn fibre_records() -> anyhow::Result<Vec<(String, rockfrag_records::Record)>> {
    let inputs = load_inputs(&[rockfrag_catalogue::shipped_records_dir()])?;
    let mut candidates = Vec::new();
    for input in &inputs {
        if input.file.quantity != rockfrag_records::Quantity::Acceleration || input.file.rsn_from_name.is_none() {
            continue;
        }
        let record = input.record()?;
        if rockfrag_catalogue::orientation_of(record.header.component.as_deref(), &input.file.record_id) == rockfrag_catalogue::Orientation::Horizontal {
            candidates.push((input.file.record_id.clone(), record.clone()));
        }
    }
    candidates.sort_by(|a, b| a.0.cmp(&b.0));
    let k = candidates.len() / 6;
    if k == 0 {
        return Ok(candidates);
    }
    Ok((0..6).map(|i| candidates[i * k + k / 2].clone()).collect())
}

/// EDPs compared with the reference: (column, value).
fn fibre_edps(r: &rockfrag_fibre::FibreResponse) -> [f64; 4] {
    [r.max_interstorey_drift, r.peak_roof_drift, r.peak_base_rotation_rad, r.max_floor_acceleration_g]
}

fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    let m = values.len() / 2;
    if values.len() % 2 == 1 {
        values[m]
    } else {
        0.5 * (values[m - 1] + values[m])
    }
}

/// The fibre walls (issue 14): every shipped archetype (3, 6, 9 storeys) × configuration on 6
/// shipped records (`fibre_records`), each solver variant (`fibre_methods`) timed single-threaded
/// (fastest of `repeats`), with its solver statistics and — unless `reference` is false — its
/// relative errors against the converged solution (`fibre_reference`) on peak inter-storey drift,
/// roof drift, base rotation and floor acceleration. Returns the printed table.
pub fn bench_fibre_walls(repeats: usize, reference: bool) -> anyhow::Result<String> {
    use std::fmt::Write;
    let records = fibre_records()?;
    let methods = fibre_methods()?;
    let reference_settings = fibre_reference()?;
    let mut text = String::new();
    writeln!(text, "fibre walls on {} records: {}", records.len(), records.iter().map(|r| r.0.as_str()).collect::<Vec<_>>().join(", "))?;
    writeln!(text, "time = median over records of the fastest of {} runs; steps/iterations/solves/factorisations/rejections = sums over records;", repeats.max(1))?;
    if reference {
        writeln!(text, "errors = |EDP/EDP_ref - 1| in %, median / max over records, against dt = 1e-4 s, ftol 1e-6 kN, dtol 1e-10 m")?;
    }
    writeln!(
        text,
        "{:<8} {:<9} {:<22} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6}  {:>13} {:>13} {:>13} {:>13}",
        "wall", "config", "method", "ms/run", "steps", "iters", "solves", "facts", "rejs", "IDR %", "roof %", "rot %", "PFA %"
    )?;
    let mut all_times: Vec<Vec<f64>> = vec![Vec::new(); methods.len()];
    let mut all_errors: Vec<[Vec<f64>; 4]> = (0..methods.len()).map(|_| Default::default()).collect();
    // the same errors without the clutched walls, whose peaks are chaotic in round-off
    let mut smooth_errors: Vec<[Vec<f64>; 4]> = (0..methods.len()).map(|_| Default::default()).collect();
    for storeys in [3, 6, 9] {
        let archetype = rockfrag_fibre::WallArchetype::thesis(storeys)?;
        for configuration in archetype.configurations().iter().map(|c| c.name.clone()).collect::<Vec<_>>() {
            let wall = rockfrag_fibre::FibreWall::new(&archetype, &configuration)?;
            let references: Vec<Option<[f64; 4]>> = records
                .iter()
                .map(|(_, r)| {
                    if !reference {
                        return None;
                    }
                    let out = rockfrag_fibre::run_transient(&wall, &r.values, r.dt, 1.0, &reference_settings);
                    matches!(out.status, rockfrag_fibre::TransientStatus::Completed).then(|| fibre_edps(&out))
                })
                .collect();
            for (m, (name, settings)) in methods.iter().enumerate() {
                let mut times = Vec::new();
                let mut stats = rockfrag_fibre::SolverStatistics::default();
                let mut errors: [Vec<f64>; 4] = Default::default();
                let mut failed = 0;
                for ((_, r), reference) in records.iter().zip(&references) {
                    let mut result = None;
                    let (_, fastest) = time(repeats, || result = Some(rockfrag_fibre::run_transient(&wall, &r.values, r.dt, 1.0, settings)));
                    times.push(fastest.as_secs_f64());
                    let Some(out) = result else { continue };
                    if !matches!(out.status, rockfrag_fibre::TransientStatus::Completed) {
                        failed += 1;
                    }
                    stats.steps += out.stats.steps;
                    stats.newton_iterations += out.stats.newton_iterations;
                    stats.factorizations += out.stats.factorizations;
                    stats.bounded_convergences += out.stats.bounded_convergences;
                    stats.error_rejections += out.stats.error_rejections + out.stats.event_rejections;
                    if let Some(reference) = reference {
                        for (k, (x, x_ref)) in fibre_edps(&out).iter().zip(reference).enumerate() {
                            errors[k].push(100.0 * (x / x_ref - 1.0).abs());
                        }
                    }
                }
                all_times[m].extend(&times);
                let cell = |e: &mut Vec<f64>| {
                    if e.is_empty() {
                        return "-".to_string();
                    }
                    let max = e.iter().fold(0.0f64, |a, b| a.max(*b));
                    format!("{:.2} / {:.2}", median(e), max)
                };
                let cells: Vec<String> = errors.iter_mut().map(cell).collect();
                for (k, e) in errors.into_iter().enumerate() {
                    if !configuration.contains("clutch") {
                        smooth_errors[m][k].extend(e.iter().copied());
                    }
                    all_errors[m][k].extend(e);
                }
                writeln!(
                    text,
                    "{:<8} {:<9} {:<22} {:>9.1} {:>8} {:>8} {:>8} {:>6} {:>6}  {:>13} {:>13} {:>13} {:>13}{}",
                    archetype.name(),
                    configuration,
                    name,
                    1e3 * median(&mut times),
                    stats.steps,
                    stats.newton_iterations,
                    stats.newton_iterations - stats.bounded_convergences,
                    stats.factorizations,
                    stats.error_rejections,
                    cells[0],
                    cells[1],
                    cells[2],
                    cells[3],
                    if failed > 0 { format!("  ({failed} failed)") } else { String::new() }
                )?;
            }
        }
    }
    writeln!(text, "all runs (median time per run; errors median / mean / max over runs, %):")?;
    let summary = |e: &mut [Vec<f64>; 4]| {
        let mut cells = String::new();
        for (k, label) in ["IDR", "roof", "rot", "PFA"].iter().enumerate() {
            let e = &mut e[k];
            let mean = e.iter().sum::<f64>() / e.len().max(1) as f64;
            let max = e.iter().fold(0.0f64, |a, b| a.max(*b));
            cells.push_str(&format!("  {label} {:.2}/{:.2}/{:.2}", median(e), mean, max));
        }
        cells
    };
    for (m, (name, _)) in methods.iter().enumerate() {
        let t = median(&mut all_times[m]);
        let mut line = format!("  {name:<22} {:>9.1} ms/run  (vs OpenSeesPy, issue 14's 0.15 s = 19x: {:.0}x)", 1e3 * t, 19.0 * 0.15 / t);
        if reference {
            line.push_str(&summary(&mut all_errors[m]));
        }
        writeln!(text, "{line}")?;
    }
    if reference {
        writeln!(text, "bare and inerter walls only (the clutched walls' peaks are chaotic: any round-off change moves them):")?;
        for (m, (name, _)) in methods.iter().enumerate() {
            writeln!(text, "  {name:<22}{}", summary(&mut smooth_errors[m]))?;
        }
    }
    Ok(text)
}
