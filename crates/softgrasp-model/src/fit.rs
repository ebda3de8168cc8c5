//! Appendix B: least-squares fit of the stiffness coefficients k_r and k_φ
//! of (13)–(14) from measured forces.
//!
//! Both laws are linear in their coefficient, F_r = k_r x_r with x_r = π δ_r²
//! and F_φ = k_φ x_φ with x_φ = (2/3) π r³ δ_φ / (φ (π − φ) (r − δ_r)), so
//! each fit is a least-squares line through the origin: k = Σ x F / Σ x².

use crate::error::{InputError, positive, show};
use crate::fingertip::Fingertip;
use crate::plausibility::{Warning, stiffness_warning};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One measurement: a deformation state and the forces measured there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// δ_r \[mm\].
    pub delta_r: f64,
    /// φ \[rad\].
    pub phi: f64,
    /// δ_φ \[rad\].
    pub delta_phi: f64,
    /// Measured F_r \[N\].
    pub f_r: f64,
    /// Measured F_φ \[N\].
    pub f_phi: f64,
}

/// The fitted coefficient of one law with its goodness of fit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineFit {
    /// The coefficient \[N/mm²\].
    pub k: f64,
    /// Root-mean-square residual \[N\].
    pub rms: f64,
    /// Coefficient of determination, 1 − SS_res / SS_tot with SS_tot about
    /// the mean force (can be negative for a poor fit through the origin).
    pub r2: f64,
    /// Standard error of `k` \[N/mm²\]: √(s² (AᵀA)⁻¹) with the residual
    /// variance s² = SS_res / (n − 1) (one coefficient per line) and
    /// AᵀA = Σ x² for the line through the origin.
    pub std_error: f64,
}

/// The result of the Appendix B fit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StiffnessFit {
    /// k_r of (13).
    pub radial: LineFit,
    /// k_φ of (14).
    pub shear: LineFit,
    /// Number of samples used.
    pub samples: usize,
}

/// The parameters of the fit, k_r and k_φ: no fewer samples are allowed.
pub const PARAMETERS: usize = 2;

impl StiffnessFit {
    /// Warnings for coefficients out of any soft material's range
    /// ([`PLAUSIBLE_STIFFNESS`](crate::plausibility::PLAUSIBLE_STIFFNESS)),
    /// e.g. data in metres instead of mm.
    #[must_use]
    pub fn warnings(&self) -> Vec<Warning> {
        [("k_r", self.radial.k), ("k_phi", self.shear.k)]
            .into_iter()
            .filter_map(|(f, k)| stiffness_warning(f, k))
            .collect()
    }

    /// The fitted fingertip of radius `radius` \[mm\].
    #[must_use]
    pub fn fingertip(&self, radius: f64) -> Fingertip {
        Fingertip {
            radius,
            k_r: self.radial.k,
            k_phi: self.shear.k,
        }
    }
}

fn line_fit(xy: &[(f64, f64)], what: &str) -> Result<LineFit, InputError> {
    let sxx: f64 = xy.iter().map(|(x, _)| x * x).sum();
    let sxy: f64 = xy.iter().map(|(x, y)| x * y).sum();
    if sxx == 0.0 {
        return Err(InputError::new(
            what,
            "",
            "the samples carry no information: every regressor is zero",
        ));
    }
    let overflow = || {
        InputError::new(
            what,
            "",
            "the fit overflows f64: the samples' deformations or forces are too large",
        )
    };
    if !(sxx.is_finite() && sxy.is_finite()) {
        return Err(overflow());
    }
    let k = sxy / sxx;
    let n = xy.len() as f64;
    let mean = xy.iter().map(|(_, y)| y).sum::<f64>() / n;
    let ss_res: f64 = xy.iter().map(|(x, y)| (y - k * x).powi(2)).sum();
    let ss_tot: f64 = xy.iter().map(|(_, y)| (y - mean).powi(2)).sum();
    let r2 = if ss_tot > 0.0 {
        1.0 - ss_res / ss_tot
    } else if ss_res == 0.0 {
        1.0
    } else {
        0.0
    };
    // n ≥ PARAMETERS ≥ 2 by the caller's check, so n − 1 ≥ 1.
    let dof = (n - 1.0).max(1.0);
    let fit = LineFit {
        k,
        rms: (ss_res / n).sqrt(),
        r2,
        std_error: (ss_res / dof / sxx).sqrt(),
    };
    if fit.k.is_finite() && fit.rms.is_finite() && fit.r2.is_finite() && fit.std_error.is_finite() {
        Ok(fit)
    } else {
        Err(overflow())
    }
}

