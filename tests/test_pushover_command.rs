//! `rockfrag pushover`: the CLI curve is the library's `rockfrag_fibre::pushover` /
//! `push_pull` result, written with units, and reaches the spec's reference moment; push-pull
//! summaries (per cycle: moments at that cycle's peaks, the monotonic moment, Jacobsen ξ) are
//! defined for every wall and the JSON output carries the printed values.
//!
//! References and tolerances:
//! * second method (the library call with the same arguments): base moment at +1.2 % equal to
//!   1e-12 relative (Parquet and the shortest round-trip CSV text carry f64 exactly);
//! * shared/spec/README.md "Reference behaviour" (a second implementation of the same model):
//!   pt_clt_3, bare, +1.2 % roof drift, base overturning moment Σ F_i h_i ≈ 919 kN·m, within 3 %;
//! * Jacobsen ξ of the push-pull loop: the library's `jacobsen_damping` on the same loop, to the
//!   printed precision (5e-5);
//! * closed forms of the cycle-loop extraction + eq 7.11 on synthetic loops sampled at their
//!   corners: elastic–perfectly-plastic ξ = (2/π)(1 − 1/μ) and a flag (bilinear elastic + EPP in
//!   parallel) ξ = 4 F_d (Δ − Δ_y)/(2π F_max Δ), 1e-12, whatever the sign of a 1e-21 first drift;
//! * the JSON equals the printed values to the printed decimals (half a unit of the last digit);
//! * regression (issue 10): ξ was "n/a" for pt_clt_6 and pt_clt_9 (first drift +2e-21);
//! * a bad archetype path: non-zero exit naming the file, no output file (behaviour).
mod common;
use common::*;
use rockfrag_fibre::{jacobsen_damping, push_pull, pushover, FibreWall, LoadPattern, PushoverResult, PushoverStatus, PushoverStep, WallArchetype};

fn library_wall() -> FibreWall {
    FibreWall::new(&WallArchetype::thesis(3).unwrap(), "bare").unwrap()
}

#[test]
fn monotonic_curve_matches_the_library_and_the_reference_moment() {
    let tmp = tempfile::tempdir().unwrap();
    let parquet = tmp.path().join("curve.parquet");
    let o = rockfrag(&["pushover", "--archetype", "pt_clt_3", "--drift", "0.012", "--steps", "60", "--out", parquet.to_str().unwrap()]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("T1 with soil") && stdout.contains("T1 fixed base") && stdout.contains("base moment"), "{stdout}");

    let lib = pushover(&library_wall(), LoadPattern::InvertedTriangular, 0.012, 60).unwrap();
    let t = rockfrag_outputs::read_table(&parquet).unwrap();
    assert_eq!(t.num_rows(), lib.steps.len());
    for c in &t.columns {
        if matches!(c.data, rockfrag_outputs::ColumnData::F64(_)) {
            assert!(!c.unit.is_empty(), "float column {} has no unit", c.name);
        }
    }
    assert_eq!(t.column("base_moment_kn_m").unwrap().unit, "kN m");
    assert_eq!(t.column("base_shear_kn").unwrap().unit, "kN");
    let drifts = floats(&t, "roof_drift");
    let moments = floats(&t, "base_moment_kn_m");
    let i = drifts.iter().position(|d| (d - 0.012).abs() < 1e-12).expect("a step at +1.2 %");
    let m_lib = lib.steps[i].base_moment_kn_m;
    let m_cli = moments[i];
    assert!((m_cli - m_lib).abs() <= 1e-12 * m_lib.abs(), "CLI {m_cli} vs library {m_lib}");
    println!("pt_clt_3 bare, +1.2 %: M = {m_cli:.3} kN m (reference 919)");
    assert!((m_cli - 919.0).abs() <= 0.03 * 919.0, "M = {m_cli} vs 919 kN m");
    for (name, lib_values) in [("base_shear_kn", lib.base_shears()), ("roof_drift", lib.roof_drifts())] {
        assert_eq!(floats(&t, name), lib_values, "{name}");
    }

    // the same curve as CSV: header row, units row, then the same numbers
    let csv = tmp.path().join("curve.csv");
    let o = rockfrag(&["pushover", "--archetype", "pt_clt_3", "--out", csv.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert!(lines.next().unwrap().starts_with("#unit,"));
    let col = header.iter().position(|h| *h == "base_moment_kn_m").unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), lib.steps.len());
    let m_csv: f64 = rows[i][col].parse().unwrap();
    assert!((m_csv - m_lib).abs() <= 1e-12 * m_lib.abs(), "CSV {m_csv} vs library {m_lib}");
}

