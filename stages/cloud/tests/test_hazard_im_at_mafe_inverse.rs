//! `HazardCurve::im_at_mafe`, the IM of a return period, against closed forms.
//!
//! Reference values: a pure power-law curve λ(im) = k0·im^(−k) sampled at nodes is log-log
//! linear between them, so the inverse is exactly im = (λ/k0)^(−1/k) (tolerance 1e-12
//! relative, a few ulp of the exp/ln chain); nodes invert to themselves exactly; outside the
//! curve's MAFE range there is no value; a flat run of equal MAFEs gives its smallest IM.
use rockfrag_cloud::HazardCurve;

#[test]
fn inverse_of_a_sampled_power_law_is_the_closed_form() {
    let (k0, k) = (1e-4_f64, 2.5_f64);
    let im: Vec<f64> = (0..12).map(|i| 0.02 * 1.5_f64.powi(i)).collect();
    let mafe: Vec<f64> = im.iter().map(|x| k0 * x.powf(-k)).collect();
    let curve = HazardCurve::new(im.clone(), mafe.clone()).unwrap();
    for t in [50.0, 475.0, 975.0, 2475.0] {
        let lambda = 1.0 / t;
        if lambda > mafe[0] || lambda < mafe[11] {
            continue;
        }
        let want = (lambda / k0).powf(-1.0 / k);
        let got = curve.im_at_mafe(lambda).unwrap();
        assert!((got / want - 1.0).abs() < 1e-12, "T = {t}: {got} vs {want}");
        // and back through the forward interpolation
        assert!((curve.mafe_at(got).unwrap() / lambda - 1.0).abs() < 1e-12);
    }
    for (x, l) in im.iter().zip(&mafe) {
        assert_eq!(curve.im_at_mafe(*l), Some(*x), "a node inverts to itself");
    }
    assert_eq!(curve.im_at_mafe(mafe[0] * 1.01), None, "above the largest MAFE");
    assert_eq!(curve.im_at_mafe(mafe[11] * 0.99), None, "below the smallest MAFE");
    assert_eq!(curve.im_at_mafe(f64::NAN), None);
}

#[test]
fn a_flat_run_gives_its_smallest_im() {
    let curve = HazardCurve::new(vec![0.1, 0.2, 0.4, 0.8], vec![1e-2, 1e-3, 1e-3, 1e-4]).unwrap();
    assert_eq!(curve.im_at_mafe(1e-3), Some(0.2));
    // inside the last segment: log-log linear between (0.4, 1e-3) and (0.8, 1e-4)
    let want = 0.4 * (2.0_f64).powf((5e-4_f64 / 1e-3).ln() / (1e-4_f64 / 1e-3).ln());
    let got = curve.im_at_mafe(5e-4).unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "{got} vs {want}");
}
