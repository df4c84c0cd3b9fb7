//! `DenseLu` on random sparse and dense systems (sizes 1..=40): dense, random sparse, the wall
//! models' band-plus-arrow pattern (foundation DOFs coupled to the last DOFs), rows/columns of
//! constrained DOFs zeroed with a unit diagonal, systems that need row interchanges (zero or
//! tiny diagonals), and a workspace reused while the pattern changes between factorisations.
//!
//! References:
//! - nalgebra's `FullPivLU` (complete pivoting): on the well-conditioned systems (diagonally
//!   dominant, possibly row-permuted) the solutions agree to 1e-10 relative (max-norm); on
//!   arbitrary random systems the residual `‖Ax − b‖∞ / (‖A‖∞‖x‖∞ + ‖b‖∞)` is below
//!   1e-13 (backward stability, n ≤ 40).
//! - the plain dense elimination with partial pivoting (first largest |entry| of the column),
//!   column-wise forward and row-wise back substitution, written out below: `DenseLu` skips
//!   only exact zeros, so its solution is bitwise the same, and so is its zero-pivot error.
//! - `inverse_norm_bound` (the transient solver's early convergence test bounds a correction
//!   `K⁻¹R` with it): ≥ (1 − 1e-12)·‖A⁻¹‖∞ of nalgebra's LU inverse (maximum absolute row sum)
//!   on any factorisable matrix, and equal to it to 1e-12 relative on M-matrices.
#![allow(clippy::needless_range_loop)] // the reference dense loops index several rows at once
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use rockfrag_fibre::dense_lu::DenseLu;

/// The plain dense loops (row-major, full row interchanges); `Err((step, pivot))` as `DenseLu`.
fn reference_solve(m: &DMatrix<f64>, b: &[f64]) -> Result<Vec<f64>, (usize, f64)> {
    let n = m.nrows();
    let mut a: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| m[(i, j)]).collect()).collect();
    let scale = m.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let tiny = scale * 1e-300_f64.max(f64::EPSILON * 1e-6);
    let mut piv: Vec<usize> = (0..n).collect();
    for k in 0..n {
        let mut p = k;
        let mut best = a[k][k].abs();
        for i in k + 1..n {
            if a[i][k].abs() > best {
                best = a[i][k].abs();
                p = i;
            }
        }
        if best <= tiny || !best.is_finite() {
            return Err((k, a[p][k]));
        }
        a.swap(k, p);
        piv.swap(k, p);
        for i in k + 1..n {
            if a[i][k] == 0.0 {
                continue;
            }
            let l = a[i][k] / a[k][k];
            a[i][k] = l;
            for j in k + 1..n {
                if a[k][j] != 0.0 {
                    a[i][j] -= l * a[k][j];
                }
            }
        }
    }
    let mut x: Vec<f64> = piv.iter().map(|&p| b[p]).collect();
    for j in 0..n {
        for i in j + 1..n {
            if a[i][j] != 0.0 {
                x[i] -= a[i][j] * x[j];
            }
        }
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for j in i + 1..n {
            if a[i][j] != 0.0 {
                s -= a[i][j] * x[j];
            }
        }
        x[i] = s / a[i][i];
    }
    Ok(x)
}

/// The comparison-matrix bound `‖M(U)⁻¹ M(L)⁻¹ e‖∞` over the dense loops' factors (row-major,
/// rows interchanged in full), entries in the order of the dense substitutions.
fn reference_bound(m: &DMatrix<f64>) -> Option<f64> {
    let n = m.nrows();
    let mut a: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| m[(i, j)]).collect()).collect();
    for k in 0..n {
        let mut p = k;
        for i in k + 1..n {
            if a[i][k].abs() > a[p][k].abs() {
                p = i;
            }
        }
        if a[p][k] == 0.0 {
            return None;
        }
        a.swap(k, p);
        for i in k + 1..n {
            if a[i][k] != 0.0 {
                let l = a[i][k] / a[k][k];
                a[i][k] = l;
                for j in k + 1..n {
                    if a[k][j] != 0.0 {
                        a[i][j] -= l * a[k][j];
                    }
                }
            }
        }
    }
    let mut y = vec![1.0; n];
    for j in 0..n {
        for i in j + 1..n {
            if a[i][j] != 0.0 {
                y[i] += a[i][j].abs() * y[j];
            }
        }
    }
    let mut bound = 0.0f64;
    for i in (0..n).rev() {
        let mut s = y[i];
        for j in i + 1..n {
            if a[i][j] != 0.0 {
                s += a[i][j].abs() * y[j];
            }
        }
        y[i] = s / a[i][i].abs();
        bound = bound.max(y[i]);
    }
    Some(if bound.is_finite() { bound } else { f64::INFINITY })
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |s, x| s.max(x.abs()))
}

