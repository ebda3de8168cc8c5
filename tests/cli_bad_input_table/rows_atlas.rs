//! Rows of the bad-input table: `atlas`.

use super::{Row, cli, e0};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- atlas.
        cli(
            "atlas --out neither .svg nor .png",
            &["atlas", "--out", "atlas.pdf"],
            "--out",
            "error: --out = atlas.pdf: must end in .svg or .png",
        ),
        cli(
            "atlas --dt 0",
            &["atlas", "--out", "atlas.svg", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --dt negative",
            &["atlas", "--out", "atlas.svg", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --dt too large",
            &["atlas", "--out", "atlas.svg", "--dt", "0.01"],
            "--dt",
            "error: --dt = 0.01: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --duration negative",
            &["atlas", "--out", "atlas.svg", "--duration", "-1"],
            "--duration",
            "error: --duration = -1: must be in (0, 10] s",
        ),
        cli(
            "atlas --duration too long",
            &["atlas", "--out", "atlas.svg", "--duration", "100"],
            "--duration",
            "error: --duration = 100: must be in (0, 10] s",
        ),
        cli(
            "atlas --duration of too many steps",
            &[
                "atlas",
                "--out",
                "atlas.svg",
                "--duration",
                "10",
                "--dt",
                "1e-6",
            ],
            "--duration",
            "error: --duration = 10: asks for 10000000 steps per cell; at most 1000000 (raise --dt)",
        ),
        cli(
            "atlas --omega0 beyond 100 rad/s",
            &["atlas", "--out", "atlas.svg", "--omega0", "1000"],
            "--omega0",
            "error: --omega0 = 1000: must be in [-100, 100] rad/s",
        ),
        cli(
            "atlas --mu negative",
            &["atlas", "--out", "atlas.svg", "--mu", "-1"],
            "--mu",
            "error: --mu = -1: must be a finite number >= 0",
        ),
        cli(
            "atlas --h-mm with a zero step",
            &["atlas", "--out", "atlas.svg", "--h-mm", "0:10:0"],
            "--h-mm",
            "error: --h-mm = 0:10:0: STEP must be > 0",
        ),
        cli(
            "atlas --h-mm with h <= 0",
            &["atlas", "--out", "atlas.svg", "--h-mm", "-5:10:5"],
            "--h-mm",
            "error: --h-mm = -5:10:5: every h must be > 0 mm; -5 is not",
        ),
        cli(
            "atlas --l-mm beyond the object",
            &["atlas", "--out", "atlas.svg", "--l-mm", "-100:100:5"],
            "--l-mm",
            "error: --l-mm = -100:100:5: every |l| must be below H/2 = 60 mm; -100 is not",
        ),
        cli(
            "atlas grid of too many cells",
            &["atlas", "--out", "atlas.svg", "--h-mm", "1:100000:1"],
            "--h-mm",
            "error: --h-mm = 1:100000:1: with --l-mm asks for more than 20000 cells",
        ),
        Row {
            case: "atlas base scene without radial preload",
            example: r#"softgrasp atlas --scene FILE (contact 0 "delta_r0": 0)"#.into(),
            args: vec!["atlas", "--scene", "{FILE}", "--out", "atlas.svg"],
            file: Some(e0(r#""delta_r0": 2.0"#, r#""delta_r0": 0"#).into_bytes()),
            field: "contacts[0].delta_r0",
            message: "error: contacts[0].delta_r0 = 0: must be > 0 mm for the atlas: without a radial preload there is no grasp",
        },
    ]
}
