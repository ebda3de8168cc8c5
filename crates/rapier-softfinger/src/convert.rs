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

/// A length the user wrote, as `f64`: in the `f32` build, the shortest
/// decimal that rounds to `x` (`0.01` for the `f32` nearest 0.01, not
/// 0.0099999998), which is the number written in the source or the scene
/// file whenever that has at most the `f32`'s nine significant digits; in
/// the `f64` build, `x` itself. The fingertip's radius is read from its ball
/// so: the force law then sees the radius the user gave, not its rounding
/// to `f32`, and a world built in either precision has the same fingertip.
#[allow(clippy::unnecessary_cast)]
pub(crate) fn written(x: Real) -> f64 {
    #[cfg(feature = "f64")]
    return x as f64;
    #[cfg(not(feature = "f64"))]
    {
        // `Display` of an `f32` is its shortest round-trip decimal.
        let mut buf = [0u8; 64];
        let mut w = std::io::Cursor::new(&mut buf[..]);
        use std::io::Write;
        match write!(w, "{x}") {
            Ok(()) => {
                let n = w.position() as usize;
                std::str::from_utf8(&buf[..n])
                    .ok()
                    .and_then(|s| s.parse::<f64>().ok())
                    .unwrap_or(f(x))
            }
            Err(_) => f(x),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[cfg(not(feature = "f64"))]
    fn a_written_length_is_the_decimal_that_rounds_to_the_f32() {
        assert_eq!(written(0.01), 0.01);
        assert_eq!(written(0.0125), 0.0125);
        assert_eq!(written(1e-7), 1e-7);
        // The shortest decimal rounds back to the same f32.
        for x in [0.01f32, 0.0073, 3.3e-3, 12.5, f32::MIN_POSITIVE, f32::MAX] {
            assert_eq!(written(x) as f32, x);
        }
    }

    #[test]
    #[cfg(feature = "f64")]
    fn a_written_length_is_the_f64_itself() {
        assert_eq!(written(0.1 + 0.2), 0.1 + 0.2);
    }
}
