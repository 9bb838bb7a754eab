//! Back textures for manikin: the image metrics of the evaluation (PSNR, SSIM, MSE, VIFp, matching
//! scikit-image, piq and sewar), a z-buffer renderer for orthographic front and back views, and the
//! **synthetic** front/back data set (procedural outfits on body meshes, the `DATASET/{train,val,test}` layout).
//!
//! The conditional GAN (U-Net generator, PatchGAN discriminator) and the texture atlas join this crate next.

#![warn(missing_docs)]

pub mod dataset;
mod error;
pub mod metrics;
pub mod render;

pub use error::{Error, Result};
