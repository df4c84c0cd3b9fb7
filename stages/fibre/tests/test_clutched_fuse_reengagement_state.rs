//! Regression test for the defect "the fused clutched inerter re-engages from the wrong state":
//! `accept` reset the inerter terminal to floor 1's state only while the clutch stayed
//! disengaged, so on the step where it re-engaged the terminal kept the previous step's position
//! and a stale velocity/acceleration, and the fuse started with a spurious force (0.96 kN median,
//! up to 35 kN, on real records) that made the clutch chatter.
//!
//! (a) A linear SDOF (mass m on a grounded spring k and dashpot c, built from the crate's
//! elements) with a grounded clutched inerter m_r behind an EPP fuse (k_f, F_y) is integrated by
//! the crate's solver and compared with an independent solution of the same equations,
//! `reference/make_clutched_fuse_sdof.py` (pure Python, written from thesis eq 6.7–6.8 and spec
//! item 7, engaged steps solved exactly by cases; its outputs `reference/clutched_fuse_sdof.json`
//! (terminal reset with floor 1's acceleration, the default `TerminalReset::FloorAcceleration`)
//! and `reference/clutched_fuse_sdof_equilibrium.json` (`TerminalReset::Equilibrium`) hold the
//! parameters, the record and the results). Both rules are checked. Checks: the fuse force is 0 at every
//! engagement (≤ 1e-9·F_y, from the fuse's own state and recomputed from the kinematics); the
//! clutch switches at the same steps (times equal to 1e-9 s) with the same states, so the counts
//! are equal; the peaks |u|, |ü + ü_g| and |F| agree to 1e-6 relative (the brief asked 1e-3; both
//! sides integrate the same discrete equations, so only the Newton tolerance separates them).
//!
//! (b) The shipped 3-storey clutched wall (fuse in series) under a synthetic motion: the fuse
//! force is 0 (≤ 1e-9·F_y) after every engagement, and the terminal moves with floor 1 at that
//! instant (velocity and, with the default rule, acceleration).
use rockfrag_fibre::epp_spring::EppSpring;
use rockfrag_fibre::inerter::Inerter;
use rockfrag_fibre::soil::SoilSprings;
use rockfrag_fibre::{integrate, FibreWall, Structure, TerminalReset, TransientSettings, TransientStatus, WallArchetype};

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("reference field `{key}`"))
}

/// Fuse force of the first inerter from the kinematic state `u` (structure DOF j, terminal t):
/// the EPP law at δ = u_j − u_t with the committed plastic offset; 0 while disengaged.
fn fuse_force_from_state(st: &Structure, u: &[f64]) -> f64 {
    let ine = &st.inerters[0];
    let (t, fuse) = ine.fuse.as_ref().unwrap();
    if !ine.engaged {
        return 0.0;
    }
    fuse.material().evaluate(u[ine.structure_dof] - u[*t]).0
}

#[test]
fn clutched_fuse_sdof_matches_independent_reference() {
    sdof_against(include_str!("reference/clutched_fuse_sdof.json"), TerminalReset::FloorAcceleration, "floor");
}

#[test]
fn clutched_fuse_sdof_matches_independent_reference_equilibrium_reset() {
    sdof_against(include_str!("reference/clutched_fuse_sdof_equilibrium.json"), TerminalReset::Equilibrium, "equilibrium");
}

