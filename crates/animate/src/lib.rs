//! Motion for manikin: skeletons and clips, retargeting onto SMPL-X, B-spline motion curves, a synthetic motion
//! library, action matching, and glTF export of an animated body.
//!
//! | task | entry points |
//! |---|---|
//! | skeletons and clips | [`Skeleton`] (from BVH, from SMPL-X), [`Clip`] (from BVH, from positions-only tracks) |
//! | retargeting | [`Retarget`], [`JointMap`] (conventions detected by name, or a user map) |
//! | motion curves | [`MotionCurves`] (smooth, resample, time-warp, loop, compress, keyframes), [`blend`], [`smooth`] |
//! | export | [`gltf_model`], [`gltf_skinned`] (any skinned mesh): skinned, animated, expression morph targets |
//! | motion library (synthetic) | [`library::record`], [`library::dataset`]: the ten UTKinect actions, Kinect tracks and BVH |
//! | action matching | [`classify::evaluate`] (DTW and covariance 1-NN, leave one subject out), [`utkinect::load`] |
//!
//! Conventions: metres, seconds, Y up, characters face +Z with their left on +X (the SMPL-X rest pose).

#![warn(missing_docs)]

pub mod classify;
mod clip;
mod curves;
mod error;
mod export;
pub mod library;
mod retarget;
pub mod utkinect;

pub use clip::{Clip, Skeleton};
pub use curves::{
    angle_between, blend, largest_step_deg, smooth, Compressed, Fit, MotionCurves, RotationCurve,
};
pub use error::{Error, Result};
pub use export::{
    expression_morph_name, gltf_clip, gltf_model, gltf_skinned, ExportOptions, SkinnedMesh,
    UvCorners,
};
pub use retarget::{
    normalize, Convention, JointMap, Quality, Retarget, Units, CONVENTIONS, REQUIRED,
};
