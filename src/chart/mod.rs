//! The chart primitives the command draws with: line charts (axes, ticks,
//! curves, markers, legend), geometry drawings in mm, and the soft fingertip
//! in contact, written to memory as SVG; and that SVG as PNG, with the
//! font the project carries.
//!
//! What is drawn (the paper's figures, the atlas, the gripper) lives with
//! its subject; this module knows nothing of scenes or simulations.

mod canvas;
mod drawing;
mod fingertip;
mod line;
mod png;

pub use canvas::{HEIGHT, PlotError, WIDTH, draw_err};
pub use drawing::{Drawing, Shape, drawing_svg};
pub use fingertip::{RADIAL, SHEAR, WEIGHT, fingertip_shapes, nice_scale, pt};
pub use line::{
    Curve, LineChart, Markers, PALETTE, line_chart_svg, padded, stacked_charts_svg, tick_formatter,
};
pub use png::svg_to_png;
