//! The atlas: which stability criteria hold for a symmetric
//! two-finger grasp, over the contact height l and the half width h.
//!
//! The base scene gives the object (mass m, height H), the fingertip (from
//! its first contact: radius r, k_r, k_φ), the contact angle φ(0) and the
//! radial preload δ_r(0). At every grid point the object becomes a
//! rectangle of width 2h and height H, gripped on both side faces at height
//! l above the COM (finger 1 on the right at l_1 = l, finger 2 on the left
//! at l_2 = −l in the model's convention), the second contact the mirror
//! image of the first: φ_2(0) = π − φ_1(0). The shear preload is solved so
//! that the shear forces carry the weight: 2 F_φ(δ_φ0) = m g, i.e.
//! δ_φ,1(0) = −δ_φ,2(0) = −m g φ(0)(π − φ(0))(r − δ_r(0)) / (2 · (2/3) k_φ π r³).
//! With that preload the grasp balances forces, (2), and moments, (3) and
//! (16), exactly.
//!
//! Criteria at each (l, h):
//!
//! - hard finger, Theorem 1 (9) with the friction cone (1), i.e. (12): a
//!   weight-carrying symmetric hard grasp is moment stable for some grip
//!   force iff l > 0 and h / l ≤ μ;
//! - soft finger, Theorem 2: (51) at both contacts, M(0) = 0 and Lemma 1;
//! - soft finger, moment stability (5): M(θ) θ < 0 over the valid range;
//! - dynamic: the Rapier plugin holds the object, free (translation and
//!   rotation) under gravity unless `--lock-translation`, after it is given
//!   the angular velocity ω₀: both contacts persist, |θ| stays below
//!   [`MAX_THETA_DEG`] and the COM moves less than [`MAX_DRIFT_MM`].
//!
//! The grid runs on all cores (rayon).

use crate::chart::{PlotError, WIDTH, draw_err, tick_formatter};
use crate::scene_world::{SceneOptions, build_world};
use crate::units::{f, real};
use plotters::coord::Shift;
use plotters::prelude::*;
use rayon::prelude::*;
use softgrasp_model::error::show;
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::scene::{ContactSpec, ObjectSpec};
use softgrasp_model::stability;
use softgrasp_model::{Fingertip, InputError, Scene, SceneFile};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::sync::atomic::{AtomicUsize, Ordering};

/// |θ| \[deg\] beyond which the dynamic run counts the object as dropped.
pub const MAX_THETA_DEG: f64 = 10.0;
/// COM displacement \[mm\] beyond which the dynamic run counts the object as
/// dropped.
pub const MAX_DRIFT_MM: f64 = 5.0;

/// The fixed parts of every grasp of the atlas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtlasBase {
    /// The fingertip.
    pub finger: Fingertip,
    /// Object mass m \[kg\].
    pub mass: f64,
    /// Object height H \[mm\].
    pub height: f64,
    /// φ(0) \[rad\].
    pub phi0: f64,
    /// δ_r(0) \[mm\].
    pub delta_r0: f64,
    /// Friction coefficient μ of the hard-finger criterion.
    pub mu: f64,
}

