//! Runs the `softgrasp` binary for every row of the "Bad input" table of
//! docs/reliability.md and checks exit code 2, exactly one stderr line
//! `error: ...` that names the field and equals the table's message, no
//! panic, nothing on stdout; and that the table in the docs lists every
//! row's message.
//!
//! `SOFTGRASP_PRINT_TABLE=1 cargo test --test cli_bad_input_table -- --nocapture`
//! prints the rows as markdown, with the messages the binary gives.

mod rows_atlas;
mod rows_check;
mod rows_demo;
mod rows_fit;
mod rows_later;
mod rows_plot;
mod rows_simulate;
mod rows_sweep;
#[path = "../support/mod.rs"]
mod support;

use std::path::PathBuf;
use std::process::Output;
use support::{scratch_dir, scratch_file, softgrasp_in};

/// Example 1 on one line: each scene row edits one thing in it.
const EX1: &str = r#"{"name": "example-1", "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 0.3, "height": 120.0, "width": 100.0}, "contacts": [{"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}, {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}]}"#;

/// Example 1 as shipped, over several lines: an error's line is counted.
const EX1_FILE: &str = include_str!("../../crates/softgrasp-model/scenes/ex1.json");

/// Example 1 with its rectangle as a polygon.
const BOX: &str = r#""polygon": [[50, -60], [50, 60], [-50, 60], [-50, -60]]"#;

/// A 1 µg object on a 20 nm square held by 1 nm fingertips: within every
/// bound but the default inertia's.
const TINY: &str = r#"{"finger": {"radius": 1e-6, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 1e-9, "polygon": [[1e-5, -1e-5], [1e-5, 1e-5], [-1e-5, 1e-5], [-1e-5, -1e-5]]}, "contacts": [{"l": 0, "h": 1e-5, "phi0_deg": 90, "delta_r0": 1e-7, "delta_phi0_deg": 0}, {"l": 0, "h": 1e-5, "phi0_deg": 90, "delta_r0": 1e-7, "delta_phi0_deg": 0}]}"#;

/// EX1 with `from` (which must occur once) replaced by `to`.
fn ex1(from: &str, to: &str) -> String {
    assert_eq!(EX1.matches(from).count(), 1, "{from}");
    EX1.replacen(from, to, 1)
}

/// EX1 with the object `{"mass": 0.3, <object>}`.
fn ex1_object(object: &str) -> String {
    ex1(
        r#""object": {"mass": 0.3, "height": 120.0, "width": 100.0}"#,
        &format!(r#""object": {{"mass": 0.3, {object}}}"#),
    )
}

/// One row of the table.
struct Row {
    /// What is wrong, as the docs' first column says it.
    case: &'static str,
    /// The example input, for the docs (a scene edit or a command line).
    example: String,
    /// The command line; `{FILE}` stands for the row's scratch file.
    args: Vec<&'static str>,
    /// The scratch file's contents, if the row needs one.
    file: Option<Vec<u8>>,
    /// The field the message must name.
    field: &'static str,
    /// The exact stderr line; `{FILE}` stands for the scratch file.
    message: &'static str,
}

const CHECK: &[&str] = &["check", "--scene", "{FILE}"];

fn scene(
    case: &'static str,
    example: &str,
    json: String,
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: example.to_string(),
        args: CHECK.to_vec(),
        file: Some(json.into_bytes()),
        field,
        message,
    }
}

fn cli(
    case: &'static str,
    args: &[&'static str],
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: format!("softgrasp {}", args.join(" ")),
        args: args.to_vec(),
        file: None,
        field,
        message,
    }
}

fn fit_file(
    case: &'static str,
    csv: &'static str,
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: format!("fit --radius 10 --data with `{}`", csv.replace('\n', "⏎")),
        args: vec!["fit", "--data", "{FILE}", "--radius", "10"],
        file: Some(csv.as_bytes().to_vec()),
        field,
        message,
    }
}

const FIT_HEADER: &str = "delta_r,phi_deg,delta_phi_deg,F_r,F_phi";

/// Example 1's first contact, as in EX1.
const C0: &str =
    r#""l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#;
