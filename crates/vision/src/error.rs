//! The one error type of this crate.

/// Everything that can go wrong finding people in a photo.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A photo with no pixels, or too many to process.
    #[error("photo of {width}×{height} pixels: {reason}")]
    Photo {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
        /// Why it cannot be used.
        reason: &'static str,
    },
    /// No person in the photo: the detector found nobody scoring `min_score`, or the landmark network did not
    /// confirm what it found.
    #[error("no person found in the photo (the detector's best score was {best_score:.2}, {min_score} needed, and the landmark network must confirm it)")]
    NoPerson {
        /// The best detection score seen, 0 when none.
        best_score: f32,
        /// The score a detection needs.
        min_score: f32,
    },
    /// A person index past the people found.
    #[error("person {index} asked for, but only {found} found (0 is the largest)")]
    PersonIndex {
        /// The index asked for.
        index: usize,
        /// How many people were found.
        found: usize,
    },
    /// The shipped network weights did not load (a broken build).
    #[error("the {network} network's weights did not load: {message}")]
    Weights {
        /// Which network.
        network: &'static str,
        /// What went wrong.
        message: String,
    },
    /// A network returned an output of an unexpected size or with non-finite values.
    #[error("the {network} network returned {what}")]
    Output {
        /// Which network.
        network: &'static str,
        /// What was wrong with it.
        what: String,
    },
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
