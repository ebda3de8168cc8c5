//! One soft-finger contact in closed form: (17)–(18), (28)–(37), and its valid
//! range of θ from (39)–(40), (47), 0 < φ < π and −π < δ_φ < π.
//!
//! Conventions are those of the [crate docs](crate#conventions): the face has
//! outward normal n and tangent t = k × n in the object frame, the finger
//! centre is fixed at C = (h + r − δ_r(0)) n + l t, and θ turns the object
//! counter-clockwise about its COM.

use crate::error::{InputError, finite, positive, show};
use crate::fingertip::{ContactForces, Fingertip, ForceDomain};
use crate::vec2::Vec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Everything that defines one contact at θ = 0, in the model's units
/// (mm, rad, N/mm²).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSetup {
    /// The fingertip at this contact.
    pub fingertip: Fingertip,
    /// l: offset of the contact from the COM along the face tangent t \[mm\].
    pub l: f64,
    /// h: distance of the face from the COM along its outward normal n \[mm\], > 0.
    pub h: f64,
    /// φ(0): material contact angle in the finger frame \[rad\], in (0, π).
    pub phi0: f64,
    /// δ_r(0): radial preload deformation \[mm\], in [0, r).
    pub delta_r0: f64,
    /// δ_φ(0): shear preload deformation \[rad\], in (−π, π).
    pub delta_phi0: f64,
    /// Polar angle of the face's outward normal n in the object frame \[rad\].
    /// The closed form does not depend on it; world geometry does.
    pub face_angle: f64,
    /// The face as a segment: the range (s_min, s_max) \[mm\] of the tangent
    /// coordinate s = p·t over the face, if the face is finite.
    pub face_extent: Option<(f64, f64)>,
    /// Friction coefficient μ at this contact, if known (used by (1), (12)).
    pub mu: Option<f64>,
}

impl ContactSetup {
    /// A contact on the face with outward normal +x (the paper's finger 1
    /// side), no face extent and no μ.
    #[must_use]
    pub fn new(
        fingertip: Fingertip,
        l: f64,
        h: f64,
        phi0: f64,
        delta_r0: f64,
        delta_phi0: f64,
    ) -> Self {
        Self {
            fingertip,
            l,
            h,
            phi0,
            delta_r0,
            delta_phi0,
            face_angle: 0.0,
            face_extent: None,
            mu: None,
        }
    }

    /// The same contact on the face whose outward normal is at `face_angle` \[rad\].
    #[must_use]
    pub fn with_face_angle(mut self, face_angle: f64) -> Self {
        self.face_angle = face_angle;
        self
    }

    /// The same contact on a finite face spanning `s_min < s < s_max` \[mm\].
    #[must_use]
    pub fn with_face_extent(mut self, s_min: f64, s_max: f64) -> Self {
        self.face_extent = Some((s_min, s_max));
        self
    }

    /// The same contact with friction coefficient `mu`.
    #[must_use]
    pub fn with_mu(mut self, mu: f64) -> Self {
        self.mu = Some(mu);
        self
    }

    /// Checks every field; the error names the field (in this struct's
    /// units: rad, mm).
    pub fn validate(&self) -> Result<(), InputError> {
        self.fingertip
            .validate()
            .map_err(|e| e.within("fingertip"))?;
        let r = self.fingertip.radius;
        finite("l", self.l)?;
        positive("h", self.h)?;
        finite("phi0", self.phi0)?;
        if !(self.phi0 > 0.0 && self.phi0 < PI) {
            return Err(InputError::new(
                "phi0",
                show(self.phi0),
                "must be in (0, π) rad",
            ));
        }
        finite("delta_r0", self.delta_r0)?;
        if !(self.delta_r0 >= 0.0 && self.delta_r0 < r) {
            return Err(InputError::new(
                "delta_r0",
                show(self.delta_r0),
                format!("must be in [0, r) = [0, {}) mm", show(r)),
            ));
        }
        finite("delta_phi0", self.delta_phi0)?;
        if self.delta_phi0.abs() >= PI {
            return Err(InputError::new(
                "delta_phi0",
                show(self.delta_phi0),
                "must be in (−π, π) rad",
            ));
        }
        finite("face_angle", self.face_angle)?;
        if let Some((lo, hi)) = self.face_extent {
            if !(lo.is_finite() && hi.is_finite() && lo < self.l && self.l < hi) {
                return Err(InputError::new(
                    "l",
                    show(self.l),
                    format!(
                        "the contact must lie inside its face, which spans ({}, {}) mm",
                        show(lo),
                        show(hi)
                    ),
                ));
            }
        }
        if let Some(mu) = self.mu {
            if !(mu.is_finite() && mu >= 0.0) {
                return Err(InputError::new(
                    "mu",
                    show(mu),
                    "must be a finite number >= 0",
                ));
            }
        }
        Ok(())
    }

