//! Synthetic files in each header dialect and line-4 layout, and the value-block variations the
//! reader must accept. Reference values are the numbers written into the texts below; SI values
//! are those numbers times 9.80665 (g) or divided by 100 (cm/s, cm), compared to 1e-15 relative
//! (one rounding of the conversion).
use std::io::Write;
use std::path::Path;

use rockfrag_records::{parse_str, read_file, Dialect, Quantity, Record, STANDARD_GRAVITY};

fn assert_values_g(rec: &Record, file_values_g: &[f64]) {
    assert_eq!(rec.values.len(), file_values_g.len());
    for (got, want) in rec.values.iter().zip(file_values_g) {
        let want = want * STANDARD_GRAVITY;
        assert!((got - want).abs() <= 1e-15 * want.abs(), "{got} vs {want}");
    }
}

const VALUES_G: [f64; 7] = [
    0.3871479e-5,
    -0.2964875e-3,
    0.0,
    0.1e-1,
    -0.5,
    0.125,
    0.4063694e-5,
];

#[test]
fn nga_west2_with_filter_poles() {
    let text = "PEER NGA STRONG MOTION DATABASE RECORD\n\
Northridge-01, 1/17/1994, LA - Saturn St, 20\n\
ACCELERATION TIME SERIES IN UNITS OF G\n\
NPTS=      7, DT=   .0100 SEC,   0 POLE @    30.00000 HZ,  -5 POLE @      .12000\n\
   .3871479E-05  -.2964875E-03   .0000000E+00   .1000000E-01  -.5000000E+00\n\
   .1250000E+00   .4063694E-05\n";
    let rec = parse_str(Path::new("RSN1_X.AT2"), text).expect("parses");
    assert_eq!(rec.header.dialect, Dialect::NgaWest2);
    assert_eq!(rec.quantity, Quantity::Acceleration);
    assert_eq!((rec.header.npts, rec.dt), (7, 0.01));
    assert_eq!(rec.header.station.as_deref(), Some("LA - Saturn St"));
    assert_values_g(&rec, &VALUES_G);
}

#[test]
fn old_peer_pacific_engineering() {
    let text = "PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING.\n\
CHI-CHI 09/20/99, NST, N (CWB)\n\
ACCELERATION TIME HISTORY IN UNITS OF G. FILTER POINTS: HP=0.05 Hz LP=50.0 Hz\n\
NPTS= 7, DT= .00500 SEC\n\
   .3871479E-05  -.2964875E-03   .0000000E+00   .1000000E-01  -.5000000E+00\n\
   .1250000E+00   .4063694E-05\n";
    let rec = parse_str(Path::new("NST-N.AT2"), text).expect("parses");
    assert_eq!(rec.header.dialect, Dialect::PeerPacificEngineering);
    assert_eq!(rec.header.event.as_deref(), Some("CHI-CHI"));
    assert_eq!(rec.header.date.as_deref(), Some("09/20/99"));
    assert_eq!(rec.header.station.as_deref(), Some("NST"));
    assert_eq!(rec.header.component.as_deref(), Some("N (CWB)"));
    assert_eq!(rec.dt, 0.005);
    assert_values_g(&rec, &VALUES_G);
}

#[test]
fn pacific_engineering_numbers_first_line4() {
    let text = "PACIFIC ENGINEERING AND ANALYSIS STRONG-MOTION DATA\n\
IMPERIAL VALLEY 10/15/79 2316, EL CENTRO ARRAY #6, 230\n\
ACCELERATION TIME HISTORY IN UNITS OF G\n\
    7   0.0100   NPTS, DT\n\
   .3871479E-05  -.2964875E-03   .0000000E+00   .1000000E-01  -.5000000E+00\n\
   .1250000E+00   .4063694E-05\n";
    let rec = parse_str(Path::new("IMPVALL/I-ELC230.AT2"), text).expect("parses");
    let h = &rec.header;
    assert_eq!(h.dialect, Dialect::PacificEngineeringAnalysis);
    assert_eq!(h.event.as_deref(), Some("IMPERIAL VALLEY"));
    assert_eq!(h.date.as_deref(), Some("10/15/79 2316"));
    assert_eq!(h.station.as_deref(), Some("EL CENTRO ARRAY #6"));
    assert_eq!(h.component.as_deref(), Some("230"));
    assert_eq!((h.npts, h.dt), (7, 0.01));
    assert_values_g(&rec, &VALUES_G);
}

#[test]
fn other_title_lower_case_line4_without_comma() {
    // Also: spaces around '=', no comma, lower case; unknown extension so line 3 decides.
    for line4 in [
        "npts= 3 dt= .02",
        "NPTS = 3 , DT = 0.02 SEC ,",
        "NPTS=3,DT=.02SEC",
        "3 .02 npts, dt",
    ] {
        let text = format!(
            "SOME OTHER AGENCY\nEvent, 1/1/2000, Station, UP\nVELOCITY TIME SERIES IN UNITS OF CM/S\n{line4}\n1.5 -2.0 3\n"
        );
        let rec = parse_str(Path::new("velocity.txt"), &text).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(rec.header.dialect, Dialect::Other);
        assert_eq!(rec.quantity, Quantity::Velocity, "{line4}");
        assert_eq!((rec.header.npts, rec.dt), (3, 0.02), "{line4}");
        assert_eq!(rec.values, vec![0.015, -0.02, 0.03], "{line4}"); // cm/s / 100, exact divisions
    }
}

