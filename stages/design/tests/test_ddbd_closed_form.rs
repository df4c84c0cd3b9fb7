//! DDBD equations 7.1–7.11 against closed forms.
use rockfrag_design::ddbd::{displacement_shape, elastic_contribution_factor, flag_jacobsen_damping, substitute_structure, wall_elastic_deformation};
use proptest::prelude::*;

#[test]
fn linear_profile_uniform_masses() {
    // k_el = 0: Δ_i = θ h_i, uniform masses → Δ_d = θ h Σi²/Σi... closed form; tolerance 1e-12.
    let n = 5;
    let h: Vec<f64> = (1..=n).map(|i| 3.0 * i as f64).collect();
    let m = vec![10.0; n];
    let s = substitute_structure(&m, &h, 0.01, 0.0).unwrap();
    let s1: f64 = h.iter().map(|x| 0.01 * x).sum();
    let s2: f64 = h.iter().map(|x| (0.01 * x).powi(2)).sum();
    assert!((s.design_displacement - s2 / s1).abs() < 1e-12);
    assert!((s.effective_mass - 10.0 * s1 * s1 / s2).abs() < 1e-9);
    assert!((s.effective_height - s2 / s1 / 0.01).abs() < 1e-9); // linear: H_e = Δ_d/θ
}

#[test]
fn eq_7_7_and_7_8_values() {
    // δ_n = 1 for any k_el; k_el = 1 is the cantilever shape 1.5x²(1 − x/3); eq 7.8 exact.
    let d = displacement_shape(&[1.0, 2.0, 3.0], 1.0).unwrap();
    assert!((d[2] - 1.0).abs() < 1e-15);
    assert!((d[0] - 1.5 / 9.0 * (1.0 - 1.0 / 9.0)).abs() < 1e-15);
    assert!((elastic_contribution_factor(4.0).unwrap() - 0.25).abs() < 1e-15);
}

#[test]
fn flag_damping_and_wall_deformation() {
    // Jacobsen flag: zero at μ = 1, (2/π)·0.4·(1 − 1/μ) for λ = 1.5; eq 7.10 linear in V_b.
    assert_eq!(flag_jacobsen_damping(1.0, 0.4).unwrap(), 0.0);
    assert!((flag_jacobsen_damping(4.0, 0.4).unwrap() - 2.0 / std::f64::consts::PI * 0.4 * 0.75).abs() < 1e-15);
    let a = wall_elastic_deformation(1.25, 100.0, 0.4, 7.0, 3e6, 3e5).unwrap();
    let b = wall_elastic_deformation(1.25, 200.0, 0.4, 7.0, 3e6, 3e5).unwrap();
    assert!((b / a - 2.0).abs() < 1e-12);
}

proptest! {
    // Invariant: Δ_d lies between the lowest and the roof displacement, H_e within the height,
    // m_e ≤ total mass (Cauchy–Schwarz).
    #[test]
    fn substitute_bounds(n in 1usize..15, kel in 0.1f64..1.0, drift in 0.002f64..0.03) {
        let h: Vec<f64> = (1..=n).map(|i| 3.0 * i as f64).collect();
        let m: Vec<f64> = (0..n).map(|i| 9.0 + (i % 3) as f64).collect();
        let s = substitute_structure(&m, &h, drift, kel).unwrap();
        let roof = drift * h[n - 1];
        prop_assert!(s.design_displacement <= roof * (1.0 + 1e-12));
        prop_assert!(s.effective_height <= h[n - 1] * (1.0 + 1e-12));
        prop_assert!(s.effective_mass <= m.iter().sum::<f64>() * (1.0 + 1e-12));
    }
}

#[test]
fn cantilever_deflection_closed_forms() {
    // Timoshenko cantilever (eq 7.9's Δ_w,e, WallDeformation::Cantilever), exact to 1e-12 relative:
    // * tip load P at L: δ(L) = P L³/(3EI) + P L/(GA), δ(z ≤ L) = P z²(3L − z)/(6EI) + P z/(GA);
    // * load above the point: beyond the load the deflection grows linearly with the slope
    //   P a²/(2EI) (flexure), the shear part stays P a/(GA);
    // * Maxwell–Betti reciprocity: δ at z from a unit load at a = δ at a from a unit load at z.
    use rockfrag_design::ddbd::cantilever_deflection;
    let (ei, ga, l, p) = (2.865e6, 2.75e5, 9.0, 100.0);
    let tip = cantilever_deflection(&[p], &[l], l, ei, ga).unwrap();
    assert!((tip / (p * l.powi(3) / (3.0 * ei) + p * l / ga) - 1.0).abs() < 1e-12);
    let z = 4.0;
    let mid = cantilever_deflection(&[p], &[l], z, ei, ga).unwrap();
    assert!((mid / (p * z * z * (3.0 * l - z) / (6.0 * ei) + p * z / ga) - 1.0).abs() < 1e-12);
    let (a, zz) = (3.0, 7.0);
    let above = cantilever_deflection(&[p], &[a], zz, ei, ga).unwrap();
    let expected = p * a.powi(3) / (3.0 * ei) + p * a * a / (2.0 * ei) * (zz - a) + p * a / ga;
    assert!((above / expected - 1.0).abs() < 1e-12);
    let ab = cantilever_deflection(&[1.0], &[a], zz, ei, ga).unwrap();
    let ba = cantilever_deflection(&[1.0], &[zz], a, ei, ga).unwrap();
    assert!((ab / ba - 1.0).abs() < 1e-12);
    // superposition: two forces = sum of the single-force deflections
    let both = cantilever_deflection(&[p, 2.0 * p], &[a, l], zz, ei, ga).unwrap();
    let sum = cantilever_deflection(&[p], &[a], zz, ei, ga).unwrap() + cantilever_deflection(&[2.0 * p], &[l], zz, ei, ga).unwrap();
    assert!((both / sum - 1.0).abs() < 1e-12);
}

#[test]
fn foundation_rocking_stiffness_eq_6_3() {
    // K_r = 8 G R_r³/(3(1 − ν)), G = ρ V_s², R_r = (b l³/(3π))^¼: for l = 2.5, b = 0.2, ρ = 2,
    // V_s = 1000, ν = 0.3 by hand: G = 2e6 kPa, b l³/(3π) = 3.125/9.42478 = 0.331573, R_r³ =
    // 0.331573^0.75, K_r = 16e6 R_r³ / 2.1; 1e-12 relative.
    let k = rockfrag_design::ddbd::foundation_rocking_stiffness(2.5, 0.2, 2.0, 1000.0, 0.3).unwrap();
    let rr3 = (0.2f64 * 2.5f64.powi(3) / (3.0 * std::f64::consts::PI)).powf(0.75);
    assert!((k / (16e6 * rr3 / 2.1) - 1.0).abs() < 1e-12);
    assert!(rockfrag_design::ddbd::foundation_rocking_stiffness(2.5, 0.2, 2.0, 1000.0, 0.5).is_err());
}
