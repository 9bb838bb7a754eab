//! Back textures for manikin: the image metrics of the evaluation (PSNR, SSIM, MSE, VIFp, matching
//! scikit-image, piq and sewar), a z-buffer renderer for orthographic front and back views, and the
//! **synthetic** front/back data set (procedural outfits on body meshes, the `DATASET/{train,val,test}` layout).
//!
//! [`atlas::bake`] projects a front and a back view onto a mesh's UV layout, seam-free at the silhouette.
//!
//! The conditional GAN (U-Net generator, PatchGAN discriminator) joins this crate next.

#![warn(missing_docs)]

pub mod atlas;
pub mod dataset;
mod error;
pub mod metrics;
pub mod render;

pub use error::{Error, Result};
