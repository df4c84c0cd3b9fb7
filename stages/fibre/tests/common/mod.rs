//! Shared inputs of the fibre crate's transient tests.

/// Sampling interval of [`pulse`] (s).
pub const RDT: f64 = 0.005;

/// 0.35 g at 2 Hz for two cycles, then free vibration (4 s), in m/s², sampled at [`RDT`].
pub fn pulse() -> Vec<f64> {
    (0..=800)
        .map(|i| {
            let t = i as f64 * RDT;
            if t < 1.0 { 0.35 * 9.80665 * (2.0 * std::f64::consts::PI * 2.0 * t).sin() } else { 0.0 }
        })
        .collect()
}