/// Solve with `lu` (factorised already) and check it against both references.
fn check_solution(lu: &mut DenseLu, m: &DMatrix<f64>, b: &[f64], well_conditioned: bool) -> Result<(), TestCaseError> {
    let n = m.nrows();
    let mut x = b.to_vec();
    lu.solve(&mut x);
    // bitwise the plain dense loops
    let reference = reference_solve(m, b).map_err(|e| TestCaseError::fail(format!("reference failed: {e:?}")))?;
    for (i, (a, r)) in x.iter().zip(&reference).enumerate() {
        prop_assert!(a == r || (a.is_nan() && r.is_nan()), "x[{i}] = {a:e}, dense loops give {r:e}");
    }
    // backward stable: small residual
    let xv = DVector::from_column_slice(&x);
    let bv = DVector::from_column_slice(b);
    let r = m * &xv - &bv;
    let norm_a = (0..n).map(|i| m.row(i).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0f64, f64::max);
    let rel = max_abs(r.as_slice()) / (norm_a * max_abs(&x) + max_abs(b)).max(f64::MIN_POSITIVE);
    prop_assert!(rel <= 1e-13, "relative residual {rel:e} (n = {n})");
    if well_conditioned {
        let full = m.clone().full_piv_lu().solve(&bv).ok_or_else(|| TestCaseError::fail("FullPivLU failed"))?;
        let diff = max_abs((&xv - &full).as_slice()) / max_abs(full.as_slice()).max(f64::MIN_POSITIVE);
        prop_assert!(diff <= 1e-10, "solution differs from FullPivLU by {diff:e} (n = {n})");
    }
    Ok(())
}

/// Pattern kinds of the generated matrices.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Dense,
    Sparse,
    /// Band of half-width `w` plus the first two DOFs coupled with the last three.
    BandArrow(usize),
}

/// A matrix of `n` with the pattern `kind`, entries from `vals` (cycled), a diagonal scaled by
/// `dominance` × the row sum (0 = as drawn), and the DOFs in `constrained` zeroed with a unit
/// diagonal.
fn build(n: usize, kind: Kind, vals: &[f64], keep: &[bool], dominance: f64, constrained: &[usize]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, n);
    let mut next = 0;
    let draw = |next: &mut usize| {
        let v = vals[*next % vals.len()];
        let k = keep[*next % keep.len()];
        *next += 1;
        (v, k)
    };
    for i in 0..n {
        for j in 0..n {
            let inside = match kind {
                Kind::Dense => true,
                Kind::Sparse => true,
                Kind::BandArrow(w) => i.abs_diff(j) <= w || (i < 2 && j + 3 >= n) || (j < 2 && i + 3 >= n),
            };
            let (v, k) = draw(&mut next);
            if inside && (i == j || !matches!(kind, Kind::Sparse) || k) {
                m[(i, j)] = v;
            }
        }
    }
    if dominance > 0.0 {
        for i in 0..n {
            let s: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            m[(i, i)] = dominance * (s + 1.0) * if m[(i, i)] < 0.0 { -1.0 } else { 1.0 };
        }
    }
    for &c in constrained {
        if c < n {
            for j in 0..n {
                m[(c, j)] = 0.0;
                m[(j, c)] = 0.0;
            }
            m[(c, c)] = 1.0;
        }
    }
    m
}

