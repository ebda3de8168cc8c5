//! Rows of the bad-input table: added after the first table, of any subcommand, then
//! `balance` and misspelled options. They stay last, in the order they came,
//! so that every earlier row keeps its number.

use super::{C1, EX1_FILE, FIT_HEADER, Row, TINY, cli, e0, e1, ex1, fit_file, scene};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- Added later (appended, so that row numbers stay).
        scene(
            "phi0 within 1e-9 deg of the fingertip's base",
            r#""phi0_deg": 1e-12"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 1e-12"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = 1.000000e-12: must be at least 1e-9 deg from 0 and 180, where the shear law (14) is singular",
        ),
        scene(
            "a blank unknown key",
            r#"" ": 1"#,
            ex1(r#""name": "example-1","#, r#"" ": 1, "name": "example-1","#),
            "\" \"",
            r#"error: " ": unknown field ` `, expected one of `name`, `finger`, `object`, `contacts` (line 1, column 4)"#,
        ),
        cli(
            "a scene path that holds a newline",
            &["check", "--scene", "no\nsuch.json"],
            "--scene",
            r#"error: --scene = no\nsuch.json: cannot be read: No such file or directory (os error 2)"#,
        ),
        cli(
            "atlas --omega0 NaN",
            &["atlas", "--out", "atlas.svg", "--omega0", "nan"],
            "--omega0",
            "error: --omega0 = NaN: must be in [-100, 100] rad/s",
        ),
        cli(
            "atlas --h-mm of two parts",
            &["atlas", "--out", "atlas.svg", "--h-mm", "10:60"],
            "--h-mm",
            "error: --h-mm = 10:60: must be START:STOP:STEP in mm, e.g. -2:2:0.1",
        ),
        cli(
            "demo --impulse NaN",
            &["demo", "gripper", "--impulse", "nan"],
            "--impulse",
            "error: --impulse = NaN: must be in [-0.1, 0.1] N*m*s",
        ),
        scene(
            "a subnormal mass (its uniform inertia underflows to 0)",
            r#""mass": 5e-324"#,
            ex1(r#""mass": 0.3"#, r#""mass": 5e-324"#),
            "object.mass",
            "error: object.mass = 4.940656e-324: must be in [1e-9, 1e9] kg",
        ),
        scene(
            "inertia below 1e-18 kg·mm²",
            r#""inertia": 1e-20"#,
            ex1(r#""width": 100.0"#, r#""width": 100.0, "inertia": 1e-20"#),
            "object.inertia",
            "error: object.inertia = 1.000000e-20: must be in [1e-18, 1e21] kg*mm^2",
        ),
        scene(
            "a default inertia below 1e-18 kg·mm² (1 µg on a 20 nm square)",
            r#""mass": 1e-9, "polygon": [[1e-5, -1e-5], …], contacts with h = 1e-5 on a 1 nm finger"#,
            TINY.to_string(),
            "object.inertia",
            "error: object.inertia = 6.666667e-20: the uniform-density default for this mass and shape must be in [1e-18, 1e21] kg*mm^2; give object.inertia",
        ),
        cli(
            "bench --runs 0",
            &["bench", "--runs", "0"],
            "--runs",
            "error: --runs = 0: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs negative",
            &["bench", "--runs", "-3"],
            "--runs",
            "error: --runs = -3: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs beyond 100",
            &["bench", "--runs", "101"],
            "--runs",
            "error: --runs = 101: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs not whole",
            &["bench", "--runs", "2.5"],
            "--runs",
            "error: invalid value '2.5' for '--runs <N>': invalid digit found in string",
        ),
        Row {
            case: "phi0 above 180 at the second contact, caught by sweep",
            example: r#""phi0_deg": 190 at contact 2; softgrasp sweep --scene FILE --theta-deg 0:1:1"#
                .to_string(),
            args: vec!["sweep", "--scene", "{FILE}", "--theta-deg", "0:1:1"],
            file: Some(e1(r#""phi0_deg": 90.0"#, r#""phi0_deg": 190"#).into_bytes()),
            field: "contacts[1].phi0_deg",
            message: "error: contacts[1].phi0_deg = 190: must be in (0, 180)",
        },
        cli(
            "a theta step fine enough for 10^8 rows",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:100000:0.001"],
            "--theta-deg",
            "error: --theta-deg = 0:100000:0.001: asks for 100000001 rows; at most 100000 are allowed",
        ),
        cli(
            "an empty --theta-deg",
            &["sweep", "--preset", "ex1", "--theta-deg", ""],
            "--theta-deg",
            "error: --theta-deg: must be START:STOP:STEP in degrees, e.g. -2:2:0.1",
        ),
        scene(
            "wrong type in the shipped, multi-line ex1.json: the line is counted",
            r#""mass": "heavy" in scenes/ex1.json"#,
            EX1_FILE.replacen(r#""mass": 0.3"#, r#""mass": "heavy""#, 1),
            "object.mass",
            r#"error: object.mass: invalid type: string "heavy", expected f64 (line 4, column 28)"#,
        ),
        scene(
            "unknown object field",
            r#""colour": 1"#,
            ex1(r#""mass": 0.3"#, r#""mass": 0.3, "colour": 1"#),
            "object.colour",
            "error: object.colour: unknown field `colour`, expected one of `mass`, `height`, `width`, `polygon`, `inertia` (line 1, column 112)",
        ),
        cli(
            "sweep --format unknown",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:1", "--format", "xml"],
            "--format",
            "error: invalid value 'xml' for '--format <FORMAT>' [possible values: csv, json]",
        ),
        fit_file(
            "fit data cell not a number, after a good line",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n1,90,abc,1.2,0.3\n",
            "--data line 3",
            "error: --data line 3, column delta_phi_deg = abc: must be a finite number",
        ),
        fit_file(
            "fit data phi outside (0, 180)",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,190,5,1.2,0.3\n",
            "data[0].phi",
            "error: data[0].phi = 190: must be in (0, 180) deg (--data line 2)",
        ),
        Row {
            case: "fit without --radius or --scene",
            example: "softgrasp fit --data ok.csv".into(),
            args: vec!["fit", "--data", "{FILE}"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n2,80,-8,4.7,-1\n").into_bytes()),
            field: "--radius",
            message: "error: --radius: missing: give the fingertip radius r [mm] with --radius MM, or --scene FILE to take it from a scene",
        },
        fit_file(
            "fit data with one sample, fewer than the two coefficients",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n",
            "data",
            "error: data = 1 sample: needs at least 2 samples (k_r and k_phi): one sample fits any coefficient exactly and leaves no residual to judge it by",
        ),
        // --- balance.
        cli(
            "balance: a contact would have to pull",
            &["balance", "--preset", "ex1", "--g", "20", "--gravity-deg", "0", "--out", "b.json"],
            "contacts[1].delta_r0",
            "error: contacts[1].delta_r0: no balanced preload: contact 2 would have to pull, F_r = -1.2624782783865918 N <= 0, so it loses contact (delta_r <= 0)",
        ),
        cli(
            "balance: a shear beyond 180 deg",
            &["balance", "--preset", "ex1", "--g", "1000", "--out", "b.json"],
            "contacts[0].delta_phi0_deg",
            "error: contacts[0].delta_phi0_deg: no balanced preload: contact 1 would need F_phi = -149.99999999999997 N, a shear delta_phi = -487.95180722891564 deg beyond +-180",
        ),
        Row {
            case: "balance: friction exceeded at a contact that gives mu",
            example: r#""mu": 0.1 at contact 1; softgrasp balance --scene FILE --out b.json"#.into(),
            args: vec!["balance", "--scene", "{FILE}", "--out", "b.json"],
            file: Some(e0(r#""delta_r0": 2.0"#, r#""delta_r0": 2.0, "mu": 0.1"#).into_bytes()),
            field: "contacts[0].mu",
            message: "error: contacts[0].mu = 0.1: no balanced preload within friction: contact 1 would need |F_phi| = 1.4709975000000004 N against mu F_r = 0.47375217216134086 N",
        },
        Row {
            case: "balance: one contact",
            example: "a scene with one contact; softgrasp balance --scene FILE --out b.json".into(),
            args: vec!["balance", "--scene", "{FILE}", "--out", "b.json"],
            file: Some(ex1(&format!(", {{{C1}}}"), "").into_bytes()),
            field: "contacts",
            message: "error: contacts = 1 contact: balance needs at least two contacts: one contact's forces have no moment-free way to carry a weight and its own grip",
        },
        cli(
            "balance --g negative",
            &["balance", "--preset", "ex1", "--g", "-1", "--out", "b.json"],
            "--g",
            "error: --g = -1: must be a finite number >= 0 m/s^2",
        ),
        cli(
            "balance --gravity-deg not finite",
            &["balance", "--preset", "ex1", "--gravity-deg", "inf", "--out", "b.json"],
            "--gravity-deg",
            "error: --gravity-deg = inf: must be a finite number of degrees",
        ),
        cli(
            "balance without --out",
            &["balance", "--preset", "ex1"],
            "--out",
            "error: the following required arguments were not provided: --out <FILE>",
        ),
        // --- misspellings keep clap's tip and point to the help.
        cli(
            "a misspelt flag",
            &["check", "--scen", "x.json"],
            "--scen",
            "error: unexpected argument '--scen' (did you mean '--scene'?); see 'softgrasp check --help'",
        ),
        cli(
            "a misspelt subcommand",
            &["chek", "--preset", "ex1"],
            "chek",
            "error: unrecognized subcommand 'chek' (did you mean 'check'?); see 'softgrasp --help'",
        ),
        Row {
            case: "fit --scene with fingertips of different radii",
            example: r#"contact 2 with "finger": {"radius": 12, ...}; softgrasp fit --data d.csv --scene FILE"#.into(),
            args: vec!["fit", "--data", "d.csv", "--scene", "{FILE}"],
            file: Some(
                e1(
                    r#""delta_r0": 2.0"#,
                    r#""delta_r0": 2.0, "finger": {"radius": 12.0, "k_r": 0.377, "k_phi": 0.166}"#,
                )
                .into_bytes(),
            ),
            field: "--scene",
            message: "error: --scene = {FILE}: has fingertips of different radii; give the measured one with --radius MM",
        },
        // --- demo gripper: the step's bounds, up to a game's 60 Hz.
        cli(
            "demo --dt NaN",
            &["demo", "gripper", "--dt", "nan"],
            "--dt",
            "error: --dt = NaN: must be in (0, 0.0166667] s (at most 1/60 s, 60 Hz)",
        ),
        cli(
            "demo --dt above 1/60 s",
            &["demo", "gripper", "--dt", "0.02"],
            "--dt",
            "error: --dt = 0.02: must be in (0, 0.0166667] s (at most 1/60 s, 60 Hz)",
        ),
        cli(
            "demo --game-dt 0",
            &["demo", "gripper", "--game-dt", "0"],
            "--game-dt",
            "error: --game-dt = 0: must be in (0, 0.0166667] s (at most 1/60 s, 60 Hz)",
        ),
        // --- simulate: a release too short for one step.
        cli(
            "simulate --duration under half a step",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "0.0001",
                "--dt",
                "0.001",
            ],
            "--duration",
            "error: --duration = 0.0001: is under half a step of --dt = 0.001 s, so no step would run",
        ),
    ]
}
