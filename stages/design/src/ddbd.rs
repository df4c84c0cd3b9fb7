//! Direct displacement-based design of the substitute SDOF structure (thesis §7.3,
//! eq 7.1–7.12; Priestley, Calvi & Kowalsky 2007).

use crate::error::{invalid, non_negative, positive, DesignError};
use crate::spectrum::{ElasticSpectrum, PeriodRule};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Elastic deformation contribution factor k_el = 0.1 + 0.6/μ (eq 7.8, Sarti).
pub fn elastic_contribution_factor(ductility: f64) -> Result<f64, DesignError> {
    positive("ductility", ductility)?;
    Ok(0.1 + 0.6 / ductility)
}

/// Normalised displacement shape δ_i of eq 7.7 (δ_n = 1 at the roof) for floor heights h_i.
pub fn displacement_shape(heights: &[f64], k_el: f64) -> Result<Vec<f64>, DesignError> {
    let hn = *heights.last().ok_or_else(|| invalid("heights", heights, "must not be empty"))?;
    positive("heights (roof)", hn)?;
    non_negative("k_el", k_el)?;
    Ok(heights
        .iter()
        .map(|h| {
            let x = h / hn;
            (1.0 - k_el) * x + k_el * (1.5 * x * x * (1.0 - x / 3.0))
        })
        .collect())
}

/// Substitute single-degree-of-freedom structure (eq 7.1–7.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SubstituteStructure {
    /// Floor design displacements Δ_i = θ_d h_n δ_i [m].
    pub floor_displacements: Vec<f64>,
    /// Design displacement Δ_d = Σ m Δ² / Σ m Δ [m] (eq 7.1).
    pub design_displacement: f64,
    /// Effective mass m_e = Σ m Δ / Δ_d [t] (eq 7.2).
    pub effective_mass: f64,
    /// Effective height H_e = Σ m Δ h / Σ m Δ [m] (eq 7.3).
    pub effective_height: f64,
}

/// Eq 7.1–7.3 for floor masses m_i [t] at heights h_i [m], roof drift θ_d and factor k_el.
pub fn substitute_structure(masses: &[f64], heights: &[f64], roof_drift: f64, k_el: f64) -> Result<SubstituteStructure, DesignError> {
    if masses.len() != heights.len() || masses.is_empty() {
        return Err(invalid("masses", masses.len(), "must be non-empty and match the number of heights"));
    }
    for m in masses {
        positive("masses", *m)?;
    }
    positive("roof_drift", roof_drift)?;
    let shape = displacement_shape(heights, k_el)?;
    let hn = heights[heights.len() - 1];
    let d: Vec<f64> = shape.iter().map(|s| roof_drift * hn * s).collect();
    let s1: f64 = masses.iter().zip(&d).map(|(m, x)| m * x).sum();
    let s2: f64 = masses.iter().zip(&d).map(|(m, x)| m * x * x).sum();
    let sh: f64 = masses.iter().zip(&d).zip(heights).map(|((m, x), h)| m * x * h).sum();
    let dd = s2 / s1;
    Ok(SubstituteStructure { floor_displacements: d, design_displacement: dd, effective_mass: s1 / dd, effective_height: sh / s1 })
}

/// How the elastic wall deformation Δ_w,e of eq 7.9 is obtained (`performance.wall_deformation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum WallDeformation {
    /// Default. What eq 7.9 defines: the elastic (flexural + shear) deformation of the wall at
    /// the effective height *at the instant of first dissipater yield* — the wall as an elastic
    /// Timoshenko cantilever on its rocking base ([`cantilever_deflection`], E I_w, G A_v with
    /// A_v = `wall.shear_area_factor` A_w), loaded by the eq 7.6 force distribution scaled so
    /// that its base moment Σ F_i h_i equals the section's moment at the first-yield rotation θ_y,
    /// M(θ_y). This is the deformation the thesis "subsequently verified with a pushover" and the
    /// one behind its Table 7.7 k_el (0.24/0.26/0.26 ⇒ μ = 4.3/3.75/3.75).
    #[default]
    #[serde(rename = "cantilever")]
    Cantilever,
    /// Eq 7.10 as printed, with γ_LS, read as a drift and multiplied by H_e
    /// ([`wall_elastic_deformation`]): Newcombe's estimate. For the thesis walls it gives about a
    /// third of the cantilever deformation (3.5 mm vs ≈ 11 mm at the roof for 3 storeys), hence
    /// μ ≈ 6–7 instead of ≈ 4 (the reading of rockfrag before issue 10).
    #[serde(rename = "eq_7_10_times_he")]
    Eq710TimesHe,
}

