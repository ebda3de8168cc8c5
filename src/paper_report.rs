//! The report of `softgrasp paper`: each claim of the paper's section IV
//! (and the printed β and L) set beside what its equations give.

use crate::describe::{self, deg};
use crate::number::sig;
use crate::sweep;
use softgrasp_model::stability::{self, interior_samples};
use softgrasp_model::{Grasp, InputError, Scene, SceneFile, hard};
use std::f64::consts::PI;
use std::fmt::Write as _;

/// How a claim of the paper compares with its equations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Agreement {
    /// The equations give what the paper says.
    Agrees,
    /// The equations give what the paper says, to the digits it prints.
    AgreesToRounding,
    /// Part of the claim holds and part does not.
    Partly,
    /// The equations give something else.
    Disagrees,
    /// The paper does not give the value; the model had to choose it.
    Assumed,
}

impl Agreement {
    /// The word in the report.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Agreement::Agrees => "agrees",
            Agreement::AgreesToRounding => "agrees to the printed digits",
            Agreement::Partly => "partly",
            Agreement::Disagrees => "DISAGREES",
            Agreement::Assumed => "not in the paper (assumed)",
        }
    }
}

/// One claim of the paper and what the equations give.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// Where the claim is (example and figure or equation).
    pub source: String,
    /// What the paper says.
    pub paper: String,
    /// What the equations give.
    pub equations: String,
    /// How they compare.
    pub agreement: Agreement,
}

fn claim(source: &str, paper: &str, equations: String, agreement: Agreement) -> Claim {
    Claim {
        source: source.to_string(),
        paper: paper.to_string(),
        equations,
        agreement,
    }
}

/// Whether q(θ)·θ < 0 at every interior sample of the valid range, and the
/// sample where q(θ)/θ is largest.
fn restoring(grasp: &Grasp, q: impl Fn(f64) -> Option<f64>) -> (bool, f64, f64) {
    let mut worst = (f64::NEG_INFINITY, 0.0);
    let range = grasp.valid_range();
    for t in interior_samples(&range, stability::SAMPLES) {
        // At θ = 0 itself the ratio is 0/0 (or rounding/0): the condition is about θ ≠ 0.
        if t.abs() <= 1e-9 * range.width() {
            continue;
        }
        let v = q(t).map_or(f64::INFINITY, |m| m / t);
        if v > worst.0 {
            worst = (v, t);
        }
    }
    (worst.0 < 0.0, worst.0, worst.1)
}

/// dF_r,i/dθ and dF_φ,i/dθ at θ = 0 \[N/rad\] for each contact.
fn force_slopes(grasp: &Grasp) -> Vec<(f64, f64)> {
    grasp
        .contacts()
        .iter()
        .map(|c| {
            let st = c.state(0.0);
            // F_r = k_r π δ_r², dδ_r/dθ = −L sin(β − θ).
            let d_fr = 2.0 * c.setup().fingertip.k_r * PI * st.delta_r * -st.lever;
            (d_fr, c.dshear_dtheta(&st).unwrap_or(0.0))
        })
        .collect()
}

fn rising(x: f64) -> &'static str {
    if x > 0.0 { "increases" } else { "decreases" }
}

