//! The one error type of this crate.

/// Everything that can go wrong reading, retargeting, fitting or classifying motion.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// The body model refused its input.
    #[error(transparent)]
    Body(#[from] manikin_smplx::Error),
    /// A B-spline fit failed.
    #[error(transparent)]
    Spline(#[from] manikin_bspline::Error),
    /// The source skeleton's joints could not be matched to SMPL-X.
    #[error(
        "no joint map fits the skeleton: could not map {unmapped:?} (known conventions: {tried})"
    )]
    UnknownSkeleton {
        /// Required SMPL-X joints left without a source joint under the best convention.
        unmapped: Vec<String>,
        /// The conventions that were tried.
        tried: String,
    },
    /// A joint name that is not in the skeleton.
    #[error("unknown joint `{0}`")]
    UnknownJoint(String),
    /// Wrong sizes, counts or shapes.
    #[error("{what}: expected {expected}, got {got}")]
    Shape {
        /// What was checked.
        what: String,
        /// The expected size.
        expected: String,
        /// What was found.
        got: String,
    },
    /// A value is NaN, infinite or out of range.
    #[error("{what}: {message}")]
    Value {
        /// The value.
        what: String,
        /// What is wrong.
        message: String,
    },
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

pub(crate) fn value_error(what: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Value {
        what: what.into(),
        message: message.into(),
    }
}

pub(crate) fn shape_error(
    what: impl Into<String>,
    expected: impl Into<String>,
    got: impl Into<String>,
) -> Error {
    Error::Shape {
        what: what.into(),
        expected: expected.into(),
        got: got.into(),
    }
}
