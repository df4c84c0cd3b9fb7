//! Building description ([`BuildingSpec`], TOML) and the complete wall design ([`design`],
//! [`WallDesign`]) with the thesis tables, the archetype TOML and plain tables for reports.

use crate::ddbd::{self, DesignForces, SubstituteStructure, WallDeformation, FLAG_AREA_CORRECTION};
use crate::error::{invalid, non_negative, positive, DesignError};
use crate::inerter::{self, BallScrewGeometry, BallScrewInerter, BarGroup, ConnectorCapacity, PlateLayout, ScrewConnectionSpec};
use crate::section::{select_bar_diameter, Reinforcement, RockingSection, SectionState};
use crate::spectrum::{DampingCorrection, ElasticSpectrum, GroundType, PeriodRule, SpectrumType};
use rockfrag_fibre::{Base, Configuration, Damping, Dissipaters, Fuse, Geometry, Loads, Materials, PostTensioning, Soil, WallArchetype};
use serde::{Deserialize, Serialize};

/// `[geometry]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// Number of storeys n.
    pub storeys: usize,
    /// Inter-storey height [m].
    pub storey_height_m: f64,
}

/// `[loads.area]`: seismic weights from area loads (thesis §7.2, Table 7.1; EN 1998-1 §3.4.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaLoads {
    /// Tributary floor area per wall [m²].
    pub tributary_area_m2: f64,
    /// Permanent load G_k [kPa].
    pub permanent_kpa: f64,
    /// Variable load Q_k of a typical storey [kPa].
    pub variable_kpa: f64,
    /// Variable load of the roof [kPa].
    pub roof_variable_kpa: f64,
    /// ψ_2 (EN 1990 Table A1.1).
    pub psi_2: f64,
    /// φ of typical storeys (EN 1998-1 §4.2.4).
    pub phi_storeys: f64,
    /// φ of the roof.
    pub phi_roof: f64,
    /// Gravity load per wall as a fraction of its seismic weight (thesis: (1/16)/(30/120) = 0.25).
    pub gravity_fraction: f64,
}

/// `[loads.per_floor]`: explicit weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FloorLoads {
    /// Seismic weight per floor [kN], floor 1 first.
    pub seismic_weight_kn: Vec<f64>,
    /// Gravity load carried by the wall per floor [kN].
    pub gravity_load_kn: Vec<f64>,
}

/// `[loads]`: exactly one of `area` and `per_floor`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadsSpec {
    /// Gravitational acceleration [m/s²].
    pub g_m_s2: f64,
    /// Area loads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area: Option<AreaLoads>,
    /// Explicit per-floor loads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub per_floor: Option<FloorLoads>,
}

/// `[site]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiteSpec {
    /// Design ground acceleration a_g [g].
    pub peak_ground_acceleration_g: f64,
    /// Ground type A–E.
    pub ground_type: GroundType,
    /// Spectrum type.
    pub spectrum_type: SpectrumType,
    /// Damping correction of the spectrum.
    pub damping_correction: DampingCorrection,
}

/// `[performance]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerformanceSpec {
    /// Roof drift ratio θ_d (thesis: 0.012).
    pub roof_drift: f64,
    /// γ_LS of eq 7.10 (1.0 serviceability, 1.25 ultimate); used only with
    /// `wall_deformation = "eq_7_10_times_he"`.
    pub limit_state_factor: f64,
    /// Elastic wall deformation Δ_w,e of eq 7.9: `"cantilever"` (default: the wall's flexural +
    /// shear deflection at H_e under the eq 7.6 forces at first dissipater yield) or
    /// `"eq_7_10_times_he"` (eq 7.10 as printed × H_e); see [`WallDeformation`].
    #[serde(default)]
    pub wall_deformation: WallDeformation,
    /// Include the footing's rotation on the soil of `[model.soil]` in the base rotation at
    /// yield of eq 7.9, θ_f = M(θ_y)/K_r (eq 6.3, [`ddbd::foundation_rocking_stiffness`]);
    /// default true (the thesis verifies its design with a pushover of the model on soil, §7.4).
    #[serde(default = "default_true")]
    pub foundation_rotation: bool,
    /// Re-centring ratio λ (eq 7.25).
    pub recentring_ratio: f64,
    /// P-Δ coefficient C in M_d = V_b H_e + C Σ W_i Δ_i (0: thesis eq 7.4–7.6 as written).
    pub p_delta_coefficient: f64,
}

/// `[damping]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// Elastic damping ratio ξ_el (thesis: 0.02, Marriott).
    pub elastic: f64,
    /// Correction κ applied to the Jacobsen area-based ratio (default 0.186/0.35).
    #[serde(default = "default_area_correction")]
    pub area_correction_factor: f64,
    /// Prescribed ξ_eq, bypassing the damping model (for checking the downstream chain).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prescribed: Option<f64>,
}

fn default_true() -> bool {
    true
}

fn default_area_correction() -> f64 {
    FLAG_AREA_CORRECTION
}

/// `[materials]` (kPa) and design limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialsSpec {
    /// E_par [kPa].
    pub timber_modulus_kpa: f64,
    /// G [kPa].
    pub timber_shear_modulus_kpa: f64,
    /// f_y,t [kPa].
    pub timber_yield_stress_kpa: f64,
    /// E_pt [kPa].
    pub tendon_modulus_kpa: f64,
    /// f_y,pt [kPa].
    pub tendon_yield_stress_kpa: f64,
    /// E_s [kPa].
    pub steel_modulus_kpa: f64,
    /// f_y,s [kPa].
    pub steel_yield_stress_kpa: f64,
    /// Tendon stress limit at θ_imp as a fraction of f_y,pt (0.9).
    pub tendon_stress_limit: f64,
    /// Service timber stress limit (T_pt,0 + N)/A_w as a fraction of f_y,t (0.4).
    pub timber_service_stress_limit: f64,
    /// Dissipater strain limit (0.05).
    pub dissipater_strain_limit: f64,
    /// Timber strain limit ε_c/ε_y,t (2, eq 7.17).
    pub timber_strain_limit: f64,
}

/// One wall geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallCandidate {
    /// l_w [m].
    pub length_m: f64,
    /// b_b [m].
    pub thickness_m: f64,
}

/// `[wall]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallSpec {
    /// Candidate walls in order of preference; one entry = a fixed wall.
    pub candidates: Vec<WallCandidate>,
    /// A_v/A_w (5/6).
    pub shear_area_factor: f64,
}

/// `[post_tensioning]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PostTensioningSpec {
    /// Area of one cable [m²].
    pub cable_area_m2: f64,
    /// Number of cables; absent: the least satisfying the tendon stress limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cables: Option<usize>,
}

/// `[dissipaters]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DissipaterSpec {
    /// Bars per side.
    pub bars_per_side: usize,
    /// y_s = y'_s from each edge [m].
    pub edge_distance_m: f64,
    /// l'_ub [m]; absent: the least multiple of `unbonded_length_step_m` meeting the strain limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unbonded_length_m: Option<f64>,
    /// Rounding step of the automatic l'_ub [m].
    pub unbonded_length_step_m: f64,
    /// Δ_a per anchorage [m].
    pub anchorage_slip_per_end_m: f64,
    /// Available bar diameters [mm], ascending.
    pub bar_diameters_mm: Vec<f64>,
}

/// Device geometry for one apparent mass ratio.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeviceSpec {
    /// σ of the pair.
    pub apparent_mass_ratio: f64,
    /// L_s [mm].
    pub lead_mm: f64,
    /// α_g.
    pub gear_ratio: f64,
    /// R_f [m].
    pub flywheel_radius_m: f64,
}

