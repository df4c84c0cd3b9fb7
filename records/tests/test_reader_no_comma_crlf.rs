//! The re-saved NGA-West2 dialect of 20 of the records added in issue 10: CRLF line endings and
//! line 4 written `NPTS=   4096  DT=   .0100 SEC,` — no comma between NPTS and DT — with or
//! without the filter poles after it, a short last line padded with blanks.
//!
//! References (exact bytes, `cat -A` of `../shared/records/at2/`, copied verbatim below):
//! * `RSN1119_KOBE_TAZ000.AT2`: lines 1–6 and the last two lines; NPTS = 4096, DT = 0.01 s;
//!   4096 = 819·5 + 1, so the last line holds one value, `.2215717E-03`, padded to 75 columns.
//! * `RSN1013_NORTHR_LDM064.AT2`: lines 1–5 (line 4 has the poles after `SEC,`), last line.
//!
//! The fragments keep the real header lines and value lines; only NPTS is rewritten to the number
//! of values kept (so that the fragment is a complete file); the full shipped files are read too.
//! Values compare to the decimal written in the file times 9.80665 (g → m/s²) to 1e-15 relative
//! (one rounding of the conversion); counts, dt, lines and variants exactly.
use std::path::{Path, PathBuf};

use rockfrag_records::{parse_bytes, parse_str, read_file, Dialect, Quantity, RecordError, STANDARD_GRAVITY};

/// Lines 1-3 of RSN1119_KOBE_TAZ000.AT2.
const TAZ_HEAD: &str = "PEER NGA STRONG MOTION DATABASE RECORD\r\nKobe Japan, 1/16/1995, Takarazuka, 0\r\nACCELERATION TIME SERIES IN UNITS OF G\r\n";
/// Line 4 of RSN1119_KOBE_TAZ000.AT2 with NPTS rewritten from 4096 to 11 (blank padding kept).
const TAZ_LINE4_11: &str = "NPTS=     11  DT=   .0100 SEC,                                             \r\n";
/// Lines 5-6 (first ten values) and the last line (one value, blank-padded) of the file.
const TAZ_VALUES: &str = "  -.6833536E-03  -.6799507E-03  -.6734275E-03  -.6651858E-03  -.6602528E-03\r\n  -.6615518E-03  -.6635322E-03  -.6591361E-03  -.6519721E-03  -.6564407E-03\r\n   .2215717E-03                                                            \r\n";
const TAZ_VALUES_G: [f64; 11] = [
    -0.6833536e-3,
    -0.6799507e-3,
    -0.6734275e-3,
    -0.6651858e-3,
    -0.6602528e-3,
    -0.6615518e-3,
    -0.6635322e-3,
    -0.6591361e-3,
    -0.6519721e-3,
    -0.6564407e-3,
    0.2215717e-3,
];

fn taz_fragment(line4: &str, values: &str) -> String {
    format!("{TAZ_HEAD}{line4}{values}")
}

fn assert_close_g(got: f64, want_g: f64) {
    let want = want_g * STANDARD_GRAVITY;
    assert!((got - want).abs() <= 1e-15 * want.abs(), "{got} vs {want}");
}

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../catalogue/data/records").join(name)
}

#[test]
fn crlf_fragment_with_npts_dt_without_comma() {
    let text = taz_fragment(TAZ_LINE4_11, TAZ_VALUES);
    assert!(text.contains("\r\n") && !text.contains("NPTS=     11,"));
    let rec = parse_str(Path::new("RSN1119_KOBE_TAZ000.AT2"), &text).expect("parses");
    let h = &rec.header;
    assert_eq!(h.dialect, Dialect::NgaWest2);
    assert_eq!(rec.quantity, Quantity::Acceleration);
    assert_eq!((h.npts, h.dt), (11, 0.01));
    // no `\r` survives into the header strings
    assert_eq!(h.title, "PEER NGA STRONG MOTION DATABASE RECORD");
    assert_eq!(h.line2, "Kobe Japan, 1/16/1995, Takarazuka, 0");
    assert_eq!(h.event.as_deref(), Some("Kobe Japan"));
    assert_eq!(h.date.as_deref(), Some("1/16/1995"));
    assert_eq!(h.station.as_deref(), Some("Takarazuka"));
    assert_eq!(h.component.as_deref(), Some("0"));
    assert_eq!(h.line3, "ACCELERATION TIME SERIES IN UNITS OF G");
    assert_eq!(rec.values.len(), TAZ_VALUES_G.len());
    for (got, want) in rec.values.iter().zip(TAZ_VALUES_G) {
        assert_close_g(*got, want);
    }
    // the same bytes with LF endings give the same record, bit for bit
    let lf = text.replace("\r\n", "\n");
    let rec_lf = parse_bytes(Path::new("RSN1119_KOBE_TAZ000.AT2"), lf.as_bytes()).expect("parses");
    assert_eq!(rec_lf.values, rec.values);
    assert_eq!(rec_lf.dt, rec.dt);
}

