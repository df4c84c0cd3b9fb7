//! Thesis study 4 (Ch. 5 §5.5, Fig 5.15): the `flexible_sweeps` stage.
//!
//! 1. Plumbing: every row of `flexible_responses.parquet` equals `rockfrag simulate` of the same
//!    case (model, record, solver tolerances), bit for bit; the table carries units; a listed
//!    RSN without a selected component is reported, not an error; a rerun does nothing; one plot
//!    per record. Reference: the `simulate` command (exact equality; the physics is verified in
//!    stages/rocking/tests).
//! 2. Limit case: as ω_n/p → ∞ the bare flexible oscillator is the rigid point-mass block
//!    (`RigidBlock` of R = 3R₀/4, velocity restitution cos²α for VVEL;
//!    stages/rocking/tests/test_flexible_rigid_limit.rs, which observes second-order convergence
//!    ∝ (p/ω_n)², 1.67e-3 at ω_n/p = 100 under a sine pulse). Here the stage's `run_one` under that
//!    test's pulse written as a PEER record, with that test's α, p and ξ_fc = ξ_up = 0.05 (the
//!    column mode must decay): tolerance stated at the assertion. Under the real records the limit
//!    is not a usable check: their content up to the Nyquist frequency (100 Hz) resonates with
//!    ω_n of a few hundred rad/s, and the many impacts make the rocking tail chaotic (Rinaldi 228°,
//!    p = 1 rad/s, α = 0.15: 4-27 % apart at ω_n/p = 100-400, the rigid block overturning at 17 s).
mod common;
use common::*;
use std::path::Path;

const RECORD: &str = "RSN1063_NORTHR_RRS228.AT2";

fn study_text(records: &Path, sweep: &str) -> String {
    format!(
        "[study]\nname = \"flexible\"\nrecords = [{:?}]\n\n[selection]\nthesis_set_only = true\ncomponents = \"horizontal\"\n\n{sweep}",
        records.display().to_string()
    )
}

const SWEEP: &str = r#"[[flexible_sweeps]]
name = "t51"
model = { type = "flexible_oscillator", alpha_rad = 0.15, frequency_parameter_rad_s = 1.0, damping = 0.02, uplifted_damping = 0.0, impact_model = "vvel" }
omega_n_over_p = [5.0, 20.0]
configurations = [
  { name = "bare" },
  { name = "clutched_s0p5", inerter = "clutched", sigma = 0.5 },
]
rsn = [1063, 529]
"#;

