//! Thesis buildings: the design against Tables 7.2, 7.3 and 7.5–7.11.
//!
//! Comparison values are thesis numbers (source table in each comment); 5 % tolerance wherever
//! the thesis is self-consistent. The entries where it is not (or where it rests on data it does
//! not give) are listed here with the arithmetic, and asserted against independently derived
//! values instead:
//!
//! 1. **Table 7.2 H_e, m_e, Δ_d** use equal 99 kN floors, not Table 7.1's 93.6 kN roof: with
//!    k_el = 0.24/0.26/0.26 (Table 7.7) eq 7.1–7.3 give H_e = 7.111/13.260/19.390 m with 99 kN
//!    everywhere (table: 7.11/13.26/19.38) but 7.056/13.180/19.301 m with the 93.6 kN roof
//!    (−0.8/−0.6/−0.4 %). We use Table 7.1 (within 5 % either way).
//! 2. **Table 7.2 ξ_eq** = 0.13/0.11/0.11 rests on the Fig 7.3 correction factors, not given
//!    numerically, and cannot come from one μ-dependent factor: with the thesis' own μ
//!    (Table 7.7: μ = 0.6/(k_el − 0.1) = 4.29/3.75/3.75) and λ = 1.5 (β = M_s/M_d = 0.4) the
//!    flag loop's Jacobsen ratio is (2/π)·0.4·(1 − 1/μ) = 0.195/0.187/0.187; ξ_eq − 0.02 =
//!    0.11/0.09/0.09 implies factors 0.563/0.482/0.482 (rounding intervals 0.538–0.589 and
//!    0.455–0.509 do not overlap). Our κ = 0.531 (Priestley et al. 2007 eq 3.17d, see ddbd.rs)
//!    gives 0.124/0.122/0.124: −4.5 % (asserted), +11 %, +12 % (6, 9: reported). Every entry
//!    downstream of ξ_eq for 6 and 9 storeys (V_b, M_d and its split, T_pt,0, A_s, k_el, φ_el)
//!    is asserted with ξ_eq prescribed at the Table 7.2 value; with our ξ_eq the 6/9-storey
//!    V_b = 131.6/131.2 kN (−9.2/−11.4 %) and M_d = 1733/2529 kN·m (−10.9/−12.9 %).
//! 3. **Table 7.3**: the V_b column is kN (header kN-m); 9-storey T_e = 2.05 s, m_e = 69 t,
//!    Δ_d = 0.224 m give V_b = 4π²·69/2.05²·0.224 = 145.2 kN, not 148; M_d = 2903 kN·m is
//!    148 × 19.61 m, not V_b H_e = 145.2 × 19.38 = 2814 (−3.1 %). Hence the 9-storey T_pt,0 of
//!    Table 7.5 (776 kN) belongs to M_d = 2903: from M_d = V_b H_e the full design gives 733 kN
//!    (−5.6 %); the section equations with the thesis M_d give it within 5 % (asserted).
//! 4. **Table 7.6, 9 storeys, violates the 5 % dissipater strain limit of §7.3.4.3**: at
//!    θ_imp = (1 − 0.26)·1.2 % = 0.00888 rad with c ≈ 0.30 m (equilibrium with T ≈ 840 kN,
//!    N = 221 kN, both dissipaters yielding), ε_s = (θ_imp (l_w − y_s − c) − 2Δ_a)/l'_ub =
//!    (0.00888·(3.5 − 0.6 − 0.30) − 0.002)/0.39 = 5.4 % (l'_ub ≥ 0.43 m would meet it). Our
//!    design reports the violated check (5.5 %); 3 and 6 storeys meet it (4.7–4.8 %).
//! 5. **Table 7.8**, 3 storeys, σ = 0.5: m_r = 8 t, but eq 7.43 with its own m_f = 2.33 kg gives
//!    7.6 t (m_r is per device; σ is for the pair).
use rockfrag_design::section::Reinforcement;
use rockfrag_design::{design, BuildingSpec, RockingSection};

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Thesis Table 7.2 ξ_eq (see item 2 of the module docs).
const THESIS_XI: [f64; 3] = [0.13, 0.11, 0.11];
/// Thesis Table 7.7 k_el.
const THESIS_KEL: [f64; 3] = [0.24, 0.26, 0.26];
const N: [usize; 3] = [3, 6, 9];

fn with_thesis_damping(n: usize, xi: f64) -> BuildingSpec {
    let mut s = BuildingSpec::thesis(n).unwrap();
    s.damping.prescribed = Some(xi);
    s
}

