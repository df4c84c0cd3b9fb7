//! Reading a PEER file: bytes → (gunzip) → text → header + values → [`Record`] in SI units.
use std::io::Read;
use std::path::Path;

use crate::header::{parse_line2, parse_line4, Dialect, Header};
use crate::quantity::{stated_units, units_match};
use crate::values::parse_values;
use crate::{Quantity, Record, RecordError};

/// The two bytes every gzip stream starts with.
const GZIP_MAGIC: [u8; 2] = [0x1f, 0x8b];

/// Number of header lines in a PEER file.
const HEADER_LINES: usize = 4;

/// Read a PEER `.AT2`/`.VT2`/`.DT2` file (optionally `.gz`-compressed) into a [`Record`] in SI units.
///
/// Decompression is transparent when the name ends in `.gz` (any case) or the content starts
/// with the gzip magic bytes. See [`parse_str`] for what is accepted and checked.
pub fn read_file(path: &Path) -> Result<Record, RecordError> {
    let bytes = std::fs::read(path).map_err(|source| RecordError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_bytes(path, &bytes)
}

fn is_gz_name(path: &Path) -> bool {
    path.file_name()
        .is_some_and(|n| n.to_string_lossy().to_ascii_lowercase().ends_with(".gz"))
}

/// Parse the raw content of a PEER file (gzip-compressed or not). `path` only names the file (for
/// errors and the quantity from its extension) and is not opened.
///
/// Text that is not valid UTF-8 is read as Latin-1, so an accented station name never stops a
/// read; a non-ASCII character among the values is still a [`RecordError::NonNumeric`].
pub fn parse_bytes(path: &Path, bytes: &[u8]) -> Result<Record, RecordError> {
    if bytes.is_empty() {
        return Err(RecordError::Empty {
            path: path.to_path_buf(),
        });
    }
    let inflated;
    let raw: &[u8] = if is_gz_name(path) || bytes.starts_with(&GZIP_MAGIC) {
        let mut out = Vec::new();
        flate2::read::MultiGzDecoder::new(bytes)
            .read_to_end(&mut out)
            .map_err(|source| RecordError::Gzip {
                path: path.to_path_buf(),
                source,
            })?;
        inflated = out;
        &inflated
    } else {
        bytes
    };
    match std::str::from_utf8(raw) {
        Ok(text) => parse_str(path, text),
        Err(_) => {
            let text: String = raw.iter().map(|&b| char::from(b)).collect();
            parse_str(path, &text)
        }
    }
}

/// Split on `\r\n`, `\n` or a lone `\r`; a final terminator does not start an extra line.
fn split_lines(text: &str) -> Vec<&str> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let (mut start, mut i) = (0, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => {
                out.push(&text[start..i]);
                i += 1;
                start = i;
            }
            b'\r' => {
                out.push(&text[start..i]);
                i += 1;
                if bytes.get(i) == Some(&b'\n') {
                    i += 1;
                }
                start = i;
            }
            _ => i += 1,
        }
    }
    if start < bytes.len() {
        out.push(&text[start..]);
    }
    out
}

/// Decide the quantity from the extension and line 3, and check line 3's units.
fn quantity_of(path: &Path, line3: &str) -> Result<Quantity, RecordError> {
    const LINE: usize = 3;
    let text = || line3.trim().to_string();
    let quantity = match (Quantity::from_path(path), Quantity::from_header_line(line3)) {
        (Some(e), Some(h)) if e != h => {
            return Err(RecordError::QuantityMismatch {
                path: path.to_path_buf(),
                line: LINE,
                from_extension: e,
                from_header: h,
                text: text(),
            })
        }
        (Some(q), _) | (None, Some(q)) => q,
        (None, None) => {
            return Err(RecordError::UnknownQuantity {
                path: path.to_path_buf(),
                line: LINE,
                text: text(),
            })
        }
    };
    if let Some(units) = stated_units(line3) {
        if !units_match(quantity, &units) {
            return Err(RecordError::UnsupportedUnits {
                path: path.to_path_buf(),
                line: LINE,
                quantity,
                units,
                expected: quantity.file_unit(),
                text: text(),
            });
        }
    }
    Ok(quantity)
}

/// Parse the text of a PEER file. `path` only names the file (for errors and the quantity from its
/// extension) and is not opened.
///
/// Checks, in file order, each failure being its own [`RecordError`] variant with file and line:
/// empty text; fewer than 4 header lines; line 3 quantity against the extension, and its units;
/// line 4 NPTS (present, integer, > 0) and DT (present, finite, > 0); every value token a finite
/// Fortran-style number; exactly NPTS values. Values are converted to SI
/// ([`Quantity::to_si`]).
pub fn parse_str(path: &Path, text: &str) -> Result<Record, RecordError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(RecordError::Empty {
            path: path.to_path_buf(),
        });
    }
    let lines = split_lines(text);
    let [title, line2, line3, line4, ..] = lines.as_slice() else {
        return Err(RecordError::TruncatedHeader {
            path: path.to_path_buf(),
            line: lines.len() + 1,
            found: lines.len(),
        });
    };
    let quantity = quantity_of(path, line3)?;
    let (npts, dt) = parse_line4(path, HEADER_LINES, line4)?;
    let data = lines
        .iter()
        .enumerate()
        .skip(HEADER_LINES)
        .map(|(i, l)| (i + 1, *l));
    let mut values = parse_values(path, data, npts, HEADER_LINES, text.len())?;
    for v in &mut values {
        *v = quantity.to_si(*v);
    }
    let meta = parse_line2(line2);
    let header = Header {
        dialect: Dialect::from_title(title),
        title: title.trim().to_string(),
        line2: line2.trim().to_string(),
        event: meta.event,
        date: meta.date,
        station: meta.station,
        component: meta.component,
        line3: line3.trim().to_string(),
        npts,
        dt,
    };
    Ok(Record {
        path: path.to_path_buf(),
        header,
        quantity,
        dt,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::split_lines;

    #[test]
    fn line_endings() {
        assert_eq!(split_lines("a\r\nb\nc\rd"), vec!["a", "b", "c", "d"]);
        assert_eq!(split_lines("a\n"), vec!["a"]);
        assert_eq!(split_lines("a\n\n"), vec!["a", ""]);
        assert!(split_lines("").is_empty());
    }
}
