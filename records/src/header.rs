//! The 4-line PEER header: dialect of line 1, metadata of line 2, NPTS/DT of line 4.
//!
//! Line 3 (the quantity and units) is interpreted in [`crate::quantity`].
use std::path::Path;

use crate::values::parse_number;
use crate::RecordError;

/// Which header layout a file used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Dialect {
    /// `PEER NGA STRONG MOTION DATABASE RECORD` (NGA-West2), `NPTS=  3000, DT=   .0100 SEC`.
    NgaWest2,
    /// `PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING.` (older PEER).
    PeerPacificEngineering,
    /// `PACIFIC ENGINEERING AND ANALYSIS STRONG-MOTION DATA`, `3000   0.0100   NPTS, DT`.
    PacificEngineeringAnalysis,
    /// Any other first line with a recognisable NPTS/DT line 4.
    Other,
}

impl Dialect {
    /// Classify line 1 (case-insensitive, whitespace-insensitive).
    pub fn from_title(line1: &str) -> Dialect {
        let up = line1
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .to_ascii_uppercase();
        if up.contains("PEER NGA STRONG MOTION DATABASE RECORD") {
            Dialect::NgaWest2
        } else if up.contains("PACIFIC ENGINEERING AND ANALYSIS") {
            Dialect::PacificEngineeringAnalysis
        } else if up.contains("PEER STRONG MOTION DATABASE RECORD")
            && up.contains("PACIFIC ENGINEERING")
        {
            Dialect::PeerPacificEngineering
        } else {
            Dialect::Other
        }
    }
}

/// Metadata parsed from the 4-line PEER header (fields `None` where absent).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Header {
    /// Header dialect.
    pub dialect: Dialect,
    /// Line 1 verbatim (trimmed).
    pub title: String,
    /// Line 2 verbatim (trimmed).
    pub line2: String,
    /// Earthquake name, e.g. `Northridge-01`.
    pub event: Option<String>,
    /// Date as written, e.g. `1/17/1994` (with the time if line 2 gives one, e.g. `10/15/79 2316`).
    pub date: Option<String>,
    /// Station name, e.g. `LA - Saturn St`.
    pub station: Option<String>,
    /// Component as written, e.g. `20`, `N (CWB)`, `UP`.
    pub component: Option<String>,
    /// Line 3 verbatim (trimmed).
    pub line3: String,
    /// Number of points declared on line 4.
    pub npts: usize,
    /// Time step declared on line 4 (s).
    pub dt: f64,
}

/// Event, date, station and component parsed from line 2.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Line2 {
    pub event: Option<String>,
    pub date: Option<String>,
    pub station: Option<String>,
    pub component: Option<String>,
}

fn non_empty(s: &str) -> Option<String> {
    let s = s.trim();
    (!s.is_empty()).then(|| s.to_string())
}

fn join_non_empty(parts: &[&str]) -> Option<String> {
    let kept: Vec<&str> = parts
        .iter()
        .map(|p| p.trim())
        .filter(|p| !p.is_empty())
        .collect();
    non_empty(&kept.join(", "))
}

/// `1/17/1994`, `09/20/99`, `10-15-79`, `1994.01.17`: three digit groups joined by one separator.
fn is_date_token(token: &str) -> bool {
    let Some(sep) = token.chars().find(|c| matches!(c, '/' | '-' | '.')) else {
        return false;
    };
    let parts: Vec<&str> = token.split(sep).collect();
    parts.len() == 3
        && parts
            .iter()
            .all(|p| (1..=4).contains(&p.len()) && p.bytes().all(|b| b.is_ascii_digit()))
}