#[test]
fn table_7_2_sdof_geometry() {
    // Table 7.2: Δ_d = 0.083/0.154/0.224 m, m_e = 25/47/69 t, H_e = 7.11/13.26/19.38 m; 5 %.
    let dd = [0.083, 0.154, 0.224];
    let me = [25.0, 47.0, 69.0];
    let he = [7.11, 13.26, 19.38];
    for i in 0..3 {
        let d = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        assert!(d.convergence.converged);
        assert!(rel(d.sdof.design_displacement, dd[i]) < 0.05, "{} Δd {}", N[i], d.sdof.design_displacement);
        assert!(rel(d.sdof.effective_mass, me[i]) < 0.05, "{} me {}", N[i], d.sdof.effective_mass);
        assert!(rel(d.sdof.effective_height, he[i]) < 0.05, "{} He {}", N[i], d.sdof.effective_height);
        // item 1: equal 99 kN floors and the thesis k_el reproduce Table 7.2's H_e to 0.1 %
        let h: Vec<f64> = (1..=N[i]).map(|k| 3.0 * k as f64).collect();
        let equal = rockfrag_design::substitute_structure(&vec![99.0 / 9.81; N[i]], &h, 0.012, THESIS_KEL[i]).unwrap();
        assert!(rel(equal.effective_height, he[i]) < 0.001, "{} equal-floor He {}", N[i], equal.effective_height);
    }
}

#[test]
fn table_7_2_damping_and_table_7_7_k_el() {
    // Our ξ_eq = 0.02 + κ (2/π)(M_s/M_d)(1 − 1/μ) exactly (1e-9) with μ from eq 7.9 (first
    // dissipater yield, cantilever wall deformation, footing rotation); k_el = 0.1 + 0.6/μ
    // (1e-8). Against the thesis (item 2): 3 storeys ξ_eq within 5 % of 0.13 and k_el within 5 %
    // of Table 7.7's 0.24; for 6 and 9 storeys ξ_eq is +11/+12 % (reported), and with ξ_eq
    // prescribed at Table 7.2, k_el is within 5 % of 0.24/0.26/0.26 for all three
    // (0.235/0.256/0.250).
    for i in 0..3 {
        let d = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        let mu = d.sdof.ductility;
        let xi = 0.02 + 0.186 / 0.35 * 2.0 / std::f64::consts::PI * 0.4 * (1.0 - 1.0 / mu);
        assert!((d.sdof.equivalent_damping - xi).abs() < 1e-9);
        assert!((d.sdof.elastic_contribution - (0.1 + 0.6 / mu)).abs() < 1e-8);
        println!("{} storeys: μ {mu:.3}, k_el {:.3}, ξ_eq {:.4} (thesis {})", N[i], d.sdof.elastic_contribution, d.sdof.equivalent_damping, THESIS_XI[i]);
        if N[i] == 3 {
            assert!(rel(d.sdof.equivalent_damping, THESIS_XI[0]) < 0.05);
            assert!(rel(d.sdof.elastic_contribution, THESIS_KEL[0]) < 0.05);
        }
        let t = design(&with_thesis_damping(N[i], THESIS_XI[i])).unwrap();
        assert!(rel(t.sdof.elastic_contribution, THESIS_KEL[i]) < 0.05, "{} k_el {}", N[i], t.sdof.elastic_contribution);
        for r in &t.predimension {
            assert!((r.elastic_contribution - t.sdof.elastic_contribution).abs() < 1e-15);
        }
    }
}

#[test]
fn tables_7_2_and_7_3_forces_given_thesis_damping() {
    // With ξ_eq prescribed at the Table 7.2 values the chain eq 7.12 → 7.24 → 7.4–7.6 must
    // reproduce T_e (Table 7.2: 0.82/1.4/2.05 s), V_b and M_d (Table 7.3: 122/145/148 kN,
    // 874/1945/2903 kN·m); 5 % (item 3: the 9-storey V_b and M_d of the table are 2–3 % above
    // their own T_e, m_e, H_e — still within 5 %).
    let te = [0.82, 1.4, 2.05];
    let vb = [122.0, 145.0, 148.0];
    let md = [874.0, 1945.0, 2903.0];
    for i in 0..3 {
        let d = design(&with_thesis_damping(N[i], THESIS_XI[i])).unwrap();
        assert!(rel(d.sdof.effective_period, te[i]) < 0.05, "{} Te {}", N[i], d.sdof.effective_period);
        assert!(rel(d.forces.base_shear, vb[i]) < 0.05, "{} Vb {}", N[i], d.forces.base_shear);
        assert!(rel(d.forces.design_moment, md[i]) < 0.05, "{} Md {}", N[i], d.forces.design_moment);
        // λ split (eq 7.26–7.27), Table 7.3 M_pt+M_w = 524/1167/1742, M_s = 349/778/1161: 5 %
        let mptw = [524.0, 1167.0, 1742.0][i];
        let ms = [349.0, 778.0, 1161.0][i];
        assert!(rel(d.forces.moment_tendon_gravity, mptw) < 0.05);
        assert!(rel(d.forces.moment_dissipaters, ms) < 0.05);
        // 9-storey: Δ_d exceeds the corner displacement → eq 7.24
        assert_eq!(d.sdof.period_rule == rockfrag_design::spectrum::PeriodRule::CornerPeriod, N[i] == 9);
    }
}

