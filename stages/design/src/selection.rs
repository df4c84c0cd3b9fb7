//! Spectrum-compatible record selection (thesis §7.5): choose k records whose mean (unscaled)
//! spectrum best matches a target spectrum over a period range.
//!
//! The thesis matches the records' mean *spectral displacement* to the 2 %-damped displacement
//! design spectrum over 0.1–2.5 s; this module is agnostic of the ordinate (the caller passes
//! spectra and target on the same periods; the pipeline passes S_d(T, 2 %) and S_De(T, 2 %)).
//!
//! Criterion: relative mean squared error over the periods T_j in [T_min, T_max],
//! MSE = (1/N) Σ_j ((S̄_j − S_t,j)/S_t,j)², S̄ the mean of the k chosen spectra. The thesis uses
//! unscaled records (no amplitude scaling is mentioned in §7.5), so none is applied; "tolerance 1 %"
//! is read as MSE ≤ 0.01.
//!
//! # Search
//! * **Exhaustive** over all C(n,k) subsets when that count is at most
//!   [`SelectionSettings::exhaustive_limit`]: the global optimum.
//! * Otherwise **multi-start local search**: start 0 is greedy forward selection, starts
//!   1..=R ([`SelectionSettings::restarts`]) are k-subsets drawn by a SplitMix64 generator seeded
//!   with [`SelectionSettings::seed`]; each start is improved by best-improvement swaps — one
//!   chosen record for one unchosen, and when none improves, two for two — until no move lowers
//!   the MSE by more than 1e-12 relative. The best local optimum is returned; how many starts
//!   reached it is reported.
//!   Swap candidates are ranked in O(1) each from the Gram matrix of the normalised spectra
//!   (f' = f + (2/k)(c_in − c_out) + (G_in,in + G_out,out − 2G_in,out)/(k² N)); an accepted swap's MSE is
//!   recomputed from the sums, so the reported MSE is exact.
//! * **Lower bound** (both searches): the continuous relaxation min f(w) over
//!   {0 ≤ w_i ≤ 1/k, Σ w_i = 1} (the mean spectrum X^T w; a k-subset is w = 1_S/k) is solved by
//!   accelerated projected gradient, and its Frank–Wolfe certificate
//!   f(w) + min_{s ∈ P} ∇f(w)·(s − w) ≤ f* ≤ MSE of any subset (convexity) is the reported lower
//!   bound. [`Selection::optimality_gap`] = MSE − bound is therefore a proven upper bound of how
//!   far the answer can be from the best subset (0 for the exhaustive search).
//!
//! Ties go to the lexicographically smaller (ascending) index set, so the result is
//! deterministic.

use crate::error::{positive, DesignError};
use serde::{Deserialize, Serialize};

/// Search used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SelectionSearch {
    /// All subsets were evaluated (global optimum).
    Exhaustive,
    /// Greedy forward selection + pairwise-swap local improvement only (no restarts).
    GreedySwap,
    /// Greedy start plus [`SelectionSettings::restarts`] seeded random starts, each improved by
    /// pairwise swaps; the best local optimum.
    MultiStartSwap,
}

/// Default number of random restarts of the local search.
pub const DEFAULT_RESTARTS: usize = 1000;
/// Default seed of the restarts' generator.
pub const DEFAULT_SEED: u64 = 75;

fn default_restarts() -> usize {
    DEFAULT_RESTARTS
}

fn default_seed() -> u64 {
    DEFAULT_SEED
}

/// Settings of the selection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SelectionSettings {
    /// Number of records k.
    pub k: usize,
    /// Lower period bound [s].
    pub period_min: f64,
    /// Upper period bound [s].
    pub period_max: f64,
    /// Acceptance tolerance on the relative MSE (0.01 in the thesis).
    pub tolerance: f64,
    /// Largest subset count searched exhaustively.
    pub exhaustive_limit: u64,
    /// Random restarts of the local search (beyond the greedy start) when not exhaustive.
    #[serde(default = "default_restarts")]
    pub restarts: usize,
    /// Seed of the restarts' generator (SplitMix64).
    #[serde(default = "default_seed")]
    pub seed: u64,
}

