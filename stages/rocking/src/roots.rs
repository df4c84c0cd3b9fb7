//! Scalar root bracketing and maximisation used by event location.

/// Locates a sign change of `g` in `[a, b]`, where `g(a)` has sign `pre_sign` (±1) and `g(b)` does
/// not (it is 0 or of the opposite sign). Returns a point `t` on the *post* side of the crossing
/// (`pre_sign·g(t) <= 0`) whose distance to the pre-side bracket end is at most `tol`, or a point
/// where `g` is exactly 0.
///
/// Illinois-modified regula falsi with a bisection safeguard (guaranteed linear-at-worst, typically
/// superlinear convergence), maintaining the bracket at every iteration.
pub(crate) fn locate_crossing(mut g: impl FnMut(f64) -> f64, a: f64, b: f64, pre_sign: f64, tol: f64) -> f64 {
    let (mut lo, mut hi) = (a, b);
    let mut g_lo = pre_sign * g(lo);
    let mut g_hi = pre_sign * g(hi);
    if g_lo.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        // Already on (or at) the post side at the bracket start: the crossing happened there
        // (e.g. a forcing jump exactly at a breakpoint).
        return lo;
    }
    if g_hi == 0.0 {
        return hi;
    }
    // Invariant: g_lo > 0 (pre side), g_hi < 0 (post side) in the pre-sign normalised function.
    let mut side = 0i8;
    for iteration in 0..400 {
        let width = hi - lo;
        let eps_t = 4.0 * f64::EPSILON * lo.abs().max(hi.abs());
        if width.abs() <= tol.max(eps_t) {
            break;
        }
        let mut x = if iteration % 8 == 7 {
            0.5 * (lo + hi)
        } else {
            (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        };
        if !(x > lo.min(hi) && x < lo.max(hi) && x.is_finite()) {
            x = 0.5 * (lo + hi);
        }
        let gx = pre_sign * g(x);
        if gx == 0.0 {
            return x;
        }
        if gx > 0.0 {
            lo = x;
            g_lo = gx;
            if side == 1 {
                g_hi *= 0.5;
            }
            side = 1;
        } else {
            hi = x;
            g_hi = gx;
            if side == -1 {
                g_lo *= 0.5;
            }
            side = -1;
        }
        // Guard against stagnation where x converges onto one end.
        if (x - lo.min(hi)).abs() < f64::MIN_POSITIVE && (x - lo.max(hi)).abs() < f64::MIN_POSITIVE {
            break;
        }
    }
    hi
}

/// Maximises `f` on `[a, b]` by golden-section search assuming unimodality; returns `(t, f(t))`,
/// the best point seen (endpoints included).
pub(crate) fn golden_max(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    let inv_phi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (a, b);
    let fa = f(a);
    let fb = f(b);
    let mut best = if fa >= fb { (a, fa) } else { (b, fb) };
    let mut x1 = hi - inv_phi * (hi - lo);
    let mut x2 = lo + inv_phi * (hi - lo);
    let mut f1 = f(x1);
    let mut f2 = f(x2);
    for _ in 0..200 {
        if (hi - lo).abs() <= tol.max(4.0 * f64::EPSILON * hi.abs()) {
            break;
        }
        if f1 >= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - inv_phi * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + inv_phi * (hi - lo);
            f2 = f(x2);
        }
    }
    for (t, v) in [(x1, f1), (x2, f2)] {
        if v > best.1 {
            best = (t, v);
        }
    }
    best
}

/// The largest float strictly below a finite positive `t` (left limit at a breakpoint).
pub(crate) fn before(t: f64) -> f64 {
    if t > 0.0 && t.is_finite() {
        f64::from_bits(t.to_bits() - 1)
    } else if t == 0.0 {
        -f64::MIN_POSITIVE
    } else {
        t
    }
}
