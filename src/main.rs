//! The `softgrasp` command. See `softgrasp --help`.

fn main() -> std::process::ExitCode {
    softgrasp::cli::run(std::env::args_os())
}
