//! Writing a command's results: files, and the text for standard output.
//!
//! Every failure becomes [`CliError::Io`] naming the file (or `stdout`), so
//! that a full disk exits with code 1 and one line, never a panic.

use crate::error::CliError;
use std::io::Write;
use std::path::Path;

/// Writes `text` to `path`, creating parent directories.
pub fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    write_bytes(path, text.as_bytes())
}

/// Writes `bytes` to `path`, creating parent directories.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let io = |source| CliError::Io {
        path: path.display().to_string(),
        source,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(path, bytes).map_err(io)
}

/// Writes `text` to `out`, the command's standard output.
pub fn write_stdout(out: &mut dyn Write, text: &str) -> Result<(), CliError> {
    out.write_all(text.as_bytes())
        .map_err(|source| CliError::Io {
            path: "stdout".to_string(),
            source,
        })
}