    /// Outward face normal n at θ = 0, in the object frame.
    #[must_use]
    pub fn normal(&self) -> Vec2 {
        Vec2::from_angle(self.face_angle)
    }

    /// Face tangent t = k × n at θ = 0, in the object frame.
    #[must_use]
    pub fn tangent(&self) -> Vec2 {
        self.normal().perp()
    }

    /// Finger centre C = (h + r − δ_r(0)) n + l t \[mm\] (fixed in the world).
    #[must_use]
    pub fn finger_centre(&self) -> Vec2 {
        let d0 = self.h + self.fingertip.radius - self.delta_r0;
        self.normal() * d0 + self.tangent() * self.l
    }
}

/// What a contact is doing at some θ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Regime {
    /// 0 < r_a < r and 0 < φ < π: the force law applies.
    Touching,
    /// δ_r ≤ 0 (r_a ≥ r): the fingertip no longer touches the face; no force.
    Separated,
    /// In touch, but φ ∉ (0, π): the contact has reached the base of the half
    /// disc and the shear law (14) is singular.
    BaseReached,
    /// r_a ≤ 0: the finger centre is on or inside the face; (35)–(37) are
    /// undefined.
    CentreInside,
}

/// The state of one contact at a rotation θ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactState {
    /// Object rotation θ \[rad\].
    pub theta: f64,
    /// r_a(θ) = L cos(β − θ) − h \[mm\], (28).
    pub r_a: f64,
    /// δ_r(θ) = r − r_a(θ) \[mm\], (29); negative is a gap.
    pub delta_r: f64,
    /// L sin(β − θ) \[mm\]: the lever arm of F_r in (26), and the contact's
    /// tangent coordinate s on the face.
    pub lever: f64,
    /// δ_φ(θ) \[rad\], (30) with (37); `None` when the centre is inside.
    pub delta_phi: Option<f64>,
    /// φ(θ) \[rad\], (30) with (35); `None` when the centre is inside.
    pub phi: Option<f64>,
    /// F_r(θ) \[N\], (13); 0 when separated.
    pub f_r: f64,
    /// F_φ(θ) \[N\], (14); 0 when separated, `None` where (14) is singular.
    pub f_phi: Option<f64>,
    /// What the contact is doing.
    pub regime: Regime,
}

impl ContactState {
    /// ψ = φ − δ_φ \[rad\]: polar angle of the contact direction in the finger
    /// frame, when defined.
    #[must_use]
    pub fn psi(&self) -> Option<f64> {
        Some(self.phi? - self.delta_phi?)
    }

    /// This contact's share of M_r, L sin(β − θ) F_r \[N·mm\], (26).
    #[must_use]
    pub fn moment_r(&self) -> f64 {
        self.lever * self.f_r
    }
}

/// Which condition ends a valid range of θ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Bound {
    /// δ_r → 0: the contact is lost; right-hand side of (40), r_a < r of (39).
    ContactLoss,
    /// r_a → 0: the finger centre reaches the face; left-hand side of (40),
    /// equivalently (47).
    CentreOnFace,
    /// φ → 0 or π: the contact reaches the base of the half disc.
    FingertipBase,
    /// δ_φ → ±π.
    ShearLimit,
    /// The contact point reaches an end (vertex) of its face. This bound is
    /// not in the paper, whose faces are unbounded.
    FaceEnd,
}

impl Bound {
    /// A short description, with the paper's equation where there is one.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            Bound::ContactLoss => "contact lost, delta_r -> 0 ((39)/(40), right side)",
            Bound::CentreOnFace => {
                "finger centre reaches the face, r_a -> 0 ((40) left side, (47))"
            }
            Bound::FingertipBase => "fingertip base reached, phi -> 0 or 180 deg",
            Bound::ShearLimit => "shear limit, delta_phi -> +-180 deg",
            Bound::FaceEnd => "contact reaches the end of its face (a vertex)",
        }
    }
}

