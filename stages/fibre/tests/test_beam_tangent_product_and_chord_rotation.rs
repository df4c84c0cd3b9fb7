//! `TimoshenkoBeam::tangent_product` equals `tangent()·x` (relative 1e-12 of `Σ|K_ij x_j|`) at
//! random corotated states; the tangent is exactly antisymmetric between the two ends'
//! translations (the structure its evaluation relies on); the chord rotation's
//! `small_angle_atan2` is within 2 ulp of `f64::atan2`.
use proptest::prelude::*;
use rockfrag_fibre::timoshenko_beam::TimoshenkoBeam;

fn beam(ang: f64, len: f64) -> TimoshenkoBeam {
    let end = (len * ang.sin(), len * ang.cos());
    TimoshenkoBeam::new([Some(0); 6], (0.1, 0.2), (0.1 + end.0, 0.2 + end.1), 11e6, 0.5, 0.26, 660e3, 0.4167)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn tangent_product_equals_matrix_product(u in prop::array::uniform6(-0.2f64..0.2), x in prop::array::uniform6(-1.0f64..1.0), ang in -3.2f64..3.2, len in 0.5f64..5.0) {
        let mut b = beam(ang, len);
        b.set_trial(&u);
        let k = b.tangent();
        let p = b.tangent_product(&x);
        for i in 0..6 {
            let kx: f64 = (0..6).map(|j| k[i][j] * x[j]).sum();
            let scale: f64 = (0..6).map(|j| (k[i][j] * x[j]).abs()).sum::<f64>().max(1e-300);
            prop_assert!((p[i] - kx).abs() <= 1e-12 * scale, "row {i}: product {} vs K·x {} (scale {scale})", p[i], kx);
        }
    }

    #[test]
    fn tangent_end_translations_antisymmetric(u in prop::array::uniform6(-0.2f64..0.2), ang in -3.2f64..3.2, len in 0.5f64..5.0) {
        let mut b = beam(ang, len);
        b.set_trial(&u);
        let k = b.tangent();
        // K is symmetric up to round-off
        for (i, row) in k.iter().enumerate() {
            for (j, &kij) in row.iter().enumerate() {
                let m = kij.abs().max(k[j][i].abs()).max(1.0);
                prop_assert!((kij - k[j][i]).abs() <= 1e-9 * m);
            }
        }
        for &(a, b2) in &[(0usize, 3usize), (1, 4)] {
            prop_assert_eq!(k[b2], k[a].map(|x| -x));
            for row in &k {
                prop_assert_eq!(row[b2], -row[a]);
            }
        }
    }
}

/// Distance in units in the last place between two finite doubles of the same sign (or zero).
fn ulps(a: f64, b: f64) -> u64 {
    let key = |x: f64| {
        let i = x.to_bits() as i64;
        if i < 0 {
            i64::MIN - i
        } else {
            i
        }
    };
    key(a).abs_diff(key(b))
}

/// The chord rotation's `small_angle_atan2(y, x)` is within 2 ulp of `f64::atan2` over a sweep
/// of angles through the series range (|y| ≤ x/10) and well beyond it (library fallback, equal),
/// at several radii; zero and NaN.
#[test]
fn small_angle_atan2_matches_atan2() {
    let mut worst = 0u64;
    let n = 200_000;
    for r in [1.0, 0.999_999_9, 1e-3, 3.7, 1e6] {
        for k in 0..=n {
            // angles in [−π, π], densest near zero
            let s = -1.0 + 2.0 * k as f64 / n as f64;
            for ang in [s * std::f64::consts::PI, s * 0.11, s * 1e-6] {
                let (y, x) = (r * ang.sin(), r * ang.cos());
                let got = TimoshenkoBeam::small_angle_atan2(y, x);
                let want = y.atan2(x);
                let d = ulps(got, want);
                assert!(d <= 2, "atan2({y:e}, {x:e}): {got:e} vs {want:e} ({d} ulp)");
                if !(x > 0.0 && y.abs() <= 0.1 * x) {
                    assert_eq!(got.to_bits(), want.to_bits(), "fallback at ({y:e}, {x:e})");
                }
                worst = worst.max(d);
            }
        }
    }
    // zero (the sign of a zero rotation is not kept) and NaN propagation
    assert_eq!(TimoshenkoBeam::small_angle_atan2(0.0, 1.0), 0.0);
    assert_eq!(TimoshenkoBeam::small_angle_atan2(-0.0, 1.0), 0.0);
    assert!(TimoshenkoBeam::small_angle_atan2(f64::NAN, 1.0).is_nan());
    assert!(TimoshenkoBeam::small_angle_atan2(0.01, f64::NAN).is_nan());
    println!("worst distance from f64::atan2: {worst} ulp");
    assert!(worst <= 2);
}
