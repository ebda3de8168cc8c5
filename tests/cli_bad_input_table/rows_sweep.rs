//! Rows of the bad-input table: `sweep --theta-deg`.

use super::{Row, cli};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- sweep --theta-deg.
        cli(
            "a theta range with a zero step",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:0"],
            "--theta-deg",
            "error: --theta-deg = 0:1:0: STEP must be > 0",
        ),
        cli(
            "a theta range with a negative step",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:-0.1"],
            "--theta-deg",
            "error: --theta-deg = 0:1:-0.1: STEP must be > 0",
        ),
        cli(
            "a theta range with STOP below START",
            &["sweep", "--preset", "ex1", "--theta-deg", "2:-2:0.1"],
            "--theta-deg",
            "error: --theta-deg = 2:-2:0.1: STOP must not be below START",
        ),
        cli(
            "a million-row theta range",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1e6:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1e6:1: asks for 1000001 rows; at most 100000 are allowed",
        ),
        cli(
            "a theta range whose row count overflows",
            &[
                "sweep",
                "--preset",
                "ex1",
                "--theta-deg",
                "-1e308:1e308:1e300",
            ],
            "--theta-deg",
            "error: --theta-deg = -1e308:1e308:1e300: asks for more than 100000 rows",
        ),
        cli(
            "a theta range that is not numbers",
            &["sweep", "--preset", "ex1", "--theta-deg", "a:b:c"],
            "--theta-deg",
            "error: --theta-deg = a:b:c: 'a' is not a finite number; the form is START:STOP:STEP in degrees",
        ),
        cli(
            "a theta range of two parts",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1: must be START:STOP:STEP in degrees, e.g. -2:2:0.1",
        ),
        cli(
            "a non-finite theta",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1e400:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1e400:1: '1e400' is not a finite number; the form is START:STOP:STEP in degrees",
        ),
        cli(
            "a missing --theta-deg",
            &["sweep", "--preset", "ex1"],
            "--theta-deg",
            "error: the following required arguments were not provided: --theta-deg <START:STOP:STEP>",
        ),
    ]
}
