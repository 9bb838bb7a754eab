//! The SMPL-X body model: load the official `.npz` files, pose bodies exactly as the reference Python package
//! `smplx` does (one or many at a time), use a built-in synthetic body when the licensed files are absent, and fit
//! bodies to 3-D or 2-D keypoints.
//!
//! | task | entry points |
//! |---|---|
//! | load a model | [`Model::read`], [`Model::from_npz`], [`LoadOptions`] (betas, expressions, hand PCA, flat hand mean, face contour, [`Simd`] path) |
//! | pose bodies | [`Model::forward`], [`Model::forward_batch`], [`Model::forward_rotations`], [`Params`], [`Output`] |
//! | the built-in body | [`builtin::model`], [`builtin::npz`] (synthetic, deterministic, in the SMPL-X file layout) |
//! | fit to keypoints | [`Model::fit_3d`], [`Model::fit_2d`], [`fit::openpose_targets`], [`fit::Camera`] |
//! | names and trees | [`joints`]: joint, vertex-joint and landmark names, parents, OpenPose maps |
//!
//! # Example
//! ```
//! use manikin_smplx::{builtin, Params};
//! let model = builtin::model(&Default::default())?;
//! let out = model.forward(&Params { betas: vec![1.0; 10], ..Default::default() })?;
//! println!("{} vertices, {} keypoints", out.vertices.len(), out.joints.len());
//! # Ok::<(), manikin_smplx::Error>(())
//! ```
//!
//! # Conventions
//! Metres, Y up, faces toward +Z, right-handed; axis-angle rotations in radians. Keypoints are numbered as the
//! reference's output `joints` ([`joints::keypoint_name`]).
//!
//! # Features
//! * `rayon` (default): [`Model::forward_batch`] runs blocks of bodies in parallel.

#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc)]
#![allow(clippy::needless_range_loop)]

pub mod builtin;
mod error;
pub mod fit;
mod forward;
pub mod joints;
mod linalg;
mod model;
pub mod rotation;
mod sparse;

pub use error::{Error, Result};
pub use forward::{Output, Params, RotationParams};
pub use linalg::Simd;
pub use model::{
    Hands, Landmarks, LoadOptions, Model, ModelKind, TopWeights, UvLayout, CONTOUR_POINTS,
    CONTOUR_ROWS, EXPRESSION_SPACE_DIM, SHAPE_SPACE_DIM,
};
pub use sparse::Csr;