/// One end of a valid range of θ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RangeEnd {
    /// θ at this end \[rad\]; the range is open there.
    pub theta: f64,
    /// The condition that ends the range here.
    pub bound: Bound,
    /// Index of the contact whose condition it is.
    pub contact: usize,
}

/// An open interval (lo, hi) of θ \[rad\] around 0 in which every condition holds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidRange {
    /// Lower end.
    pub lo: RangeEnd,
    /// Upper end.
    pub hi: RangeEnd,
}

impl ValidRange {
    /// Whether θ lies strictly inside.
    #[must_use]
    pub fn contains(&self, theta: f64) -> bool {
        theta > self.lo.theta && theta < self.hi.theta
    }

    /// The intersection of two ranges, keeping the binding end of each side.
    #[must_use]
    pub fn intersect(self, other: ValidRange) -> ValidRange {
        ValidRange {
            lo: if other.lo.theta > self.lo.theta {
                other.lo
            } else {
                self.lo
            },
            hi: if other.hi.theta < self.hi.theta {
                other.hi
            } else {
                self.hi
            },
        }
    }

    /// hi − lo \[rad\].
    #[must_use]
    pub fn width(&self) -> f64 {
        self.hi.theta - self.lo.theta
    }
}

/// One contact with its constants of (17)–(18) and (35)–(37) precomputed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SoftContact {
    setup: ContactSetup,
    /// r − δ_r(0) \[mm\]: r_a(0), the preloaded distance centre → contact.
    r_a0: f64,
    /// r − δ_r(0) + h \[mm\]: normal offset of the finger centre.
    d0: f64,
    /// β of (17) \[rad\].
    beta: f64,
    /// L of (18) \[mm\].
    big_l: f64,
    /// a = √((L − h)/(L + h)) of (49).
    a: f64,
    /// L² − h² = r_a(0) (d0 + h) + l² \[mm²\], without cancellation.
    l2_minus_h2: f64,
    /// h / √(L² − h²) of (35), (37).
    kappa: f64,
    /// 2L / (L + h), the constant of `rho`.
    c_rho: f64,
    /// 1 / ρ(0), ρ = (x − a)/(x + a) at θ = 0: e^{f(0)} up to sign, (36).
    g0: f64,
    /// (2/3) k_φ π r³ \[N·mm\].
    shear_c: f64,
}

impl SoftContact {
    /// Precomputes a contact; checks the setup first.
    ///
    /// Lengths that differ by many orders of magnitude are handled without
    /// cancellation: L − h, r_a(θ) and the logarithm of (36) are computed
    /// from r − δ_r(0) and r_a directly, never as differences of nearly
    /// equal numbers.
    pub fn new(setup: ContactSetup) -> Result<Self, InputError> {
        setup.validate()?;
        let r = setup.fingertip.radius;
        let h = setup.h;
        let r_a0 = r - setup.delta_r0;
        let d0 = r_a0 + h;
        let beta = setup.l.atan2(d0);
        let big_l = d0.hypot(setup.l);
        // L² − h² = (d0 − h)(d0 + h) + l², and d0 − h = r_a(0) exactly.
        let l2_minus_h2 = r_a0 * (d0 + h) + setup.l * setup.l;
        if !(l2_minus_h2 > 0.0 && l2_minus_h2.is_finite() && big_l.is_finite()) {
            return Err(InputError::new(
                "h",
                show(h),
                format!(
                    "the geometry needs L > h, but L = {} mm (L² − h² = {} mm² in f64)",
                    show(big_l),
                    show(l2_minus_h2)
                ),
            ));
        }
        let root = l2_minus_h2.sqrt();
        let a = root / (big_l + h);
        let mut c = Self {
            setup,
            r_a0,
            d0,
            beta,
            big_l,
            a,
            l2_minus_h2,
            kappa: h / root,
            c_rho: 2.0 * big_l / (big_l + h),
            g0: 1.0,
            shear_c: setup.fingertip.shear_coefficient(),
        };
        c.g0 = 1.0 / c.rho(r_a0, setup.l, big_l + d0);
        // The preload must be a number: F_φ(0) overflows f64 when φ(0) is
        // within rounding of 0 or π.
        let s = c.state(0.0);
        let preload_finite =
            s.f_phi.is_some_and(|f| (h * f).is_finite()) && (s.lever * s.f_r).is_finite();
        if !c.shear_c.is_finite() {
            return Err(InputError::new(
                "fingertip.radius",
                show(r),
                "(2/3) k_phi π r³ of the shear law (14) overflows f64",
            ));
        }
        if !preload_finite {
            return Err(InputError::new(
                "phi0",
                show(setup.phi0),
                "the shear force (14) at theta = 0 overflows f64: phi(0) is too close to 0 or π",
            ));
        }
        Ok(c)
    }

