//! SVG to PNG with resvg, using DejaVu Sans from `assets/fonts` (its
//! license beside it), built into the binary so that a machine without any
//! font installed renders the same picture.

use super::canvas::PlotError;
use resvg::{tiny_skia, usvg};
use std::sync::Arc;

/// DejaVu Sans (Bitstream Vera license, `assets/fonts/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Pixels of the PNG per SVG pixel: 2, for screens and print.
pub const PNG_SCALE: u32 = 2;

/// Renders an SVG document to PNG bytes at [`PNG_SCALE`] pixels per SVG
/// pixel; every font family the SVG names is drawn in DejaVu Sans.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, PlotError> {
    let mut db = usvg::fontdb::Database::new();
    db.load_font_data(FONT.to_vec());
    let family = "DejaVu Sans";
    db.set_sans_serif_family(family);
    db.set_serif_family(family);
    db.set_monospace_family(family);
    let options = usvg::Options {
        font_family: family.to_string(),
        fontdb: Arc::new(db),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options)
        .map_err(|e| PlotError::Draw(format!("SVG to PNG: {e}")))?;
    let size = tree.size().to_int_size();
    let s = PNG_SCALE as f32;
    let mut pixmap = tiny_skia::Pixmap::new(size.width() * PNG_SCALE, size.height() * PNG_SCALE)
        .ok_or_else(|| PlotError::Draw("SVG to PNG: empty image".into()))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(s, s),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PlotError::Draw(format!("PNG encoding: {e}")))
}
