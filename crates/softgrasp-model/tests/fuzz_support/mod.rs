//! The invariants every scene text must keep, shared by the proptest
//! harness (`tests/fuzz_scene.rs`), the corpus replay
//! (`tests/fuzz_corpus_replay.rs`) and the libFuzzer target
//! (`fuzz/fuzz_targets/scene_from_json.rs`).
//!
//! - `Scene::from_json` never panics.
//! - An error displays as one line that starts with the field it names.
//! - A parsed scene gives finite numbers everywhere: every `Some` of a state,
//!   the moments, the valid range, the stability report's evidence, the
//!   world-geometry evaluation and the hard-finger results. The only
//!   infinities allowed are the documented sentinels listed in
//!   [`check_report`].

#![allow(dead_code)]

use softgrasp_model::stability::{self, StabilityReport};
use softgrasp_model::world::WorldGrasp;
use softgrasp_model::{ContactState, Grasp, InputError, Scene, hard};

/// A broken invariant, described.
pub type Broken = String;

fn finite(what: &str, x: f64) -> Result<(), Broken> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(format!("{what} = {x}, not finite"))
    }
}

fn some_finite(what: &str, x: Option<f64>) -> Result<(), Broken> {
    x.map_or(Ok(()), |v| finite(what, v))
}

/// A sentinel field: ±∞ allowed (as documented), NaN never.
fn not_nan(what: &str, x: f64) -> Result<(), Broken> {
    if x.is_nan() {
        Err(format!("{what} is NaN"))
    } else {
        Ok(())
    }
}

/// Checks an error: one line, a field, the line starts with it.
pub fn check_error(e: &InputError) -> Result<(), Broken> {
    let line = e.to_string();
    if line.contains('\n') || line.contains('\r') {
        return Err(format!("error of more than one line: {line:?}"));
    }
    if e.field.trim().is_empty() {
        return Err(format!("error names no field: {line:?}"));
    }
    if !line.starts_with(&e.field) {
        return Err(format!(
            "error does not start with its field {:?}: {line:?}",
            e.field
        ));
    }
    if e.allowed.trim().is_empty() {
        return Err(format!(
            "error says nothing about what is allowed: {line:?}"
        ));
    }
    Ok(())
}

/// Parses `text` and checks every invariant; returns the scene if it parsed.
pub fn check_scene_text(text: &str) -> Result<Option<Scene>, Broken> {
    match Scene::from_json(text) {
        Err(e) => check_error(&e).map(|()| None),
        Ok(scene) => {
            // Deterministic: the same text gives the same scene.
            let again = Scene::from_json(text).map_err(|e| format!("second parse failed: {e}"))?;
            if again != scene {
                return Err("two parses of one text differ".into());
            }
            check_scene(&scene)?;
            Ok(Some(scene))
        }
    }
}

fn check_contact_state(at: &str, s: &ContactState) -> Result<(), Broken> {
    finite(&format!("{at}.theta"), s.theta)?;
    finite(&format!("{at}.r_a"), s.r_a)?;
    finite(&format!("{at}.delta_r"), s.delta_r)?;
    finite(&format!("{at}.lever"), s.lever)?;
    finite(&format!("{at}.f_r"), s.f_r)?;
    some_finite(&format!("{at}.phi"), s.phi)?;
    some_finite(&format!("{at}.delta_phi"), s.delta_phi)?;
    some_finite(&format!("{at}.f_phi"), s.f_phi)?;
    some_finite(&format!("{at}.psi"), s.psi())
}

/// The angles at which a grasp is evaluated: both ends of the valid range,
/// points inside it, 0, and far outside.
pub fn thetas(grasp: &Grasp) -> Vec<f64> {
    let r = grasp.valid_range();
    let (lo, hi) = (r.lo.theta, r.hi.theta);
    let mut t = vec![
        0.0,
        lo,
        hi,
        0.5 * (lo + hi),
        lo + 0.01 * (hi - lo),
        hi - 0.01 * (hi - lo),
        1e-9,
        -1e-9,
        0.5,
        -0.5,
        std::f64::consts::PI,
        -3.0,
        1e3,
        -1e12,
    ];
    t.retain(|x| x.is_finite());
    t
}

