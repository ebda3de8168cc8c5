//! A second, independent evaluator of the grasp in world geometry.
//!
//! Nothing here uses (17)–(18) or the closed forms (28)–(37). The finger
//! centres C_i are fixed points, the object turns by θ about its COM (the
//! origin), the contact is the foot of the perpendicular from C_i to the
//! turned face, the material angle φ follows the rolling law of the
//! [crate docs](crate#the-rolling-law) integrated numerically, the forces
//! (13)–(14) are vectors and the torque is a cross product. This is the
//! picture a simulator follows; tests hold it to the closed form.

use crate::contact::ContactSetup;
use crate::fingertip::{Fingertip, ForceDomain};
use crate::rolling::rolling_step;
use crate::vec2::Vec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use thiserror::Error;

/// One contact in world geometry: a fixed finger and a face on the object.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldContact {
    /// The fingertip.
    pub fingertip: Fingertip,
    /// Finger centre C \[mm\], fixed in the world.
    pub centre: Vec2,
    /// Orientation of the finger frame Σ_F in the world \[rad\].
    pub frame_angle: f64,
    /// Outward face normal n in the object frame (unit).
    pub face_normal: Vec2,
    /// Distance h of the face line from the COM \[mm\].
    pub h: f64,
    /// Material contact angle φ at θ = 0 \[rad\].
    pub phi0: f64,
}

impl WorldContact {
    /// The world picture of a contact setup: C = (h + r − δ_r(0)) n + l t, and
    /// the finger frame turned so that the contact direction −n has polar
    /// angle ψ(0) = φ(0) − δ_φ(0) in it.
    #[must_use]
    pub fn from_setup(s: &ContactSetup) -> Self {
        let n = s.normal();
        let psi0 = s.phi0 - s.delta_phi0;
        Self {
            fingertip: s.fingertip,
            centre: s.finger_centre(),
            frame_angle: (-n).angle() - psi0,
            face_normal: n,
            h: s.h,
            phi0: s.phi0,
        }
    }

    /// Geometry with the object turned by θ: (r_a, contact point p, tangent
    /// coordinate s on the face, turned normal).
    fn geometry(&self, theta: f64) -> (f64, Vec2, f64, Vec2) {
        let n = self.face_normal.rotated(theta);
        let r_a = self.centre.dot(n) - self.h;
        let p = self.centre - n * r_a;
        // s is measured in the object frame: R(θ)ᵀ p · t = p · R(θ) t.
        let s = p.dot(n.perp());
        (r_a, p, s, n)
    }

    /// φ after turning from 0 to θ in `steps` equal steps, each advancing the
    /// material angle by −Δs / (r − δ_r) ([`rolling_step`]) with δ_r at the
    /// step's midpoint.
    fn rolled_phi(&self, theta: f64, steps: usize) -> Result<f64, WorldError> {
        let mut phi = self.phi0;
        let (_, _, mut s_prev, _) = self.geometry(0.0);
        let dt = theta / steps as f64;
        for k in 0..steps {
            let (_, _, s_next, _) = self.geometry(dt * (k + 1) as f64);
            let (r_a_mid, ..) = self.geometry(dt * (k as f64 + 0.5));
            if r_a_mid <= 0.0 {
                return Err(WorldError::CentreInside {
                    theta: dt * (k as f64 + 0.5),
                });
            }
            phi += rolling_step(s_next - s_prev, 1.0 / r_a_mid);
            s_prev = s_next;
        }
        Ok(phi)
    }

    /// φ(θ) to near rounding: Richardson extrapolation (Romberg) of
    /// [`Self::rolled_phi`] over step counts 8, 16, 32, …; the midpoint sum
    /// has an error expansion in even powers of the step.
    fn phi(&self, theta: f64) -> Result<f64, WorldError> {
        if theta == 0.0 {
            return Ok(self.phi0);
        }
        let mut rows: Vec<Vec<f64>> = Vec::new();
        for j in 0..14 {
            let mut row = vec![self.rolled_phi(theta, 8usize << j)?];
            for m in 1..=j {
                let k = 4f64.powi(m as i32);
                let v = row[m - 1] + (row[m - 1] - rows[j - 1][m - 1]) / (k - 1.0);
                row.push(v);
            }
            if j >= 2 {
                let (a, b) = (row[j], rows[j - 1][j - 1]);
                if (a - b).abs() <= 1e-14 * a.abs().max(1.0) {
                    return Ok(a);
                }
            }
            rows.push(row);
        }
        Err(WorldError::NotConverged { theta })
    }