#[test]
fn tables_7_2_7_3_with_our_damping() {
    // With our damping model: T_e within 5 % of Table 7.2 for all three (0.795/1.461/2.145 s);
    // V_b and M_d within 5 % for 3 storeys (126.9 kN, 895 kN·m); 6/9 storeys follow ξ_eq
    // (item 2, reported). Self-consistency, 1e-9 relative: V_b = 4π² m_e/T_e² · Δ_d and
    // M_d = Σ F_i h_i (eq 7.4–7.6).
    let te = [0.82, 1.4, 2.05];
    for i in 0..3 {
        let d = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        assert!(rel(d.sdof.effective_period, te[i]) < 0.05, "{} Te {}", N[i], d.sdof.effective_period);
        if N[i] == 3 {
            assert!(rel(d.forces.base_shear, 122.0) < 0.05);
            assert!(rel(d.forces.design_moment, 874.0) < 0.05);
        }
        println!("{} storeys, our ξ_eq: T_e {:.3} s, V_b {:.1} kN, M_d {:.1} kN m", N[i], d.sdof.effective_period, d.forces.base_shear, d.forces.design_moment);
        let ke = 4.0 * std::f64::consts::PI.powi(2) * d.sdof.effective_mass / d.sdof.effective_period.powi(2);
        assert!(rel(d.forces.base_shear, ke * d.sdof.design_displacement) < 1e-9);
        let m: f64 = d.sdof.floor_forces.iter().zip(&d.floor_heights).map(|(f, h)| f * h).sum();
        assert!(rel(d.forces.design_moment, m) < 1e-9);
    }
}

fn thesis_section(spec: &BuildingSpec, n: usize, unbonded: f64, gravity: f64) -> RockingSection {
    let wall = spec.wall.candidates[0];
    RockingSection {
        length: wall.length_m,
        thickness: wall.thickness_m,
        timber_modulus: 11e6,
        timber_yield_stress: 30e3,
        tendon_modulus: 190e6,
        tendon_unbonded_length: 3.0 * n as f64,
        steel_modulus: 200e6,
        steel_yield_stress: 320e3,
        dissipater_edge_distance: spec.dissipaters.edge_distance_m,
        dissipater_unbonded_length: unbonded,
        anchorage_slip: 0.001,
        gravity_load: gravity,
    }
}

#[test]
fn table_7_5_tendon_force_from_thesis_demands() {
    // Section equations alone: with the thesis M_d (Table 7.3), θ_imp = (1 − k_el)·1.2 % with the
    // thesis k_el (Table 7.7) and the thesis walls, sizing gives T_pt,0 = 317/606/776 kN and a
    // required A_s that the Table 7.6 bars (5.1/9/10.6 cm²) cover (within 5 %); 5 %.
    let md = [874.0, 1945.0, 2903.0];
    let t0 = [317.0, 606.0, 776.0];
    let a_s = [5.1e-4, 9.0e-4, 10.6e-4];
    for i in 0..3 {
        let spec = BuildingSpec::thesis(N[i]).unwrap();
        let d = design(&spec).unwrap();
        let s = thesis_section(&spec, N[i], spec.dissipaters.unbonded_length_m.unwrap(), d.gravity_loads.iter().sum());
        let z = s.size((1.0 - THESIS_KEL[i]) * 0.012, md[i], 1.5, d.wall.tendon_area).unwrap();
        assert!(rel(z.initial_tendon_force, t0[i]) < 0.05, "{} T0 {}", N[i], z.initial_tendon_force);
        assert!(z.dissipater_area <= a_s[i] * 1.05, "{} As {}", N[i], z.dissipater_area);
        // Table 7.5 inputs carried through
        assert_eq!(d.wall.cables, [2, 5, 5][i]);
        assert!(rel(d.wall.tendon_area, [2.8e-4, 7e-4, 7e-4][i]) < 1e-12);
    }
}