impl AtlasBase {
    /// The base taken from a scene: its first contact's fingertip, φ(0) and
    /// δ_r(0), its mass and its extent along y.
    #[must_use]
    pub fn from_scene(scene: &Scene, mu: f64) -> Self {
        let c = &scene.contacts[0];
        let (lo, hi) = scene
            .polygon
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.y), b.max(p.y)));
        Self {
            finger: c.fingertip,
            mass: scene.mass,
            height: hi - lo,
            phi0: c.phi0,
            delta_r0: c.delta_r0,
            mu,
        }
    }

    /// Checks that the atlas can map `scene`: a rectangle held on its two
    /// side faces by two fingertips alike, with the same radial preload and
    /// mirrored contact angles (φ_2(0) = π − φ_1(0)). Anything else is
    /// refused with one line naming what does not map, rather than drawn
    /// as a different grasp. The shear preloads are replaced by the
    /// weight-carrying one ([`AtlasBase::weight_shear`]).
    pub fn check_mappable(scene: &Scene) -> Result<(), InputError> {
        let refuse = |field: &str, value: String, why: &str| {
            Err(InputError::new(
                field,
                value,
                format!("cannot be mapped: the atlas maps {why}"),
            ))
        };
        let what = "a symmetric two-finger grasp of a rectangle on its side faces";
        let n = scene.contacts.len();
        if n != 2 {
            return refuse("contacts", format!("{n} contacts"), what);
        }
        let p = &scene.polygon;
        let axis_aligned = p.len() == 4
            && (0..4).all(|k| {
                let e = p[(k + 1) % 4] - p[k];
                e.x.abs() <= 1e-9 * e.norm() || e.y.abs() <= 1e-9 * e.norm()
            });
        if !axis_aligned {
            return refuse(
                "object.polygon",
                format!("{} vertices", p.len()),
                &format!("{what} (an axis-aligned rectangle)"),
            );
        }
        let (a, b) = (&scene.contacts[0], &scene.contacts[1]);
        let faces =
            (a.face_angle.cos() - 1.0).abs() < 1e-9 && (b.face_angle.cos() + 1.0).abs() < 1e-9;
        if !faces {
            return refuse(
                "contacts[].face_deg",
                format!(
                    "{} and {}",
                    show(a.face_angle.to_degrees()),
                    show(b.face_angle.to_degrees())
                ),
                &format!("{what} (faces at 0 and 180 deg)"),
            );
        }
        if a.fingertip != b.fingertip {
            return refuse(
                "contacts[1].finger",
                format!("radius {} mm", show(b.fingertip.radius)),
                &format!("{what} (both fingertips alike)"),
            );
        }
        if a.delta_r0 != b.delta_r0 {
            return refuse(
                "contacts[1].delta_r0",
                show(b.delta_r0),
                &format!("{what} (one radial preload, here {} mm)", show(a.delta_r0)),
            );
        }
        if (a.phi0 + b.phi0 - PI).abs() > 1e-9 {
            return refuse(
                "contacts[1].phi0_deg",
                show(b.phi0.to_degrees()),
                &format!(
                    "{what} (phi_2(0) = 180 deg - phi_1(0) = {} deg)",
                    show(180.0 - a.phi0.to_degrees())
                ),
            );
        }
        Ok(())
    }

    /// The shear preload δ_φ \[rad\] at which one contact's shear force
    /// carries half the weight: F_φ(δ_φ) = m g / 2.
    #[must_use]
    pub fn weight_shear(&self) -> f64 {
        let half_weight = 0.5 * self.mass * STANDARD_GRAVITY;
        half_weight * self.phi0 * (PI - self.phi0) * (self.finger.radius - self.delta_r0)
            / self.finger.shear_coefficient()
    }

    /// The scene of the grasp at contact height `l` \[mm\] on an object of
    /// half width `h` \[mm\].
    pub fn scene(&self, l: f64, h: f64) -> Result<Scene, InputError> {
        let d = self.weight_shear().to_degrees();
        let contact = |l: f64, phi0: f64, dphi: f64| ContactSpec {
            l,
            h: Some(h),
            phi0_deg: phi0.to_degrees(),
            delta_r0: self.delta_r0,
            delta_phi0_deg: dphi,
            face_deg: None,
            face: None,
            finger: None,
            mu: Some(self.mu),
        };
        Scene::from_spec(SceneFile {
            name: Some(format!("atlas l={l} h={h}")),
            finger: Some(self.finger),
            object: ObjectSpec {
                mass: self.mass,
                height: Some(self.height),
                width: Some(2.0 * h),
                polygon: None,
                inertia: None,
            },
            contacts: vec![contact(l, self.phi0, -d), contact(-l, PI - self.phi0, d)],
        })
    }
}

/// The dynamic run's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DynamicOptions {
    /// Initial angular velocity ω₀ \[rad/s\].
    pub omega0: f64,
    /// Simulated time \[s\].
    pub duration: f64,
    /// Step \[s\].
    pub dt: f64,
    /// Lock the object's translation (the paper's rotation-only setting);
    /// otherwise the object is free under gravity.
    pub lock_translation: bool,
}

