//! Study files (TOML): which records, which selection, which intensity measures.
//!
//! A study is read from a TOML file (or the built-in default, `studies/default.toml`) and
//! *resolved*: record paths made absolute relative to the study file (`@shipped` = the records
//! rockfrag ships), period grids expanded, uplift thresholds computed from the structure they
//! belong to. Stage parameters (and so cache keys) are taken from the resolved study only.
use rockfrag_catalogue::{ComponentFilter, Selection};
use rockfrag_records::STANDARD_GRAVITY;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The built-in default study (thesis record set on the shipped records).
pub const DEFAULT_STUDY_TOML: &str = include_str!("../studies/default.toml");

/// Error in a study file: names the file and, for TOML syntax, the line.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// The file could not be read.
    #[error("{path}: cannot read study file: {source}")]
    Io {
        /// Study file.
        path: String,
        /// Underlying error.
        source: std::io::Error,
    },
    /// TOML syntax or an unknown/mistyped key (the message carries line and column).
    #[error("{path}: {message}")]
    Syntax {
        /// Study file.
        path: String,
        /// Parser message with line and column.
        message: String,
    },
    /// A value is out of range or inconsistent.
    #[error("{path}: `{key}`: {message}")]
    Invalid {
        /// Study file.
        path: String,
        /// Dotted key of the offending entry.
        key: String,
        /// What is wrong, with the offending value.
        message: String,
    },
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    study: StudySection,
    #[serde(default)]
    selection: Selection,
    #[serde(default)]
    ims: ImsSection,
    #[serde(default)]
    structures: Vec<StructureEntry>,
    #[serde(default)]
    walls: Vec<crate::walls::WallEntry>,
    hazard: Option<HazardEntry>,
    wall_profiles: Option<crate::stages::wall_profiles_stage::WallProfilesEntry>,
    #[serde(default)]
    flexible_sweeps: Vec<crate::stages::flexible_sweeps_stage::FlexibleSweepEntry>,
    summary: Option<SummaryEntry>,
    #[serde(default)]
    thesis: Vec<ThesisValue>,
    #[serde(default)]
    thesis_fit: Vec<ThesisFit>,
    #[serde(default)]
    thesis_ratios: Vec<ThesisRatio>,
    fragility_methods: Option<crate::methods::FragilityMethods>,
    cloud_to_ida: Option<rockfrag_fragility::CloudToIdaSettings>,
    #[serde(default)]
    vulnerability: Vec<crate::methods::VulnerabilityEntry>,
}

/// A published ratio of two fragility medians (a configuration over a reference configuration,
/// same structure, limit state, IM and method), printed beside rockfrag's ratio in `summary.md`
/// (comparison only). The thesis quotes some results only this way (Fig 4.16b: "nearly
/// four-fold").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThesisRatio {
    /// Structure name.
    pub structure: String,
    /// Configuration in the numerator.
    pub configuration: String,
    /// Configuration in the denominator.
    pub reference_configuration: String,
    /// Limit state (`fragilities.limit_state`).
    pub limit_state: String,
    /// IM (`fragilities.im`).
    pub im: String,
    /// Method (`fragilities.method`).
    pub method: String,
    /// The published ratio.
    pub ratio: f64,
    /// Where it is published.
    pub source: String,
}

/// A published cloud fit (R², β of a demand model) to print beside rockfrag's in `summary.md`
/// (comparison only).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThesisFit {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// EDP (a `demand_models.edp`).
    pub edp: String,
    /// IM (a `demand_models.im`).
    pub im: String,
    /// Published R².
    pub r_squared: f64,
    /// Published β.
    pub beta: f64,
    /// Where it is published.
    pub source: String,
}

/// A published value to print beside rockfrag's in `summary.md` (comparison only, never used
/// in a computation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThesisValue {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Limit state (`fragilities.limit_state`).
    pub limit_state: String,
    /// IM (`fragilities.im`).
    pub im: String,
    /// Method (`fragilities.method`).
    pub method: String,
    /// The published median.
    pub median: f64,
    /// Where it is published.
    pub source: String,
}