/// Parse line 2 in the comma layouts PEER used; never fails (absent parts are `None`).
///
/// * NGA-West2: `Northridge-01, 1/17/1994, LA - Saturn St, 20`
/// * old PEER: `CHI-CHI 09/20/99, NST, N (CWB)` (event and date share the first field)
/// * Pacific Engineering: `IMPERIAL VALLEY 10/15/79 2316, EL CENTRO ARRAY #6, 230`
///
/// The first field that is, or contains, a date token splits event (before) from station and
/// component (after; the last field is the component, the fields between are the station, joined
/// with `", "` so commas inside station names survive). Without any date the fields are taken by
/// position: 4 or more → event, date, station…, component; 3 → event, station, component.
pub(crate) fn parse_line2(line: &str) -> Line2 {
    let fields: Vec<&str> = line.split(',').map(str::trim).collect();
    let mut out = Line2::default();
    let split_rest = |rest: &[&str], out: &mut Line2| match rest {
        [] => {}
        [only] => out.station = non_empty(only),
        [station @ .., component] => {
            out.station = join_non_empty(station);
            out.component = non_empty(component);
        }
    };
    for (i, field) in fields.iter().enumerate() {
        let words: Vec<&str> = field.split_whitespace().collect();
        if let Some(w) = words.iter().position(|t| is_date_token(t)) {
            let mut event_parts: Vec<&str> = fields[..i].to_vec();
            let lead = words[..w].join(" ");
            event_parts.push(&lead);
            out.event = join_non_empty(&event_parts);
            out.date = non_empty(&words[w..].join(" "));
            split_rest(&fields[i + 1..], &mut out);
            return out;
        }
    }
    match fields.as_slice() {
        [] => {}
        [event] => out.event = non_empty(event),
        [event, station] => {
            out.event = non_empty(event);
            out.station = non_empty(station);
        }
        [event, station, component] => {
            out.event = non_empty(event);
            out.station = non_empty(station);
            out.component = non_empty(component);
        }
        [event, date, rest @ ..] => {
            out.event = non_empty(event);
            out.date = non_empty(date);
            split_rest(rest, &mut out);
        }
    }
    out
}

/// Strip a time unit glued to a number (`.0100SEC`, `0.01s`).
fn strip_seconds(token: &str) -> &str {
    token
        .strip_suffix("SEC")
        .or_else(|| token.strip_suffix('S'))
        .unwrap_or(token)
}

fn parse_npts(token: &str) -> Option<usize> {
    let t = token.strip_prefix('+').unwrap_or(token);
    let t = t.strip_suffix('.').unwrap_or(t);
    if t.is_empty() || !t.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    t.parse().ok()
}

fn parse_dt(token: &str) -> Option<f64> {
    parse_number(token)
        .ok()
        .or_else(|| parse_number(strip_seconds(token)).ok())
}

fn looks_numeric(token: &str) -> bool {
    token
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_digit() || matches!(c, '.' | '+' | '-'))
}