#[test]
fn displacement_file_in_cm() {
    let text = "PEER NGA STRONG MOTION DATABASE RECORD\nE, 1/1/2000, S, 90\n\
DISPLACEMENT TIME SERIES IN UNITS OF CM\nNPTS=      2, DT=   .0050 SEC\n  .1250000E+02  -.5000000E+00\n";
    let rec = parse_str(Path::new("x.dt2"), text).expect("parses");
    assert_eq!(rec.quantity, Quantity::Displacement);
    assert_eq!(rec.values, vec![0.125, -0.005]);
}

#[test]
fn crlf_short_last_line_d_exponent_plain_decimals_trailing_blanks() {
    // Varying counts per line, D exponents, plain decimals, a lone value on the last data line,
    // CRLF endings and trailing blank lines.
    let text = "PEER NGA STRONG MOTION DATABASE RECORD\r\n\
Kobe Japan, 1/16/1995, KJMA, 90\r\n\
ACCELERATION TIME SERIES IN UNITS OF G\r\n\
NPTS=      7, DT=   .0100 SEC\r\n\
 0.3871479D-05 -0.2964875d-03\r\n\
 0 0.01 -0.5 .125\r\n\
 4.063694E-6\r\n\
\r\n\
   \r\n";
    let rec = parse_str(Path::new("k.AT2"), text).expect("parses");
    assert_eq!(rec.header.line2, "Kobe Japan, 1/16/1995, KJMA, 90");
    assert_eq!(rec.header.component.as_deref(), Some("90"));
    assert_values_g(&rec, &VALUES_G);

    // The same with lone-CR (classic Mac) line endings and no final newline.
    let cr = text.replace("\r\n", "\r");
    let cr = cr.trim_end();
    let rec2 = parse_str(Path::new("k.AT2"), cr).expect("parses");
    assert_eq!(rec2.values, rec.values);
}

#[test]
fn quantity_from_line3_when_extension_unknown_and_bom() {
    let text = "\u{feff}PEER NGA STRONG MOTION DATABASE RECORD\nE, 1/1/2000, S, 90\n\
ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=      1, DT=   .0100 SEC\n  .1000000E+01\n";
    let rec = parse_str(Path::new("no_extension"), text).expect("parses");
    assert_eq!(rec.quantity, Quantity::Acceleration);
    assert_eq!(rec.header.dialect, Dialect::NgaWest2);
    assert_eq!(rec.values, vec![STANDARD_GRAVITY]); // 1 g = 9.80665 m/s², exact
}

#[test]
fn gzip_by_name_by_magic_and_plain() {
    let text = "PEER NGA STRONG MOTION DATABASE RECORD\nE, 1/1/2000, S, 90\n\
ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=      7, DT=   .0100 SEC\n\
   .3871479E-05  -.2964875E-03   .0000000E+00   .1000000E-01  -.5000000E+00\n\
   .1250000E+00   .4063694E-05\n";
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(text.as_bytes()).expect("compress");
    let gz = gz.finish().expect("compress");

    let dir = tempfile::tempdir().expect("tempdir");
    let by_name = dir.path().join("RSN9_X.AT2.gz");
    let by_magic = dir.path().join("RSN9_X.AT2"); // gzip content without the .gz suffix
    let plain = dir.path().join("plain.at2");
    let upper_gz = dir.path().join("RSN9_Y.AT2.GZ");
    std::fs::write(&by_name, &gz).expect("write");
    std::fs::write(&by_magic, &gz).expect("write");
    std::fs::write(&plain, text).expect("write");
    std::fs::write(&upper_gz, &gz).expect("write");

    let reference = parse_str(Path::new("ref.AT2"), text).expect("parses");
    for path in [&by_name, &by_magic, &plain, &upper_gz] {
        let rec = read_file(path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&rec.path, path);
        assert_eq!(rec.quantity, Quantity::Acceleration);
        assert_eq!(rec.values, reference.values, "{}", path.display());
        assert_eq!(rec.header, reference.header);
    }
}

#[test]
fn latin1_station_name_is_read() {
    // A non-UTF-8 byte (0xF1 = 'ñ' in Latin-1) in the station name must not stop the read.
    let mut bytes = b"PEER NGA STRONG MOTION DATABASE RECORD\nE, 1/1/2000, Pe".to_vec();
    bytes.push(0xF1);
    bytes.extend_from_slice(
        b"a, 90\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS= 1, DT= .01 SEC\n .5E+00\n",
    );
    let rec = rockfrag_records::parse_bytes(Path::new("x.AT2"), &bytes).expect("parses");
    assert_eq!(rec.header.station.as_deref(), Some("Pe\u{f1}a"));
    assert_eq!(rec.values, vec![0.5 * STANDARD_GRAVITY]);
}
