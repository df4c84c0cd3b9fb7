//! [`DenseLu`]: an allocation-free dense LU factorisation with partial pivoting, reused by the
//! Newton loops (the workspace is allocated once per analysis).
//! Exact zeros of the pivot row and of the factors are skipped (elimination and substitution),
//! which keeps the floating-point operations and their order identical to the dense loops.

use nalgebra::DMatrix;

/// Dense LU factors (row-major, in place) and the row permutation.
#[derive(Debug, Clone)]
pub struct DenseLu {
    n: usize,
    lu: Vec<f64>,
    piv: Vec<usize>,
    work: Vec<f64>,
    /// Nonzero pattern of the factors (CSR offsets/indices): strict lower part of `L` by columns
    /// (rows ascending) and strict upper part of `U` by rows (columns ascending). Only exact zeros are skipped, so the
    /// sparse loops perform the same floating-point operations in the same order as dense ones.
    l_start: Vec<usize>,
    l_entries: Vec<(usize, f64)>,
    u_start: Vec<usize>,
    u_entries: Vec<(usize, f64)>,
    diag: Vec<f64>,
    /// Scratch: nonzero columns (> k) of the pivot row during elimination.
    row_nz: Vec<usize>,
    /// `‖M(U)⁻¹ M(L)⁻¹ e‖∞ ≥ ‖A⁻¹‖∞` of the last factorisation (see
    /// [`Self::inverse_norm_bound`]).
    inverse_bound: f64,
}