/// Parse line 4 into (NPTS, DT).
///
/// Accepts `NPTS=  3000, DT=   .0100 SEC` (anything may follow, e.g. filter poles), spaces around
/// `=`, a missing comma, lower case, and the numbers-first layout `3000   0.0100   NPTS, DT`.
pub(crate) fn parse_line4(
    path: &Path,
    line_no: usize,
    line: &str,
) -> Result<(usize, f64), RecordError> {
    let text = line.trim().to_string();
    let up = line.to_ascii_uppercase();
    let tokens: Vec<&str> = up
        .split(|c: char| c.is_whitespace() || matches!(c, ',' | '=' | ':' | ';'))
        .filter(|t| !t.is_empty())
        .collect();
    let kw_npts = tokens.iter().position(|t| *t == "NPTS");
    let kw_dt = tokens.iter().position(|t| *t == "DT");
    let after = |kw: Option<usize>| {
        kw.and_then(|i| tokens.get(i + 1))
            .copied()
            .filter(|t| looks_numeric(t))
    };
    let mut npts_tok = after(kw_npts);
    let mut dt_tok = after(kw_dt);

    // Numbers-first layout: `3000 0.0100 NPTS, DT` – leading numbers map to the keywords in order.
    let leading: Vec<&str> = tokens
        .iter()
        .take_while(|t| looks_numeric(t))
        .copied()
        .collect();
    if !leading.is_empty() && npts_tok.is_none() && dt_tok.is_none() {
        if let (Some(n), Some(d)) = (kw_npts, kw_dt) {
            let (ni, di) = if n < d { (0, 1) } else { (1, 0) };
            npts_tok = leading.get(ni).copied();
            dt_tok = leading.get(di).copied();
        }
    }

    let npts = npts_tok
        .and_then(parse_npts)
        .ok_or_else(|| RecordError::InvalidNpts {
            path: path.to_path_buf(),
            line: line_no,
            text: text.clone(),
        })?;
    if npts == 0 {
        return Err(RecordError::ZeroNpts {
            path: path.to_path_buf(),
            line: line_no,
            text,
        });
    }
    let dt = dt_tok
        .and_then(parse_dt)
        .ok_or_else(|| RecordError::InvalidDt {
            path: path.to_path_buf(),
            line: line_no,
            text: text.clone(),
        })?;
    if dt <= 0.0 {
        return Err(RecordError::NonPositiveDt {
            path: path.to_path_buf(),
            line: line_no,
            value: dt,
        });
    }
    Ok((npts, dt))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line2_layouts() {
        let l = parse_line2("Northridge-01, 1/17/1994, LA - Saturn St, 20");
        assert_eq!(l.event.as_deref(), Some("Northridge-01"));
        assert_eq!(l.date.as_deref(), Some("1/17/1994"));
        assert_eq!(l.station.as_deref(), Some("LA - Saturn St"));
        assert_eq!(l.component.as_deref(), Some("20"));

        let l = parse_line2("CHI-CHI 09/20/99, NST, N (CWB)");
        assert_eq!(l.event.as_deref(), Some("CHI-CHI"));
        assert_eq!(l.date.as_deref(), Some("09/20/99"));
        assert_eq!(l.station.as_deref(), Some("NST"));
        assert_eq!(l.component.as_deref(), Some("N (CWB)"));

        let l = parse_line2("IMPERIAL VALLEY 10/15/79 2316, EL CENTRO ARRAY #6, 230");
        assert_eq!(l.event.as_deref(), Some("IMPERIAL VALLEY"));
        assert_eq!(l.date.as_deref(), Some("10/15/79 2316"));
        assert_eq!(l.station.as_deref(), Some("EL CENTRO ARRAY #6"));
        assert_eq!(l.component.as_deref(), Some("230"));

        let l = parse_line2("Chi-Chi, Taiwan, 9/20/1999, Sta, A, B, N");
        assert_eq!(l.event.as_deref(), Some("Chi-Chi, Taiwan"));
        assert_eq!(l.station.as_deref(), Some("Sta, A, B"));
        assert_eq!(l.component.as_deref(), Some("N"));

        assert_eq!(parse_line2(""), Line2::default());
        assert_eq!(parse_line2(",,,").event, None);
    }

    #[test]
    fn line4_layouts() {
        let p = Path::new("x.AT2");
        let ok = |s: &str| parse_line4(p, 4, s).ok();
        assert_eq!(ok("NPTS=  3000, DT=   .0100 SEC"), Some((3000, 0.01)));
        assert_eq!(
            ok("NPTS=   3159, DT=   .0100 SEC,   0 POLE @    30.00000 HZ,  -5 POLE @      .12000"),
            Some((3159, 0.01))
        );
        assert_eq!(ok("NPTS =   7500 , DT =   .020 SEC ,"), Some((7500, 0.02)));
        assert_eq!(ok("3000   0.0100   NPTS, DT"), Some((3000, 0.01)));
        assert_eq!(ok("0.0100 3000 DT, NPTS"), Some((3000, 0.01)));
        assert_eq!(ok("NPTS= 3000 DT= .01"), Some((3000, 0.01)));
        assert_eq!(ok("npts=3000, dt=.005sec"), Some((3000, 0.005)));
    }
}