/// One inerter configuration of the assessment (Table 7.9, 7.11).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfigurationSpec {
    /// Name (e.g. "inerter", "clutched").
    pub name: String,
    /// σ.
    pub apparent_mass_ratio: f64,
    /// Clutched pair.
    pub clutched: bool,
    /// Characteristic inerter force E_k [kN] from response-history analysis (thesis Fig 7.27);
    /// absent: no fuse (rigid connection) and no plate design.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub characteristic_force_kn: Option<f64>,
    /// Screw rows of the plate; absent: fewest screws.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub screw_rows: Option<usize>,
    /// Fuse bars chosen by the designer (thesis Table 7.9); absent: the least-area combination
    /// of `[inerter.fuse]` with f_y A ≥ E_d. A choice with f_y A < E_d is an error.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuse_bars: Option<FuseBarsSpec>,
}

/// `fuse_bars = { count = 3, diameter_mm = 16.0 }` of a configuration: n equal bars.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuseBarsSpec {
    /// Number of bars.
    pub count: usize,
    /// Bar diameter [mm].
    pub diameter_mm: f64,
}

/// `[inerter.fuse]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuseSpec {
    /// l'_ub of the buckling-restrained bars [m].
    pub unbonded_length_m: f64,
    /// γ_I (EN 1998-1 §4.2.5).
    pub importance_factor: f64,
    /// Largest number of bars.
    pub max_bars: usize,
    /// Available diameters [mm].
    pub bar_diameters_mm: Vec<f64>,
}

/// `[inerter]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InerterSpec {
    /// σ values of the pre-dimensioning (Table 7.7) and device design (Table 7.8).
    pub preliminary_mass_ratios: Vec<f64>,
    /// Ball-screw efficiency η (0.95).
    pub efficiency: f64,
    /// Flywheel steel density ρ_s [t/m³] (8).
    pub steel_density_t_m3: f64,
    /// Rounding step of e_f [m].
    pub flywheel_thickness_step_m: f64,
    /// Device geometry when no `devices` entry matches σ.
    pub default_device: BallScrewGeometry,
    /// Device geometry per σ.
    #[serde(default)]
    pub devices: Vec<DeviceSpec>,
    /// Configurations.
    #[serde(default)]
    pub configurations: Vec<ConfigurationSpec>,
    /// Fuse bars.
    pub fuse: FuseSpec,
}

/// `[soil]` of the numerical model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoilSpec {
    /// V_s [m/s].
    pub shear_wave_velocity_m_s: f64,
    /// ρ [t/m³].
    pub density_t_m3: f64,
    /// ν.
    pub poisson_ratio: f64,
}

/// `[model]`: primary data of the fibre model that the design does not use.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Base fibres.
    pub n_fibres: usize,
    /// c/l_w for L_e of eq 7.14.
    pub neutral_axis_ratio: f64,
    /// Soil.
    pub soil: SoilSpec,
    /// Rayleigh damping ratio.
    pub damping_ratio: f64,
    /// Rayleigh modes.
    pub damping_modes: Vec<usize>,
}

/// A building: everything needed to design one post-tensioned CLT wall and its inerters.
/// Validated on deserialisation and by [`design`]. The file format (`buildings/README.md`):
///
#[doc = include_str!("../buildings/README.md")]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawBuildingSpec")]
pub struct BuildingSpec {
    /// Identifier.
    pub name: String,
    /// Free text.
    pub description: String,
    /// Storeys.
    pub geometry: GeometrySpec,
    /// Loads.
    pub loads: LoadsSpec,
    /// Site.
    pub site: SiteSpec,
    /// Targets.
    pub performance: PerformanceSpec,
    /// Damping model.
    pub damping: DampingSpec,
    /// Materials and limits.
    pub materials: MaterialsSpec,
    /// Wall geometry.
    pub wall: WallSpec,
    /// Tendons.
    pub post_tensioning: PostTensioningSpec,
    /// Dissipaters.
    pub dissipaters: DissipaterSpec,
    /// Inerters.
    pub inerter: InerterSpec,
    /// EC5 plate connection.
    pub connection: ScrewConnectionSpec,
    /// Fibre-model data.
    pub model: ModelSpec,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBuildingSpec {
    name: String,
    description: String,
    geometry: GeometrySpec,
    loads: LoadsSpec,
    site: SiteSpec,
    performance: PerformanceSpec,
    damping: DampingSpec,
    materials: MaterialsSpec,
    wall: WallSpec,
    post_tensioning: PostTensioningSpec,
    dissipaters: DissipaterSpec,
    inerter: InerterSpec,
    connection: ScrewConnectionSpec,
    model: ModelSpec,
}

impl TryFrom<RawBuildingSpec> for BuildingSpec {
    type Error = DesignError;
    fn try_from(r: RawBuildingSpec) -> Result<Self, DesignError> {
        let s = BuildingSpec {
            name: r.name,
            description: r.description,
            geometry: r.geometry,
            loads: r.loads,
            site: r.site,
            performance: r.performance,
            damping: r.damping,
            materials: r.materials,
            wall: r.wall,
            post_tensioning: r.post_tensioning,
            dissipaters: r.dissipaters,
            inerter: r.inerter,
            connection: r.connection,
            model: r.model,
        };
        s.validate()?;
        Ok(s)
    }
}

fn fraction(field: &str, v: f64) -> Result<f64, DesignError> {
    if v.is_finite() && v > 0.0 && v <= 1.0 {
        Ok(v)
    } else {
        Err(invalid(field, v, "must be in (0, 1]"))
    }
}

fn ascending(field: &str, v: &[f64]) -> Result<(), DesignError> {
    if v.is_empty() || v.iter().any(|d| !(d.is_finite() && *d > 0.0)) || v.windows(2).any(|w| w[1] <= w[0]) {
        return Err(invalid(field, v, "must be a non-empty, strictly ascending list of positive values"));
    }
    Ok(())
}

impl BuildingSpec {
    /// Parse and validate TOML text.
    pub fn from_toml_str(text: &str) -> Result<Self, DesignError> {
        toml::from_str(text).map_err(|e| DesignError::Parse { message: e.to_string() })
    }

    /// The thesis building with 3, 6 or 9 storeys (`buildings/thesis_{n}_storey.toml`).
    pub fn thesis(storeys: usize) -> Result<Self, DesignError> {
        let text = match storeys {
            3 => include_str!("../buildings/thesis_3_storey.toml"),
            6 => include_str!("../buildings/thesis_6_storey.toml"),
            9 => include_str!("../buildings/thesis_9_storey.toml"),
            _ => return Err(DesignError::UnknownThesisBuilding { storeys }),
        };
        Self::from_toml_str(text)
    }

