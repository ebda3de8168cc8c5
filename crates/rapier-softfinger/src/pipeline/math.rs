//! The plugin's own trigonometry: `libm`'s with `enhanced-determinism` (the
//! same bits on every platform, as Rapier's math then is), the platform's
//! otherwise, the short series that spare a call for small angles, and the
//! turn of a vector into and out of a frame.

use softgrasp_model::Vec2;

/// `v` of a frame whose rotation has (cos, sin) `rot`, in the outer frame.
#[inline(always)]
pub(super) fn rotate((c, s): (f64, f64), v: Vec2) -> Vec2 {
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// `v` of the outer frame in the frame whose rotation has (cos, sin) `rot`.
#[inline(always)]
pub(super) fn rotate_back((c, s): (f64, f64), v: Vec2) -> Vec2 {
    Vec2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
}

/// `atan2` (see the module docs for which one).
pub(super) fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "enhanced-determinism")]
    return libm::atan2(y, x);
    #[cfg(not(feature = "enhanced-determinism"))]
    return y.atan2(x);
}

/// (sin x, cos x) (see the module docs for which one).
pub(super) fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(feature = "enhanced-determinism")]
    return libm::sincos(x);
    #[cfg(not(feature = "enhanced-determinism"))]
    return x.sin_cos();
}

/// The angle between two unit vectors with cross product `s` and dot product
/// `c`: asin s by its series when the turn is small (|s| < 1e-2, c > 0: error
/// below 1e-19, no division), else `atan2`.
pub(super) fn turn_angle(s: f64, c: f64) -> f64 {
    if c > 0.0 && s.abs() < 1e-2 {
        let s2 = s * s;
        s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))))
    } else {
        atan2(s, c)
    }
}

/// (cos x, sin x), by the series for small x (|x| < 1e-2: error below 1e-20).
pub(super) fn cos_sin(x: f64) -> (f64, f64) {
    if x.abs() < 1e-2 {
        let x2 = x * x;
        (
            1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 / 720.0)),
            x * (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 / 5040.0))),
        )
    } else {
        let (s, c) = sin_cos(x);
        (c, s)
    }
}
