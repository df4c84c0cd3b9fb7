//! [`WallArchetype`]: the primary data of a post-tensioned CLT rocking wall (the archetype TOML
//! schema shared with `stages/design`), validated on construction and on deserialisation, and the
//! quantities the thesis derives from it (eq 6.3–6.5, 7.14, 7.22–7.23, 7.28–7.29).

use serde::{Deserialize, Serialize};

use crate::error::FibreError;

/// `[geometry]`: storey heights (floor 1 first), wall length `l_w`, thickness `b_b`, `A_v/A_w`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Storey heights (m), floor 1 first.
    pub storey_heights_m: Vec<f64>,
    /// Wall length l_w (m).
    pub wall_length_m: f64,
    /// Wall thickness b_b (m).
    pub wall_thickness_m: f64,
    /// Shear area factor A_v/A_w (5/6 for the rectangular section, spec item 0).
    pub shear_area_factor: f64,
}

/// `[materials]` (kPa): timber E_par, G, f_y,t; tendon E_pt, f_y,pt; mild steel E_s, f_y,s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Materials {
    /// E_par (kPa).
    pub timber_modulus_kpa: f64,
    /// G (kPa).
    pub timber_shear_modulus_kpa: f64,
    /// f_y,t (kPa).
    pub timber_yield_stress_kpa: f64,
    /// E_pt (kPa).
    pub tendon_modulus_kpa: f64,
    /// f_y,pt (kPa).
    pub tendon_yield_stress_kpa: f64,
    /// E_s (kPa), dissipaters and fuses.
    pub steel_modulus_kpa: f64,
    /// f_y,s (kPa).
    pub steel_yield_stress_kpa: f64,
}

/// `[loads]`: per-floor seismic weight and gravity load (kN, roof last), gravity acceleration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Loads {
    /// Seismic weight per floor (kN); horizontal mass = W/g.
    pub seismic_weight_kn: Vec<f64>,
    /// Gravity load per floor (kN); vertical mass = load/g, applied as nodal forces.
    pub gravity_load_kn: Vec<f64>,
    /// g (m/s²) that turns the weights into masses (the archetype data's convention, 9.81 in
    /// the shipped walls); accelerations are reported in the standard g (9.80665 m/s²).
    pub g_m_s2: f64,
}

/// `[post_tensioning]`: all cables lumped on the centreline (spec item 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PostTensioning {
    /// Total tendon area (m²).
    pub area_m2: f64,
    /// T_pt0, force after elastic shortening (kN).
    pub target_force_kn: f64,
}

/// `[dissipaters]`: one EPP spring per side (spec item 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dissipaters {
    /// A_s = A_s' per side (m²).
    pub area_per_side_m2: f64,
    /// l'_ub (m).
    pub unbonded_length_m: f64,
    /// y_s from each edge (m).
    pub edge_distance_m: f64,
    /// Δ_a per anchorage (m).
    pub anchorage_slip_per_end_m: f64,
}

/// `[base]`: the zero-length fibre section (spec item 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Base {
    /// Number of Gauss–Lobatto fibres over l_w.
    pub n_fibres: usize,
    /// c/l_w for L_e of eq 7.14.
    pub neutral_axis_ratio: f64,
}

/// `[soil]`: half-space under the footing (eq 6.3–6.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Soil {
    /// V_s (m/s).
    pub shear_wave_velocity_m_s: f64,
    /// ρ (t/m³).
    pub density_t_m3: f64,
    /// ν.
    pub poisson_ratio: f64,
}

/// `[damping]`: Rayleigh ratio and the two lateral modes it is assigned to (1-based).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damping {
    /// ξ_fc.
    pub ratio: f64,
    /// The two lateral modes (1-based), e.g. `[1, 3]`.
    pub modes: [usize; 2],
}

/// A fuse in series with the inerter (Table 7.9): EPP, stiffness E_s·A/l, yield f_y,s·A.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fuse {
    /// Bar area (m²).
    pub area_m2: f64,
    /// Unbonded length (m).
    pub unbonded_length_m: f64,
}

