//! The rolling law (24)/(32) stepped by a simulator (see the
//! [crate docs](crate#the-rolling-law-in-a-simulator)).

/// The change of the material angle φ over one step \[rad\]:
///
/// Δφ = −Δs / (r − δ_r),  (24)/(32),
///
/// with Δs \[mm\] the contact's advance along the object's boundary over the
/// step, in the object's frame (positive along the boundary's tangent
/// t = k × n), and `inv_r_a` = 1 / (r − δ_r) \[1/mm\] at the step's middle
/// (the midpoint rule: second order in the step). A positive Δs turns φ
/// down: the contact rolls the same arc on both surfaces, in opposite senses.
///
/// The reciprocal is the caller's so that a simulator can share one division
/// between the rolling step and the contact's stiffness.
#[must_use]
#[inline]
pub fn rolling_step(delta_s: f64, inv_r_a: f64) -> f64 {
    -(delta_s * inv_r_a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_contact_advancing_along_the_tangent_turns_phi_down_by_the_arc_over_the_radius() {
        // 0.5 mm along t on a finger with r − δ_r = 8 mm: −1/16 rad, exactly.
        assert_eq!(rolling_step(0.5, 1.0 / 8.0), -0.0625);
        assert_eq!(rolling_step(-0.5, 1.0 / 8.0), 0.0625);
    }
}
