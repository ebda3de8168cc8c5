//! `softgrasp balance`: the scene with preloads that make (15)–(16) hold
//! with the object's weight at θ = 0, written as a scene file.

use super::common::SceneSource;
use crate::error::CliError;
use crate::number::sig;
use crate::output::write_file;
use clap::Args;
use softgrasp_model::balance::LEAST_CHANGE_NORM;
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::scene::ContactSpec;
use softgrasp_model::{Balanced, Gravity, InputError, Scene, balance};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `softgrasp balance`.
#[derive(Debug, Args)]
pub(crate) struct BalanceArgs {
    #[command(flatten)]
    source: SceneSource,
    /// g \[m/s^2\]; the weight is m g. 0 balances the contact forces alone,
    /// (15)-(16) as the paper writes them.
    #[arg(long, value_name = "M_PER_S2", default_value_t = STANDARD_GRAVITY, allow_hyphen_values = true)]
    g: f64,
    /// Direction of gravity in the object's frame at theta = 0 \[deg\],
    /// counter-clockwise from +x (-90: along -y).
    #[arg(long = "gravity-deg", value_name = "DEG", default_value_t = -90.0, allow_hyphen_values = true)]
    gravity_deg: f64,
    /// The balanced scene file to write (JSON that `softgrasp check --scene`
    /// reads).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
}

/// Solves the preloads, writes `--out` and returns what changed and the
/// residual force \[N\] and moment \[N*mm\].
pub(crate) fn run(a: &BalanceArgs) -> Result<String, CliError> {
    let scene = a.source.load()?;
    let gravity = Gravity {
        g_m_per_s2: a.g,
        direction_deg: a.gravity_deg,
    };
    let b = balanced(&scene, gravity)?;
    crate::warnings::emit(&crate::warnings::gravity_direction(
        "--gravity-deg",
        a.gravity_deg,
    ));
    let json = serde_json::to_string_pretty(&b.scene.spec).unwrap_or_default();
    write_file(&a.out, &format!("{json}\n"))?;
    let mut o = summary(&scene, &b);
    let _ = writeln!(o, "wrote {}", a.out.display());
    Ok(o)
}

/// [`balance`] with the `--g` and `--gravity-deg` names in its errors, and
/// the balanced scene named `<name>-balanced`.
pub(crate) fn balanced(scene: &Scene, gravity: Gravity) -> Result<Balanced, InputError> {
    let mut b = balance(scene, gravity).map_err(|e| match e.field.as_str() {
        "g" => InputError {
            field: "--g".into(),
            ..e
        },
        "gravity_deg" => InputError {
            field: "--gravity-deg".into(),
            ..e
        },
        _ => e,
    })?;
    let name = format!("{}-balanced", scene.name);
    b.scene.spec.name = Some(name.clone());
    b.scene.name = name;
    Ok(b)
}

/// Each contact of the scene file as given and as balanced.
pub(crate) fn given_and_balanced<'a>(
    scene: &'a Scene,
    b: &'a Balanced,
) -> impl Iterator<Item = (&'a ContactSpec, &'a ContactSpec)> {
    scene.spec.contacts.iter().zip(&b.scene.spec.contacts)
}

/// The preloads before and after, the residual and the note on the norm.
pub(crate) fn summary(scene: &Scene, b: &Balanced) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "balanced {}: preloads that make (15)-(16) hold with the weight at theta = 0",
        scene.name
    );
    for (i, (c0, c1)) in given_and_balanced(scene, b).enumerate() {
        let _ = writeln!(
            o,
            "contact {}: delta_r0 = {} mm (given {}{}), delta_phi0_deg = {} deg (given {})",
            i + 1,
            sig(c1.delta_r0, 9),
            sig(c0.delta_r0, 9),
            if i == 0 { ", the grip, kept" } else { "" },
            sig(c1.delta_phi0_deg, 9),
            sig(c0.delta_phi0_deg, 9)
        );
    }
    let r = &b.residual;
    let _ = writeln!(
        o,
        "residual: force ({}, {}) N, moment {} N*mm",
        sig(r.force.x, 3),
        sig(r.force.y, 3),
        sig(r.moment, 3)
    );
    let note = if b.least_change {
        format!(
            "note: {} contacts give more unknowns than the three equations; the preloads are the least change from the given ones in {LEAST_CHANGE_NORM}",
            scene.contacts.len()
        )
    } else {
        "note: two contacts: the one exact solution of the three equations".to_string()
    };
    let _ = writeln!(o, "{note}");
    o
}
