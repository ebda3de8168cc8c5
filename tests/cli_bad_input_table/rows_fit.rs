//! Rows of the bad-input table: `fit` and its data files.

use super::{FIT_HEADER, Row, cli, fit_file};

pub(super) fn rows() -> Vec<Row> {
    vec![
        // --- fit.
        Row {
            case: "fit --radius 0",
            example: "softgrasp fit --data ok.csv --radius 0".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "0"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = 0: must be a finite number > 0",
        },
        Row {
            case: "fit --radius negative",
            example: "softgrasp fit --data ok.csv --radius -10".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "-10"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = -10: must be a finite number > 0",
        },
        Row {
            case: "fit --radius NaN",
            example: "softgrasp fit --data ok.csv --radius nan".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "nan"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = NaN: must be a finite number > 0",
        },
        cli(
            "fit --radius not a number",
            &["fit", "--data", "x.csv", "--radius", "ten"],
            "--radius",
            "error: invalid value 'ten' for '--radius <MM>': invalid float literal",
        ),
        cli(
            "fit data file missing",
            &["fit", "--data", "/nonexistent/data.csv", "--radius", "10"],
            "--data",
            "error: --data = /nonexistent/data.csv: cannot be read: No such file or directory (os error 2)",
        ),
        fit_file(
            "fit data file empty",
            "",
            "--data",
            "error: --data = {FILE}: is empty; it needs the header delta_r,phi_deg,delta_phi_deg,F_r,F_phi",
        ),
        fit_file(
            "fit data without a needed column",
            "dr,phi\n1,2\n",
            "--data",
            "error: --data = {FILE}: has no column 'delta_r'; the header must name delta_r,phi_deg,delta_phi_deg,F_r,F_phi",
        ),
        fit_file(
            "fit data cell not a number",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,abc,1.2,0.3\n",
            "delta_phi_deg",
            "error: --data line 2, column delta_phi_deg = abc: must be a finite number",
        ),
        fit_file(
            "fit data cell missing",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2\n",
            "F_phi",
            "error: --data line 2, column F_phi = (empty): must be a finite number",
        ),
        fit_file(
            "fit data cell non-finite",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,inf,0.3\n",
            "F_r",
            "error: --data line 2, column F_r = inf: must be a finite number",
        ),
        fit_file(
            "fit data delta_r >= r",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n10,90,5,1.2,0.3\n",
            "data[0].delta_r",
            "error: data[0].delta_r = 10: must be in (0, 10) mm (--data line 2)",
        ),
        fit_file(
            "fit data phi outside (0, 180)",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n1,190,5,1.2,0.3\n",
            "data[1].phi",
            "error: data[1].phi = 190: must be in (0, 180) deg (--data line 3)",
        ),
        fit_file(
            "fit data |delta_phi| >= 180",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,200,1.2,0.3\n",
            "data[0].delta_phi",
            "error: data[0].delta_phi = 200: must be in (-180, 180) deg (--data line 2)",
        ),
        fit_file(
            "fit data without shear",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,0,1.2,0\n",
            "k_phi",
            "error: k_phi: the samples carry no information: every regressor is zero",
        ),
        fit_file(
            "fit data whose sums overflow",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1e308,0.3\n1,90,5,1e308,0.3\n",
            "k_r",
            "error: k_r: the fit overflows f64: the samples' deformations or forces are too large",
        ),
    ]
}
