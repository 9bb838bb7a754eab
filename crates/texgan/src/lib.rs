//! Back textures for manikin: the image metrics of the evaluation (PSNR, SSIM, MSE, VIFp, matching
//! scikit-image, piq and sewar), a z-buffer renderer for orthographic front and back views, and the
//! **synthetic** front/back data set (procedural outfits on body meshes, the `DATASET/{train,val,test}` layout).
//!
//! [`atlas::bake`] projects a front and a back view onto a mesh's UV layout, seam-free at the silhouette.
//!
//! With the `gan` feature (default): [`gan`] — the pix2pix-style conditional GAN in burn (U-Net generator
//! G(front, mask) → back, conditional PatchGAN, feature matching + L1 + adversarial loss) — and [`train`], the
//! seeded training loop whose checkpoints resume to bit-identical weights. Training runs, baselines and shipped
//! weights are not there yet.

#![warn(missing_docs)]

#[cfg(feature = "gan")]
mod adam;
pub mod atlas;
pub mod dataset;
mod error;
#[cfg(feature = "gan")]
pub mod gan;
pub mod metrics;
pub mod render;
#[cfg(feature = "gan")]
pub mod train;
#[cfg(feature = "gan")]
pub mod vgg;

/// The burn version the networks are built with (for devices, tensors and records).
#[cfg(feature = "gan")]
pub use burn;
pub use error::{Error, Result};