/// `[summary]`: `previous = "FILE"`, the `summary.md` of an earlier run (relative to the study
/// file) whose fragility medians `summary.md` prints beside this run's ("how the medians moved").
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SummaryEntry {
    previous: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct HazardEntry {
    file: String,
    im: String,
    #[serde(default = "default_return_periods")]
    return_periods: Vec<f64>,
}

/// Default `[hazard] return_periods` (yr): 475 and 2475 years, the 10 % and 2 % in 50 years
/// levels of common codes (EN 1998-1 §2.1; ASCE 7). The thesis gives none.
pub const DEFAULT_RETURN_PERIODS_YR: [f64; 2] = [475.0, 2475.0];

fn default_return_periods() -> Vec<f64> {
    DEFAULT_RETURN_PERIODS_YR.to_vec()
}

/// A site hazard curve: mean annual frequency of exceedance (MAFE) against an IM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Hazard {
    /// IM name (a `fragilities.im` value, e.g. `pga_g`).
    pub im: String,
    /// IM levels.
    pub im_levels: Vec<f64>,
    /// MAFE at each level (1/yr).
    pub mafe: Vec<f64>,
    /// Return periods (yr) at whose IM level (λ = 1/T, log-log interpolated) the records of the
    /// `[fragility_methods]` structures are scaled for `stripe_demands` (`[hazard] return_periods`).
    pub return_periods_yr: Vec<f64>,
}