impl SelectionSettings {
    /// Validated settings ([`DEFAULT_RESTARTS`] restarts, [`DEFAULT_SEED`]).
    pub fn new(k: usize, period_min: f64, period_max: f64, tolerance: f64, exhaustive_limit: u64) -> Result<Self, DesignError> {
        if k == 0 {
            return Err(crate::error::invalid("k", k, "must be >= 1"));
        }
        positive("period_min", period_min)?;
        positive("period_max", period_max)?;
        if period_max < period_min {
            return Err(crate::error::invalid("period_max", period_max, "must be >= period_min"));
        }
        positive("tolerance", tolerance)?;
        Ok(Self { k, period_min, period_max, tolerance, exhaustive_limit, restarts: DEFAULT_RESTARTS, seed: DEFAULT_SEED })
    }

    /// The same settings with `restarts` random restarts (0: greedy + swap only).
    pub fn with_restarts(mut self, restarts: usize) -> Self {
        self.restarts = restarts;
        self
    }

    /// The same settings with another generator seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Thesis §7.5 settings: 7 records, 0.1–2.5 s, 1 % (plus this crate's search effort).
    pub fn thesis() -> Self {
        Self { k: 7, period_min: 0.1, period_max: 2.5, tolerance: 0.01, exhaustive_limit: 2_000_000, restarts: DEFAULT_RESTARTS, seed: DEFAULT_SEED }
    }
}

/// Outcome (a status, not an error, when the tolerance is missed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Selection {
    /// Chosen record indices, ascending.
    pub records: Vec<usize>,
    /// Relative MSE of the chosen mean.
    pub mean_squared_error: f64,
    /// MSE ≤ tolerance.
    pub within_tolerance: bool,
    /// Search used.
    pub search: SelectionSearch,
    /// Subsets (exhaustive) or candidate swaps ranked (local search) performed.
    pub evaluations: u64,
    /// Starts of the local search (greedy + restarts; 0 when exhaustive).
    pub starts: usize,
    /// Starts whose local optimum has the returned MSE (to 1e-12 relative); all subsets' best
    /// when exhaustive (1).
    pub starts_at_best: usize,
    /// MSE of the greedy start's local optimum (the single-start answer; equals the MSE when
    /// exhaustive).
    pub greedy_swap_mean_squared_error: f64,
    /// Proven lower bound of the best subset's MSE: the continuous relaxation's Frank–Wolfe
    /// certificate (the optimum itself when exhaustive).
    pub lower_bound: f64,
    /// `mean_squared_error − lower_bound` (≥ 0): the answer is at most this far above the best
    /// subset's MSE (0 when exhaustive).
    pub optimality_gap: f64,
}

fn binomial(n: usize, k: usize) -> u64 {
    let k = k.min(n - k);
    let mut r: u128 = 1;
    for i in 0..k {
        r = r * (n - i) as u128 / (i + 1) as u128;
        if r > u64::MAX as u128 {
            return u64::MAX;
        }
    }
    r as u64
}

/// SplitMix64 (Steele, Lea & Flood 2014): the restarts' deterministic generator.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n ≥ 1) by rejection (no modulo bias).
    fn below(&mut self, n: usize) -> usize {
        let n = n as u64;
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next();
            if x < zone {
                return (x % n) as usize;
            }
        }
    }
}

/// The normalised problem: rows x_i = S_i,j / S_t,j over the used periods.
struct Problem {
    n: usize,
    k: usize,
    m: usize,
    /// x[i][c].
    x: Vec<Vec<f64>>,
    /// Gram matrix G_ab = x_a · x_b.
    gram: Vec<Vec<f64>>,
}

