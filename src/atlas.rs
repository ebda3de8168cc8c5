//! `softgrasp atlas`: which stability criteria hold for a symmetric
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

use crate::cli::{CliError, write_file};
use crate::plot::{PlotError, draw_err, f, real};
use crate::theta::ThetaRange;
use plotters::prelude::*;
use rapier_softfinger::scene::{SceneOptions, build_world};
use rayon::prelude::*;
use softgrasp_model::error::show;
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::scene::{ContactSpec, ObjectSpec};
use softgrasp_model::stability;
use softgrasp_model::{Fingertip, InputError, Scene, SceneFile};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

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
            h,
            phi0_deg: phi0.to_degrees(),
            delta_r0: self.delta_r0,
            delta_phi0_deg: dphi,
            face_deg: None,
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
    points
        .par_iter()
        .map(|&(l, h)| cell(base, l, h, dynamic))
        .collect()
}

/// The atlas as CSV: `l_mm,h_mm,delta_phi0_deg,hard_12,theorem1_preload,
/// theorem2,moment_stable,max_M_over_theta,K,range_lo_deg,range_hi_deg,
/// dynamic_held,max_theta_deg,max_drift_mm,note`; empty cells where a value
/// does not exist.
#[must_use]
pub fn to_csv(cells: &[Cell]) -> String {
    use crate::output::cell as c;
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
        let root = SVGBackend::with_string(&mut buf, (crate::plot::WIDTH, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, rest) = root.split_vertically(78);
        let mut lines: Vec<String> = title.lines().map(str::to_string).collect();
        lines.push(format!(
            "green: holds, grey: fails, white: no grasp; black line: the COM's height (l = 0). m = {} kg, H = {} mm, r = {} mm, δ_r(0) = {} mm, φ_1(0) = {}°",
            show(base.mass),
            show(base.height),
            show(base.finger.radius),
            show(base.delta_r0),
            crate::output::sig(base.phi0.to_degrees(), 4)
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
            let caption = format!("{name}: above {}, below {}", share(t[1]), share(t[0]));
            let mut c = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(38)
                .y_label_area_size(50)
                .build_cartesian_2d(h0..h1, l0..l1)
                .map_err(draw_err)?;
            c.configure_mesh()
                .disable_mesh()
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

/// Arguments of `softgrasp atlas`.
#[derive(Debug, clap::Args)]
pub struct AtlasArgs {
    /// A scene file giving the object, fingertip, φ(0) and δ_r(0) (default: --preset ex1).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub scene: Option<PathBuf>,
    /// A built-in scene: ex1, ex2 or ex3.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// The map (must end in .svg).
    #[arg(long, value_name = "FILE.svg")]
    pub out: PathBuf,
    /// Also write every cell's numbers to this CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Half widths h START:STOP:STEP \[mm\].
    #[arg(
        long = "h-mm",
        value_name = "START:STOP:STEP",
        default_value = "10:60:5",
        allow_hyphen_values = true
    )]
    pub h_mm: String,
    /// Contact heights l START:STOP:STEP \[mm\] (default: 21 heights from r above the bottom to r below the top).
    #[arg(
        long = "l-mm",
        value_name = "START:STOP:STEP",
        allow_hyphen_values = true
    )]
    pub l_mm: Option<String>,
    /// Friction coefficient of the hard-finger criterion (12).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub mu: f64,
    /// Perturbation: initial angular velocity of the object \[rad/s\].
    #[arg(
        long,
        value_name = "RAD_PER_S",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    pub omega0: f64,
    /// Simulated time of each dynamic check \[s\].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.2,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    /// Time step of the dynamic checks \[s\].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-4,
        allow_hyphen_values = true
    )]
    pub dt: f64,
    /// Lock the object's translation in the dynamic check (the paper's
    /// rotation-only setting); by default it is free under gravity.
    #[arg(long)]
    pub lock_translation: bool,
    /// Skip the dynamic check.
    #[arg(long)]
    pub no_sim: bool,
}

fn positive_in(flag: &str, x: f64, max: f64, unit: &str) -> Result<f64, InputError> {
    if x.is_finite() && x > 0.0 && x <= max {
        Ok(x)
    } else {
        Err(InputError::new(
            flag,
            show(x),
            format!("must be in (0, {}] {unit}", show(max)),
        ))
    }
}

