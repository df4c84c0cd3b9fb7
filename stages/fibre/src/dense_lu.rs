//! [`DenseLu`]: an allocation-free dense LU factorisation with partial pivoting, reused by the
//! Newton loops (the workspace is allocated once per analysis).
//!
//! Method (the LINPACK `dgefa`/`dgesl` organisation, column-major):
//! - The matrix is copied column-major (with one zero padding row) and eliminated right-looking,
//!   column by column, with partial pivoting: the first largest |entry| of the column at or
//!   below the diagonal. The interchange of step `k` is applied to columns `k..n` only; the
//!   multipliers of earlier columns stay where they were computed, and the forward substitution
//!   applies the interchanges one by one, as `dgesl` does.
//! - Exact zeros are skipped through *pair blocks*: while eliminating, the nonzeros of column `k`
//!   of `L` (below the diagonal) and of row `k` of `U` (right of it) are covered by blocks of two
//!   consecutive rows (columns), each starting at a nonzero not covered yet; their values are
//!   packed by pairs. The pivot is searched in the blocks, the rank-one update touches only the
//!   columns whose pivot-row entry is nonzero and in them only the rows of the blocks, and the
//!   substitutions run over the packed pairs (no per-run loop set-up, two-lane arithmetic). The
//!   zero partner of a block (or the padding row/column) only adds exact no-op updates
//!   (`x − 0·y = x` for finite `y`).
//! - Forward substitution by columns of `L` (`b_i -= l_ik b_k`, `k` ascending for every row `i`),
//!   back substitution by rows of `U` (`x_k = (b_k − Σ_j u_kj x_j) / u_kk`, the sum subtracted
//!   left to right with `j` ascending).
//!
//! Every nonzero therefore receives the same floating-point operations in the same order as in
//! the plain dense elimination and substitutions (which only skip exact zeros): for finite
//! matrices the factors, the pivots, the zero-pivot errors and the solution are bitwise those of
//! the dense loops (up to the sign of zero entries). Column-oriented back substitution and a
//! symmetric reordering were rejected for that reason: a different summation order changes the
//! round-off, and with it the Newton iteration counts and the peak responses of the transient
//! analyses (by far more than round-off). For the wall models (a band plus the foundation–roof
//! tendon coupling, whose fill lies in the last rows and columns in the natural order) the
//! arrowhead or reverse Cuthill–McKee orders would also save under 10 % of the fill.

use nalgebra::DMatrix;

/// Two consecutive entries of a factor column (of `L`) or row (of `U`): rows/columns `at` and
/// `at + 1`.
#[derive(Debug, Clone, Copy, Default)]
struct Block {
    v: [f64; 2],
    at: u32,
}

/// `y[b.at..b.at + 2] -= b.v · t` for every block.
#[inline(always)]
fn axpy_blocks(y: &mut [f64], blocks: &[Block], t: f64) {
    for b in blocks {
        let at = b.at as usize;
        if let Some(y) = y.get_mut(at..at + 2) {
            y[0] -= b.v[0] * t;
            y[1] -= b.v[1] * t;
        }
    }
}

/// [`axpy_blocks`] on two columns at once (`y0 -= b.v · t0`, `y1 -= b.v · t1`).
#[inline(always)]
fn axpy2_blocks(y0: &mut [f64], y1: &mut [f64], blocks: &[Block], t0: f64, t1: f64) {
    for b in blocks {
        let at = b.at as usize;
        if let (Some(y0), Some(y1)) = (y0.get_mut(at..at + 2), y1.get_mut(at..at + 2)) {
            y0[0] -= b.v[0] * t0;
            y0[1] -= b.v[1] * t0;
            y1[0] -= b.v[0] * t1;
            y1[1] -= b.v[1] * t1;
        }
    }
}

/// `acc − Σ b.v · x[b.at..b.at + 2]`, subtracted left to right.
#[inline(always)]
fn dot_sub_blocks(mut acc: f64, x: &[f64], blocks: &[Block]) -> f64 {
    for b in blocks {
        let at = b.at as usize;
        if let Some(x) = x.get(at..at + 2) {
            let (p0, p1) = (b.v[0] * x[0], b.v[1] * x[1]);
            acc = acc - p0 - p1;
        }
    }
    acc
}

