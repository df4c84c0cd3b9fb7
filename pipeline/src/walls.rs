//! Fibre-wall structures of a study (`[[walls]]`, thesis Ch. 7): an archetype of the fibre model
//! (rockfrag-fibre), the configurations to run, the time step, scale factors and limit states.
//!
//! ```toml
//! [[walls]]
//! name = "wall_3"
//! archetype = "pt_clt_3"            # shipped pt_clt_3 | pt_clt_6 | pt_clt_9, or a TOML file
//! configurations = ["bare", "inerter", "clutched"]   # default: all of the archetype's
//! dt_s = 0.001                      # Newmark time step
//! scale_factors = [1.0]
//! limit_states = [
//!   { edp = "max_interstorey_drift", capacity = 0.0075, im = "sa_t1_g" },
//!   { edp = "max_floor_acceleration_g", capacity = 1.0, im = "pga_g" },
//! ]
//! ```
//! A wall runs like an analytical structure: one cached unit per record (`wall_responses`), the
//! same cloud fits and cloud-to-IDA reruns. `rockfrag run --wall-records N` keeps only the first
//! N selected record components (record-id order) for the walls: the reduced Ch. 7 study of CI.
use crate::stages::LimitState;
use serde::{Deserialize, Serialize};

/// EDP columns of `wall_responses` usable in demand models and limit states.
pub const WALL_EDPS: [&str; 4] = ["max_interstorey_drift", "max_floor_acceleration_g", "peak_roof_drift", "peak_base_rotation_rad"];

/// IMs of a wall run (name, unit).
pub const WALL_IMS: [(&str, &str); 4] = [("t_uni_s", "s"), ("pgv_m_s", "m/s"), ("pga_g", "g"), ("sa_t1_g", "g")];

/// m_ratio of the uplift acceleration of eq 7.53 for the Ch. 7 buildings.
pub const WALL_M_RATIO: f64 = 4.0;

/// A wall of the study, validated (the archetype builds, configurations exist).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WallStructure {
    /// Name (column `structure`).
    pub name: String,
    /// The archetype as written in the study (shipped name or path).
    pub archetype_ref: String,
    /// The archetype.
    pub archetype: rockfrag_fibre::WallArchetype,
    /// Configurations (archetype configuration names).
    pub configurations: Vec<String>,
    /// Amplitude scale factors.
    pub scale_factors: Vec<f64>,
    /// Transient solver settings.
    pub settings: rockfrag_fibre::TransientSettings,
    /// Limit states (`im` = the cloud-to-IDA IM; default `sa_t1_g` for drifts, `pga_g` otherwise).
    pub limit_states: Vec<LimitState>,
    /// Only the first N selected records (reduced runs), if set.
    pub max_records: Option<usize>,
}

/// A `[[walls]]` entry as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallEntry {
    name: String,
    archetype: String,
    #[serde(default)]
    configurations: Vec<String>,
    dt_s: Option<f64>,
    #[serde(default)]
    scale_factors: Vec<f64>,
    #[serde(default)]
    limit_states: Vec<LimitState>,
    /// Acceleration of a reset fused inerter terminal: `floor_acceleration` (default, spec item
    /// 7) or `equilibrium` (0); see `rockfrag_fibre::TerminalReset`.
    #[serde(default)]
    terminal_reset: rockfrag_fibre::TerminalReset,
}

impl WallEntry {
    /// Validate the entry (`key` names it in errors) against the study folder `base`.
    pub fn resolve(&self, key: &str, base: &std::path::Path, max_records: Option<usize>) -> Result<WallStructure, (String, String)> {
        let err = |k: &str, m: String| (format!("{key}.{k}"), m);
        let archetype = crate::archetypes::load_archetype(&self.archetype, base).map_err(|e| err("archetype", format!("{e:#}")))?;
        let configurations: Vec<String> = if self.configurations.is_empty() {
            archetype.configurations().iter().map(|c| c.name.clone()).collect()
        } else {
            self.configurations.clone()
        };
        for (j, c) in configurations.iter().enumerate() {
            rockfrag_fibre::FibreWall::new(&archetype, c).map_err(|e| err(&format!("configurations[{j}]"), format!("`{c}`: {e}")))?;
        }
        let mut seen = std::collections::BTreeSet::new();
        if let Some(dup) = configurations.iter().find(|c| !seen.insert(c.as_str())) {
            return Err(err("configurations", format!("`{dup}` listed twice")));
        }
        let defaults = rockfrag_fibre::TransientSettings::default();
        let settings = match self.dt_s {
            Some(dt) => rockfrag_fibre::TransientSettings::new(
                dt,
                defaults.force_tolerance(),
                defaults.displacement_tolerance(),
                defaults.max_iterations(),
                defaults.max_halvings(),
                defaults.line_search(),
                false,
            )
            .map_err(|e| err("dt_s", e.to_string()))?,
            None => defaults,
        }
        .with_terminal_reset(self.terminal_reset);
        let scale_factors = if self.scale_factors.is_empty() { vec![1.0] } else { self.scale_factors.clone() };
        if let Some(bad) = scale_factors.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(err("scale_factors", format!("must be finite and > 0, got {bad}")));
        }
        let mut limit_states = self.limit_states.clone();
        for (j, ls) in limit_states.iter_mut().enumerate() {
            if !WALL_EDPS.contains(&ls.edp.as_str()) || !(ls.capacity.is_finite() && ls.capacity > 0.0) {
                return Err(err(&format!("limit_states[{j}]"), format!("edp must be one of {WALL_EDPS:?} and capacity > 0; got `{}`, {}", ls.edp, ls.capacity)));
            }
            if ls.im.is_empty() {
                ls.im.push(if ls.edp == "max_floor_acceleration_g" { "pga_g".to_owned() } else { "sa_t1_g".to_owned() });
            }
            if let Some(im) = ls.im.iter().find(|im| !["pga_g", "pgv_m_s", "sa_t1_g"].contains(&im.as_str())) {
                return Err(err(&format!("limit_states[{j}].im"), format!("a wall's cloud-to-IDA IM must be pga_g, pgv_m_s or sa_t1_g; got `{im}`")));
            }
        }
        Ok(WallStructure {
            name: self.name.clone(),
            archetype_ref: self.archetype.clone(),
            archetype,
            configurations,
            scale_factors,
            settings,
            limit_states,
            max_records,
        })
    }

    /// Name as written.
    pub fn name(&self) -> &str {
        &self.name
    }
}