#[test]
fn stage_rows_equal_rockfrag_simulate_of_the_same_case() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("records");
    std::fs::create_dir_all(&records).unwrap();
    let record_file = records.join(format!("{RECORD}.gz"));
    std::fs::copy(shipped().join(format!("{RECORD}.gz")), &record_file).unwrap();
    // The stage's excitation: the record, one appended sample of 0 (the ramp to still ground),
    // then still ground to (n − 1)·dt + 10 s. For `simulate` the same samples are a PEER file
    // made from the record's own text (NPTS + 1 and a last value `.0000000E+00`), so that both
    // read bit-identical samples.
    let original = shipped_text(RECORD);
    let rec = rockfrag_records::read_file(&record_file).unwrap();
    let n = rec.values.len();
    let mut lines: Vec<String> = original.lines().map(str::to_owned).collect();
    assert!(lines[3].contains(&n.to_string()));
    lines[3] = lines[3].replacen(&n.to_string(), &(n + 1).to_string(), 1);
    lines.push("   .0000000E+00".to_owned());
    let case_record = tmp.path().join(format!("ramped_{RECORD}"));
    std::fs::write(&case_record, lines.join("\n") + "\n").unwrap();
    let study = tmp.path().join("study.toml");
    std::fs::write(&study, study_text(&records, SWEEP)).unwrap();
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));

    let t = table(&out, "flexible_responses");
    assert_eq!(t.num_rows(), 4, "2 configurations x 2 omega_n x 1 record component");
    assert_eq!(t.column("natural_frequency_rad_s").unwrap().unit, "rad/s");
    assert_eq!(t.column("peak_abs_acceleration_g").unwrap().unit, "g");
    assert_eq!(strings(&t, "record_id"), vec![RECORD.trim_end_matches(".AT2"); 4]);
    let (configurations, wn) = (strings(&t, "configuration"), floats(&t, "natural_frequency_rad_s"));
    let (inerter, sigma) = (strings(&t, "inerter"), floats(&t, "sigma"));
    let (theta, u, drift, acc, force) = (floats(&t, "peak_rotation_rad"), floats(&t, "peak_deformation_m"), floats(&t, "peak_drift"), floats(&t, "peak_abs_acceleration_g"), floats(&t, "peak_inerter_force_n_per_kg"));
    let (impacts, steps, uplifted, overturned) = (floats(&t, "impacts"), floats(&t, "steps"), bools(&t, "uplifted"), bools(&t, "overturned"));
    assert_eq!(wn, [5.0, 20.0, 5.0, 20.0]);
    let rtol = 1e-9f64;
    // the run lasts the record plus the default 10 s of still ground (same f64 arithmetic)
    let duration = (n - 1) as f64 * rec.dt + rockfrag::stages::flexible_sweeps_stage::DEFAULT_FREE_ROCKING_S;
    for k in 0..t.num_rows() {
        let inerter_lines = if inerter[k] == "none" { String::new() } else { format!("inerter = {:?}\nsigma = {:?}\n", inerter[k], sigma[k]) };
        let case = format!(
            "[model]\ntype = \"flexible_oscillator\"\nalpha_rad = 0.15\nfrequency_parameter_rad_s = 1.0\nnatural_frequency_rad_s = {:?}\ndamping = 0.02\nuplifted_damping = 0.0\nimpact_model = \"vvel\"\n{inerter_lines}\n[excitation]\ntype = \"record\"\nfile = {:?}\nduration_s = {:?}\n\n[solver]\nrtol = {:?}\natol = {:?}\n",
            wn[k],
            case_record.display().to_string(),
            duration,
            rtol,
            rtol * 1e-3
        );
        let case_path = tmp.path().join(format!("case{k}.toml"));
        std::fs::write(&case_path, case).unwrap();
        let json = tmp.path().join(format!("case{k}.json"));
        let o = rockfrag(&["simulate", case_path.to_str().unwrap(), "--out", json.to_str().unwrap()]);
        assert!(o.status.success(), "{:?}", text(&o));
        let got: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        let id = format!("{} omega_n = {}", configurations[k], wn[k]);
        // exact: the same library call on the same samples
        assert_eq!(got["peak_rotation_rad"].as_f64().unwrap(), theta[k], "{id}");
        assert_eq!(got["peak_deformation_m"].as_f64().unwrap(), u[k], "{id}");
        assert_eq!(got["peak_drift"].as_f64().unwrap(), drift[k], "{id}");
        assert_eq!(got["peak_abs_acceleration_g"].as_f64().unwrap(), acc[k], "{id}");
        assert_eq!(got["peak_inerter_force_n"].as_f64().unwrap(), force[k], "{id}");
        assert_eq!(got["impacts"].as_u64().unwrap() as f64, impacts[k], "{id}");
        assert_eq!(got["response"]["stats"]["steps"].as_u64().unwrap() as f64, steps[k], "{id}");
        assert_eq!(got["uplifted"].as_bool().unwrap(), uplifted[k], "{id}");
        assert_eq!(got["overturned"].as_bool().unwrap(), overturned[k], "{id}");
        eprintln!("{id}: theta/alpha {:.4}, u {:.4} m, steps {}", theta[k] / 0.15, u[k], steps[k]);
    }
    // the Rinaldi record rocks this wall (thesis Fig 5.17: omega_n = 20 rad/s uplifts)
    assert!(uplifted.iter().all(|&x| x));

    // one plot per record component, SVG and PNG
    for ext in ["svg", "png"] {
        let p = out.join("plots").join(format!("flexible_t51_{}.{ext}", RECORD.trim_end_matches(".AT2")));
        assert!(p.is_file(), "{}", p.display());
    }
    // the summary section names the missing Table 5.1 record (RSN 529) and every run group
    let s = rockfrag::study::Study::load(&study).unwrap();
    let mut md = String::new();
    rockfrag::stages::flexible_sweeps_stage::summary_section(&s.flexible_sweeps, &out, &mut md).unwrap();
    assert!(md.contains("RSN 529"), "{md}");
    assert_eq!(md.matches(&format!("| {} |", RECORD.trim_end_matches(".AT2"))).count(), 2, "{md}");

    // a rerun does no work
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let (stdout, _) = text(&o);
    assert!(o.status.success() && stdout.contains("flexible_sweeps fresh"), "{stdout}");
}