fn beta_l_claims(scene: &Scene, beta_deg: f64, l_mm: f64, ex: &str) -> Vec<Claim> {
    let c = scene.grasp().contacts();
    let (b1, b2) = (c[0].beta().to_degrees(), c[1].beta().to_degrees());
    let (l1, l2) = (c[0].big_l(), c[1].big_l());
    let beta_ok = (b1.round() - beta_deg).abs() < 1e-9 && (b2.round() + beta_deg).abs() < 1e-9;
    let l_round = (l1 * 10.0).round() / 10.0;
    let l_trunc = (l1 * 10.0).floor() / 10.0;
    let l_agree = if (l_round - l_mm).abs() < 1e-9 || (l_trunc - l_mm).abs() < 1e-9 {
        Agreement::AgreesToRounding
    } else {
        Agreement::Disagrees
    };
    let note = if l_agree == Agreement::Disagrees {
        let d0 = c[0].setup().fingertip.radius - c[0].setup().delta_r0 + c[0].setup().h;
        format!(
            "; (18) gives (r - delta_r(0) + h)/cos(beta) = {}/cos({} deg) = sqrt({}^2 + {}^2)",
            sig(d0, 4),
            sig(b1, 5),
            sig(c[0].setup().l, 4),
            sig(d0, 4)
        )
    } else if (l_round - l_mm).abs() > 1e-9 {
        format!(" (the paper truncates; rounded it is {})", sig(l_round, 4))
    } else {
        String::new()
    };
    vec![
        claim(
            &format!("{ex}, (17)"),
            &format!("beta_1 = -beta_2 = {beta_deg} deg"),
            format!("beta_1 = {} deg, beta_2 = {} deg", sig(b1, 5), sig(b2, 5)),
            if beta_ok {
                Agreement::AgreesToRounding
            } else {
                Agreement::Disagrees
            },
        ),
        claim(
            &format!("{ex}, (18)"),
            &format!("L_1 = L_2 = {l_mm} mm"),
            format!("L_1 = {} mm, L_2 = {} mm{note}", sig(l1, 5), sig(l2, 5)),
            l_agree,
        ),
    ]
}

fn balance_claim(scene: &Scene, ex: &str) -> Claim {
    let rep = describe::report_of(scene);
    let w = rep.equilibrium_without_weight;
    let e = rep.equilibrium;
    claim(
        &format!(
            "{ex}, (15)-(16), Fig. {}(a)",
            if ex.ends_with('1') {
                8
            } else if ex.ends_with('2') {
                10
            } else {
                12
            }
        ),
        "the initial deformations are those of the equilibrium grasp satisfying (15) and (16)",
        format!(
            "(16) holds: net moment {} N*mm. (15) does not: the contact forces leave ({}, {}) N, both shear forces pushing along -y; with the weight m g, (2) leaves ({}, {}) N. The model, like the paper, turns the object about its COM with translation held.",
            sig(w.moment, 3),
            sig(w.force.x, 4),
            sig(w.force.y, 4),
            sig(e.force.x, 4),
            sig(e.force.y, 4)
        ),
        Agreement::Partly,
    )
}

fn theorem2_claim(scene: &Scene, ex: &str, paper: &str, paper_says_holds: bool) -> Claim {
    let rep = describe::report_of(scene);
    let parts: Vec<String> = rep
        .theorem2_condition
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let e = v.evidence();
            format!(
                "contact {}: {} (left side {} at theta = 0, smallest {} at {} deg)",
                i + 1,
                v.describe(),
                sig(e.lhs_at_zero, 4),
                sig(e.min_lhs, 4),
                deg(e.at_theta)
            )
        })
        .collect();
    let all = rep.theorem2_condition.iter().all(|v| v.holds());
    claim(
        &format!("{ex}, (51)"),
        paper,
        format!("(51) over the valid range: {}", parts.join("; ")),
        if all == paper_says_holds {
            Agreement::Agrees
        } else {
            Agreement::Disagrees
        },
    )
}

fn moments_claim(
    scene: &Scene,
    ex: &str,
    source: &str,
    paper: &str,
    expect: [Option<bool>; 4],
) -> Claim {
    let g = scene.grasp();
    let hard_c = g.hard_contacts();
    let checks = [
        ("M_r", restoring(g, |t| g.moments(t).map(|m| m.m_r))),
        ("M_phi", restoring(g, |t| g.moments(t).map(|m| m.m_phi))),
        ("M", restoring(g, |t| g.moments(t).map(|m| m.m))),
        ("M_h", restoring(g, |t| Some(hard::moment(&hard_c, t)))),
    ];
    let mut ok = 0;
    let mut asked = 0;
    let mut parts = Vec::new();
    for ((name, (holds, worst, _)), want) in checks.iter().zip(expect) {
        parts.push(format!(
            "{name} {} (largest {name}/theta = {} N*mm/rad)",
            if *holds {
                "restores"
            } else {
                "does not restore"
            },
            sig(*worst, 4)
        ));
        if let Some(w) = want {
            asked += 1;
            if w == *holds {
                ok += 1;
            }
        }
    }
    let agreement = if ok == asked {
        Agreement::Agrees
    } else if ok == 0 {
        Agreement::Disagrees
    } else {
        Agreement::Partly
    };
    claim(
        &format!("{ex}, {source}"),
        paper,
        format!("over the valid range: {}", parts.join("; ")),
        agreement,
    )
}

