//! Each kind of malformed file gives its own `RecordError` variant, and the message names the
//! file and the right (1-based) line. Reference line numbers are counted in the texts below;
//! all checks are exact (variant, line, expected/found counts, offending token).
use std::io::Write;
use std::path::{Path, PathBuf};

use rockfrag_records::{parse_str, read_file, Quantity, RecordError};

const L1: &str = "PEER NGA STRONG MOTION DATABASE RECORD";
const L2: &str = "Northridge-01, 1/17/1994, LA - Saturn St, 20";
const L3: &str = "ACCELERATION TIME SERIES IN UNITS OF G";

fn file(line4: &str, data: &str) -> String {
    format!("{L1}\n{L2}\n{L3}\n{line4}\n{data}")
}

fn err(name: &str, text: &str) -> (PathBuf, RecordError) {
    let path = PathBuf::from(format!("/data/peer/{name}"));
    match parse_str(&path, text) {
        Ok(r) => panic!("{name}: expected an error, got {} values", r.values.len()),
        Err(e) => (path, e),
    }
}

/// The message starts with the path and names `line N:` (exactly N, not a longer number).
fn assert_message(path: &Path, e: &RecordError, line: Option<usize>) {
    let msg = e.to_string();
    assert!(msg.starts_with(&path.display().to_string()), "{msg}");
    assert_eq!(e.path(), path);
    assert_eq!(e.line(), line, "{msg}");
    if let Some(n) = line {
        assert!(msg.contains(&format!("line {n}:")), "{msg}");
    }
}

