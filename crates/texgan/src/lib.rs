//! Back textures for manikin: the image metrics of the evaluation (PSNR, SSIM, MSE, VIFp, matching
//! scikit-image, piq and sewar).
//!
//! The conditional GAN (U-Net generator, PatchGAN discriminator), its synthetic front/back data set and the
//! texture atlas join this crate next.

#![warn(missing_docs)]

pub mod metrics;