    /// r_a(θ) = L cos(β − θ) − h (28), given sin θ and cos θ, as
    /// r_a(0) cos θ − h (1 − cos θ) + l sin θ: r − δ_r(0) enters as it is,
    /// not through r − δ_r(0) + h, so r_a(0) is exact even when r − δ_r(0)
    /// is below the rounding of h (1 − cos θ is exact for the cos θ given).
    #[inline]
    fn r_a(&self, sin_t: f64, cos_t: f64) -> f64 {
        self.r_a0 * cos_t - self.setup.h * (1.0 - cos_t) + self.setup.l * sin_t
    }

    /// ρ = (x − a)/(x + a) of (36), x = tan((β − θ)/2) = lever / D, from
    /// x² − a² = −2 r_a L / (D (L + h)): whichever of x ∓ a does not cancel
    /// is computed, the other follows. Negative where r_a > 0.
    #[inline]
    fn rho(&self, r_a: f64, lever: f64, big_d: f64) -> f64 {
        if lever >= 0.0 {
            let p = lever + self.a * big_d;
            -self.c_rho * r_a * big_d / (p * p)
        } else {
            let m = lever - self.a * big_d;
            -(m * m) / (self.c_rho * r_a * big_d)
        }
    }

    /// The setup this contact was made from.
    #[must_use]
    pub fn setup(&self) -> &ContactSetup {
        &self.setup
    }

    /// β = atan(l / (r − δ_r(0) + h)) \[rad\], (17).
    #[must_use]
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// L = (r − δ_r(0) + h) / cos β \[mm\], (18): distance from the COM to the
    /// finger centre.
    #[must_use]
    pub fn big_l(&self) -> f64 {
        self.big_l
    }

    /// a = √((L − h)/(L + h)), (47) and (49).
    #[must_use]
    pub fn a(&self) -> f64 {
        self.a
    }

    /// h / √(L² − h²), the factor in front of f(0) − f(θ) in (35) and (37).
    #[must_use]
    pub fn kappa(&self) -> f64 {
        self.kappa
    }

    /// f(θ) of (36), where defined (r_a(θ) > 0 and 1 + cos(β − θ) ≠ 0).
    #[must_use]
    pub fn f(&self, theta: f64) -> Option<f64> {
        let x = ((self.beta - theta) / 2.0).tan();
        let v = ((x + self.a) / (x - self.a)).abs().ln();
        v.is_finite().then_some(v)
    }

    /// The state at θ \[rad\].
    #[must_use]
    pub fn state(&self, theta: f64) -> ContactState {
        let (s, c) = theta.sin_cos();
        self.state_sc(theta, s, c)
    }

