//! A grasp by any number of soft-finger contacts: M_r, M_φ and M of
//! (25)–(27), the valid range, the stiffness −dM/dθ and the small-oscillation
//! period, and the hard-finger grasp with the same forces.

use crate::contact::{ContactSetup, ContactState, SoftContact, ValidRange};
use crate::error::InputError;
use crate::hard::HardContact;
use serde::{Deserialize, Serialize};

/// The moments of (25)–(27) at one θ \[N·mm\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Moments {
    /// M_r(θ) = Σ L_i sin(β_i − θ) F_r,i(θ), (26).
    pub m_r: f64,
    /// M_φ(θ) = Σ −h_i F_φ,i(θ), (27).
    pub m_phi: f64,
    /// M(θ) = M_r(θ) + M_φ(θ), (25).
    pub m: f64,
}

/// What the model predicts for an object released at θ = 0 with angular
/// velocity ω₀: the motion of I θ″ = M(θ).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReleasePrediction {
    /// Period of the oscillation \[s\].
    pub period_s: f64,
    /// Smallest θ reached \[rad\].
    pub theta_min: f64,
    /// Largest θ reached \[rad\].
    pub theta_max: f64,
    /// Whether the motion leaves the valid range (a contact is lost there, and
    /// a simulation cannot restore its preload when it comes back).
    pub leaves_range: bool,
}