fn force_claim(scene: &Scene, ex: &str, source: &str, paper: &str, said: [bool; 4]) -> Claim {
    // said = [F_r1 increases, F_phi1 increases, F_r2 increases, F_phi2 |.| increases]
    let s = force_slopes(scene.grasp());
    let st: Vec<_> = scene
        .grasp()
        .contacts()
        .iter()
        .map(|c| c.state(0.0))
        .collect();
    let mag = |i: usize| s[i].1 * st[i].f_phi.unwrap_or(0.0).signum();
    let got = [s[0].0 > 0.0, mag(0) > 0.0, s[1].0 > 0.0, mag(1) > 0.0];
    let names = ["F_r1", "|F_phi1|", "F_r2", "|F_phi2|"];
    let slopes = [s[0].0, mag(0), s[1].0, mag(1)];
    let parts: Vec<String> = (0..4)
        .map(|k| {
            format!(
                "{} {} (d/dtheta = {} N/rad)",
                names[k],
                rising(slopes[k]),
                sig(slopes[k], 4)
            )
        })
        .collect();
    let wrong: Vec<&str> = (0..4)
        .filter(|&k| got[k] != said[k])
        .map(|k| names[k])
        .collect();
    let agreement = match wrong.len() {
        0 => Agreement::Agrees,
        4 => Agreement::Disagrees,
        _ => Agreement::Partly,
    };
    let mut eq = format!("for theta > 0: {}", parts.join(", "));
    if !wrong.is_empty() {
        let _ = write!(
            eq,
            ". The prose has {} the wrong way round",
            wrong.join(" and ")
        );
    }
    // Which radial force restores: its torque L sin(beta - theta) F_r is clockwise (< 0) for beta < 0.
    let restoring_r: Vec<String> = scene
        .grasp()
        .contacts()
        .iter()
        .enumerate()
        .map(|(i, c)| {
            format!(
                "F_r{} turns the object {}",
                i + 1,
                if c.beta() < 0.0 {
                    "clockwise (restoring for theta > 0)"
                } else {
                    "counter-clockwise (away from 0 for theta > 0)"
                }
            )
        })
        .collect();
    let _ = write!(eq, "; {}", restoring_r.join(", "));
    claim(&format!("{ex}, {source}"), paper, eq, agreement)
}

fn ratio_claim(scene: &Scene, ex: &str, source: &str, paper: &str, num: &str, den: &str) -> Claim {
    let g = scene.grasp();
    let hard_c = g.hard_contacts();
    let pick = |name: &str, t: f64| -> f64 {
        match name {
            "M" => g.moment(t).unwrap_or(0.0),
            "M_r" => g
                .moments(t)
                .map_or(0.0, |m| m.m_r - g.moments_at_zero().m_r),
            "M_phi" => g
                .moments(t)
                .map_or(0.0, |m| m.m_phi - g.moments_at_zero().m_phi),
            _ => hard::moment(&hard_c, t),
        }
    };
    let mut least = f64::INFINITY;
    for t in interior_samples(&g.valid_range(), 200) {
        if t.abs() > 1e-9 {
            least = least.min((pick(num, t) / pick(den, t)).abs());
        }
    }
    claim(
        &format!("{ex}, {source}"),
        paper,
        format!(
            "|{num}| / |{den}| is at least {} over the valid range",
            sig(least, 3)
        ),
        if least > 10.0 {
            Agreement::Agrees
        } else {
            Agreement::Disagrees
        },
    )
}