/// Lateral deflection at height `z` [m] of an elastic Timoshenko cantilever clamped at z = 0
/// under lateral forces `forces` [kN] at `heights` [m]: for each force F at height a,
/// F [z² (3a − z)/6 (z ≤ a) or a² (3z − a)/6 (z > a)] / (E I) (flexure) + F min(z, a) / (G A_v)
/// (shear). `flexural_stiffness` E I [kN·m²], `shear_stiffness` G A_v [kN].
pub fn cantilever_deflection(forces: &[f64], heights: &[f64], z: f64, flexural_stiffness: f64, shear_stiffness: f64) -> Result<f64, DesignError> {
    if forces.len() != heights.len() {
        return Err(invalid("forces", forces.len(), "must match the number of heights"));
    }
    non_negative("z", z)?;
    positive("flexural_stiffness", flexural_stiffness)?;
    positive("shear_stiffness", shear_stiffness)?;
    let mut d = 0.0;
    for (f, &a) in forces.iter().zip(heights) {
        non_negative("heights", a)?;
        let flex = if z <= a { z * z * (3.0 * a - z) / 6.0 } else { a * a * (3.0 * z - a) / 6.0 };
        d += f * (flex / flexural_stiffness + z.min(a) / shear_stiffness);
    }
    Ok(d)
}

/// Rocking stiffness K_r [kN·m/rad] of the wall's footing on the soil, eq 6.3 with J = 1 (the
/// fibre model's soil, spec item 5): footing = wall footprint l_w × b_b, radius of equal inertia
/// R_r = (b_b l_w³/(3π))^¼, G = ρ V_s², K_r = 8 G R_r³ / (3 (1 − ν)). `density` [t/m³],
/// `shear_wave_velocity` [m/s].
pub fn foundation_rocking_stiffness(wall_length: f64, wall_thickness: f64, density: f64, shear_wave_velocity: f64, poisson_ratio: f64) -> Result<f64, DesignError> {
    positive("wall_length", wall_length)?;
    positive("wall_thickness", wall_thickness)?;
    positive("density", density)?;
    positive("shear_wave_velocity", shear_wave_velocity)?;
    if !(poisson_ratio.is_finite() && (0.0..0.5).contains(&poisson_ratio)) {
        return Err(invalid("poisson_ratio", poisson_ratio, "must be in [0, 0.5)"));
    }
    let g = density * shear_wave_velocity * shear_wave_velocity;
    let rr = (wall_thickness * wall_length.powi(3) / (3.0 * PI)).powf(0.25);
    Ok(8.0 * g * rr.powi(3) / (3.0 * (1.0 - poisson_ratio)))
}

/// Elastic wall deformation at the effective height, eq 7.10 (Newcombe) as printed, with the
/// bracket (dimensionally a rotation) multiplied by H_e ([`WallDeformation::Eq710TimesHe`]):
/// Δ_w,e = γ_LS H_e [V_b (1 − β_s) H_e² / (6 E I_w) + V̄_s / (2 G A_s)], V̄_s = 0.85 V_b.
pub fn wall_elastic_deformation(
    limit_state_factor: f64,
    base_shear: f64,
    dissipater_moment_ratio: f64,
    effective_height: f64,
    flexural_stiffness: f64,
    shear_stiffness: f64,
) -> Result<f64, DesignError> {
    positive("limit_state_factor", limit_state_factor)?;
    non_negative("base_shear", base_shear)?;
    positive("flexural_stiffness", flexural_stiffness)?;
    positive("shear_stiffness", shear_stiffness)?;
    let he = positive("effective_height", effective_height)?;
    let flex = base_shear * (1.0 - dissipater_moment_ratio) * he * he / (6.0 * flexural_stiffness);
    let shear = 0.85 * base_shear / (2.0 * shear_stiffness);
    Ok(limit_state_factor * he * (flex + shear))
}

