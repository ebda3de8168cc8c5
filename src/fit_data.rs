//! The measured forces that `softgrasp fit` reads: a CSV file with the
//! header `delta_r,phi_deg,delta_phi_deg,F_r,F_phi` (mm, deg, deg, N, N),
//! in any column order; blank lines and lines starting with `#` are
//! skipped.

use softgrasp_model::InputError;
use softgrasp_model::fit::Sample;
use std::path::Path;

/// The columns of a fit data file.
pub const FIT_COLUMNS: [&str; 5] = ["delta_r", "phi_deg", "delta_phi_deg", "F_r", "F_phi"];

/// Reads the samples of `softgrasp fit --data`.
pub fn read_samples(path: &Path) -> Result<Vec<Sample>, InputError> {
    read_samples_with_lines(path).map(|(s, _)| s)
}

/// [`read_samples`], with the file line (from 1) of each sample.
pub fn read_samples_with_lines(path: &Path) -> Result<(Vec<Sample>, Vec<usize>), InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new("--data", path.display(), format!("cannot be read: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or_else(|| {
        InputError::new(
            "--data",
            path.display(),
            format!("is empty; it needs the header {}", FIT_COLUMNS.join(",")),
        )
    })?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut index = [0usize; 5];
    for (k, want) in FIT_COLUMNS.iter().enumerate() {
        index[k] = names.iter().position(|n| n == want).ok_or_else(|| {
            InputError::new(
                "--data",
                path.display(),
                format!(
                    "has no column '{want}'; the header must name {}",
                    FIT_COLUMNS.join(",")
                ),
            )
        })?;
    }
    let mut samples = Vec::new();
    let mut at = Vec::new();
    for (lineno, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let mut v = [0.0; 5];
        for (k, &col) in index.iter().enumerate() {
            let raw = cells.get(col).copied().unwrap_or("");
            v[k] = raw
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    InputError::new(
                        format!("--data line {}, column {}", lineno + 1, FIT_COLUMNS[k]),
                        if raw.is_empty() { "(empty)" } else { raw },
                        "must be a finite number",
                    )
                })?;
        }
        samples.push(Sample {
            delta_r: v[0],
            phi: v[1].to_radians(),
            delta_phi: v[2].to_radians(),
            f_r: v[3],
            f_phi: v[4],
        });
        at.push(lineno + 1);
    }
    Ok((samples, at))
}
