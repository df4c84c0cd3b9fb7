//! Cloud data points and the reasons for leaving one out of a fit.

use serde::{Deserialize, Serialize};

/// Why a cloud point takes no part in the demand regression.
///
/// The thesis fits demands of the *safe-rocking* cases only (§3.7.2);
/// overturned blocks have no finite peak rotation, non-converged analyses
/// have no trustworthy one, and a zero IM or EDP (e.g. no uplift at all, so
/// `t_uni = 0` or `θ_max = 0`) has no logarithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExclusionReason {
    /// The structure overturned under this record.
    Overturned,
    /// The response-history analysis did not converge.
    NotConverged,
    /// The IM or the EDP is `<= 0` (no logarithm). [`fit_power_law`]
    /// assigns this reason itself to non-excluded points with such values.
    ///
    /// [`fit_power_law`]: crate::fit_power_law
    NonPositive,
}

/// One record's result: an intensity measure and a demand (EDP, or a
/// demand-to-capacity ratio DCR, eq 7.54), possibly excluded from the fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CloudPoint {
    /// Intensity measure of the record (any positive unit, used through `ln`).
    pub im: f64,
    /// Engineering demand parameter (or DCR) of the structure under it.
    pub edp: f64,
    /// `Some(reason)` to leave the point out of the regression; such points
    /// are counted but their values are never inspected (they may be NaN).
    pub excluded: Option<ExclusionReason>,
}

impl CloudPoint {
    /// A point that takes part in the fit.
    pub fn new(im: f64, edp: f64) -> Self {
        Self {
            im,
            edp,
            excluded: None,
        }
    }

    /// A point excluded from the fit for `reason`.
    pub fn excluded(im: f64, edp: f64, reason: ExclusionReason) -> Self {
        Self {
            im,
            edp,
            excluded: Some(reason),
        }
    }
}