/// Fits k_r and k_φ to `samples` for a fingertip of radius `radius` \[mm\].
///
/// The radius has no default: (14) scales with r³, so a wrong radius moves
/// k_φ without spoiling the fit's R². Each sample must have 0 < δ_r < r,
/// 0 < φ < π and −π < δ_φ < π; errors name the sample. A fit whose sums
/// overflow `f64` is an error too, and so are fewer samples than the
/// [`PARAMETERS`] (one sample fits any coefficient, with no residual to
/// judge it by). Coefficients out of a soft material's range are
/// [`StiffnessFit::warnings`], not errors.
pub fn fit_stiffness(samples: &[Sample], radius: f64) -> Result<StiffnessFit, InputError> {
    positive("radius", radius)?;
    if samples.is_empty() {
        return Err(InputError::new("data", "", "holds no samples"));
    }
    let shape = Fingertip {
        radius,
        k_r: 1.0,
        k_phi: 1.0,
    };
    let mut radial = Vec::with_capacity(samples.len());
    let mut shear = Vec::with_capacity(samples.len());
    for (i, s) in samples.iter().enumerate() {
        let at = |f: &str| format!("data[{i}].{f}");
        for (name, v) in [
            ("delta_r", s.delta_r),
            ("phi", s.phi),
            ("delta_phi", s.delta_phi),
            ("F_r", s.f_r),
            ("F_phi", s.f_phi),
        ] {
            if !v.is_finite() {
                return Err(InputError::new(
                    at(name),
                    show(v),
                    "must be a finite number",
                ));
            }
        }
        if !(s.delta_r > 0.0 && s.delta_r < radius) {
            return Err(InputError::new(
                at("delta_r"),
                show(s.delta_r),
                format!("must be in (0, {}) mm", show(radius)),
            ));
        }
        if !(s.phi > 0.0 && s.phi < PI) {
            return Err(InputError::new(
                at("phi"),
                show(s.phi.to_degrees()),
                "must be in (0, 180) deg",
            ));
        }
        if s.delta_phi.abs() >= PI {
            return Err(InputError::new(
                at("delta_phi"),
                show(s.delta_phi.to_degrees()),
                "must be in (-180, 180) deg",
            ));
        }
        radial.push((PI * s.delta_r * s.delta_r, s.f_r));
        // x_φ is (14) with k_φ = 1; the domain was checked above.
        let x = shape
            .shear_force(s.delta_r, s.phi, s.delta_phi)
            .unwrap_or(0.0);
        shear.push((x, s.f_phi));
    }
    let fit = StiffnessFit {
        radial: line_fit(&radial, "k_r")?,
        shear: line_fit(&shear, "k_phi")?,
        samples: samples.len(),
    };
    // After the per-sample checks and the lines, so that a bad sample or a
    // regressor without information is reported as such first.
    if samples.len() < PARAMETERS {
        return Err(InputError::new(
            "data",
            format!("{} sample", samples.len()),
            format!(
                "needs at least {PARAMETERS} samples (k_r and k_phi): one sample fits any \
                 coefficient exactly and leaves no residual to judge it by"
            ),
        ));
    }
    Ok(fit)
}
