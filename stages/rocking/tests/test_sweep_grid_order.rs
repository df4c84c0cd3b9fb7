//! Sweep grid: validation on construction, linear/log axes, and the fixed row-major point order
//! (amplitude ratio = row/slow index, frequency ratio = column/fast index; see `sweep` module doc).
//! Exact comparisons (the order is a contract, axes endpoints are set exactly).
use rockfrag_rocking::*;

#[test]
fn points_are_row_major_and_deterministic() {
    let grid = SweepGrid::new(vec![0.5, 1.0, 2.0], vec![1.5, 3.0]).unwrap();
    let pts = grid.points();
    assert_eq!(grid.len(), 6);
    let got: Vec<(f64, f64)> = pts.iter().map(|p| (p.frequency_ratio(), p.amplitude_ratio())).collect();
    assert_eq!(got, vec![(0.5, 1.5), (1.0, 1.5), (2.0, 1.5), (0.5, 3.0), (1.0, 3.0), (2.0, 3.0)]);
    for j in 0..2 {
        for i in 0..3 {
            let p = pts[grid.index(i, j)];
            assert_eq!((p.frequency_ratio(), p.amplitude_ratio()), (grid.frequency_ratios()[i], grid.amplitude_ratios()[j]));
        }
    }
    assert_eq!(grid.points(), pts, "same grid, same order");
    assert_eq!(grid.clone().points(), pts);
}

#[test]
fn invalid_grids_are_rejected() {
    assert!(SweepGrid::new(vec![], vec![1.0]).is_err());
    assert!(SweepGrid::new(vec![1.0], vec![]).is_err());
    assert!(SweepGrid::new(vec![0.0, 1.0], vec![1.0]).is_err());
    assert!(SweepGrid::new(vec![-1.0], vec![1.0]).is_err());
    assert!(SweepGrid::new(vec![f64::NAN], vec![1.0]).is_err());
    assert!(SweepGrid::new(vec![1.0], vec![f64::INFINITY]).is_err());
    assert!(SweepGrid::new(vec![1.0, 1.0], vec![1.0]).is_err(), "not strictly increasing");
    assert!(SweepGrid::new(vec![2.0, 1.0], vec![1.0]).is_err(), "decreasing");
    assert!(SweepPoint::new(0.0, 1.0).is_err());
    assert!(SweepPoint::new(1.0, f64::NAN).is_err());
    assert!(SweepSettings::new(SolverSettings::default(), -1.0).is_err());
    assert!(SweepSettings::new(SolverSettings::default(), f64::NAN).is_err());
}

#[test]
fn linear_and_log_axes() {
    let lin = SweepGrid::linear_axis(0.5, 10.0, 20).unwrap();
    assert_eq!(lin.len(), 20);
    assert_eq!((lin[0], lin[19]), (0.5, 10.0));
    for w in lin.windows(2) {
        assert!((w[1] - w[0] - 0.5).abs() < 1e-12);
    }
    let log = SweepGrid::log_axis(0.1, 10.0, 5).unwrap();
    assert_eq!((log[0], log[4]), (0.1, 10.0));
    for (k, v) in log.iter().enumerate() {
        let expect = 10f64.powf(-1.0 + 0.5 * k as f64);
        assert!((v / expect - 1.0).abs() < 1e-12, "{k}: {v} vs {expect}");
    }
    assert_eq!(SweepGrid::linear_axis(2.0, 3.0, 1).unwrap(), vec![2.0]);
    assert!(SweepGrid::linear_axis(2.0, 1.0, 3).is_err());
    assert!(SweepGrid::log_axis(0.0, 1.0, 3).is_err());
    assert!(SweepGrid::log_axis(1.0, 2.0, 0).is_err());
    assert!(SweepGrid::new(lin, log).is_ok());
}
