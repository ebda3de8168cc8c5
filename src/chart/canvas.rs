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

/// Closes the SVG document that plotters wrote into `buf` with `overlay`
/// inside it: the elements drawn by hand with sub-pixel coordinates, which
/// must come after plotters' own so that they are drawn over them.
pub(crate) fn close_with_overlay(mut buf: String, overlay: &str) -> String {
    let end = buf.rfind("</svg>").unwrap_or(buf.len());
    buf.truncate(end);
    buf.push_str(overlay);
    buf.push_str("</svg>\n");
    buf
}

/// The points of `p` whose coordinates are both finite: a NaN or an
/// infinity would poison the axis range of the whole chart.
pub(crate) fn finite_points(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    p.iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}
