//! `softgrasp paper`: the paper's three examples reproduced: their verdicts,
//! sweep tables, the claims report and the figures.

use super::common::plot_error;
use crate::describe;
use crate::error::CliError;
use crate::figures::{FigureKind, MomentOptions, figure};
use crate::number::sig;
use crate::output::write_file;
use crate::paper_report::{paper_grid, report_markdown};
use crate::sweep;
use clap::Args;
use softgrasp_model::stability::StabilityReport;
use softgrasp_model::{Gravity, Scene};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `softgrasp paper`.
#[derive(Debug, Args)]
pub(crate) struct PaperArgs {
    /// Directory for the sweep tables and report.md (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/paper")]
    out: PathBuf,
}

/// Writes the sweep tables, report.md (with the examples' balanced preloads
/// beside the printed ones) and the figures to `--out`; returns
/// the verdicts and the names of the files written.
pub(crate) fn run(a: &PaperArgs) -> Result<String, CliError> {
    let dir = &a.out;
    let scenes = [
        Scene::preset("ex1")?,
        Scene::preset("ex2")?,
        Scene::preset("ex3")?,
    ];
    let mut text = String::new();
    for s in &scenes {
        let rows = sweep::rows(s.grasp(), &paper_grid(s.grasp()));
        let path = dir.join(format!("{}_sweep.csv", s.name));
        write_file(&path, &sweep::to_csv(&rows, s.contacts.len()))?;
        let _ = writeln!(text, "{}", describe::check_text(s));
        let _ = writeln!(text, "wrote {}\n", path.display());
    }
    let mut report = report_markdown(&scenes)?;
    report.push_str(&balanced_section(&scenes));
    report.push_str(&write_figures(&scenes, dir)?);
    let path = dir.join("report.md");
    write_file(&path, &report)?;
    let _ = writeln!(text, "wrote {}", path.display());
    Ok(text)
}

/// The report's section on the examples with balanced preloads
/// (`softgrasp balance` with the default gravity): the preloads beside the
/// printed ones, and each verdict of the printed and the balanced grasp.
fn balanced_section(scenes: &[Scene]) -> String {
    let mut md = String::from(
        "\n## The examples with balanced preloads\n\n\
         The printed preloads give M(0) = 0 but leave a net force, since (15) has no weight. \
         `softgrasp balance` keeps contact 1's delta_r0 (the grip) and solves the other \
         delta_r0 and every delta_phi0 so that (15)-(16) hold with the weight m g along -y \
         (g = 9.80665 m/s^2) at theta = 0.\n",
    );
    for s in scenes {
        let _ = writeln!(md, "\n### {}\n", s.name);
        let b = match super::balance::balanced(s, Gravity::default()) {
            Ok(b) => b,
            Err(e) => {
                let _ = writeln!(md, "No balanced preload exists: `{}`.", e.line());
                continue;
            }
        };
        let _ = writeln!(
            md,
            "| contact | delta_r0 printed [mm] | balanced | delta_phi0 printed [deg] | balanced |\n|---|---|---|---|---|"
        );
        for (i, (c0, c1)) in super::balance::given_and_balanced(s, &b).enumerate() {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} |",
                i + 1,
                sig(c0.delta_r0, 6),
                sig(c1.delta_r0, 6),
                sig(c0.delta_phi0_deg, 6),
                sig(c1.delta_phi0_deg, 6)
            );
        }
        let _ = writeln!(
            md,
            "\nResidual of the balanced preloads: force ({}, {}) N, moment {} N*mm.\n",
            sig(b.residual.force.x, 3),
            sig(b.residual.force.y, 3),
            sig(b.residual.moment, 3)
        );
        let (p, q) = (describe::report_of(s), describe::report_of(&b.scene));
        let _ = writeln!(
            md,
            "| quantity | printed | balanced | changes |\n|---|---|---|---|"
        );
        for (what, a, c) in verdict_rows(s, &p, &b.scene, &q) {
            let change = if a == c { "no" } else { "yes" };
            let _ = writeln!(md, "| {what} | {a} | {c} | {change} |");
        }
    }
    md
}

