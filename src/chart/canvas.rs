//! The SVG canvas every chart draws on: its size, the one error drawing can
//! give, and the rule that only finite points are drawn.
//!
//! Text is written as SVG `<text>` elements, so no font is needed to make a
//! figure.

use softgrasp_model::InputError;

/// Width of every figure \[px\].
pub const WIDTH: u32 = 800;
/// Height of a line chart \[px\].
pub const HEIGHT: u32 = 520;

/// A plotting failure (the SVG backend writes to memory, so this is rare).
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Bad input.
    #[error("{0}")]
    Input(#[from] InputError),
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Draw(String),
}

/// Wraps a drawing backend error.
pub fn draw_err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}

/// The points of `p` whose coordinates are both finite: a NaN or an
/// infinity would poison the axis range of the whole chart.
pub(crate) fn finite_points(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    p.iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}