    /// Serialise to TOML.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Check every field; errors name the field by its dotted TOML path.
    pub fn validate(&self) -> Result<(), DesignError> {
        let n = self.geometry.storeys;
        if n == 0 || n > 100 {
            return Err(invalid("geometry.storeys", n, "must be between 1 and 100"));
        }
        positive("geometry.storey_height_m", self.geometry.storey_height_m)?;
        positive("loads.g_m_s2", self.loads.g_m_s2)?;
        match (&self.loads.area, &self.loads.per_floor) {
            (Some(a), None) => {
                positive("loads.area.tributary_area_m2", a.tributary_area_m2)?;
                positive("loads.area.permanent_kpa", a.permanent_kpa)?;
                non_negative("loads.area.variable_kpa", a.variable_kpa)?;
                non_negative("loads.area.roof_variable_kpa", a.roof_variable_kpa)?;
                non_negative("loads.area.psi_2", a.psi_2)?;
                non_negative("loads.area.phi_storeys", a.phi_storeys)?;
                non_negative("loads.area.phi_roof", a.phi_roof)?;
                non_negative("loads.area.gravity_fraction", a.gravity_fraction)?;
            }
            (None, Some(f)) => {
                if f.seismic_weight_kn.len() != n {
                    return Err(invalid("loads.per_floor.seismic_weight_kn", f.seismic_weight_kn.len(), "must have one entry per storey"));
                }
                if f.gravity_load_kn.len() != n {
                    return Err(invalid("loads.per_floor.gravity_load_kn", f.gravity_load_kn.len(), "must have one entry per storey"));
                }
                for w in &f.seismic_weight_kn {
                    positive("loads.per_floor.seismic_weight_kn", *w)?;
                }
                for w in &f.gravity_load_kn {
                    non_negative("loads.per_floor.gravity_load_kn", *w)?;
                }
            }
            _ => return Err(invalid("loads", "area/per_floor", "exactly one of [loads.area] and [loads.per_floor] is required")),
        }
        positive("site.peak_ground_acceleration_g", self.site.peak_ground_acceleration_g)?;
        let drift = positive("performance.roof_drift", self.performance.roof_drift)?;
        if drift > 0.1 {
            return Err(invalid("performance.roof_drift", drift, "must be <= 0.1"));
        }
        positive("performance.limit_state_factor", self.performance.limit_state_factor)?;
        positive("performance.recentring_ratio", self.performance.recentring_ratio)?;
        non_negative("performance.p_delta_coefficient", self.performance.p_delta_coefficient)?;
        non_negative("damping.elastic", self.damping.elastic)?;
        positive("damping.area_correction_factor", self.damping.area_correction_factor)?;
        if let Some(x) = self.damping.prescribed {
            non_negative("damping.prescribed", x)?;
        }
        let m = &self.materials;
        positive("materials.timber_modulus_kpa", m.timber_modulus_kpa)?;
        positive("materials.timber_shear_modulus_kpa", m.timber_shear_modulus_kpa)?;
        positive("materials.timber_yield_stress_kpa", m.timber_yield_stress_kpa)?;
        positive("materials.tendon_modulus_kpa", m.tendon_modulus_kpa)?;
        positive("materials.tendon_yield_stress_kpa", m.tendon_yield_stress_kpa)?;
        positive("materials.steel_modulus_kpa", m.steel_modulus_kpa)?;
        positive("materials.steel_yield_stress_kpa", m.steel_yield_stress_kpa)?;
        fraction("materials.tendon_stress_limit", m.tendon_stress_limit)?;
        fraction("materials.timber_service_stress_limit", m.timber_service_stress_limit)?;
        positive("materials.dissipater_strain_limit", m.dissipater_strain_limit)?;
        positive("materials.timber_strain_limit", m.timber_strain_limit)?;
        if self.wall.candidates.is_empty() {
            return Err(invalid("wall.candidates", "[]", "at least one wall is required"));
        }
        for c in &self.wall.candidates {
            positive("wall.candidates.length_m", c.length_m)?;
            positive("wall.candidates.thickness_m", c.thickness_m)?;
            if self.dissipaters.edge_distance_m >= 0.5 * c.length_m {
                return Err(invalid("dissipaters.edge_distance_m", self.dissipaters.edge_distance_m, "must be less than half of every candidate wall length"));
            }
        }
        fraction("wall.shear_area_factor", self.wall.shear_area_factor)?;
        positive("post_tensioning.cable_area_m2", self.post_tensioning.cable_area_m2)?;
        if self.post_tensioning.cables == Some(0) {
            return Err(invalid("post_tensioning.cables", 0, "must be >= 1"));
        }
        let d = &self.dissipaters;
        if d.bars_per_side == 0 {
            return Err(invalid("dissipaters.bars_per_side", 0, "must be >= 1"));
        }
        positive("dissipaters.edge_distance_m", d.edge_distance_m)?;
        if let Some(l) = d.unbonded_length_m {
            positive("dissipaters.unbonded_length_m", l)?;
        }
        positive("dissipaters.unbonded_length_step_m", d.unbonded_length_step_m)?;
        non_negative("dissipaters.anchorage_slip_per_end_m", d.anchorage_slip_per_end_m)?;
        ascending("dissipaters.bar_diameters_mm", &d.bar_diameters_mm)?;
        let i = &self.inerter;
        for s in &i.preliminary_mass_ratios {
            positive("inerter.preliminary_mass_ratios", *s)?;
        }
        fraction("inerter.efficiency", i.efficiency)?;
        positive("inerter.steel_density_t_m3", i.steel_density_t_m3)?;
        non_negative("inerter.flywheel_thickness_step_m", i.flywheel_thickness_step_m)?;
        positive("inerter.default_device.lead_mm", i.default_device.lead_mm)?;
        positive("inerter.default_device.gear_ratio", i.default_device.gear_ratio)?;
        positive("inerter.default_device.flywheel_radius_m", i.default_device.flywheel_radius_m)?;
        for dv in &i.devices {
            positive("inerter.devices.apparent_mass_ratio", dv.apparent_mass_ratio)?;
            positive("inerter.devices.lead_mm", dv.lead_mm)?;
            positive("inerter.devices.gear_ratio", dv.gear_ratio)?;
            positive("inerter.devices.flywheel_radius_m", dv.flywheel_radius_m)?;
        }
        for c in &i.configurations {
            non_negative("inerter.configurations.apparent_mass_ratio", c.apparent_mass_ratio)?;
            if let Some(e) = c.characteristic_force_kn {
                positive("inerter.configurations.characteristic_force_kn", e)?;
            }
            if c.screw_rows == Some(0) {
                return Err(invalid("inerter.configurations.screw_rows", 0, "must be >= 1"));
            }
            if let Some(b) = c.fuse_bars {
                if b.count == 0 {
                    return Err(invalid("inerter.configurations.fuse_bars.count", 0, "must be >= 1"));
                }
                positive("inerter.configurations.fuse_bars.diameter_mm", b.diameter_mm)?;
                if c.characteristic_force_kn.is_none() {
                    return Err(invalid("inerter.configurations.fuse_bars", &c.name, "needs characteristic_force_kn (no fuse is designed without E_k)"));
                }
            }
        }
        positive("inerter.fuse.unbonded_length_m", i.fuse.unbonded_length_m)?;
        positive("inerter.fuse.importance_factor", i.fuse.importance_factor)?;
        if i.fuse.max_bars == 0 {
            return Err(invalid("inerter.fuse.max_bars", 0, "must be >= 1"));
        }
        ascending("inerter.fuse.bar_diameters_mm", &i.fuse.bar_diameters_mm)?;
        self.connection.validate()?;
        if self.model.n_fibres < 2 {
            return Err(invalid("model.n_fibres", self.model.n_fibres, "must be >= 2"));
        }
        fraction("model.neutral_axis_ratio", self.model.neutral_axis_ratio)?;
        positive("model.soil.shear_wave_velocity_m_s", self.model.soil.shear_wave_velocity_m_s)?;
        positive("model.soil.density_t_m3", self.model.soil.density_t_m3)?;
        let nu = self.model.soil.poisson_ratio;
        if !(nu.is_finite() && (0.0..0.5).contains(&nu)) {
            return Err(invalid("model.soil.poisson_ratio", nu, "must be in [0, 0.5)"));
        }
        non_negative("model.damping_ratio", self.model.damping_ratio)?;
        Ok(())
    }

    /// Floor heights h_i [m], floor 1 first.
    pub fn floor_heights(&self) -> Vec<f64> {
        (1..=self.geometry.storeys).map(|i| i as f64 * self.geometry.storey_height_m).collect()
    }

