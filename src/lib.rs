//! # manikin
//!
//! One front photo of a person in, a textured, rigged, animated 3D human out: a SMPL-X body posed from
//! parameters or fitted to keypoints, parts of the mesh replaced and stitched with smooth B-spline blends, the
//! unseen back predicted by a conditional GAN, and motion retargeted onto the skeleton and exported as glTF.
//!
//! This crate is the facade: it re-exports the member crates (each usable on its own), sets their feature
//! flags, and holds the [`prelude`] and one [`Error`] for programs that use several of them.
//!
//! | module | crate | what it does |
//! |---|---|---|
//! | [`bspline`] | `manikin-bspline` | B-spline curves and surfaces, error-bounded fitting, closed curves, mesh stitching |
//! | [`io`] | `manikin-io` | npz, glTF 2.0/GLB (skinned, morphs, textures, animation), BVH, OBJ, PNG/EXR, OpenPose JSON |
//! | [`smplx`] | `manikin-smplx` | the SMPL-X body model: official `.npz` files, exact forward pass, a built-in synthetic body, keypoint fitting |
//! | [`texgan`] | `manikin-texgan` | back textures: the conditional GAN in burn, image metrics, the synthetic front/back data set, texture atlas baking |
//! | [`animate`] | `manikin-animate` | retargeting onto SMPL-X, B-spline motion curves, a synthetic motion library, action matching, glTF export |
//! | [`vision`] | `manikin-vision` | the photo front end: people, 33 body landmarks (2-D and 3-D), a soft person mask, hands and face, from MediaPipe's networks run on the CPU |
//! | [`avatar`] | `manikin-avatar` | body assembly: the attributed body mesh, hand replacement, the UV rule, the photo's camera, the synthetic demo, the [`pipeline`] |
//! | [`rng`] | `manikin-rng` | the one seeded generator every synthetic input is drawn from |
//!
//! # Example: the whole pipeline on its defaults
//! ```no_run
//! use manikin::prelude::*;
//! // Built-in body, synthetic demo front, shipped GAN weights, built-in walk.
//! let avatar = AvatarBuilder::default().build(|stage| println!("{}: {}", stage.name, stage.detail))?;
//! avatar.write_glb("out/avatar.glb")?;
//! println!("{} vertices, watertight {}", avatar.summary.vertices, avatar.summary.watertight);
//! # Ok::<(), manikin::Error>(())
//! ```
//!
//! # Example: fit a trajectory to 1 mm with as few control points as possible
//! ```
//! use manikin::bspline::{fit_tolerance, ToleranceFit};
//! let pts: Vec<[f64; 3]> = (0..200)
//!     .map(|i| { let t = i as f64 / 199.0; [t, (3.0 * t).sin() * 0.3, 0.1 * t * t] })
//!     .collect();
//! let fit = fit_tolerance(&pts, &ToleranceFit::new(1e-3))?;
//! assert!(fit.max_error <= 1e-3);
//! # Ok::<(), manikin::bspline::Error>(())
//! ```
//!
//! # Features
//! * `bspline` (default): the [`bspline`] module.
//! * `io` (default): the [`io`] module.
//! * `smplx` (default): the [`smplx`] module.
//! * `animate` (default): the [`animate`] module.
//! * `texgan` (default): the [`texgan`] module (the GAN on burn's Flex CPU backend).
//! * `vision` (default): the [`vision`] module (MediaPipe's pose, hand and face networks, ≈ 19 MB of weights).
//! * `pipeline` (default): the [`avatar`] crate and its [`pipeline`] (needs all of the above).
//! * `rayon` (default): multi-threaded batch paths in the member crates.
//! * `ndarray`, `wgpu`, `cuda`: further backends for the GAN (`texgan::gan::Backend`).

#![warn(missing_docs)]

#[cfg(feature = "animate")]
pub use manikin_animate as animate;
#[cfg(feature = "pipeline")]
pub use manikin_avatar as avatar;
#[cfg(feature = "pipeline")]
pub use manikin_avatar::pipeline;
#[cfg(feature = "bspline")]
pub use manikin_bspline as bspline;
#[cfg(feature = "io")]
pub use manikin_io as io;
pub use manikin_rng as rng;
#[cfg(feature = "smplx")]
pub use manikin_smplx as smplx;
#[cfg(feature = "texgan")]
pub use manikin_texgan as texgan;
#[cfg(feature = "vision")]
pub use manikin_vision as vision;

mod error;
pub use error::{Error, Result};
#[cfg(feature = "pipeline")]
pub mod prelude;

/// The README's library example, compiled and run as a doctest so it stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
