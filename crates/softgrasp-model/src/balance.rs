//! Balanced preloads: δ_r(0) and δ_φ(0) that make (15)–(16) hold with the
//! object's weight at θ = 0.
//!
//! The paper's examples give M(0) = 0 but leave a net force (example 1:
//! (0, −6.15) N before the weight), because (15) has no gravity term. This
//! module solves the preloads instead.
//!
//! # The equations
//!
//! At θ = 0 contact i sits at p_i = h_i n_i + l_i t_i and pushes the object
//! with −F_r,i n_i − F_φ,i t_i (the [crate conventions](crate#conventions)).
//! With the weight W = m g d, d the unit direction of gravity in the object
//! frame, the balance (2)–(3) reads
//!
//! Σ_i (F_r,i n_i + F_φ,i t_i) = W,  Σ_i (l_i F_r,i − h_i F_φ,i) = 0,
//!
//! three equations linear in the forces; p_i × (−F_r n_i − F_φ t_i) =
//! l_i F_r,i − h_i F_φ,i is (26)–(27) at θ = 0. The first contact's δ_r(0)
//! is the grip and stays as given, so its F_r,1 (13) is fixed; the unknowns
//! are F_r,i of the other contacts and F_φ,i of every contact, 2n − 1 of
//! them. Two contacts give three equations in three unknowns, solved
//! exactly. With three or more contacts the forces are those of least
//! change: they minimise the Euclidean norm of the change of the unknown
//! forces \[N\] from the forces of the given preloads ([`LEAST_CHANGE_NORM`]),
//! x = x₀ + Aᵀ (A Aᵀ)⁻¹ (b − A x₀). For two contacts the same formula is the
//! exact solution, A being square.
//!
//! The preloads follow from the forces by inverting (13) and (14):
//! δ_r = √(F_r / (k_r π)) and δ_φ = F_φ φ (π − φ) (r − δ_r) / ((2/3) k_φ π r³).
//! φ(0) stays as given: the solve changes the deformation, not where on the
//! fingertip the contact is, so the fingertip base (φ → 0 or π) cannot be
//! reached by it.

use crate::error::{InputError, show_exact};
use crate::hard::{EquilibriumResidual, STANDARD_GRAVITY, equilibrium_residual_with};
use crate::scene::Scene;
use crate::vec2::Vec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The norm in which the preloads of three or more contacts change least.
pub const LEAST_CHANGE_NORM: &str = "the Euclidean norm of the change in the solved contact \
     forces [N] (F_r of the second and later contacts, F_phi of every contact)";

/// Gravity in the object's frame at θ = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gravity {
    /// g \[m/s²\]; the weight is m g \[N\] for m in kg. ≥ 0; 0 balances the
    /// contact forces alone, (15)–(16) as the paper writes them.
    pub g_m_per_s2: f64,
    /// Direction of gravity in the object frame at θ = 0 \[deg\],
    /// counter-clockwise from +x; −90 is along −y.
    pub direction_deg: f64,
}

impl Default for Gravity {
    /// [`STANDARD_GRAVITY`] along −y, the weight (2) uses.
    fn default() -> Self {
        Self {
            g_m_per_s2: STANDARD_GRAVITY,
            direction_deg: -90.0,
        }
    }
}

impl Gravity {
    /// The weight m g d \[N\] of a mass \[kg\], in the object frame.
    #[must_use]
    pub fn weight(&self, mass: f64) -> Vec2 {
        Vec2::from_angle(self.direction_deg.to_radians()) * (mass * self.g_m_per_s2)
    }

    /// Checks both fields; the error names the field.
    pub fn validate(&self) -> Result<(), InputError> {
        if !(self.g_m_per_s2.is_finite() && self.g_m_per_s2 >= 0.0) {
            return Err(InputError::new(
                "g",
                show_exact(self.g_m_per_s2),
                "must be a finite number >= 0 m/s^2",
            ));
        }
        if !self.direction_deg.is_finite() {
            return Err(InputError::new(
                "gravity_deg",
                show_exact(self.direction_deg),
                "must be a finite number of degrees",
            ));
        }
        Ok(())
    }
}

/// A scene with balanced preloads, and how well it balances.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Balanced {
    /// The scene with the solved `delta_r0` (second and later contacts) and
    /// `delta_phi0_deg` (every contact); everything else as given.
    pub scene: Scene,
    /// (2)–(3) recomputed from the balanced scene: Σ f_i + m g d \[N\] and
    /// Σ p_i × f_i \[N·mm\].
    pub residual: EquilibriumResidual,
    /// Whether the preloads are the least change of [`LEAST_CHANGE_NORM`]
    /// (three or more contacts) rather than the one exact solution.
    pub least_change: bool,
}