#[test]
fn no_comma_line4_with_filter_poles() {
    // RSN1013_NORTHR_LDM064.AT2 lines 1-5 (NPTS 5315 -> 5) and its CRLF endings.
    let text = "PEER NGA STRONG MOTION DATABASE RECORD\r\nNorthridge-01, 1/17/1994, LA Dam, 64\r\nACCELERATION TIME SERIES IN UNITS OF G\r\n\
NPTS=      5  DT=   .0050 SEC,   4 POLE @    33.00000 HZ,  -5 POLE @      .10000\r\n\
  -.1247484E-02  -.1251397E-02  -.1252773E-02  -.1254790E-02  -.1257128E-02\r\n";
    let rec = parse_str(Path::new("RSN1013_NORTHR_LDM064.AT2"), text).expect("parses");
    assert_eq!((rec.header.npts, rec.dt), (5, 0.005));
    assert_eq!(rec.header.station.as_deref(), Some("LA Dam"));
    assert_eq!(rec.header.component.as_deref(), Some("64"));
    assert_close_g(rec.values[0], -0.1247484e-2);
    assert_close_g(rec.values[4], -0.1257128e-2);
}

#[test]
fn shipped_files_of_the_new_dialect_read_whole() {
    // Reference: manifest npts/dt and the first/last values of the two files (cat -A above).
    let rec = read_file(&shipped("RSN1119_KOBE_TAZ000.AT2.gz")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((rec.header.npts, rec.values.len(), rec.dt), (4096, 4096, 0.01));
    assert_close_g(rec.values[0], -0.6833536e-3);
    assert_close_g(*rec.values.last().expect("values"), 0.2215717e-3);
    let rec = read_file(&shipped("RSN1013_NORTHR_LDM064.AT2.gz")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((rec.header.npts, rec.values.len(), rec.dt), (5315, 5315, 0.005));
    assert_close_g(rec.values[0], -0.1247484e-2);
    assert_close_g(*rec.values.last().expect("values"), -0.2731925e-2);
}

fn err(text: &str) -> (PathBuf, RecordError) {
    let path = PathBuf::from("/data/peer/RSN1119_KOBE_TAZ000.AT2");
    match parse_str(&path, text) {
        Ok(r) => panic!("expected an error, got {} values", r.values.len()),
        Err(e) => (path, e),
    }
}

/// The message starts with the file and names `line N:`.
fn assert_names_file_and_line(path: &Path, e: &RecordError, line: usize) {
    let msg = e.to_string();
    assert!(msg.starts_with(&path.display().to_string()), "{msg}");
    assert_eq!(e.line(), Some(line), "{msg}");
    assert!(msg.contains(&format!("line {line}:")), "{msg}");
    assert!(!msg.contains('\r'), "a carriage return leaked into the message: {msg:?}");
}

#[test]
fn malformed_variants_of_the_new_dialect_name_file_and_line() {
    // DT keyword without a value (the comma-less layout must not take `SEC` or the pole count)
    let (p, e) = err(&taz_fragment("NPTS=     11  DT=   SEC,   4 POLE @    33.00000 HZ\r\n", TAZ_VALUES));
    assert!(matches!(e, RecordError::InvalidDt { line: 4, .. }), "{e:?}");
    assert_names_file_and_line(&p, &e, 4);
    // NPTS glued to DT (`4096DT=`): not an integer, not silently split
    let (p, e) = err(&taz_fragment("NPTS=   4096DT=   .0100 SEC,\r\n", TAZ_VALUES));
    assert!(matches!(e, RecordError::InvalidNpts { line: 4, .. }), "{e:?}");
    assert_names_file_and_line(&p, &e, 4);
    // letter O for zero in DT
    let (p, e) = err(&taz_fragment("NPTS=     11  DT=   .01OO SEC,\r\n", TAZ_VALUES));
    assert!(matches!(e, RecordError::InvalidDt { line: 4, .. }), "{e:?}");
    assert_names_file_and_line(&p, &e, 4);
    // zero DT in the comma-less layout
    let (p, e) = err(&taz_fragment("NPTS=     11  DT=   .0000 SEC,\r\n", TAZ_VALUES));
    assert!(matches!(e, RecordError::NonPositiveDt { line: 4, .. }), "{e:?}");
    assert_names_file_and_line(&p, &e, 4);
    // the real NPTS (4096) with only the fragment's 11 values: truncated, last value on line 7
    let (p, e) = err(&taz_fragment("NPTS=   4096  DT=   .0100 SEC,                                             \r\n", TAZ_VALUES));
    assert!(matches!(e, RecordError::Truncated { line: 7, expected: 4096, found: 11, .. }), "{e:?}");
    assert_names_file_and_line(&p, &e, 7);
    // a corrupted value on line 6 of a CRLF file: line counting is not doubled by `\r\n`
    let bad = TAZ_VALUES.replace("-.6635322E-03", "-.66353Z2E-03");
    let (p, e) = err(&taz_fragment(TAZ_LINE4_11, &bad));
    assert!(matches!(&e, RecordError::NonNumeric { line: 6, token, .. } if token == "-.66353Z2E-03"), "{e:?}");
    assert_names_file_and_line(&p, &e, 6);
}