/// What the dynamic run found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DynamicVerdict {
    /// The grasp held (see the module docs).
    pub held: bool,
    /// Largest |θ| \[deg\].
    pub max_theta_deg: f64,
    /// Largest COM displacement \[mm\].
    pub max_drift_mm: f64,
    /// A contact was lost.
    pub contact_lost: bool,
}

/// Runs the dynamic check of one scene.
pub fn dynamic_verdict(scene: &Scene, opt: &DynamicOptions) -> Result<DynamicVerdict, InputError> {
    let options = SceneOptions::default()
        .dt(opt.dt)
        .lock_translation(opt.lock_translation)
        .gravity(!opt.lock_translation);
    let mut sim =
        build_world(scene, &options).map_err(|e| InputError::new("scene", "", e.to_string()))?;
    sim.world.bodies[sim.object].set_angvel(real(opt.omega0), true);
    let steps = (opt.duration / opt.dt).round() as usize;
    let mut v = DynamicVerdict {
        held: true,
        max_theta_deg: 0.0,
        max_drift_mm: 0.0,
        contact_lost: false,
    };
    let n = scene.contacts.len();
    for _ in 0..steps {
        sim.step();
        let th = sim.theta().to_degrees();
        let p = sim.world.bodies[sim.object].translation();
        let drift = f(p.x).hypot(f(p.y)) * 1000.0;
        v.max_theta_deg = v.max_theta_deg.max(th.abs());
        v.max_drift_mm = v.max_drift_mm.max(drift);
        if sim.soft.reports().len() < n {
            v.contact_lost = true;
        }
        if !(th.is_finite() && drift.is_finite()) {
            v.max_theta_deg = 180.0;
            v.held = false;
            break;
        }
        if v.contact_lost || th.abs() > MAX_THETA_DEG || drift > MAX_DRIFT_MM {
            v.held = false;
            break;
        }
    }
    Ok(v)
}

/// One grid point of the atlas.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// Contact height above the COM \[mm\].
    pub l: f64,
    /// Half width \[mm\].
    pub h: f64,
    /// The verdicts, or why the grasp could not be made.
    pub outcome: Result<Verdicts, String>,
}

/// The verdicts at one grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdicts {
    /// δ_φ,1(0) \[deg\] (δ_φ,2(0) is its opposite).
    pub delta_phi0_deg: f64,
    /// (12) with l > 0: a stable weight-carrying hard grasp exists.
    pub hard: bool,
    /// Theorem 1 (9) with the soft preload forces held invariant.
    pub theorem1_preload: bool,
    /// Theorem 2 applies.
    pub theorem2: bool,
    /// (5) over the valid range.
    pub moment_stable: bool,
    /// Largest M(θ)/θ over the range \[N·mm/rad\].
    pub max_m_over_theta: f64,
    /// K = −dM/dθ at 0 \[N·mm/rad\].
    pub stiffness: Option<f64>,
    /// Valid range \[deg\].
    pub range_deg: (f64, f64),
    /// The dynamic check, when run.
    pub dynamic: Option<DynamicVerdict>,
}

/// The verdicts at one grid point.
pub fn cell(base: &AtlasBase, l: f64, h: f64, dynamic: Option<&DynamicOptions>) -> Cell {
    let outcome = (|| -> Result<Verdicts, InputError> {
        let scene = base.scene(l, h)?;
        let g = scene.grasp();
        let rep = stability::report(g, scene.mass);
        let r = g.valid_range();
        let dynamic = match dynamic {
            Some(o) => Some(dynamic_verdict(&scene, o)?),
            None => None,
        };
        Ok(Verdicts {
            delta_phi0_deg: -base.weight_shear().to_degrees(),
            hard: l > 0.0 && h / l <= base.mu,
            theorem1_preload: rep.theorem1.holds(),
            theorem2: rep.theorem2_applies,
            moment_stable: rep.moment_stability.holds(),
            max_m_over_theta: rep.moment_stability.evidence().max_m_over_theta,
            stiffness: g.stiffness(),
            range_deg: (r.lo.theta.to_degrees(), r.hi.theta.to_degrees()),
            dynamic,
        })
    })();
    Cell {
        l,
        h,
        outcome: outcome.map_err(|e| e.line()),
    }
}

