//! The paper's example 2 in Rapier with soft fingertips: the quasi-static
//! torque against M(theta), and a release from theta = 0, as tables.
//!
//! `cargo run --release --example paper_example_2`

fn main() -> std::process::ExitCode {
    match softgrasp::example_tables::paper_example("ex2") {
        Ok(text) => {
            print!("{text}");
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}
