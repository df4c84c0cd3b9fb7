//! The single error type of the crate.

use thiserror::Error;

/// Everything that can be rejected when validating inputs or settings.
///
/// Every variant carries the offending value(s). Statistical outcomes that
/// are properties of *valid* data (one-class or perfectly separated outcomes,
/// records that collapse during a rerun, too few records in the selection
/// box) are **not** errors: they are recorded in the result's status.
/// The enum is `#[non_exhaustive]`: new checks may add variants without a
/// breaking change.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FragilityError {
    /// No observations (or no cloud points) were given.
    #[error("no data: at least one observation is required")]
    EmptyData,

    /// The intensity-measure and outcome slices differ in length.
    #[error("{ims} intensity measures but {outcomes} outcomes")]
    LengthMismatch {
        /// Number of intensity measures.
        ims: usize,
        /// Number of outcomes.
        outcomes: usize,
    },

    /// A caller-supplied tracer of `cloud_to_ida_with` returned another number of record traces
    /// than it was given selected records.
    #[error("{traced} record traces returned for {selected} selected records")]
    TraceCountMismatch {
        /// Number of selected records handed to the tracer.
        selected: usize,
        /// Number of traces it returned.
        traced: usize,
    },

    /// An intensity measure that is not finite and `> 0`.
    #[error("intensity measure {index} must be finite and > 0, got {value}")]
    NonPositiveIm {
        /// Zero-based index of the observation / cloud point.
        index: usize,
        /// The rejected value.
        value: f64,
    },

    /// An outcome other than 0 (no exceedance) or 1 (exceedance).
    #[error("outcome {index} must be 0 or 1, got {value}")]
    InvalidOutcome {
        /// Zero-based index of the observation.
        index: usize,
        /// The rejected value.
        value: u8,
    },

    /// A demand-to-capacity ratio that is not finite and `> 0`.
    #[error("DCR of cloud point {index} must be finite and > 0, got {value}")]
    NonPositiveDcr {
        /// Zero-based index of the cloud point.
        index: usize,
        /// The rejected value.
        value: f64,
    },

    /// Two cloud points name the same record.
    #[error("record {record} appears in cloud points {first} and {second}")]
    DuplicateRecord {
        /// The repeated record index.
        record: usize,
        /// Position of its first occurrence.
        first: usize,
        /// Position of its second occurrence.
        second: usize,
    },

    /// Too few cloud points with distinct IMs to fit `ln DCR = ln a + b ln IM`
    /// with a residual standard deviation (eq 7.52 needs `N >= 3`).
    #[error("cloud regression needs >= 3 points with distinct IMs, got {count}")]
    TooFewCloudPoints {
        /// Number of usable points.
        count: usize,
    },

    /// Cloud regression coefficients that the procedure cannot use: `ln a`
    /// not finite, `b` not finite and `> 0` (demand must grow with the IM),
    /// or `β` not finite and `> 0`.
    #[error("cloud fit needs finite ln a, b > 0 and beta > 0, got ln a = {ln_a}, b = {b}, beta = {beta}")]
    InvalidCloudFit {
        /// Intercept `ln a`.
        ln_a: f64,
        /// Slope `b`.
        b: f64,
        /// Residual logarithmic standard deviation `β_DCR|IM`.
        beta: f64,
    },

    /// A stripe (or empirical point) with more exceedances than trials.
    #[error("stripe {index} has {exceedances} exceedances out of {trials} trials")]
    ExceedancesAboveTrials {
        /// Zero-based index of the stripe.
        index: usize,
        /// Number of exceedances `z_j`.
        exceedances: u32,
        /// Number of trials `n_j`.
        trials: u32,
    },

    /// The values and the censoring flags of a censored sample differ in length.
    #[error("{values} values but {flags} censoring flags")]
    CensoringLengthMismatch {
        /// Number of values.
        values: usize,
        /// Number of censoring flags.
        flags: usize,
    },

    /// A function argument outside its valid range (a median, a dispersion,
    /// a probability, a loss ratio...).
    #[error("argument `{name}` {requirement}, got {value}")]
    InvalidArgument {
        /// Name of the argument.
        name: &'static str,
        /// What the argument must satisfy.
        requirement: &'static str,
        /// The rejected value.
        value: f64,
    },

    /// A damage state of a vulnerability function with an invalid parameter
    /// (median or dispersion not finite and `> 0`, loss ratio outside
    /// `[0, 1]` or below the previous state's).
    #[error("damage state {index}: `{name}` {requirement}, got {value}")]
    InvalidDamageState {
        /// Zero-based index of the damage state.
        index: usize,
        /// Name of the offending field.
        name: &'static str,
        /// What the field must satisfy.
        requirement: &'static str,
        /// The rejected value.
        value: f64,
    },

    /// A solver or procedure setting outside its valid range.
    #[error("setting `{name}` {requirement}, got {value}")]
    InvalidSetting {
        /// Name of the setting.
        name: &'static str,
        /// What the setting must satisfy.
        requirement: &'static str,
        /// The rejected value (integers are converted to `f64`).
        value: f64,
    },
}
