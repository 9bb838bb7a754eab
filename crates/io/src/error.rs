//! The one error type of this crate.

use std::path::PathBuf;

/// Everything that can go wrong reading or writing files in `manikin-io`.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An operating-system error on a path.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// An I/O error on an in-memory or already-open stream.
    #[error("{0}")]
    Stream(#[from] std::io::Error),
    /// The input is not a well-formed file of the expected format.
    #[error("{format}: {message}")]
    Format {
        /// Which format (`"npz"`, `"BVH"`, …).
        format: &'static str,
        /// What is wrong, with a location where one is known.
        message: String,
    },
    /// A declared size exceeds what the file holds or a safety limit: nothing was allocated for it.
    #[error("{what}: {claimed} bytes declared, at most {limit} allowed")]
    TooLarge {
        /// What was being read.
        what: String,
        /// The declared size in bytes.
        claimed: u64,
        /// The limit in bytes.
        limit: u64,
    },
    /// An array or attribute has the wrong shape or length.
    #[error("{what}: expected {expected}, got {got}")]
    Shape {
        /// Which array or attribute.
        what: String,
        /// The expected shape.
        expected: String,
        /// The actual shape.
        got: String,
    },
    /// A value is NaN or infinite, or otherwise out of range.
    #[error("{what}: {message}")]
    Value {
        /// Which value.
        what: String,
        /// What is wrong with it.
        message: String,
    },
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

pub(crate) fn format_error(format: &'static str, message: impl Into<String>) -> Error {
    Error::Format {
        format,
        message: message.into(),
    }
}

/// Attaches the path to an I/O error.
pub(crate) trait IoContext<T> {
    fn at(self, path: &std::path::Path) -> Result<T>;
}

impl<T> IoContext<T> for std::io::Result<T> {
    fn at(self, path: &std::path::Path) -> Result<T> {
        self.map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })
    }
}
