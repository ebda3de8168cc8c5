//! Every condition and verdict of a scene, in words and numbers
//! (`softgrasp check`, and the per-example part of `softgrasp paper`).

use crate::number::sig;
use softgrasp_model::stability::MomentEquilibrium;
use softgrasp_model::stability::{self, StabilityReport};
use softgrasp_model::{Bound, RangeEnd, Scene, Verdict};
use std::fmt::Write as _;

/// Degrees with 4 decimals.
#[must_use]
pub fn deg(rad: f64) -> String {
    format!("{:.4}", rad.to_degrees())
}

/// One end of a valid range in words. A lost contact is the upper bound
/// of (39)/(40) on θ on every face, so its words name the inequality, not a
/// side of the object, which would read wrong for a contact on the left.
#[must_use]
pub fn range_end(e: &RangeEnd) -> String {
    let why = match e.bound {
        Bound::ContactLoss => "contact lost, delta_r -> 0 ((39)/(40), delta_r > 0)",
        b => b.describe(),
    };
    format!("{} deg (contact {}: {})", deg(e.theta), e.contact + 1, why)
}

/// A verdict in words, with the rounding bound when it is at the boundary.
fn verdict_word<E>(v: &Verdict<E>) -> String {
    v.describe()
}

/// The stability report of a scene.
#[must_use]
pub fn report_of(scene: &Scene) -> StabilityReport {
    stability::report(scene.grasp(), scene.mass)
}

/// The text of `softgrasp check` for a scene.
#[must_use]
pub fn check_text(scene: &Scene) -> String {
    let g = scene.grasp();
    let rep = report_of(scene);
    let mut o = String::new();
    equilibrium_first_line(&mut o, &rep);
    let _ = writeln!(
        o,
        "scene {}: {} contact(s), mass {} kg, inertia {} kg*mm^2 about the COM",
        scene.name,
        g.contacts().len(),
        sig(scene.mass, 4),
        sig(scene.inertia, 5)
    );
    contact_lines(&mut o, scene);
    range_lines(&mut o, scene, &rep);
    soft_verdict_lines(&mut o, &rep);
    hard_verdict_lines(&mut o, &rep);
    equilibrium_line(&mut o, &rep);
    about_equilibrium_lines(&mut o, scene, &rep);
    o
}

/// Whether θ = 0 is an equilibrium, before anything else: the verdicts
/// below are about θ = 0 and mean little where the object does not rest.
fn equilibrium_first_line(o: &mut String, rep: &StabilityReport) {
    let f = rep.equilibrium.force;
    // Below a nanonewton the net force is what `softgrasp balance` leaves:
    // rounding, not a missing preload.
    let force = if f.norm() <= 1e-9 {
        format!(
            "the contact forces balance the weight (net ({}, {}) N)",
            sig(f.x, 3),
            sig(f.y, 3)
        )
    } else {
        format!(
            "with the weight the contact forces leave ({}, {}) N (softgrasp balance solves preloads that cancel it)",
            sig(f.x, 5),
            sig(f.y, 5)
        )
    };
    let text = match &rep.moment_equilibrium {
        MomentEquilibrium::AtZero | MomentEquilibrium::NotSought => format!(
            "in moment equilibrium at theta = 0 (M(0) = {} N*mm, zero within rounding); {force}",
            sig(rep.m_at_zero, 4)
        ),
        MomentEquilibrium::Found { theta_deg, .. } => format!(
            "NOT in equilibrium at theta = 0 (M(0) = {} N*mm); M = 0 at theta* = {} deg in the valid range, where the object comes to rest (K, period and verdicts about theta* follow the theta = 0 ones); {force}",
            sig(rep.m_at_zero, 4),
            sig(*theta_deg, 6)
        ),
        MomentEquilibrium::NoRootInRange {
            m_min_nmm,
            m_max_nmm,
        } => format!(
            "NOT in equilibrium anywhere in the valid range: M(0) = {} N*mm and M keeps one sign ({} .. {} N*mm); {force}",
            sig(rep.m_at_zero, 4),
            sig(*m_min_nmm, 5),
            sig(*m_max_nmm, 5)
        ),
    };
    let _ = writeln!(o, "equilibrium: {text}");
}

