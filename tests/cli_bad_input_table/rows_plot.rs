//! Rows of the bad-input table: `plot`.

use super::{Row, cli};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- plot.
        cli(
            "plot --out neither .svg nor .png",
            &["plot", "--preset", "ex1", "--out", "fig.pdf"],
            "--out",
            "error: --out = fig.pdf: must end in .svg or .png",
        ),
        cli(
            "plot --dt 0",
            &["plot", "--preset", "ex1", "--out", "fig.svg", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 1e-3] s",
        ),
        cli(
            "plot --dt negative",
            &["plot", "--preset", "ex1", "--out", "fig.svg", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 1e-3] s",
        ),
        cli(
            "plot --scale-m-h 0",
            &[
                "plot",
                "--preset",
                "ex1",
                "--out",
                "fig.svg",
                "--scale-m-h",
                "0",
            ],
            "--scale-m-h",
            "error: --scale-m-h = 0: must be a finite number > 0",
        ),
        cli(
            "plot --scale-m-phi NaN",
            &[
                "plot",
                "--preset",
                "ex1",
                "--out",
                "fig.svg",
                "--scale-m-phi",
                "nan",
            ],
            "--scale-m-phi",
            "error: --scale-m-phi = NaN: must be a finite number > 0",
        ),
        cli(
            "plot --no-sim with --kind scene",
            &[
                "plot", "--preset", "ex1", "--out", "fig.svg", "--kind", "scene", "--no-sim",
            ],
            "--kind",
            "error: --kind = scene: --no-sim, --scale-m-phi and --scale-m-h are for --kind moments",
        ),
        cli(
            "plot without --out",
            &["plot", "--preset", "ex1"],
            "--out",
            "error: the following required arguments were not provided: --out <FILE>",
        ),
    ]
}
