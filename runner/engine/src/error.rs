//! Runner errors: values with context (file, key, line/column), printed once by `main`.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where in an experiment file a problem is.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    /// The experiment file.
    pub file: PathBuf,
    /// 1-based line and column, if known.
    pub line_col: Option<(usize, usize)>,
    /// Dotted key path, if known (e.g. `sweep.n`).
    pub key: Option<String>,
}

/// An error of the runner, with enough context to be actionable.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A problem in an experiment file (syntax, unknown key, wrong type, rejected parameter).
    Config { at: Location, message: String },
    /// A file-system or encoding problem.
    Io { path: PathBuf, message: String },
    /// A problem with command-line arguments.
    Usage(String),
    /// Anything else, already phrased for the user.
    Other(String),
}

impl Error {
    /// A configuration error at a file (and optionally a key and position).
    pub fn config(
        file: &Path,
        line_col: Option<(usize, usize)>,
        key: Option<String>,
        message: impl Into<String>,
    ) -> Self {
        Error::Config { at: Location { file: file.to_path_buf(), line_col, key }, message: message.into() }
    }
    /// An I/O error on a path.
    pub fn io(path: &Path, e: impl fmt::Display) -> Self {
        Error::Io { path: path.to_path_buf(), message: e.to_string() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Config { at, message } => {
                write!(f, "{}", at.file.display())?;
                if let Some((l, c)) = at.line_col {
                    write!(f, ":{l}:{c}")?;
                }
                if let Some(k) = &at.key {
                    write!(f, ": key `{k}`")?;
                }
                write!(f, ": {message}")
            }
            Error::Io { path, message } => write!(f, "{}: {message}", path.display()),
            Error::Usage(m) | Error::Other(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for Error {}

/// Result alias of the runner.
pub type Result<T> = std::result::Result<T, Error>;
