//! Scaling invariances of the log-space regression (property-based).
//!
//! Source: `ln(k·IM) = ln k + ln IM` shifts x, so the slope, residuals, β
//! and R² are unchanged and `ln a' = ln a − b·ln k`, i.e. `a' = a·k^{−b}`;
//! scaling the EDP by `c` gives `a' = c·a`. Tolerance: 1e-9 (relative for
//! a, absolute for b, β, R²) — the shifts are exact in real arithmetic and
//! cost a few ulp of cancellation on ln values of order 10.

use proptest::prelude::*;
use rockfrag_cloud::{fit_power_law, CloudPoint};

fn cloud() -> impl Strategy<Value = Vec<(f64, f64)>> {
    prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0), 3..40).prop_filter(
        "ln IM needs spread",
        |v| {
            let (lo, hi) = v
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), &(x, _)| (l.min(x), h.max(x)));
            hi - lo > 0.1
        },
    )
}

proptest! {
    #[test]
    fn scaling_im_changes_a_by_k_pow_minus_b(v in cloud(), ln_k in -5.0f64..5.0, ln_c in -5.0f64..5.0) {
        let k = ln_k.exp();
        let c = ln_c.exp();
        let base: Vec<_> = v.iter().map(|&(x, y)| CloudPoint::new(x.exp(), y.exp())).collect();
        let im_scaled: Vec<_> = base.iter().map(|p| CloudPoint::new(k * p.im, p.edp)).collect();
        let edp_scaled: Vec<_> = base.iter().map(|p| CloudPoint::new(p.im, c * p.edp)).collect();
        let m = fit_power_law(&base).unwrap();
        let mk = fit_power_law(&im_scaled).unwrap();
        let mc = fit_power_law(&edp_scaled).unwrap();

        prop_assert!((mk.b - m.b).abs() < 1e-9, "b {} vs {}", mk.b, m.b);
        let want = m.a * k.powf(-m.b);
        prop_assert!(((mk.a - want) / want).abs() < 1e-9, "a {} vs {}", mk.a, want);
        prop_assert!((mk.beta - m.beta).abs() < 1e-9);
        prop_assert!((mk.r_squared - m.r_squared).abs() < 1e-9);

        prop_assert!((mc.b - m.b).abs() < 1e-9);
        prop_assert!(((mc.a - c * m.a) / (c * m.a)).abs() < 1e-9);
        prop_assert!((mc.beta - m.beta).abs() < 1e-9);

        // The IM at a given demand scales with k.
        let edp = m.median(1.0);
        let im1 = m.im_at_edp(edp);
        prop_assert!(((mk.im_at_edp(edp) - k * im1) / (k * im1)).abs() < 1e-8);
    }
}
