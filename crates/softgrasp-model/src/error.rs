//! The one error type for bad input: which field, what value, what is allowed.

use thiserror::Error;

/// Bad input to the model: a field, the value it had and what is allowed.
///
/// Displays as one line, e.g.
/// `contacts[1].phi0_deg = 190: must be in (0, 180)`.
///
/// When there is no single value to show (a missing field, a parse error),
/// `value` is empty and the line reads `field: allowed`.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("{}", self.line())]
pub struct InputError {
    /// Path of the offending field, e.g. `contacts[1].phi0_deg`.
    pub field: String,
    /// The value as the user gave it (or as the model computed it).
    pub value: String,
    /// What is allowed, or why the value does not work.
    pub allowed: String,
}

impl InputError {
    /// A new error for `field` with `value` and what is `allowed`. Control
    /// characters (a newline in a JSON key or a file name) are escaped, so
    /// that the message stays one line.
    #[must_use]
    pub fn new(field: impl Into<String>, value: impl ToString, allowed: impl Into<String>) -> Self {
        Self {
            field: printable(field.into()),
            value: printable(value.to_string()),
            allowed: printable(allowed.into()),
        }
    }

    /// The one-line message.
    #[must_use]
    pub fn line(&self) -> String {
        let line = match (self.field.is_empty(), self.value.is_empty()) {
            (true, _) => self.allowed.clone(),
            (false, true) => format!("{}: {}", self.field, self.allowed),
            (false, false) => format!("{} = {}: {}", self.field, self.value, self.allowed),
        };
        printable(line)
    }

    /// The same error with its field placed under `prefix`
    /// (`"contacts[1]"` + `"phi0_deg"` gives `"contacts[1].phi0_deg"`).
    #[must_use]
    pub fn within(mut self, prefix: &str) -> Self {
        if prefix.is_empty() {
            return self;
        }
        self.field = if self.field.is_empty() {
            prefix.to_string()
        } else if self.field.starts_with('[') {
            format!("{prefix}{}", self.field)
        } else {
            format!("{prefix}.{}", self.field)
        };
        self
    }
}

/// `s` with its control characters escaped (`\n` for a newline), so that
/// it prints on one line.
fn printable(s: String) -> String {
    if s.chars().any(char::is_control) {
        s.chars()
            .map(|c| {
                if c.is_control() {
                    c.escape_default().to_string()
                } else {
                    c.to_string()
                }
            })
            .collect()
    } else {
        s
    }
}

/// Formats a number for an error message: short, and exact enough to find it
/// in the input again.
#[must_use]
pub fn show(x: f64) -> String {
    if x.is_finite() {
        let s = format!("{x}");
        if s.len() > 12 { format!("{x:.6e}") } else { s }
    } else {
        format!("{x}")
    }
}

/// Formats a number so that typing it back gives the same `f64`: the
/// shorter of the shortest round-trip decimal and scientific forms
/// (`38.470588235294116`, `1e-7`). For numbers a message offers as the
/// allowed value.
#[must_use]
pub fn show_exact(x: f64) -> String {
    let plain = format!("{x}");
    let sci = format!("{x:e}");
    if sci.len() < plain.len() { sci } else { plain }
}

/// `Ok(x)` if `x` is finite and strictly positive.
pub(crate) fn positive(field: &str, x: f64) -> Result<f64, InputError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(InputError::new(
            field,
            show(x),
            "must be a finite number > 0",
        ))
    }
}

/// `Ok(x)` if `x` is finite.
pub(crate) fn finite(field: &str, x: f64) -> Result<f64, InputError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(InputError::new(field, show(x), "must be a finite number"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn displays_field_value_and_rule_on_one_line() {
        let e = InputError::new("phi0_deg", 190, "must be in (0, 180)").within("contacts[1]");
        assert_eq!(
            e.to_string(),
            "contacts[1].phi0_deg = 190: must be in (0, 180)"
        );
    }

    #[test]
    fn show_exact_round_trips() {
        for x in [
            38.470588235294116,
            1e-7,
            2.5e300,
            -0.1,
            153.43494882292202,
            0.0,
        ] {
            let s = show_exact(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
        }
        // show() cuts long numbers to seven digits, which do not read back.
        assert_ne!(
            show(38.470588235294116).parse::<f64>().unwrap(),
            38.470588235294116
        );
        assert_eq!(show_exact(100.0), "100");
    }

    #[test]
    fn escapes_control_characters_to_stay_on_one_line() {
        let e = InputError::new("a\nb", "x\ry", "z\u{7}").within("contacts[0]");
        assert_eq!(e.to_string(), "contacts[0].a\\nb = x\\ry: z\\u{7}");
        assert!(e.to_string().starts_with(&e.field));
    }
}
