//! Reading SimplusGT's JSON values the way its MATLAB decoder does: a
//! one-element list may be written as the object itself (`"NetworkLine":
//! {...}`), numbers may be the strings `"NaN"`, `"Inf"`, `"-Inf"`, bus
//! numbers are whole numbers >= 1. Every failure names the item
//! (`Bus[2].Voltage`).

use super::error::SimplusProblem as S;
use crate::model::error::ModelError;
use serde_json::{Map, Value};

/// A refusal at `item`.
pub fn refuse(item: impl Into<String>, problem: S) -> ModelError {
    ModelError::Simplus { item: item.into(), problem }
}

/// The entries of a list key: a list of objects, one object, or nothing
/// (missing, `null` or `[]`).
pub fn entries<'a>(v: &'a Value, key: &str) -> Result<Vec<&'a Map<String, Value>>, ModelError> {
    let bad = || refuse(key, S::Expected { expected: "a list of objects" });
    match v.get(key) {
        None | Some(Value::Null) => Ok(vec![]),
        Some(Value::Object(o)) => Ok(vec![o]),
        Some(Value::Array(a)) => a.iter().map(|e| e.as_object().ok_or_else(bad)).collect(),
        Some(_) => Err(bad()),
    }
}

/// A number, `"NaN"`, `"Inf"` or `"-Inf"` (MATLAB's JSON for non-finite
/// values); `None` when the key is missing.
pub fn number_opt(o: &Map<String, Value>, key: &str, item: &str) -> Result<Option<f64>, ModelError> {
    let bad = || refuse(format!("{item}.{key}"), S::Expected { expected: "a number" });
    match o.get(key) {
        None => Ok(None),
        Some(Value::Number(n)) => n.as_f64().map(Some).ok_or_else(bad),
        Some(Value::String(s)) => match s.trim().to_ascii_lowercase().as_str() {
            "nan" => Ok(Some(f64::NAN)),
            "inf" | "+inf" => Ok(Some(f64::INFINITY)),
            "-inf" => Ok(Some(f64::NEG_INFINITY)),
            _ => Err(bad()),
        },
        Some(_) => Err(bad()),
    }
}

/// A number that must be present.
pub fn number(o: &Map<String, Value>, key: &str, item: &str) -> Result<f64, ModelError> {
    number_opt(o, key, item)?.ok_or_else(|| refuse(format!("{item}.{key}"), S::Expected { expected: "a number" }))
}

/// A number that must be present, 0 when missing (`PLi`, `QLi`, `wC`, `G`).
pub fn number_or(o: &Map<String, Value>, key: &str, item: &str, default: f64) -> Result<f64, ModelError> {
    Ok(number_opt(o, key, item)?.unwrap_or(default))
}

/// A bus number: a whole number from 1 (to 1e6).
pub fn bus_number(o: &Map<String, Value>, key: &str, item: &str) -> Result<u32, ModelError> {
    let v = number(o, key, item)?;
    if v.is_finite() && v.fract() == 0.0 && (1.0..=1e6).contains(&v) {
        Ok(v as u32)
    } else {
        Err(refuse(format!("{item}.{key}"), S::BusNumber))
    }
}
