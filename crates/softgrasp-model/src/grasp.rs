//! A grasp by any number of soft-finger contacts: M_r, M_φ and M of
//! (25)–(27), the valid range, the stiffness −dM/dθ and the small-oscillation
//! period, and the hard-finger grasp with the same forces.

use crate::contact::{ContactSetup, ContactState, SoftContact, ValidRange};
use crate::error::InputError;
use crate::hard::HardContact;
use serde::{Deserialize, Serialize};

/// The moments of (25)–(27) at one θ [N·mm].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Moments {
    /// M_r(θ) = Σ L_i sin(β_i − θ) F_r,i(θ), (26).
    pub m_r: f64,
    /// M_φ(θ) = Σ −h_i F_φ,i(θ), (27).
    pub m_phi: f64,
    /// M(θ) = M_r(θ) + M_φ(θ), (25).
    pub m: f64,
}

/// Everything the closed form says at one θ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspState {
    /// Object rotation θ [rad].
    pub theta: f64,
    /// Per-contact states, in the order of the contacts.
    pub contacts: Vec<ContactState>,
    /// The moments, when every contact's force is defined.
    pub moments: Option<Moments>,
    /// Whether θ lies inside the grasp's valid range.
    pub valid: bool,
}

/// A grasp: its contacts in closed form and their common valid range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grasp {
    contacts: Vec<SoftContact>,
    range: ValidRange,
}

impl Grasp {
    /// Builds a grasp; every contact is checked (errors name `contacts[i]`).
    pub fn new(setups: &[ContactSetup]) -> Result<Self, InputError> {
        if setups.is_empty() {
            return Err(InputError::new(
                "contacts",
                "[]",
                "must hold at least one contact",
            ));
        }
        let contacts = setups
            .iter()
            .enumerate()
            .map(|(i, s)| SoftContact::new(*s).map_err(|e| e.within(&format!("contacts[{i}]"))))
            .collect::<Result<Vec<_>, _>>()?;
        let range = contacts
            .iter()
            .enumerate()
            .map(|(i, c)| c.valid_range(i))
            .reduce(ValidRange::intersect)
            .expect("at least one contact");
        Ok(Self { contacts, range })
    }

    /// The contacts.
    #[must_use]
    pub fn contacts(&self) -> &[SoftContact] {
        &self.contacts
    }

    /// The valid range of θ: the intersection of every contact's range.
    #[must_use]
    pub fn valid_range(&self) -> ValidRange {
        self.range
    }

    /// Everything at θ [rad].
    #[must_use]
    pub fn state(&self, theta: f64) -> GraspState {
        let (s, c) = theta.sin_cos();
        let contacts: Vec<ContactState> = self
            .contacts
            .iter()
            .map(|k| k.state_sc(theta, s, c))
            .collect();
        let moments = moments_of(&self.contacts, &contacts);
        GraspState {
            theta,
            contacts,
            moments,
            valid: self.range.contains(theta),
        }
    }

    /// M_r, M_φ and M at θ [rad], when every contact's force is defined.
    #[must_use]
    pub fn moments(&self, theta: f64) -> Option<Moments> {
        let (s, c) = theta.sin_cos();
        let mut m = Moments {
            m_r: 0.0,
            m_phi: 0.0,
            m: 0.0,
        };
        for k in &self.contacts {
            let st = k.state_sc(theta, s, c);
            m.m_r += st.moment_r();
            m.m_phi -= k.setup().h * st.f_phi?;
        }
        m.m = m.m_r + m.m_phi;
        Some(m)
    }

    /// The moments at θ = 0. Always defined: a validated contact starts with
    /// 0 < r_a(0) < r and 0 < φ(0) < π.
    #[must_use]
    pub fn moments_at_zero(&self) -> Moments {
        let mut m = Moments {
            m_r: 0.0,
            m_phi: 0.0,
            m: 0.0,
        };
        for k in &self.contacts {
            let st = k.state(0.0);
            m.m_r += st.moment_r();
            m.m_phi -= k.setup().h * st.f_phi.unwrap_or(0.0);
        }
        m.m = m.m_r + m.m_phi;
        m
    }

    /// M(θ) [N·mm], (25), when defined.
    #[must_use]
    pub fn moment(&self, theta: f64) -> Option<f64> {
        self.moments(theta).map(|m| m.m)
    }

    /// dM/dθ [N·mm/rad] at θ, exactly: the corrected (42) for M_r and −h (52)
    /// for M_φ. `None` where a shear force is undefined.
    #[must_use]
    pub fn moment_derivative(&self, theta: f64) -> Option<f64> {
        let mut d = 0.0;
        for k in &self.contacts {
            let st = k.state(theta);
            d += k.dmoment_r_dtheta(theta) - k.setup().h * k.dshear_dtheta(&st)?;
        }
        Some(d)
    }

    /// The linear rotational stiffness K = −dM/dθ at θ = 0 [N·mm/rad].
    /// K > 0 means restoring.
    #[must_use]
    pub fn stiffness(&self) -> Option<f64> {
        self.moment_derivative(0.0).map(|d| -d)
    }

    /// Period of small oscillations, 2π √(I / K) [s], for an inertia I
    /// [kg·mm²] about the COM. `None` unless K > 0.
    ///
    /// Units: I/K is in kg·mm²/(N·mm) = 10⁻³ s².
    #[must_use]
    pub fn small_oscillation_period(&self, inertia: f64) -> Option<f64> {
        let k = self.stiffness()?;
        (k > 0.0 && inertia > 0.0).then(|| std::f64::consts::TAU * (1e-3 * inertia / k).sqrt())
    }

    /// The hard-finger grasp of (6): the same contact points with the θ = 0
    /// soft-finger forces held invariant. Vectors in the object frame.
    #[must_use]
    pub fn hard_contacts(&self) -> Vec<HardContact> {
        self.contacts
            .iter()
            .map(|k| {
                let s = k.setup();
                let (n, t) = (s.normal(), s.tangent());
                let f = k.preload_forces();
                HardContact {
                    point: n * s.h + t * s.l,
                    force: -(n * f.f_r) - t * f.f_phi,
                    normal: n,
                    mu: s.mu,
                }
            })
            .collect()
    }
}

fn moments_of(contacts: &[SoftContact], states: &[ContactState]) -> Option<Moments> {
    let mut m = Moments {
        m_r: 0.0,
        m_phi: 0.0,
        m: 0.0,
    };
    for (k, st) in contacts.iter().zip(states) {
        m.m_r += st.moment_r();
        m.m_phi -= k.setup().h * st.f_phi?;
    }
    m.m = m.m_r + m.m_phi;
    Some(m)
}