#[test]
fn push_pull_reports_the_library_jacobsen_damping() {
    let o = rockfrag(&["pushover", "--archetype", "pt_clt_3", "--cycles", "0.012", "--steps", "40"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    let lib = push_pull(&library_wall(), LoadPattern::InvertedTriangular, &[0.012], 40).unwrap();
    // one amplitude: the last full cycle is the whole loop 0 → +a → −a → 0
    let xi_lib = jacobsen_damping(&lib.roof_drifts(), &lib.base_shears());
    let line = stdout.lines().find(|l| l.contains("Jacobsen xi_eq (eq 7.11, last cycle")).expect("Jacobsen line");
    let xi_cli: f64 = line.split_whitespace().last().unwrap().parse().unwrap();
    println!("push-pull ±1.2 %: Jacobsen xi CLI {xi_cli} vs library {xi_lib:.6}");
    assert!((xi_cli - xi_lib).abs() <= 5e-5, "{xi_cli} vs {xi_lib}");
    assert!(xi_lib > 0.0);
}

#[test]
fn a_bad_archetype_path_fails_naming_the_file_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("curve.csv");
    let missing = tmp.path().join("no_such_wall.toml");
    let o = rockfrag(&["pushover", "--archetype", missing.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("no_such_wall.toml"), "{stderr}");
    assert!(!out.exists());

    // an existing file with an invalid field: the file and the field are named
    let bad = tmp.path().join("bad_wall.toml");
    let text_ok = toml::to_string(&WallArchetype::thesis(3).unwrap()).unwrap();
    std::fs::write(&bad, text_ok.replace("wall_length_m = 2.5", "wall_length_m = -2.5")).unwrap();
    let o = rockfrag(&["pushover", "--archetype", bad.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("bad_wall.toml") && stderr.contains("geometry.wall_length_m"), "{stderr}");
    assert!(!out.exists());
}

fn synthetic(drifts: &[f64], forces: &[f64]) -> PushoverResult {
    let steps = drifts
        .iter()
        .zip(forces)
        .map(|(&d, &f)| PushoverStep { roof_drift: d, base_shear_kn: f, base_moment_kn_m: 10.0 * f, section_moment_kn_m: 0.0, base_rotation_rad: 0.0, tendon_force_kn: 0.0, uplift: false })
        .collect();
    PushoverResult { pattern: LoadPattern::InvertedTriangular, steps, status: PushoverStatus::Completed }
}

/// Drift path 0 → a → −a → a → −a → 0 in steps of h (a multiple of h), forces of an EPP spring
/// (stiffness k, yield fy) plus a bilinear elastic spring (k1 to d1, then k2), sampled exactly.
fn two_cycles(a: f64, h: f64, k: f64, fy: f64, k1: f64, d1: f64, k2: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (a / h).round() as i64;
    let mut path = vec![0i64];
    for target in [n, -n, n, -n, 0] {
        let last = *path.last().unwrap();
        let dir = if target > last { 1 } else { -1 };
        let mut x = last;
        while x != target {
            x += dir;
            path.push(x);
        }
    }
    let mut plastic = 0.0f64;
    let mut drifts = Vec::new();
    let mut forces = Vec::new();
    for x in path {
        let d = x as f64 * h;
        let mut f = k * (d - plastic);
        if f > fy {
            plastic = d - fy / k;
            f = fy;
        } else if f < -fy {
            plastic = d + fy / k;
            f = -fy;
        }
        let e = if d.abs() <= d1 { k1 * d } else { d.signum() * (k1 * d1 + k2 * (d.abs() - d1)) };
        drifts.push(d);
        forces.push(f + e);
    }
    (drifts, forces)
}

#[test]
fn cycle_loop_damping_matches_closed_forms_for_epp_and_flag_loops() {
    // EPP alone: k = 5, F_y = 1 → Δ_y = 0.2; a = 1 → μ = 5, ξ = (2/π)(1 − 1/5)
    let (a, h) = (1.0, 0.05);
    let (d, f) = two_cycles(a, h, 5.0, 1.0, 0.0, 0.3, 0.0);
    for first in [2e-21, -2e-21, 0.0] {
        let mut d0 = d.clone();
        d0[0] = first;
        let r = synthetic(&d0, &f);
        let (ld, lf) = rockfrag::pushover::cycle_loop(&r, &[a, a], 1).expect("second cycle");
        let xi = jacobsen_damping(&ld, &lf);
        let exact = 2.0 / std::f64::consts::PI * (1.0 - 0.2);
        assert!((xi - exact).abs() < 1e-12, "first drift {first}: {xi} vs {exact}");
        assert!(rockfrag::pushover::cycle_loop(&r, &[a, a], 0).is_some());
    }
    // flag: bilinear elastic k1 = 20 to 0.3, k2 = 1 beyond, plus the EPP: F_max = 20·0.3 + 0.7 + 1
    let (d, f) = two_cycles(a, h, 5.0, 1.0, 20.0, 0.3, 1.0);
    let r = synthetic(&d, &f);
    let (ld, lf) = rockfrag::pushover::cycle_loop(&r, &[a, a], 1).unwrap();
    let fmax = 20.0 * 0.3 + 1.0 * 0.7 + 1.0;
    let exact = 4.0 * 1.0 * (1.0 - 0.2) / (2.0 * std::f64::consts::PI * fmax * 1.0);
    let xi = jacobsen_damping(&ld, &lf);
    println!("flag loop: ξ = {xi:.12} (closed form {exact:.12})");
    assert!((xi - exact).abs() < 1e-12, "{xi} vs {exact}");
}

fn num(token: &str) -> Option<f64> {
    token.parse().ok()
}

#[test]
fn push_pull_damping_is_defined_for_every_wall_and_the_json_equals_the_printed_values() {
    let tmp = tempfile::tempdir().unwrap();
    for n in [3, 6, 9] {
        let json_path = tmp.path().join(format!("curve_{n}.json"));
        let arch = format!("pt_clt_{n}");
        let o = rockfrag(&["pushover", "--archetype", &arch, "--cycles", "0.006,0.012", "--steps", "24", "--out", json_path.to_str().unwrap()]);
        let (stdout, stderr) = text(&o);
        assert!(o.status.success(), "{stdout}\n{stderr}");
        println!("{stdout}");
        let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
        let close = |printed: f64, value: &serde_json::Value, decimals: i32| {
            let v = value.as_f64().unwrap_or_else(|| panic!("{n}: not a number: {value}"));
            assert!((printed - v).abs() <= 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9), "{n}: printed {printed} vs json {v}");
        };
        // periods
        for (label, key) in [("T1 with soil", "period_soil_s"), ("T1 fixed base", "period_fixed_base_s")] {
            let line = stdout.lines().find(|l| l.contains(label)).unwrap();
            let printed = num(line.split_whitespace().rev().nth(1).unwrap()).unwrap();
            close(printed, &j[key], 4);
        }
        // per-cycle rows: cycle, amplitude, M(+a), M(-a), V(+a), M monotonic, xi
        let rows: Vec<Vec<f64>> = stdout
            .lines()
            .map(|l| l.split_whitespace().map(num).collect::<Option<Vec<f64>>>())
            .filter_map(|r| r.filter(|r| r.len() == 7))
            .collect();
        assert_eq!(rows.len(), 2, "{n}: {stdout}");
        let cycles = j["cycles"].as_array().unwrap();
        for (row, c) in rows.iter().zip(cycles) {
            assert_eq!(row[0], c["cycle"].as_f64().unwrap());
            close(row[1], &c["amplitude"], 4);
            close(row[2], &c["at_positive"]["base_moment_kn_m"], 1);
            close(row[3], &c["at_negative"]["base_moment_kn_m"], 1);
            close(row[4], &c["at_positive"]["base_shear_kn"], 1);
            close(row[5], &c["monotonic_moment_kn_m"], 1);
            close(row[6], &c["jacobsen_damping"], 4);
            let xi = c["jacobsen_damping"].as_f64().unwrap();
            assert!(xi > 0.0 && xi < 2.0 / std::f64::consts::PI, "{n}: ξ = {xi}");
        }
        // the last-cycle line (regression: was "n/a" for 6 and 9 storeys)
        let line = stdout.lines().find(|l| l.contains("Jacobsen xi_eq (eq 7.11, last cycle")).unwrap();
        close(num(line.split_whitespace().last().unwrap()).expect("ξ defined"), &cycles[1]["jacobsen_damping"], 4);
        // the monotonic moment is a separate monotonic pushover (library, same step count)
        let wall = FibreWall::new(&WallArchetype::thesis(n).unwrap(), "bare").unwrap();
        let mono = pushover(&wall, LoadPattern::InvertedTriangular, 0.012, 24).unwrap();
        let m = mono.steps.last().unwrap().base_moment_kn_m;
        assert!((cycles[1]["monotonic_moment_kn_m"].as_f64().unwrap() / m - 1.0).abs() < 1e-12);
        // the curve is the library's push-pull
        let lib = push_pull(&wall, LoadPattern::InvertedTriangular, &[0.006, 0.012], 24).unwrap();
        let curve: Vec<f64> = j["curve"]["base_shear_kn"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        assert_eq!(curve, lib.base_shears());
        assert_eq!(j["analysis"], "push-pull");
    }
}
