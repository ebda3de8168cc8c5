//! `START:STOP:STEP` ranges of θ in degrees.

use softgrasp_model::InputError;
use softgrasp_model::error::show;

/// The most rows a sweep may ask for.
pub const MAX_ROWS: usize = 100_000;

/// An inclusive range of θ \[deg\] (or of a length \[mm\], for options
/// whose name ends in `-mm`) with a positive step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThetaRange {
    /// First θ \[deg\].
    pub start: f64,
    /// Last θ \[deg\], reached if it lies on the grid (to 1e-9 of a step).
    pub stop: f64,
    /// Step \[deg\], > 0.
    pub step: f64,
}

impl ThetaRange {
    /// Parses `START:STOP:STEP` (degrees) for the option `flag`.
    pub fn parse(flag: &str, text: &str) -> Result<Self, InputError> {
        let bad = |why: &str| InputError::new(flag, text, why.to_string());
        // The same grid serves --theta-deg and the atlas' --h-mm, --l-mm.
        let unit = if flag.ends_with("-mm") {
            "mm"
        } else {
            "degrees"
        };
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 {
            return Err(bad(&format!(
                "must be START:STOP:STEP in {unit}, e.g. -2:2:0.1"
            )));
        }
        let mut v = [0.0; 3];
        for (k, p) in parts.iter().enumerate() {
            v[k] = p
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    bad(&format!(
                        "'{}' is not a finite number; the form is START:STOP:STEP in {unit}",
                        p.trim()
                    ))
                })?;
        }
        let [start, stop, step] = v;
        if step <= 0.0 {
            return Err(bad("STEP must be > 0"));
        }
        if stop < start {
            return Err(bad("STOP must not be below START"));
        }
        let r = ThetaRange { start, stop, step };
        let n = r.count_f64();
        if n > MAX_ROWS as f64 {
            return Err(bad(&if n.is_finite() {
                format!(
                    "asks for {} rows; at most {MAX_ROWS} are allowed",
                    show(n.floor())
                )
            } else {
                format!("asks for more than {MAX_ROWS} rows")
            }));
        }
        Ok(r)
    }

    fn count_f64(&self) -> f64 {
        ((self.stop - self.start) / self.step + 1e-9).floor() + 1.0
    }

    /// The grid values \[deg\].
    #[must_use]
    pub fn values(&self) -> Vec<f64> {
        let n = self.count_f64() as usize;
        (0..n).map(|k| self.start + self.step * k as f64).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_an_inclusive_grid() {
        let r = ThetaRange::parse("--theta-deg", "-2:2:0.5").unwrap();
        assert_eq!(
            r.values(),
            vec![-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]
        );
        assert_eq!(
            ThetaRange::parse("--theta-deg", "0:0.3:0.1")
                .unwrap()
                .values()
                .len(),
            4
        );
    }

    #[test]
    fn rejects_bad_steps_and_huge_requests() {
        for t in [
            "0:1:0",
            "0:1:-1",
            "1:0:0.1",
            "0:1e6:0.001",
            "a:1:1",
            "0:1",
            "0:inf:1",
            "NaN:1:1",
        ] {
            let e = ThetaRange::parse("--theta-deg", t).unwrap_err();
            assert_eq!(e.field, "--theta-deg", "{t}");
        }
    }
}
