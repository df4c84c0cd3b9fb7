//! Test helpers: a tiny seeded PRNG (SplitMix64, Steele, Lea & Flood 2014)
//! and a Box–Muller standard normal, so that no `rand` dependency is needed.

#![allow(dead_code)]

/// SplitMix64 generator.
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on the open interval (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller, one of the pair).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// Synthetic overturning data: `n` IMs log-uniform on `[lo, hi]`, outcome 1
/// with probability `Φ(ln(IM/θ)/β)` (a latent lognormal capacity
/// `C = θ·exp(β·ε)` is exceeded when `IM >= C`).
pub fn synthetic_outcomes(
    rng: &mut SplitMix64,
    n: usize,
    theta: f64,
    beta: f64,
    lo: f64,
    hi: f64,
) -> (Vec<f64>, Vec<u8>) {
    let mut im = Vec::with_capacity(n);
    let mut y = Vec::with_capacity(n);
    for _ in 0..n {
        let x = (lo.ln() + (hi.ln() - lo.ln()) * rng.uniform()).exp();
        let capacity = theta * (beta * rng.normal()).exp();
        im.push(x);
        y.push(u8::from(x >= capacity));
    }
    (im, y)
}

use rockfrag_fragility::CloudPoint;

/// A synthetic cloud of `n` records: IM log-uniform on `[0.05, 2]`,
/// `ln DCR = ln a + b ln IM + β ε` with `ln a = 1.0`, `b = 1.1`, `β = 0.5`
/// (roughly the 3-storey drift cloud of thesis Table 7.12, IM = Sa(T1) in g).
/// Record indices are `100 + i`, so they differ from positions.
pub fn synthetic_cloud(seed: u64, n: usize) -> Vec<CloudPoint> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|i| {
            let im = (0.05f64.ln() + (2.0f64.ln() - 0.05f64.ln()) * rng.uniform()).exp();
            let dcr = (1.0 + 1.1 * im.ln() + 0.5 * rng.normal()).exp();
            CloudPoint {
                record: 100 + i,
                im,
                dcr,
            }
        })
        .collect()
}

/// Lognormal moment fit written independently of the crate: median =
/// exp(mean ln), β = sample sd of ln (N − 1).
pub fn lognormal_moments(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let m = values.iter().map(|v| v.ln()).sum::<f64>() / n;
    let v = values.iter().map(|x| (x.ln() - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m.exp(), v.sqrt())
}
