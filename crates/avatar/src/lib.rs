//! Body assembly for manikin: everything that needs the body model, the stitch, the back-texture network and
//! the motion together, from the attributed body mesh to the photo-to-animated-glTF pipeline.
//!
//! | module | what | key items |
//! |---|---|---|
//! | [`mesh`] | the attributed body mesh: positions, triangles and a row of linear attributes per vertex (template position, dense skin weights, expression offsets) that ride through every edit; Loop subdivision, selection, closest-point transfer, skinning | [`BodyMesh`], [`Layout`] |
//! | [`hands`] | hand replacement: cut at the wrists, refine or take the user's hands, join each with the B-spline bridge | [`replace_hands`], [`HandOptions`], [`HandSource`] |
//! | [`uv`] | the UV rule: the body front and back at one scale, the arms unrolled and the hands on charts of their own, for any mesh with template positions | [`uv_layout`] |
//! | [`bake`] | the body's rules for baking the texture: fill regions (crown, hands, feet), mirror twins for the limbs, the predicted back kept off the back of the head, the photo's forearms where its keypoints put them | [`bake::bake_options`], [`bake::forearm_limbs`] |
//! | [`camera`] | where the fitted body sits in the photo (weak perspective from keypoints, and the fit's camera drawn through it) | [`frame_from_keypoints`], [`camera::as_seen_through`] |
//! | [`demo`] | the **synthetic** demo body and front, and the front/back data set on the built-in body | [`demo::synthetic_pair`] |
//! | [`photo`] | a photo of any size in, a square front view around one person with mask and keypoints out (found by [`manikin_vision`] where not given) | [`photo::prepare`], [`photo::Crop`] |
//! | [`pipeline`] | the stages in order: photo, body, front, hands, back, texture, motion, export | [`AvatarBuilder`], [`Avatar`], [`Stage`] |
//!
//! ```
//! use manikin_avatar::{AvatarBuilder, Motion};
//! // Built-in body, synthetic demo front, shipped GAN weights; the rest pose instead of a walk.
//! let builder = AvatarBuilder { motion: Motion::Still, ..Default::default() };
//! let avatar = builder.build(|stage| println!("{}: {}", stage.name, stage.detail))?;
//! assert!(avatar.summary.watertight && avatar.summary.synthetic_input);
//! let glb = avatar.glb()?; // or `avatar.write_glb("out/avatar.glb")`
//! assert_eq!(&glb[..4], b"glTF");
//! # Ok::<(), manikin_avatar::Error>(())
//! ```

#![warn(missing_docs)]

pub mod bake;
pub mod camera;
pub mod demo;
mod error;
pub mod hands;
pub mod mesh;
pub mod photo;
pub mod pipeline;
pub mod uv;

pub use camera::frame_from_keypoints;
pub use error::{Error, Result};
pub use hands::{replace_hands, HandOptions, HandSource, SeamReport, Side, StitchedBody};
pub use mesh::{BodyMesh, Layout};
pub use pipeline::{
    Avatar, AvatarBuilder, FitReport, Motion, Reprojection, Stage, StageReport, Summary,
};
pub use uv::uv_layout;
