//! The one error type of this crate.

/// Everything that can go wrong rendering, reading or writing back-texture data.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// Inputs that do not fit together (mesh arrays, data-set files).
    #[error("{0}")]
    Input(String),
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
