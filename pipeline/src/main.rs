//! The `rockfrag` command line.
//!
//! Standard output is written through `outln!`/`out!`, which return an error instead of
//! panicking when stdout is closed (`rockfrag simulate case.toml | head`); `main` ends such a
//! run quietly with status 0 (`is_broken_pipe`).
use anyhow::{bail, Context};
use std::io::Write;

/// `println!` to stdout that returns an `io::Result` (closed pipe = `BrokenPipe` error, no panic).
macro_rules! outln {
    ($($arg:tt)*) => { writeln!(std::io::stdout().lock(), $($arg)*) };
}

/// `print!` to stdout that returns an `io::Result`.
macro_rules! out {
    ($($arg:tt)*) => { write!(std::io::stdout().lock(), $($arg)*) };
}
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use rockfrag::progress::Progress;
use rockfrag::run::{run, RunOptions};
use rockfrag::study::{ImsParameters, SpectraParameters, Study, Threshold};
use std::path::PathBuf;
use std::process::ExitCode;

/// rockfrag: seismic fragility of rocking structures with inerters.
#[derive(Parser)]
#[command(
    name = "rockfrag",
    version,
    about,
    after_help = "Input files (study, case, building, archetype TOML): every key, unit and default is in pipeline/SCHEMAS.md, also printed by `rockfrag schemas`."
)]
struct Cli {
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long, short = 'j', global = true)]
    jobs: Option<usize>,
    /// No progress bars.
    #[arg(long, short = 'q', global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a study (default: the built-in study on the shipped records).
    Run {
        /// Study file (TOML).
        #[arg(long)]
        study: Option<PathBuf>,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Process the valid record files when some are invalid (they are listed, with reasons,
        /// on stderr and in rejected_records.parquet).
        #[arg(long)]
        keep_going: bool,
        /// Run the fibre walls on the first N selected record components only (record-id order):
        /// the reduced Ch. 7 study, e.g. for CI. The analytical structures use every record,
        /// except that the `[fragility_methods]` (MSA, IDA, ...) also run on at most N records.
        #[arg(long, value_name = "N")]
        wall_records: Option<usize>,
        /// Compute only shard K of N of one wave's units into the cache under --out (e.g. one
        /// task of a Slurm array job; see `rockfrag slurm`). The tables are written by a plain
        /// `rockfrag run` after the last wave.
        #[arg(long, value_name = "K/N", requires = "wave")]
        shard: Option<String>,
        /// The wave of --shard: 0 = per-record model runs, 1 = reruns of the fragility methods
        /// and wall-profile runs (needs wave 0 complete).
        #[arg(long, value_name = "W", requires = "shard")]
        wave: Option<u32>,
    },
    /// Write (and with --submit, submit) the Slurm array jobs that run a study on a cluster:
    /// one array job per wave, each task one shard, chained with --dependency=afterok, then the
    /// merge. Scripts and per-task logs go under OUT/slurm/.
    Slurm {
        /// Study file (TOML; default: the built-in study).
        #[arg(long)]
        study: Option<PathBuf>,
        /// Output directory, on a filesystem every node shares.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Array tasks (shards) per wave.
        #[arg(long, value_name = "N")]
        tasks: usize,
        /// As `run --wall-records N`.
        #[arg(long, value_name = "N")]
        wall_records: Option<usize>,
        /// #SBATCH --partition.
        #[arg(long)]
        partition: Option<String>,
        /// #SBATCH --time (e.g. 02:00:00).
        #[arg(long)]
        time: Option<String>,
        /// #SBATCH --cpus-per-task (also each task's --jobs).
        #[arg(long)]
        cpus_per_task: Option<usize>,
        /// #SBATCH --account.
        #[arg(long)]
        account: Option<String>,
        /// Any other #SBATCH option, passed through (repeatable), e.g. --sbatch=--mem=4G.
        #[arg(long, value_name = "OPTION", allow_hyphen_values = true)]
        sbatch: Vec<String>,
        /// Submit the jobs with sbatch (default: only write the scripts).
        #[arg(long, conflicts_with = "dry_run")]
        submit: bool,
        /// Print the scripts; write and submit nothing.
        #[arg(long)]
        dry_run: bool,
    },
    /// Show whether each stage is fresh, and why not.
    Status {
        /// Study file (TOML).
        #[arg(long)]
        study: Option<PathBuf>,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// As `run --wall-records N`.
        #[arg(long, value_name = "N")]
        wall_records: Option<usize>,
    },
    /// Intensity measures of record files or folders (ad hoc, every component).
    Ims {
        /// Record files or folders.
        #[arg(required = true)]
        paths: Vec<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Spectral periods in s, comma separated (default: 100 log-spaced, 0.02-5 s).
        #[arg(long, value_delimiter = ',')]
        periods: Option<Vec<f64>>,
        /// Damping ratio(s), comma separated.
        #[arg(long, value_delimiter = ',', default_value = "0.05")]
        damping: Vec<f64>,
        /// Uniform-duration threshold(s) in g, comma separated (one t_uni column each).
        #[arg(long = "threshold-g", value_delimiter = ',')]
        threshold_g: Vec<f64>,
        /// Process the valid files when some are invalid.
        #[arg(long)]
        keep_going: bool,
    },
    /// Catalogue coverage of a records folder (default: the shipped records).
    Catalogue {
        /// Records folder.
        #[arg(long)]
        records: Option<PathBuf>,
    },
    /// Simulate one case from a TOML case file: an analytical model (`[model]` + `[excitation]`)
    /// or a fibre wall under a record (`[fibre_wall]` + record `[excitation]`).
    Simulate {
        /// Case file (TOML); examples in pipeline/cases/ (fibre walls in pipeline/cases/walls/).
        case: PathBuf,
        /// Write the result JSON here (default: stdout for analytical cases; fibre-wall cases
        /// always print a readable summary and write the JSON only here).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Write the response history as Parquet here (fibre walls: overrides the case's
        /// `[fibre_wall].history`).
        #[arg(long)]
        history: Option<PathBuf>,
    },
    /// Pushover or push-pull capacity curve of a fibre wall (gravity + prestress first).
    Pushover {
        /// Archetype: pt_clt_3, pt_clt_6, pt_clt_9 (shipped thesis walls) or an archetype TOML file
        /// (e.g. the archetype.toml written by `rockfrag design`).
        #[arg(long)]
        archetype: String,
        /// Configuration of the archetype (bare, inerter, clutched, ...); static analysis, so the
        /// inerter carries no force.
        #[arg(long, default_value = "bare")]
        configuration: String,
        /// Lateral load pattern: triangular (p_i ~ m_i h_i) or uniform (p_i ~ m_i).
        #[arg(long, default_value = "triangular")]
        pattern: String,
        /// Target roof drift ratio of a monotonic pushover (ignored with --cycles).
        #[arg(long, default_value_t = 0.012, allow_hyphen_values = true)]
        drift: f64,
        /// Push-pull amplitudes (roof drift ratios), comma separated: 0 -> a1 -> -a1 -> a2 -> ... -> 0.
        #[arg(long, value_delimiter = ',')]
        cycles: Option<Vec<f64>>,
        /// Steps to the target drift (monotonic) or per largest amplitude (push-pull).
        #[arg(long, default_value_t = 60)]
        steps: usize,
        /// Write the curve here: .csv (header row, units row) or .parquet (units in metadata); or
        /// .json: the printed summary as data (periods, per-cycle moments, shears, monotonic
        /// moments and Jacobsen xi) with the curve.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Displacement-based design of a PT CLT rocking wall with inerters (thesis §7.2-7.8).
    Design {
        /// Building file (TOML; every key documented in stages/design/buildings/README.md, also the
        /// rustdoc of rockfrag_design::BuildingSpec) or @thesis-3, @thesis-6, @thesis-9.
        building: String,
        /// Output folder: design_<table>.parquet, design_report.md, archetype.toml.
        #[arg(long)]
        out: PathBuf,
        /// Also select K shipped records (thesis set, horizontal components) whose mean 2 %
        /// spectral displacement best matches the site's 2 %-damped EC8 displacement spectrum
        /// (thesis §7.5); writes design_record_selection.parquet (with the search's optimality
        /// gap) and a report section.
        #[arg(long, value_name = "K")]
        select_records: Option<usize>,
        /// Matching period range MIN,MAX in seconds (default: the thesis' 0.1,2.5).
        #[arg(long, value_name = "MIN,MAX", value_delimiter = ',', requires = "select_records")]
        period_range: Option<Vec<f64>>,
        /// Acceptance tolerance on the relative mean squared error (default: the thesis' 0.01).
        #[arg(long, value_name = "X", requires = "select_records")]
        tolerance: Option<f64>,
        /// Seeded random restarts of the pairwise-swap search when C(n, K) is too large to
        /// enumerate (default 1000; 0 = greedy start only).
        #[arg(long, value_name = "R", requires = "select_records")]
        restarts: Option<usize>,
    },
    /// Rocking spectra and overturning map of a model over the (omega_g/p, a_g/a_uplift) plane.
    Sweep {
        /// Case file whose [model] is swept (its [excitation] is ignored).
        case: PathBuf,
        /// Pulse: sine, cosine or ricker.
        #[arg(long, default_value = "sine")]
        pulse: String,
        /// Frequency-ratio axis omega_g/p as START:END:COUNT.
        #[arg(long, default_value = "1:12:50")]
        frequency: String,
        /// Amplitude-ratio axis a_g/a_uplift as START:END:COUNT.
        #[arg(long, default_value = "1:10:50")]
        amplitude: String,
        /// Output directory (sweep.parquet and three SVG plots).
        #[arg(long)]
        out: PathBuf,
    },
    /// Export a finished run's demands and fragilities for loss tools (pelicun, OpenQuake).
    Export {
        /// Target format.
        #[arg(value_enum)]
        format: ExportFormat,
        /// Output folder of a finished `rockfrag run`.
        #[arg(long, default_value = "out")]
        from: PathBuf,
        /// Folder to write the export into.
        #[arg(long)]
        to: PathBuf,
        /// pelicun only: `Theta_1` (lognormal β) of the EDP-based storey components, whose
        /// `Theta_0` is the study capacity (default 0.4, a typical FEMA P-58 non-structural β).
        #[arg(long, default_value_t = rockfrag::export::DEFAULT_CAPACITY_DISPERSION)]
        capacity_dispersion: f64,
    },
    /// SQL over a finished run's tables (polars SQL): every `<run>/*.parquet` is a table named
    /// by its file stem, e.g. `SELECT * FROM fragilities WHERE structure = 'wall_3'`.
    Query {
        /// The SQL query.
        sql: String,
        /// Output folder of a finished `rockfrag run`.
        #[arg(long, default_value = "out")]
        run: PathBuf,
        /// Write the result to this .csv or .parquet file (atomically) instead of printing it.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the result as CSV instead of a formatted table.
        #[arg(long, conflicts_with = "out")]
        csv: bool,
    },
    /// (Re)write `<OUT>/report.html` of a finished run: one self-contained page (no network) with
    /// the study, the main tables (sortable), every plot and summary.md. `rockfrag run` writes it too.
    Report {
        /// Output folder of a finished `rockfrag run`.
        #[arg(default_value = "out")]
        out: PathBuf,
    },
    /// Print a Parquet table written by rockfrag as CSV (header row, then a units row).
    Show {
        /// Parquet file.
        table: PathBuf,
    },
    /// Plot a response history written by `simulate --history` (stacked panels over time).
    Plot {
        /// History Parquet file.
        file: PathBuf,
        /// Output image, .svg or .png (default: FILE with extension .svg).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Print the reference of the input files (study, case, building, archetype TOML: every key,
    /// unit and default; pipeline/SCHEMAS.md).
    Schemas,
    /// Measure the speed targets on the shipped records.
    Bench {
        /// Repeats per benchmark.
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Only the fibre-wall benchmark (issue 14).
        #[arg(long)]
        fibre_only: bool,
        /// Skip the fibre walls' converged reference runs (dt = 1e-4 s; minutes) and their errors.
        #[arg(long)]
        no_reference: bool,
        /// Only the sharding benchmark (issue 12): per-unit overhead on 10^5 synthetic units,
        /// and wave-0 throughput with 1 and 2 shards of the study reduced to N wall records.
        #[arg(long, value_name = "N", num_args = 0..=1, default_missing_value = "2")]
        sharding: Option<usize>,
        /// Only the study benchmark (issue 14): the default study cold in a temporary folder —
        /// wall time, per-stage times, peak resident memory — and its no-op rerun (minutes).
        #[arg(long)]
        study: bool,
        /// With --study: reduce the fibre walls to their first N records.
        #[arg(long, value_name = "N", requires = "study")]
        wall_records: Option<usize>,
    },
}

/// Loss tools `rockfrag export` writes for.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum ExportFormat {
    /// pelicun demand samples and a fragility database (CSV + JSON metadata).
    Pelicun,
    /// OpenQuake NRML 0.5 fragility models (continuous, logncdf).
    Openquake,
}

fn load_study(path: &Option<PathBuf>) -> anyhow::Result<Study> {
    Ok(match path {
        Some(p) => Study::load(p)?,
        None => Study::builtin_default()?,
    })
}

fn threshold_name(g: f64) -> String {
    format!("{g}g").replace('.', "p").replace('-', "m")
}

fn print_report(report: &rockfrag::run::RunReport, out: &std::path::Path) -> anyhow::Result<()> {
    for r in &report.rejected {
        eprintln!("rejected: {r}");
    }
    for m in &report.missing {
        eprintln!("warning: missing: {m}");
    }
    outln!(
        "{} input files, {} records selected, {} rejected",
        report.inputs,
        report.selected,
        report.rejected.len()
    )?;
    if report.orphans_removed > 0 {
        eprintln!("removed {} temporary file(s) left by interrupted writers", report.orphans_removed);
    }
    for s in &report.stages {
        if s.wrote {
            outln!("  {:<8} written ({} computed, {} cached)", s.name, s.counts.computed, s.counts.cached)?;
        } else {
            outln!("  {:<8} fresh (nothing to do)", s.name)?;
        }
    }
    outln!("outputs in {}", out.display())?;
    Ok(())
}

fn real_main(cli: Cli) -> anyhow::Result<()> {
    if let Some(jobs) = cli.jobs {
        if jobs == 0 {
            bail!("--jobs must be at least 1");
        }
        rayon::ThreadPoolBuilder::new().num_threads(jobs).build_global().context("configuring the thread pool")?;
    }
    let progress = Progress::new(cli.quiet);
    match cli.command {
        Command::Run { study, out, keep_going, wall_records, shard, wave } => {
            let mut study = load_study(&study)?;
            if let Some(n) = wall_records {
                study.limit_wall_records(n);
            }
            let share = match (shard, wave) {
                (Some(k), Some(w)) => Some(rockfrag::shard::Share::parse(&k, w)?),
                _ => None,
            };
            let report = run(&study, &RunOptions { out: out.clone(), keep_going, progress, share: share.clone() })?;
            match share {
                Some(s) => {
                    let c = s.counts();
                    eprintln!(
                        "shard {}/{} of wave {}: {} unit(s) computed, {} cached, {} left to other shards{}",
                        s.index,
                        s.count,
                        s.wave,
                        c.computed,
                        c.cached,
                        c.left_to_others,
                        if report.left_to_other_shards.is_empty() { String::new() } else { format!(" (stages {})", report.left_to_other_shards.join(", ")) }
                    );
                }
                None => print_report(&report, &out)?,
            }
        }
        Command::Slurm { study, out, tasks, wall_records, partition, time, cpus_per_task, account, sbatch, submit, dry_run } => {
            let executable = std::env::current_exe().context("locating the rockfrag executable")?;
            let options = rockfrag::slurm::SlurmOptions { study, out, tasks, wall_records, partition, time, cpus_per_task, account, sbatch, executable };
            let scripts = options.scripts()?;
            if dry_run {
                for s in &scripts {
                    outln!("# ---- {} ----\n{}", s.name, s.text)?;
                }
            } else {
                let paths = options.write(&scripts)?;
                for p in &paths {
                    eprintln!("wrote {}", p.display());
                }
                if submit {
                    let ids = rockfrag::slurm::submit(&paths)?;
                    for (s, id) in scripts.iter().zip(&ids) {
                        outln!("{} {}", s.name.trim_end_matches(".sbatch"), id)?;
                    }
                } else {
                    eprintln!("submit them in order with sbatch --dependency=afterok:<previous job id> --kill-on-invalid-dep=yes, or run `rockfrag slurm ... --submit`");
                }
            }
        }
        Command::Status { study, out, wall_records } => {
            let mut study = load_study(&study)?;
            if let Some(n) = wall_records {
                study.limit_wall_records(n);
            }
            for s in rockfrag::status::status(&study, &out)? {
                let mut units = s.units.map(|(done, all)| format!(" ({done}/{all} units cached, {} missing)", all - done)).unwrap_or_default();
                if let Some(t) = s.seconds {
                    units.push_str(&format!(" [last written in {}]", rockfrag::progress::duration_text(t)));
                }
                if s.is_fresh() {
                    outln!("{:<8} fresh{units}", s.name)?;
                } else {
                    outln!("{:<8} stale{units}", s.name)?;
                    for r in &s.reasons {
                        outln!("         - {r}")?;
                    }
                }
            }
            for line in rockfrag::status::shard_lines(&out) {
                outln!("{line}")?;
            }
            if let Some(line) = rockfrag::status::orphan_line(&out) {
                outln!("{line}")?;
            }
        }
        Command::Ims { paths, out, periods, damping, threshold_g, keep_going } => {
            let periods_s = match periods {
                Some(p) => p,
                None => rockfrag_ims::log_spaced_periods(0.02, 5.0, 100)?,
            };
            for &xi in &damping {
                rockfrag_ims::SpectrumSettings::new(periods_s.clone(), xi).context("--periods/--damping")?;
            }
            let mut t_uni = Vec::new();
            for g in threshold_g {
                if !(g.is_finite() && g > 0.0) {
                    bail!("--threshold-g must be > 0, got {g}");
                }
                t_uni.push(Threshold { name: threshold_name(g), rule: "fixed".to_owned(), threshold_g: g });
            }
            let study = Study::ad_hoc(paths, ImsParameters { t_uni, sa: Vec::new() }, SpectraParameters { periods_s, damping });
            let report = run(&study, &RunOptions { out: out.clone(), keep_going, progress, share: None })?;
            print_report(&report, &out)?;
        }
        Command::Catalogue { records } => {
            let dir = records.unwrap_or_else(rockfrag_catalogue::shipped_records_dir);
            let catalogue = rockfrag_catalogue::Catalogue::shipped()?;
            let inputs = rockfrag::inputs::load_inputs(&[dir.clone()])?;
            let mut found = Vec::new();
            for input in inputs.iter().filter(|i| i.file.quantity == rockfrag_records::Quantity::Acceleration) {
                match input.record() {
                    Ok(r) => {
                        let m = catalogue.match_record(input.file.rsn_from_name, Some(&r.header));
                        found.push(rockfrag_catalogue::FoundRecord {
                            record_id: input.file.record_id.clone(),
                            rsn: m.rsn(),
                            unmatched_reason: match &m {
                                rockfrag_catalogue::MatchOutcome::Unmatched(why) => Some(why.clone()),
                                _ => None,
                            },
                            orientation: rockfrag_catalogue::orientation_of(r.header.component.as_deref(), &input.file.record_id),
                        });
                    }
                    Err(e) => eprintln!("unreadable: {e}"),
                }
            }
            outln!("{}: {} acceleration record files", dir.display(), found.len())?;
            out!("{}", catalogue.coverage(&found))?;
        }
        Command::Simulate { case, out, history } => {
            let loaded = match rockfrag::simulate::load_case(&case)? {
                rockfrag::simulate::AnyCase::Analytical(c) => c,
                rockfrag::simulate::AnyCase::FibreWall(fibre) => return simulate_fibre(&fibre, out, history),
            };
            let (result, hist) = loaded.run(history.is_some());
            let mut json = serde_json::to_string_pretty(&result)?;
            json.push('\n');
            if let (Some(path), Some(h)) = (&history, &hist) {
                rockfrag_outputs::write_table(&rockfrag_outputs::tables::history::history_table(h), path)?;
            }
            match out {
                Some(path) => rockfrag_outputs::write_atomic(&path, json.as_bytes())?,
                None => out!("{json}")?,
            }
        }
        Command::Pushover { archetype, configuration, pattern, drift, cycles, steps, out } => {
            let pattern = rockfrag::pushover::parse_pattern(&pattern)?;
            if let Some(path) = &out {
                rockfrag::pushover::check_table_path(path)?;
            }
            let arch = rockfrag::archetypes::load_archetype(&archetype, std::path::Path::new(""))?;
            let request = rockfrag::pushover::PushoverRequest { configuration, pattern, drift, cycles, steps };
            let summary = rockfrag::pushover::run_pushover(&arch, &request)?;
            out!("{}", rockfrag::pushover::summary_text(&summary))?;
            if let Some(path) = &out {
                rockfrag::pushover::write_output(&summary, path)?;
                outln!("curve ({} steps) -> {}", summary.result.steps.len(), path.display())?;
            }
        }
        Command::Design { building, out, select_records, period_range, tolerance, restarts } => {
            let selection = match select_records {
                Some(k) => Some(rockfrag::design::selection_settings(k, period_range.as_deref(), tolerance)?.with_restarts(restarts.unwrap_or(rockfrag_design::selection::DEFAULT_RESTARTS))),
                None => None,
            };
            let spec = rockfrag::design::load_building(&building)?;
            let outputs = rockfrag::design::prepare_with_selection(&spec, &building, selection.as_ref())?;
            let written = rockfrag::design::write_outputs(&outputs, &out)?;
            let d = &outputs.design;
            outln!(
                "{}: M_d = {:.1} kN m, V_b = {:.1} kN, T_e = {:.3} s, xi_eq = {:.4}, mu = {:.3}, {} ({} iterations){}",
                d.name,
                d.forces.design_moment,
                d.forces.base_shear,
                d.sdof.effective_period,
                d.sdof.equivalent_damping,
                d.sdof.ductility,
                if d.convergence.converged { "converged" } else { "NOT converged" },
                d.convergence.iterations,
                d.checks.violation().map(|v| format!("; limit exceeded: {v}")).unwrap_or_default()
            )?;
            if let Some(chosen) = &outputs.record_selection {
                outln!("{}", chosen.summary_line())?;
            }
            outln!("{} files -> {}", written.len(), out.display())?;
        }
        Command::Sweep { case, pulse, frequency, amplitude, out } => {
            let model = rockfrag::sweep::load_model(&case)?;
            let kind = match pulse.as_str() {
                "sine" => rockfrag_rocking::PulseKind::Sine,
                "cosine" => rockfrag_rocking::PulseKind::Cosine,
                "ricker" => rockfrag_rocking::PulseKind::Ricker,
                other => bail!("--pulse `{other}`: expected sine, cosine or ricker"),
            };
            let grid = rockfrag_rocking::SweepGrid::new(
                rockfrag::sweep::parse_axis(&frequency, false)?,
                rockfrag::sweep::parse_axis(&amplitude, false)?,
            )?;
            let label = format!("{} ({pulse} pulse)", case.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default());
            let t = std::time::Instant::now();
            let n = rockfrag::sweep::run_sweep(&model, kind, &grid, &out, &label)?;
            outln!("{n} points in {:.2} s -> {}", t.elapsed().as_secs_f64(), out.display())?;
        }
        Command::Export { format, from, to, capacity_dispersion } => {
            let report = match format {
                ExportFormat::Pelicun => rockfrag::export::export_pelicun(&from, &to, capacity_dispersion)?,
                ExportFormat::Openquake => rockfrag::export::export_openquake(&from, &to)?,
            };
            for s in &report.skipped {
                eprintln!("skipped: {s}");
            }
            for w in &report.warnings {
                eprintln!("WARNING: {w}");
            }
            for w in &report.written {
                eprintln!("wrote {}", to.join(w).display());
            }
        }
        Command::Schemas => {
            out!("{}", rockfrag::schemas::SCHEMAS_MD)?;
        }
        Command::Query { sql, run, out, csv } => {
            let output = match (out, csv) {
                (Some(path), _) => rockfrag::query::QueryOutput::File(path),
                (None, true) => rockfrag::query::QueryOutput::Csv,
                (None, false) => rockfrag::query::QueryOutput::Table,
            };
            out!("{}", rockfrag::query::run_query(&run, &sql, &output)?)?;
        }
        Command::Report { out } => {
            let path = rockfrag::report::write_report(&out)?;
            eprintln!("wrote {}", path.display());
        }
        Command::Show { table } => {
            let t = rockfrag_outputs::read_table(&table)?;
            out!("{}", rockfrag_outputs::to_csv(&t))?;
        }
        Command::Plot { file, out } => {
            let written = rockfrag::plot_command::plot_file(&file, out)?;
            outln!("plot -> {}", written.display())?;
        }
        Command::Bench { repeats, fibre_only, no_reference, sharding, study, wall_records } => {
            outln!("rockfrag bench on {} thread(s)", rayon::current_num_threads())?;
            if study {
                out!("{}", rockfrag::bench_study::bench_study(wall_records, rayon::current_num_threads())?)?;
                return Ok(());
            }
            if let Some(n) = sharding {
                out!("{}", rockfrag::bench_sharding::bench_sharding(n)?)?;
                return Ok(());
            }
            if !fibre_only {
                for b in rockfrag::bench::bench(repeats)? {
                    outln!("{:<75} median {:>9.3} ms  min {:>9.3} ms  ({} units)", b.name, b.median.as_secs_f64() * 1e3, b.min.as_secs_f64() * 1e3, b.units)?;
                }
            }
            out!("{}", rockfrag::bench::bench_fibre_walls(repeats, !no_reference)?)?;
        }
    }
    Ok(())
}

fn simulate_fibre(case: &rockfrag::simulate::FibreCase, out: Option<PathBuf>, history: Option<PathBuf>) -> anyhow::Result<()> {
    let history = history.or_else(|| case.history.clone());
    let (result, hist) = case.run(history.is_some());
    out!("{}", rockfrag::simulate::fibre_summary_text(&result))?;
    if let (Some(path), Some(h)) = (&history, &hist) {
        rockfrag_outputs::write_table(&rockfrag::simulate::fibre_history_table(h), path)?;
        outln!("history -> {}", path.display())?;
    }
    if let Some(path) = out {
        let mut json = serde_json::to_string_pretty(&result)?;
        json.push('\n');
        rockfrag_outputs::write_atomic(&path, json.as_bytes())?;
    }
    Ok(())
}

/// Whether `e` is (caused by) writing to a closed pipe: the reader went away (`| head`), which
/// is not a failure of the command.
fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| c.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe))
}

fn main() -> ExitCode {
    // `--version` lists the code version of every stage (the inputs of the cache keys).
    let long_version: &'static str = Box::leak(rockfrag::version::long_version().into_boxed_str());
    let matches = Cli::command().long_version(long_version).get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => e.exit(),
    };
    match real_main(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
