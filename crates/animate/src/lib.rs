//! Motion for manikin: skeletons and clips, retargeting onto SMPL-X, B-spline motion curves, a synthetic motion
//! library, action matching, and glTF export of an animated body.
//!
//! | task | entry points |
//! |---|---|
//! | skeletons and clips | [`Skeleton`] (from BVH, from SMPL-X), [`Clip`] (from BVH, from positions-only tracks) |
//! | retargeting | [`Retarget`] (up axis and units from the motion: [`Retarget::with_motion`]; partial skeletons), [`JointMap`] (conventions detected by name, or a user map) |
//! | motion curves | [`MotionCurves`] (smooth, resample, time-warp, loop, compress, keyframes), [`blend`], [`smooth`] |
//! | export | [`gltf_model`], [`gltf_skinned`] (any skinned mesh): skinned, animated, expression morph targets, standing on y = 0 facing +Z ([`place_character`], [`ExportFrame`], [`RootMotion`]); [`vrm_avatar`] for VRM 1.0 |
//! | motion library (synthetic) | [`library::record`], [`library::dataset`]: the ten UTKinect actions, Kinect tracks and BVH |
//! | action matching | [`classify::evaluate`] (DTW and covariance 1-NN, leave one subject out), [`utkinect::load`] |
//!
//! Conventions: metres, seconds, Y up, characters face +Z with their left on +X (the SMPL-X rest pose); exported
//! characters stand on y = 0.
//!
//! ```
//! use manikin_animate::library::{record, Action, Variation};
//! use manikin_animate::{smooth, Clip, Retarget, Skeleton};
//! use manikin_smplx::{builtin, LoadOptions};
//! // A synthetic walk as BVH, retargeted onto the built-in SMPL-X body and smoothed.
//! let (source, clip) = Clip::from_bvh(&record(Action::Walk, Variation::default())?.to_bvh())?;
//! let body = builtin::model(&LoadOptions::default())?;
//! let target = Skeleton::smplx(&body, &[])?;
//! let retarget = Retarget::with_motion(&source, &clip, &target, None)?;
//! let moved = smooth(&retarget.apply(&source, &clip)?, 1.0)?;
//! let quality = retarget.quality(&source, &clip, &moved);
//! assert_eq!(moved.joints, 55);
//! assert!(quality.max_bone_deg < 10.0, "bones follow the source: {:.1}°", quality.max_bone_deg);
//! # Ok::<(), manikin_animate::Error>(())
//! ```

#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc)]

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
    angle_between, blend, largest_step_deg, smooth, Compressed, CurveFit, MotionCurves,
    RotationCurve,
};
pub use error::{Error, Result};
pub use export::{
    expression_morph_name, gltf_animation, gltf_model, gltf_skinned, place_character, vrm_avatar,
    ExportFrame, ExportOptions, Placed, RootMotion, SkinnedMesh, UvCorners, VRM_BONES, VRM_PRESETS,
};
pub use retarget::{
    normalize, Convention, JointMap, Quality, Retarget, Units, UpFrom, CONVENTIONS, REQUIRED, SPINE,
};