/// One `[[configurations]]` entry: bare (σ = 0), inerter, or clutched inerter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    /// Configuration name (unique within the archetype).
    pub name: String,
    /// σ = m_r / total seismic mass.
    pub apparent_mass_ratio: f64,
    /// Clutched inerter (eq 6.8).
    pub clutched: bool,
    /// Fuse in series; `None` = rigid connection.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuse: Option<Fuse>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WallArchetypeRaw {
    name: String,
    description: String,
    geometry: Geometry,
    materials: Materials,
    loads: Loads,
    post_tensioning: PostTensioning,
    dissipaters: Dissipaters,
    base: Base,
    soil: Soil,
    damping: Damping,
    configurations: Vec<Configuration>,
}

/// A validated archetype wall (primary data only; derived quantities are methods).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "WallArchetypeRaw")]
pub struct WallArchetype {
    name: String,
    description: String,
    geometry: Geometry,
    materials: Materials,
    loads: Loads,
    post_tensioning: PostTensioning,
    dissipaters: Dissipaters,
    base: Base,
    soil: Soil,
    damping: Damping,
    configurations: Vec<Configuration>,
}

impl TryFrom<WallArchetypeRaw> for WallArchetype {
    type Error = FibreError;
    fn try_from(r: WallArchetypeRaw) -> Result<Self, FibreError> {
        WallArchetype::new(
            r.name, r.description, r.geometry, r.materials, r.loads, r.post_tensioning, r.dissipaters, r.base,
            r.soil, r.damping, r.configurations,
        )
    }
}

fn check(field: &str, value: f64, ok: bool, requirement: &'static str) -> Result<(), FibreError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(FibreError::InvalidValue { field: field.to_string(), value, requirement })
    }
}
fn positive(field: &str, v: f64) -> Result<(), FibreError> {
    check(field, v, v > 0.0, "finite and > 0")
}
fn non_negative(field: &str, v: f64) -> Result<(), FibreError> {
    check(field, v, v >= 0.0, "finite and >= 0")
}

const PT_CLT_3: &str = include_str!("../archetypes/pt_clt_3.toml");
const PT_CLT_6: &str = include_str!("../archetypes/pt_clt_6.toml");
const PT_CLT_9: &str = include_str!("../archetypes/pt_clt_9.toml");