    /// Seismic weights W_i and gravity loads P_i per floor [kN] (Table 7.1).
    pub fn floor_loads(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.geometry.storeys;
        if let Some(f) = &self.loads.per_floor {
            return (f.seismic_weight_kn.clone(), f.gravity_load_kn.clone());
        }
        let Some(a) = &self.loads.area else { return (vec![], vec![]) };
        let w: Vec<f64> = (0..n)
            .map(|i| {
                let (q, phi) = if i + 1 == n { (a.roof_variable_kpa, a.phi_roof) } else { (a.variable_kpa, a.phi_storeys) };
                (a.permanent_kpa + phi * a.psi_2 * q) * a.tributary_area_m2
            })
            .collect();
        let p = w.iter().map(|x| x * a.gravity_fraction).collect();
        (w, p)
    }
}

/// Table 7.2: the substitute SDOF structure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SdofTable {
    /// Δ_d [m].
    pub design_displacement: f64,
    /// m_e [t].
    pub effective_mass: f64,
    /// H_e [m].
    pub effective_height: f64,
    /// T_e [s].
    pub effective_period: f64,
    /// ξ_eq.
    pub equivalent_damping: f64,
    /// Jacobsen area-based hysteretic ratio before correction.
    pub jacobsen_damping: f64,
    /// Rule that gave T_e.
    pub period_rule: PeriodRule,
    /// K_e [kN/m].
    pub effective_stiffness: f64,
    /// θ_y [rad] (first dissipater yield).
    pub yield_rotation: f64,
    /// Footing rotation on the soil at first yield, θ_f = M(θ_y)/K_r [rad] (0 when
    /// `performance.foundation_rotation = false`).
    pub foundation_rotation: f64,
    /// Section moment at θ_y, M(θ_y) [kN·m] (the base moment of the forces that deform the
    /// wall elastically at first yield).
    pub yield_moment: f64,
    /// Δ_w,e [m]: elastic wall deformation at H_e at first yield (eq 7.9; see
    /// [`WallDeformation`]).
    pub wall_elastic_deformation: f64,
    /// Δ_y,e = (θ_y + θ_f) H_e + Δ_w,e [m] (eq 7.9).
    pub yield_displacement: f64,
    /// Roof drift at first dissipater yield, θ_y + θ_f + Δ_w(h_n)/h_n (what a pushover of the
    /// designed wall shows; with `eq_7_10_times_he`, Δ_w(h_n) = Δ_w,e h_n/H_e).
    pub yield_roof_drift: f64,
    /// μ = Δ_d/Δ_y,e.
    pub ductility: f64,
    /// k_el (eq 7.8).
    pub elastic_contribution: f64,
    /// Floor displacements Δ_i [m].
    pub floor_displacements: Vec<f64>,
    /// Floor forces F_i [kN].
    pub floor_forces: Vec<f64>,
}

/// Table 7.3: design forces of the base section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForcesTable {
    /// V_b [kN].
    pub base_shear: f64,
    /// M_d [kN·m].
    pub design_moment: f64,
    /// λ.
    pub recentring_ratio: f64,
    /// M_pt + M_w = λ M_s [kN·m].
    pub moment_tendon_gravity: f64,
    /// M_s = M_d/(1+λ) [kN·m].
    pub moment_dissipaters: f64,
}

/// Table 7.5: post-tensioned wall.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WallTable {
    /// l_w [m].
    pub length: f64,
    /// b_b [m].
    pub thickness: f64,
    /// Number of cables.
    pub cables: usize,
    /// A_pt,i [m²].
    pub cable_area: f64,
    /// A_pt [m²].
    pub tendon_area: f64,
    /// T_pt,0 [kN].
    pub initial_tendon_force: f64,
    /// Imposed rotation θ_imp = (1 − k_el) θ_d [rad].
    pub imposed_rotation: f64,
}

/// Table 7.6: external dissipaters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DissipaterTable {
    /// Bars per side.
    pub bars_per_side: usize,
    /// φ_s [mm].
    pub diameter_mm: f64,
    /// Required A_s [m²].
    pub required_area: f64,
    /// Provided A_s = A'_s [m²].
    pub area_per_side: f64,
    /// l'_ub [m].
    pub unbonded_length: f64,
    /// y_s = y'_s [m].
    pub edge_distance: f64,
}

/// Design limit checks at θ_imp with the provided reinforcement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignChecks {
    /// T_pt/(A_pt f_y,pt) and its limit.
    pub tendon_stress_ratio: (f64, f64),
    /// (T_pt,0 + N)/(A_w f_y,t) and its limit.
    pub timber_service_stress_ratio: (f64, f64),
    /// Largest dissipater strain and its limit.
    pub dissipater_strain: (f64, f64),
    /// ε_c/ε_y,t and its limit.
    pub timber_strain_ratio: (f64, f64),
}

impl DesignChecks {
    /// First violated limit, if any.
    pub fn violation(&self) -> Option<String> {
        let items = [
            ("tendon stress ratio", self.tendon_stress_ratio),
            ("timber service stress ratio", self.timber_service_stress_ratio),
            ("dissipater strain", self.dissipater_strain),
            ("timber strain ratio", self.timber_strain_ratio),
        ];
        items.iter().find(|(_, (v, l))| v > l).map(|(n, (v, l))| format!("{n} {v:.4} > {l:.4}"))
    }
}

/// Table 7.7 row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PredimensionRow {
    /// σ.
    pub apparent_mass_ratio: f64,
    /// φ (eq 7.34).
    pub rotation_factor: f64,
    /// k_el.
    pub elastic_contribution: f64,
    /// φ_el (eq 7.36).
    pub displacement_factor: f64,
}

/// Table 7.8 row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DeviceRow {
    /// σ of the pair.
    pub apparent_mass_ratio: f64,
    /// Target m_r per device [t] = σ Σm / 2.
    pub target_mass_per_device: f64,
    /// Designed device.
    pub device: BallScrewInerter,
}

/// Table 7.9 row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FuseRow {
    /// Configuration name.
    pub name: String,
    /// Clutched.
    pub clutched: bool,
    /// σ.
    pub apparent_mass_ratio: f64,
    /// E_d = γ_I E_k [kN].
    pub design_force: f64,
    /// Bars.
    pub bars: BarGroup,
    /// l'_ub [m].
    pub unbonded_length: f64,
}

/// Table 7.11 row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConnectionRow {
    /// Configuration name.
    pub name: String,
    /// Clutched.
    pub clutched: bool,
    /// σ.
    pub apparent_mass_ratio: f64,
    /// V_d = E_d [kN].
    pub design_shear: f64,
    /// Layout (V_d,γ, rows, columns, plate).
    pub layout: PlateLayout,
}

/// Fixed-point iteration record (a status, never an error).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignConvergence {
    /// Converged within tolerance.
    pub converged: bool,
    /// Iterations performed.
    pub iterations: usize,
    /// Last change of k_el.
    pub k_el_change: f64,
    /// Last change of ξ_eq.
    pub damping_change: f64,
    /// The automatic cable count and l'_ub were frozen (at the largest values of the last few
    /// iterations) because the fixed point cycled between neighbouring discrete choices.
    pub discrete_choices_frozen: bool,
}

/// Complete design of one wall.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WallDesign {
    /// Building name.
    pub name: String,
    /// Description.
    pub description: String,
    /// Seismic weights [kN].
    pub seismic_weights: Vec<f64>,
    /// Gravity loads [kN].
    pub gravity_loads: Vec<f64>,
    /// Floor heights [m].
    pub floor_heights: Vec<f64>,
    /// Table 7.2.
    pub sdof: SdofTable,
    /// Table 7.3.
    pub forces: ForcesTable,
    /// Table 7.5.
    pub wall: WallTable,
    /// Table 7.6.
    pub dissipaters: DissipaterTable,
    /// Section state at θ_imp with the provided reinforcement.
    pub section: SectionState,
    /// Limit checks.
    pub checks: DesignChecks,
    /// Table 7.7.
    pub predimension: Vec<PredimensionRow>,
    /// Table 7.8.
    pub devices: Vec<DeviceRow>,
    /// Table 7.9.
    pub fuses: Vec<FuseRow>,
    /// EC5 capacity of one connector (eq 7.44–7.48).
    pub connector: ConnectorCapacity,
    /// Table 7.11.
    pub connections: Vec<ConnectionRow>,
    /// Iteration status.
    pub convergence: DesignConvergence,
    /// Copy of the specification (archetype emission).
    pub spec: BuildingSpec,
}

/// Column values of a [`DesignTable`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ColumnValues {
    /// Numbers.
    Numbers(Vec<f64>),
    /// Text.
    Text(Vec<String>),
}

/// One column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignColumn {
    /// Name.
    pub name: String,
    /// Unit ("-" when dimensionless).
    pub unit: String,
    /// Values.
    pub values: ColumnValues,
}

/// A named table for Parquet or a report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignTable {
    /// Name (e.g. "table_7_2_sdof").
    pub name: String,
    /// Columns of equal length.
    pub columns: Vec<DesignColumn>,
}

