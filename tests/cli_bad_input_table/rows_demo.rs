//! Rows of the bad-input table: `demo gripper`.

use super::{Row, cli};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- demo gripper.
        cli(
            "demo --grip negative",
            &["demo", "gripper", "--grip", "-1"],
            "--grip",
            "error: --grip = -1: must be in (0, 100] N",
        ),
        cli(
            "demo --grip too large",
            &["demo", "gripper", "--grip", "1000"],
            "--grip",
            "error: --grip = 1000: must be in (0, 100] N",
        ),
        cli(
            "demo --dt 0",
            &["demo", "gripper", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 0.0166667] s (at most 1/60 s, 60 Hz)",
        ),
        cli(
            "demo --dt negative",
            &["demo", "gripper", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 0.0166667] s (at most 1/60 s, 60 Hz)",
        ),
        cli(
            "demo --mu negative",
            &["demo", "gripper", "--mu", "-1"],
            "--mu",
            "error: --mu = -1: must be in [0, 10]",
        ),
        cli(
            "demo --t-after 0",
            &["demo", "gripper", "--t-after", "0"],
            "--t-after",
            "error: --t-after = 0: must be in (0, 10] s",
        ),
        cli(
            "demo --l-mm off the face",
            &["demo", "gripper", "--l-mm", "100"],
            "--l-mm",
            "error: --l-mm = 100: must be in [-50, 50] mm (the fingertip stays on the face)",
        ),
        cli(
            "demo --impulse too large",
            &["demo", "gripper", "--impulse", "1"],
            "--impulse",
            "error: --impulse = 1: must be in [-0.1, 0.1] N*m*s",
        ),
        cli(
            "demo of an unknown name",
            &["demo", "juggler"],
            "juggler",
            "error: invalid value 'juggler' for '<NAME>' [possible values: gripper]",
        ),
    ]
}