/// The scene's preloads solved so that (15)–(16) hold with the weight of
/// `gravity` at θ = 0 (see the [module docs](self)).
///
/// Errors are one line naming the contact: a contact that would have to
/// pull (F_r ≤ 0: it is lost, δ_r ≤ 0) or push its centre onto the face
/// (δ_r ≥ r), a shear beyond ±180°, friction exceeded (|F_φ| > μ F_r) at a
/// contact that gives `mu`, or contacts that cannot balance every direction.
pub fn balance(scene: &Scene, gravity: Gravity) -> Result<Balanced, InputError> {
    gravity.validate()?;
    let n = scene.contacts.len();
    if n < 2 {
        return Err(InputError::new(
            "contacts",
            format!("{n} contact"),
            "balance needs at least two contacts: one contact's forces have no moment-free \
             way to carry a weight and its own grip",
        ));
    }
    let weight = gravity.weight(scene.mass);
    let given = preload_forces(scene);
    let mut forces = solve_forces(scene, weight, &given, &given)?;
    let mut best = build(scene, &forces)?;
    let mut best_res = residual(&best, weight);
    // The preloads pass through degrees and square roots on their way into
    // the scene; the least-change correction from the forces that the scene
    // actually has removes what that rounding left, and stays in the row
    // space of A, so the solution is still the least change from the given
    // forces.
    for _ in 0..3 {
        let have = preload_forces(&best);
        forces = solve_forces(&best, weight, &have, &have)?;
        let next = build(scene, &forces)?;
        let res = residual(&next, weight);
        if size(&res) < size(&best_res) {
            best = next;
            best_res = res;
        } else {
            break;
        }
    }
    Ok(Balanced {
        scene: best,
        residual: best_res,
        least_change: n > 2,
    })
}

/// (F_r, F_φ) \[N\] of each contact at θ = 0.
fn preload_forces(scene: &Scene) -> Vec<(f64, f64)> {
    scene
        .grasp()
        .contacts()
        .iter()
        .map(|c| {
            let f = c.preload_forces();
            (f.f_r, f.f_phi)
        })
        .collect()
}

fn size(r: &EquilibriumResidual) -> f64 {
    r.force.norm() + r.moment.abs()
}

/// (2)–(3) with `weight` for a scene's θ = 0 forces.
fn residual(scene: &Scene, weight: Vec2) -> EquilibriumResidual {
    equilibrium_residual_with(&scene.grasp().hard_contacts(), weight)
}

/// The unknown forces x = (F_r,2 … F_r,n, F_φ,1 … F_φ,n) of least change from
/// `from`, with F_r,1 taken from `fixed`. Returns (F_r, F_φ) per contact.
fn solve_forces(
    scene: &Scene,
    weight: Vec2,
    fixed: &[(f64, f64)],
    from: &[(f64, f64)],
) -> Result<Vec<(f64, f64)>, InputError> {
    let setups = &scene.contacts;
    let n = setups.len();
    // Columns of A: one per unknown, (x, y, moment) rows.
    let mut cols: Vec<[f64; 3]> = Vec::with_capacity(2 * n - 1);
    let mut x0: Vec<f64> = Vec::with_capacity(2 * n - 1);
    for (i, s) in setups.iter().enumerate().skip(1) {
        let nv = s.normal();
        cols.push([nv.x, nv.y, s.l]);
        x0.push(from[i].0);
    }
    for (i, s) in setups.iter().enumerate() {
        let t = s.tangent();
        cols.push([t.x, t.y, -s.h]);
        x0.push(from[i].1);
    }
    let s1 = &setups[0];
    let f_r1 = fixed[0].0;
    let n1 = s1.normal();
    let b = [weight.x - n1.x * f_r1, weight.y - n1.y * f_r1, -s1.l * f_r1];
    // e = b − A x₀, and A Aᵀ.
    let mut e = b;
    let mut aat = [[0.0; 3]; 3];
    for (c, &x) in cols.iter().zip(&x0) {
        for r in 0..3 {
            e[r] -= c[r] * x;
            for q in 0..3 {
                aat[r][q] += c[r] * c[q];
            }
        }
    }
    let y = solve3(aat).map(|inv| {
        let mut y = [0.0; 3];
        for r in 0..3 {
            for q in 0..3 {
                y[r] += inv[r][q] * e[q];
            }
        }
        y
    });
    let Some(y) = y else {
        return Err(InputError::new(
            "contacts",
            "",
            "no balanced preload: the contacts' normals, tangents and moment arms do not span \
             both force directions and the moment (are all contacts on parallel faces at one offset?)",
        ));
    };
    let x: Vec<f64> = cols
        .iter()
        .zip(&x0)
        .map(|(c, &x)| x + c[0] * y[0] + c[1] * y[1] + c[2] * y[2])
        .collect();
    let mut out = Vec::with_capacity(n);
    out.push((f_r1, x[n - 1]));
    for i in 1..n {
        out.push((x[i - 1], x[n - 1 + i]));
    }
    Ok(out)
}