impl DenseLu {
    /// Workspace for `n × n` systems.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            lu: vec![0.0; n * n],
            piv: (0..n).collect(),
            work: vec![0.0; n],
            l_start: Vec::with_capacity(n + 1),
            l_entries: Vec::with_capacity(n * n),
            u_start: Vec::with_capacity(n + 1),
            u_entries: Vec::with_capacity(n * n),
            diag: vec![0.0; n],
            row_nz: Vec::with_capacity(n),
            inverse_bound: f64::INFINITY,
        }
    }
    /// Factorise `m` (copied). On a zero/non-finite pivot returns `Err((row, pivot))`.
    pub fn factor(&mut self, m: &DMatrix<f64>) -> Result<(), (usize, f64)> {
        let n = self.n;
        // invalidate the sparsity pattern until this factorisation succeeds
        self.l_start.clear();
        self.u_start.clear();
        self.inverse_bound = f64::INFINITY;
        for (j, column) in m.as_slice().chunks_exact(n).enumerate() {
            for (row, &v) in self.lu.chunks_exact_mut(n).zip(column) {
                row[j] = v;
            }
        }
        // max |m_ij| in eight independent lanes (a maximum is exact whatever the order, so this
        // is the running maximum without its n²-long dependency chain)
        let mut lanes = [0.0f64; 8];
        let chunks = m.as_slice().chunks_exact(8);
        for &v in chunks.remainder() {
            lanes[0] = lanes[0].max(v.abs());
        }
        for c in chunks {
            for (l, &v) in lanes.iter_mut().zip(c) {
                *l = l.max(v.abs());
            }
        }
        let scale = lanes.iter().fold(0.0f64, |s, &l| s.max(l));
        for (i, p) in self.piv.iter_mut().enumerate() {
            *p = i;
        }
        let tiny = scale * 1e-300_f64.max(f64::EPSILON * 1e-6);
        for k in 0..n {
            let mut p = k;
            let mut best = self.lu[k * n + k].abs();
            let below = self.lu.get((k + 1) * n + k..).unwrap_or(&[]);
            for (i, x) in below.iter().step_by(n).enumerate() {
                let v = x.abs();
                if v > best {
                    best = v;
                    p = k + 1 + i;
                }
            }
            if best <= tiny || !best.is_finite() {
                return Err((k, self.lu[p * n + k]));
            }
            if p != k {
                for j in 0..n {
                    self.lu.swap(k * n + j, p * n + j);
                }
                self.piv.swap(k, p);
            }
            let pivot = self.lu[k * n + k];
            let (head, tail) = self.lu.split_at_mut((k + 1) * n);
            let row_k = &head[k * n..k * n + n];
            // Updates by exact zeros of the pivot row are no-ops: skip them.
            self.row_nz.clear();
            self.row_nz.extend(((k + 1)..n).filter(|&j| row_k[j] != 0.0));
            for row_i in tail.chunks_exact_mut(n) {
                if row_i[k] == 0.0 {
                    continue; // l = 0: the row is unchanged (its stored ±0 factor is skipped too)
                }
                let l = row_i[k] / pivot;
                row_i[k] = l;
                if l != 0.0 {
                    for &j in &self.row_nz {
                        row_i[j] -= l * row_k[j];
                    }
                }
            }
        }
        self.store_pattern(false);
        self.inverse_bound = self.comparison_bound();
        Ok(())
    }

    /// An upper bound on `‖A⁻¹‖∞` of the last successful factorisation (`∞` before one):
    /// `‖M(U)⁻¹ M(L)⁻¹ e‖∞`, where `M(T)` is the comparison matrix of a triangular factor
    /// (`|t_ii|` on the diagonal, `−|t_ij|` off it) and `e` the vector of ones. Since
    /// `|T⁻¹| ≤ M(T)⁻¹` entrywise for triangular `T` and `A⁻¹ = U⁻¹L⁻¹P`, every solution of
    /// `A x = b` has `‖x‖∞ ≤ bound·‖b‖∞` (Higham, *Accuracy and Stability of Numerical
    /// Algorithms*, 2nd ed., §8.3). Computed in [`Self::factor`] with one pass over the factors
    /// (the cost of one solve); on the thesis walls it is within a factor 1.0–1.7 of the true
    /// norm.
    pub fn inverse_norm_bound(&self) -> f64 {
        self.inverse_bound
    }

    /// `‖M(U)⁻¹ M(L)⁻¹ e‖∞` over the stored factors (sums of non-negative terms only).
    fn comparison_bound(&mut self) -> f64 {
        let n = self.n;
        let y = &mut self.work[..n];
        y.fill(1.0);
        for (j, w) in self.l_start.windows(2).enumerate() {
            let x = y[j];
            for &(i, l) in &self.l_entries[w[0]..w[1]] {
                y[i] += l.abs() * x;
            }
        }
        let mut bound = 0.0f64;
        for (i, w) in self.u_start.windows(2).enumerate().rev() {
            let mut s = y[i];
            for &(j, u) in &self.u_entries[w[0]..w[1]] {
                s += u.abs() * y[j];
            }
            y[i] = s / self.diag[i].abs();
            bound = bound.max(y[i]);
        }
        if bound.is_finite() {
            bound
        } else {
            f64::INFINITY
        }
    }
    /// Solve in place: `b ← A⁻¹ b`.
    pub fn solve(&mut self, b: &mut [f64]) {
        let n = self.n;
        for i in 0..n {
            self.work[i] = b[self.piv[i]];
        }
        if self.l_start.len() != n + 1 || self.u_start.len() != n + 1 {
            // no successful factorisation yet: dense substitution over whatever is stored
            self.store_pattern(true);
        }
        // Sparse forward/back substitution over the stored nonzero pattern (same operation order
        // as the dense loops, exact zeros skipped).
        let work = &mut self.work[..n];
        // Forward substitution by columns: row i receives `work[i] -= l_ij·work[j]` for j
        // ascending, exactly the operations of the row-wise loop in the same order, but the
        // updates of one column are independent (no dependency chain through a running sum).
        let (l_start, l_entries) = (&self.l_start[..], &self.l_entries[..]);
        for (j, w) in l_start.windows(2).enumerate() {
            let x = work[j];
            for &(i, l) in &l_entries[w[0]..w[1]] {
                work[i] -= l * x;
            }
        }
        let (u_start, u_entries, diag) = (&self.u_start[..], &self.u_entries[..], &self.diag[..]);
        for (i, w) in u_start.windows(2).enumerate().rev() {
            let mut s = work[i];
            for &(j, u) in &u_entries[w[0]..w[1]] {
                s -= u * work[j];
            }
            work[i] = s / diag[i];
        }
        b[..n].copy_from_slice(&self.work[..n]);
    }

    /// Copy the factors' entries (all of them if `dense`, else only the nonzeros) into the CSR
    /// arrays used by [`Self::solve`]: the strict lower part of `L` column by column (rows
    /// ascending), the strict upper part of `U` row by row (columns ascending).
    fn store_pattern(&mut self, dense: bool) {
        let n = self.n;
        self.l_start.clear();
        self.l_entries.clear();
        self.u_start.clear();
        self.u_entries.clear();
        for j in 0..n {
            self.l_start.push(self.l_entries.len());
            for i in (j + 1)..n {
                let v = self.lu[i * n + j];
                if dense || v != 0.0 {
                    self.l_entries.push((i, v));
                }
            }
        }
        for i in 0..n {
            let row = &self.lu[i * n..i * n + n];
            self.u_start.push(self.u_entries.len());
            for (j, &v) in row.iter().enumerate().skip(i + 1) {
                if dense || v != 0.0 {
                    self.u_entries.push((j, v));
                }
            }
            self.diag[i] = row[i];
        }
        self.l_start.push(self.l_entries.len());
        self.u_start.push(self.u_entries.len());
    }
}
