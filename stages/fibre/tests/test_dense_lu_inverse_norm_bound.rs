//! `DenseLu::inverse_norm_bound` is an upper bound on ‖A⁻¹‖∞ — the property the transient
//! solver's early convergence test relies on (a correction `K⁻¹R` can be bounded without the
//! solve) — and equals it on M-matrices.
//!
//! Reference: ‖A⁻¹‖∞ from nalgebra's own LU inverse (an independent factorisation), the
//! maximum absolute row sum. Tolerances: the bound must be ≥ (1 − 1e-12)·‖A⁻¹‖∞ (round-off of
//! the two computations); on M-matrices the two agree to 1e-12 relative.

use nalgebra::DMatrix;
use proptest::prelude::*;
use rockfrag_fibre::dense_lu::DenseLu;

fn inverse_norm(a: &DMatrix<f64>) -> f64 {
    let inv = a.clone().lu().try_inverse().expect("invertible");
    (0..inv.nrows()).map(|i| inv.row(i).iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
}

fn matrix(n: usize, entries: &[f64], dominance: f64, sparsity: &[bool]) -> DMatrix<f64> {
    let mut a = DMatrix::from_fn(n, n, |i, j| if sparsity[(i * n + j) % sparsity.len()] || i == j { entries[(i * n + j) % entries.len()] } else { 0.0 });
    for i in 0..n {
        let off: f64 = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].abs()).sum();
        a[(i, i)] = a[(i, i)].signum().max(0.5).copysign(a[(i, i)]) * (dominance * off + 1.0);
    }
    a
}

proptest! {
    #[test]
    fn bound_is_an_upper_bound(n in 1usize..24, entries in prop::collection::vec(-10.0f64..10.0, 1..64), sparsity in prop::collection::vec(any::<bool>(), 1..17), dominance in 0.0f64..2.0) {
        let a = matrix(n, &entries, dominance, &sparsity);
        let mut lu = DenseLu::new(n);
        if lu.factor(&a).is_ok() {
            let exact = inverse_norm(&a);
            prop_assert!(lu.inverse_norm_bound() >= (1.0 - 1e-12) * exact, "bound {} < norm {}", lu.inverse_norm_bound(), exact);
        }
    }

    /// For a symmetric strictly diagonally dominant M-matrix (positive diagonal, non-positive
    /// off-diagonal entries) partial pivoting does not pivot, `L⁻¹` and `U⁻¹` are non-negative
    /// and the bound is the norm itself: equal to 1e-12 relative.
    #[test]
    fn bound_is_the_norm_for_m_matrices(n in 1usize..24, entries in prop::collection::vec(0.0f64..10.0, 1..64), sparsity in prop::collection::vec(any::<bool>(), 1..17), dominance in 1.0f64..2.0) {
        let mut a = DMatrix::from_fn(n, n, |i, j| if i != j && sparsity[(i.min(j) * n + i.max(j)) % sparsity.len()] { -entries[(i.min(j) * n + i.max(j)) % entries.len()] } else { 0.0 });
        for i in 0..n {
            let off: f64 = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].abs()).sum();
            a[(i, i)] = dominance * off + 1.0;
        }
        let mut lu = DenseLu::new(n);
        lu.factor(&a).expect("diagonally dominant");
        let exact = inverse_norm(&a);
        prop_assert!((lu.inverse_norm_bound() / exact - 1.0).abs() <= 1e-12, "bound {} vs norm {}", lu.inverse_norm_bound(), exact);
    }
}

#[test]
fn bound_is_infinite_before_a_factorisation_and_after_a_failed_one() {
    let mut lu = DenseLu::new(2);
    assert!(lu.inverse_norm_bound().is_infinite());
    let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
    assert!(lu.factor(&singular).is_err());
    assert!(lu.inverse_norm_bound().is_infinite());
}
