//! The crate's top-level error, with the exit status of the CLI contract.

use crate::algebra::AlgebraError;
use std::fmt;

/// What can stop a command.
#[derive(Debug)]
pub enum Error {
    /// Bad usage (exit status 2).
    Usage(String),
    /// Bad input: a file or an expression, with where (exit status 2).
    Input(String),
    /// An exact computation failed where it should not (exit status 1).
    Algebra(AlgebraError),
    /// Exact and float disagree, or a certificate does not verify (exit status 1).
    Inconsistency(String),
    /// Writing output failed (exit status 1).
    Io(std::io::Error),
}

impl Error {
    /// The exit status of the contract: 2 for usage and input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Usage(_) | Error::Input(_) => 2,
            _ => 1,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) => write!(f, "usage: {m}"),
            Error::Input(m) => write!(f, "{m}"),
            Error::Algebra(e) => write!(f, "internal error in exact arithmetic: {e}"),
            Error::Inconsistency(m) => write!(f, "internal inconsistency: {m}"),
            Error::Io(e) => write!(f, "i/o error: {e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<AlgebraError> for Error {
    fn from(e: AlgebraError) -> Self {
        Error::Algebra(e)
    }
}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e)
    }
}

/// The longest user text a message quotes in full.
pub const QUOTE_CHARS: usize = 60;

/// The user's text for a message, in quotes, cut to [`QUOTE_CHARS`] characters.
pub fn quote(t: &str) -> String {
    let n = t.chars().count();
    if n <= QUOTE_CHARS {
        format!("'{t}'")
    } else {
        let head: String = t.chars().take(QUOTE_CHARS).collect();
        format!("'{head}…' ({n} characters)")
    }
}

/// Results of commands.
pub type Result<T> = std::result::Result<T, Error>;