/// Every grid point, computed on all cores, rows of l for each h.
#[must_use]
pub fn grid(
    base: &AtlasBase,
    ls: &[f64],
    hs: &[f64],
    dynamic: Option<&DynamicOptions>,
) -> Vec<Cell> {
    let points: Vec<(f64, f64)> = hs
        .iter()
        .flat_map(|&h| ls.iter().map(move |&l| (l, h)))
        .collect();
    let done = AtomicUsize::new(0);
    let total = points.len();
    // A progress line on standard error when the grid takes a while: the
    // dynamic check of a few dozen cells, or thousands without it.
    let report = total >= if dynamic.is_some() { 20 } else { 2000 };
    let step = (total / 20).max(1);
    let cells = points
        .par_iter()
        .map(|&(l, h)| {
            let c = cell(base, l, h, dynamic);
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            if report && (k % step == 0 || k == total) {
                eprint!("\ratlas: {k}/{total} cells");
            }
            c
        })
        .collect();
    if report {
        eprintln!();
    }
    cells
}

/// The atlas as CSV: `l_mm,h_mm,delta_phi0_deg,hard_12,theorem1_preload,
/// theorem2,moment_stable,max_M_over_theta,K,range_lo_deg,range_hi_deg,
/// dynamic_held,max_theta_deg,max_drift_mm,note`; empty cells where a value
/// does not exist.
#[must_use]
pub fn to_csv(cells: &[Cell]) -> String {
    use crate::number::cell as c;
    let mut o = String::from(
        "l_mm,h_mm,delta_phi0_deg,hard_12,theorem1_preload,theorem2,moment_stable,max_M_over_theta,K,range_lo_deg,range_hi_deg,dynamic_held,max_theta_deg,max_drift_mm,note\n",
    );
    for k in cells {
        match &k.outcome {
            Ok(v) => {
                let d = v.dynamic;
                let _ = writeln!(
                    o,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},",
                    c(Some(k.l)),
                    c(Some(k.h)),
                    c(Some(v.delta_phi0_deg)),
                    v.hard,
                    v.theorem1_preload,
                    v.theorem2,
                    v.moment_stable,
                    c(Some(v.max_m_over_theta)),
                    c(v.stiffness),
                    c(Some(v.range_deg.0)),
                    c(Some(v.range_deg.1)),
                    d.map_or(String::new(), |d| d.held.to_string()),
                    c(d.map(|d| d.max_theta_deg)),
                    c(d.map(|d| d.max_drift_mm)),
                );
            }
            Err(e) => {
                let _ = writeln!(
                    o,
                    "{},{},,,,,,,,,,,,,\"{}\"",
                    c(Some(k.l)),
                    c(Some(k.h)),
                    e.replace('"', "'")
                );
            }
        }
    }
    o
}

/// Colour of a cell where the criterion holds.
pub const HOLDS: RGBColor = RGBColor(44, 160, 44);
/// Colour of a cell where it fails.
pub const FAILS: RGBColor = RGBColor(200, 200, 200);
/// Colour of a cell where no grasp could be made.
pub const NO_GRASP: RGBColor = RGBColor(255, 255, 255);

/// Count of (holds, cells) below and above the COM for one criterion.
fn tally(cells: &[Cell], pick: &dyn Fn(&Verdicts) -> Option<bool>) -> [(usize, usize); 2] {
    let mut t = [(0, 0); 2];
    for k in cells {
        if let Ok(v) = &k.outcome {
            if let Some(b) = pick(v) {
                if k.l == 0.0 {
                    continue;
                }
                let i = usize::from(k.l > 0.0);
                t[i].1 += 1;
                t[i].0 += usize::from(b);
            }
        }
    }
    t
}

type Pick = dyn Fn(&Verdicts) -> Option<bool>;

/// The four criteria: title and how to read a cell.
fn criteria(mu: f64) -> Vec<(String, Box<Pick>)> {
    vec![
        (
            format!("hard finger, (12) with μ = {}", show(mu)),
            Box::new(|v: &Verdicts| Some(v.hard)),
        ),
        (
            "soft, Theorem 2 (51)".into(),
            Box::new(|v: &Verdicts| Some(v.theorem2)),
        ),
        (
            "soft, moment stability (5)".into(),
            Box::new(|v: &Verdicts| Some(v.moment_stable)),
        ),
        (
            "soft, Rapier plugin, kicked".into(),
            Box::new(|v: &Verdicts| v.dynamic.map(|d| d.held)),
        ),
    ]
}

