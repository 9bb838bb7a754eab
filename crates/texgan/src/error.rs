//! The one error type of this crate.

use std::path::PathBuf;

/// Everything that can go wrong rendering, reading or writing back-texture data, or training.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// Mesh arrays that do not fit together (a triangle index past the positions, UV triangles of another
    /// count, rest positions of another length).
    #[error("{0}: the arrays do not fit together")]
    MeshShape(&'static str),
    /// Images of the wrong size.
    #[error("{what}: expected {expected}, got {got}")]
    ImageSize {
        /// Which images.
        what: String,
        /// The size needed.
        expected: String,
        /// The sizes given.
        got: String,
    },
    /// A weights, optimiser or checkpoint file that cannot be read or written, or holds another network.
    #[error("{}: {message}", path.display())]
    Weights {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// A data-set folder whose files do not pair up or are not what the layout says.
    #[error("{}: {message}", path.display())]
    DataSet {
        /// The file or folder.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Options that cannot work (no training pairs, a zero batch, a width that does not divide).
    #[error("{0}")]
    Options(String),
}

impl Error {
    /// A [`Error::Weights`] for `path`.
    pub(crate) fn weights(path: impl Into<PathBuf>, message: impl std::fmt::Display) -> Self {
        Error::Weights {
            path: path.into(),
            message: message.to_string(),
        }
    }
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