    /// The state at θ, given sin θ and cos θ (shared by all contacts of a grasp).
    #[must_use]
    #[inline]
    pub fn state_sc(&self, theta: f64, sin_t: f64, cos_t: f64) -> ContactState {
        let st = &self.setup;
        // L sin(β − θ), from L cos β = d0 and L sin β = l.
        let lever = st.l * cos_t - self.d0 * sin_t;
        let r_a = self.r_a(sin_t, cos_t); // (28)
        let delta_r = st.fingertip.radius - r_a; // (29)
        if r_a <= 0.0 {
            return ContactState {
                theta,
                r_a,
                delta_r,
                lever,
                delta_phi: None,
                phi: None,
                f_r: st.fingertip.radial_force(delta_r),
                f_phi: None,
                regime: Regime::CentreInside,
            };
        }
        // tan((β − θ)/2) = x = sin u / (1 + cos u) = lever / (L + L cos u),
        // u = β − θ, with cos u > h/L > 0 here; and
        // f(0) − f(θ) = ln |g0 ρ(θ)| of (36), ρ = (x − a)/(x + a).
        let big_d = self.big_l + r_a + st.h;
        let df = (self.g0 * self.rho(r_a, lever, big_d)).ln();
        let increment = self.kappa * df; // Δδ_φ(θ), (37)
        let delta_phi = st.delta_phi0 + increment; // (30)
        let phi = st.phi0 + theta + increment; // (30), (35)
        let (f_r, f_phi, regime) = if delta_r <= 0.0 {
            (0.0, Some(0.0), Regime::Separated)
        } else {
            match st
                .fingertip
                .shear_force_with(self.shear_c, delta_r, phi, delta_phi)
            {
                Ok(f) => (
                    st.fingertip.radial_force(delta_r),
                    Some(f),
                    Regime::Touching,
                ),
                Err(ForceDomain::BaseReached) => (
                    st.fingertip.radial_force(delta_r),
                    None,
                    Regime::BaseReached,
                ),
                Err(ForceDomain::CentreInside) => (
                    st.fingertip.radial_force(delta_r),
                    None,
                    Regime::CentreInside,
                ),
            }
        };
        ContactState {
            theta,
            r_a,
            delta_r,
            lever,
            delta_phi: Some(delta_phi),
            phi: Some(phi),
            f_r,
            f_phi,
            regime,
        }
    }

    /// This contact's terms of M_r (26) and M_φ (27) at θ [N·mm], given sin θ
    /// and cos θ: the arithmetic of [`Self::state_sc`] without the rest of
    /// the state. `None` where F_φ is undefined (centre inside, base reached)
    /// or a term overflows `f64`.
    #[inline]
    pub fn moment_terms(&self, theta: f64, sin_t: f64, cos_t: f64) -> Option<(f64, f64)> {
        let st = &self.setup;
        let lever = st.l * cos_t - self.d0 * sin_t;
        let r_a = self.r_a(sin_t, cos_t);
        if r_a <= 0.0 {
            return None;
        }
        let delta_r = st.fingertip.radius - r_a;
        if delta_r <= 0.0 {
            return Some((0.0, 0.0));
        }
        let big_d = self.big_l + r_a + st.h;
        let increment = self.kappa * (self.g0 * self.rho(r_a, lever, big_d)).ln();
        let phi = st.phi0 + theta + increment;
        let f_phi = st
            .fingertip
            .shear_force_with(self.shear_c, delta_r, phi, st.delta_phi0 + increment)
            .ok()?;
        let terms = (lever * st.fingertip.radial_force(delta_r), -st.h * f_phi);
        (terms.0.is_finite() && terms.1.is_finite()).then_some(terms)
    }

    /// The contact forces at θ = 0 (the preload), in the contact frame.
    #[must_use]
    pub fn preload_forces(&self) -> ContactForces {
        let s = self.state(0.0);
        ContactForces {
            f_r: s.f_r,
            f_phi: s.f_phi.unwrap_or(0.0),
        }
    }

    /// dφ/dθ = 1 + h / r_a(θ), (34); where r_a > 0.
    #[must_use]
    pub fn dphi_dtheta(&self, state: &ContactState) -> Option<f64> {
        (state.r_a > 0.0).then(|| 1.0 + self.setup.h / state.r_a)
    }

    /// dδ_φ/dθ = h / r_a(θ), from (31) and (34); where r_a > 0.
    #[must_use]
    pub fn ddelta_phi_dtheta(&self, state: &ContactState) -> Option<f64> {
        (state.r_a > 0.0).then(|| self.setup.h / state.r_a)
    }

    /// g(θ) of (43).
    #[must_use]
    pub fn lemma1_g(&self, theta: f64) -> f64 {
        let q6 = (self.setup.fingertip.radius + self.setup.h) / (6.0 * self.big_l);
        let c = (self.beta - theta).cos();
        (c - q6).powi(2) - q6 * q6 - 2.0 / 3.0
    }