impl WallArchetype {
    /// Validated archetype. Every violation names its dotted field and value.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: String,
        description: String,
        geometry: Geometry,
        materials: Materials,
        loads: Loads,
        post_tensioning: PostTensioning,
        dissipaters: Dissipaters,
        base: Base,
        soil: Soil,
        damping: Damping,
        configurations: Vec<Configuration>,
    ) -> Result<Self, FibreError> {
        let n = geometry.storey_heights_m.len();
        if n == 0 || n > 100 {
            return Err(FibreError::InvalidValue {
                field: "geometry.storey_heights_m".into(),
                value: n as f64,
                requirement: "a list of 1 to 100 storey heights",
            });
        }
        for (i, h) in geometry.storey_heights_m.iter().enumerate() {
            positive(&format!("geometry.storey_heights_m[{i}]"), *h)?;
        }
        positive("geometry.wall_length_m", geometry.wall_length_m)?;
        positive("geometry.wall_thickness_m", geometry.wall_thickness_m)?;
        let f = geometry.shear_area_factor;
        check("geometry.shear_area_factor", f, f > 0.0 && f <= 1.0, "in (0, 1]")?;
        positive("materials.timber_modulus_kpa", materials.timber_modulus_kpa)?;
        positive("materials.timber_shear_modulus_kpa", materials.timber_shear_modulus_kpa)?;
        positive("materials.timber_yield_stress_kpa", materials.timber_yield_stress_kpa)?;
        positive("materials.tendon_modulus_kpa", materials.tendon_modulus_kpa)?;
        positive("materials.tendon_yield_stress_kpa", materials.tendon_yield_stress_kpa)?;
        positive("materials.steel_modulus_kpa", materials.steel_modulus_kpa)?;
        positive("materials.steel_yield_stress_kpa", materials.steel_yield_stress_kpa)?;
        for (field, list) in [("loads.seismic_weight_kn", &loads.seismic_weight_kn), ("loads.gravity_load_kn", &loads.gravity_load_kn)] {
            if list.len() != n {
                return Err(FibreError::LengthMismatch { field: field.into(), expected: n, found: list.len() });
            }
        }
        for (i, w) in loads.seismic_weight_kn.iter().enumerate() {
            positive(&format!("loads.seismic_weight_kn[{i}]"), *w)?;
        }
        for (i, w) in loads.gravity_load_kn.iter().enumerate() {
            non_negative(&format!("loads.gravity_load_kn[{i}]"), *w)?;
        }
        positive("loads.g_m_s2", loads.g_m_s2)?;
        positive("post_tensioning.area_m2", post_tensioning.area_m2)?;
        non_negative("post_tensioning.target_force_kn", post_tensioning.target_force_kn)?;
        let t = post_tensioning.target_force_kn;
        let ty = post_tensioning.area_m2 * materials.tendon_yield_stress_kpa;
        check("post_tensioning.target_force_kn", t, t < ty, "below the tendon yield force f_y,pt·A")?;
        non_negative("dissipaters.area_per_side_m2", dissipaters.area_per_side_m2)?;
        positive("dissipaters.unbonded_length_m", dissipaters.unbonded_length_m)?;
        let ys = dissipaters.edge_distance_m;
        check("dissipaters.edge_distance_m", ys, ys >= 0.0 && ys < 0.5 * geometry.wall_length_m, "in [0, l_w/2)")?;
        non_negative("dissipaters.anchorage_slip_per_end_m", dissipaters.anchorage_slip_per_end_m)?;
        let nf = base.n_fibres;
        check("base.n_fibres", nf as f64, (2..=400).contains(&nf), "an integer in [2, 400]")?;
        let c = base.neutral_axis_ratio;
        check("base.neutral_axis_ratio", c, c > 0.0 && c < 1.0, "in (0, 1)")?;
        positive("soil.shear_wave_velocity_m_s", soil.shear_wave_velocity_m_s)?;
        positive("soil.density_t_m3", soil.density_t_m3)?;
        let nu = soil.poisson_ratio;
        check("soil.poisson_ratio", nu, (0.0..0.5).contains(&nu), "in [0, 0.5)")?;
        let xi = damping.ratio;
        check("damping.ratio", xi, (0.0..1.0).contains(&xi), "in [0, 1)")?;
        for (i, m) in damping.modes.iter().enumerate() {
            check(&format!("damping.modes[{i}]"), *m as f64, *m >= 1 && *m <= 1000, "a lateral mode number >= 1")?;
        }
        if damping.modes[0] == damping.modes[1] {
            return Err(FibreError::InvalidValue {
                field: "damping.modes[1]".into(),
                value: damping.modes[1] as f64,
                requirement: "different from damping.modes[0]",
            });
        }
        if configurations.is_empty() {
            return Err(FibreError::LengthMismatch { field: "configurations".into(), expected: 1, found: 0 });
        }
        for (i, cfg) in configurations.iter().enumerate() {
            if cfg.name.trim().is_empty() {
                return Err(FibreError::BadConfigurationName { name: cfg.name.clone(), problem: "empty" });
            }
            if configurations[..i].iter().any(|o| o.name == cfg.name) {
                return Err(FibreError::BadConfigurationName { name: cfg.name.clone(), problem: "duplicated" });
            }
            let s = cfg.apparent_mass_ratio;
            check(&format!("configurations[{i}].apparent_mass_ratio"), s, (0.0..=100.0).contains(&s), "in [0, 100]")?;
            if let Some(fuse) = &cfg.fuse {
                positive(&format!("configurations[{i}].fuse.area_m2"), fuse.area_m2)?;
                positive(&format!("configurations[{i}].fuse.unbonded_length_m"), fuse.unbonded_length_m)?;
            }
        }
        Ok(Self { name, description, geometry, materials, loads, post_tensioning, dissipaters, base, soil, damping, configurations })
    }

    /// Parse and validate an archetype TOML (schema of `briefs/archetype_schema.md`).
    pub fn from_toml_str(text: &str) -> Result<Self, FibreError> {
        toml::from_str(text).map_err(|e| FibreError::Toml { message: e.to_string() })
    }

    /// The shipped thesis archetype (`archetypes/pt_clt_{3,6,9}.toml`) with 3, 6 or 9 storeys.
    pub fn thesis(n_storeys: usize) -> Result<Self, FibreError> {
        let text = match n_storeys {
            3 => PT_CLT_3,
            6 => PT_CLT_6,
            9 => PT_CLT_9,
            _ => return Err(FibreError::UnknownThesisArchetype { n_storeys }),
        };
        Self::from_toml_str(text)
    }

    /// Archetype name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Free-text description.
    pub fn description(&self) -> &str {
        &self.description
    }
    /// `[geometry]`.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// `[materials]`.
    pub fn materials(&self) -> &Materials {
        &self.materials
    }
    /// `[loads]`.
    pub fn loads(&self) -> &Loads {
        &self.loads
    }
    /// `[post_tensioning]`.
    pub fn post_tensioning(&self) -> &PostTensioning {
        &self.post_tensioning
    }
    /// `[dissipaters]`.
    pub fn dissipaters(&self) -> &Dissipaters {
        &self.dissipaters
    }
    /// `[base]`.
    pub fn base(&self) -> &Base {
        &self.base
    }
    /// `[soil]`.
    pub fn soil(&self) -> &Soil {
        &self.soil
    }
    /// `[damping]`.
    pub fn damping(&self) -> &Damping {
        &self.damping
    }
    /// All configurations.
    pub fn configurations(&self) -> &[Configuration] {
        &self.configurations
    }
    /// The configuration called `name`.
    pub fn configuration(&self, name: &str) -> Result<&Configuration, FibreError> {
        self.configurations.iter().find(|c| c.name == name).ok_or_else(|| FibreError::UnknownConfiguration {
            archetype: self.name.clone(),
            name: name.to_string(),
            available: self.configurations.iter().map(|c| c.name.clone()).collect(),
        })
    }

    // ---------------------------------------------------------------- geometry
    /// Number of storeys n.
    pub fn n_storeys(&self) -> usize {
        self.geometry.storey_heights_m.len()
    }
    /// Floor heights above the base (m), floor 1 first.
    pub fn floor_heights(&self) -> Vec<f64> {
        let mut h = 0.0;
        self.geometry.storey_heights_m.iter().map(|s| { h += s; h }).collect()
    }
    /// Total height H (m).
    pub fn total_height(&self) -> f64 {
        self.geometry.storey_heights_m.iter().sum()
    }
    /// A_w = l_w·b_b (m²).
    pub fn wall_area(&self) -> f64 {
        self.geometry.wall_length_m * self.geometry.wall_thickness_m
    }
    /// I_w = b_b·l_w³/12 (m⁴), gross section.
    pub fn wall_inertia(&self) -> f64 {
        self.geometry.wall_thickness_m * self.geometry.wall_length_m.powi(3) / 12.0
    }
    /// A_v = factor·A_w (m²).
    pub fn shear_area(&self) -> f64 {
        self.geometry.shear_area_factor * self.wall_area()
    }

    // ---------------------------------------------------------------- masses
    /// Horizontal floor masses W_i/g (t).
    pub fn seismic_masses(&self) -> Vec<f64> {
        self.loads.seismic_weight_kn.iter().map(|w| w / self.loads.g_m_s2).collect()
    }
    /// Vertical floor masses (gravity load)/g (t) (spec item 2).
    pub fn gravity_masses(&self) -> Vec<f64> {
        self.loads.gravity_load_kn.iter().map(|w| w / self.loads.g_m_s2).collect()
    }
    /// Σ W_i/g (t), the mass σ refers to.
    pub fn total_seismic_mass(&self) -> f64 {
        self.seismic_masses().iter().sum()
    }
    /// Σ gravity loads (kN).
    pub fn total_gravity_load(&self) -> f64 {
        self.loads.gravity_load_kn.iter().sum()
    }

    // ---------------------------------------------------------------- base fibres
    /// Neutral-axis depth c = ratio·l_w (m).
    pub fn neutral_axis_depth(&self) -> f64 {
        self.base.neutral_axis_ratio * self.geometry.wall_length_m
    }
    /// L_e = 65 (l_w/c − 1) mm (eq 7.14), returned in m.
    pub fn effective_length(&self) -> f64 {
        0.065 * (1.0 / self.base.neutral_axis_ratio - 1.0)
    }
    /// Fibre modulus E_par/L_e (kN/m³): fibre stress per metre of gap closure.
    pub fn fibre_modulus(&self) -> f64 {
        self.materials.timber_modulus_kpa / self.effective_length()
    }
    /// K_t = E_par·A_w/L_e (kN/m), eq 7.28.
    pub fn base_axial_stiffness(&self) -> f64 {
        self.fibre_modulus() * self.wall_area()
    }
    /// F_y,t = f_y,t·A_w (kN), eq 7.29.
    pub fn base_axial_strength(&self) -> f64 {
        self.materials.timber_yield_stress_kpa * self.wall_area()
    }
    /// Fibre yield displacement f_y,t·L_e/E_par (m).
    pub fn fibre_yield_displacement(&self) -> f64 {
        self.materials.timber_yield_stress_kpa / self.fibre_modulus()
    }
    /// Fibre positions from the centreline (m) and areas (m²): Gauss–Lobatto points x_i·l_w/2,
    /// areas w_i·A_w/2.
    pub fn fibre_layout(&self) -> (Vec<f64>, Vec<f64>) {
        let (x, w) = gauss_lobatto(self.base.n_fibres);
        let half = 0.5 * self.geometry.wall_length_m;
        let a = 0.5 * self.wall_area();
        (x.iter().map(|xi| xi * half).collect(), w.iter().map(|wi| wi * a).collect())
    }

    // ---------------------------------------------------------------- post-tensioning
    /// Nominal initial strain T_pt0/(E_pt·A) (before the elastic-shortening iteration).
    pub fn tendon_nominal_initial_strain(&self) -> f64 {
        self.post_tensioning.target_force_kn / (self.materials.tendon_modulus_kpa * self.post_tensioning.area_m2)
    }
    /// T_pt0/(f_y,pt·A).
    pub fn tendon_initial_stress_ratio(&self) -> f64 {
        self.post_tensioning.target_force_kn / (self.materials.tendon_yield_stress_kpa * self.post_tensioning.area_m2)
    }

    // ---------------------------------------------------------------- dissipaters
    /// Distance of each dissipater from the centreline l_w/2 − y_s (m).
    pub fn dissipater_offset(&self) -> f64 {
        0.5 * self.geometry.wall_length_m - self.dissipaters.edge_distance_m
    }
    /// Yield force per side f_y,s·A_s (kN), eq 7.23.
    pub fn dissipater_yield_force(&self) -> f64 {
        self.materials.steel_yield_stress_kpa * self.dissipaters.area_per_side_m2
    }
    /// Yield deformation f_y,s/E_s·l'_ub + 2Δ_a (m), eq 7.22.
    pub fn dissipater_yield_deformation(&self) -> f64 {
        self.materials.steel_yield_stress_kpa / self.materials.steel_modulus_kpa * self.dissipaters.unbonded_length_m
            + 2.0 * self.dissipaters.anchorage_slip_per_end_m
    }
    /// Elastic stiffness per side F_y/Δ_y (kN/m) (anchorage slip lumped as flexibility).
    pub fn dissipater_stiffness(&self) -> f64 {
        self.dissipater_yield_force() / self.dissipater_yield_deformation()
    }

    // ---------------------------------------------------------------- soil
    /// G_soil = ρ V_s² (kPa).
    pub fn soil_shear_modulus(&self) -> f64 {
        self.soil.density_t_m3 * self.soil.shear_wave_velocity_m_s.powi(2)
    }
    /// Equivalent radii (m) of the footing 2B = l_w, e = b_b (spec item 5): translation (equal
    /// area) √(2B·e/π) and rocking (equal inertia) (e(2B)³/(3π))^¼.
    pub fn foundation_radii(&self) -> (f64, f64) {
        let (l, e) = (self.geometry.wall_length_m, self.geometry.wall_thickness_m);
        ((l * e / std::f64::consts::PI).sqrt(), (e * l.powi(3) / (3.0 * std::f64::consts::PI)).powf(0.25))
    }
    /// Soil stiffnesses (K_h, K_v, K_r) of eq 6.3 with J = 1 (kN/m, kN/m, kN·m/rad).
    pub fn soil_stiffness(&self) -> (f64, f64, f64) {
        let g = self.soil_shear_modulus();
        let nu = self.soil.poisson_ratio;
        let (r0, rr) = self.foundation_radii();
        (8.0 * g * r0 / (2.0 - nu), 4.0 * g * r0 / (1.0 - nu), 8.0 * g * rr.powi(3) / (3.0 * (1.0 - nu)))
    }
    /// Soil dashpots (C_h, C_v, C_r) (kN·s/m, kN·s/m, kN·m·s/rad): C = 2ξ√(K m_t) with ξ of eq
    /// 6.4–6.5 — m_t cancels: C_v = 3.4 R0² ρ V_s/(1−ν), C_h = 4.64 R0² ρ V_s/(2−ν), C_r = 0.
    pub fn soil_damping(&self) -> (f64, f64, f64) {
        let (rho, vs, nu) = (self.soil.density_t_m3, self.soil.shear_wave_velocity_m_s, self.soil.poisson_ratio);
        let (r0, _) = self.foundation_radii();
        (2.0 * 0.29 * 8.0 * rho * vs * r0 * r0 / (2.0 - nu), 2.0 * 0.425 * 4.0 * rho * vs * r0 * r0 / (1.0 - nu), 0.0)
    }

    // ---------------------------------------------------------------- inerter
    /// Inertance m_r = σ·Σm_i (t) of a configuration.
    pub fn inertance(&self, configuration: &Configuration) -> f64 {
        configuration.apparent_mass_ratio * self.total_seismic_mass()
    }
    /// Fuse elastic stiffness E_s·A/l (kN/m).
    pub fn fuse_stiffness(&self, fuse: &Fuse) -> f64 {
        self.materials.steel_modulus_kpa * fuse.area_m2 / fuse.unbonded_length_m
    }
    /// Fuse yield force f_y,s·A (kN).
    pub fn fuse_yield_force(&self, fuse: &Fuse) -> f64 {
        self.materials.steel_yield_stress_kpa * fuse.area_m2
    }
}

