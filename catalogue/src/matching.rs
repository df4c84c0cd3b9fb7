//! Matching record files to catalogue rows, and the horizontal/vertical classification.
use crate::{Catalogue, CatalogueEntry};
use rockfrag_records::Header;

/// How a record was tied to a catalogue row.
#[derive(Debug, Clone, PartialEq)]
pub enum MatchOutcome {
    /// The file name carries the RSN (`RSN1063_...`) and the catalogue has it.
    ByFileName(u32),
    /// Older distributions (`NST-N.AT2`): unique catalogue row with the header's station and year.
    ByHeader(u32),
    /// The file name's RSN is not a pulse-like record of the catalogue.
    NotCatalogued(u32),
    /// No RSN could be established; the reason says why.
    Unmatched(String),
}

impl MatchOutcome {
    /// The matched catalogue RSN, if any.
    pub fn rsn(&self) -> Option<u32> {
        match self {
            MatchOutcome::ByFileName(r) | MatchOutcome::ByHeader(r) | MatchOutcome::NotCatalogued(r) => Some(*r),
            MatchOutcome::Unmatched(_) => None,
        }
    }
}

/// Horizontal or vertical component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
pub enum Orientation {
    /// Horizontal component.
    Horizontal,
    /// Vertical component.
    Vertical,
}

impl Orientation {
    /// `H` or `V`.
    pub fn code(self) -> &'static str {
        match self {
            Orientation::Horizontal => "H",
            Orientation::Vertical => "V",
        }
    }
}

fn normalise(s: &str) -> String {
    s.chars().filter(|c| c.is_ascii_alphanumeric()).map(|c| c.to_ascii_uppercase()).collect()
}

/// Vertical when the header component (or, lacking it, the last `-`/`_` token of the record id)
/// is one of the vertical codes used by PEER: `UP`, `DWN`, `DOWN`, `V`, `VER`, `VERT`, `Z`
/// (a record id ending in `UP`, `DWN` or a digit followed by `V` is vertical as well).
pub fn orientation_of(component: Option<&str>, record_id: &str) -> Orientation {
    const VERTICAL: [&str; 7] = ["UP", "DWN", "DOWN", "V", "VER", "VERT", "Z"];
    if let Some(c) = component {
        let c = normalise(c);
        if !c.is_empty() {
            return if VERTICAL.contains(&c.as_str()) { Orientation::Vertical } else { Orientation::Horizontal };
        }
    }
    // No component in the header: the last `-`/`_`-separated token of the id (`TCU076-V`,
    // `RSN1063_NORTHR_RRS-UP`), an id ending in `UP`/`DWN` (`A-CASUP`), or a station code
    // ending in digits followed by `V` (NGA-West2 Chi-Chi aftershocks: `CHY024V` beside
    // `CHY024N`/`CHY024E`).
    let upper = record_id.to_ascii_uppercase();
    let last_token = upper.rsplit(['-', '_']).next().unwrap_or_default();
    let digit_then_v = upper
        .strip_suffix('V')
        .and_then(|rest| rest.chars().next_back())
        .is_some_and(|c| c.is_ascii_digit());
    if VERTICAL.contains(&last_token) || upper.ends_with("UP") || upper.ends_with("DWN") || digit_then_v {
        Orientation::Vertical
    } else {
        Orientation::Horizontal
    }
}

/// A four-digit year from a date written `1/17/1994`, `09/20/99` or `10/15/79 2316`.
fn year_of(date: &str) -> Option<i32> {
    let last = date.split_whitespace().next()?.rsplit('/').next()?;
    let y: i32 = last.parse().ok()?;
    Some(match last.len() {
        4 => y,
        2 if y >= 30 => 1900 + y,
        2 => 2000 + y,
        _ => return None,
    })
}

impl Catalogue {
    /// Tie a record to a catalogue row: by the RSN in its file name, else by the header's station
    /// and year (which must select exactly one row).
    pub fn match_record(&self, rsn_from_name: Option<u32>, header: Option<&Header>) -> MatchOutcome {
        if rsn_from_name.is_some() {
            return self.match_station(rsn_from_name, None, None);
        }
        let Some(header) = header else {
            return MatchOutcome::Unmatched("no RSN in the file name and no header".to_owned());
        };
        self.match_station(None, header.station.as_deref(), header.date.as_deref())
    }

    /// [`Catalogue::match_record`] from the two header fields it uses (station, date as written).
    pub fn match_station(&self, rsn_from_name: Option<u32>, station: Option<&str>, date: Option<&str>) -> MatchOutcome {
        if let Some(rsn) = rsn_from_name {
            return if self.get(rsn).is_some() {
                MatchOutcome::ByFileName(rsn)
            } else {
                MatchOutcome::NotCatalogued(rsn)
            };
        }
        let Some(station) = station else {
            return MatchOutcome::Unmatched("no RSN in the file name and no station in the header".to_owned());
        };
        let year = date.and_then(year_of);
        let station = normalise(station);
        let candidates: Vec<&CatalogueEntry> = self
            .entries()
            .filter(|e| normalise(&e.station) == station && year.is_none_or(|y| y == e.year))
            .collect();
        match candidates.as_slice() {
            [one] => MatchOutcome::ByHeader(one.rsn),
            [] => MatchOutcome::Unmatched(match year {
                Some(y) => format!("no catalogue row for station `{station}` in {y}"),
                None => format!("no catalogue row for station `{station}`"),
            }),
            many => MatchOutcome::Unmatched(format!(
                "station `{station}` matches {} catalogue rows (RSN {})",
                many.len(),
                many.iter().map(|e| e.rsn.to_string()).collect::<Vec<_>>().join(", ")
            )),
        }
    }
}