/// Checks every entry point of the model on a parsed scene.
pub fn check_scene(scene: &Scene) -> Result<(), Broken> {
    finite("scene.mass", scene.mass)?;
    finite("scene.inertia", scene.inertia)?;
    // Within the bounds, so that an f32 simulator in SI units sees a
    // normal mass and inertia (a subnormal mass once gave inertia 0).
    if !(scene.mass >= softgrasp_model::scene::MIN_MASS
        && scene.inertia >= softgrasp_model::scene::MIN_INERTIA)
    {
        return Err(format!(
            "scene.mass = {:e}, scene.inertia = {:e}: below the bounds",
            scene.mass, scene.inertia
        ));
    }
    for (i, p) in scene.polygon.iter().enumerate() {
        if !p.is_finite() {
            return Err(format!("polygon[{i}] = {p:?}"));
        }
    }
    if scene.contact_edges.len() != scene.contacts.len() {
        return Err("one edge per contact".into());
    }
    let grasp = scene.grasp();
    let range = grasp.valid_range();
    finite("range.lo", range.lo.theta)?;
    finite("range.hi", range.hi.theta)?;
    if !(range.lo.theta <= 0.0 && 0.0 <= range.hi.theta) {
        return Err(format!(
            "the valid range ({}, {}) does not enclose 0",
            range.lo.theta, range.hi.theta
        ));
    }
    for c in grasp.contacts() {
        finite("beta", c.beta())?;
        finite("L", c.big_l())?;
        finite("a", c.a())?;
        finite("kappa", c.kappa())?;
    }
    for theta in thetas(grasp) {
        let st = grasp.state(theta);
        for (i, s) in st.contacts.iter().enumerate() {
            check_contact_state(&format!("state({theta}).contacts[{i}]"), s)?;
        }
        let m = grasp.moments(theta);
        if st.moments.is_some() != m.is_some() {
            return Err(format!(
                "state({theta}).moments = {:?} but moments({theta}) = {m:?}",
                st.moments
            ));
        }
        for (what, mm) in [("state.moments", st.moments), ("moments", m)] {
            if let Some(mm) = mm {
                finite(&format!("{what}({theta}).m"), mm.m)?;
                finite(&format!("{what}({theta}).m_r"), mm.m_r)?;
                finite(&format!("{what}({theta}).m_phi"), mm.m_phi)?;
            }
        }
        some_finite(
            &format!("moment_derivative({theta})"),
            grasp.moment_derivative(theta),
        )?;
        for (k, c) in grasp.contacts().iter().enumerate() {
            finite(
                &format!("dmoment_r_dtheta[{k}]({theta})"),
                c.dmoment_r_dtheta(theta),
            )?;
            finite(&format!("lemma1_g[{k}]({theta})"), c.lemma1_g(theta))?;
            let s = c.state(theta);
            some_finite(&format!("theorem2_lhs[{k}]({theta})"), c.theorem2_lhs(&s))?;
            some_finite(&format!("dshear_dtheta[{k}]({theta})"), c.dshear_dtheta(&s))?;
        }
        let hc = grasp.hard_contacts();
        finite(&format!("hard::moment({theta})"), hard::moment(&hc, theta))?;
        finite(
            &format!("hard::moment_in_equilibrium({theta})"),
            hard::moment_in_equilibrium(&hc, theta),
        )?;
    }
    let m0 = grasp.moments_at_zero();
    finite("moments_at_zero.m", m0.m)?;
    some_finite("stiffness", grasp.stiffness())?;
    some_finite(
        "small_oscillation_period",
        grasp.small_oscillation_period(scene.inertia),
    )?;
    let mid = 0.5 * (range.lo.theta + range.hi.theta);
    some_finite("potential(mid)", grasp.potential(mid))?;
    check_report(&stability::report(grasp, scene.mass))?;
    let world = WorldGrasp::from_setups(&scene.contacts);
    for theta in [0.0, mid] {
        if let Ok(w) = world.evaluate(theta) {
            finite(&format!("world({theta}).torque"), w.torque)?;
            finite(&format!("world({theta}).torque_r"), w.torque_r)?;
            finite(&format!("world({theta}).torque_phi"), w.torque_phi)?;
            for (i, c) in w.contacts.iter().enumerate() {
                let at = format!("world({theta}).contacts[{i}]");
                for (name, v) in [
                    ("point.x", c.point.x),
                    ("point.y", c.point.y),
                    ("force.x", c.force.x),
                    ("force.y", c.force.y),
                    ("torque", c.torque),
                    ("r_a", c.r_a),
                    ("delta_r", c.delta_r),
                    ("s", c.s),
                    ("phi", c.phi),
                    ("psi", c.psi),
                    ("delta_phi", c.delta_phi),
                    ("f_r", c.f_r),
                    ("f_phi", c.f_phi),
                ] {
                    finite(&format!("{at}.{name}"), v)?;
                }
            }
        }
    }
    Ok(())
}