/// When M(0) ≠ 0 and θ* was found: K, the period and the verdicts about θ*.
fn about_equilibrium_lines(o: &mut String, scene: &Scene, rep: &StabilityReport) {
    let MomentEquilibrium::Found {
        theta_deg,
        stiffness,
        about,
    } = &rep.moment_equilibrium
    else {
        return;
    };
    let t = theta_deg.to_radians();
    let period = scene.grasp().small_oscillation_period_at(scene.inertia, t);
    let k = match stiffness {
        Some(k) => format!("K = -dM/dtheta = {} N*mm/rad", sig(*k, 6)),
        None => "K undefined".to_string(),
    };
    let p = match period {
        Some(p) => format!(
            "small-oscillation period {} ms ({} Hz)",
            sig(p * 1e3, 5),
            sig(1.0 / p, 4)
        ),
        None => "not restoring, so no oscillation".to_string(),
    };
    let _ = writeln!(
        o,
        "about theta* = {} deg: {k}; {p}; valid range measured from theta*: {} .. {}",
        sig(*theta_deg, 6),
        range_end(&about.range.lo),
        range_end(&about.range.hi)
    );
    let ms = about.moment_stability.evidence();
    let _ = writeln!(
        o,
        "about theta*: moment stability (5) {} (largest M/(theta - theta*) = {} N*mm/rad)",
        verdict_word(&about.moment_stability),
        sig(ms.max_m_over_theta, 5)
    );
    for (i, v) in about.lemma1.iter().enumerate() {
        let _ = writeln!(
            o,
            "about theta*: Lemma 1 (41), contact {}: {}",
            i + 1,
            verdict_word(v)
        );
    }
    for (i, v) in about.theorem2_condition.iter().enumerate() {
        let _ = writeln!(
            o,
            "about theta*: Theorem 2 condition (51), contact {}: {}",
            i + 1,
            verdict_word(v)
        );
    }
    let _ = writeln!(
        o,
        "about theta*: Theorem 1 (9) with the forces at theta*: {}",
        verdict_word(&about.theorem1)
    );
}

/// Each contact's geometry and its state at θ = 0.
fn contact_lines(o: &mut String, scene: &Scene) {
    let g = scene.grasp();
    for (i, c) in g.contacts().iter().enumerate() {
        let s = c.setup();
        let st = c.state(0.0);
        let _ = writeln!(
            o,
            "contact {}: face normal at {} deg, l = {} mm, h = {} mm; beta = {} deg (17), L = {} mm (18); \
             at theta = 0: delta_r = {} mm, phi = {} deg, delta_phi = {} deg, F_r = {} N, F_phi = {} N",
            i + 1,
            sig(s.face_angle.to_degrees(), 6),
            sig(s.l, 6),
            sig(s.h, 6),
            deg(c.beta()),
            sig(c.big_l(), 6),
            sig(st.delta_r, 6),
            sig(s.phi0.to_degrees(), 6),
            sig(s.delta_phi0.to_degrees(), 6),
            sig(st.f_r, 5),
            sig(st.f_phi.unwrap_or(0.0), 5)
        );
    }
}

/// The valid range, M(0), the stiffness and the small-oscillation period.
fn range_lines(o: &mut String, scene: &Scene, rep: &StabilityReport) {
    let g = scene.grasp();
    let _ = writeln!(
        o,
        "valid range of theta: {} .. {}",
        range_end(&rep.range.lo),
        range_end(&rep.range.hi)
    );
    let _ = writeln!(o, "M(0) = {} N*mm", sig(rep.m_at_zero, 4));
    match rep.stiffness {
        Some(k) => {
            let period = g.small_oscillation_period(scene.inertia);
            let _ = writeln!(
                o,
                "stiffness K = -dM/dtheta at 0 = {} N*mm/rad ({} N*m/rad){}{}",
                sig(k, 6),
                sig(k * 1e-3, 6),
                match period {
                    Some(t) => format!(
                        "; small-oscillation period 2*pi*sqrt(I/K) = {} ms ({} Hz)",
                        sig(t * 1e3, 5),
                        sig(1.0 / t, 4)
                    ),
                    None => "; not restoring, so no oscillation".to_string(),
                },
                if matches!(rep.moment_equilibrium, MomentEquilibrium::Found { .. }) {
                    " (theta = 0 is not an equilibrium: see theta* below)"
                } else {
                    ""
                }
            );
        }
        None => {
            let _ = writeln!(o, "stiffness K: undefined at theta = 0");
        }
    }
}

