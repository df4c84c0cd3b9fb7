//! Property tests: the reader never panics, and PEER E-format values round-trip.
//! 64 cases per property to keep CI fast (set `PROPTEST_CASES` to run more locally).
use std::path::Path;

use proptest::prelude::*;
use rockfrag_records::{parse_bytes, parse_str, Quantity, STANDARD_GRAVITY};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(64),
        ..ProptestConfig::default()
    }
}

/// Fortran-style `E15.7` with a leading `.`: `   .3871479E-05`, `  -.2964875E-03`; the exponent
/// letter is `E` or `D`, and dropped (as Fortran does) for 3-digit exponents: `.1234567-100`.
fn peer_format(mantissa_digits: u32, exp10: i32, negative: bool, letter: char) -> String {
    let sign = if negative { "-" } else { "" };
    let e_sign = if exp10 < 0 { '-' } else { '+' };
    let body = if exp10.abs() >= 100 {
        format!("{sign}.{mantissa_digits:07}{e_sign}{}", exp10.abs())
    } else {
        format!(
            "{sign}.{mantissa_digits:07}{letter}{e_sign}{:02}",
            exp10.abs()
        )
    };
    format!("{body:>15}")
}

/// Same value in Rust's own decimal syntax (the reference parse).
fn canonical(mantissa_digits: u32, exp10: i32, negative: bool) -> f64 {
    let sign = if negative { "-" } else { "" };
    format!("{sign}0.{mantissa_digits:07}e{exp10}")
        .parse()
        .expect("canonical decimal parses")
}

fn record_text(tokens: &[String], per_line: usize, eol: &str) -> String {
    let mut text = format!(
        "PEER NGA STRONG MOTION DATABASE RECORD{eol}Prop, 1/1/2000, Test, 0{eol}\
ACCELERATION TIME SERIES IN UNITS OF G{eol}NPTS= {:6}, DT=   .0100 SEC{eol}",
        tokens.len()
    );
    for chunk in tokens.chunks(per_line.max(1)) {
        text.push_str(&chunk.concat());
        text.push_str(eol);
    }
    text
}

const VOCABULARY: &[&str] = &[
    " .1E-01",
    " -.2964875E-03",
    " 1.0D+00",
    " NaN",
    " inf",
    " abc",
    " 1e999",
    " -",
    " .",
    " ",
    "\n",
    "\r\n",
    "\r",
    "NPTS=",
    "DT=",
    " 3",
    " 0",
    " -1",
    ",",
    "\u{feff}",
    "é",
    " 99999999999999999999",
];

proptest! {
    #![proptest_config(config())]

    /// Arbitrary text: parse_str returns Ok or Err, never panics (no reference value, no tolerance).
    #[test]
    fn arbitrary_text_never_panics(text in any::<String>(), ext in prop::sample::select(vec!["AT2", "VT2", "DT2", "txt"])) {
        let _ = parse_str(Path::new(&format!("x.{ext}")), &text);
    }

    /// Arbitrary bytes, sometimes behind the gzip magic: parse_bytes never panics (no reference
    /// value, no tolerance).
    #[test]
    fn arbitrary_bytes_never_panic(mut bytes in prop::collection::vec(any::<u8>(), 0..600), gz in any::<bool>()) {
        if gz {
            bytes.splice(0..0, [0x1f, 0x8b, 0x08, 0x00]);
        }
        let _ = parse_bytes(Path::new("x.AT2"), &bytes);
        let _ = parse_bytes(Path::new("x.AT2.gz"), &bytes);
    }

    /// A valid header followed by a random line 4 and random near-miss tokens: never panics, and
    /// any Ok result is internally consistent.
    #[test]
    fn near_miss_files_never_panic(
        line4 in "[ NPTSDTnptsdt=,.0-9eE+-]{0,40}",
        picks in prop::collection::vec(0..VOCABULARY.len(), 0..60),
    ) {
        let body: String = picks.iter().map(|&i| VOCABULARY[i]).collect();
        let text = format!("PEER NGA STRONG MOTION DATABASE RECORD\nA, 1/1/2000, B, 0\nACCELERATION TIME SERIES IN UNITS OF G\n{line4}\n{body}");
        if let Ok(rec) = parse_str(Path::new("x.AT2"), &text) {
            prop_assert_eq!(rec.values.len(), rec.header.npts);
            prop_assert!(rec.header.npts > 0);
            prop_assert!(rec.dt > 0.0 && rec.dt.is_finite());
            prop_assert!(rec.values.iter().all(|v| v.is_finite()));
        }
    }

    /// PEER-format decimals parse back exactly: each value equals Rust's parse of the same decimal
    /// (bit for bit, after the identical ×9.80665 conversion), hence to within 1e-7 relative of the
    /// printed value; any count per line, LF or CRLF, E or D exponents, 3-digit exponents.
    #[test]
    fn peer_decimals_round_trip_exactly(
        specs in prop::collection::vec((1_000_000u32..=9_999_999, -130i32..=130, any::<bool>(), prop::sample::select(vec!['E', 'D', 'e', 'd'])), 1..40),
        per_line in 1usize..=8,
        crlf in any::<bool>(),
    ) {
        let tokens: Vec<String> = specs.iter().map(|&(m, e, neg, l)| peer_format(m, e, neg, l)).collect();
        let text = record_text(&tokens, per_line, if crlf { "\r\n" } else { "\n" });
        let rec = parse_str(Path::new("prop.AT2"), &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(rec.quantity, Quantity::Acceleration);
        prop_assert_eq!(rec.values.len(), specs.len());
        for (&(m, e, neg, _), &got) in specs.iter().zip(&rec.values) {
            let want = canonical(m, e, neg);
            prop_assert_eq!(got, want * STANDARD_GRAVITY);
            let back = rec.quantity.from_si(got);
            prop_assert!((back - want).abs() <= 1e-7 * want.abs(), "{} vs {}", back, want);
        }
    }

    /// Random finite f64 values printed with 7 significant digits in PEER format come back within
    /// the rounding of that format: relative error ≤ 5e-7 (half a unit in the 7th digit of a
    /// mantissa ≥ 0.1), plus 1e-15 for the g round trip.
    #[test]
    fn random_finite_values_round_trip_to_format_precision(
        values in prop::collection::vec(prop::num::f64::NORMAL | prop::num::f64::ZERO, 1..40),
    ) {
        let values: Vec<f64> = values.into_iter().filter(|v| v.abs() < 1e300 && (v.abs() > 1e-300 || *v == 0.0)).collect();
        prop_assume!(!values.is_empty());
        let tokens: Vec<String> = values.iter().map(|&v| {
            if v == 0.0 { return "   .0000000E+00".to_string(); }
            let s = format!("{:.6e}", v.abs()); // d.dddddde±x: 7 significant digits
            let (mant, exp) = s.split_once('e').expect("exponent");
            let digits: u32 = mant.replace('.', "").parse().expect("digits");
            let exp: i32 = exp.parse::<i32>().expect("exp") + 1;
            peer_format(digits, exp, v < 0.0, 'E')
        }).collect();
        let text = record_text(&tokens, 5, "\n");
        let rec = parse_str(Path::new("prop.AT2"), &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for (&v, &got) in values.iter().zip(&rec.values) {
            let back = rec.quantity.from_si(got);
            prop_assert!((back - v).abs() <= (5e-7 + 1e-15) * v.abs(), "{} vs {}", back, v);
        }
    }
}