fn num(name: &str, unit: &str, v: Vec<f64>) -> DesignColumn {
    DesignColumn { name: name.into(), unit: unit.into(), values: ColumnValues::Numbers(v) }
}
fn text(name: &str, v: Vec<String>) -> DesignColumn {
    DesignColumn { name: name.into(), unit: "-".into(), values: ColumnValues::Text(v) }
}

const MAX_ITERATIONS: usize = 200;
const FREEZE_AFTER: usize = 40;
const FREEZE_WINDOW: usize = 10;
const TOLERANCE: f64 = 1e-10;

struct Candidate {
    sub: SubstituteStructure,
    forces: DesignForces,
    damping: f64,
    jacobsen: f64,
    k_el: f64,
    yield_rotation: f64,
    foundation_rotation: f64,
    yield_moment: f64,
    wall_deformation: f64,
    yield_displacement: f64,
    yield_roof_drift: f64,
    ductility: f64,
    cables: usize,
    unbonded: f64,
    section: RockingSection,
    required_area: f64,
    initial_force: f64,
    rotation: f64,
    convergence: DesignConvergence,
}

fn section_for(spec: &BuildingSpec, wall: WallCandidate, gravity: f64, unbonded: f64) -> RockingSection {
    let m = &spec.materials;
    RockingSection {
        length: wall.length_m,
        thickness: wall.thickness_m,
        timber_modulus: m.timber_modulus_kpa,
        timber_yield_stress: m.timber_yield_stress_kpa,
        tendon_modulus: m.tendon_modulus_kpa,
        tendon_unbonded_length: spec.geometry.storeys as f64 * spec.geometry.storey_height_m,
        steel_modulus: m.steel_modulus_kpa,
        steel_yield_stress: m.steel_yield_stress_kpa,
        dissipater_edge_distance: spec.dissipaters.edge_distance_m,
        dissipater_unbonded_length: unbonded,
        anchorage_slip: spec.dissipaters.anchorage_slip_per_end_m,
        gravity_load: gravity,
    }
}

fn design_candidate(spec: &BuildingSpec, wall: WallCandidate, spectrum: &ElasticSpectrum) -> Result<Candidate, DesignError> {
    let (w, p) = spec.floor_loads();
    let g = spec.loads.g_m_s2;
    let masses: Vec<f64> = w.iter().map(|x| x / g).collect();
    let heights = spec.floor_heights();
    let gravity: f64 = p.iter().sum();
    let perf = &spec.performance;
    let lambda = perf.recentring_ratio;
    let ms_ratio = 1.0 / (1.0 + lambda);
    let m = &spec.materials;
    let ei = m.timber_modulus_kpa * wall.thickness_m * wall.length_m.powi(3) / 12.0;
    let ga = m.timber_shear_modulus_kpa * spec.wall.shear_area_factor * wall.thickness_m * wall.length_m;
    let hn = heights[heights.len() - 1];
    let soil = &spec.model.soil;
    let k_r = ddbd::foundation_rocking_stiffness(wall.length_m, wall.thickness_m, soil.density_t_m3, soil.shear_wave_velocity_m_s, soil.poisson_ratio)?;
    let xi_model = |mu: f64| -> Result<(f64, f64), DesignError> {
        let j = ddbd::flag_jacobsen_damping(mu, ms_ratio)?;
        Ok((spec.damping.prescribed.unwrap_or(spec.damping.elastic + spec.damping.area_correction_factor * j), j))
    };
    let mut k_el = 0.25;
    let (mut xi, mut jac) = xi_model(4.0)?;
    let mut conv = DesignConvergence { converged: false, iterations: 0, k_el_change: f64::NAN, damping_change: f64::NAN, discrete_choices_frozen: false };
    let mut unbonded = spec.dissipaters.unbonded_length_m.unwrap_or(0.3);
    // The automatic discrete choices (cable count, rounded l'_ub) can make the fixed point a
    // limit cycle between two neighbouring choices; after FREEZE_AFTER iterations they are
    // frozen at the largest value seen in the last FREEZE_WINDOW (more cables, longer fuse:
    // the conservative side) and the continuous part iterates on.
    let mut seen: Vec<(usize, f64)> = Vec::new();
    let mut frozen: Option<(usize, f64)> = None;
    loop {
        conv.iterations += 1;
        if frozen.is_none() && conv.iterations > FREEZE_AFTER {
            let recent = &seen[seen.len().saturating_sub(FREEZE_WINDOW)..];
            frozen = Some((recent.iter().map(|x| x.0).max().unwrap_or(1), recent.iter().map(|x| x.1).fold(unbonded, f64::max)));
            conv.discrete_choices_frozen = true;
        }
        if let Some((_, l)) = frozen {
            unbonded = l;
        }
        let sub = ddbd::substitute_structure(&masses, &heights, perf.roof_drift, k_el)?;
        let forces = ddbd::design_forces(&sub, &masses, &heights, &w, spectrum, xi, perf.p_delta_coefficient)?;
        let rotation = (1.0 - k_el) * perf.roof_drift;
        // cables: given, or the least count meeting the stress limit (T at θ_imp does not depend on A_pt)
        let cable = spec.post_tensioning.cable_area_m2;
        let mut section = section_for(spec, wall, gravity, unbonded);
        let mut sizing = section.size(rotation, forces.design_moment, lambda, cable)?;
        if spec.dissipaters.unbonded_length_m.is_none() && frozen.is_none() {
            for _ in 0..20 {
                let c = sizing.state.neutral_axis;
                let elong = rotation * (wall.length_m - spec.dissipaters.edge_distance_m - c) - 2.0 * spec.dissipaters.anchorage_slip_per_end_m;
                let step = spec.dissipaters.unbonded_length_step_m;
                let need = ((elong / m.dissipater_strain_limit) / step - 1e-9).ceil().max(1.0) * step;
                if (need - unbonded).abs() < 1e-12 {
                    break;
                }
                unbonded = need;
                section = section_for(spec, wall, gravity, unbonded);
                sizing = section.size(rotation, forces.design_moment, lambda, cable)?;
            }
        }
        let cables = match (spec.post_tensioning.cables, frozen) {
            (Some(c), _) => c,
            (None, Some((c, _))) => c,
            (None, None) => ((sizing.tendon_force / (m.tendon_stress_limit * m.tendon_yield_stress_kpa * cable)) - 1e-12).ceil().max(1.0) as usize,
        };
        seen.push((cables, unbonded));
        let area = cables as f64 * cable;
        let sizing = section.size(rotation, forces.design_moment, lambda, area)?;
        let reinf = Reinforcement { tendon_area: area, initial_tendon_force: sizing.initial_tendon_force, dissipater_area: sizing.dissipater_area };
        let yield_rotation = section.first_yield_rotation(&reinf)?;
        let yield_moment = section.analyse(yield_rotation, &reinf)?.moment;
        let he = sub.effective_height;
        let (wall_deformation, wall_roof) = match perf.wall_deformation {
            WallDeformation::Cantilever => {
                // eq 7.6 forces scaled to the base moment at first yield
                let pattern_moment: f64 = forces.floor_forces.iter().zip(&heights).map(|(f, h)| f * h).sum();
                let scale = yield_moment / pattern_moment;
                let fy: Vec<f64> = forces.floor_forces.iter().map(|f| f * scale).collect();
                (ddbd::cantilever_deflection(&fy, &heights, he, ei, ga)?, ddbd::cantilever_deflection(&fy, &heights, hn, ei, ga)?)
            }
            WallDeformation::Eq710TimesHe => {
                let d = ddbd::wall_elastic_deformation(perf.limit_state_factor, forces.base_shear, ms_ratio, he, ei, ga)?;
                (d, d * hn / he)
            }
        };
        let foundation_rotation = if perf.foundation_rotation { yield_moment / k_r } else { 0.0 };
        let base_rotation = yield_rotation + foundation_rotation;
        let yield_displacement = base_rotation * he + wall_deformation;
        let yield_roof_drift = base_rotation + wall_roof / hn;
        let ductility = sub.design_displacement / yield_displacement;
        if ductility <= 0.6 / 0.9 {
            // k_el = 0.1 + 0.6/μ ≥ 1 leaves no base rotation at the target drift (θ_imp = (1 − k_el) θ_d ≤ 0)
            return Err(DesignError::Infeasible {
                cause: format!(
                    "the wall yields only after the design displacement: the design moment M_d = {:.0} kN·m (V_b = {:.0} kN) needs a tendon force and \
                     dissipaters whose first yield is at Δ_y = {:.4} m (θ_y = {:.5} rad, Δ_w,e = {:.4} m) > Δ_d = {:.4} m, so μ = {:.3} and \
                     k_el = 0.1 + 0.6/μ ≥ 1 leaves no base rotation (θ_imp ≤ 0) at the target drift (eq 7.7–7.9)",
                    forces.design_moment, forces.base_shear, yield_displacement, yield_rotation, wall_deformation, sub.design_displacement, ductility
                ),
                inputs: drivers(spec, wall),
            });
        }
        let k_new = ddbd::elastic_contribution_factor(ductility)?.clamp(0.1, 1.0);
        let (xi_new, jac_new) = xi_model(ductility)?;
        conv.k_el_change = (k_new - k_el).abs();
        conv.damping_change = (xi_new - xi).abs();
        let done = conv.k_el_change < TOLERANCE && conv.damping_change < TOLERANCE;
        if done || conv.iterations >= MAX_ITERATIONS {
            conv.converged = done;
            return Ok(Candidate {
                sub,
                forces,
                damping: xi,
                jacobsen: jac,
                k_el,
                yield_rotation,
                foundation_rotation,
                yield_moment,
                wall_deformation,
                yield_displacement,
                yield_roof_drift,
                ductility,
                cables,
                unbonded,
                section,
                required_area: sizing.dissipater_area,
                initial_force: sizing.initial_tendon_force,
                rotation,
                convergence: conv,
            });
        }
        k_el = k_new;
        xi = xi_new;
        jac = jac_new;
    }
}