impl Problem {
    /// MSE of a subset given the sum of its rows.
    fn mse_of_sum(&self, sum: &[f64]) -> f64 {
        let k = self.k as f64;
        sum.iter().map(|s| (s / k - 1.0).powi(2)).sum::<f64>() / self.m as f64
    }

    fn sum_of(&self, set: &[usize]) -> Vec<f64> {
        let mut sum = vec![0.0; self.m];
        for &i in set {
            for (s, v) in sum.iter_mut().zip(&self.x[i]) {
                *s += v;
            }
        }
        sum
    }

    /// Best-improvement single swaps from `set`, then a double swap when no single one improves,
    /// until no move lowers the MSE by more than 1e-12 relative. Returns (sorted set, MSE, moves
    /// ranked).
    fn local_search(&self, mut set: Vec<usize>) -> (Vec<usize>, f64, u64) {
        let (n, k, m) = (self.n, self.k as f64, self.m as f64);
        let mut sum = self.sum_of(&set);
        let mut current = self.mse_of_sum(&sum);
        let mut inside = vec![false; n];
        for &i in &set {
            inside[i] = true;
        }
        let mut evals = 0u64;
        loop {
            // residual r_j = mean_j − 1; c_i = r · x_i
            let r: Vec<f64> = sum.iter().map(|s| s / k - 1.0).collect();
            let c: Vec<f64> = self.x.iter().map(|x| x.iter().zip(&r).map(|(a, b)| a * b).sum()).collect();
            let mut best: Option<(f64, usize, usize)> = None;
            for (a, &out) in set.iter().enumerate() {
                for inn in (0..n).filter(|&i| !inside[i]) {
                    evals += 1;
                    let predicted = current + (2.0 * (c[inn] - c[out]) / k + (self.gram[inn][inn] + self.gram[out][out] - 2.0 * self.gram[inn][out]) / (k * k)) / m;
                    if best.is_none_or(|b| predicted < b.0) {
                        best = Some((predicted, a, inn));
                    }
                }
            }
            if let Some((_, a, inn)) = best {
                let out = set[a];
                let trial: Vec<f64> = sum.iter().zip(&self.x[out]).zip(&self.x[inn]).map(|((s, o), i)| s - o + i).collect();
                let e = self.mse_of_sum(&trial);
                if e < current * (1.0 - 1e-12) {
                    sum = trial;
                    current = e;
                    set[a] = inn;
                    inside[out] = false;
                    inside[inn] = true;
                    continue;
                }
            }
            // no improving single swap: the best double swap (two chosen for two unchosen)
            let Some((a1, a2, i1, i2, ev)) = self.best_double_swap(&set, &inside, &c) else { break };
            evals += ev;
            let (o1, o2) = (set[a1], set[a2]);
            let trial: Vec<f64> = (0..self.m).map(|j| sum[j] - self.x[o1][j] - self.x[o2][j] + self.x[i1][j] + self.x[i2][j]).collect();
            let e = self.mse_of_sum(&trial);
            if !(e < current * (1.0 - 1e-12)) {
                break;
            }
            sum = trial;
            current = e;
            set[a1] = i1;
            set[a2] = i2;
            for (o, i) in [(o1, i1), (o2, i2)] {
                inside[o] = false;
                inside[i] = true;
            }
        }
        set.sort_unstable();
        // the reported MSE is recomputed from the final set's sum (no drift from updates)
        let e = self.mse_of_sum(&self.sum_of(&set));
        (set, e, evals)
    }