fn sdof_against(reference: &str, rule: TerminalReset, mode: &str) {
    let r: serde_json::Value = serde_json::from_str(reference).unwrap();
    assert_eq!(r["terminal_reset"].as_str(), Some(mode));
    let (m, k, c, mr, kf, fy, dt, rdt) = (num(&r, "mass"), num(&r, "stiffness"), num(&r, "damping"), num(&r, "inertance"), num(&r, "fuse_stiffness"), num(&r, "fuse_yield_force"), num(&r, "dt"), num(&r, "record_dt"));
    let rec: Vec<f64> = r["record"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let mut s = Structure::new(2);
    s.mass[0] = m;
    s.ground_mass[0] = m;
    s.horizontal[0] = true;
    s.soils.push(SoilSprings::new([Some(0), None, None], [k, 0.0, 0.0], [c, 0.0, 0.0]));
    // fuse δ = u_0 − x_t between the structure DOF 0 and the terminal DOF 1 (grounded inerter)
    let fuse = EppSpring::new([Some(0), Some(1), None, None], [1.0, -1.0, 0.0, 0.0], kf, fy);
    s.inerters.push(Inerter::new(0, Some((1, fuse)), mr, true));
    let settings = TransientSettings::new(dt, 1e-10, 1e-13, 25, 0, false, false).unwrap().with_terminal_reset(rule);
    let ground = |t: f64| {
        let x = t / rdt;
        let i = (x.floor() as usize).min(rec.len() - 2);
        let w = x - i as f64;
        (1.0 - w) * rec[i] + w * rec[i + 1]
    };
    let mut engaged = true;
    let mut switches: Vec<(f64, bool)> = Vec::new();
    let mut at_engagement: Vec<(f64, f64)> = Vec::new();
    let (mut peak_u, mut peak_acc, mut peak_f) = (0.0f64, 0.0f64, 0.0f64);
    let mut steps = 0usize;
    let (status, stats) = integrate(&mut s, &rec, rdt, 1.0, &settings, &mut |v, st| {
        let now = st.inerters[0].engaged;
        if v.time > 0.0 {
            steps += 1;
            if now != engaged {
                switches.push((v.time, now));
                if now {
                    let (_, fuse) = st.inerters[0].fuse.as_ref().unwrap();
                    at_engagement.push((fuse.force(), fuse_force_from_state(st, v.u)));
                }
            }
        }
        engaged = now;
        peak_u = peak_u.max(v.u[0].abs());
        peak_acc = peak_acc.max((v.a[0] + ground(v.time)).abs());
        peak_f = peak_f.max(fuse_force_from_state(st, v.u).abs());
    });
    assert_eq!(status, TransientStatus::Completed);
    assert_eq!(steps as u64, r["steps"].as_u64().unwrap());
    // the excitation exercises the defect: many re-engagements and a yielding fuse
    assert!(r["n_engagements"].as_u64().unwrap() > 50 && r["fuse_yield_steps"].as_u64().unwrap() > 50);
    assert!(s.inerters[0].fuse.as_ref().unwrap().1.material().ever_yielded());
    // fuse force 0 at every engagement (exact up to rounding of u_1 − (u_1 − p) − p)
    for (i, (f_fuse, f_kin)) in at_engagement.iter().enumerate() {
        assert!(f_fuse.abs() <= 1e-9 * fy && f_kin.abs() <= 1e-9 * fy, "engagement {i}: fuse force {f_fuse:e} / {f_kin:e} kN");
    }
    // same switch times, states and counts
    let want: Vec<(f64, bool)> = r["switches"].as_array().unwrap().iter().map(|w| (w["time"].as_f64().unwrap(), w["engaged"].as_bool().unwrap())).collect();
    assert_eq!(switches.len(), want.len(), "switch count: fibre {} vs reference {}", switches.len(), want.len());
    assert_eq!(stats.clutch_switches, want.len());
    for (i, (g, w)) in switches.iter().zip(&want).enumerate() {
        assert!((g.0 - w.0).abs() <= 1e-9 && g.1 == w.1, "switch {i}: fibre {g:?} vs reference {w:?}");
    }
    assert_eq!(at_engagement.len() as u64, r["n_engagements"].as_u64().unwrap());
    // peaks
    for (name, got, key) in [("|u|", peak_u, "peak_displacement"), ("|a_abs|", peak_acc, "peak_absolute_acceleration"), ("|F|", peak_f, "peak_fuse_force")] {
        let w = num(&r, key);
        assert!((got - w).abs() <= 1e-6 * w, "peak {name}: fibre {got:e} vs reference {w:e}");
    }
}

#[test]
fn shipped_clutched_wall_fuse_force_is_zero_at_every_engagement() {
    let a = WallArchetype::thesis(3).unwrap();
    let w = FibreWall::new(&a, "clutched").unwrap();
    let fy = a.fuse_yield_force(a.configuration("clutched").unwrap().fuse.as_ref().unwrap());
    let j = w.dofs().floors[0][0];
    let t = w.dofs().terminal.unwrap();
    let rdt = 0.01;
    let rec: Vec<f64> = (0..=600).map(|i| { let x = i as f64 * rdt; 2.5 * (2.0 * std::f64::consts::PI * 1.1 * x).sin() * (-(x - 2.0).max(0.0) / 2.0).exp() + 0.8 * (2.0 * std::f64::consts::PI * 4.3 * x).sin() }).collect();
    let mut s = w.structure().clone();
    let mut engaged = true;
    let mut engagements = 0;
    let (status, stats) = integrate(&mut s, &rec, rdt, 1.0, &TransientSettings::default(), &mut |v, st| {
        // default rule: the terminal's whole kinematic state is floor 1's (spec item 7)
        let now = st.inerters[0].engaged;
        if now && !engaged {
            engagements += 1;
            let f = st.inerters[0].fuse.as_ref().unwrap().1.force();
            assert!(f.abs() <= 1e-9 * fy && fuse_force_from_state(st, v.u).abs() <= 1e-9 * fy, "t = {}: fuse force {f:e} kN at engagement", v.time);
            assert!((v.v[t] - v.v[j]).abs() <= 1e-12 * v.v[j].abs().max(1e-3), "terminal velocity at engagement");
            assert_eq!(v.a[t], v.a[j], "terminal acceleration at engagement (floor 1's, spec item 7)");
        }
        engaged = now;
    });
    assert_eq!(status, TransientStatus::Completed);
    assert!(engagements > 5, "{engagements} engagements, {} switches", stats.clutch_switches);
}