/// The inputs that drive the demand on, and the capacity of, a wall candidate (for
/// [`DesignError::Infeasible`]).
fn drivers(spec: &BuildingSpec, wall: WallCandidate) -> String {
    format!(
        "site.peak_ground_acceleration_g = {} (demand), performance.roof_drift = {} (target), wall.candidates l_w = {} m, b_b = {} m (strength and stiffness)",
        spec.site.peak_ground_acceleration_g, spec.performance.roof_drift, wall.length_m, wall.thickness_m
    )
}

/// A section or bar failure of the only wall candidate is an infeasible design: name what
/// drives it.
fn with_drivers(e: DesignError, spec: &BuildingSpec, wall: WallCandidate) -> DesignError {
    match e {
        DesignError::NoSectionEquilibrium { .. } | DesignError::NoBarCombination { .. } => {
            DesignError::Infeasible { cause: format!("the design moment cannot be carried by the section: {e}"), inputs: drivers(spec, wall) }
        }
        other => other,
    }
}

/// Design the wall, its inerters, fuses and connections (thesis §7.3–7.8).
///
/// With several wall candidates the first one meeting all limits is chosen (error if none);
/// with a single candidate it is designed and its limit checks are reported, violated or not.
pub fn design(spec: &BuildingSpec) -> Result<WallDesign, DesignError> {
    spec.validate()?;
    let g = spec.loads.g_m_s2;
    let spectrum = ElasticSpectrum::new(spec.site.peak_ground_acceleration_g * g, spec.site.ground_type, spec.site.spectrum_type, spec.site.damping_correction)?;
    let m = &spec.materials;
    let mut failures = Vec::new();
    let mut chosen = None;
    for wall in &spec.wall.candidates {
        let result = design_candidate(spec, *wall, &spectrum).and_then(|c| {
            let (diameter, provided) = select_bar_diameter(c.required_area, spec.dissipaters.bars_per_side, &spec.dissipaters.bar_diameters_mm, "dissipater")?;
            let reinf = Reinforcement { tendon_area: c.cables as f64 * spec.post_tensioning.cable_area_m2, initial_tendon_force: c.initial_force, dissipater_area: provided };
            let state = c.section.analyse(c.rotation, &reinf)?;
            let checks = DesignChecks {
                tendon_stress_ratio: (state.tendon_force / (reinf.tendon_area * m.tendon_yield_stress_kpa), m.tendon_stress_limit),
                timber_service_stress_ratio: (
                    (c.initial_force + c.section.gravity_load) / (wall.length_m * wall.thickness_m * m.timber_yield_stress_kpa),
                    m.timber_service_stress_limit,
                ),
                dissipater_strain: (state.dissipater_strains.iter().fold(0.0_f64, |a, e| a.max(e.abs())), m.dissipater_strain_limit),
                timber_strain_ratio: (state.extreme_fibre_strain / c.section.timber_yield_strain(), m.timber_strain_limit),
            };
            Ok((c, diameter, provided, state, checks))
        });
        match result {
            Ok(r) if spec.wall.candidates.len() == 1 || r.4.violation().is_none() => {
                chosen = Some((*wall, r));
                break;
            }
            Ok(r) => failures.push((wall.length_m, wall.thickness_m, r.4.violation().unwrap_or_default())),
            Err(e) => {
                if spec.wall.candidates.len() == 1 {
                    return Err(with_drivers(e, spec, *wall));
                }
                failures.push((wall.length_m, wall.thickness_m, e.to_string()))
            }
        }
    }
    let Some((wall, (c, diameter, provided, state, checks))) = chosen else {
        return Err(DesignError::NoFeasibleWall { failures });
    };
    let (w, p) = spec.floor_loads();
    let heights = spec.floor_heights();
    let masses: Vec<f64> = w.iter().map(|x| x / g).collect();
    let total_mass: f64 = masses.iter().sum();
    let lambda = spec.performance.recentring_ratio;
    let md = c.forces.design_moment;
    let sdof = SdofTable {
        design_displacement: c.sub.design_displacement,
        effective_mass: c.sub.effective_mass,
        effective_height: c.sub.effective_height,
        effective_period: c.forces.effective_period,
        equivalent_damping: c.damping,
        jacobsen_damping: c.jacobsen,
        period_rule: c.forces.period_rule,
        effective_stiffness: c.forces.effective_stiffness,
        yield_rotation: c.yield_rotation,
        foundation_rotation: c.foundation_rotation,
        yield_moment: c.yield_moment,
        wall_elastic_deformation: c.wall_deformation,
        yield_displacement: c.yield_displacement,
        yield_roof_drift: c.yield_roof_drift,
        ductility: c.ductility,
        elastic_contribution: c.k_el,
        floor_displacements: c.sub.floor_displacements.clone(),
        floor_forces: c.forces.floor_forces.clone(),
    };
    let forces = ForcesTable {
        base_shear: c.forces.base_shear,
        design_moment: md,
        recentring_ratio: lambda,
        moment_tendon_gravity: lambda * md / (1.0 + lambda),
        moment_dissipaters: md / (1.0 + lambda),
    };
    let wall_table = WallTable {
        length: wall.length_m,
        thickness: wall.thickness_m,
        cables: c.cables,
        cable_area: spec.post_tensioning.cable_area_m2,
        tendon_area: c.cables as f64 * spec.post_tensioning.cable_area_m2,
        initial_tendon_force: c.initial_force,
        imposed_rotation: c.rotation,
    };
    let dissipaters = DissipaterTable {
        bars_per_side: spec.dissipaters.bars_per_side,
        diameter_mm: diameter,
        required_area: c.required_area,
        area_per_side: provided,
        unbonded_length: c.unbonded,
        edge_distance: spec.dissipaters.edge_distance_m,
    };
    let inr = &spec.inerter;
    let h1 = heights[0];
    let mut predimension = Vec::new();
    let mut devices = Vec::new();
    for &sigma in &inr.preliminary_mass_ratios {
        let phi = inerter::rotation_reduction_factor(&masses, &heights, 0.5 * wall.length_m, sigma * total_mass, h1)?;
        predimension.push(PredimensionRow { apparent_mass_ratio: sigma, rotation_factor: phi, elastic_contribution: c.k_el, displacement_factor: inerter::displacement_reduction_factor(phi, c.k_el) });
        let geometry = inr
            .devices
            .iter()
            .find(|d| (d.apparent_mass_ratio - sigma).abs() < 1e-9)
            .map(|d| BallScrewGeometry { lead_mm: d.lead_mm, gear_ratio: d.gear_ratio, flywheel_radius_m: d.flywheel_radius_m })
            .unwrap_or(inr.default_device);
        let target = 0.5 * sigma * total_mass;
        let device = inerter::design_ball_screw(target, geometry, inr.efficiency, inr.steel_density_t_m3, inr.flywheel_thickness_step_m)?;
        devices.push(DeviceRow { apparent_mass_ratio: sigma, target_mass_per_device: target, device });
    }
    let connector = spec.connection.capacity()?;
    let mut fuses = Vec::new();
    let mut connections = Vec::new();
    for cfg in &inr.configurations {
        let Some(ek) = cfg.characteristic_force_kn else { continue };
        let ed = inr.fuse.importance_factor * ek;
        let bars = match cfg.fuse_bars {
            Some(b) => {
                let area = b.count as f64 * std::f64::consts::PI * (b.diameter_mm * 1e-3).powi(2) / 4.0;
                let capacity = m.steel_yield_stress_kpa * area;
                if capacity < ed {
                    return Err(invalid(
                        &format!("inerter.configurations[{}].fuse_bars", cfg.name),
                        b,
                        &format!("f_y A = {capacity:.1} kN is below the design force E_d = γ_I E_k = {ed:.1} kN (Table 7.9)"),
                    ));
                }
                BarGroup { count: b.count, diameter_mm: b.diameter_mm, area }
            }
            None => inerter::select_fuse_bars(ed, m.steel_yield_stress_kpa, &inr.fuse.bar_diameters_mm, inr.fuse.max_bars)?,
        };
        let shear = spec.connection.overstrength * m.steel_yield_stress_kpa * bars.area;
        let layout = inerter::plate_layout(&spec.connection, shear, connector.design_capacity, cfg.screw_rows)?;
        fuses.push(FuseRow { name: cfg.name.clone(), clutched: cfg.clutched, apparent_mass_ratio: cfg.apparent_mass_ratio, design_force: ed, bars, unbonded_length: inr.fuse.unbonded_length_m });
        connections.push(ConnectionRow { name: cfg.name.clone(), clutched: cfg.clutched, apparent_mass_ratio: cfg.apparent_mass_ratio, design_shear: ed, layout });
    }
    Ok(WallDesign {
        name: spec.name.clone(),
        description: spec.description.clone(),
        seismic_weights: w,
        gravity_loads: p,
        floor_heights: heights,
        sdof,
        forces,
        wall: wall_table,
        dissipaters,
        section: state,
        checks,
        predimension,
        devices,
        fuses,
        connector,
        connections,
        convergence: c.convergence,
        spec: spec.clone(),
    })
}