#[test]
fn tables_7_5_7_6_full_design() {
    // Full design with the Table 7.2 ξ_eq: T_pt,0 = 310.6/583.5/732.7 kN vs 317/606/776 (−2.0,
    // −3.7, −5.6 %): 3 and 6 storeys at 5 %; 9 storeys: item 3 (asserted within 5 % of the
    // consistent 776 × 2814/2903 = 752 kN). Table 7.6 A_s = 5.1/9/10.6 cm² (required
    // 4.58/8.45/10.61 cm², provided 2φ18/2φ24/2φ26 = 5.09/9.05/10.62): bars exact, provided area
    // 1 %. Re-analysing the sized section returns M_d (1e-6). Dissipater strain (item 4): 3 and 6
    // storeys ≤ 5 %, 9 storeys reported above it. With our own ξ_eq: 3 storeys T_pt,0 = 329 kN
    // (+3.9 %) and 2φ18, within 5 %.
    let t0 = [317.0, 606.0, 776.0 * 2814.0 / 2903.0];
    let bars = [18.0, 24.0, 26.0];
    let a_s = [5.1e-4, 9.0e-4, 10.6e-4];
    for i in 0..3 {
        let spec = with_thesis_damping(N[i], THESIS_XI[i]);
        let d = design(&spec).unwrap();
        assert!(rel(d.wall.initial_tendon_force, t0[i]) < 0.05, "{} T0 {}", N[i], d.wall.initial_tendon_force);
        assert_eq!(d.dissipaters.diameter_mm, bars[i], "{}", N[i]);
        assert!(rel(d.dissipaters.area_per_side, a_s[i]) < 0.01);
        let s = thesis_section(&spec, N[i], d.dissipaters.unbonded_length, d.gravity_loads.iter().sum());
        let r = Reinforcement { tendon_area: d.wall.tendon_area, initial_tendon_force: d.wall.initial_tendon_force, dissipater_area: d.dissipaters.required_area };
        assert!(rel(s.analyse(d.wall.imposed_rotation, &r).unwrap().moment, d.forces.design_moment) < 1e-6);
        assert!(d.dissipaters.area_per_side >= d.dissipaters.required_area);
        let (strain, limit) = d.checks.dissipater_strain;
        println!("{} storeys (thesis ξ): T0 {:.1} kN, A_s {:.2} cm², ε_s {strain:.4}", N[i], d.wall.initial_tendon_force, d.dissipaters.area_per_side * 1e4);
        assert_eq!(strain > limit, N[i] == 9, "{} ε_s {strain}", N[i]);
        let ours = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        assert_eq!(ours.checks.dissipater_strain.0 > limit, N[i] == 9, "{} ε_s (our ξ) {}", N[i], ours.checks.dissipater_strain.0);
        if N[i] == 3 {
            assert!(rel(ours.wall.initial_tendon_force, 317.0) < 0.05);
            assert_eq!(ours.dissipaters.diameter_mm, 18.0);
        }
    }
}

#[test]
fn table_7_7_predimension() {
    // Table 7.7 φ: 0.91/0.83/0.71 (3), 0.94/0.89/0.80 (6), 0.97/0.94/0.89 (9); φ_el:
    // 0.93/0.87/0.78, 0.95/0.92/0.85, 0.98/0.96/0.92; 5 %, with our damping and with ξ_eq
    // prescribed.
    let phi = [[0.91, 0.83, 0.71], [0.94, 0.89, 0.8], [0.97, 0.94, 0.89]];
    let phi_el = [[0.93, 0.87, 0.78], [0.95, 0.92, 0.85], [0.98, 0.96, 0.92]];
    for i in 0..3 {
        for spec in [BuildingSpec::thesis(N[i]).unwrap(), with_thesis_damping(N[i], THESIS_XI[i])] {
            let d = design(&spec).unwrap();
            for j in 0..3 {
                let r = d.predimension[j];
                assert!(rel(r.rotation_factor, phi[i][j]) < 0.05, "{} {j} φ {}", N[i], r.rotation_factor);
                assert!(rel(r.displacement_factor, phi_el[i][j]) < 0.05);
            }
        }
    }
}