    /// d/dθ of this contact's term of M_r (26) \[N·mm/rad\], exactly:
    /// 3 k_r π L² δ_r g(θ) while touching, 0 when separated.
    ///
    /// The paper prints (42) with the prefactor k_r π δ_r / 3 instead of
    /// 3 k_r π L² δ_r ([`Self::dmoment_r_dtheta_as_printed`]); both are
    /// positive, so the sign argument of Lemma 1 stands.
    #[must_use]
    pub fn dmoment_r_dtheta(&self, theta: f64) -> f64 {
        let s = self.state(theta);
        if s.delta_r <= 0.0 {
            return 0.0;
        }
        let k_r = self.setup.fingertip.k_r;
        3.0 * k_r * PI * self.big_l * self.big_l * s.delta_r * self.lemma1_g(theta)
    }

    /// (42) exactly as printed: (k_r π δ_r / 3) g(θ) \[N·mm/rad\]. Wrong by the
    /// factor 1/(9 L²); kept to show the difference.
    #[must_use]
    pub fn dmoment_r_dtheta_as_printed(&self, theta: f64) -> f64 {
        let s = self.state(theta);
        if s.delta_r <= 0.0 {
            return 0.0;
        }
        self.setup.fingertip.k_r * PI * s.delta_r / 3.0 * self.lemma1_g(theta)
    }

    /// The braced factor of (51) and (52):
    ///
    /// δ_φ {(2φ − π)(r_a + h) − L sin(β − θ) φ (π − φ)} + φ (π − φ) h.
    ///
    /// Theorem 2 asks it to be > 0. `None` where φ, δ_φ are undefined.
    #[must_use]
    pub fn theorem2_lhs(&self, state: &ContactState) -> Option<f64> {
        let phi = state.phi?;
        let dphi = state.delta_phi?;
        let h = self.setup.h;
        let w = phi * (PI - phi);
        Some(dphi * ((2.0 * phi - PI) * (state.r_a + h) - state.lever * w) + w * h)
    }

    /// dF_φ/dθ \[N/rad\] by (52): (2/3) k_φ π r³ / (r_a φ (π − φ))² × (51)'s
    /// braced factor. Where touching (0 when separated), and `None` where
    /// it overflows `f64` (φ within rounding of 0 or π).
    #[must_use]
    pub fn dshear_dtheta(&self, state: &ContactState) -> Option<f64> {
        match state.regime {
            Regime::Separated => Some(0.0),
            Regime::Touching => {
                let phi = state.phi?;
                let w = state.r_a * phi * (PI - phi);
                let d = self.shear_c / (w * w) * self.theorem2_lhs(state)?;
                d.is_finite().then_some(d)
            }
            _ => None,
        }
    }

    /// This contact's valid range of θ around 0, solved from (40) (which
    /// contains (47)), 0 < φ(θ) < π, −π < δ_φ(θ) < π and, for a finite face,
    /// the face's ends. `contact` is the index written into the ends.
    #[must_use]
    pub fn valid_range(&self, contact: usize) -> ValidRange {
        let st = &self.setup;
        let r = st.fingertip.radius;
        let h = st.h;
        let end = |theta, bound| RangeEnd {
            theta,
            bound,
            contact,
        };
        // (40): h/L < cos(β − θ) < (r + h)/L. u_l = acos(h/L) and
        // u_u = acos((r + h)/L) as angles of right triangles, from
        // L² − h² and L² − (r + h)² = l² − δ_r(0) (r + h + d0) without
        // cancellation.
        let u_l = self.l2_minus_h2.sqrt().atan2(h);
        let l2_minus_rh2 = st.l * st.l - st.delta_r0 * (r + h + self.d0);
        let mut range = if l2_minus_rh2 <= 0.0 {
            ValidRange {
                lo: end(self.beta - u_l, Bound::CentreOnFace),
                hi: end(self.beta + u_l, Bound::CentreOnFace),
            }
        } else {
            let u_u = l2_minus_rh2.sqrt().atan2(r + h);
            if self.beta >= 0.0 {
                ValidRange {
                    lo: end(self.beta - u_l, Bound::CentreOnFace),
                    hi: end((self.beta - u_u).max(0.0), Bound::ContactLoss),
                }
            } else {
                ValidRange {
                    lo: end((self.beta + u_u).min(0.0), Bound::ContactLoss),
                    hi: end(self.beta + u_l, Bound::CentreOnFace),
                }
            }
        };
        // φ and δ_φ increase strictly with θ on (40) (Lemma 2 and (34)), and s
        // decreases, so each further condition cuts at most one crossing per side.
        let phi = |s: &ContactState| s.phi;
        let dphi = |s: &ContactState| s.delta_phi;
        let lever = |s: &ContactState| Some(-s.lever);
        let mut cuts: Vec<(Bound, &Quantity, f64, f64)> = vec![
            (Bound::FingertipBase, &phi, 0.0, PI),
            (Bound::ShearLimit, &dphi, -PI, PI),
        ];
        if let Some((s_min, s_max)) = st.face_extent {
            cuts.push((Bound::FaceEnd, &lever, -s_max, -s_min));
        }
        for (bound, value, low, high) in cuts {
            let below = |t: f64| value(&self.state(t)).is_none_or(|v| v <= low);
            let above = |t: f64| value(&self.state(t)).is_none_or(|v| v >= high);
            let t_lo = crossing(range.lo.theta, 0.0, below);
            if t_lo > range.lo.theta {
                range.lo = end(t_lo, bound);
            }
            let t_hi = crossing(range.hi.theta, 0.0, above);
            if t_hi < range.hi.theta {
                range.hi = end(t_hi, bound);
            }
        }
        range
    }
}

