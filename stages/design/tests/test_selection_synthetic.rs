//! Record selection on synthetic spectra with a known best subset.
use rockfrag_design::selection::SelectionSearch;
use rockfrag_design::{select_records, SelectionSettings};

fn data() -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let periods: Vec<f64> = (1..=25).map(|i| 0.1 * i as f64).collect();
    let target: Vec<f64> = periods.iter().map(|t| 0.1 * t).collect();
    // records 2, 5, 7 have factors 0.9, 1.0, 1.1 (mean exactly the target); the rest are far off
    // or shaped differently, so {2, 5, 7} is the unique zero-error subset.
    let factors = [1.8, 0.3, 0.9, 2.5, 0.2, 1.0, 3.0, 1.1, 0.1, 2.2];
    let spectra = factors
        .iter()
        .enumerate()
        .map(|(i, f)| periods.iter().map(|t| f * 0.1 * t * if i % 3 == 0 { 1.0 + 0.3 * t } else { 1.0 }).collect())
        .collect();
    (periods, target, spectra)
}

#[test]
fn exhaustive_finds_known_subset() {
    // Exact: MSE = 0 (to 1e-28) for the constructed subset.
    let (p, t, s) = data();
    let sel = select_records(&s, &p, &t, &SelectionSettings::new(3, 0.1, 2.5, 0.01, 1_000_000).unwrap()).unwrap();
    assert_eq!(sel.records, vec![2, 5, 7]);
    assert_eq!(sel.search, SelectionSearch::Exhaustive);
    assert!(sel.mean_squared_error < 1e-28 && sel.within_tolerance);
}

#[test]
fn greedy_swap_finds_known_subset() {
    // Second method (greedy + swaps) reaches the same optimum here; deterministic.
    let (p, t, s) = data();
    let settings = SelectionSettings::new(3, 0.1, 2.5, 0.01, 0).unwrap().with_restarts(0);
    let a = select_records(&s, &p, &t, &settings).unwrap();
    let b = select_records(&s, &p, &t, &settings).unwrap();
    assert_eq!(a.search, SelectionSearch::GreedySwap);
    assert_eq!(a.records, vec![2, 5, 7]);
    assert_eq!(a, b);
}

#[test]
fn errors_and_tolerance_status() {
    // Inconsistent inputs are errors; missing the tolerance is a status (within_tolerance = false).
    let (p, t, s) = data();
    assert!(select_records(&s, &p[..3], &t, &SelectionSettings::thesis()).is_err());
    let far: Vec<Vec<f64>> = s.iter().map(|r| r.iter().map(|v| 50.0 * v).collect()).collect();
    let sel = select_records(&far, &p, &t, &SelectionSettings::new(3, 0.1, 2.5, 0.01, 1_000_000).unwrap()).unwrap();
    assert!(!sel.within_tolerance);
}

/// Deterministic pseudo-random spectra (a 64-bit LCG written here, not the crate's generator):
/// lognormal-ish amplitudes and period-dependent shapes, so that no subset matches exactly and
/// the greedy start is not trivially optimal.
fn random_problem(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let mut state = seed;
    let mut uniform = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let periods: Vec<f64> = (0..40).map(|j| 0.05 * 60f64.powf(j as f64 / 39.0)).collect();
    let target: Vec<f64> = periods.iter().map(|t| 0.05 * t * t / (1.0 + t)).collect();
    let spectra = (0..n)
        .map(|_| {
            let (a, b, c) = (0.3 + 1.7 * uniform(), 2.0 * uniform() - 1.0, 0.2 + 2.3 * uniform());
            periods.iter().zip(&target).map(|(t, s)| s * a * (1.0 + 0.6 * b * (t / c).ln().tanh())).collect()
        })
        .collect();
    (periods, target, spectra)
}

/// Brute force, written independently of the crate: recursive enumeration of every k-subset,
/// MSE = mean over the periods in range of ((mean_i S_i / S_t) − 1)², first minimum kept.
fn brute_force(spectra: &[Vec<f64>], periods: &[f64], target: &[f64], k: usize, lo: f64, hi: f64) -> (Vec<usize>, f64) {
    fn rec(start: usize, k: usize, chosen: &mut Vec<usize>, eval: &dyn Fn(&[usize]) -> f64, best: &mut (Vec<usize>, f64), n: usize) {
        if chosen.len() == k {
            let e = eval(chosen);
            if e < best.1 {
                *best = (chosen.clone(), e);
            }
            return;
        }
        for i in start..n {
            chosen.push(i);
            rec(i + 1, k, chosen, eval, best, n);
            chosen.pop();
        }
    }
    let used: Vec<usize> = (0..periods.len()).filter(|&j| periods[j] >= lo && periods[j] <= hi).collect();
    let eval = |set: &[usize]| -> f64 {
        used.iter()
            .map(|&j| {
                let mean = set.iter().map(|&i| spectra[i][j]).sum::<f64>() / k as f64;
                ((mean - target[j]) / target[j]).powi(2)
            })
            .sum::<f64>()
            / used.len() as f64
    };
    let mut best = (Vec::new(), f64::INFINITY);
    rec(0, k, &mut Vec::new(), &eval, &mut best, spectra.len());
    best
}

