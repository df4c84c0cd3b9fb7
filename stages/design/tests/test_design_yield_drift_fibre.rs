//! The designed wall's yield drift (eq 7.9, [`rockfrag_design::ddbd::WallDeformation::Cantilever`])
//! against its own fibre model (issue 10, part 5): the roof drift at first dissipater yield of
//! the design (`sdof.yield_roof_drift` = θ_y + θ_f + Δ_w(h_n)/h_n) within 5 % of the fibre
//! model's (`rockfrag_fibre`, the designed archetype, bare, on soil, inverted-triangular
//! m_i h_i loads, gravity + prestress first), for the three thesis buildings.
//!
//! Second method: the fibre model is an independent nonlinear FE model of the same wall (32
//! compression-only fibres with a constant L_e, corotational tendon with iterated initial strain,
//! EPP dissipater springs, Timoshenko storeys, soil springs). Its first yield is found here by a
//! load-controlled static solve ([`rockfrag_fibre::Structure::solve_static`], from the gravity +
//! prestress state) and bisection on the lateral load until the more-strained dissipater spring
//! reaches its yield force (relative bracket 1e-12), then roof drift = (u_roof − u_f)/h_n.
//!
//! Also: the design's footing rocking stiffness equals the fibre model's (eq 6.3), 1e-12.
//!
//! Measured (this test prints them): design / fibre yield roof drift 0.00275 / 0.00278 (3),
//! 0.00298 / 0.00310 (6), 0.00290 / 0.00291 (9); before issue 10 the design said
//! 0.00200 / 0.00189 / 0.00167 (eq 7.10 × H_e, no footing rotation).
use rockfrag_design::{design, BuildingSpec};
use rockfrag_fibre::{FibreWall, WallArchetype};

/// Roof drift and base moment at first dissipater yield of `wall` under p_i ∝ m_i h_i.
fn fibre_first_yield(wall: &FibreWall) -> (f64, f64) {
    let a = wall.archetype();
    let h = wall.floor_heights();
    let w: Vec<f64> = a.seismic_masses().iter().zip(&h).map(|(m, h)| m * h).collect();
    let sw: f64 = w.iter().sum();
    let p: Vec<f64> = w.iter().map(|x| x / sw).collect();
    let d = wall.dofs();
    let solve = |v: f64| -> Option<(f64, rockfrag_fibre::Structure)> {
        let mut s = wall.structure().clone();
        for (i, f) in d.floors.iter().enumerate() {
            s.static_load[f[0]] += v * p[i];
        }
        s.solve_static(20, 1e-7, 80).ok()?;
        let r = s.springs.iter().map(|sp| sp.force().abs() / sp.material().yield_stress()).fold(0.0, f64::max);
        Some((r, s))
    };
    let elastic = |v: f64| solve(v).map(|x| x.0 < 1.0 - 1e-9).unwrap_or(false);
    let (mut lo, mut hi) = (0.0, 20.0);
    while elastic(hi) {
        lo = hi;
        hi *= 1.5;
    }
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if elastic(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    let (_, s) = solve(lo).unwrap();
    let hn = *h.last().unwrap();
    let roof = d.floors.last().unwrap()[0];
    let uf = d.foundation[0].map(|i| s.u[i]).unwrap_or(0.0);
    let moment: f64 = p.iter().zip(&h).map(|(p, h)| lo * p * h).sum();
    ((s.u[roof] - uf) / hn, moment)
}

#[test]
fn designed_yield_drift_matches_the_fibre_pushover_of_the_designed_wall() {
    for n in [3, 6, 9] {
        let spec = BuildingSpec::thesis(n).unwrap();
        let d = design(&spec).unwrap();
        assert!(d.convergence.converged);
        let archetype = d.archetype().unwrap();
        let wall = FibreWall::new(&archetype, "bare").unwrap();
        let (drift, moment) = fibre_first_yield(&wall);
        let s = &d.sdof;
        println!(
            "{n} storeys: yield roof drift design {:.5} (θ_y {:.5} + θ_f {:.6} + wall) vs fibre {drift:.5} ({:+.1} %); M(θ_y) design {:.0} vs fibre {moment:.0} kN m; μ = {:.3}",
            s.yield_roof_drift,
            s.yield_rotation,
            s.foundation_rotation,
            100.0 * (s.yield_roof_drift / drift - 1.0),
            s.yield_moment,
            s.ductility
        );
        assert!((s.yield_roof_drift / drift - 1.0).abs() < 0.05, "{n}: design {} vs fibre {drift}", s.yield_roof_drift);
        // eq 6.3 of the design = the fibre model's soil (same formula, two implementations)
        let kr = rockfrag_design::ddbd::foundation_rocking_stiffness(archetype.geometry().wall_length_m, archetype.geometry().wall_thickness_m, spec.model.soil.density_t_m3, spec.model.soil.shear_wave_velocity_m_s, spec.model.soil.poisson_ratio).unwrap();
        assert!((kr / archetype.soil_stiffness().2 - 1.0).abs() < 1e-12);
    }
}

#[test]
fn shipped_thesis_walls_yield_where_table_7_7_k_el_says() {
    // The shipped archetypes (the thesis walls, Tables 7.5–7.6) yield at a roof drift that
    // gives μ = 0.012/drift = 4.35 / 3.69 / 3.80, and Table 7.7's k_el = 0.24/0.26/0.26 means
    // μ = 0.6/(k_el − 0.1) = 4.29 / 3.75 / 3.75: within 5 % (the thesis "verified with a
    // pushover" the yield displacement of its design, §7.3.2).
    for (n, kel) in [(3, 0.24), (6, 0.26), (9, 0.26)] {
        let wall = FibreWall::new(&WallArchetype::thesis(n).unwrap(), "bare").unwrap();
        let (drift, _) = fibre_first_yield(&wall);
        let mu_fibre = 0.012 / drift;
        let mu_thesis = 0.6 / (kel - 0.1);
        println!("{n} storeys shipped wall: first yield at roof drift {drift:.5}, μ {mu_fibre:.3} vs Table 7.7 {mu_thesis:.3}");
        assert!((mu_fibre / mu_thesis - 1.0).abs() < 0.05);
    }
}