/// (quantity, printed, balanced) for the balanced-preload table.
fn verdict_rows(
    s: &Scene,
    p: &StabilityReport,
    b: &Scene,
    q: &StabilityReport,
) -> Vec<(String, String, String)> {
    let force = |r: &StabilityReport| {
        let f = r.equilibrium.force;
        format!("({}, {}) N", sig(f.x, 4), sig(f.y, 4))
    };
    let k = |r: &StabilityReport| {
        r.stiffness
            .map_or("undefined".into(), |k| format!("{} N*mm/rad", sig(k, 5)))
    };
    let period = |sc: &Scene| {
        sc.grasp()
            .small_oscillation_period(sc.inertia)
            .map_or("none".into(), |t| format!("{} ms", sig(t * 1e3, 5)))
    };
    let range = |r: &StabilityReport| {
        format!(
            "{} .. {} deg",
            describe::deg(r.range.lo.theta),
            describe::deg(r.range.hi.theta)
        )
    };
    let mut rows = vec![
        (
            "net force with the weight, (2)".to_string(),
            force(p),
            force(q),
        ),
        (
            "M(0)".into(),
            format!("{} N*mm", sig(p.m_at_zero, 4)),
            format!("{} N*mm", sig(q.m_at_zero, 4)),
        ),
        ("valid range".into(), range(p), range(q)),
        ("K".into(), k(p), k(q)),
        ("small-oscillation period".into(), period(s), period(b)),
        (
            "moment stability (5)".into(),
            p.moment_stability.describe(),
            q.moment_stability.describe(),
        ),
    ];
    for (i, (a, c)) in p.lemma1.iter().zip(&q.lemma1).enumerate() {
        rows.push((
            format!("Lemma 1, contact {}", i + 1),
            a.describe(),
            c.describe(),
        ));
    }
    for (i, (a, c)) in p
        .theorem2_condition
        .iter()
        .zip(&q.theorem2_condition)
        .enumerate()
    {
        rows.push((
            format!("(51), contact {}", i + 1),
            a.describe(),
            c.describe(),
        ));
    }
    let applies = |r: &StabilityReport| {
        if r.theorem2_applies {
            "applies"
        } else if r.theorem2_at_boundary {
            "at the boundary, within rounding"
        } else {
            "does not apply"
        }
        .to_string()
    };
    rows.push(("Theorem 2".into(), applies(p), applies(q)));
    rows.push((
        "Theorem 1 (9), hard finger".into(),
        p.theorem1.describe(),
        q.theorem1.describe(),
    ));
    rows.push((
        "(10), hard finger".into(),
        p.condition10.describe(),
        q.condition10.describe(),
    ));
    rows
}

/// `softgrasp paper`'s figures: for each scene, `<name>_moments.svg`,
/// `<name>_forces.svg` and `<name>_scene.svg` in `dir`. Returns the report's
/// "Figures" section, which links them.
fn write_figures(scenes: &[Scene], dir: &Path) -> Result<String, CliError> {
    let figs = [
        (
            FigureKind::Scene,
            "scene",
            "the grasp at θ = 0 with the forces to scale",
        ),
        (
            FigureKind::Moments,
            "moments",
            "M_r, M_φ, M, M_h against θ, and the plugin's torque",
        ),
        (FigureKind::Forces, "forces", "F_r,i and F_φ,i against θ"),
    ];
    let paper_fig = |name: &str| match name {
        "example-1" => ("8", "9"),
        "example-2" => ("10", "11"),
        _ => ("12", "-"),
    };
    let mut md = String::from("\n## Figures\n\n");
    for s in scenes {
        let (fm, ff) = paper_fig(&s.name);
        let _ = writeln!(md, "### {}\n", s.name);
        for (kind, tag, what) in figs {
            let file = format!("{}_{tag}.svg", s.name);
            let path = dir.join(&file);
            let svg =
                figure(s, kind, &MomentOptions::default()).map_err(|e| plot_error(e, &path))?;
            write_file(&path, &svg)?;
            let paper = match kind {
                FigureKind::Scene => format!("Fig. {fm}(a)"),
                FigureKind::Moments => format!("Fig. {fm}(b)"),
                FigureKind::Forces if ff != "-" => format!("Fig. {ff}"),
                FigureKind::Forces | FigureKind::Release => "no figure in the paper".to_string(),
            };
            let _ = writeln!(md, "- [{file}]({file}): {what} ({paper})");
        }
        let _ = writeln!(md, "\n![{} moments]({}_moments.svg)\n", s.name, s.name);
    }
    Ok(md)
}
