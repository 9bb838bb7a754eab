//! The one error type of this crate.

/// Everything that can go wrong assembling a body or running the pipeline.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] manikin_io::Error),
    /// The body model failed (loading, forward pass, fitting).
    #[error(transparent)]
    Smplx(#[from] manikin_smplx::Error),
    /// Back texture or atlas baking failed.
    #[error(transparent)]
    Texgan(#[from] manikin_texgan::Error),
    /// Retargeting, motion curves or export failed.
    #[error(transparent)]
    Animate(#[from] manikin_animate::Error),
    /// Fitting or stitching B-splines failed.
    #[error(transparent)]
    Bspline(#[from] manikin_bspline::Error),
    /// The photo front end failed (nobody in the photo, a person index past those found).
    #[error(transparent)]
    Vision(#[from] manikin_vision::Error),
    /// A mesh's arrays do not fit together.
    #[error("mesh arrays do not fit: {vertices} vertices, {attributes} attribute values at stride {stride}, a triangle index ≥ {vertices}")]
    MeshShape {
        /// Vertices.
        vertices: usize,
        /// Attribute values.
        attributes: usize,
        /// Attribute values per vertex.
        stride: usize,
    },
    /// A mesh position is NaN or infinite.
    #[error("mesh positions must be finite")]
    NonFinite,
    /// An edge shared by more than two triangles.
    #[error("edge {a}–{b} has {triangles} triangles: Loop subdivision needs a manifold mesh")]
    NonManifold {
        /// One end of the edge.
        a: u32,
        /// The other end.
        b: u32,
        /// Triangles on it.
        triangles: usize,
    },
    /// Hand replacement needs the SMPL-X skeleton.
    #[error("hand replacement needs the 55 SMPL-X joints, the model has {0}")]
    NotSmplx(usize),
    /// The cuts leave no gap to bridge.
    #[error("the cuts must leave a gap to bridge: body_cut {body_cut} + hand_cut {hand_cut} must be > 0")]
    HandCuts {
        /// Cut before the wrist (m).
        body_cut: f32,
        /// Start of the hand part after the wrist (m).
        hand_cut: f32,
    },
    /// A replacement hand is empty or not open at exactly one boundary.
    #[error(
        "the {side} hand must have exactly one open boundary (at the wrist), it has {boundaries}"
    )]
    HandBoundary {
        /// `left` or `right`.
        side: &'static str,
        /// Open boundaries found (0 for an empty mesh).
        boundaries: usize,
    },
    /// No open forearm boundary near a wrist after the cut.
    #[error("no open forearm boundary near the {0} wrist")]
    NoForearmLoop(&'static str),
    /// The photo's focal length is not a positive number of pixels.
    #[error("the photo's focal length must be a positive number of pixels, got {0}")]
    Focal(f32),
    /// The front image is too small or not square.
    #[error("the front image must be square and at least 32 px (got {width}×{height}): pad it to a square around the person")]
    FrontImage {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// The mask and the front image differ in size.
    #[error("the mask is {mask:?}, the front image {front:?}: they must match")]
    MaskSize {
        /// Mask width and height.
        mask: (u32, u32),
        /// Front width and height.
        front: (u32, u32),
    },
    /// A front image with no mask and no transparent background.
    #[error("the front image has no mask: give one (white = person) or save the image with an alpha channel that is transparent around the person")]
    NoMask,
    /// Keypoints were given without the image they were detected on.
    #[error("keypoints need the front image they were detected on")]
    KeypointsWithoutFront,
    /// Too few keypoints to fit or place the body.
    #[error(
        "the keypoints hold no person: {found} detected body points, at least {needed} needed"
    )]
    TooFewKeypoints {
        /// Body keypoints with positive confidence.
        found: usize,
        /// The least the stage needs.
        needed: usize,
    },
    /// The keypoints cannot be explained by an upright body seen from the front.
    #[error("the keypoints do not fit an upright front view of the body")]
    NotAFrontView,
    /// A keyframe's rotation count differs from the skeleton's joints.
    #[error("a keyframe has {got} rotations, the SMPL-X skeleton {expected} joints")]
    KeyframeJoints {
        /// Rotations in the keyframe.
        got: usize,
        /// Joints of the skeleton.
        expected: usize,
    },
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