#[test]
fn empty_file_and_whitespace_only() {
    for text in ["", "  \n\r\n\t\n"] {
        let (p, e) = err("empty.AT2", text);
        assert!(matches!(e, RecordError::Empty { .. }), "{e:?}");
        assert_message(&p, &e, None);
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("zero.AT2");
    std::fs::write(&path, b"").expect("write");
    let e = read_file(&path).expect_err("empty file");
    assert!(matches!(e, RecordError::Empty { .. }), "{e:?}");
    assert_message(&path, &e, None);
}

#[test]
fn truncated_header() {
    let (p, e) = err("short.AT2", &format!("{L1}\n{L2}\n"));
    assert!(
        matches!(
            e,
            RecordError::TruncatedHeader {
                line: 3,
                found: 2,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(3));
    let (p, e) = err("short.AT2", &format!("{L1}\n{L2}\n{L3}"));
    assert!(
        matches!(
            e,
            RecordError::TruncatedHeader {
                line: 4,
                found: 3,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(4));
}

#[test]
fn npts_missing_unparseable_negative_or_zero() {
    for line4 in [
        "DT=   .0100 SEC",
        "NPTS=  abc, DT= .01 SEC",
        "NPTS= -5, DT= .01",
        "NPTS= 3.5, DT= .01",
        "   .1E-03   .2E-03",
    ] {
        let (p, e) = err("npts.AT2", &file(line4, "1 2 3\n"));
        match &e {
            RecordError::InvalidNpts { line: 4, text, .. } => assert_eq!(text, line4.trim()),
            other => panic!("{line4}: {other:?}"),
        }
        assert_message(&p, &e, Some(4));
    }
    let (p, e) = err("npts0.AT2", &file("NPTS=      0, DT=   .0100 SEC", ""));
    assert!(matches!(e, RecordError::ZeroNpts { line: 4, .. }), "{e:?}");
    assert_message(&p, &e, Some(4));
}

#[test]
fn dt_missing_unparseable_zero_negative_nan() {
    for line4 in [
        "NPTS=      3",
        "NPTS=      3, DT=  SEC",
        "NPTS= 3, DT= x.01",
        "NPTS= 3, DT= NaN",
        "NPTS= 3, DT= inf",
    ] {
        let (p, e) = err("dt.AT2", &file(line4, "1 2 3\n"));
        assert!(
            matches!(e, RecordError::InvalidDt { line: 4, .. }),
            "{line4}: {e:?}"
        );
        assert_message(&p, &e, Some(4));
    }
    for (line4, value) in [
        ("NPTS= 3, DT= .0000 SEC", 0.0),
        ("NPTS= 3, DT= -.01 SEC", -0.01),
    ] {
        let (p, e) = err("dt.AT2", &file(line4, "1 2 3\n"));
        match &e {
            RecordError::NonPositiveDt {
                line: 4, value: v, ..
            } => assert_eq!(*v, value),
            other => panic!("{line4}: {other:?}"),
        }
        assert_message(&p, &e, Some(4));
    }
}

#[test]
fn non_numeric_value() {
    // Line 5 is fine, line 6 holds the bad token.
    for bad in ["abc", "1.2.3", "0x1F", "*******", "1,5", "--1"] {
        let (p, e) = err(
            "nonnum.AT2",
            &file(
                "NPTS= 6, DT= .01",
                &format!(" .1E-01 .2E-01 .3E-01\n .4E-01 {bad} .6E-01\n"),
            ),
        );
        match &e {
            RecordError::NonNumeric { line: 6, token, .. } => assert_eq!(token, bad),
            other => panic!("{bad}: {other:?}"),
        }
        assert_message(&p, &e, Some(6));
        assert!(e.to_string().contains(bad), "{e}");
    }
}

#[test]
fn nan_and_infinite_values() {
    for bad in [
        "NaN",
        "nan",
        "-NaN",
        "Infinity",
        "inf",
        "+Inf",
        "-INFINITY",
        "1E999",
        "-.1D+400",
    ] {
        let (p, e) = err(
            "nan.AT2",
            &file("NPTS= 3, DT= .01", &format!(" .1E-01\n\n {bad} .3E-01\n")),
        );
        match &e {
            RecordError::NonFinite { line: 7, token, .. } => assert_eq!(token, bad),
            other => panic!("{bad}: {other:?}"),
        }
        assert_message(&p, &e, Some(7));
    }
}

#[test]
fn more_values_than_npts() {
    // NPTS = 4; values 1-3 on line 5, 4-6 on line 6: the first excess value (5th) is on line 6.
    let (p, e) = err(
        "long.AT2",
        &file("NPTS= 4, DT= .01", " 1 2 3\n 4 5 6\n 7\n\n"),
    );
    assert!(
        matches!(
            e,
            RecordError::NptsMismatch {
                line: 6,
                expected: 4,
                found: 7,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(6));
    assert!(e.to_string().contains("expected 4, found 7"), "{e}");
}

#[test]
fn fewer_values_than_npts() {
    // NPTS = 10, 7 values, the last one on line 6, then blank lines.
    let (p, e) = err(
        "trunc.AT2",
        &file("NPTS= 10, DT= .01", " 1 2 3 4 5\n 6 7\n\n\n"),
    );
    assert!(
        matches!(
            e,
            RecordError::Truncated {
                line: 6,
                expected: 10,
                found: 7,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(6));
    // No values at all: the last line with content is the header's line 4.
    let (p, e) = err("trunc.AT2", &file("NPTS= 10, DT= .01", ""));
    assert!(
        matches!(
            e,
            RecordError::Truncated {
                line: 4,
                found: 0,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(4));
}

#[test]
fn quantity_mismatch_unknown_and_units() {
    let text = file("NPTS= 1, DT= .01", "1\n");
    let (p, e) = err("RSN1_X.VT2", &text);
    assert!(
        matches!(
            e,
            RecordError::QuantityMismatch {
                line: 3,
                from_extension: Quantity::Velocity,
                from_header: Quantity::Acceleration,
                ..
            }
        ),
        "{e:?}"
    );
    assert_message(&p, &e, Some(3));

    let text = format!("{L1}\n{L2}\nTIME SERIES\nNPTS= 1, DT= .01\n1\n");
    let (p, e) = err("record.txt", &text);
    assert!(
        matches!(e, RecordError::UnknownQuantity { line: 3, .. }),
        "{e:?}"
    );
    assert_message(&p, &e, Some(3));

    let text =
        format!("{L1}\n{L2}\nACCELERATION TIME SERIES IN UNITS OF CM/S/S\nNPTS= 1, DT= .01\n1\n");
    let (p, e) = err("gal.AT2", &text);
    match &e {
        RecordError::UnsupportedUnits {
            line: 3,
            units,
            expected,
            ..
        } => {
            assert_eq!((units.as_str(), *expected), ("CM/S/S", "g"));
        }
        other => panic!("{other:?}"),
    }
    assert_message(&p, &e, Some(3));
}

#[test]
fn corrupt_gzip_and_missing_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Not gzip at all, but named .gz.
    let garbage = dir.path().join("garbage.AT2.gz");
    std::fs::write(&garbage, b"this is not gzip data\n").expect("write");
    let e = read_file(&garbage).expect_err("corrupt gzip");
    assert!(matches!(e, RecordError::Gzip { .. }), "{e:?}");
    assert_message(&garbage, &e, None);

    // A valid gzip stream cut in half (magic bytes present, name without .gz).
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(file("NPTS= 500, DT= .01", &" .1E-01".repeat(500)).as_bytes())
        .expect("compress");
    let gz = gz.finish().expect("compress");
    let cut = dir.path().join("cut.AT2");
    std::fs::write(&cut, &gz[..gz.len() / 2]).expect("write");
    let e = read_file(&cut).expect_err("truncated gzip");
    assert!(matches!(e, RecordError::Gzip { .. }), "{e:?}");
    assert_message(&cut, &e, None);

    let missing = dir.path().join("missing.AT2");
    let e = read_file(&missing).expect_err("missing");
    assert!(matches!(e, RecordError::Io { .. }), "{e:?}");
    assert_message(&missing, &e, None);
}