/// For each of the four criteria, its title and the count of (holds, cells)
/// below and above the COM.
#[must_use]
pub fn criterion_tallies(cells: &[Cell], mu: f64) -> Vec<(String, [(usize, usize); 2])> {
    criteria(mu)
        .into_iter()
        .map(|(name, pick)| {
            let t = tally(cells, pick.as_ref());
            (name, t)
        })
        .collect()
}

/// The title lines and the legend with the base's numbers.
fn draw_header(
    top: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    base: &AtlasBase,
) -> Result<(), PlotError> {
    let mut lines: Vec<String> = title.lines().map(str::to_string).collect();
    lines.push(format!(
        "green: holds, grey: fails, white: no grasp; black line: the COM's height (l = 0). m = {} kg, H = {} mm, r = {} mm, δ_r(0) = {} mm, φ_1(0) = {}°",
        show(base.mass),
        show(base.height),
        show(base.finger.radius),
        show(base.delta_r0),
        crate::number::sig(base.phi0.to_degrees(), 4)
    ));
    for (i, line) in lines.iter().enumerate() {
        let size = if i == 0 { 18 } else { 13 };
        top.draw(&Text::new(
            line.clone(),
            (12, 6 + 24 * i as i32),
            ("sans-serif", size).into_font(),
        ))
        .map_err(draw_err)?;
    }
    Ok(())
}

/// The atlas as SVG: four maps (one per criterion) of l \[mm\] against h
/// \[mm\], each cell green where the criterion holds and grey where it fails;
/// the line l = 0 is the COM's height.
pub fn to_svg(
    cells: &[Cell],
    ls: &[f64],
    hs: &[f64],
    base: &AtlasBase,
    title: &str,
) -> Result<String, PlotError> {
    let half = |v: &[f64]| {
        if v.len() > 1 {
            0.5 * (v[1] - v[0])
        } else {
            1.0
        }
    };
    let (dl, dh) = (half(ls), half(hs));
    let (l0, l1) = (ls[0] - dl, ls[ls.len() - 1] + dl);
    let (h0, h1) = (hs[0] - dh, hs[hs.len() - 1] + dh);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(78);
        draw_header(&top, title, base)?;
        let panels = rest.split_evenly((2, 2));
        for (area, (name, pick)) in panels.iter().zip(criteria(base.mu)) {
            let t = tally(cells, pick.as_ref());
            let share = |(a, b): (usize, usize)| {
                if b == 0 {
                    "-".to_string()
                } else {
                    format!("{a}/{b}")
                }
            };
            let caption = if t[0].1 + t[1].1 == 0 {
                format!("{name}: not run")
            } else {
                format!("{name}: above {}, below {}", share(t[1]), share(t[0]))
            };
            let mut c = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(38)
                .y_label_area_size(50)
                .build_cartesian_2d(h0..h1, l0..l1)
                .map_err(draw_err)?;
            let (fx, fy) = (tick_formatter(h0, h1), tick_formatter(l0, l1));
            c.configure_mesh()
                .disable_mesh()
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .x_desc("half width h [mm]")
                .y_desc("contact height l [mm]")
                .label_style(("sans-serif", 11))
                .axis_desc_style(("sans-serif", 12))
                .draw()
                .map_err(draw_err)?;
            c.draw_series(cells.iter().map(|k| {
                let color = match &k.outcome {
                    Ok(v) => match pick(v) {
                        Some(true) => HOLDS,
                        Some(false) => FAILS,
                        None => NO_GRASP,
                    },
                    Err(_) => NO_GRASP,
                };
                Rectangle::new([(k.h - dh, k.l - dl), (k.h + dh, k.l + dl)], color.filled())
            }))
            .map_err(draw_err)?;
            c.draw_series(std::iter::once(PathElement::new(
                vec![(h0, 0.0), (h1, 0.0)],
                BLACK.stroke_width(2),
            )))
            .map_err(draw_err)?;
        }
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}