fn range_claim(scene: &Scene, ex: &str) -> Claim {
    let r = scene.grasp().valid_range();
    claim(
        &format!(
            "{ex}, Fig. {} (range of theta)",
            if ex.ends_with('3') {
                12
            } else if ex.ends_with('2') {
                10
            } else {
                8
            }
        ),
        "the range of theta is the product set of (40), -pi < delta_phi < pi and 0 < phi < pi (no number printed)",
        format!(
            "{} .. {}",
            describe::range_end(&r.lo),
            describe::range_end(&r.hi)
        ),
        Agreement::Agrees,
    )
}

/// Where (51) holds at each contact over the valid range, in words.
fn where_51_holds(g: &Grasp) -> Vec<String> {
    let r = g.valid_range();
    g.contacts()
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let holds: Vec<f64> = interior_samples(&r, stability::SAMPLES)
                .into_iter()
                .filter(|&t| c.theorem2_lhs(&c.state(t)).is_some_and(|v| v > 0.0))
                .collect();
            match (holds.first(), holds.last()) {
                (Some(a), Some(b)) => format!(
                    "(51) holds at contact {} for theta in [{}, {}] deg ({} of {} samples)",
                    i + 1,
                    deg(*a),
                    deg(*b),
                    holds.len(),
                    stability::SAMPLES
                ),
                _ => format!("(51) holds at contact {} nowhere in the range", i + 1),
            }
        })
        .collect()
}

/// The claims of example 3 that need more than the common checks.
fn example3_extra(scene: &Scene) -> Result<Vec<Claim>, InputError> {
    let g = scene.grasp();
    let r = g.valid_range();
    let c1 = &g.contacts()[0];
    let (lo, hi) = (c1.state(r.lo.theta + 1e-12), c1.state(r.hi.theta - 1e-12));
    let d_lo = lo.delta_phi.unwrap_or(0.0).to_degrees();
    let d_hi = hi.delta_phi.unwrap_or(0.0).to_degrees();
    let mut spec: SceneFile = scene.spec.clone();
    for c in &mut spec.contacts {
        c.l = -c.l;
    }
    let lower = Scene::from_spec(spec)?;
    let lower_rep = describe::report_of(&lower);
    let lower_51: Vec<&str> = lower_rep
        .theorem2_condition
        .iter()
        .map(|v| v.word())
        .collect();
    let beta1 = c1.beta().to_degrees();
    let where_51 = where_51_holds(g);
    let any_51 = where_51
        .iter()
        .any(|w| !w.ends_with("nowhere in the range"));
    let where_51 = where_51.join("; ");
    Ok(vec![
        claim(
            "ex 3, section IV and abstract",
            "the contacts are the 'lower' contact points, l_i = 80, with beta_1 = -beta_2 = 77 deg ('far lower contact locations')",
            format!(
                "beta_1 = {} deg has the sign of example 1's upper contacts, and (55)/(57) need sin(beta_1 - theta) > 0 for delta_phi_1 > 0: the equations place these contacts above the COM (l = (+80, -80) here). With the contacts mirrored below the COM, (51) {} at contact 1 and {} at contact 2, so the example would no longer show a grasp that fails (51)",
                sig(beta1, 4),
                lower_51.first().unwrap_or(&"?"),
                lower_51.get(1).unwrap_or(&"?"),
            ),
            Agreement::Disagrees,
        ),
        claim(
            "ex 3, after Fig. 12",
            "delta_phi_1 > 0 (< 0 for contact 2) of (55)/(56) is broken when theta decreases (increases), so F_phi1 or F_phi2 can satisfy (51)",
            format!(
                "over the valid range delta_phi_1 runs from {} to {} deg and never changes sign; the sign change needs theta near {} deg, outside the range. Yet {where_51}: the conclusion holds, the reason given does not",
                sig(d_lo, 4),
                sig(d_hi, 4),
                sig(
                    -(c1.setup().delta_phi0 / c1.ddelta_phi_dtheta(&c1.state(0.0)).unwrap_or(1.0))
                        .to_degrees(),
                    3
                )
            ),
            // The conclusion (51 somewhere) and the reason (δ_φ changes sign) are judged apart.
            match (d_lo > 0.0, any_51) {
                (false, true) => Agreement::Agrees,
                (true, true) | (false, false) => Agreement::Partly,
                (true, false) => Agreement::Disagrees,
            },
        ),
        claim(
            "ex 3, section IV",
            "the object's mass (only example 1's, 0.3 kg, is printed)",
            format!(
                "{} kg used; it enters only the inertia ({} kg*mm^2), the period and the weight in (2)",
                sig(scene.mass, 3),
                sig(scene.inertia, 5)
            ),
            Agreement::Assumed,
        ),
    ])
}

