//! Reading the CLI's input files (states, targets, configuration targets): bounded in
//! size, regular files only, and JSON without duplicate keys (a repeated key is a mistake
//! that serde_json would silently resolve by keeping the last value).

use std::collections::HashSet;
use std::path::Path;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

use crate::errors::Error;

/// Largest input JSON file read, bytes (64 MiB, as for model files).
pub const MAX_INPUT_BYTES: u64 = graspc_codegen::limits::MAX_FILE_BYTES;

/// Read and parse a JSON input file: a regular file of at most [`MAX_INPUT_BYTES`],
/// valid JSON, no object with a repeated key.
pub fn read_json(file: &Path) -> Result<serde_json::Value, Error> {
    let bad = |message: String| Error::InputFile {
        file: file.to_path_buf(),
        message,
    };
    let text =
        graspc_codegen::limits::read_bounded(file, MAX_INPUT_BYTES).map_err(|e| match e {
            graspc_codegen::ModelError::Io { source, .. } => bad(format!("cannot read: {source}")),
            graspc_codegen::ModelError::NotRegular { what, .. } => {
                bad(format!("{what}, not a regular file"))
            }
            graspc_codegen::ModelError::Limit { found, max, .. } => bad(format!(
                "the file has {found} bytes, more than the {max} accepted"
            )),
            other => bad(other.to_string()),
        })?;
    parse_json(&text, file)
}

/// Parse JSON text read from `file` (or given in memory under that label) by the rules
/// of [`read_json`]: valid JSON, no object with a repeated key.
pub fn parse_json(text: &str, file: &Path) -> Result<serde_json::Value, Error> {
    let located = |e: serde_json::Error| Error::InputFile {
        file: file.to_path_buf(),
        message: format!(
            "invalid JSON at line {}, column {}: {e}",
            e.line(),
            e.column()
        ),
    };
    parse_json_text(text).map_err(located)
}

/// Parse one JSON text as [`read_json`] does: valid JSON, no object with a repeated key
/// (for inputs that are not whole files, such as the lines of `sweep --cases`), with
/// serde_json's own error for the caller to place.
pub fn parse_json_text(text: &str) -> Result<serde_json::Value, serde_json::Error> {
    serde_json::from_str::<NoDuplicateKeys>(text)?;
    serde_json::from_str(text)
}

/// Deserializes any JSON value and fails on an object with a repeated key.
struct NoDuplicateKeys;

impl<'de> Deserialize<'de> for NoDuplicateKeys {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NoDupVisitor)
    }
}

struct NoDupVisitor;

impl<'de> Visitor<'de> for NoDupVisitor {
    type Value = NoDuplicateKeys;
    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_i64<E>(self, _: i64) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_u64<E>(self, _: u64) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_f64<E>(self, _: f64) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_str<E>(self, _: &str) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_unit<E>(self) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_none<E>(self) -> Result<Self::Value, E> {
        Ok(NoDuplicateKeys)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut a: A) -> Result<Self::Value, A::Error> {
        while a.next_element::<NoDuplicateKeys>()?.is_some() {}
        Ok(NoDuplicateKeys)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Self::Value, A::Error> {
        let mut seen = HashSet::new();
        while let Some(k) = a.next_key::<String>()? {
            if !seen.insert(k.clone()) {
                return Err(de::Error::custom(format!("duplicate key `{k}`")));
            }
            a.next_value::<NoDuplicateKeys>()?;
        }
        Ok(NoDuplicateKeys)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicate_keys_are_found_at_any_depth() {
        let ok = r#"{"a": [1, {"b": 2, "c": 3}], "d": null}"#;
        assert!(serde_json::from_str::<NoDuplicateKeys>(ok).is_ok());
        let top = r#"{"a": 1, "a": 2}"#;
        let e = serde_json::from_str::<NoDuplicateKeys>(top)
            .err()
            .map(|e| e.to_string());
        assert!(e.is_some_and(|m| m.contains("duplicate key `a`")));
        let nested = r#"{"s": {"q": [], "q": []}}"#;
        assert!(serde_json::from_str::<NoDuplicateKeys>(nested).is_err());
    }
}
