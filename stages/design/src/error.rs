//! The crate's error type.

/// Everything that can go wrong in a design computation. Variants carry the offending values.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// A specification or argument field is out of its admissible range.
    #[error("invalid `{field}` = {value}: {reason}")]
    InvalidField {
        /// Dotted path of the field (e.g. `site.peak_ground_acceleration_g`).
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What is required.
        reason: String,
    },
    /// The TOML text could not be parsed into a [`crate::BuildingSpec`].
    #[error("building specification is not valid TOML for the schema: {message}")]
    Parse {
        /// Parser message (names the field and line).
        message: String,
    },
    /// No thesis building with this storey count is shipped.
    #[error("no thesis building with {storeys} storeys (available: 3, 6, 9)")]
    UnknownThesisBuilding {
        /// Requested storey count.
        storeys: usize,
    },
    /// The rocking section cannot equilibrate the tension demand at the given rotation.
    #[error("rocking section of length {wall_length} m cannot reach equilibrium at rotation {rotation} rad: {reason}")]
    NoSectionEquilibrium {
        /// Wall length l_w [m].
        wall_length: f64,
        /// Imposed rotation θ_imp [rad].
        rotation: f64,
        /// Why.
        reason: String,
    },
    /// The design procedure cannot produce a wall for these inputs: `cause` says why (with the
    /// numbers), `inputs` names the building fields that drive it.
    #[error("infeasible design: {cause}; driven by {inputs}")]
    Infeasible {
        /// What makes the design impossible, with the offending values.
        cause: String,
        /// The building-file fields (dotted paths, with their values) that drive the cause.
        inputs: String,
    },
    /// None of the candidate walls satisfies the design limits.
    #[error("no feasible wall among the candidates: {failures:?}")]
    NoFeasibleWall {
        /// (length, thickness, first violated limit) per candidate.
        failures: Vec<(f64, f64, String)>,
    },
    /// No bar combination can supply the required area.
    #[error("no {what} bar combination (at most {max_bars} bars, largest diameter {largest_diameter_mm} mm) reaches {required_area_m2} m²")]
    NoBarCombination {
        /// Which element (dissipater, fuse).
        what: String,
        /// Required area [m²].
        required_area_m2: f64,
        /// Largest bar count tried.
        max_bars: usize,
        /// Largest diameter tried [mm].
        largest_diameter_mm: f64,
    },
    /// The designed wall is rejected by the fibre model's archetype validation
    /// (`rockfrag_fibre::WallArchetype::new`), or its TOML cannot be written.
    #[error("archetype {archetype:?} of the fibre model: {message}")]
    Archetype {
        /// Archetype name (`pt_clt_<storeys>`).
        archetype: String,
        /// The fibre crate's (or TOML writer's) message, naming the field and value.
        message: String,
    },
    /// Record-selection input is inconsistent.
    #[error("record selection: {reason} (records {records}, periods {periods}, k {k})")]
    Selection {
        /// What is wrong.
        reason: String,
        /// Number of candidate records.
        records: usize,
        /// Number of periods.
        periods: usize,
        /// Requested subset size.
        k: usize,
    },
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, DesignError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite and > 0"))
    }
}

/// Check that `value` is finite and ≥ 0.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, DesignError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "must be finite and >= 0"))
    }
}

/// Build an [`DesignError::InvalidField`].
pub(crate) fn invalid(field: &str, value: impl std::fmt::Debug, reason: &str) -> DesignError {
    DesignError::InvalidField { field: field.to_string(), value: format!("{value:?}"), reason: reason.to_string() }
}
