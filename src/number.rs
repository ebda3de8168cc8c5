//! Number formatting for tables: nothing non-finite ever reaches the output.

/// A finite number as the shortest text that reads back to the same `f64`;
/// an empty cell for `None` or a non-finite value.
#[must_use]
pub fn cell(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => {
            if v != 0.0 && !(1e-4..1e15).contains(&v.abs()) {
                format!("{v:e}")
            } else {
                format!("{v}")
            }
        }
        _ => String::new(),
    }
}

/// A finite number for JSON; `null` for `None` or a non-finite value.
#[must_use]
pub fn json(x: Option<f64>) -> serde_json::Value {
    match x {
        Some(v) if v.is_finite() => serde_json::Value::from(v),
        _ => serde_json::Value::Null,
    }
}

/// `x` with `digits` significant digits, for text meant to be read.
#[must_use]
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return "undefined".to_string();
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-4..=6).contains(&mag) {
        return format!("{:.*e}", digits.saturating_sub(1), x);
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    format!("{x:.decimals$}")
}
