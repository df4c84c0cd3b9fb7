//! `rockfrag sweep`: grid shape, order and values against the library; plots written.
//!
//! Reference: `rockfrag_rocking::evaluate` called directly at every grid point (plumbing test,
//! exact equality); the physics of sweeps is verified in stages/rocking/tests/test_sweep_*.
mod common;
use common::*;
use std::path::Path;

#[test]
fn sweep_writes_grid_and_plots_matching_the_library() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/block_sine_pulse.toml");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("sweep");
    let o = rockfrag(&["sweep", case.to_str().unwrap(), "--pulse", "cosine", "--frequency", "2:8:4", "--amplitude", "1.5:6:3", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));
    let t = rockfrag_outputs::read_table(&out.join("sweep.parquet")).unwrap();
    assert_eq!(t.num_rows(), 12);
    let (f, a, rot) = (floats(&t, "frequency_ratio"), floats(&t, "amplitude_ratio"), floats(&t, "peak_rotation_over_alpha"));
    let model = rockfrag::sweep::load_model(&case).unwrap();
    let grid = rockfrag_rocking::SweepGrid::new(
        rockfrag_rocking::SweepGrid::linear_axis(2.0, 8.0, 4).unwrap(),
        rockfrag_rocking::SweepGrid::linear_axis(1.5, 6.0, 3).unwrap(),
    )
    .unwrap();
    for (i, p) in grid.points().iter().enumerate() {
        let r = rockfrag_rocking::evaluate(&model, rockfrag_rocking::PulseKind::Cosine, p, &rockfrag_rocking::SweepSettings::default()).unwrap();
        assert_eq!((f[i], a[i]), (r.frequency_ratio, r.amplitude_ratio));
        assert_eq!(rot[i], r.normalised_peak_rotation);
    }
    for svg in ["rotation_spectrum.svg", "acceleration_spectrum.svg", "overturning_map.svg"] {
        let text = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(text.contains("<svg") && text.trim_end().ends_with("</svg>"), "{svg}");
    }
}
