//! One error type for programs that use several member crates: each crate's own error, unchanged.

/// An error of any member crate.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[cfg(feature = "io")]
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// The body model failed (loading, forward pass, fitting).
    #[cfg(feature = "smplx")]
    #[error(transparent)]
    Smplx(#[from] manikin_smplx::Error),
    /// Back texture or atlas baking failed.
    #[cfg(feature = "texgan")]
    #[error(transparent)]
    Texgan(#[from] manikin_texgan::Error),
    /// Retargeting, motion curves or export failed.
    #[cfg(feature = "animate")]
    #[error(transparent)]
    Animate(#[from] manikin_animate::Error),
    /// Fitting or stitching B-splines failed.
    #[cfg(feature = "bspline")]
    #[error(transparent)]
    Bspline(#[from] manikin_bspline::Error),
    /// The photo front end failed (nobody in the photo, a person index past those found).
    #[cfg(feature = "vision")]
    #[error(transparent)]
    Vision(#[from] manikin_vision::Error),
    /// Body assembly or the pipeline failed (bad images, keypoints, meshes, or a stage's crate).
    #[cfg(feature = "pipeline")]
    #[error(transparent)]
    Avatar(#[from] manikin_avatar::Error),
}

/// Results of the facade.
pub type Result<T, E = Error> = std::result::Result<T, E>;
