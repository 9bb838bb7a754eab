//! Back textures for manikin: the image metrics of the evaluation (PSNR, SSIM, MSE, VIFp, matching
//! scikit-image, piq and sewar), a z-buffer renderer for orthographic front and back views, and the
//! **synthetic** front/back data set (procedural outfits on body meshes, the `DATASET/{train,val,test}` layout).
//!
//! [`atlas::bake`] projects a front and a back view onto a mesh's UV layout, seam-free at the silhouette.
//!
//! With the `gan` feature (default): [`gan`] — the pix2pix-style conditional GAN in burn (U-Net generator
//! G(front, mask) → back, conditional PatchGAN, feature matching + L1 + adversarial loss), shipped 128² weights
//! trained on the synthetic data set ([`gan::shipped`]), a prediction averaged over one-pixel shifts of the
//! front ([`gan::predict_back_averaged`], +0.5 dB over one prediction), the autoencoder and VAE baselines
//! ([`gan::Kind`]) — and
//! [`train`], the seeded training loop whose checkpoints resume to bit-identical weights.
//!
//! ```
//! use manikin_texgan::dataset::{masked, mirrored};
//! use manikin_texgan::gan::{predict_back, shipped};
//! use manikin_texgan::metrics::{psnr, Planes};
//! use manikin_texgan::burn::tensor::Device;
//! use manikin_io::{Rgba, RgbaImage};
//! // A flat-coloured figure on a transparent background, its mask, and the back the shipped GAN predicts.
//! let g = shipped(&Device::flex())?;
//! let side = g.side();
//! let inside = |x: u32, y: u32| (x as i32 - 64).abs() < 20 && (y as i32 - 64).abs() < 50;
//! let front = RgbaImage::from_fn(side, side, |x, y| {
//!     if inside(x, y) { Rgba([180, 40, 40, 255]) } else { Rgba([0, 0, 0, 0]) }
//! });
//! let mask = RgbaImage::from_fn(side, side, |x, y| Rgba(if inside(x, y) { [255; 4] } else { [0, 0, 0, 255] }));
//! let back = predict_back(&g, &front, &mask)?;
//! let baseline = masked(&mirrored(&front), &mirrored(&mask));
//! let score = psnr(&Planes::rgb(&baseline), &Planes::rgb(&back)).unwrap();
//! assert!(score > 15.0, "a plain figure's back is close to its mirrored front: {score:.1} dB");
//! # Ok::<(), manikin_texgan::Error>(())
//! ```

#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc)]

#[cfg(feature = "gan")]
mod adam;
pub mod atlas;
pub mod dataset;
mod error;
#[cfg(feature = "gan")]
pub mod gan;
pub mod metrics;
pub mod perturb;
pub mod render;
#[cfg(feature = "gan")]
pub mod train;
#[cfg(feature = "gan")]
pub mod vgg;

/// The burn version the networks are built with (for devices, tensors and records).
#[cfg(feature = "gan")]
pub use burn;
pub use error::{Error, Result};