/// Example 1's second contact, as in EX1.
const C1: &str =
    r#""l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0"#;

/// EX1 with `from` (which must occur once in contact 0) replaced by `to`.
fn e0(from: &str, to: &str) -> String {
    assert_eq!(C0.matches(from).count(), 1, "{from}");
    ex1(C0, &C0.replacen(from, to, 1))
}

/// EX1 with `from` (which must occur once in contact 1) replaced by `to`.
fn e1(from: &str, to: &str) -> String {
    assert_eq!(C1.matches(from).count(), 1, "{from}");
    ex1(C1, &C1.replacen(from, to, 1))
}

/// EX1 with its rectangle replaced by the polygon `p`.
fn poly(p: &str) -> String {
    ex1_object(&format!(r#""polygon": {p}"#))
}

/// Every row: docs/reliability.md cites rows by their place in this list,
/// so the modules come in the table's order and new rows go last.
fn rows() -> Vec<Row> {
    [
        rows_check::rows(),
        rows_sweep::rows(),
        rows_simulate::rows(),
        rows_fit::rows(),
        rows_plot::rows(),
        rows_atlas::rows(),
        rows_demo::rows(),
        rows_later::rows(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

fn scratch(index: usize, bytes: &[u8]) -> PathBuf {
    scratch_file("cli_bad_input_table", &format!("row{index:03}.in"), bytes)
}

fn run(row: &Row, index: usize) -> (Output, String) {
    let file = row
        .file
        .as_ref()
        .map(|b| scratch(index, b).display().to_string())
        .unwrap_or_default();
    let args: Vec<String> = row
        .args
        .iter()
        .map(|a| a.replace("{FILE}", &file))
        .collect();
    let out = softgrasp_in(&scratch_dir(""), &args);
    (out, file)
}

#[test]
fn every_row_of_the_bad_input_table_exits_2_with_its_one_line() {
    let print = std::env::var_os("SOFTGRASP_PRINT_TABLE").is_some();
    let mut failures = Vec::new();
    for (i, row) in rows().iter().enumerate() {
        let (out, file) = run(row, i);
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        let line = err.trim_end().to_string();
        if print {
            let shown = if file.is_empty() {
                line.clone()
            } else {
                line.replace(&file, "FILE")
            };
            let example = row.example.replace('\n', "\\n");
            println!(
                "| {} | {} | `` {} `` | row {i} |",
                row.case,
                example.replace('|', "\\|"),
                shown.replace('|', "\\|")
            );
            continue;
        }
        let mut bad = |why: String| failures.push(format!("row {i} ({}): {why}", row.case));
        if out.status.code() != Some(2) {
            bad(format!("exit code {:?}, stderr {err:?}", out.status.code()));
        }
        if err.trim_end().lines().count() != 1 || !err.ends_with('\n') {
            bad(format!("not exactly one stderr line: {err:?}"));
        }
        if !err.starts_with("error: ") {
            bad(format!("does not start with 'error: ': {err:?}"));
        }
        if !line.contains(row.field) {
            bad(format!("does not name {:?}: {line:?}", row.field));
        }
        if err.contains("panicked") || err.contains("RUST_BACKTRACE") {
            bad(format!("panic: {err:?}"));
        }
        if !out.stdout.is_empty() {
            bad(format!(
                "stdout not empty: {:?}",
                String::from_utf8_lossy(&out.stdout)
            ));
        }
        let want = row.message.replace("{FILE}", &file);
        if line != want {
            bad(format!("message\n  got  {line:?}\n  want {want:?}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_docs_table_lists_every_message() {
    let doc = include_str!("../../docs/reliability.md");
    let mut missing = Vec::new();
    for (i, row) in rows().iter().enumerate() {
        let shown = row.message.replace("{FILE}", "FILE").replace('|', "\\|");
        if !doc.contains(&format!("`` {shown} `` | row {i} |")) {
            missing.push(format!("row {i}: {shown}"));
        }
    }
    assert!(
        missing.is_empty(),
        "docs/reliability.md lacks:\n{}",
        missing.join("\n")
    );
}