/// The inverse of a symmetric positive semi-definite 3 × 3 matrix, or
/// `None` when it is singular to rounding: a pivot below 1e-12 of the
/// largest diagonal entry means the contacts' columns are dependent to
/// about the square root of `f64`'s precision, where a solve would amplify
/// rounding into forces of no meaning.
fn solve3(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let scale = m[0][0].max(m[1][1]).max(m[2][2]);
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let mut a = m;
    let mut inv = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for col in 0..3 {
        let p = (col..3)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        if a[p][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, p);
        inv.swap(col, p);
        let d = a[col][col];
        for q in 0..3 {
            a[col][q] /= d;
            inv[col][q] /= d;
        }
        for r in 0..3 {
            if r != col {
                let f = a[r][col];
                for q in 0..3 {
                    a[r][q] -= f * a[col][q];
                    inv[r][q] -= f * inv[col][q];
                }
            }
        }
    }
    Some(inv)
}

/// The scene with the preloads of `forces` (F_r, F_φ per contact).
fn build(scene: &Scene, forces: &[(f64, f64)]) -> Result<Scene, InputError> {
    let mut spec = scene.spec.clone();
    // The radial preloads first: a contact lost or pushed through is the
    // primary failure, and the shear of (14) depends on δ_r.
    let mut delta_r = Vec::with_capacity(forces.len());
    for (i, (s, &(f_r, _))) in scene.contacts.iter().zip(forces).enumerate() {
        let tip = s.fingertip;
        let who = format!("contact {}", i + 1);
        if i == 0 {
            delta_r.push(s.delta_r0);
            continue;
        }
        if f_r.is_nan() || f_r <= 0.0 {
            return Err(InputError::new(
                format!("contacts[{i}].delta_r0"),
                "",
                format!(
                    "no balanced preload: {who} would have to pull, F_r = {} N <= 0, so it \
                     loses contact (delta_r <= 0)",
                    show_exact(f_r)
                ),
            ));
        }
        let d = (f_r / (tip.k_r * PI)).sqrt();
        if d.is_nan() || d >= tip.radius {
            return Err(InputError::new(
                format!("contacts[{i}].delta_r0"),
                "",
                format!(
                    "no balanced preload: {who} would need F_r = {} N, delta_r = {} mm, \
                     not below the fingertip radius {} mm (the finger centre reaches the face)",
                    show_exact(f_r),
                    show_exact(d),
                    show_exact(tip.radius)
                ),
            ));
        }
        delta_r.push(d);
    }
    for (i, ((s, c), (&(_, f_phi), &dr))) in scene
        .contacts
        .iter()
        .zip(&mut spec.contacts)
        .zip(forces.iter().zip(&delta_r))
        .enumerate()
    {
        let tip = s.fingertip;
        let who = format!("contact {}", i + 1);
        let f_r = tip.radial_force(dr);
        if let Some(mu) = s.mu {
            if f_phi.abs() > mu * f_r {
                return Err(InputError::new(
                    format!("contacts[{i}].mu"),
                    show_exact(mu),
                    format!(
                        "no balanced preload within friction: {who} would need |F_phi| = {} N \
                         against mu F_r = {} N",
                        show_exact(f_phi.abs()),
                        show_exact(mu * f_r)
                    ),
                ));
            }
        }
        let w = s.phi0 * (PI - s.phi0);
        let delta_phi = f_phi * w * (tip.radius - dr) / tip.shear_coefficient();
        if delta_phi.is_nan() || delta_phi.abs() >= PI {
            return Err(InputError::new(
                format!("contacts[{i}].delta_phi0_deg"),
                "",
                format!(
                    "no balanced preload: {who} would need F_phi = {} N, a shear delta_phi = {} \
                     deg beyond +-180",
                    show_exact(f_phi),
                    show_exact(delta_phi.to_degrees())
                ),
            ));
        }
        if i > 0 {
            c.delta_r0 = dr;
        }
        c.delta_phi0_deg = delta_phi.to_degrees();
    }
    Scene::from_spec(spec).map_err(|e| {
        InputError::new(
            e.field.clone(),
            e.value.clone(),
            format!("the balanced scene is not valid: {}", e.allowed),
        )
    })
}