    /// The double swap (positions a1 < a2 of `set` out, unchosen i1 < i2 in) with the least
    /// predicted MSE change, from c_i = r·x_i and the Gram matrix: with d = x_i1 + x_i2 − x_o1 − x_o2,
    /// Δf = ((2/k)·r·d + ‖d‖²/k²)/N, ranked in O(1) per pair after an O(n) pass per out-pair.
    /// Returns the move and the number of moves ranked; `None` without a negative prediction.
    fn best_double_swap(&self, set: &[usize], inside: &[bool], c: &[f64]) -> Option<(usize, usize, usize, usize, u64)> {
        let (k, m) = (self.k as f64, self.m as f64);
        let g = &self.gram;
        let outside: Vec<usize> = (0..self.n).filter(|&i| !inside[i]).collect();
        let mut best: Option<(f64, usize, usize, usize, usize)> = None;
        let mut evals = 0u64;
        for a1 in 0..set.len() {
            for a2 in a1 + 1..set.len() {
                let (o1, o2) = (set[a1], set[a2]);
                let base = (-2.0 / k * (c[o1] + c[o2]) + (g[o1][o1] + g[o2][o2] + 2.0 * g[o1][o2]) / (k * k)) / m;
                let e: Vec<f64> = outside.iter().map(|&i| (2.0 / k * c[i] + (g[i][i] - 2.0 * g[i][o1] - 2.0 * g[i][o2]) / (k * k)) / m).collect();
                for (p, &i1) in outside.iter().enumerate() {
                    let gi = &g[i1];
                    for (q, &i2) in outside.iter().enumerate().skip(p + 1) {
                        evals += 1;
                        let delta = base + e[p] + e[q] + 2.0 * gi[i2] / (k * k * m);
                        if delta < 0.0 && best.is_none_or(|b| delta < b.0) {
                            best = Some((delta, a1, a2, i1, i2));
                        }
                    }
                }
            }
        }
        best.map(|(_, a1, a2, i1, i2)| (a1, a2, i1, i2, evals))
    }

    /// Greedy forward selection: at step s, minimise the MSE of the running mean of s+1 records.
    fn greedy(&self) -> (Vec<usize>, u64) {
        let mut chosen: Vec<usize> = Vec::with_capacity(self.k);
        let mut sum = vec![0.0; self.m];
        let mut evals = 0u64;
        for step in 0..self.k {
            let kk = (step + 1) as f64;
            let mut best = (f64::INFINITY, usize::MAX);
            for i in (0..self.n).filter(|i| !chosen.contains(i)) {
                let e: f64 = sum.iter().zip(&self.x[i]).map(|(s, v)| ((s + v) / kk - 1.0).powi(2)).sum();
                evals += 1;
                if e < best.0 {
                    best = (e, i);
                }
            }
            chosen.push(best.1);
            for (s, v) in sum.iter_mut().zip(&self.x[best.1]) {
                *s += v;
            }
        }
        (chosen, evals)
    }

    /// Relaxation f(w) = (1/m)·‖Xᵀw − 1‖² and its gradient (2/m)·X(Xᵀw − 1).
    fn relaxed(&self, w: &[f64]) -> (f64, Vec<f64>) {
        let mut r = vec![-1.0; self.m];
        for (wi, xi) in w.iter().zip(&self.x) {
            if *wi != 0.0 {
                for (rj, xj) in r.iter_mut().zip(xi) {
                    *rj += wi * xj;
                }
            }
        }
        let m = self.m as f64;
        let f = r.iter().map(|v| v * v).sum::<f64>() / m;
        let g = self.x.iter().map(|xi| 2.0 / m * xi.iter().zip(&r).map(|(a, b)| a * b).sum::<f64>()).collect();
        (f, g)
    }

    /// Frank–Wolfe certificate at w: f(w) + min_{s∈P} g·(s − w); P's vertices are 1_S/k.
    fn certificate(&self, w: &[f64]) -> f64 {
        let (f, g) = self.relaxed(w);
        let mut sorted = g.clone();
        sorted.sort_by(f64::total_cmp);
        let k = self.k as f64;
        let min_s: f64 = sorted[..self.k].iter().sum::<f64>() / k;
        let gw: f64 = g.iter().zip(w).map(|(a, b)| a * b).sum();
        f + min_s - gw
    }

