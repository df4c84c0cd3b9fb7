//! `rockfrag --version`: the program version and what the cache keys are made of.
//!
//! A stage's cache key is `SHA-256(stage name, code version, parameters, upstream keys)`
//! (see [`crate::stages`]); the code version of every stage is listed so that two builds can be
//! compared (same versions + same study + same inputs = the same keys and the same tables).

/// The long `--version` text: the package version, then one line per stage of
/// [`crate::stages::GRAPH`] with its code version, then the SHA-256 of the pulse-like catalogue
/// the records stage matches against (a records-stage parameter).
pub fn long_version() -> String {
    let mut text = format!("{}\nstage code versions (inputs of the cache keys):\n", env!("CARGO_PKG_VERSION"));
    for stage in crate::stages::GRAPH {
        text.push_str(&format!("  {:<16} {}\n", stage.name(), stage.version()));
    }
    text.push_str(&format!("pulse-like catalogue sha256: {}", crate::plan::catalogue_sha256()));
    text
}