/// Read a hazard-curve CSV (header `im,mafe`, one level per line); errors name file and line.
pub fn read_hazard_csv(path: &Path, im: &str) -> Result<Hazard, StudyError> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Io { path: shown.clone(), source })?;
    let bad = |line: usize, message: String| StudyError::Invalid { path: shown.clone(), key: format!("line {line}"), message };
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim().to_ascii_lowercase()).unwrap_or_default();
    if header.replace(' ', "") != "im,mafe" {
        return Err(bad(1, format!("expected the header `im,mafe`, found `{header}`")));
    }
    let (mut levels, mut mafe) = (Vec::new(), Vec::new());
    for (i, l) in lines {
        let l = l.trim();
        if l.is_empty() {
            continue;
        }
        let parts: Vec<&str> = l.split(',').map(str::trim).collect();
        let parse = |t: &str| t.parse::<f64>().ok().filter(|x| x.is_finite());
        match parts.as_slice() {
            [a, b] => match (parse(a), parse(b)) {
                (Some(x), Some(y)) => {
                    levels.push(x);
                    mafe.push(y);
                }
                _ => return Err(bad(i + 1, format!("`{l}`: two finite numbers expected"))),
            },
            _ => return Err(bad(i + 1, format!("`{l}`: expected `im,mafe`"))),
        }
    }
    rockfrag_cloud::HazardCurve::new(levels.clone(), mafe.clone()).map_err(|e| StudyError::Invalid { path: shown, key: "hazard curve".to_owned(), message: e.to_string() })?;
    Ok(Hazard { im: im.to_owned(), im_levels: levels, mafe, return_periods_yr: DEFAULT_RETURN_PERIODS_YR.to_vec() })
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StructureEntry {
    name: String,
    model: crate::structures::ModelSpec,
    #[serde(default)]
    configurations: Vec<crate::stages::Configuration>,
    #[serde(default)]
    scale_factors: Vec<f64>,
    rtol: Option<f64>,
    #[serde(default)]
    limit_states: Vec<crate::stages::LimitState>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudySection {
    name: String,
    records: Vec<String>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ImsSection {
    #[serde(default)]
    spectrum: SpectrumSection,
    #[serde(default)]
    t_uni: Vec<ThresholdEntry>,
    #[serde(default)]
    sa: Vec<SaEntry>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpectrumSection {
    periods_s: Option<Vec<f64>>,
    log_periods: Option<LogPeriods>,
    damping: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LogPeriods {
    min_s: f64,
    max_s: f64,
    count: usize,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ThresholdEntry {
    name: String,
    rule: String,
    threshold_g: Option<f64>,
    alpha_deg: Option<f64>,
    p0_over_w: Option<f64>,
    m_ratio: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SaEntry {
    name: String,
    period_s: f64,
    #[serde(default = "default_damping")]
    damping: f64,
}

fn default_damping() -> f64 {
    0.05
}

/// A uniform-duration threshold, resolved to an acceleration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Threshold {
    /// Column name part (`t_uni_<name>_s`).
    pub name: String,
    /// How it was obtained (`fixed`, `rigid_block`, `post_tensioned_wall`).
    pub rule: String,
    /// Threshold acceleration in g.
    pub threshold_g: f64,
}

/// A spectral ordinate at a structure's period, e.g. Sa(T1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectralOrdinate {
    /// Column name part (`sa_<name>_g`).
    pub name: String,
    /// Period (s).
    pub period_s: f64,
    /// Damping ratio.
    pub damping: f64,
}

/// Parameters of the intensity-measure stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImsParameters {
    /// Uniform-duration thresholds.
    pub t_uni: Vec<Threshold>,
    /// Spectral ordinates at structure periods.
    pub sa: Vec<SpectralOrdinate>,
}

/// Parameters of the spectra stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectraParameters {
    /// Periods (s).
    pub periods_s: Vec<f64>,
    /// Damping ratios.
    pub damping: Vec<f64>,
}

/// A resolved study.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// Study name.
    pub name: String,
    /// Where it came from (file path as given, or `<built-in default>`).
    pub origin: String,
    /// SHA-256 of the study text.
    pub text_sha256: String,
    /// Record files or directories, resolved.
    pub record_paths: Vec<PathBuf>,
    /// The same, as written in the study (for the manifest; no absolute paths).
    pub record_paths_as_written: Vec<String>,
    /// Record selection.
    pub selection: Selection,
    /// Intensity-measure parameters.
    pub ims: ImsParameters,
    /// Spectra parameters.
    pub spectra: SpectraParameters,
    /// Analytical structures of the responses stage (empty: no responses stage).
    pub structures: Vec<crate::stages::Structure>,
    /// Fibre walls of the wall-responses stage (thesis Ch. 7).
    pub walls: Vec<crate::walls::WallStructure>,
    /// Site hazard curve for the hazard stage, if any.
    pub hazard: Option<Hazard>,
    /// The Ch. 7 profile study (`[wall_profiles]`: 7 spectrum-compatible records per wall), if any.
    pub wall_profiles: Option<crate::stages::wall_profiles_stage::WallProfiles>,
    /// Flexible-oscillator sweeps (`[[flexible_sweeps]]`, thesis study 4, Ch. 5 §5.5).
    pub flexible_sweeps: Vec<crate::stages::flexible_sweeps_stage::FlexibleSweep>,
    /// Fragility medians of an earlier run (`[summary] previous`), printed beside this run's.
    pub previous_medians: Option<crate::summary::PreviousMedians>,
    /// Published values to compare with in `summary.md`.
    pub thesis: Vec<ThesisValue>,
    /// Published cloud fits to compare with in `summary.md`.
    pub thesis_fits: Vec<ThesisFit>,
    /// Published median ratios printed in `summary.md`.
    pub thesis_ratios: Vec<ThesisRatio>,
    /// `[fragility_methods]`: the structures on which every fragility method runs, if any.
    pub fragility_methods: Option<crate::methods::FragilityMethods>,
    /// `[cloud_to_ida]` settings (the thesis' Miano et al. defaults when absent).
    pub cloud_to_ida: rockfrag_fragility::CloudToIdaSettings,
    /// `[[vulnerability]]` consequence models.
    pub vulnerability: Vec<crate::methods::VulnerabilityEntry>,
}

/// Uplift threshold of a rigid block: ü_g = g·tanα (thesis eq 3.1).
pub fn rigid_block_uplift_g(alpha_deg: f64) -> f64 {
    alpha_deg.to_radians().tan()
}

/// Uplift threshold of a post-tensioned rocking wall: ü_g = (P0/W + 1)·g·tanα / m_ratio
/// (thesis eq 4.21, and eq 7.53 with α the slenderness of the centre of mass).
pub fn post_tensioned_wall_uplift_g(alpha_deg: f64, p0_over_w: f64, m_ratio: f64) -> f64 {
    (p0_over_w + 1.0) * alpha_deg.to_radians().tan() / m_ratio
}

fn valid_name(name: &str) -> bool {
    !name.is_empty() && name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

impl Study {
    /// Run the fibre walls on the first `n` selected record components only (a reduced Ch. 7
    /// study, e.g. for CI): `rockfrag run --wall-records N`. The `[fragility_methods]` then run
    /// on at most `n` records of every structure too.
    pub fn limit_wall_records(&mut self, n: usize) {
        for w in &mut self.walls {
            w.max_records = Some(n);
        }
        if let Some(m) = &mut self.fragility_methods {
            m.records = Some(m.records.map_or(n, |r| r.min(n)));
        }
    }

    /// Load and resolve a study file.
    pub fn load(path: &Path) -> Result<Study, StudyError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| StudyError::Io {
            path: shown.clone(),
            source,
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Study::parse(&shown, &text, &base)
    }

    /// The built-in default study.
    pub fn builtin_default() -> Result<Study, StudyError> {
        let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("studies");
        Study::parse("<built-in default study>", DEFAULT_STUDY_TOML, &base)
    }

    /// Parse study `text` (named `origin` in errors), resolving relative paths against `base`.
    pub fn parse(origin: &str, text: &str, base: &Path) -> Result<Study, StudyError> {
        let file: StudyFile = toml::from_str(text).map_err(|e| StudyError::Syntax {
            path: origin.to_owned(),
            message: e.to_string().trim_end().to_owned(),
        })?;
        let invalid = |key: &str, message: String| StudyError::Invalid {
            path: origin.to_owned(),
            key: key.to_owned(),
            message,
        };
        if file.study.records.is_empty() {
            return Err(invalid("study.records", "no record paths given".to_owned()));
        }
        let record_paths = file
            .study
            .records
            .iter()
            .map(|r| {
                if r == "@shipped" {
                    rockfrag_catalogue::shipped_records_dir()
                } else {
                    base.join(r)
                }
            })
            .collect();

        let spectrum = &file.ims.spectrum;
        let periods_s = match (&spectrum.periods_s, &spectrum.log_periods) {
            (Some(_), Some(_)) => {
                return Err(invalid("ims.spectrum", "give either periods_s or log_periods, not both".to_owned()))
            }
            (Some(p), None) => p.clone(),
            (None, Some(l)) => rockfrag_ims::log_spaced_periods(l.min_s, l.max_s, l.count)
                .map_err(|e| invalid("ims.spectrum.log_periods", e.to_string()))?,
            (None, None) => rockfrag_ims::log_spaced_periods(0.02, 5.0, 100)
                .map_err(|e| invalid("ims.spectrum.log_periods", e.to_string()))?,
        };
        let damping = spectrum.damping.clone().unwrap_or_else(|| vec![0.05]);
        if damping.is_empty() {
            return Err(invalid("ims.spectrum.damping", "at least one damping ratio is needed".to_owned()));
        }
        for &xi in &damping {
            rockfrag_ims::SpectrumSettings::new(periods_s.clone(), xi)
                .map_err(|e| invalid("ims.spectrum", e.to_string()))?;
        }

        let mut names = std::collections::BTreeSet::new();
        let mut t_uni = Vec::new();
        for (i, t) in file.ims.t_uni.iter().enumerate() {
            let key = format!("ims.t_uni[{i}]");
            if !valid_name(&t.name) || !names.insert(format!("t_uni_{}", t.name)) {
                return Err(invalid(&key, format!("name `{}` must be unique and use a-z, 0-9, _", t.name)));
            }
            let need = |v: Option<f64>, field: &str| -> Result<f64, StudyError> {
                v.filter(|x| x.is_finite())
                    .ok_or_else(|| invalid(&format!("{key}.{field}"), format!("rule `{}` needs a finite `{field}`", t.rule)))
            };
            let threshold_g = match t.rule.as_str() {
                "fixed" => need(t.threshold_g, "threshold_g")?,
                "rigid_block" => {
                    let alpha = need(t.alpha_deg, "alpha_deg")?;
                    if !(alpha > 0.0 && alpha < 90.0) {
                        return Err(invalid(&format!("{key}.alpha_deg"), format!("must be in (0, 90), got {alpha}")));
                    }
                    rigid_block_uplift_g(alpha)
                }
                "post_tensioned_wall" => {
                    let alpha = need(t.alpha_deg, "alpha_deg")?;
                    let p0 = need(t.p0_over_w, "p0_over_w")?;
                    let m = need(t.m_ratio, "m_ratio")?;
                    if !(alpha > 0.0 && alpha < 90.0) || p0 < 0.0 || m <= 0.0 {
                        return Err(invalid(&key, format!("need 0 < alpha_deg < 90, p0_over_w >= 0, m_ratio > 0; got {alpha}, {p0}, {m}")));
                    }
                    post_tensioned_wall_uplift_g(alpha, p0, m)
                }
                other => {
                    return Err(invalid(&format!("{key}.rule"), format!("unknown rule `{other}` (fixed, rigid_block, post_tensioned_wall)")))
                }
            };
            if !(threshold_g > 0.0 && threshold_g.is_finite()) {
                return Err(invalid(&key, format!("threshold must be > 0 g, got {threshold_g}")));
            }
            t_uni.push(Threshold {
                name: t.name.clone(),
                rule: t.rule.clone(),
                threshold_g,
            });
        }
        let mut sa = Vec::new();
        for (i, s) in file.ims.sa.iter().enumerate() {
            let key = format!("ims.sa[{i}]");
            if !valid_name(&s.name) || !names.insert(format!("sa_{}", s.name)) {
                return Err(invalid(&key, format!("name `{}` must be unique and use a-z, 0-9, _", s.name)));
            }
            rockfrag_ims::SpectrumSettings::new(vec![s.period_s], s.damping)
                .map_err(|e| invalid(&key, e.to_string()))?;
            sa.push(SpectralOrdinate {
                name: s.name.clone(),
                period_s: s.period_s,
                damping: s.damping,
            });
        }
        let mut structures = Vec::new();
        let mut structure_names = std::collections::BTreeSet::new();
        for (i, entry) in file.structures.iter().enumerate() {
            let key = format!("structures[{i}]");
            if !valid_name(&entry.name) || !structure_names.insert(entry.name.clone()) {
                return Err(invalid(&key, format!("name `{}` must be unique and use a-z, 0-9, _", entry.name)));
            }
            let configurations = if entry.configurations.is_empty() {
                vec![crate::stages::Configuration { name: "bare".to_owned(), inerter: "none".to_owned(), sigma: 0.0 }]
            } else {
                entry.configurations.clone()
            };
            let mut config_names = std::collections::BTreeSet::new();
            for (j, c) in configurations.iter().enumerate() {
                if !valid_name(&c.name) || !config_names.insert(c.name.clone()) {
                    return Err(invalid(&format!("{key}.configurations[{j}]"), format!("name `{}` must be unique and use a-z, 0-9, _", c.name)));
                }
                entry
                    .model
                    .with_inerter(&c.inerter, c.sigma)
                    .to_model()
                    .map_err(|e| invalid(&format!("{key}.configurations[{j}] (`{}`)", c.name), e))?;
            }
            let scale_factors = if entry.scale_factors.is_empty() { vec![1.0] } else { entry.scale_factors.clone() };
            if let Some(bad) = scale_factors.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
                return Err(invalid(&format!("{key}.scale_factors"), format!("must be finite and > 0, got {bad}")));
            }
            let rtol = entry.rtol.unwrap_or(1e-9);
            if !(rtol.is_finite() && (1e-14..1e-2).contains(&rtol)) {
                return Err(invalid(&format!("{key}.rtol"), format!("must be in [1e-14, 1e-2), got {rtol}")));
            }
            for (j, ls) in entry.limit_states.iter().enumerate() {
                const EDPS: [&str; 4] = ["peak_rotation_rad", "peak_r_theta_ddot_g", "peak_rotation_over_alpha", "peak_angular_acceleration_over_p2_alpha"];
                if !EDPS.contains(&ls.edp.as_str()) || !(ls.capacity.is_finite() && ls.capacity > 0.0) {
                    return Err(invalid(&format!("{key}.limit_states[{j}]"), format!("edp must be one of {EDPS:?} and capacity > 0; got `{}`, {}", ls.edp, ls.capacity)));
                }
                const IMS: [&str; 3] = ["pga_g", "pgv_m_s", "t_uni_s"];
                if let Some(im) = ls.im.iter().find(|im| !IMS.contains(&im.as_str())) {
                    return Err(invalid(&format!("{key}.limit_states[{j}].im"), format!("the cloud-to-IDA IM of an analytical structure must be one of {IMS:?}; got `{im}`")));
                }
            }
            structures.push(crate::stages::Structure {
                name: entry.name.clone(),
                model: entry.model.clone(),
                configurations,
                scale_factors,
                rtol,
                limit_states: entry.limit_states.clone(),
            });
        }
        let mut walls = Vec::new();
        for (i, entry) in file.walls.iter().enumerate() {
            let key = format!("walls[{i}]");
            if !valid_name(entry.name()) || !structure_names.insert(entry.name().to_owned()) {
                return Err(invalid(&key, format!("name `{}` must be unique among structures and walls and use a-z, 0-9, _", entry.name())));
            }
            walls.push(entry.resolve(&key, base, None).map_err(|(k, m)| invalid(&k, m))?);
        }
        let hazard = match &file.hazard {
            Some(h) => {
                if let Some(t) = h.return_periods.iter().find(|t| !(t.is_finite() && **t > 0.0)) {
                    return Err(invalid("hazard.return_periods", format!("return periods must be finite and > 0 years; got {t}")));
                }
                let mut hazard = read_hazard_csv(&base.join(&h.file), &h.im)?;
                hazard.return_periods_yr = h.return_periods.clone();
                Some(hazard)
            }
            None => None,
        };
        let wall_profiles = match &file.wall_profiles {
            Some(p) => Some(p.resolve(&walls, base).map_err(|(k, m)| invalid(&k, m))?),
            None => None,
        };
        let mut flexible_sweeps = Vec::new();
        for (i, entry) in file.flexible_sweeps.iter().enumerate() {
            let key = format!("flexible_sweeps[{i}]");
            if !valid_name(entry.name()) || flexible_sweeps.iter().any(|s: &crate::stages::flexible_sweeps_stage::FlexibleSweep| s.name == entry.name()) {
                return Err(invalid(&key, format!("name `{}` must be unique and use a-z, 0-9, _", entry.name())));
            }
            flexible_sweeps.push(entry.resolve(&key).map_err(|(k, m)| invalid(&k, m))?);
        }
        let previous_medians = match &file.summary {
            Some(s) => Some(crate::summary::PreviousMedians::load(&base.join(&s.previous), &s.previous).map_err(|m| invalid("summary.previous", m))?),
            None => None,
        };
        let names: Vec<&str> = structures.iter().map(|s: &crate::stages::Structure| s.name.as_str()).chain(walls.iter().map(|w: &crate::walls::WallStructure| w.name.as_str())).collect();
        let all_limit_states = structures.iter().map(|s: &crate::stages::Structure| (s.name.as_str(), &s.limit_states)).chain(walls.iter().map(|w: &crate::walls::WallStructure| (w.name.as_str(), &w.limit_states)));
        for (name, states) in all_limit_states {
            for (j, ls) in states.iter().enumerate() {
                ls.validate_uncertainty().map_err(|m| invalid(&format!("{name}.limit_states[{j}]"), m))?;
            }
        }
        if let Some(m) = &file.fragility_methods {
            m.validate(&names).map_err(|(k, m)| invalid(&k, m))?;
        }
        for (j, v) in file.vulnerability.iter().enumerate() {
            v.validate(&names, j).map_err(|(k, m)| invalid(&k, m))?;
        }
        Ok(Study {
            name: file.study.name.clone(),
            origin: origin.to_owned(),
            text_sha256: crate::hash::sha256_hex(text.as_bytes()),
            record_paths,
            record_paths_as_written: file.study.records.clone(),
            selection: file.selection,
            ims: ImsParameters { t_uni, sa },
            spectra: SpectraParameters { periods_s, damping },
            structures,
            walls,
            hazard,
            wall_profiles,
            flexible_sweeps,
            previous_medians,
            thesis: file.thesis.clone(),
            thesis_fits: file.thesis_fit.clone(),
            thesis_ratios: file.thesis_ratios.clone(),
            fragility_methods: file.fragility_methods.clone(),
            cloud_to_ida: file.cloud_to_ida.unwrap_or_default(),
            vulnerability: file.vulnerability.clone(),
        })
    }

    /// An ad-hoc study over explicit files or folders (the `rockfrag ims` command): every
    /// component, catalogued or not.
    pub fn ad_hoc(paths: Vec<PathBuf>, ims: ImsParameters, spectra: SpectraParameters) -> Study {
        Study {
            name: "ad-hoc".to_owned(),
            origin: "<command line>".to_owned(),
            text_sha256: String::new(),
            record_paths_as_written: paths.iter().map(|p| p.display().to_string()).collect(),
            record_paths: paths,
            selection: Selection {
                thesis_set_only: false,
                components: ComponentFilter::All,
                rsn: Vec::new(),
                include_uncatalogued: true,
                scale: rockfrag_catalogue::RecordScaling::Unscaled,
            },
            ims,
            spectra,
            structures: Vec::new(),
            walls: Vec::new(),
            hazard: None,
            wall_profiles: None,
            flexible_sweeps: Vec::new(),
            previous_medians: None,
            thesis: Vec::new(),
            thesis_fits: Vec::new(),
            thesis_ratios: Vec::new(),
            fragility_methods: None,
            cloud_to_ida: rockfrag_fragility::CloudToIdaSettings::default(),
            vulnerability: Vec::new(),
        }
    }

    /// Resolved parameters as JSON (for the manifest and `status`).
    pub fn parameters_json(&self) -> serde_json::Value {
        serde_json::json!({
            "study": { "name": self.name, "records": self.record_paths_as_written },
            "selection": self.selection,
            "ims": self.ims,
            "spectra": self.spectra,
            "structures": self.structures,
            "walls": self.walls,
            "hazard": self.hazard,
            "wall_profiles": self.wall_profiles,
            "flexible_sweeps": self.flexible_sweeps,
        })
    }
}

/// g in m/s², re-exported for stage code.
pub const G: f64 = STANDARD_GRAVITY;