/// Every claim of section IV, example by example.
pub fn claims(
    ex1: &Scene,
    ex2: &Scene,
    ex3: &Scene,
) -> Result<Vec<(String, Vec<Claim>)>, InputError> {
    let c1 = example1_claims(ex1);
    let c2 = example2_claims(ex2);
    let c3 = example3_claims(ex3)?;
    Ok(vec![
        ("Example 1 (upper contacts)".into(), c1),
        ("Example 2 (lower contacts)".into(), c2),
        ("Example 3 (slender object)".into(), c3),
    ])
}

/// The claims about example 1 (contacts above the COM).
fn example1_claims(ex1: &Scene) -> Vec<Claim> {
    let mut c1 = beta_l_claims(ex1, 41.0, 76.5, "ex 1");
    c1.push(theorem2_claim(
        ex1,
        "ex 1",
        "the parameters satisfy the condition (51)",
        true,
    ));
    c1.push(moments_claim(
        ex1,
        "ex 1",
        "Fig. 8(b)",
        "all moments (M_r, M_phi, M and M_h) are the restoring forces",
        [Some(true), Some(true), Some(true), Some(true)],
    ));
    c1.push(ratio_claim(
        ex1,
        "ex 1",
        "Fig. 8(b)",
        "M(theta) is much larger than M_h(theta)",
        "M",
        "M_h",
    ));
    c1.push(force_claim(
        ex1,
        "ex 1",
        "Fig. 9",
        "for theta > 0, F_r1 and F_phi1, which stabilize, increase; F_r2 and F_phi2, which destabilize, decrease",
        [true, true, false, false],
    ));
    c1.push(range_claim(ex1, "ex 1"));
    c1.push(balance_claim(ex1, "ex 1"));
    c1
}

/// The claims about example 2 (contacts below the COM).
fn example2_claims(ex2: &Scene) -> Vec<Claim> {
    let mut c2 = vec![claim(
        "ex 2, section IV",
        "example 1 with the contacts 50 mm below the COM (beta, L not printed)",
        {
            let c = ex2.grasp().contacts();
            format!(
                "beta = ({}, {}) deg, L = {} mm",
                sig(c[0].beta().to_degrees(), 5),
                sig(c[1].beta().to_degrees(), 5),
                sig(c[0].big_l(), 5)
            )
        },
        Agreement::Agrees,
    )];
    c2.push(moments_claim(
        ex2,
        "ex 2",
        "Fig. 10",
        "M_r, M_phi and M are restoring while M_h destabilizes",
        [Some(true), Some(true), Some(true), Some(false)],
    ));
    c2.push(theorem2_claim(
        ex2,
        "ex 2",
        "(not stated; the text implies the soft grasp is stable below the COM)",
        true,
    ));
    c2.push(force_claim(
        ex2,
        "ex 2",
        "Fig. 11",
        "for theta > 0, F_r2 and F_phi1, which stabilize, increase; F_r1 and F_phi2, which destabilize, decrease",
        [false, true, true, false],
    ));
    c2.push(range_claim(ex2, "ex 2"));
    c2.push(balance_claim(ex2, "ex 2"));
    c2
}

/// The claims about example 3 (the slender object).
fn example3_claims(ex3: &Scene) -> Result<Vec<Claim>, InputError> {
    let mut c3 = beta_l_claims(ex3, 77.0, 81.2, "ex 3");
    c3.push(theorem2_claim(
        ex3,
        "ex 3",
        "the grasp does not satisfy the sufficient condition (51)",
        false,
    ));
    c3.push(moments_claim(
        ex3,
        "ex 3",
        "Fig. 12(b)",
        "M(theta) stabilizes the object while M_phi(theta) destabilizes it",
        [None, Some(false), Some(true), None],
    ));
    c3.push(ratio_claim(
        ex3,
        "ex 3",
        "Fig. 12(b)",
        "the moment of F_r is much larger than M_phi",
        "M_r",
        "M_phi",
    ));
    c3.extend(example3_extra(ex3)?);
    c3.push(range_claim(ex3, "ex 3"));
    c3.push(balance_claim(ex3, "ex 3"));
    Ok(c3)
}

