use rockfrag_rocking::*;
#[test]
fn explore() {
    let settings = SweepSettings::default();
    for (deg, sigma) in [(20.0f64, 0.0), (10.0, 0.0)] {
        let model: Model = RigidBlock::new(RigidBlockParameters::new(deg.to_radians(), 1.5)).unwrap().into();
        for kind in [PulseKind::Sine, PulseKind::Cosine] {
            let grid = SweepGrid::new(vec![0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0], vec![1.2, 1.5, 2.0, 3.0, 5.0, 8.0, 10.0, 15.0]).unwrap();
            let t = std::time::Instant::now();
            let res = evaluate_grid(&model, kind, &grid, &settings).unwrap();
            eprintln!("alpha {deg} sigma {sigma} {kind:?} {:?}", t.elapsed());
            for (j, a) in grid.amplitude_ratios().iter().enumerate().rev() {
                let row: String = (0..8).map(|i| { let r = &res[grid.index(i, j)]; if r.overturned { "  X  ".to_string() } else { format!("{:5.2}", r.normalised_peak_rotation) } }).collect::<Vec<_>>().join(" ");
                eprintln!("{a:5.1} | {row}");
            }
        }
    }
    let a = 10f64.to_radians();
    let model: Model = RigidBlock::new(RigidBlockParameters::new(a, 1.5)).unwrap().into();
    let r = evaluate(&model, PulseKind::Sine, &SweepPoint::new(8.0, 10.0 * a / a.tan()).unwrap(), &settings).unwrap();
    eprintln!("fig 3.14b bare: {r:?}");
}