/// Jacobsen's area-based hysteretic damping (eq 7.11) of the idealised flag-shaped loop of the
/// rocking section: flag height 2 M_s, width Δ_d − Δ_y, peak force M_d/H_e. Hence
/// ξ_J = A_h / (2π F_u Δ_d) = (2/π) (M_s/M_d) (1 − 1/μ); zero for μ ≤ 1.
pub fn flag_jacobsen_damping(ductility: f64, dissipater_moment_ratio: f64) -> Result<f64, DesignError> {
    positive("ductility", ductility)?;
    non_negative("dissipater_moment_ratio", dissipater_moment_ratio)?;
    if ductility <= 1.0 {
        return Ok(0.0);
    }
    Ok(2.0 / PI * dissipater_moment_ratio * (1.0 - 1.0 / ductility))
}

/// Default area-based damping correction factor κ for flag-shaped loops:
/// 0.186/0.35 — the coefficient of (μ−1)/(πμ) in the time-history-calibrated design equation
/// of Priestley, Calvi & Kowalsky (2007) eq 3.17d (hybrid prestressed frame, flag shape
/// β = 0.35) divided by the Jacobsen coefficient β = 0.35 of the same idealised loop.
pub const FLAG_AREA_CORRECTION: f64 = 0.186 / 0.35;

/// Forces of the substitute structure (eq 7.4–7.6, 7.24).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignForces {
    /// Effective period T_e [s].
    pub effective_period: f64,
    /// Which rule gave T_e.
    pub period_rule: PeriodRule,
    /// Corner displacement Δ_D,ξ of the reduced spectrum [m].
    pub corner_displacement: f64,
    /// Effective stiffness K_e = 4π² m_e / T_e² [kN/m] (eq 7.4).
    pub effective_stiffness: f64,
    /// Base shear V_b = K_e Δ_d [kN] (eq 7.5).
    pub base_shear: f64,
    /// Floor forces F_i = V_b m_i Δ_i / Σ m Δ [kN] (eq 7.6).
    pub floor_forces: Vec<f64>,
    /// Design base moment M_d = Σ F_i h_i + C Σ W_i Δ_i [kN·m] (C = P-Δ coefficient).
    pub design_moment: f64,
}

/// Eq 7.4–7.6 with T_e from the ξ-reduced displacement spectrum or eq 7.24.
/// `weights` are the seismic weights W_i [kN] used for the optional P-Δ term with coefficient
/// `p_delta_coefficient` (0 = thesis eq 7.4–7.6 as written).
pub fn design_forces(
    sub: &SubstituteStructure,
    masses: &[f64],
    heights: &[f64],
    weights: &[f64],
    spectrum: &ElasticSpectrum,
    damping: f64,
    p_delta_coefficient: f64,
) -> Result<DesignForces, DesignError> {
    non_negative("p_delta_coefficient", p_delta_coefficient)?;
    let (te, rule) = spectrum.period_for_displacement(sub.design_displacement, damping)?;
    let corner = spectrum.corner_displacement(damping)?;
    let ke = 4.0 * PI * PI * sub.effective_mass / (te * te);
    let vb = ke * sub.design_displacement;
    let s1: f64 = masses.iter().zip(&sub.floor_displacements).map(|(m, d)| m * d).sum();
    let forces: Vec<f64> = masses.iter().zip(&sub.floor_displacements).map(|(m, d)| vb * m * d / s1).collect();
    let overturning: f64 = forces.iter().zip(heights).map(|(f, h)| f * h).sum();
    let p_delta: f64 = weights.iter().zip(&sub.floor_displacements).map(|(w, d)| w * d).sum();
    Ok(DesignForces {
        effective_period: te,
        period_rule: rule,
        corner_displacement: corner,
        effective_stiffness: ke,
        base_shear: vb,
        floor_forces: forces,
        design_moment: overturning + p_delta_coefficient * p_delta,
    })
}