#[test]
fn table_7_8_devices() {
    // Table 7.8 m_f [kg] and m_r [t] per device (σ is for the pair); 5 %. Item 5: 3-storey
    // σ = 0.5 asserted against eq 7.43 with the table's m_f (our 7.55 t, target σΣm/2 = 7.43 t
    // before e_f rounding).
    let mf = [[2.33, 3.24, 6.48], [3.64, 4.66, 7.95], [5.46, 6.99, 10.28]];
    let mr = [[8.0, 15.0, 30.0], [30.0, 61.0, 121.0], [45.0, 91.0, 182.0]];
    for i in 0..3 {
        let d = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        for j in 0..3 {
            let r = d.devices[j];
            assert!(rel(r.device.flywheel_mass, mf[i][j]) < 0.05, "{} {j} mf {}", N[i], r.device.flywheel_mass);
            if (i, j) == (0, 0) {
                let eq743 = rockfrag_design::inerter::ball_screw_apparent_mass(2.33, 0.05, 3.0, 0.012, 0.95) / 1000.0;
                assert!(rel(r.device.apparent_mass, eq743) < 0.05);
            } else {
                assert!(rel(r.device.apparent_mass, mr[i][j]) < 0.05, "{} {j} mr {}", N[i], r.device.apparent_mass);
            }
        }
    }
}

const FUSE_AREA_CM2: [[f64; 2]; 3] = [[6.0, 4.0], [14.7, 9.4], [27.1, 12.6]];

#[test]
fn tables_7_9_to_7_11_fuses_and_plates() {
    // Table 7.9 with the building files' fuse bars (the thesis' choice: 3φ16/2φ16, 3φ25/3φ20,
    // 6φ24/4φ20): A_s = 6/4, 14.7/9.4, 27.1/12.6 cm² (1 %: the table rounds 6.03 to 6). Table 7.11
    // V_d,γ = 241/161, 589/377, 1086/503 kN (1 %), n_col = 6/4, 11/9, 17/9, b_s, h_s exact.
    // Eq 7.44–7.48 in the connection table (Table 7.10 data): t1 = 184 mm exact, f_h,1,k = 26.2
    // N/mm² and R_d = 23.83 kN (0.5 %), R_ax,k = 17 kN (2 %: the thesis rounds 16.7).
    let vdg = [[241.0, 161.0], [589.0, 377.0], [1086.0, 503.0]];
    let cols = [[6, 4], [11, 9], [17, 9]];
    let bs = [[448.0, 320.0], [768.0, 640.0], [1152.0, 640.0]];
    let hs = [[256.0, 256.0], [320.0, 256.0], [384.0, 320.0]];
    for i in 0..3 {
        let d = design(&BuildingSpec::thesis(N[i]).unwrap()).unwrap();
        for j in 0..2 {
            assert!(rel(d.fuses[j].bars.area * 1e4, FUSE_AREA_CM2[i][j]) < 0.01, "{} {j} A {}", N[i], d.fuses[j].bars.area * 1e4);
            assert!(d.fuses[j].bars.area * 320e3 >= d.fuses[j].design_force);
            let l = d.connections[j].layout;
            assert!(rel(l.overstrength_shear, vdg[i][j]) < 0.01);
            assert_eq!(l.columns, cols[i][j]);
            assert_eq!(l.plate_width_mm, bs[i][j]);
            assert_eq!(l.plate_height_mm, hs[i][j]);
        }
        let t = d.tables().into_iter().find(|t| t.name == "table_7_11_connections").unwrap();
        let col = |name: &str| match &t.columns.iter().find(|c| c.name == name).unwrap_or_else(|| panic!("{name}")).values {
            rockfrag_design::ColumnValues::Numbers(v) => v[0],
            _ => panic!("{name}"),
        };
        assert_eq!(col("penetration_t1"), 184.0);
        assert!(rel(col("embedment_strength_fh1k"), 26.2) < 0.005);
        assert!(rel(col("withdrawal_capacity_rax_k"), 17.0) < 0.02);
        assert!(rel(col("connector_design_capacity"), 23.83) < 0.005);
    }
}

#[test]
fn table_7_9_least_area_rule_without_chosen_bars() {
    // Without `fuse_bars` the least-area rule f_y A ≥ E_d picks 2φ24 (9.05 cm²) and 6φ16
    // (12.06 cm²) where the thesis chose 3φ20 and 4φ20: every area within 5 % of Table 7.9.
    for i in 0..3 {
        let mut spec = BuildingSpec::thesis(N[i]).unwrap();
        for c in &mut spec.inerter.configurations {
            c.fuse_bars = None;
        }
        let d = design(&spec).unwrap();
        for j in 0..2 {
            assert!(rel(d.fuses[j].bars.area * 1e4, FUSE_AREA_CM2[i][j]) < 0.05, "{} {j} A {}", N[i], d.fuses[j].bars.area * 1e4);
            assert!(d.fuses[j].bars.area * 320e3 >= d.fuses[j].design_force);
        }
    }
}
