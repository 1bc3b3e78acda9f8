//! Exit codes: 0 success, 1 runtime failure, 2 bad input (unreadable or invalid files,
//! bad arguments). Library errors that mean "the input is wrong" are wrapped in
//! [`BadInput`] by the command that knows it, so the code is decided in one place.

use std::process::ExitCode;

/// Marks an error as caused by the user's input (exit code 2).
#[derive(Debug)]
pub struct BadInput(pub anyhow::Error);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:#}", self.0)
    }
}

impl std::error::Error for BadInput {}

/// Wraps `err` as bad input.
pub fn bad_input(err: impl Into<anyhow::Error>) -> anyhow::Error {
    anyhow::Error::new(BadInput(err.into()))
}

/// Extension for `Result`: `.bad_input()?` marks the error as the user's input.
pub trait ResultExt<T> {
    /// Marks the error (if any) as bad input.
    fn bad_input(self) -> anyhow::Result<T>;
}

impl<T, E: Into<anyhow::Error>> ResultExt<T> for Result<T, E> {
    fn bad_input(self) -> anyhow::Result<T> {
        self.map_err(bad_input)
    }
}

/// The process exit code for an error.
pub fn code_for(err: &anyhow::Error) -> ExitCode {
    if err.chain().any(|e| e.is::<BadInput>()) {
        ExitCode::from(2)
    } else {
        ExitCode::from(1)
    }
}