/// The printed formulas this project found wrong, and how each was checked.
pub const FORMULA_NOTES: &str = "\
| equation | as printed | what the model uses | how it was checked |
|---|---|---|---|
| (37) | delta_phi(theta) = h/sqrt(L^2-h^2) (f(0) - f(theta)), the increment only | delta_phi(0) plus that increment, by (30)-(31); likewise phi(theta) = phi(0) + theta + the same increment | with the increment alone, delta_phi(0) != 0 and M(0) = 0 cannot both hold; the state agrees with the numerically rolled world evaluator to 1e-9 |
| (42) | dM/dtheta = (k_r pi delta_r / 3) g(theta) | 3 k_r pi L^2 delta_r g(theta) per contact | central differences of (26); the printed prefactor is smaller by 9 L^2 (about 5e4 in example 1). Its sign, and so Lemma 1, stands |
| (1) | f^T e_t <= mu abs(f^T e_n) | abs(f.t) <= mu f.e_n with f.e_n >= 0 (e_n into the object) | the printed form bounds the tangential force on one side only and admits pulling |
| (12) | h/l <= mu | h/abs(l) <= mu, with the tilt toward sign(l) t | (10) with the cone (1) solved for the force direction |
| Section II | 'l_i and h_i are the distances ... along the normal and tangent, respectively' | h along the normal, l along the tangent | (12), (17) and all three examples only work this way |
| (18), ex 3 | L = 81.2 mm | 82.0 mm | sqrt(80^2 + 18^2) |

(51)-(52), (34)-(36), (43)-(46) and Lemma 2 were checked against derivatives and values of the closed forms and hold as printed (up to the missing subscripts).";

/// The report.md text for the three presets.
pub fn report_markdown(scenes: &[Scene; 3]) -> Result<String, InputError> {
    let all = claims(&scenes[0], &scenes[1], &scenes[2])?;
    let mut o = String::new();
    let count = |a: Agreement| {
        all.iter()
            .flat_map(|(_, c)| c)
            .filter(|c| c.agreement == a)
            .count()
    };
    let _ = writeln!(o, "# The paper's numerical examples, reproduced\n");
    let _ = writeln!(
        o,
        "Each claim of section IV of \"Stability Analysis of Grasped Object by Soft-Fingers based on Moment Stability\", \
         set beside what the paper's own equations give. Conventions: the crate docs of `softgrasp-model`. \
         Where text and equations differ, the equations rule and the difference is reported.\n"
    );
    let _ = writeln!(
        o,
        "Of {} claims: {} agree, {} agree to the printed digits, {} partly, {} disagree, and {} {} on an assumption.\n",
        all.iter().map(|(_, c)| c.len()).sum::<usize>(),
        count(Agreement::Agrees),
        count(Agreement::AgreesToRounding),
        count(Agreement::Partly),
        count(Agreement::Disagrees),
        count(Agreement::Assumed),
        if count(Agreement::Assumed) == 1 {
            "rests"
        } else {
            "rest"
        }
    );
    for ((title, cl), scene) in all.iter().zip(scenes) {
        example_section(&mut o, title, cl, scene);
    }
    let _ = writeln!(
        o,
        "## Printed formulas that differ from the model\n\n{FORMULA_NOTES}"
    );
    Ok(o)
}