    /// Lower bound on the best subset's MSE from the continuous relaxation, warm-started at the
    /// subset `start`. Accelerated projected gradient (FISTA with restart), step 1/L with L from
    /// a power iteration on the Gram matrix (×1.05); the bound is the best certificate seen.
    fn lower_bound(&self, start: &[usize]) -> f64 {
        let (n, m) = (self.n, self.m as f64);
        let cap = 1.0 / self.k as f64;
        // power iteration for λ_max(G)
        let mut v = vec![1.0; n];
        let mut lambda = 0.0;
        for _ in 0..50 {
            let gv: Vec<f64> = self.gram.iter().map(|row| row.iter().zip(&v).map(|(a, b)| a * b).sum()).collect();
            let norm = gv.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !(norm > 0.0) {
                break;
            }
            lambda = norm / v.iter().map(|x| x * x).sum::<f64>().sqrt();
            v = gv.iter().map(|x| x / norm).collect();
        }
        let lipschitz = 2.0 / m * lambda * 1.05;
        if !(lipschitz > 0.0 && lipschitz.is_finite()) {
            return 0.0;
        }
        let mut w = vec![0.0; n];
        for &i in start {
            w[i] = cap;
        }
        let mut best = self.certificate(&w);
        let mut y = w.clone();
        let mut t = 1.0f64;
        let mut f_prev = f64::INFINITY;
        for iter in 0..3000 {
            let (_, g) = self.relaxed(&y);
            let step: Vec<f64> = y.iter().zip(&g).map(|(a, b)| a - b / lipschitz).collect();
            let w_new = project_capped_simplex(&step, cap);
            let (f_new, _) = self.relaxed(&w_new);
            let t_new = if f_new > f_prev { 1.0 } else { 0.5 * (1.0 + (1.0 + 4.0 * t * t).sqrt()) };
            let beta = if f_new > f_prev { 0.0 } else { (t - 1.0) / t_new };
            y = w_new.iter().zip(&w).map(|(a, b)| a + beta * (a - b)).collect();
            w = w_new;
            t = t_new;
            f_prev = f_new;
            if iter % 25 == 24 {
                best = best.max(self.certificate(&w));
            }
        }
        best.max(self.certificate(&w)).max(0.0)
    }
}

/// Euclidean projection onto {0 ≤ w_i ≤ cap, Σ w_i = 1} (needs n·cap ≥ 1): w_i = clip(v_i − τ),
/// τ by bisection.
fn project_capped_simplex(v: &[f64], cap: f64) -> Vec<f64> {
    let total = |tau: f64| v.iter().map(|x| (x - tau).clamp(0.0, cap)).sum::<f64>();
    let (mut lo, mut hi) = (v.iter().copied().fold(f64::INFINITY, f64::min) - cap, v.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if total(mid) > 1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-16 * (1.0 + hi.abs()) {
            break;
        }
    }
    let tau = 0.5 * (lo + hi);
    v.iter().map(|x| (x - tau).clamp(0.0, cap)).collect()
}

