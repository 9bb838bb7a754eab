//! File formats for manikin, on neutral data types of their own: no other manikin crate is needed to use them.
//!
//! | format | module | read | write |
//! |---|---|---|---|
//! | NumPy `.npz` (f32/f64/int/uint/bool; pickled members skipped and listed) | [`npz`] | ✔ | ✔ |
//! | glTF 2.0 `.glb`, `.gltf` + `.bin` + `.png` (skin, morph targets, texture, animation) | [`gltf`] | ✔ | ✔ |
//! | BVH motion capture | [`bvh`] | ✔ | ✔ |
//! | OpenPose JSON keypoints | [`openpose`] | ✔ | |
//! | Wavefront OBJ | [`obj`] | ✔ (`tobj`) | ✔ |
//! | PNG / JPEG, OpenEXR float maps | [`image`] | ✔ | ✔ |
//! | VRM 1.0 avatars (`VRMC_vrm` on a GLB) | [`vrm`] | | ✔ |
//!
//! Every reader checks declared sizes against what the input holds before it allocates and reports bad input as
//! an [`Error`]; every writer writes atomically (temporary file, then rename; see [`write_atomic`]).
//!
//! Conventions: metres, Y up, right-handed; UV origin top-left (as glTF), so OBJ `vt` are flipped on the way
//! in and out.

#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc)]

mod atomic;
pub mod bvh;
mod error;
pub mod gltf;
pub mod image;
mod mesh;
pub mod npz;
pub mod obj;
pub mod openpose;
pub mod vrm;

pub use ::image::{Rgba, Rgba32FImage, RgbaImage};
pub use atomic::{write_atomic, write_atomic_with};
pub use error::{Error, Result};
pub use mesh::{closest_on_triangle, closest_on_triangle_f64, vertex_normals, Mesh};