/// One example's section: its derived quantities and verdicts, its claims
/// beside the equations, and sample values.
fn example_section(o: &mut String, title: &str, cl: &[Claim], scene: &Scene) {
    let g = scene.grasp();
    let _ = writeln!(o, "## {title}\n");
    let _ = writeln!(
        o,
        "Scene `{}`; sweep table: [`{}_sweep.csv`]({}_sweep.csv).\n",
        scene.name, scene.name, scene.name
    );
    let _ = writeln!(o, "| quantity | value |\n|---|---|");
    for (i, c) in g.contacts().iter().enumerate() {
        let _ = writeln!(
            o,
            "| beta_{}, L_{} | {} deg, {} mm |",
            i + 1,
            i + 1,
            sig(c.beta().to_degrees(), 6),
            sig(c.big_l(), 6)
        );
    }
    let r = g.valid_range();
    let _ = writeln!(
        o,
        "| valid range | {} .. {} |",
        describe::range_end(&r.lo),
        describe::range_end(&r.hi)
    );
    if let Some(k) = g.stiffness() {
        let _ = writeln!(o, "| K = -dM/dtheta(0) | {} N*mm/rad |", sig(k, 6));
    }
    if let Some(t) = g.small_oscillation_period(scene.inertia) {
        let _ = writeln!(
            o,
            "| small-oscillation period (I = {} kg*mm^2) | {} ms |",
            sig(scene.inertia, 5),
            sig(t * 1e3, 5)
        );
    }
    let rep = describe::report_of(scene);
    let _ = writeln!(
        o,
        "| moment stability (5) over the range | {} |",
        rep.moment_stability.word()
    );
    let _ = writeln!(
        o,
        "| Theorem 2 applies | {} |",
        if rep.theorem2_applies {
            "yes"
        } else if rep.theorem2_at_boundary {
            "at the boundary, within rounding"
        } else {
            "no"
        }
    );
    let _ = writeln!(
        o,
        "| Theorem 1 (hard finger) | {}: sum p.f = {} N*mm |",
        rep.theorem1.word(),
        sig(rep.theorem1.evidence().sum_p_dot_f, 5)
    );
    let _ = writeln!(
        o,
        "\n| where | the paper says | the equations give | verdict |\n|---|---|---|---|"
    );
    for c in cl {
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} |",
            c.source,
            c.paper,
            c.equations,
            c.agreement.word()
        );
    }
    sample_values(o, scene);
}

/// M, its parts and the forces at five θ across the valid range.
fn sample_values(o: &mut String, scene: &Scene) {
    let g = scene.grasp();
    let r = g.valid_range();
    let _ = writeln!(o, "\nSample values (N*mm; F in N):\n");
    let _ = writeln!(
        o,
        "| theta [deg] | M | M_r | M_phi | M_h | F_r1 | F_phi1 | F_r2 | F_phi2 |\n|---|---|---|---|---|---|---|---|---|"
    );
    let span = r.hi.theta.min(-r.lo.theta).to_degrees();
    let picks = [-0.9 * span, -0.5 * span, 0.0, 0.5 * span, 0.9 * span];
    for row in sweep::rows(g, &picks.map(|x| (x * 100.0).round() / 100.0)) {
        let f = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |v| format!("{v:.3}"));
        let _ = writeln!(
            o,
            "| {:.2} | {} | {} | {} | {:.3} | {} | {} | {} | {} |",
            row.theta_deg,
            f(row.m),
            f(row.m_r),
            f(row.m_phi),
            row.m_h,
            f(row.contacts[0].f_r),
            f(row.contacts[0].f_phi),
            f(row.contacts[1].f_r),
            f(row.contacts[1].f_phi)
        );
    }
    let _ = writeln!(o);
}

/// The sweep grid for a preset: the valid range widened to the next 0.05
/// deg plus one step of 0.05 deg on each side, in steps of 0.01 deg.
#[must_use]
pub fn paper_grid(grasp: &Grasp) -> Vec<f64> {
    let r = grasp.valid_range();
    let lo = (r.lo.theta.to_degrees() * 20.0).floor() / 20.0 - 0.05;
    let hi = (r.hi.theta.to_degrees() * 20.0).ceil() / 20.0 + 0.05;
    let n = ((hi - lo) / 0.01).round() as usize;
    (0..=n)
        .map(|k| ((lo + 0.01 * k as f64) * 1e6).round() / 1e6)
        .collect()
}