/// Select k of the candidate spectra (`spectra[record][period]`, same periods as `target`).
pub fn select_records(spectra: &[Vec<f64>], periods: &[f64], target: &[f64], settings: &SelectionSettings) -> Result<Selection, DesignError> {
    let n = spectra.len();
    let err = |reason: &str| DesignError::Selection { reason: reason.into(), records: n, periods: periods.len(), k: settings.k };
    if target.len() != periods.len() {
        return Err(err("target and periods differ in length"));
    }
    if spectra.iter().any(|s| s.len() != periods.len()) {
        return Err(err("a candidate spectrum differs in length from the periods"));
    }
    if settings.k == 0 || settings.k > n {
        return Err(err("k must be between 1 and the number of candidates"));
    }
    let cols: Vec<usize> = (0..periods.len()).filter(|&j| periods[j] >= settings.period_min && periods[j] <= settings.period_max).collect();
    if cols.is_empty() {
        return Err(err("no period inside the range"));
    }
    if cols.iter().any(|&j| !(target[j].is_finite() && target[j] > 0.0)) {
        return Err(err("target must be finite and > 0 inside the range"));
    }
    if spectra.iter().any(|s| cols.iter().any(|&j| !s[j].is_finite())) {
        return Err(err("candidate spectra must be finite inside the range"));
    }
    let x: Vec<Vec<f64>> = spectra.iter().map(|s| cols.iter().map(|&j| s[j] / target[j]).collect()).collect();
    let gram: Vec<Vec<f64>> = x.iter().map(|a| x.iter().map(|b| a.iter().zip(b).map(|(p, q)| p * q).sum()).collect()).collect();
    let problem = Problem { n, k: settings.k, m: cols.len(), x, gram };
    let total = binomial(n, settings.k);
    if total <= settings.exhaustive_limit {
        let (records, mse, evals) = exhaustive(&problem);
        return Ok(Selection {
            records,
            mean_squared_error: mse,
            within_tolerance: mse <= settings.tolerance,
            search: SelectionSearch::Exhaustive,
            evaluations: evals,
            starts: 0,
            starts_at_best: 1,
            greedy_swap_mean_squared_error: mse,
            lower_bound: mse,
            optimality_gap: 0.0,
        });
    }
    let (greedy, mut evals) = problem.greedy();
    let mut results: Vec<(Vec<usize>, f64)> = Vec::with_capacity(settings.restarts + 1);
    let (set, e, ev) = problem.local_search(greedy);
    evals += ev;
    results.push((set, e));
    let mut rng = SplitMix64(settings.seed);
    for _ in 0..settings.restarts {
        // partial Fisher–Yates: a uniform k-subset
        let mut pool: Vec<usize> = (0..n).collect();
        for s in 0..settings.k {
            let j = s + rng.below(n - s);
            pool.swap(s, j);
        }
        let (set, e, ev) = problem.local_search(pool[..settings.k].to_vec());
        evals += ev;
        results.push((set, e));
    }
    let greedy_mse = results[0].1;
    let (best_set, best) = results
        .iter()
        .min_by(|a, b| a.1.total_cmp(&b.1).then_with(|| a.0.cmp(&b.0)))
        .cloned()
        .unwrap_or((Vec::new(), f64::INFINITY));
    let at_best = results.iter().filter(|r| r.1 <= best * (1.0 + 1e-12) + f64::MIN_POSITIVE).count();
    let bound = problem.lower_bound(&best_set).min(best);
    Ok(Selection {
        records: best_set,
        mean_squared_error: best,
        within_tolerance: best <= settings.tolerance,
        search: if settings.restarts == 0 { SelectionSearch::GreedySwap } else { SelectionSearch::MultiStartSwap },
        evaluations: evals,
        starts: results.len(),
        starts_at_best: at_best,
        greedy_swap_mean_squared_error: greedy_mse,
        lower_bound: bound,
        optimality_gap: (best - bound).max(0.0),
    })
}

/// Every k-subset in lexicographic order; the first with the least MSE.
fn exhaustive(p: &Problem) -> (Vec<usize>, f64, u64) {
    let (n, k) = (p.n, p.k);
    let mut idx: Vec<usize> = (0..k).collect();
    let mut best = (f64::INFINITY, idx.clone());
    let mut evals = 0u64;
    loop {
        let e = p.mse_of_sum(&p.sum_of(&idx));
        evals += 1;
        if e < best.0 {
            best = (e, idx.clone());
        }
        // next combination in lexicographic order
        let mut q = k;
        loop {
            if q == 0 {
                return (best.1, best.0, evals);
            }
            q -= 1;
            if idx[q] < n - k + q {
                idx[q] += 1;
                for r in q + 1..k {
                    idx[r] = idx[r - 1] + 1;
                }
                break;
            }
        }
    }
}