/// `softgrasp atlas`.
pub fn run(a: &AtlasArgs, out: &mut dyn std::io::Write) -> Result<(), CliError> {
    crate::plot::check_svg_path("--out", &a.out)?;
    let scene = match (&a.scene, &a.preset) {
        (Some(p), _) => Scene::load(p)?,
        (None, Some(n)) => Scene::preset(n)?,
        (None, None) => Scene::preset("ex1")?,
    };
    if !(a.mu.is_finite() && a.mu >= 0.0) {
        return Err(InputError::new("--mu", show(a.mu), "must be a finite number >= 0").into());
    }
    if !a.omega0.is_finite() || a.omega0.abs() > 100.0 {
        return Err(
            InputError::new("--omega0", show(a.omega0), "must be in [-100, 100] rad/s").into(),
        );
    }
    positive_in("--duration", a.duration, 10.0, "s")?;
    positive_in("--dt", a.dt, 1e-3, "s")?;
    let steps = a.duration / a.dt;
    if steps > 1e6 {
        return Err(InputError::new(
            "--duration",
            show(a.duration),
            format!(
                "asks for {} steps per cell; at most 1000000 (raise --dt)",
                show(steps.round())
            ),
        )
        .into());
    }
    let base = AtlasBase::from_scene(&scene, a.mu);
    if base.delta_r0 <= 0.0 {
        return Err(InputError::new(
            "contacts[0].delta_r0",
            show(base.delta_r0),
            "must be > 0 mm for the atlas: without a radial preload there is no grasp",
        )
        .into());
    }
    let hs = ThetaRange::parse("--h-mm", &a.h_mm)?.values();
    if let Some(h) = hs.iter().find(|h| **h <= 0.0) {
        return Err(InputError::new(
            "--h-mm",
            &a.h_mm,
            format!("every h must be > 0 mm; {} is not", show(*h)),
        )
        .into());
    }
    let ls = match &a.l_mm {
        Some(t) => ThetaRange::parse("--l-mm", t)?.values(),
        None => {
            let top = 0.5 * base.height - base.finger.radius;
            if top <= 0.0 {
                return Err(InputError::new(
                    "object.height",
                    show(base.height),
                    "must exceed the fingertip's diameter for the default --l-mm",
                )
                .into());
            }
            (0..21)
                .map(|k| -top + 2.0 * top * f64::from(k) / 20.0)
                .collect()
        }
    };
    if let Some(l) = ls.iter().find(|l| l.abs() >= 0.5 * base.height) {
        return Err(InputError::new(
            "--l-mm",
            a.l_mm.clone().unwrap_or_default(),
            format!(
                "every |l| must be below H/2 = {} mm; {} is not",
                show(0.5 * base.height),
                show(*l)
            ),
        )
        .into());
    }
    if hs.len() * ls.len() > 20_000 {
        return Err(InputError::new(
            "--h-mm",
            &a.h_mm,
            "with --l-mm asks for more than 20000 cells",
        )
        .into());
    }
    let dynamic = DynamicOptions {
        omega0: a.omega0,
        duration: a.duration,
        dt: a.dt,
        lock_translation: a.lock_translation,
    };
    let started = std::time::Instant::now();
    let cells = grid(&base, &ls, &hs, (!a.no_sim).then_some(&dynamic));
    let elapsed = started.elapsed().as_secs_f64();
    let title = format!(
        "{}: where a symmetric grasp carrying its weight is stable\ndynamic check: kick ω₀ = {} rad/s, {} s, dt = {} s, {}",
        scene.name,
        show(a.omega0),
        show(a.duration),
        show(a.dt),
        if a.lock_translation {
            "translation locked"
        } else {
            "object free under gravity"
        }
    );
    let svg =
        to_svg(&cells, &ls, &hs, &base, &title).map_err(|e| crate::plot::cli_error(e, &a.out))?;
    write_file(&a.out, &svg)?;
    if let Some(p) = &a.csv {
        write_file(p, &to_csv(&cells))?;
    }
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{} cells ({} l x {} h) in {:.2} s on {} threads; shear preload delta_phi0 = -/+{} deg carries m g = {} N",
        cells.len(),
        ls.len(),
        hs.len(),
        elapsed,
        rayon::current_num_threads(),
        crate::output::sig(base.weight_shear().to_degrees(), 4),
        crate::output::sig(base.mass * STANDARD_GRAVITY, 4)
    );
    for (name, pick) in criteria(base.mu) {
        let t = tally(&cells, pick.as_ref());
        let _ = writeln!(
            text,
            "{name}: holds above the COM in {}/{} cells, below it in {}/{}",
            t[1].0, t[1].1, t[0].0, t[0].1
        );
    }
    let _ = writeln!(text, "wrote {}", a.out.display());
    if let Some(p) = &a.csv {
        let _ = writeln!(text, "wrote {}", p.display());
    }
    out.write_all(text.as_bytes())
        .map_err(|source| CliError::Io {
            path: "stdout".into(),
            source,
        })
}