    /// The contact's state with the object turned by θ.
    pub fn evaluate(&self, theta: f64) -> Result<WorldContactState, WorldError> {
        let (r_a, point, s, n) = self.geometry(theta);
        if r_a <= 0.0 {
            return Err(WorldError::CentreInside { theta });
        }
        let delta_r = self.fingertip.radius - r_a;
        let phi = self.phi(theta)?;
        // ψ: polar angle of the contact direction (centre → contact = −n) in
        // the finger frame, on the branch within π of the material angle, so
        // that δ_φ = φ − ψ lies in (−π, π].
        let delta_phi = wrap_pi(phi - ((-n).angle() - self.frame_angle));
        let psi = phi - delta_phi;
        let forces = self
            .fingertip
            .forces(delta_r, phi, delta_phi)
            .map_err(|d| WorldError::Domain { theta, domain: d })?;
        let t = n.perp();
        let force = -(n * forces.f_r) - t * forces.f_phi;
        let torque = point.cross(force);
        if !(torque.is_finite() && force.is_finite()) {
            // F_φ is finite but its torque overflows: φ within rounding of
            // the base, or r_a of 0.
            let domain = if phi.min(PI - phi) / PI <= r_a / self.fingertip.radius {
                ForceDomain::BaseReached
            } else {
                ForceDomain::CentreInside
            };
            return Err(WorldError::Domain { theta, domain });
        }
        Ok(WorldContactState {
            point,
            force,
            torque,
            torque_r: point.cross(-(n * forces.f_r)),
            torque_phi: point.cross(-(t * forces.f_phi)),
            r_a,
            delta_r,
            s,
            phi,
            psi,
            delta_phi,
            f_r: forces.f_r,
            f_phi: forces.f_phi,
        })
    }
}

/// One contact's state in world geometry.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldContactState {
    /// Contact point (foot of the perpendicular) in the world \[mm\].
    pub point: Vec2,
    /// Force on the object \[N\].
    pub force: Vec2,
    /// Torque of `force` about the COM, p × F \[N·mm\].
    pub torque: f64,
    /// Torque of the radial part alone \[N·mm\].
    pub torque_r: f64,
    /// Torque of the shear part alone \[N·mm\].
    pub torque_phi: f64,
    /// Distance from the finger centre to the contact \[mm\].
    pub r_a: f64,
    /// δ_r = r − r_a \[mm\].
    pub delta_r: f64,
    /// Tangent coordinate of the contact on the face, object frame \[mm\].
    pub s: f64,
    /// Material angle φ \[rad\].
    pub phi: f64,
    /// Geometric angle ψ of the contact direction in the finger frame \[rad\].
    pub psi: f64,
    /// Shear δ_φ = φ − ψ \[rad\].
    pub delta_phi: f64,
    /// F_r \[N\].
    pub f_r: f64,
    /// F_φ \[N\].
    pub f_phi: f64,
}

/// The state of a whole grasp in world geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldState {
    /// Object rotation θ \[rad\].
    pub theta: f64,
    /// Per-contact states.
    pub contacts: Vec<WorldContactState>,
    /// Total torque about the COM \[N·mm\]: M(θ).
    pub torque: f64,
    /// Torque of the radial forces \[N·mm\]: M_r(θ).
    pub torque_r: f64,
    /// Torque of the shear forces \[N·mm\]: M_φ(θ).
    pub torque_phi: f64,
}

/// Why world geometry cannot give a state.
#[derive(Clone, Copy, Debug, PartialEq, Error, Serialize, Deserialize)]
pub enum WorldError {
    /// The finger centre reached the face on the way to θ.
    #[error("the finger centre reaches the face at theta = {theta} rad")]
    CentreInside {
        /// Where \[rad\].
        theta: f64,
    },
    /// The force law is singular at the state reached.
    #[error("the force law is singular at theta = {theta} rad: {domain:?}")]
    Domain {
        /// Where \[rad\].
        theta: f64,
        /// Why.
        domain: ForceDomain,
    },
    /// The rolling integral did not settle.
    #[error("the rolling integral did not converge at theta = {theta} rad")]
    NotConverged {
        /// Where \[rad\].
        theta: f64,
    },
}

/// A grasp in world geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldGrasp {
    /// The contacts.
    pub contacts: Vec<WorldContact>,
}

impl WorldGrasp {
    /// The world picture of a list of contact setups.
    #[must_use]
    pub fn from_setups(setups: &[ContactSetup]) -> Self {
        Self {
            contacts: setups.iter().map(WorldContact::from_setup).collect(),
        }
    }

    /// The grasp with the object turned by θ \[rad\].
    pub fn evaluate(&self, theta: f64) -> Result<WorldState, WorldError> {
        let contacts = self
            .contacts
            .iter()
            .map(|c| c.evaluate(theta))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(WorldState {
            theta,
            torque: contacts.iter().map(|c| c.torque).sum(),
            torque_r: contacts.iter().map(|c| c.torque_r).sum(),
            torque_phi: contacts.iter().map(|c| c.torque_phi).sum(),
            contacts,
        })
    }
}

/// `x` wrapped into (−π, π].
pub fn wrap_pi(x: f64) -> f64 {
    let y = x.rem_euclid(2.0 * PI);
    if y > PI { y - 2.0 * PI } else { y }
}
