//! The one error type of this crate.

/// Everything that can go wrong loading, posing or fitting a body model.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed (path, format, size limits).
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// A required array is absent from the model file.
    #[error("model file: required array `{key}` is missing")]
    Missing {
        /// The array's name in the file.
        key: &'static str,
    },
    /// An array or parameter has the wrong shape or length.
    #[error("`{key}`: expected {expected}, got {got}")]
    Shape {
        /// The array or parameter.
        key: String,
        /// The expected shape.
        expected: String,
        /// What was found.
        got: String,
    },
    /// A value is NaN, infinite or out of range (an index past the end, a parent after its child, …).
    #[error("`{key}`: {message}")]
    Value {
        /// The array or parameter.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A name that the model does not know (joint, keypoint, parameter).
    #[error("unknown {what} `{name}`")]
    Unknown {
        /// What kind of name.
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// A fit was given nothing to fit (no keypoints with positive weight, an empty OpenPose file, …).
    #[error("nothing to fit: {0}")]
    Empty(String),
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

pub(crate) fn shape_error(
    key: impl Into<String>,
    expected: impl Into<String>,
    got: impl Into<String>,
) -> Error {
    Error::Shape {
        key: key.into(),
        expected: expected.into(),
        got: got.into(),
    }
}

pub(crate) fn value_error(key: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Value {
        key: key.into(),
        message: message.into(),
    }
}

/// Fails with [`Error::Value`] naming `key` when any value is NaN or infinite.
pub(crate) fn check_finite(key: &str, values: impl IntoIterator<Item = f32>) -> Result<()> {
    match values.into_iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(value_error(key, format!("element {i} is NaN or infinite"))),
    }
}
