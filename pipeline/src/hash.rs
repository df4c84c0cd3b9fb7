//! Stable content hashes for cache keys.
//!
//! A key is the SHA-256 of a canonical JSON document: `serde_json::Value` objects are ordered
//! maps, so field order never matters, and floats are printed by their shortest round-trip
//! form, so equal parameters always hash equally. Keys never include paths or times.
use sha2::{Digest, Sha256};

/// SHA-256 of `bytes` as lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex::encode(Sha256::digest(bytes))
}

/// Key of a stage or a unit of stage work: hash of name, version, parameters and upstream keys.
pub fn stage_key(name: &str, version: u32, params: &serde_json::Value, upstream: &[&str]) -> String {
    let doc = serde_json::json!({
        "stage": name,
        "version": version,
        "params": params,
        "upstream": upstream,
    });
    // A Value always serialises; the fallback keeps this function total.
    let text = serde_json::to_string(&doc).unwrap_or_default();
    sha256_hex(text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_ignores_field_order_and_changes_with_any_part() {
        let a = serde_json::json!({"x": 1.0, "y": [0.05]});
        let b: serde_json::Value = serde_json::from_str(r#"{"y":[0.05],"x":1.0}"#).unwrap();
        assert_eq!(stage_key("ims", 1, &a, &["k"]), stage_key("ims", 1, &b, &["k"]));
        assert_ne!(stage_key("ims", 1, &a, &["k"]), stage_key("ims", 2, &a, &["k"]));
        assert_ne!(stage_key("ims", 1, &a, &["k"]), stage_key("ims", 1, &a, &["j"]));
        assert_ne!(stage_key("ims", 1, &a, &["k"]), stage_key("spectra", 1, &a, &["k"]));
        // known SHA-256 test vector (FIPS 180-2, "abc")
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
