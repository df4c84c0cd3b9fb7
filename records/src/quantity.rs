//! The physical quantity of a record, and how it is recognised from the file name and line 3.
use std::path::Path;

/// Physical quantity stored in a PEER file, from its extension / line 3.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum Quantity {
    /// `.AT2`: acceleration, file unit g, stored in m/s².
    Acceleration,
    /// `.VT2`: velocity, file unit cm/s, stored in m/s.
    Velocity,
    /// `.DT2`: displacement, file unit cm, stored in m.
    Displacement,
}

impl Quantity {
    /// Quantity implied by a file name: extension `AT2`, `VT2` or `DT2` (case-insensitive), after
    /// removing one trailing `.gz`. `None` for any other name.
    ///
    /// ```
    /// # use rockfrag_records::Quantity;
    /// # use std::path::Path;
    /// assert_eq!(Quantity::from_path(Path::new("RSN1_X.at2.GZ")), Some(Quantity::Acceleration));
    /// assert_eq!(Quantity::from_path(Path::new("a.txt")), None);
    /// ```
    pub fn from_path(path: &Path) -> Option<Quantity> {
        let name = path.file_name()?.to_string_lossy().to_ascii_uppercase();
        let name = name.strip_suffix(".GZ").unwrap_or(&name);
        let (_, ext) = name.rsplit_once('.')?;
        match ext {
            "AT2" => Some(Quantity::Acceleration),
            "VT2" => Some(Quantity::Velocity),
            "DT2" => Some(Quantity::Displacement),
            _ => None,
        }
    }

    /// Quantity named on line 3 of a PEER header (`ACCELERATION ...`, `VELOCITY ...`,
    /// `DISPLACEMENT ...`, case-insensitive). `None` if none, or more than one, is named.
    pub fn from_header_line(line3: &str) -> Option<Quantity> {
        let up = line3.to_ascii_uppercase();
        let found: Vec<Quantity> = [
            ("ACCEL", Quantity::Acceleration),
            ("VELOC", Quantity::Velocity),
            ("DISPL", Quantity::Displacement),
        ]
        .into_iter()
        .filter(|(word, _)| up.contains(word))
        .map(|(_, q)| q)
        .collect();
        match found.as_slice() {
            [q] => Some(*q),
            _ => None,
        }
    }
}

/// Units written after `UNITS OF` on line 3 (upper-cased, trailing punctuation removed), if any.
pub(crate) fn stated_units(line3: &str) -> Option<String> {
    let up = line3.to_ascii_uppercase();
    let idx = up.find("UNITS OF")?;
    let rest = up[idx + "UNITS OF".len()..].trim_start();
    let word = rest.split_whitespace().next()?;
    let word = word.trim_end_matches(['.', ',', ';', ':', ')']);
    if word.is_empty() {
        None
    } else {
        Some(word.to_string())
    }
}

/// Whether `units` (as returned by [`stated_units`]) is the PEER unit of `quantity`.
pub(crate) fn units_match(quantity: Quantity, units: &str) -> bool {
    match quantity {
        Quantity::Acceleration => units == "G",
        Quantity::Velocity => matches!(units, "CM/S" | "CM/SEC" | "CM/SEC." | "CM/S."),
        Quantity::Displacement => units == "CM",
    }
}
