//! The world's scalars and the command's numbers: Rapier works in metres
//! with `Real` (f32, or f64 with the plugin's `f64` feature), the model and
//! every output in mm and `f64`.

use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::Vec2;

/// A world scalar as `f64`.
#[allow(clippy::unnecessary_cast, clippy::useless_conversion)]
#[must_use]
pub fn f(x: Real) -> f64 {
    x as f64
}

/// An `f64` as a world scalar.
#[allow(clippy::unnecessary_cast)]
#[must_use]
pub fn real(x: f64) -> Real {
    x as Real
}

/// A world point \[m\] in mm.
#[must_use]
pub fn vec2_mm(v: Vector) -> Vec2 {
    Vec2::new(f(v.x) * 1000.0, f(v.y) * 1000.0)
}
