//! Line plots (response spectra, thesis Fig 5.15): well-formed SVG, one marker per point with
//! data, polylines through the points and broken at `NaN`, the reference line, deterministic
//! bytes, PNG size, validation errors.
//!
//! Tolerances: drawn vertices and marker centres inverted through the scene's axis maps
//! reproduce the data to 1e-9 relative (f64 affine/log maps and their inverse; reference: the
//! points themselves); counts, colours and error texts exactly.
use rockfrag_outputs::plots::{Colour, LinePlot, LineSeries, Role, Shape, PNG_SCALE};

mod common;
use common::{check_well_formed, invalid_plot_reason as reason};

fn plot() -> LinePlot {
    LinePlot {
        title: "Rinaldi <228> & co".to_string(),
        x_label: "omega_n/p [-]".to_string(),
        y_label: "theta_max/alpha [-]".to_string(),
        series: vec![
            LineSeries { name: "bare".to_string(), points: vec![(2.0, 0.2), (5.0, 0.6), (10.0, 1.0), (20.0, 0.65), (50.0, 0.64)] },
            // a run without data in the middle: two polylines
            LineSeries { name: "clutched".to_string(), points: vec![(2.0, 0.01), (5.0, 0.2), (10.0, f64::NAN), (20.0, 0.3), (50.0, 0.31)] },
        ],
        log_x: true,
        log_y: false,
        reference: Some((1.0, "overturned".to_string())),
    }
}

#[test]
fn svg_is_well_formed_with_markers_lines_and_reference() {
    let p = plot();
    let svg = p.to_svg().expect("svg");
    assert!(check_well_formed(&svg) > 20);
    assert_eq!(svg.matches("class=\"marker\"").count(), 9, "one per point with data");
    assert_eq!(svg.matches("class=\"curve\"").count(), 3, "series 1 is broken at its NaN");
    assert_eq!(svg.matches("class=\"capacity\"").count(), 1);
    assert!(svg.contains("<title>Rinaldi &lt;228&gt; &amp; co</title>"));
}

#[test]
fn vertices_and_markers_sit_on_the_data() {
    let p = plot();
    let scene = p.scene().expect("scene");
    let (xa, ya) = (scene.x_axis, scene.y_axis);
    assert!(xa.log && !ya.log);
    assert_eq!(ya.lo, 0.0, "a linear ordinate of non-negative data starts at 0");
    let data: Vec<(usize, (f64, f64))> = p.series.iter().enumerate().flat_map(|(k, s)| s.points.iter().filter(|q| !q.1.is_nan()).map(move |&q| (k, q))).collect();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-12);
    let mut vertices = 0;
    let mut markers = Vec::new();
    for prim in &scene.primitives {
        match (&prim.role, &prim.shape) {
            (Role::Curve(k), Shape::Polyline { points, colour, .. }) => {
                assert_eq!(*colour, Colour::series(*k));
                for v in points {
                    let (x, y) = (xa.to_data(v.0), ya.to_data(v.1));
                    assert!(data.iter().any(|(j, d)| j == k && close(x, d.0) && close(y, d.1)), "vertex ({x}, {y}) of series {k} is not a data point");
                    vertices += 1;
                }
            }
            (Role::Marker(k), Shape::Circle { centre, .. }) => markers.push((*k, (xa.to_data(centre.0), ya.to_data(centre.1)))),
            (Role::Marker(k), Shape::Polygon { points, .. }) => {
                let n = points.len() as f64;
                let c = (points.iter().map(|q| q.0).sum::<f64>() / n, points.iter().map(|q| q.1).sum::<f64>() / n);
                markers.push((*k, (xa.to_data(c.0), ya.to_data(c.1))));
            }
            _ => {}
        }
    }
    assert_eq!(vertices, 9);
    // series-0 markers are circles centred on the points (series-1 squares: centroid, 1e-9)
    assert_eq!(markers.len(), data.len());
    for ((k, m), (j, d)) in markers.iter().zip(&data) {
        assert_eq!(k, j);
        assert!(close(m.0, d.0) && (m.1 - d.1).abs() < 1e-9, "marker {m:?} vs {d:?}");
    }
    let r = scene.primitives.iter().find(|q| q.role == Role::Capacity).expect("reference");
    let Shape::Line { from, to, .. } = &r.shape else { panic!("reference line") };
    assert_eq!(from.1, to.1);
    assert!(close(ya.to_data(from.1), 1.0));
}

#[test]
fn deterministic_svg_and_png_of_the_standard_size() {
    let p = plot();
    assert_eq!(p.to_svg().unwrap(), p.to_svg().unwrap());
    let bytes = p.to_png().unwrap();
    assert_eq!(bytes, p.to_png().unwrap());
    let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png frame");
    assert_eq!((info.width, info.height), (760 * PNG_SCALE, 540 * PNG_SCALE));
}

#[test]
fn invalid_values_are_refused_with_the_offending_value() {
    let mut p = plot();
    p.series[0].points[1].0 = 0.0; // log x axis
    assert!(reason(p.to_svg().unwrap_err()).contains("x = 0"));
    let mut p = plot();
    p.series[1].points[0].1 = f64::INFINITY;
    assert!(reason(p.to_svg().unwrap_err()).contains("y = inf"));
    let mut p = plot();
    for s in &mut p.series {
        for q in &mut s.points {
            q.1 = f64::NAN;
        }
    }
    assert!(reason(p.to_svg().unwrap_err()).contains("nothing to plot"));
    let mut p = plot();
    p.log_y = true;
    p.series[1].points[0].1 = 0.0;
    assert!(reason(p.to_png().unwrap_err()).contains("y = 0"));
}