/// Gauss–Lobatto points on [−1, 1] (ascending) and weights (Σw = 2) for `n ≥ 2` points: the end
/// points and the roots of P'_{n−1}, by Newton iteration on Legendre recurrences.
pub fn gauss_lobatto(n: usize) -> (Vec<f64>, Vec<f64>) {
    let n = n.max(2);
    let deg = n - 1;
    let mut x: Vec<f64> = (0..n).map(|i| -(std::f64::consts::PI * i as f64 / deg as f64).cos()).collect();
    let mut p = vec![0.0; n + 1];
    let mut w = vec![0.0; n];
    for (i, xi) in x.iter_mut().enumerate() {
        for _ in 0..100 {
            // P_0..P_deg at xi
            p[0] = 1.0;
            p[1] = *xi;
            for k in 2..=deg {
                p[k] = ((2 * k - 1) as f64 * *xi * p[k - 1] - (k - 1) as f64 * p[k - 2]) / k as f64;
            }
            let dx = (*xi * p[deg] - p[deg - 1]) / (n as f64 * p[deg]);
            *xi -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        p[0] = 1.0;
        p[1] = *xi;
        for k in 2..=deg {
            p[k] = ((2 * k - 1) as f64 * *xi * p[k - 1] - (k - 1) as f64 * p[k - 2]) / k as f64;
        }
        w[i] = 2.0 / ((deg * n) as f64 * p[deg] * p[deg]);
    }
    x[0] = -1.0;
    x[n - 1] = 1.0;
    (x, w)
}