/// The soft-finger verdicts: (5), Lemmas 1 and 2, (51) and Theorem 2.
fn soft_verdict_lines(o: &mut String, rep: &StabilityReport) {
    let ms = rep.moment_stability.evidence();
    let _ = writeln!(
        o,
        "moment stability (5), M(theta)*theta < 0 over the valid range: {} (largest M/theta = {} N*mm/rad at theta = {} deg; {} samples)",
        verdict_word(&rep.moment_stability),
        sig(ms.max_m_over_theta, 5),
        deg(ms.at_theta),
        stability::SAMPLES
    );
    for (i, v) in rep.lemma1.iter().enumerate() {
        let e = v.evidence();
        let _ = writeln!(
            o,
            "Lemma 1 (41), contact {}: {} (largest dM_r{}/dtheta = {} N*mm/rad at theta = {} deg; g at the ends of (40): {} and {}, (r+h)/L = {})",
            i + 1,
            verdict_word(v),
            i + 1,
            sig(e.max_dmoment_r, 5),
            deg(e.at_theta),
            sig(e.g_upper, 5),
            sig(e.g_lower, 5),
            sig(e.q, 5)
        );
    }
    for (i, v) in rep.lemma2.iter().enumerate() {
        let e = v.evidence();
        let _ = writeln!(
            o,
            "Lemma 2, contact {}: {} (smallest d(delta_phi)/dtheta = h/r_a = {}, smallest dphi/dtheta = {})",
            i + 1,
            verdict_word(v),
            sig(e.min_ddelta_phi, 5),
            sig(e.min_dphi, 5)
        );
    }
    for (i, v) in rep.theorem2_condition.iter().enumerate() {
        let e = v.evidence();
        let _ = writeln!(
            o,
            "Theorem 2 condition (51), contact {}: {} over the valid range (smallest left side {} at theta = {} deg; {} at theta = 0)",
            i + 1,
            verdict_word(v),
            sig(e.min_lhs, 5),
            deg(e.at_theta),
            sig(e.lhs_at_zero, 5)
        );
    }
    let _ = writeln!(
        o,
        "Theorem 2: {}",
        if rep.theorem2_applies {
            "applies (M(0) = 0, Lemma 1 and (51) at every contact), so the grasp is moment stable"
        } else if rep.theorem2_at_boundary {
            "at the boundary, within rounding (M(0) = 0 and no hypothesis fails, but Lemma 1 or (51) is at the boundary at a contact, with the bound above); it is a sufficient condition only"
        } else {
            "does not apply (it needs M(0) = 0, Lemma 1 and (51) at every contact); it is a sufficient condition only"
        }
    );
}

