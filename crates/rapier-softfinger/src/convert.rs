//! Conversions between the engine's `Real` and the model's `f64`.

use crate::rapier::math::{Real, Vector};
use softgrasp_model::Vec2;

/// `Real` to `f64` (exact).
#[allow(clippy::useless_conversion)]
pub(crate) fn f(x: Real) -> f64 {
    x.into()
}

/// `f64` to `Real` (rounds in the f32 build).
#[allow(clippy::unnecessary_cast)]
pub(crate) fn r(x: f64) -> Real {
    x as Real
}

/// An engine vector as a model vector.
pub(crate) fn v64(v: Vector) -> Vec2 {
    Vec2::new(f(v.x), f(v.y))
}

/// A model vector as an engine vector.
pub(crate) fn vr(v: Vec2) -> Vector {
    Vector::new(r(v.x), r(v.y))
}
