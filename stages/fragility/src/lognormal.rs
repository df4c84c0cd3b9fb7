//! Lognormal fit of a sample of positive values (the IM(DCR=1) values of
//! Cloud-to-IDA).

/// Median `exp(mean ln x)` and dispersion `β` = sample standard deviation of
/// `ln x` with the `N − 1` (unbiased-variance) denominator — the moment
/// estimators of a lognormal, as in Baker (2015) for IDA-type data. `β` is
/// `None` for a single value; both are `None` for an empty sample.
/// Values must be finite and `> 0` (callers guarantee it).
pub(crate) fn fit_sample(values: &[f64]) -> (Option<f64>, Option<f64>) {
    let n = values.len();
    if n == 0 {
        return (None, None);
    }
    let nf = n as f64;
    let mean = values.iter().map(|v| v.ln()).sum::<f64>() / nf;
    let beta = if n >= 2 {
        let ss: f64 = values.iter().map(|v| (v.ln() - mean).powi(2)).sum();
        Some((ss / (nf - 1.0)).sqrt())
    } else {
        None
    };
    (Some(mean.exp()), beta)
}
