//! Every condition and verdict of a scene, in words and numbers
//! (`softgrasp check`, and the per-example part of `softgrasp paper`).

use crate::output::sig;
use softgrasp_model::stability::{self, StabilityReport};
use softgrasp_model::{RangeEnd, Scene, Verdict};
use std::fmt::Write as _;

/// Degrees with 4 decimals.
#[must_use]
pub fn deg(rad: f64) -> String {
    format!("{:.4}", rad.to_degrees())
}

/// One end of a valid range in words.
#[must_use]
pub fn range_end(e: &RangeEnd) -> String {
    format!(
        "{} deg (contact {}: {})",
        deg(e.theta),
        e.contact + 1,
        e.bound.describe()
    )
}

fn verdict_word<E>(v: &Verdict<E>) -> &'static str {
    v.word()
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
    let _ = writeln!(
        o,
        "scene {}: {} contact(s), mass {} kg, inertia {} kg*mm^2 about the COM",
        scene.name,
        g.contacts().len(),
        sig(scene.mass, 4),
        sig(scene.inertia, 5)
    );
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
                "stiffness K = -dM/dtheta at 0 = {} N*mm/rad ({} N*m/rad){}",
                sig(k, 6),
                sig(k * 1e-3, 6),
                match period {
                    Some(t) => format!(
                        "; small-oscillation period 2*pi*sqrt(I/K) = {} ms ({} Hz)",
                        sig(t * 1e3, 5),
                        sig(1.0 / t, 4)
                    ),
                    None => "; not restoring, so no oscillation".to_string(),
                }
            );
        }
        None => {
            let _ = writeln!(o, "stiffness K: undefined at theta = 0");
        }
    }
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
            v.word(),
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
            v.word(),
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
            v.word(),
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
        } else {
            "does not apply (it needs M(0) = 0, Lemma 1 and (51) at every contact); it is a sufficient condition only"
        }
    );
    let t1 = rep.theorem1.evidence();
    let _ = writeln!(
        o,
        "hard finger, the theta = 0 forces held invariant: Theorem 1 (9) {}: sum p_i.f_i = {} N*mm (must be > 0); M_h(theta) = {} sin(theta) N*mm",
        rep.theorem1.word(),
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
        rep.condition10.word(),
        c10.join(", ")
    );
    for (i, (v, need)) in rep.condition12.iter().zip(&rep.mu_required).enumerate() {
        let text = match v {
            Some(v) => {
                let e = v.evidence();
                format!(
                    "{}: gamma_m = {} deg, gamma_f = atan(mu) = {} deg with mu = {}",
                    v.word(),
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
                v.word(),
                sig(e.normal, 5),
                sig(e.tangential, 5),
                sig(e.mu, 4)
            );
        }
    }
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
    o
}