/// Everything the closed form says at one θ.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GraspState {
    /// Object rotation θ \[rad\].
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

    /// Everything at θ \[rad\].
    #[must_use]
    pub fn state(&self, theta: f64) -> GraspState {
        let mut out = GraspState {
            contacts: Vec::with_capacity(self.contacts.len()),
            ..GraspState::default()
        };
        self.state_in(theta, &mut out);
        out
    }

    /// [`Grasp::state`] at θ \[rad\], written into `out`: a caller that
    /// evaluates many θ reuses one state and allocates nothing per angle.
    /// The values are those of [`Grasp::state`], bit for bit.
    pub fn state_in(&self, theta: f64, out: &mut GraspState) {
        let (s, c) = theta.sin_cos();
        self.state_in_sc(theta, s, c, out);
    }

    /// [`Grasp::state_in`] with sin θ and cos θ given, for a caller that
    /// needs them for more than the state.
    pub fn state_in_sc(&self, theta: f64, sin_t: f64, cos_t: f64, out: &mut GraspState) {
        let (s, c) = (sin_t, cos_t);
        out.theta = theta;
        out.contacts.clear();
        out.contacts
            .extend(self.contacts.iter().map(|k| k.state_sc(theta, s, c)));
        out.moments = moments_of(&self.contacts, &out.contacts);
        out.valid = self.range.contains(theta);
    }

    /// M_r, M_φ and M at θ \[rad\], when every contact's force is defined
    /// (and the sums are finite).
    #[must_use]
    pub fn moments(&self, theta: f64) -> Option<Moments> {
        let (s, c) = theta.sin_cos();
        let mut m = Moments {
            m_r: 0.0,
            m_phi: 0.0,
            m: 0.0,
        };
        for k in &self.contacts {
            let (r, phi) = k.moment_terms(theta, s, c)?;
            m.m_r += r;
            m.m_phi += phi;
        }
        m.m = m.m_r + m.m_phi;
        m.m.is_finite().then_some(m)
    }

    /// The moments at θ = 0. Always defined: a validated contact starts with
    /// 0 < r_a(0) < r and 0 < φ(0) < π, and with finite preload forces.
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

    /// M(θ) \[N·mm\], (25), when defined.
    #[must_use]
    pub fn moment(&self, theta: f64) -> Option<f64> {
        self.moments(theta).map(|m| m.m)
    }

    /// dM/dθ \[N·mm/rad\] at θ, exactly: the corrected (42) for M_r and −h (52)
    /// for M_φ. `None` where a shear force is undefined.
    #[must_use]
    pub fn moment_derivative(&self, theta: f64) -> Option<f64> {
        let mut d = 0.0;
        for k in &self.contacts {
            let st = k.state(theta);
            d += k.dmoment_r_dtheta(theta) - k.setup().h * k.dshear_dtheta(&st)?;
        }
        d.is_finite().then_some(d)
    }

    /// The linear rotational stiffness K = −dM/dθ at θ = 0 \[N·mm/rad\].
    /// K > 0 means restoring.
    #[must_use]
    pub fn stiffness(&self) -> Option<f64> {
        self.moment_derivative(0.0).map(|d| -d)
    }

    /// K about any θ \[rad\] of the valid range: −dM/dθ there \[N·mm/rad\].
    /// About an equilibrium θ* (see [`Self::equilibrium_angle`]) it is the
    /// stiffness of small oscillations about θ*.
    #[must_use]
    pub fn stiffness_at(&self, theta: f64) -> Option<f64> {
        self.moment_derivative(theta).map(|d| -d)
    }

    /// Period 2π √(I / K(θ)) \[s\] of small oscillations about θ \[rad\] for
    /// an inertia \[kg·mm²\]; meaningful about an equilibrium. `None`
    /// unless K(θ) > 0.
    #[must_use]
    pub fn small_oscillation_period_at(&self, inertia: f64, theta: f64) -> Option<f64> {
        period(self.stiffness_at(theta)?, inertia)
    }

    /// θ* \[rad\]: the root of M(θ) = 0 (25) in the valid range nearest to
    /// θ = 0, or `None` when M keeps one sign there.
    ///
    /// M is continuous inside the range (every contact touches, 0 < φ < π),
    /// so a sign change between two of [`EQUILIBRIUM_SAMPLES`] equally
    /// spaced interior points brackets a root; bisection of the closed form
    /// then narrows the bracket to adjacent `f64`s. Two roots closer than
    /// one cell (range width / samples) cancel and are not seen. M(0) = 0
    /// exactly gives 0.
    #[must_use]
    pub fn equilibrium_angle(&self) -> Option<f64> {
        let m0 = self.moment(0.0)?;
        if m0 == 0.0 {
            return Some(0.0);
        }
        let r = self.range;
        let n = EQUILIBRIUM_SAMPLES;
        let at = |k: usize| r.lo.theta + r.width() * (k as f64 + 0.5) / n as f64;
        // Sample points with θ = 0 among them, so a root is bracketed from 0.
        let mut pts: Vec<f64> = (0..n).map(at).filter(|t| r.contains(*t)).collect();
        if r.contains(0.0) {
            pts.push(0.0);
        }
        pts.sort_by(f64::total_cmp);
        let vals: Vec<(f64, f64)> = pts
            .iter()
            .filter_map(|&t| self.moment(t).map(|m| (t, m)))
            .collect();
        let mut best: Option<(f64, f64)> = None;
        for w in vals.windows(2) {
            let ((a, ma), (b, mb)) = (w[0], w[1]);
            if ma == 0.0 {
                best = nearer(best, (a, a));
            } else if (ma < 0.0) != (mb < 0.0) && mb != 0.0 {
                best = nearer(best, (a, b));
            }
        }
        if let Some(&(t, m)) = vals.last() {
            if m == 0.0 {
                best = nearer(best, (t, t));
            }
        }
        let (mut a, mut b) = best?;
        let pos_at_a = self.moment(a)? > 0.0;
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if mid <= a || mid >= b {
                break;
            }
            match self.moment(mid) {
                Some(0.0) => return Some(mid),
                Some(m) if (m > 0.0) == pos_at_a => a = mid,
                Some(_) => b = mid,
                None => return None,
            }
        }
        let (ma, mb) = (self.moment(a)?.abs(), self.moment(b)?.abs());
        Some(if ma <= mb { a } else { b })
    }

    /// The same grasp with θ \[rad\] as its new reference: each contact's
    /// state at θ (δ_r, φ, δ_φ, and the contact's tangent coordinate as l)
    /// becomes its preload, and its face normal turns by θ. The finger
    /// centres C_i stay where they are, so M of the result at θ′ is M of
    /// this grasp at θ + θ′ (the closed form (28)–(37) follows the contact
    /// from any starting state). With θ = θ* every verdict of
    /// [`crate::stability::report`] on the result is a verdict about θ*.
    /// Errors name the contact when θ is outside the valid range.
    pub fn rebased(&self, theta: f64) -> Result<Grasp, InputError> {
        let state = self.state(theta);
        let setups = self
            .contacts
            .iter()
            .zip(&state.contacts)
            .enumerate()
            .map(|(i, (k, st))| {
                let (Some(phi), Some(delta_phi)) = (st.phi, st.delta_phi) else {
                    return Err(InputError::new(
                        format!("contacts[{i}]"),
                        "",
                        format!("has no state at theta = {theta} rad to rebase on"),
                    ));
                };
                let s = k.setup();
                Ok(ContactSetup {
                    l: st.lever,
                    phi0: phi,
                    delta_r0: st.delta_r,
                    delta_phi0: delta_phi,
                    face_angle: s.face_angle + theta,
                    ..*s
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Grasp::new(&setups)
    }

    /// Period of small oscillations, 2π √(I / K) \[s\], for an inertia I
    /// \[kg·mm²\] about the COM. `None` unless K > 0 (and the period is
    /// finite).
    ///
    /// Units: I/K is in kg·mm²/(N·mm) = 10⁻³ s².
    #[must_use]
    pub fn small_oscillation_period(&self, inertia: f64) -> Option<f64> {
        period(self.stiffness()?, inertia)
    }

    /// Potential energy V(θ) = −∫₀^θ M(θ′) dθ′ \[N·mm\], by 8-point
    /// Gauss–Legendre quadrature on 32 panels (M is smooth inside the valid
    /// range; the rule is exact there to rounding). `None` where M is undefined.
    #[must_use]
    pub fn potential(&self, theta: f64) -> Option<f64> {
        const X: [f64; 4] = [
            0.183_434_642_495_649_8,
            0.525_532_409_916_329,
            0.796_666_477_413_626_7,
            0.960_289_856_497_536_3,
        ];
        const W: [f64; 4] = [
            0.362_683_783_378_362,
            0.313_706_645_877_887_3,
            0.222_381_034_453_374_5,
            0.101_228_536_290_376_3,
        ];
        let panels = 32;
        let h = theta / panels as f64;
        let mut sum = 0.0;
        for k in 0..panels {
            let mid = h * (k as f64 + 0.5);
            for (x, w) in X.iter().zip(W) {
                sum += w * (self.moment(mid - 0.5 * h * x)? + self.moment(mid + 0.5 * h * x)?);
            }
        }
        Some(-0.5 * h * sum)
    }

    /// The release of the object at θ = 0 with angular velocity `omega0`
    /// \[rad/s\], for an inertia \[kg·mm²\] about the COM: I θ″ = M(θ) integrated
    /// by classical Runge–Kutta with 20 000 steps per small-oscillation period
    /// (local error ~(ω h)⁵, far below 1e-9 of the period), until θ comes
    /// back through 0 in the starting direction. `None` unless K > 0,
    /// ω₀ ≠ 0 and M stays defined.
    ///
    /// Units: θ″ \[rad/s²\] = 10³ M \[N·mm\] / I \[kg·mm²\].
    #[must_use]
    pub fn release_prediction(&self, inertia: f64, omega0: f64) -> Option<ReleasePrediction> {
        let t_small = self.small_oscillation_period(inertia)?;
        if omega0 == 0.0 || !omega0.is_finite() {
            return None;
        }
        let accel = |th: f64| self.moment(th).map(|m| 1e3 * m / inertia);
        let h = t_small / 20_000.0;
        let dir = omega0.signum();
        let (mut t, mut th, mut w) = (0.0, 0.0, omega0);
        let (mut lo, mut hi) = (0.0f64, 0.0f64);
        let mut left_start = false;
        for _ in 0..20_000_000 {
            let k1 = (w, accel(th)?);
            let k2 = (w + 0.5 * h * k1.1, accel(th + 0.5 * h * k1.0)?);
            let k3 = (w + 0.5 * h * k2.1, accel(th + 0.5 * h * k2.0)?);
            let k4 = (w + h * k3.1, accel(th + h * k3.0)?);
            let th1 = th + h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            let w1 = w + h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            lo = lo.min(th1);
            hi = hi.max(th1);
            if dir * th1 < 0.0 {
                left_start = true;
            }
            if left_start && dir * th <= 0.0 && dir * th1 > 0.0 {
                // Crossing of θ = 0 in the starting direction: cubic Hermite root.
                let tc = hermite_root(th, w, th1, w1, h);
                let range = self.range;
                return Some(ReleasePrediction {
                    period_s: t + tc,
                    theta_min: lo,
                    theta_max: hi,
                    leaves_range: !(range.contains(lo) && range.contains(hi)),
                });
            }
            t += h;
            th = th1;
            w = w1;
        }
        None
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

/// Number of equally spaced interior points on which
/// [`Grasp::equilibrium_angle`] looks for a sign change of M.
pub const EQUILIBRIUM_SAMPLES: usize = 2001;

/// 2π √(I / K) \[s\] for K \[N·mm/rad\] > 0 and I \[kg·mm²\] > 0 (I/K is
/// in 10⁻³ s²).
fn period(k: f64, inertia: f64) -> Option<f64> {
    let t = std::f64::consts::TAU * (1e-3 * inertia / k).sqrt();
    (k > 0.0 && inertia > 0.0 && t.is_finite()).then_some(t)
}

/// The bracket of `cand` or `best`, whichever lies nearer to θ = 0.
fn nearer(best: Option<(f64, f64)>, cand: (f64, f64)) -> Option<(f64, f64)> {
    let d = |b: (f64, f64)| b.0.abs().min(b.1.abs());
    match best {
        Some(b) if d(b) <= d(cand) => Some(b),
        _ => Some(cand),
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
    (m.m.is_finite() && m.m_r.is_finite() && m.m_phi.is_finite()).then_some(m)
}

/// The root in \[0, h\] of the cubic Hermite interpolant through (0, y0, d0)
/// and (h, y1, d1), where y0 and y1 bracket 0; by bisection.
fn hermite_root(y0: f64, d0: f64, y1: f64, d1: f64, h: f64) -> f64 {
    let at = |s: f64| {
        let u = s / h;
        let (h00, h10, h01, h11) = (
            2.0 * u * u * u - 3.0 * u * u + 1.0,
            u * u * u - 2.0 * u * u + u,
            -2.0 * u * u * u + 3.0 * u * u,
            u * u * u - u * u,
        );
        h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1
    };
    let (mut a, mut b) = (0.0, h);
    let fa = at(a);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if (at(m) > 0.0) == (fa > 0.0) {
            a = m
        } else {
            b = m
        }
    }
    0.5 * (a + b)
}
