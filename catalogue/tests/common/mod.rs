//! Helpers shared by the catalogue tests: an RFC 4180 CSV reader written for the tests (so the
//! expected values do not come from the parser under test) and the data paths.
#![allow(dead_code)]
use std::collections::BTreeMap;
use std::path::PathBuf;

pub fn data_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/data"))
}

/// Rows of a CSV file as column → value maps (quoted fields with `""` escapes; no embedded
/// newlines, which the shipped files do not use).
pub fn read_csv(name: &str) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(data_dir().join(name)).unwrap();
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = split(lines.next().unwrap());
    lines
        .map(|l| {
            let f = split(l);
            assert_eq!(f.len(), header.len(), "{name}: row {l}");
            header.iter().cloned().zip(f).collect()
        })
        .collect()
}

fn split(line: &str) -> Vec<String> {
    let bytes: Vec<char> = line.trim_end_matches('\r').chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    loop {
        let mut field = String::new();
        if bytes.get(i) == Some(&'"') {
            i += 1;
            loop {
                match (bytes.get(i), bytes.get(i + 1)) {
                    (Some('"'), Some('"')) => {
                        field.push('"');
                        i += 2;
                    }
                    (Some('"'), _) => {
                        i += 1;
                        break;
                    }
                    (Some(c), _) => {
                        field.push(*c);
                        i += 1;
                    }
                    (None, _) => panic!("unterminated quote in {line}"),
                }
            }
        }
        while let Some(&c) = bytes.get(i) {
            if c == ',' {
                break;
            }
            field.push(c);
            i += 1;
        }
        out.push(field);
        if i >= bytes.len() {
            return out;
        }
        i += 1; // the comma
    }
}