#[test]
fn large_omega_n_reproduces_the_rigid_block() {
    use rockfrag_rocking::{simulate, BlockRestitution, InitialState, Model, RestitutionConvention, RigidBlock, RigidBlockParameters, SampledMotion, SolverSettings, GRAVITY};
    // The excitation of stages/rocking/tests/test_flexible_rigid_limit.rs — one sine pulse
    // ω_g = 4p, a_g = 1.5·g·tanα, then free rocking to 4 s — written as a PEER record (dt = 1 ms,
    // values in g as 8-digit E-format), so that it goes through the reader and the stage's
    // `run_one` like any record; the rigid block runs on the same samples.
    let (alpha, p) = (0.2f64, 2.0f64);
    let (omega_g, amp_g, dt) = (4.0 * p, 1.5 * alpha.tan(), 0.001);
    let n = (4.0 / dt) as usize + 1;
    let pulse_end = 2.0 * std::f64::consts::PI / omega_g;
    let values: Vec<String> = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            let a = if t <= pulse_end { amp_g * (omega_g * t).sin() } else { 0.0 };
            format!("{a:15.7E}")
        })
        .collect();
    let text = format!(
        "PEER NGA STRONG MOTION DATABASE RECORD\nSine pulse, 1/1/2000, test, 0\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS= {n}, DT= {dt} SEC\n{}\n",
        values.chunks(5).map(|c| c.concat()).collect::<Vec<_>>().join("\n")
    );
    let record = rockfrag_records::parse_str(Path::new("SINE_PULSE.AT2"), &text).unwrap();
    assert_eq!(record.values.len(), n);
    let sweep = r#"[[flexible_sweeps]]
name = "limit"
model = { type = "flexible_oscillator", alpha_rad = 0.2, frequency_parameter_rad_s = 2.0, damping = 0.05, uplifted_damping = 0.05 }
omega_n_over_p = [100.0, 1000.0]
free_rocking_s = 0.0
"#;
    let study = rockfrag::study::Study::parse("<test>", &study_text(&shipped(), sweep), Path::new(".")).unwrap();
    let sweep = &study.flexible_sweeps[0];
    let block = RigidBlock::new(
        RigidBlockParameters::new(alpha, 0.75 * GRAVITY / (p * p))
            .with_restitution(BlockRestitution::Coefficient(alpha.cos().powi(2)), RestitutionConvention::VelocityRatio),
    )
    .unwrap();
    let settings = SolverSettings::with_tolerances(sweep.rtol, sweep.rtol * 1e-3).unwrap();
    let motion = SampledMotion::new(record.values.clone(), record.dt, 1.0).unwrap();
    let rigid = simulate(&Model::from(block), &motion, &InitialState::at_rest(), &settings, false).response;
    assert!(rigid.uplifted && !rigid.overturned, "{rigid:?}");
    let mut errors = Vec::new();
    for &ratio in &sweep.omega_n_over_p {
        let row = rockfrag::stages::flexible_sweeps_stage::run_one(sweep, &sweep.configurations[0], ratio, &record).unwrap();
        assert_eq!(row.status, "completed", "{row:?}");
        let e = (row.peak_rotation_rad - rigid.peak_rotation_rad).abs() / rigid.peak_rotation_rad;
        eprintln!(
            "omega_n/p = {ratio}: theta_max {:.8e} vs rigid {:.8e} (rel {e:.2e}); impacts {} vs {}; steps {}",
            row.peak_rotation_rad, rigid.peak_rotation_rad, row.impacts, rigid.impacts, row.steps
        );
        errors.push(e);
    }
    // Tolerance: that of test_flexible_rigid_limit.rs at the same ω_n/p (observed here 1.67e-3
    // and 2.55e-5, as there): < 3e-3 at 100, < 5e-5 at 1000, and second-order convergence (a
    // decade reduces the error by more than 50×).
    assert!(errors[0] < 3e-3 && errors[1] < 5e-5, "{errors:?}");
    assert!(errors[1] < errors[0] / 50.0, "{errors:?}");
}