/// A monotone quantity of a contact state, `None` where undefined.
type Quantity = dyn Fn(&ContactState) -> Option<f64>;

/// The point between `outer` (a range end) and `inner` (= 0, where the
/// predicate is false) at which the monotone predicate `bad` stops holding,
/// found by bisection to the last bit. Returns `outer` when `bad` holds
/// nowhere strictly inside.
fn crossing(outer: f64, inner: f64, bad: impl Fn(f64) -> bool) -> f64 {
    let (mut b, mut g) = (outer, inner); // bad side, good side
    if !bad(b) {
        // The condition holds right up to the end; check just inside it too.
        return outer;
    }
    for _ in 0..200 {
        let m = 0.5 * (b + g);
        if m == b || m == g {
            break;
        }
        if bad(m) { b = m } else { g = m }
    }
    if b == outer { outer } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ex1_contact1() -> SoftContact {
        SoftContact::new(ContactSetup::new(
            Fingertip::PAPER,
            50.0,
            50.0,
            PI / 2.0,
            2.0,
            10f64.to_radians(),
        ))
        .unwrap()
    }

    #[test]
    fn beta_and_l_of_17_18_for_example_1() {
        let c = ex1_contact1();
        // (17): β = atan(50 / 58); (18): L = 58 / cos β = √(58² + 50²).
        assert!((c.beta() - (50.0f64 / 58.0).atan()).abs() < 1e-15);
        assert!((c.big_l() - (58.0f64 * 58.0 + 2500.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn state_at_zero_is_the_preload() {
        let s = ex1_contact1().state(0.0);
        assert!((s.delta_r - 2.0).abs() < 1e-12);
        assert!((s.delta_phi.unwrap() - 10f64.to_radians()).abs() < 1e-15);
        assert!((s.phi.unwrap() - PI / 2.0).abs() < 1e-15);
        assert_eq!(s.regime, Regime::Touching);
    }

    #[test]
    fn closed_form_f_difference_matches_36_evaluated_directly() {
        let c = ex1_contact1();
        let theta = 0.013;
        let via_state = c.state(theta).delta_phi.unwrap() - 10f64.to_radians();
        let direct = c.kappa() * (c.f(0.0).unwrap() - c.f(theta).unwrap());
        // Two evaluations of the same logarithms, differently grouped: rounding only.
        assert!((via_state - direct).abs() < 1e-13);
    }

    #[test]
    fn a_zero_preload_touches_at_the_end_of_its_range() {
        let c = SoftContact::new(ContactSetup::new(
            Fingertip::PAPER,
            50.0,
            50.0,
            PI / 2.0,
            0.0,
            0.0,
        ))
        .unwrap();
        let r = c.valid_range(0);
        assert_eq!(r.hi.theta, 0.0);
        assert_eq!(r.hi.bound, Bound::ContactLoss);
        assert!(!r.contains(0.0));
    }
}