/// Greedy pair blocks over the entries `get(0..len)` (entry `i` is row/column `at0 + i`): each
/// block starts at an entry not covered yet that is nonzero (or NaN); `push(at, v0, v1)` gets
/// its two values (`v1 = 0` past the end). Zero pairs are skipped two at a time.
#[inline(always)]
fn scan_blocks(len: usize, at0: usize, get: impl Fn(usize) -> f64, mut push: impl FnMut(usize, f64, f64)) {
    let mut i = 0;
    while i + 1 < len {
        let (a, b) = (get(i), get(i + 1));
        if (a.to_bits() | b.to_bits()) << 1 == 0 {
            i += 2; // both ±0
        } else if a != 0.0 {
            push(at0 + i, a, b);
            i += 2;
        } else {
            push(at0 + i + 1, b, if i + 2 < len { get(i + 2) } else { 0.0 });
            i += 3;
        }
    }
    if i < len {
        let a = get(i);
        if a != 0.0 {
            push(at0 + i, a, 0.0);
        }
    }
}

/// Forward substitution with the unit lower factor (by columns, the interchanges applied as
/// they were made): `counts[k]` blocks of column `k` after those of the columns before.
#[inline(always)]
fn forward(w: &mut [f64], piv: &[usize], counts: &[u32], mut blocks: &[Block]) {
    for (k, (&p, &c)) in piv.iter().zip(counts).enumerate() {
        if p != k {
            w.swap(k, p);
        }
        let t = w[k];
        let (column, rest) = blocks.split_at(c as usize);
        axpy_blocks(w, column, t);
        blocks = rest;
    }
}

/// Back substitution with `U` by rows (last row first, the blocks of a row in `blocks` after
/// those of the rows before it).
#[inline(always)]
fn backward(w: &mut [f64], diag: &[f64], counts: &[u32], mut blocks: &[Block]) {
    for (k, (&d, &c)) in diag.iter().zip(counts).enumerate().rev() {
        let (rest, row) = blocks.split_at(blocks.len() - c as usize);
        w[k] = dot_sub_blocks(w[k], w, row) / d;
        blocks = rest;
    }
}

/// Dense LU factors (column-major, in place), the row interchanges, and the nonzero pattern of
/// the factors as packed pair blocks.
#[derive(Debug, Clone)]
pub struct DenseLu {
    n: usize,
    /// Column-major with leading dimension `n + 1` (row `n` is padding, kept zero): the
    /// multipliers of `L` below the diagonal (column `k` as it was at step `k`), `U` on and
    /// above it.
    lu: Vec<f64>,
    /// Step `k` interchanged rows `k` and `piv[k] ≥ k` (of columns `k..n`).
    piv: Vec<usize>,
    /// The pivots `u_kk`.
    diag: Vec<f64>,
    /// Blocks of the columns of `L` below the diagonal, column after column (`l_count[k]` for
    /// column `k`).
    l_count: Vec<u32>,
    l_blocks: Vec<Block>,
    /// Blocks of the rows of `U` right of the diagonal, row after row (`u_count[k]` for row `k`).
    u_count: Vec<u32>,
    u_blocks: Vec<Block>,
    /// Solve workspace (`n + 1`, the last entry a zero pad).
    work: Vec<f64>,
    /// The blocks describe a successful factorisation (else the solve uses full blocks).
    valid: bool,
    /// `‖M(U)⁻¹ M(L)⁻¹ e‖∞ ≥ ‖A⁻¹‖∞` of the last factorisation (see
    /// [`Self::inverse_norm_bound`]).
    inverse_bound: f64,
}