/// Checks a stability report. Finite everywhere except these documented
/// sentinels (never NaN):
///
/// - `mu_required[i]` and `condition12[i].mu_required` are +∞ for l = 0
///   (no friction suffices, [`hard::gamma_m`]);
/// - `theorem2_condition[i].min_lhs`, `.lhs_at_zero` are −∞ where φ is
///   undefined (the verdict then fails);
/// - `moment_stability.max_m_over_theta` is +∞ where M is undefined and −∞
///   when the range holds no θ ≠ 0 (both verdicts fail).
pub fn check_report(r: &StabilityReport) -> Result<(), Broken> {
    finite("report.range.lo", r.range.lo.theta)?;
    finite("report.range.hi", r.range.hi.theta)?;
    finite("report.m_at_zero", r.m_at_zero)?;
    some_finite("report.stiffness", r.stiffness)?;
    for (i, v) in r.lemma1.iter().enumerate() {
        let e = v.evidence();
        finite(&format!("lemma1[{i}].max_dmoment_r"), e.max_dmoment_r)?;
        finite(&format!("lemma1[{i}].at_theta"), e.at_theta)?;
        finite(&format!("lemma1[{i}].g_upper"), e.g_upper)?;
        finite(&format!("lemma1[{i}].g_lower"), e.g_lower)?;
        finite(&format!("lemma1[{i}].q"), e.q)?;
    }
    for (i, v) in r.lemma2.iter().enumerate() {
        let e = v.evidence();
        finite(&format!("lemma2[{i}].min_ddelta_phi"), e.min_ddelta_phi)?;
        finite(&format!("lemma2[{i}].min_dphi"), e.min_dphi)?;
    }
    for (i, v) in r.theorem2_condition.iter().enumerate() {
        let e = v.evidence();
        not_nan(&format!("theorem2[{i}].min_lhs"), e.min_lhs)?;
        not_nan(&format!("theorem2[{i}].lhs_at_zero"), e.lhs_at_zero)?;
        finite(&format!("theorem2[{i}].at_theta"), e.at_theta)?;
        if !e.min_lhs.is_finite() && v.holds() {
            return Err(format!("theorem2[{i}] holds on min_lhs = {}", e.min_lhs));
        }
    }
    let ms = r.moment_stability.evidence();
    not_nan("moment_stability.max_m_over_theta", ms.max_m_over_theta)?;
    if !ms.max_m_over_theta.is_finite() && r.moment_stability.holds() {
        return Err(format!(
            "moment stability holds on max_m_over_theta = {}",
            ms.max_m_over_theta
        ));
    }
    finite("moment_stability.at_theta", ms.at_theta)?;
    finite("moment_stability.m_at_zero", ms.m_at_zero)?;
    finite("theorem1.sum_p_dot_f", r.theorem1.evidence().sum_p_dot_f)?;
    for (i, v) in r.condition10.evidence().p_dot_f.iter().enumerate() {
        finite(&format!("condition10.p_dot_f[{i}]"), *v)?;
    }
    for (i, v) in r.condition12.iter().enumerate() {
        if let Some(v) = v {
            let e = v.evidence();
            finite(&format!("condition12[{i}].gamma_f"), e.gamma_f)?;
            finite(&format!("condition12[{i}].gamma_m"), e.gamma_m)?;
            not_nan(&format!("condition12[{i}].mu_required"), e.mu_required)?;
            finite(&format!("condition12[{i}].mu"), e.mu)?;
        }
    }
    for (i, v) in r.mu_required.iter().enumerate() {
        not_nan(&format!("mu_required[{i}]"), *v)?;
        if v.is_infinite() && *v < 0.0 {
            return Err(format!("mu_required[{i}] = -inf"));
        }
    }
    for (i, v) in r.friction_cone.iter().enumerate() {
        if let Some(v) = v {
            let e = v.evidence();
            finite(&format!("friction_cone[{i}].normal"), e.normal)?;
            finite(&format!("friction_cone[{i}].tangential"), e.tangential)?;
            finite(&format!("friction_cone[{i}].mu"), e.mu)?;
        }
    }
    for (what, eq) in [
        ("equilibrium", r.equilibrium),
        ("equilibrium_without_weight", r.equilibrium_without_weight),
    ] {
        finite(&format!("{what}.force.x"), eq.force.x)?;
        finite(&format!("{what}.force.y"), eq.force.y)?;
        finite(&format!("{what}.moment"), eq.moment)?;
    }
    Ok(())
}

/// Runs the Appendix B fit and checks it: never a panic, an error is one
/// line naming its field, a fit is finite.
pub fn check_fit(
    samples: &[softgrasp_model::fit::Sample],
    radius: f64,
) -> Result<Option<softgrasp_model::fit::StiffnessFit>, Broken> {
    match softgrasp_model::fit::fit_stiffness(samples, radius) {
        Err(e) => check_error(&e).map(|()| None),
        Ok(f) => {
            for (what, l) in [("radial", f.radial), ("shear", f.shear)] {
                finite(&format!("{what}.k"), l.k)?;
                finite(&format!("{what}.rms"), l.rms)?;
                finite(&format!("{what}.r2"), l.r2)?;
            }
            if f.samples != samples.len() {
                return Err("the fit counts its samples wrong".into());
            }
            Ok(Some(f))
        }
    }
}
