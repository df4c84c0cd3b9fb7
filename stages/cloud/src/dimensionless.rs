//! Dimensionless intensity measures of rocking structures (thesis §3.7.1).

/// Standard acceleration of gravity (m/s²).
///
/// Equal to `rockfrag_records::STANDARD_GRAVITY` and
/// `rockfrag_ims::STANDARD_GRAVITY` (9.80665 m/s², CGPM 1901); duplicated so
/// that this crate depends on no other rockfrag crate.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Dimensionless uniform duration `p·t_uni` (thesis §3.7.1, Fig 3.18).
///
/// `p` is the frequency parameter of the block (rad/s), `t_uni` the uniform
/// duration (s) above the uplift threshold `g·tanα` (computed by
/// `rockfrag_ims::uniform_duration`). No validation: the product of the
/// inputs, NaN and infinities propagate.
pub fn p_t_uni(p: f64, t_uni: f64) -> f64 {
    p * t_uni
}

/// Dimensionless peak ground velocity `p·PGV/(g·tanα)` (thesis §3.7.1),
/// the IM of the overturning fragilities (§3.7.3).
///
/// `p` in rad/s, `pgv` in m/s, slenderness `alpha` in rad (`0 < α < π/2`
/// for a meaningful value), `g` = [`STANDARD_GRAVITY`]. No validation:
/// `α = 0` gives an infinite (or NaN) result.
pub fn p_pgv_over_g_tan_alpha(p: f64, pgv: f64, alpha: f64) -> f64 {
    p * pgv / (STANDARD_GRAVITY * alpha.tan())
}