impl DenseLu {
    /// Workspace for `n × n` systems.
    pub fn new(n: usize) -> Self {
        // a block starts at a row not covered by the previous one: at most ⌈len/2⌉ blocks in a
        // column of `len` entries
        let max_blocks = n * n / 4 + n + 1;
        Self {
            n,
            lu: vec![0.0; (n + 1) * n],
            piv: (0..n).collect(),
            diag: vec![0.0; n],
            l_count: vec![0; n],
            l_blocks: Vec::with_capacity(max_blocks),
            u_count: vec![0; n],
            u_blocks: Vec::with_capacity(max_blocks),
            work: vec![0.0; n + 1],
            valid: false,
            inverse_bound: f64::INFINITY,
        }
    }
    /// Factorise `m` (copied). On a zero/non-finite pivot returns `Err((row, pivot))`.
    pub fn factor(&mut self, m: &DMatrix<f64>) -> Result<(), (usize, f64)> {
        let n = self.n;
        let ld = n + 1;
        self.valid = false;
        self.inverse_bound = f64::INFINITY;
        self.l_blocks.clear();
        self.u_blocks.clear();
        // max |m_ij| in eight independent lanes (a maximum is exact whatever the order, so this
        // is the running maximum without its n²-long dependency chain; `if v > l` ignores NaN
        // like `f64::max` and compiles to packed maxima)
        let src = m.as_slice();
        let mut lanes = [[0.0f64; 2]; 4];
        let chunks = src.chunks_exact(8);
        for &v in chunks.remainder() {
            let v = v.abs();
            lanes[0][0] = if v > lanes[0][0] { v } else { lanes[0][0] };
        }
        for c in chunks {
            for (l, c) in lanes.iter_mut().zip(c.chunks_exact(2)) {
                let (v0, v1) = (c[0].abs(), c[1].abs());
                l[0] = if v0 > l[0] { v0 } else { l[0] };
                l[1] = if v1 > l[1] { v1 } else { l[1] };
            }
        }
        let scale = lanes.iter().flatten().fold(0.0f64, |s, &l| s.max(l));
        let tiny = scale * 1e-300_f64.max(f64::EPSILON * 1e-6);
        for (dst, column) in self.lu.chunks_exact_mut(ld).zip(src.chunks_exact(n.max(1))) {
            dst[..n].copy_from_slice(column);
            dst[n] = 0.0;
        }
        for k in 0..n {
            let (head, tail) = self.lu.split_at_mut((k + 1) * ld);
            let col = &mut head[k * ld..];
            // blocks covering the nonzeros of column k below the diagonal (an interchange below
            // keeps them covering: the pivot row, which receives the diagonal entry, is covered)
            let first = self.l_blocks.len();
            let below = &col[k + 1..n];
            let l_blocks = &mut self.l_blocks;
            scan_blocks(below.len(), k + 1, |i| below[i], |at, _, _| l_blocks.push(Block { v: [0.0; 2], at: at as u32 }));
            // pivot: the first largest |entry| at or below the diagonal (zeros never win, so
            // only the blocks are searched; the padding row is zero)
            let mut p = k;
            let mut best = col[k].abs();
            for b in &self.l_blocks[first..] {
                let at = b.at as usize;
                if let Some(x) = col.get(at..at + 2) {
                    let (x0, x1) = (x[0].abs(), x[1].abs());
                    if x0 > best {
                        best = x0;
                        p = at;
                    }
                    if x1 > best {
                        best = x1;
                        p = at + 1;
                    }
                }
            }
            if best <= tiny || !best.is_finite() {
                let pivot = col[p];
                for (i, q) in self.piv.iter_mut().enumerate().skip(k) {
                    *q = i;
                }
                self.l_blocks.clear();
                return Err((k, pivot));
            }
            self.piv[k] = p;
            if p != k {
                col.swap(k, p);
                for column in tail.chunks_exact_mut(ld) {
                    column.swap(k, p);
                }
            }
            let pivot = col[k];
            self.diag[k] = pivot;
            let column_blocks = &mut self.l_blocks[first..];
            self.l_count[k] = column_blocks.len() as u32;
            for b in column_blocks.iter_mut() {
                let at = b.at as usize;
                if let Some(x) = col.get_mut(at..at + 2) {
                    x[0] /= pivot;
                    x[1] /= pivot;
                    b.v = [x[0], x[1]];
                }
            }
            let column_blocks = &self.l_blocks[first..];
            // row k of U is final: its blocks, then the rank-one update of the columns whose
            // pivot-row entry is nonzero
            let u_first = self.u_blocks.len();
            // (the same greedy blocks as `scan_blocks`, column by column along the row)
            let mut open: Option<(usize, f64)> = None;
            for (j, column) in tail.chunks_exact(ld).enumerate() {
                let u = column[k];
                if let Some((at, u0)) = open.take() {
                    self.u_blocks.push(Block { v: [u0, u], at: at as u32 });
                } else if u.to_bits() << 1 != 0 {
                    open = Some((k + 1 + j, u));
                }
            }
            if let Some((at, u0)) = open {
                self.u_blocks.push(Block { v: [u0, 0.0], at: at as u32 });
            }
            let row_blocks = &self.u_blocks[u_first..];
            self.u_count[k] = row_blocks.len() as u32;
            for b in row_blocks {
                let [u0, u1] = b.v;
                let offset = (b.at as usize - k - 1) * ld;
                if let Some(pair) = tail.get_mut(offset..offset + 2 * ld) {
                    // two adjacent columns (a zero u1 adds exact no-op updates)
                    let (y0, y1) = pair.split_at_mut(ld);
                    axpy2_blocks(y0, y1, column_blocks, u0, u1);
                } else if let Some(y0) = tail.get_mut(offset..offset + ld) {
                    axpy_blocks(y0, column_blocks, u0); // the last column (u1 is padding)
                }
            }
        }
        self.valid = true;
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

    /// `‖M(U)⁻¹ M(L)⁻¹ e‖∞` over the blocks (sums of non-negative terms only, in the order of
    /// the substitutions; `P e = e`, the interchanges only move ones and partial sums of the
    /// forward pass as they move the entries of `b` in a solve).
    fn comparison_bound(&mut self) -> f64 {
        let n = self.n;
        let y = &mut self.work[..];
        y.fill(1.0);
        y[n] = 0.0;
        let mut blocks = &self.l_blocks[..];
        for (k, (&p, &c)) in self.piv.iter().zip(&self.l_count).enumerate() {
            if p != k {
                y.swap(k, p);
            }
            let x = y[k];
            let (column, rest) = blocks.split_at(c as usize);
            for b in column {
                let at = b.at as usize;
                if let Some(y) = y.get_mut(at..at + 2) {
                    y[0] += b.v[0].abs() * x;
                    y[1] += b.v[1].abs() * x;
                }
            }
            blocks = rest;
        }
        y[n] = 0.0;
        let mut bound = 0.0f64;
        let mut blocks = &self.u_blocks[..];
        for (k, (&d, &c)) in self.diag.iter().zip(&self.u_count).enumerate().rev() {
            let (rest, row) = blocks.split_at(blocks.len() - c as usize);
            let mut s = y[k];
            for b in row {
                let at = b.at as usize;
                if let Some(x) = y.get(at..at + 2) {
                    s += b.v[0].abs() * x[0];
                    s += b.v[1].abs() * x[1];
                }
            }
            y[k] = s / d.abs();
            bound = bound.max(y[k]);
            blocks = rest;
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
        if !self.valid {
            // no successful factorisation: substitute with full blocks over whatever is stored
            self.full_blocks();
        }
        let b = &mut b[..n];
        let w = &mut self.work[..];
        w[..n].copy_from_slice(b);
        w[n] = 0.0;
        forward(w, &self.piv, &self.l_count, &self.l_blocks);
        w[n] = 0.0;
        backward(w, &self.diag, &self.u_count, &self.u_blocks);
        b.copy_from_slice(&w[..n]);
    }

    /// Blocks covering the whole strict lower part of every column of `L` and the whole strict
    /// upper part of every row of `U`, with the pivots, from whatever is stored (used only when
    /// no factorisation succeeded).
    fn full_blocks(&mut self) {
        let n = self.n;
        let ld = n + 1;
        self.l_blocks.clear();
        self.u_blocks.clear();
        let at = |lu: &[f64], i: usize, j: usize| if i < n && j < n { lu[j * ld + i] } else { 0.0 };
        for k in 0..n {
            let mut count = 0;
            for r in (k + 1..n).step_by(2) {
                self.l_blocks.push(Block { v: [at(&self.lu, r, k), at(&self.lu, r + 1, k)], at: r as u32 });
                self.u_blocks.push(Block { v: [at(&self.lu, k, r), at(&self.lu, k, r + 1)], at: r as u32 });
                count += 1;
            }
            self.l_count[k] = count;
            self.u_count[k] = count;
            self.diag[k] = self.lu[k * ld + k];
        }
    }
}
