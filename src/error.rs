//! What can go wrong in a command, and the exit code each failure gives.
//!
//! A leaf of the crate: every part of the command returns these errors, so
//! this module may depend on nothing of the command itself.

use softgrasp_model::InputError;

/// What can go wrong in a command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad input: exit code 2.
    #[error("{0}")]
    Input(#[from] InputError),
    /// An output could not be written: exit code 1.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
}

impl CliError {
    /// The exit code: 2 for bad input, 1 otherwise.
    #[must_use]
    pub fn code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Io { .. } => 1,
        }
    }
}