impl WallDesign {
    /// The archetype of the fibre model ([`WallArchetype`], briefs/archetype_schema.md): bare +
    /// every configuration, validated by [`WallArchetype::new`]. A rejection by the fibre model
    /// (or `model.damping_modes` not holding exactly two modes) is a
    /// [`DesignError::Archetype`] / [`DesignError::InvalidField`].
    pub fn archetype(&self) -> Result<WallArchetype, DesignError> {
        let s = &self.spec;
        let m = &s.materials;
        let name = format!("pt_clt_{}", s.geometry.storeys);
        let mut configurations = vec![Configuration { name: "bare".into(), apparent_mass_ratio: 0.0, clutched: false, fuse: None }];
        for cfg in &s.inerter.configurations {
            let fuse = self.fuses.iter().find(|f| f.name == cfg.name).map(|f| Fuse { area_m2: f.bars.area, unbonded_length_m: f.unbonded_length });
            configurations.push(Configuration { name: cfg.name.clone(), apparent_mass_ratio: cfg.apparent_mass_ratio, clutched: cfg.clutched, fuse });
        }
        let modes = <[usize; 2]>::try_from(s.model.damping_modes.as_slice())
            .map_err(|_| invalid("model.damping_modes", &s.model.damping_modes, "must hold exactly two lateral mode numbers"))?;
        WallArchetype::new(
            name.clone(),
            self.description.clone(),
            Geometry {
                storey_heights_m: vec![s.geometry.storey_height_m; s.geometry.storeys],
                wall_length_m: self.wall.length,
                wall_thickness_m: self.wall.thickness,
                shear_area_factor: s.wall.shear_area_factor,
            },
            Materials {
                timber_modulus_kpa: m.timber_modulus_kpa,
                timber_shear_modulus_kpa: m.timber_shear_modulus_kpa,
                timber_yield_stress_kpa: m.timber_yield_stress_kpa,
                tendon_modulus_kpa: m.tendon_modulus_kpa,
                tendon_yield_stress_kpa: m.tendon_yield_stress_kpa,
                steel_modulus_kpa: m.steel_modulus_kpa,
                steel_yield_stress_kpa: m.steel_yield_stress_kpa,
            },
            Loads { seismic_weight_kn: self.seismic_weights.clone(), gravity_load_kn: self.gravity_loads.clone(), g_m_s2: s.loads.g_m_s2 },
            PostTensioning { area_m2: self.wall.tendon_area, target_force_kn: self.wall.initial_tendon_force },
            Dissipaters {
                area_per_side_m2: self.dissipaters.area_per_side,
                unbonded_length_m: self.dissipaters.unbonded_length,
                edge_distance_m: self.dissipaters.edge_distance,
                anchorage_slip_per_end_m: s.dissipaters.anchorage_slip_per_end_m,
            },
            Base { n_fibres: s.model.n_fibres, neutral_axis_ratio: s.model.neutral_axis_ratio },
            Soil {
                shear_wave_velocity_m_s: s.model.soil.shear_wave_velocity_m_s,
                density_t_m3: s.model.soil.density_t_m3,
                poisson_ratio: s.model.soil.poisson_ratio,
            },
            Damping { ratio: s.model.damping_ratio, modes },
            configurations,
        )
        .map_err(|e| DesignError::Archetype { archetype: name, message: e.to_string() })
    }

    /// The archetype as TOML text ([`WallDesign::archetype`] serialised by the `toml` crate;
    /// [`WallArchetype::from_toml_str`] reads it back).
    pub fn archetype_toml(&self) -> Result<String, DesignError> {
        let archetype = self.archetype()?;
        toml::to_string(&archetype).map_err(|e| DesignError::Archetype { archetype: archetype.name().to_string(), message: e.to_string() })
    }