#[test]
fn multistart_search_finds_the_brute_force_optimum_and_bounds_it() {
    // Reference: the independent brute force above over all C(18, 5) = 8568 subsets. The
    // multi-start search (exhaustive search disabled) must return the same subset and MSE (to
    // 1e-12 relative: same spectra, different summation order); its relaxation lower bound must
    // not exceed the true optimum (proven bound, 1e-12 relative slack for round-off), and the
    // reported gap is MSE − bound ≥ 0. The crate's exhaustive search agrees as well.
    for seed in [1u64, 2, 3, 4] {
        let (p, t, s) = random_problem(18, seed);
        let (lo, hi) = (0.1, 2.5);
        let (set, opt) = brute_force(&s, &p, &t, 5, lo, hi);
        let settings = SelectionSettings::new(5, lo, hi, 0.01, 0).unwrap().with_restarts(200);
        let sel = select_records(&s, &p, &t, &settings).unwrap();
        assert_eq!(sel.search, SelectionSearch::MultiStartSwap);
        assert_eq!(sel.records, set, "seed {seed}");
        assert!((sel.mean_squared_error - opt).abs() <= 1e-12 * opt, "seed {seed}: {} vs {opt}", sel.mean_squared_error);
        assert!(sel.lower_bound <= opt * (1.0 + 1e-12) && sel.lower_bound >= 0.0, "seed {seed}: bound {} > optimum {opt}", sel.lower_bound);
        assert!((sel.optimality_gap - (sel.mean_squared_error - sel.lower_bound)).abs() <= 1e-15);
        assert!(sel.starts == 201 && sel.starts_at_best >= 1 && sel.starts_at_best <= 201);
        assert!(sel.greedy_swap_mean_squared_error >= sel.mean_squared_error);
        let ex = select_records(&s, &p, &t, &SelectionSettings::new(5, lo, hi, 0.01, 1_000_000).unwrap()).unwrap();
        assert_eq!(ex.search, SelectionSearch::Exhaustive);
        assert_eq!(ex.records, set);
        assert_eq!((ex.optimality_gap, ex.lower_bound), (0.0, ex.mean_squared_error));
        println!("seed {seed}: optimum {opt:.6e}, greedy+swap {:.6e}, bound {:.6e}, {} of {} starts at best", sel.greedy_swap_mean_squared_error, sel.lower_bound, sel.starts_at_best, sel.starts);
    }
}

#[test]
fn relaxation_bound_is_tight_when_an_exact_subset_exists() {
    // Limit case: {2, 5, 7} matches the target exactly (MSE 0), so the relaxation optimum is 0
    // and the certificate must be within 1e-9 of it (absolute, MSE units); the gap is then the
    // search's own MSE (< 1e-20 here).
    let (p, t, s) = data();
    let sel = select_records(&s, &p, &t, &SelectionSettings::new(3, 0.1, 2.5, 0.01, 0).unwrap()).unwrap();
    assert_eq!(sel.records, vec![2, 5, 7]);
    assert!(sel.lower_bound.abs() < 1e-9 && sel.optimality_gap < 1e-9, "{sel:?}");
}

#[test]
fn restarts_are_deterministic_and_seeded() {
    // Same settings → identical result (bit for bit); another seed may visit other local optima
    // but never returns a worse best than the greedy start.
    let (p, t, s) = random_problem(30, 9);
    let settings = SelectionSettings::new(6, 0.1, 2.5, 0.01, 0).unwrap().with_restarts(50);
    let a = select_records(&s, &p, &t, &settings).unwrap();
    let b = select_records(&s, &p, &t, &settings).unwrap();
    assert_eq!(a, b);
    let c = select_records(&s, &p, &t, &settings.with_seed(12345)).unwrap();
    assert!(c.mean_squared_error <= c.greedy_swap_mean_squared_error);
}
