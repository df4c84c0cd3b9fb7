//! `fit_power_law` against two independent least-squares solutions.
//!
//! Sources: (1) the 2×2 normal equations in *raw* (uncentred) sums solved
//! by Cramer's rule, with β and R² recomputed from their textbook forms
//! (`SS_tot = Σy² − (Σy)²/N`); (2) nalgebra's SVD least-squares solve of
//! the N×2 design matrix `[1, ln IM]`. Random clouds from a fixed-seed
//! xorshift generator. Tolerance: 1e-10 relative (absolute below 1).

use nalgebra::{DMatrix, DVector};
use rockfrag_cloud::{fit_power_law, CloudPoint, ExclusionReason};

struct XorShift(u64);
impl XorShift {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn close(got: f64, want: f64, what: &str) {
    let tol = 1e-10 * want.abs().max(1.0);
    assert!((got - want).abs() <= tol, "{what}: {got} vs {want} (tol {tol})");
}

/// Raw-sum normal equations by Cramer's rule: (ln a, b, β, R²).
fn cramer(xs: &[f64], ys: &[f64]) -> (f64, f64, f64, f64) {
    let n = xs.len() as f64;
    let sx: f64 = xs.iter().sum();
    let sy: f64 = ys.iter().sum();
    let sxx: f64 = xs.iter().map(|x| x * x).sum();
    let sxy: f64 = xs.iter().zip(ys).map(|(x, y)| x * y).sum();
    let syy: f64 = ys.iter().map(|y| y * y).sum();
    let det = n * sxx - sx * sx;
    let ln_a = (sy * sxx - sx * sxy) / det;
    let b = (n * sxy - sx * sy) / det;
    let sse: f64 = xs
        .iter()
        .zip(ys)
        .map(|(x, y)| (y - ln_a - b * x).powi(2))
        .sum();
    let sst = syy - sy * sy / n;
    (ln_a, b, (sse / (n - 2.0)).sqrt(), 1.0 - sse / sst)
}

fn svd(xs: &[f64], ys: &[f64]) -> (f64, f64) {
    let a = DMatrix::from_fn(xs.len(), 2, |i, j| if j == 0 { 1.0 } else { xs[i] });
    let y = DVector::from_column_slice(ys);
    let sol = a.svd(true, true).solve(&y, 1e-14).unwrap();
    (sol[0], sol[1])
}

#[test]
fn fit_matches_cramer_and_svd_on_random_clouds() {
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    for case in 0..200 {
        let n_used = 3 + (rng.uniform() * 60.0) as usize;
        let a_true = (rng.uniform() * 6.0 - 3.0).exp();
        let b_true = rng.uniform() * 4.0 - 1.0;
        let noise = rng.uniform();
        let mut points = Vec::new();
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        while xs.len() < n_used {
            let im = (rng.uniform() * 5.0 - 3.0).exp();
            let edp = a_true * im.powf(b_true) * (noise * (2.0 * rng.uniform() - 1.0)).exp();
            // Interleave excluded points that must not influence the fit.
            let r = rng.uniform();
            if r < 0.1 {
                points.push(CloudPoint::excluded(im, f64::NAN, ExclusionReason::Overturned));
            } else if r < 0.15 {
                points.push(CloudPoint::new(im, 0.0));
            } else {
                points.push(CloudPoint::new(im, edp));
                xs.push(im.ln());
                ys.push(edp.ln());
            }
        }
        let m = fit_power_law(&points).unwrap();
        assert_eq!(m.n, n_used, "case {case}");
        let (ln_a, b, beta, r2) = cramer(&xs, &ys);
        close(m.a.ln(), ln_a, &format!("case {case} ln a (Cramer)"));
        close(m.b, b, &format!("case {case} b (Cramer)"));
        close(m.beta, beta, &format!("case {case} beta"));
        if n_used > 3 {
            close(m.r_squared, r2, &format!("case {case} R²"));
        }
        let (ln_a_svd, b_svd) = svd(&xs, &ys);
        close(m.a.ln(), ln_a_svd, &format!("case {case} ln a (SVD)"));
        close(m.b, b_svd, &format!("case {case} b (SVD)"));
    }
}