    /// All tables (Tables 7.2, 7.3, 7.5–7.9, 7.11, checks, floors) as named unit-carrying columns.
    pub fn tables(&self) -> Vec<DesignTable> {
        let b = vec![self.name.clone()];
        let s = &self.sdof;
        let f = &self.forces;
        let w = &self.wall;
        let d = &self.dissipaters;
        let k = &self.checks;
        let n = self.floor_heights.len();
        let mut t = vec![
            DesignTable {
                name: "table_7_2_sdof".into(),
                columns: vec![
                    text("building", b.clone()),
                    num("design_displacement", "m", vec![s.design_displacement]),
                    num("effective_mass", "t", vec![s.effective_mass]),
                    num("effective_height", "m", vec![s.effective_height]),
                    num("effective_period", "s", vec![s.effective_period]),
                    num("equivalent_damping", "-", vec![s.equivalent_damping]),
                    num("jacobsen_damping", "-", vec![s.jacobsen_damping]),
                    text("period_rule", vec![format!("{:?}", s.period_rule)]),
                    num("effective_stiffness", "kN/m", vec![s.effective_stiffness]),
                    num("yield_rotation", "rad", vec![s.yield_rotation]),
                    num("foundation_rotation", "rad", vec![s.foundation_rotation]),
                    num("yield_moment", "kN m", vec![s.yield_moment]),
                    num("wall_elastic_deformation", "m", vec![s.wall_elastic_deformation]),
                    num("yield_displacement", "m", vec![s.yield_displacement]),
                    num("yield_roof_drift", "-", vec![s.yield_roof_drift]),
                    num("ductility", "-", vec![s.ductility]),
                    num("k_el", "-", vec![s.elastic_contribution]),
                ],
            },
            DesignTable {
                name: "floors".into(),
                columns: vec![
                    text("building", vec![self.name.clone(); n]),
                    num("height", "m", self.floor_heights.clone()),
                    num("seismic_weight", "kN", self.seismic_weights.clone()),
                    num("gravity_load", "kN", self.gravity_loads.clone()),
                    num("design_displacement", "m", s.floor_displacements.clone()),
                    num("lateral_force", "kN", s.floor_forces.clone()),
                ],
            },
            DesignTable {
                name: "table_7_3_forces".into(),
                columns: vec![
                    text("building", b.clone()),
                    num("base_shear", "kN", vec![f.base_shear]),
                    num("design_moment", "kN m", vec![f.design_moment]),
                    num("recentring_ratio", "-", vec![f.recentring_ratio]),
                    num("moment_tendon_gravity", "kN m", vec![f.moment_tendon_gravity]),
                    num("moment_dissipaters", "kN m", vec![f.moment_dissipaters]),
                ],
            },
            DesignTable {
                name: "table_7_5_wall".into(),
                columns: vec![
                    text("building", b.clone()),
                    num("wall_length", "m", vec![w.length]),
                    num("wall_thickness", "m", vec![w.thickness]),
                    num("cables", "-", vec![w.cables as f64]),
                    num("cable_area", "m2", vec![w.cable_area]),
                    num("tendon_area", "m2", vec![w.tendon_area]),
                    num("initial_tendon_force", "kN", vec![w.initial_tendon_force]),
                    num("imposed_rotation", "rad", vec![w.imposed_rotation]),
                ],
            },
            DesignTable {
                name: "table_7_6_dissipaters".into(),
                columns: vec![
                    text("building", b.clone()),
                    num("bars_per_side", "-", vec![d.bars_per_side as f64]),
                    num("diameter", "mm", vec![d.diameter_mm]),
                    num("required_area", "m2", vec![d.required_area]),
                    num("area_per_side", "m2", vec![d.area_per_side]),
                    num("unbonded_length", "m", vec![d.unbonded_length]),
                    num("edge_distance", "m", vec![d.edge_distance]),
                ],
            },
            DesignTable {
                name: "design_checks".into(),
                columns: vec![
                    text("building", b.clone()),
                    num("neutral_axis", "m", vec![self.section.neutral_axis]),
                    num("moment_capacity", "kN m", vec![self.section.moment]),
                    num("tendon_stress_ratio", "-", vec![k.tendon_stress_ratio.0]),
                    num("tendon_stress_limit", "-", vec![k.tendon_stress_ratio.1]),
                    num("timber_service_stress_ratio", "-", vec![k.timber_service_stress_ratio.0]),
                    num("timber_service_stress_limit", "-", vec![k.timber_service_stress_ratio.1]),
                    num("dissipater_strain", "-", vec![k.dissipater_strain.0]),
                    num("dissipater_strain_limit", "-", vec![k.dissipater_strain.1]),
                    num("timber_strain_ratio", "-", vec![k.timber_strain_ratio.0]),
                    num("timber_strain_limit", "-", vec![k.timber_strain_ratio.1]),
                    text("converged", vec![self.convergence.converged.to_string()]),
                ],
            },
        ];
        let p = &self.predimension;
        t.push(DesignTable {
            name: "table_7_7_predimension".into(),
            columns: vec![
                text("building", vec![self.name.clone(); p.len()]),
                num("apparent_mass_ratio", "-", p.iter().map(|r| r.apparent_mass_ratio).collect()),
                num("rotation_factor", "-", p.iter().map(|r| r.rotation_factor).collect()),
                num("k_el", "-", p.iter().map(|r| r.elastic_contribution).collect()),
                num("displacement_factor", "-", p.iter().map(|r| r.displacement_factor).collect()),
            ],
        });
        let v = &self.devices;
        t.push(DesignTable {
            name: "table_7_8_inerters".into(),
            columns: vec![
                text("building", vec![self.name.clone(); v.len()]),
                num("apparent_mass_ratio", "-", v.iter().map(|r| r.apparent_mass_ratio).collect()),
                num("lead", "mm", v.iter().map(|r| r.device.geometry.lead_mm).collect()),
                num("gear_ratio", "-", v.iter().map(|r| r.device.geometry.gear_ratio).collect()),
                num("flywheel_radius", "m", v.iter().map(|r| r.device.geometry.flywheel_radius_m).collect()),
                num("flywheel_thickness", "m", v.iter().map(|r| r.device.flywheel_thickness).collect()),
                num("flywheel_mass", "kg", v.iter().map(|r| r.device.flywheel_mass).collect()),
                num("flywheel_inertia", "kg m2", v.iter().map(|r| r.device.flywheel_inertia).collect()),
                num("apparent_mass_per_device", "t", v.iter().map(|r| r.device.apparent_mass).collect()),
            ],
        });
        let u = &self.fuses;
        t.push(DesignTable {
            name: "table_7_9_fuses".into(),
            columns: vec![
                text("building", vec![self.name.clone(); u.len()]),
                text("configuration", u.iter().map(|r| r.name.clone()).collect()),
                text("clutched", u.iter().map(|r| r.clutched.to_string()).collect()),
                num("apparent_mass_ratio", "-", u.iter().map(|r| r.apparent_mass_ratio).collect()),
                num("design_force", "kN", u.iter().map(|r| r.design_force).collect()),
                num("bars", "-", u.iter().map(|r| r.bars.count as f64).collect()),
                num("bar_diameter", "mm", u.iter().map(|r| r.bars.diameter_mm).collect()),
                num("area", "m2", u.iter().map(|r| r.bars.area).collect()),
                num("yield_force", "kN", u.iter().map(|r| r.bars.area * self.spec.materials.steel_yield_stress_kpa).collect()),
                num("unbonded_length", "m", u.iter().map(|r| r.unbonded_length).collect()),
            ],
        });
        let c = &self.connections;
        t.push(DesignTable {
            name: "table_7_11_connections".into(),
            columns: vec![
                text("building", vec![self.name.clone(); c.len()]),
                text("configuration", c.iter().map(|r| r.name.clone()).collect()),
                text("clutched", c.iter().map(|r| r.clutched.to_string()).collect()),
                num("apparent_mass_ratio", "-", c.iter().map(|r| r.apparent_mass_ratio).collect()),
                num("design_shear", "kN", c.iter().map(|r| r.design_shear).collect()),
                num("overstrength_shear", "kN", c.iter().map(|r| r.layout.overstrength_shear).collect()),
                num("rows", "-", c.iter().map(|r| r.layout.rows as f64).collect()),
                num("columns", "-", c.iter().map(|r| r.layout.columns as f64).collect()),
                num("plate_width", "mm", c.iter().map(|r| r.layout.plate_width_mm).collect()),
                num("plate_height", "mm", c.iter().map(|r| r.layout.plate_height_mm).collect()),
                num("penetration_t1", "mm", vec![self.connector.penetration_mm; c.len()]),
                num("embedment_strength_fh1k", "MPa", vec![self.connector.embedment_strength_mpa; c.len()]),
                num("withdrawal_capacity_rax_k", "kN", vec![self.connector.withdrawal_capacity; c.len()]),
                num("connector_characteristic_capacity", "kN", vec![self.connector.characteristic_capacity; c.len()]),
                num("connector_design_capacity", "kN", vec![self.connector.design_capacity; c.len()]),
            ],
        });
        t
    }
}
