//! The data block: Fortran-style numbers, any count per line, in file units.
use crate::RecordError;
use std::path::Path;

/// Why a token is not an acceptable sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NumberError {
    /// Not a number in any accepted spelling.
    NonNumeric,
    /// `NaN`, `Inf`, `Infinity` (any case, any sign), or a number that overflows f64.
    NonFinite,
}

fn is_non_finite_word(token: &str) -> bool {
    let t = token.trim_start_matches(['+', '-']).to_ascii_lowercase();
    matches!(t.as_str(), "nan" | "inf" | "infinity" | "infinite")
        || t.starts_with("nan(")
        || t == "1.#inf"
        || t == "1.#qnan"
        || t == "1.#ind"
}

/// Parse one Fortran-style number.
///
/// Grammar: `[sign] mantissa [exponent]` where mantissa is `digits[.[digits]]` or `.digits`, and the
/// exponent is `E`, `D` or `Q` (any case) followed by `[sign] digits`, or — Fortran's spelling when
/// a 3-digit exponent does not fit — just `sign digits` (`.1234-100`). Examples: `-.2964875E-03`,
/// `0.5D+01`, `12`, `3.`. `NaN`/`Inf`/`Infinity` (which Rust's `f64::from_str` would accept) and
/// overflowing values are [`NumberError::NonFinite`]; everything else is
/// [`NumberError::NonNumeric`].
pub(crate) fn parse_number(token: &str) -> Result<f64, NumberError> {
    if is_non_finite_word(token) {
        return Err(NumberError::NonFinite);
    }
    let b = token.as_bytes();
    let mut i = 0;
    let mut norm = String::with_capacity(b.len() + 2);
    if let Some(&s @ (b'+' | b'-')) = b.first() {
        norm.push(s as char);
        i += 1;
    }
    let int_start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut digits = i - int_start;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let frac_start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        digits += i - frac_start;
    }
    if digits == 0 {
        return Err(NumberError::NonNumeric);
    }
    norm.push_str(&token[int_start..i]);
    if i < b.len() {
        let mut j = i;
        if matches!(b[j], b'e' | b'E' | b'd' | b'D' | b'q' | b'Q') {
            j += 1;
        } else if !matches!(b[j], b'+' | b'-') {
            return Err(NumberError::NonNumeric);
        }
        norm.push('e');
        if j < b.len() && matches!(b[j], b'+' | b'-') {
            norm.push(b[j] as char);
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j == exp_start || j != b.len() {
            return Err(NumberError::NonNumeric);
        }
        norm.push_str(&token[exp_start..j]);
    }
    let value: f64 = norm.parse().map_err(|_| NumberError::NonNumeric)?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(NumberError::NonFinite)
    }
}

/// Parse the data block: `lines` are `(1-based line number, text)` after the header. Returns
/// exactly `npts` values in file units, or the first problem found (in file order).
pub(crate) fn parse_values<'a>(
    path: &Path,
    lines: impl Iterator<Item = (usize, &'a str)>,
    npts: usize,
    header_last_line: usize,
    size_hint: usize,
) -> Result<Vec<f64>, RecordError> {
    // Capacity is bounded by the text size so a huge declared NPTS cannot exhaust memory.
    let mut values = Vec::with_capacity(npts.min(size_hint / 2 + 1));
    let mut last_value_line = header_last_line;
    let mut excess: Option<usize> = None; // line of the first value beyond NPTS
    let mut extra = 0usize;
    for (line_no, line) in lines {
        for token in line.split_whitespace() {
            if excess.is_some() {
                extra += 1;
                continue;
            }
            if values.len() == npts {
                excess = Some(line_no);
                extra = 1;
                continue;
            }
            match parse_number(token) {
                Ok(v) => values.push(v),
                Err(kind) => {
                    let (path, token) = (path.to_path_buf(), token.to_string());
                    return Err(match kind {
                        NumberError::NonNumeric => RecordError::NonNumeric {
                            path,
                            line: line_no,
                            token,
                        },
                        NumberError::NonFinite => RecordError::NonFinite {
                            path,
                            line: line_no,
                            token,
                        },
                    });
                }
            }
            last_value_line = line_no;
        }
    }
    if let Some(line) = excess {
        return Err(RecordError::NptsMismatch {
            path: path.to_path_buf(),
            line,
            expected: npts,
            found: npts + extra,
        });
    }
    if values.len() < npts {
        return Err(RecordError::Truncated {
            path: path.to_path_buf(),
            line: last_value_line,
            expected: npts,
            found: values.len(),
        });
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(parse_number("-.2964875E-03"), Ok(-0.2964875e-3));
        assert_eq!(parse_number(".5D+01"), Ok(5.0));
        assert_eq!(parse_number("1.5d-2"), Ok(0.015));
        assert_eq!(parse_number(".1234-100"), Ok(0.1234e-100));
        assert_eq!(parse_number("+3."), Ok(3.0));
        assert_eq!(parse_number("12"), Ok(12.0));
        assert_eq!(parse_number("1e400"), Err(NumberError::NonFinite));
        for bad in ["NaN", "-inf", "Infinity", "+INF", "nan(1)"] {
            assert_eq!(parse_number(bad), Err(NumberError::NonFinite), "{bad}");
        }
        for bad in [
            "", ".", "-", "e5", "1e", "1.2.3", "0x10", "1_0", "1,5", "*****", "1e+", "--1",
        ] {
            assert_eq!(parse_number(bad), Err(NumberError::NonNumeric), "{bad}");
        }
    }
}