/// The hard-finger verdicts with the θ = 0 forces: Theorem 1, (10), (12)
/// and the friction cone (1).
fn hard_verdict_lines(o: &mut String, rep: &StabilityReport) {
    let t1 = rep.theorem1.evidence();
    let _ = writeln!(
        o,
        "hard finger, the theta = 0 forces held invariant: Theorem 1 (9) {}: sum p_i.f_i = {} N*mm (must be > 0); M_h(theta) = {} sin(theta) N*mm",
        verdict_word(&rep.theorem1),
        sig(t1.sum_p_dot_f, 5),
        sig(-t1.sum_p_dot_f, 5)
    );
    let c10: Vec<String> = rep
        .condition10
        .evidence()
        .p_dot_f
        .iter()
        .map(|v| sig(*v, 5))
        .collect();
    let _ = writeln!(
        o,
        "hard finger (10), p_i.f_i > 0 at every contact: {} ({} N*mm)",
        verdict_word(&rep.condition10),
        c10.join(", ")
    );
    for (i, (v, need)) in rep.condition12.iter().zip(&rep.mu_required).enumerate() {
        let text = match v {
            Some(v) => {
                let e = v.evidence();
                format!(
                    "{}: gamma_m = {} deg, gamma_f = atan(mu) = {} deg with mu = {}",
                    verdict_word(v),
                    sig(e.gamma_m.to_degrees(), 5),
                    sig(e.gamma_f.to_degrees(), 5),
                    sig(e.mu, 4)
                )
            }
            None => "not evaluated (no mu given)".to_string(),
        };
        let _ = writeln!(
            o,
            "hard finger (12), contact {}: needs mu >= h/|l| = {}; {}",
            i + 1,
            sig(*need, 5),
            text
        );
    }
    for (i, v) in rep.friction_cone.iter().enumerate() {
        if let Some(v) = v {
            let e = v.evidence();
            let _ = writeln!(
                o,
                "friction cone (1), contact {} at theta = 0: {} (normal {} N, tangential {} N, mu = {})",
                i + 1,
                verdict_word(v),
                sig(e.normal, 5),
                sig(e.tangential, 5),
                sig(e.mu, 4)
            );
        }
    }
}

/// The force and moment balance at θ = 0, (15), (2), (3) and (16).
fn equilibrium_line(o: &mut String, rep: &StabilityReport) {
    let w = &rep.equilibrium_without_weight;
    let eq = &rep.equilibrium;
    let _ = writeln!(
        o,
        "equilibrium at theta = 0: net contact force ({}, {}) N, (15) asks for 0; with the weight, (2) leaves ({}, {}) N; net moment {} N*mm, (3)/(16) ask for 0",
        sig(w.force.x, 5),
        sig(w.force.y, 5),
        sig(eq.force.x, 5),
        sig(eq.force.y, 5),
        sig(w.moment, 4)
    );
}

/// The keys of the model's report whose values are in radians, and the
/// names that say so in the JSON of `check` (docs/reliability.md lists them).
pub const RADIAN_KEYS: &[(&str, &str)] = &[
    ("theta", "theta_rad"),
    ("at_theta", "at_theta_rad"),
    ("gamma_m", "gamma_m_rad"),
    ("gamma_f", "gamma_f_rad"),
];

/// Renames every key of [`RADIAN_KEYS`] in `v`, at any depth.
pub fn with_radian_units(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(map) => {
            for (from, to) in RADIAN_KEYS {
                if let Some(x) = map.remove(*from) {
                    map.insert((*to).to_string(), x);
                }
            }
            map.values_mut().for_each(with_radian_units);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(with_radian_units),
        _ => {}
    }
}

/// The document `softgrasp check --format json` prints: whether θ = 0 is an
/// equilibrium (`in_equilibrium`, and `equilibrium_theta_deg`, θ* where
/// M = 0), the scene's name, β \[deg\] and L \[mm\] per contact, and the
/// full stability report with its radian fields named as such.
#[must_use]
pub fn check_json(scene: &Scene) -> serde_json::Value {
    let rep = report_of(scene);
    let in_equilibrium = matches!(
        rep.moment_equilibrium,
        softgrasp_model::stability::MomentEquilibrium::AtZero
    );
    let equilibrium_theta_deg = rep.equilibrium_theta_deg;
    let mut report = serde_json::to_value(&rep).unwrap_or_default();
    with_radian_units(&mut report);
    let contacts = scene.grasp().contacts();
    serde_json::json!({
        "in_equilibrium": in_equilibrium,
        "equilibrium_theta_deg": equilibrium_theta_deg,
        "scene": scene.name,
        "beta_deg": contacts.iter().map(|c| c.beta().to_degrees()).collect::<Vec<_>>(),
        "L_mm": contacts.iter().map(|c| c.big_l()).collect::<Vec<_>>(),
        "report": report,
    })
}
