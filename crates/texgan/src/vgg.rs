//! The VGG19 perceptual loss, for users who supply torchvision's VGG19 weights (they cannot be downloaded here,
//! so feature matching on the discriminator is the default perceptual term).
//!
//! The file is a PyTorch checkpoint of `torchvision.models.vgg19()` (its `state_dict`, keys
//! `features.N.weight/bias`) read with burn's PyTorch store; only the convolutions up to `relu4_4` are used.
//! The loss is the mean L1 distance of the features after `relu1_2`, `relu2_2`, `relu3_4` and `relu4_4`, inputs
//! normalised with the ImageNet mean and standard deviation as torchvision expects.

use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::pool::MaxPool2dConfig;
use burn::nn::PaddingConfig2d;
use burn::store::{ModuleSnapshot, PytorchStore};
use burn::tensor::{activation, Device, Tensor};

use crate::{Error, Result};

/// Output channels of VGG19's convolutions up to `relu4_4` (pools after the 2nd, 4th and 8th).
const PLAN: [usize; 12] = [64, 64, 128, 128, 256, 256, 256, 256, 512, 512, 512, 512];
/// The convolutions after which a feature is tapped (0-based): relu1_2, relu2_2, relu3_4, relu4_4.
const TAPS: [usize; 4] = [1, 3, 7, 11];

/// VGG19's feature extractor up to `relu4_4`, frozen.
#[derive(Module, Debug)]
pub struct Vgg19 {
    features: Vec<Conv2d>,
}

impl Vgg19 {
    /// Reads torchvision VGG19 weights (`.pth`) onto `device`.
    ///
    /// # Errors
    /// [`Error::Weights`] when `path` cannot be read as a PyTorch checkpoint or lacks (or mis-shapes) one of the
    /// feature tensors.
    pub fn load(path: &std::path::Path, device: &Device) -> Result<Self> {
        Self::load_scaled(path, 1, device)
    }

    /// Reads a VGG19-shaped checkpoint whose widths are divided by `divisor` (1 for the real network; small
    /// ones test the loader).
    ///
    /// # Errors
    /// [`Error::Options`] when `divisor` is 0 or does not divide 64; otherwise as [`Vgg19::load`].
    pub fn load_scaled(path: &std::path::Path, divisor: usize, device: &Device) -> Result<Self> {
        if divisor == 0 || 64 % divisor != 0 {
            return Err(Error::Options(format!(
                "VGG width divisor {divisor} must divide 64"
            )));
        }
        let mut cin = 3;
        let features = PLAN
            .iter()
            .map(|&c| {
                let conv = Conv2dConfig::new([cin, c / divisor], [3, 3])
                    .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                    .init(device);
                cin = c / divisor;
                conv
            })
            .collect();
        let mut vgg = Self { features };
        // The checkpoint goes on past relu4_4 (and may hold the classifier): those tensors stay unused.
        let mut store = PytorchStore::from_file(path)
            .with_key_remapping(r"^module\.", "")
            .allow_partial(true);
        let applied = vgg
            .load_from(&mut store)
            .map_err(|e| Error::weights(path, e))?;
        if !applied.errors.is_empty() || !applied.missing.is_empty() {
            return Err(Error::weights(
                path,
                format!(
                    "not VGG19 weights of this width ({} missing tensors, errors: {:?})",
                    applied.missing.len(),
                    applied.errors
                ),
            ));
        }
        Ok(vgg.no_grad())
    }

    /// The four tapped feature maps of images in [−1, 1] (`[B, 3, H, W]`).
    pub fn features(&self, images: Tensor<4>) -> Vec<Tensor<4>> {
        let device = images.device();
        let mean = Tensor::<1>::from_floats([0.485, 0.456, 0.406], &device).reshape([1, 3, 1, 1]);
        let std = Tensor::<1>::from_floats([0.229, 0.224, 0.225], &device).reshape([1, 3, 1, 1]);
        let mut x = ((images + 1.0) * 0.5 - mean) / std;
        let mut out = Vec::with_capacity(TAPS.len());
        for (i, conv) in self.features.iter().enumerate() {
            x = activation::relu(conv.forward(x));
            if TAPS.contains(&i) {
                out.push(x.clone());
                if i == TAPS[TAPS.len() - 1] {
                    break;
                }
            }
            // Max-pool after relu1_2, relu2_2, relu3_4.
            if i == 1 || i == 3 || i == 7 {
                x = MaxPool2dConfig::new([2, 2])
                    .with_strides([2, 2])
                    .init()
                    .forward(x);
            }
        }
        out
    }

    /// Mean L1 distance between the features of `a` and `b` (both in [−1, 1]), summed over the taps.
    pub fn loss(&self, a: Tensor<4>, b: Tensor<4>) -> Tensor<1> {
        self.features(a)
            .into_iter()
            .zip(self.features(b))
            .map(|(x, y)| (x - y.detach()).abs().mean())
            .reduce(|p, q| p + q)
            .expect("four taps")
    }
}