fn kind_strategy() -> impl Strategy<Value = Kind> {
    prop_oneof![Just(Kind::Dense), Just(Kind::Sparse), (1usize..8).prop_map(Kind::BandArrow)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Diagonally dominant systems (well conditioned), optionally row-permuted so that the
    /// pivots must come from below the diagonal (the diagonal may then be zero).
    #[test]
    fn well_conditioned_systems_match_full_pivoting(
        n in 1usize..=40,
        kind in kind_strategy(),
        vals in prop::collection::vec(-1.0f64..1.0, 64..200),
        keep in prop::collection::vec(prop::bool::weighted(0.2), 37..101),
        constrained in prop::collection::vec(0usize..40, 0..5),
        shift in 0usize..40,
        rhs in prop::collection::vec(-1e3f64..1e3, 40),
    ) {
        let m = build(n, kind, &vals, &keep, 2.0, &constrained);
        // cyclic row shift: a permuted dominant matrix needs interchanges at (nearly) every step
        let s = shift % n;
        let m = DMatrix::from_fn(n, n, |i, j| m[((i + s) % n, j)]);
        let mut lu = DenseLu::new(n);
        prop_assert!(lu.inverse_norm_bound() == f64::INFINITY);
        prop_assert!(lu.factor(&m).is_ok());
        check_solution(&mut lu, &m, &rhs[..n], true)?;
        // ‖A⁻¹‖∞ bound: bitwise the dense loops' comparison bound, and above nalgebra's inverse
        let bound = lu.inverse_norm_bound();
        prop_assert!(Some(bound.to_bits()) == reference_bound(&m).map(f64::to_bits), "{bound:e} vs {:?}", reference_bound(&m));
        let inverse = m.clone().try_inverse().ok_or_else(|| TestCaseError::fail("no inverse"))?;
        let norm = (0..n).map(|i| inverse.row(i).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0f64, f64::max);
        prop_assert!(norm <= bound * (1.0 + 1e-12), "‖A⁻¹‖∞ = {norm:e} > bound {bound:e}");
    }

    /// Arbitrary random systems (any conditioning, pivoting needed): backward stable, bitwise
    /// the dense loops; a zero pivot gives the same error as the dense loops.
    #[test]
    fn random_systems_are_backward_stable(
        n in 1usize..=40,
        kind in kind_strategy(),
        vals in prop::collection::vec(-1.0f64..1.0, 64..200),
        keep in prop::collection::vec(prop::bool::weighted(0.3), 37..101),
        constrained in prop::collection::vec(0usize..40, 0..4),
        rhs in prop::collection::vec(-1.0f64..1.0, 40),
    ) {
        let m = build(n, kind, &vals, &keep, 0.0, &constrained);
        let mut lu = DenseLu::new(n);
        match (lu.factor(&m), reference_solve(&m, &rhs[..n])) {
            (Ok(()), Ok(_)) => check_solution(&mut lu, &m, &rhs[..n], false)?,
            (Err(e), Err(r)) => prop_assert!(e.0 == r.0 && e.1.to_bits() == r.1.to_bits(), "{e:?} vs {r:?}"),
            (a, b) => prop_assert!(false, "DenseLu {a:?}, dense loops {:?}", b.map(|_| ())),
        }
    }

    /// One workspace, a sequence of factorisations whose patterns grow, shrink and change
    /// (entries that were exact zeros become nonzero and back), each solved twice.
    #[test]
    fn reused_workspace_follows_changing_patterns(
        n in 1usize..=40,
        steps in prop::collection::vec((kind_strategy(), prop::collection::vec(prop::bool::weighted(0.25), 37..101), 0usize..40), 2..6),
        vals in prop::collection::vec(-1.0f64..1.0, 64..200),
        rhs in prop::collection::vec(-1.0f64..1.0, 40),
    ) {
        let mut lu = DenseLu::new(n);
        for (kind, keep, c) in steps {
            let m = build(n, kind, &vals, &keep, 1.5, &[c]);
            prop_assert!(lu.factor(&m).is_ok());
            check_solution(&mut lu, &m, &rhs[..n], true)?;
            let b2: Vec<f64> = rhs[..n].iter().rev().copied().collect();
            check_solution(&mut lu, &m, &b2, true)?;
        }
    }
}

#[test]
fn singular_matrices_give_err() {
    // rank one: the second pivot is exactly zero
    let m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
    let mut lu = DenseLu::new(2);
    assert_eq!(lu.factor(&m), Err((1, 0.0)));
    // zero matrix
    let mut lu = DenseLu::new(3);
    assert_eq!(lu.factor(&DMatrix::zeros(3, 3)), Err((0, 0.0)));
    // a zero column in the middle of a band (an unconstrained massless DOF)
    let mut m = build(12, Kind::BandArrow(3), &[0.3, -0.7, 0.2, 0.9, -0.1], &[true], 2.0, &[]);
    for i in 0..12 {
        m[(i, 5)] = 0.0;
    }
    let mut lu = DenseLu::new(12);
    assert_eq!(lu.factor(&m).map_err(|e| e.0), Err(5));
    // tiny relative to the largest entry
    let m = DMatrix::from_row_slice(2, 2, &[1e20, 0.0, 0.0, 1e-10]);
    assert_eq!(DenseLu::new(2).factor(&m), Err((1, 1e-10)));
    // non-finite
    let m = DMatrix::from_row_slice(2, 2, &[f64::NAN, 1.0, 1.0, 1.0]);
    assert!(DenseLu::new(2).factor(&m).is_err());
    let m = DMatrix::from_row_slice(2, 2, &[f64::INFINITY, 1.0, 1.0, 1.0]);
    assert!(DenseLu::new(2).factor(&m).is_err());
    // after an error the workspace factorises and solves again
    let mut lu = DenseLu::new(2);
    assert!(lu.factor(&DMatrix::zeros(2, 2)).is_err());
    assert_eq!(lu.inverse_norm_bound(), f64::INFINITY);
    let mut x = [1.0, 1.0];
    lu.solve(&mut x); // no panic (the result is meaningless)
    let m = DMatrix::from_row_slice(2, 2, &[0.0, 2.0, 4.0, 1.0]);
    lu.factor(&m).expect("regular");
    let mut x = [2.0, 9.0];
    lu.solve(&mut x);
    assert_eq!(x, [2.0, 1.0]);
}

#[test]
fn empty_and_scalar_systems() {
    let mut lu = DenseLu::new(0);
    lu.factor(&DMatrix::zeros(0, 0)).expect("empty");
    lu.solve(&mut []);
    let mut lu = DenseLu::new(1);
    lu.factor(&DMatrix::from_element(1, 1, 4.0)).expect("scalar");
    let mut x = [2.0];
    lu.solve(&mut x);
    assert_eq!(x, [0.5]);
}

// ---- the bound on ‖A⁻¹‖∞ against nalgebra's inverse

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