#[test]
fn regression_oscillator_still_toppling_when_the_record_ends_is_overturned() {
    // Defect: runs stopped at the record's last sample, so an oscillator leaning far beyond α and
    // still rising then was reported as a safe rocking run (Parachute Test Site 225°, p = 1 rad/s,
    // α = 0.15, ξ = 0.02, ω_n/p = 2·25^(2/14): θ_max = 1.368 rad ≈ 9.1α at t = 22.34 s, the end of
    // the record). With the default 10 s of still ground it overturns (|θ| = π/2) at 22.50 s.
    // Reference: the same case through `rockfrag simulate` without and with `duration_s`
    // (status completed / overturned); exact flags, θ to 1e-3 rad.
    let sweep = |free: &str| {
        format!(
            "[[flexible_sweeps]]\nname = \"pts\"\nmodel = {{ type = \"flexible_oscillator\", alpha_rad = 0.15, frequency_parameter_rad_s = 1.0, damping = 0.02 }}\nomega_n_over_p = {{ min = 2.0, max = 50.0, count = 15 }}\n{free}"
        )
    };
    let record = rockfrag_records::read_file(&shipped().join("RSN723_SUPER.B_B-PTS225.AT2.gz")).unwrap();
    for (free, overturned) in [("free_rocking_s = 0.0\n", false), ("", true)] {
        let study = rockfrag::study::Study::parse("<test>", &study_text(&shipped(), &sweep(free)), Path::new(".")).unwrap();
        let s = &study.flexible_sweeps[0];
        let ratio = s.omega_n_over_p[2];
        assert!((ratio - 3.1676).abs() < 1e-4);
        let row = rockfrag::stages::flexible_sweeps_stage::run_one(s, &s.configurations[0], ratio, &record).unwrap();
        assert_eq!(row.overturned, overturned, "{free:?}: {row:?}");
        if !overturned {
            assert!((row.peak_rotation_rad - 1.368).abs() < 1e-3, "{row:?}");
        }
    }
}

#[test]
fn regression_clutched_run_completes_through_the_end_of_the_record() {
    // Defect: the still ground after a record started with a jump of ü_g (the record's last
    // sample to 0); the clutched oscillator then stopped with `step_size_underflow` exactly at the
    // record's end (Lucerne 260°, σ = 0.5 clutched, ω_n/p = 2·25^(5/14) = 6.31: "step size
    // underflow at t = 48.120000 s"; 5 of the default study's 120 clutched runs). The stage now
    // ramps ü_g to 0 over one time step. Reference: the status (exact).
    let sweep = "[[flexible_sweeps]]\nname = \"lcn\"\nmodel = { type = \"flexible_oscillator\", alpha_rad = 0.15, frequency_parameter_rad_s = 1.0, damping = 0.02 }\nomega_n_over_p = { min = 2.0, max = 50.0, count = 15 }\nconfigurations = [{ name = \"clutched_s0p5\", inerter = \"clutched\", sigma = 0.5 }]\n";
    let study = rockfrag::study::Study::parse("<test>", &study_text(&shipped(), sweep), Path::new(".")).unwrap();
    let s = &study.flexible_sweeps[0];
    let record = rockfrag_records::read_file(&shipped().join("RSN879_LANDERS_LCN260.AT2.gz")).unwrap();
    let ratio = s.omega_n_over_p[5];
    assert!((ratio - 6.3139).abs() < 1e-4);
    let row = rockfrag::stages::flexible_sweeps_stage::run_one(s, &s.configurations[0], ratio, &record).unwrap();
    assert_eq!(row.status, "completed", "{row:?}");
    assert!(!row.overturned);
}
