//! The conditional GAN (pix2pix style, in burn): a U-Net generator G(front, mask) → back and a conditional
//! PatchGAN discriminator on (front, back) pairs; loss = λ_fm·feature matching (the perceptual term without
//! downloadable weights) + λ_L1·L1 + adversarial (BCE with logits).
//!
//! Both networks work in the back view's frame: a view from behind sees the body mirrored, so the front is
//! flipped left–right first, and the generator predicts a correction of that mirrored front (in logit space,
//! its last layer starting at zero) rather than the whole back — it starts at the mirrored-front baseline and
//! learns what differs (prints, face against hair, shading).

use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::Initializer;
use burn::nn::{BatchNorm, BatchNormConfig, Dropout, DropoutConfig, PaddingConfig2d};
use burn::optim::{GradientsParams, ModuleOptimizer};
use burn::tensor::module::conv_transpose2d;
use burn::tensor::ops::ConvTransposeOptions;
#[cfg(test)]
use burn::tensor::ops::{InterpolateMode, InterpolateOptions};
use burn::tensor::{activation, Device, Tensor, TensorData};
use manikin_io::RgbaImage;

use crate::adam::adam;

/// burn's CPU backend keeps one random generator per process; whoever seeds it holds this lock until done
/// drawing, so two trainings (or tests) in one process cannot interleave their draws.
static BACKEND_RNG: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Runs `f` with burn's random generator seeded with `seed` and no other thread drawing from it meanwhile
/// (initialisation and dropout inside `f` are then a function of `seed` alone).
pub fn with_seed<R>(device: &Device, seed: u64, f: impl FnOnce() -> R) -> R {
    let _guard = BACKEND_RNG.lock().unwrap_or_else(|p| p.into_inner());
    device.seed(seed);
    f()
}

/// Where the networks run: burn picks the device at run time, so one code path serves every backend.
/// Flex (pure-Rust CPU) is the default; the others need the cargo features of the same name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// burn's Flex CPU backend.
    #[default]
    Flex,
    /// burn's NdArray CPU backend (deprecated by burn, 40–50× slower convolutions than Flex here).
    #[cfg(feature = "ndarray")]
    NdArray,
    /// The first discrete GPU through wgpu.
    #[cfg(feature = "wgpu")]
    Wgpu,
    /// The first CUDA GPU.
    #[cfg(feature = "cuda")]
    Cuda,
}

impl Backend {
    /// The backend's default device (without autodiff).
    pub fn device(self) -> Device {
        match self {
            Backend::Flex => Device::flex(),
            #[cfg(feature = "ndarray")]
            #[allow(deprecated)]
            Backend::NdArray => Device::ndarray(),
            #[cfg(feature = "wgpu")]
            Backend::Wgpu => Device::wgpu(burn::tensor::DeviceKind::DiscreteGpu(0)),
            #[cfg(feature = "cuda")]
            Backend::Cuda => Device::cuda(0),
        }
    }

    /// The backend named `name` (`flex`, `ndarray`, `wgpu`, `cuda`), if this build has it.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "flex" => Some(Backend::Flex),
            #[cfg(feature = "ndarray")]
            "ndarray" => Some(Backend::NdArray),
            #[cfg(feature = "wgpu")]
            "wgpu" => Some(Backend::Wgpu),
            #[cfg(feature = "cuda")]
            "cuda" => Some(Backend::Cuda),
            _ => None,
        }
    }
}

/// Left–right mirror of `[B, C, H, W]` images: the front as seen from behind.
pub fn mirror(x: Tensor<4>) -> Tensor<4> {
    x.flip([3])
}

fn down(cin: usize, cout: usize, device: &Device) -> Conv2d {
    Conv2dConfig::new([cin, cout], [4, 4])
        .with_stride([2, 2])
        .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
        .init(device)
}

/// The decoder's upsampling: nearest-neighbour ×2, then a 3×3 convolution (no checkerboard artefacts, unlike a
/// strided transposed convolution).
fn up(cin: usize, cout: usize, device: &Device) -> Conv2d {
    Conv2dConfig::new([cin, cout], [3, 3])
        .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
        .init(device)
}

/// `conv(nearest_upsample_2x(x))`, computed as the equal stride-2 transposed convolution with a 4×4 kernel.
///
/// Nearest upsampling repeats each input pixel 2×2 times, so each 3×3 tap of `conv` lands on an input pixel
/// that a neighbouring tap also reads: per axis the taps `[w0, w1, w2]` fold into the transposed-convolution
/// kernel `[w2, w1 + w2, w0 + w1, w0]` (padding 1). Same function, same weights (the saved `conv`), but
/// 16 instead of 36 multiply-adds per output pixel and channel pair, and no upsampled copy of the input.
fn up_conv(conv: &Conv2d, x: Tensor<4>) -> Tensor<4> {
    // Per axis the 4 folded taps are M · [w0, w1, w2]; per 3×3 kernel K = M W Mᵀ, one 9 → 16 linear map
    // (M ⊗ M) applied to every kernel as a single matrix product (cheap forward and backward).
    const M: [[f32; 3]; 4] = [[0., 0., 1.], [0., 1., 1.], [1., 1., 0.], [1., 0., 0.]];
    let fold: Vec<f32> = (0..9)
        .flat_map(|ab| (0..16).map(move |pq| M[pq / 4][ab / 3] * M[pq % 4][ab % 3]))
        .collect();
    let w = conv.weight.val();
    let [cout, cin, _, _] = w.dims();
    let fold = Tensor::<2>::from_data(TensorData::new(fold, [9, 16]), &w.device());
    // [out, in, 3, 3] → transposed-convolution layout [in, out, 4, 4].
    let kernel = w
        .swap_dims(0, 1)
        .reshape([cin * cout, 9])
        .matmul(fold)
        .reshape([cin, cout, 4, 4]);
    conv_transpose2d(
        x,
        kernel,
        conv.bias.as_ref().map(|b| b.val()),
        ConvTransposeOptions::new([2, 2], [1, 1], [0, 0], [1, 1], 1),
    )
}

/// The plain form of [`up_conv`], kept to test it against.
#[cfg(test)]
fn up_conv_reference(conv: &Conv2d, x: Tensor<4>) -> Tensor<4> {
    conv.forward(burn::tensor::module::interpolate(
        x,
        InterpolateOptions::new(InterpolateMode::Nearest).with_scale_factor([2.0, 2.0]),
    ))
}

/// One encoder level: conv 4×4 stride 2, batch norm except at the outermost and innermost levels.
#[derive(Module, Debug)]
pub struct DownBlock {
    conv: Conv2d,
    norm: Option<BatchNorm>,
}

/// One decoder level: nearest ×2 and conv 3×3, batch norm, dropout on the innermost three.
#[derive(Module, Debug)]
pub struct UpBlock {
    conv: Conv2d,
    norm: BatchNorm,
    dropout: Option<Dropout>,
}

/// Which network: the GAN's U-Net or one of the baselines of the same encoder and decoder.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Kind {
    /// U-Net with skip connections, predicting a correction of the mirrored front (the GAN's generator).
    #[default]
    UNet,
    /// Plain autoencoder: no skips, the whole back decoded from the bottleneck.
    Autoencoder,
    /// Variational autoencoder: a Gaussian bottleneck (mean and log-variance, sampled while training).
    Variational,
}

/// U-Net generator with skip connections: `depth` levels (7 for 128², 8 for 256²), `width` filters at the top.
/// The same encoder and decoder without skips make the autoencoder baselines ([`Kind`]).
#[derive(Module, Debug)]
pub struct Generator {
    downs: Vec<DownBlock>,
    ups: Vec<UpBlock>,
    out: Conv2d,
    skips: bool,
    mean: Option<Conv2d>,
    log_var: Option<Conv2d>,
}

impl Generator {
    /// The side in pixels of the images it takes and predicts (`2^depth`).
    pub fn side(&self) -> u32 {
        1 << self.downs.len()
    }

    /// A generator for images of side `2^depth`; input 4 channels (RGB + mask, mirrored), output RGB in [−1, 1].
    pub fn new(depth: usize, width: usize, device: &Device) -> Self {
        Self::of_kind(Kind::UNet, depth, width, device)
    }

    /// A network of `kind` with the generator's encoder and decoder.
    pub fn of_kind(kind: Kind, depth: usize, width: usize, device: &Device) -> Self {
        assert!(depth >= 3, "at least three levels");
        let skips = kind == Kind::UNet;
        let ch = |i: usize| width << i.min(3);
        let mut downs = Vec::with_capacity(depth);
        for i in 0..depth {
            let cin = if i == 0 { 4 } else { ch(i - 1) };
            let norm = (i > 0 && i < depth - 1).then(|| BatchNormConfig::new(ch(i)).init(device));
            downs.push(DownBlock {
                conv: down(cin, ch(i), device),
                norm,
            });
        }
        // Decoder levels from the innermost out, each followed by concatenation with its encoder twin.
        let mut ups = Vec::with_capacity(depth - 1);
        for k in 0..depth - 1 {
            let level = depth - 2 - k; // the encoder level whose output this matches
            let cin = if k == 0 || !skips {
                ch(level + 1)
            } else {
                2 * ch(level + 1)
            };
            ups.push(UpBlock {
                conv: up(cin, ch(level), device),
                norm: BatchNormConfig::new(ch(level)).init(device),
                dropout: (k < 3 && depth > 5).then(|| DropoutConfig::new(0.5).init()),
            });
        }
        let out = Conv2dConfig::new([if skips { 2 } else { 1 } * ch(0), 3], [3, 3])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1));
        let bottleneck = || {
            (kind == Kind::Variational)
                .then(|| Conv2dConfig::new([ch(depth - 1), ch(depth - 1)], [1, 1]).init(device))
        };
        Self {
            downs,
            ups,
            // The U-Net's correction starts at zero: the untrained generator returns the mirrored front.
            out: if skips {
                out.with_initializer(Initializer::Zeros).init(device)
            } else {
                out.init(device)
            },
            skips,
            mean: bottleneck(),
            log_var: bottleneck(),
        }
    }

    fn norms(&self) -> impl Iterator<Item = &BatchNorm> {
        self.downs
            .iter()
            .filter_map(|d| d.norm.as_ref())
            .chain(self.ups.iter().map(|u| &u.norm))
    }

    /// Folds batch norm's running statistics in: burn keeps the latest per thread until read with a sync, so
    /// evaluation and checkpoints would otherwise see older values.
    pub(crate) fn sync_batch_norms(&self) {
        for n in self.norms() {
            n.running_mean.value_sync();
            n.running_var.value_sync();
        }
    }

    /// The predicted back (RGB in [−1, 1]) of `front` ([B, 3, H, W] in [−1, 1]) with `mask` ([B, 1, H, W] in {0, 1}).
    pub fn forward(&self, front: Tensor<4>, mask: Tensor<4>) -> Tensor<4> {
        self.forward_kl(front, mask).0
    }

    /// [`Generator::forward`] and, for the variational kind, the KL divergence of its bottleneck from N(0, I)
    /// (mean over elements); the bottleneck is sampled only on an autodiff device.
    pub fn forward_kl(&self, front: Tensor<4>, mask: Tensor<4>) -> (Tensor<4>, Option<Tensor<1>>) {
        let mirrored = mirror(front);
        // atanh of the mirrored front (pulled off ±1), so a zero correction returns it unchanged.
        let y = mirrored.clone() * 0.98;
        let base = ((y.clone() + 1.0) / (y.neg() + 1.0)).log() * 0.5;
        let mut x = Tensor::cat(vec![mirrored, mirror(mask)], 1);
        let mut skips = Vec::with_capacity(self.downs.len());
        for (i, d) in self.downs.iter().enumerate() {
            if i > 0 {
                x = activation::leaky_relu(x, 0.2);
            }
            x = d.conv.forward(x);
            if let Some(n) = &d.norm {
                x = n.forward(x);
            }
            skips.push(x.clone());
        }
        let mut kl = None;
        if let (Some(m), Some(v)) = (&self.mean, &self.log_var) {
            let (mu, log_var) = (m.forward(x.clone()), v.forward(x));
            kl = Some(
                ((mu.clone().powi_scalar(2) + log_var.clone().exp() - log_var.clone() - 1.0) * 0.5)
                    .mean(),
            );
            x = if mu.device().is_autodiff() {
                let eps = mu.random_like(burn::tensor::Distribution::Normal(0.0, 1.0));
                mu + (log_var * 0.5).exp() * eps
            } else {
                mu
            };
        }
        let depth = self.downs.len();
        for (k, u) in self.ups.iter().enumerate() {
            x = up_conv(&u.conv, activation::relu(x));
            x = u.norm.forward(x);
            if let Some(dr) = &u.dropout {
                x = dr.forward(x);
            }
            if self.skips {
                x = Tensor::cat(vec![x, skips[depth - 2 - k].clone()], 1);
            }
        }
        let out = up_conv(&self.out, activation::relu(x));
        // The U-Net corrects the mirrored front; the autoencoders decode the whole back.
        let image = if self.skips {
            activation::tanh(base + out)
        } else {
            activation::tanh(out)
        };
        (image, kl)
    }
}

/// The shape of a generator, saved next to its weights (`NAME.json` beside `NAME.bpk`) so a file says what
/// network it holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct GeneratorConfig {
    /// U-Net levels (the image side is `2^depth`).
    pub depth: usize,
    /// Filters in the first layer.
    pub width: usize,
}

impl GeneratorConfig {
    /// Writes `g` to `path.bpk` and this shape to `path.json`.
    ///
    /// # Errors
    /// [`Error::Io`](crate::Error::Io) when `path.json` cannot be written;
    /// [`Error::Weights`](crate::Error::Weights) when `path.bpk` cannot be.
    pub fn save(&self, g: &Generator, path: &std::path::Path) -> crate::Result<()> {
        let json = serde_json::to_string_pretty(self).expect("plain struct");
        manikin_io::write_atomic(path.with_extension("json"), json.as_bytes())?;
        g.clone()
            .save_file(path.with_extension("bpk"))
            .map_err(|e| crate::Error::weights(path, e))
    }

    /// Reads a generator written by [`GeneratorConfig::save`] (`path` without extension) onto `device`.
    ///
    /// # Errors
    /// [`Error::Io`](crate::Error::Io) when `path.json` cannot be read; [`Error::Weights`](crate::Error::Weights)
    /// when it is not a generator shape (bad JSON, depth outside 3..=10, width outside 1..=512), or `path.bpk`
    /// cannot be read or does not fit that shape.
    pub fn load(path: &std::path::Path, device: &Device) -> crate::Result<(Self, Generator)> {
        let json_path = path.with_extension("json");
        let text = std::fs::read_to_string(&json_path).map_err(|e| {
            crate::Error::Io(manikin_io::Error::Io {
                path: json_path.clone(),
                source: e,
            })
        })?;
        let config: Self =
            serde_json::from_str(&text).map_err(|e| crate::Error::weights(&json_path, e))?;
        if !(3..=10).contains(&config.depth) || !(1..=512).contains(&config.width) {
            return Err(crate::Error::weights(
                &json_path,
                format!(
                    "depth {} / width {} out of range (3..=10, 1..=512)",
                    config.depth, config.width
                ),
            ));
        }
        let g = Generator::new(config.depth, config.width, device)
            .try_load_file(path.with_extension("bpk"))
            .map_err(|e| crate::Error::weights(path, e))?;
        Ok((config, g))
    }
}

/// Weight averaging (stochastic weight averaging over snapshots of one run): the mean of every parameter and
/// batch-norm statistic of `generators`, which must share one shape. `None` for an empty list or mismatched
/// shapes. Averaging the snapshots of a run's late, decaying-learning-rate phase smooths the step-to-step
/// wobble an adversarial loss leaves in the weights.
pub fn average(generators: &[Generator]) -> Option<Generator> {
    use burn::module::{ModuleMapper, ModuleVisitor, Param};
    struct Collect(Vec<Tensor<1>>);
    impl ModuleVisitor for Collect {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            self.0.push(param.val().flatten::<1>(0, D - 1));
        }
    }
    struct Replace(std::vec::IntoIter<Tensor<1>>);
    impl ModuleMapper for Replace {
        fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
            let next = self.0.next().expect("same shape");
            param.map(|t| next.reshape(t.shape()))
        }
    }
    let (first, rest) = generators.split_first()?;
    let collect = |g: &Generator| {
        let mut c = Collect(Vec::new());
        g.visit(&mut c);
        c.0
    };
    let mut sum = collect(first);
    for g in rest {
        let other = collect(g);
        if other.len() != sum.len() || other.iter().zip(&sum).any(|(a, b)| a.dims() != b.dims()) {
            return None;
        }
        sum = sum.into_iter().zip(other).map(|(a, b)| a + b).collect();
    }
    let n = generators.len() as f32;
    let mean: Vec<Tensor<1>> = sum.into_iter().map(|t| t / n).collect();
    Some(first.clone().map(&mut Replace(mean.into_iter())))
}

/// The shape of the [`shipped`] generator.
pub const SHIPPED: GeneratorConfig = GeneratorConfig {
    depth: 7,
    width: 16,
};

/// The default generator shipped with the crate: 128², trained on the **synthetic** front/back set of the
/// built-in body (`cargo run --release --example train_back_gan`: 8,000 LSGAN steps on 2,100 pairs, seed 1, the
/// weight average of the last eight validation snapshots, `out/gan/averaged.bpk`; figures in BENCHMARKS.md). It knows procedural clothes on the built-in body, not real photos.
///
/// # Errors
/// [`Error::Weights`](crate::Error::Weights) when the embedded weights cannot be decoded or do not fit [`SHIPPED`]
/// (a broken build, not a run-time condition).
pub fn shipped(device: &Device) -> crate::Result<Generator> {
    static WEIGHTS: &[u8] = include_bytes!("../weights/back_128.bpk");
    let record = burn::store::ModuleRecord::from_bytes(burn::tensor::Bytes::from_bytes_vec(
        WEIGHTS.to_vec(),
    ))
    .map_err(|e| crate::Error::weights("weights/back_128.bpk (shipped)", e))?;
    Generator::new(SHIPPED.depth, SHIPPED.width, device)
        .try_load_record(record)
        .map_err(|e| crate::Error::weights("weights/back_128.bpk (shipped)", e))
}

/// The back predicted by `g` for one `front` and its `mask` (white inside), both `2^depth` square; the result
/// is painted inside the mirrored mask only (background transparent black).
///
/// # Errors
/// [`Error::ImageSize`](crate::Error::ImageSize) when `front` or `mask` is not `side × side` ([`Generator::side`]).
pub fn predict_back(
    g: &Generator,
    front: &RgbaImage,
    mask: &RgbaImage,
) -> crate::Result<RgbaImage> {
    fits(g, front, mask)?;
    let g = g.clone().valid();
    let device = g.devices().into_iter().next().unwrap_or_else(Device::flex);
    let out = to_image(g.forward(
        to_tensor(&[front], false, &device),
        to_tensor(&[mask], true, &device),
    ));
    Ok(crate::dataset::masked(
        &out,
        &crate::dataset::mirrored(mask),
    ))
}

/// The generator's side, when `front` and `mask` are that size.
fn fits(g: &Generator, front: &RgbaImage, mask: &RgbaImage) -> crate::Result<u32> {
    let side = g.side();
    if front.dimensions() != (side, side) || mask.dimensions() != (side, side) {
        return Err(crate::Error::ImageSize {
            what: "front and mask for the generator".into(),
            expected: format!("{side}×{side}"),
            got: format!("{:?} and {:?}", front.dimensions(), mask.dimensions()),
        });
    }
    Ok(side)
}

/// The shifts (pixels, x right and y down) of the front whose backs [`predict_back_averaged`] averages.
pub const AVERAGED_SHIFTS: [(i32, i32); 5] = [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)];

/// The back predicted by `g` as the mean of its predictions for `front` and `mask` moved by each of
/// [`AVERAGED_SHIFTS`], each moved back: the generator's strided layers see every phase of the pixel grid
/// differently and leave a pattern of their own in each, which the mean cancels (on the synthetic validation
/// split: +0.5 to +0.6 dB PSNR and +0.007 to +0.008 SSIM over one prediction). One batch of five; painted inside
/// the mirrored mask only, as [`predict_back`].
///
/// # Errors
/// As [`predict_back`].
pub fn predict_back_averaged(
    g: &Generator,
    front: &RgbaImage,
    mask: &RgbaImage,
) -> crate::Result<RgbaImage> {
    let side = fits(g, front, mask)?;
    let fronts: Vec<RgbaImage> = AVERAGED_SHIFTS.iter().map(|&d| moved(front, d)).collect();
    let masks: Vec<RgbaImage> = AVERAGED_SHIFTS.iter().map(|&d| moved(mask, d)).collect();
    let g = g.clone().valid();
    let device = g.devices().into_iter().next().unwrap_or_else(Device::flex);
    let out = g.forward(
        to_tensor(&fronts.iter().collect::<Vec<_>>(), false, &device),
        to_tensor(&masks.iter().collect::<Vec<_>>(), true, &device),
    );
    // The back view is mirrored left to right: the front moved by (dx, dy) moved the back by (−dx, dy).
    let backs: Vec<RgbaImage> = to_images(out)
        .iter()
        .zip(&masks)
        .zip(AVERAGED_SHIFTS)
        .map(|((b, m), (dx, dy))| {
            moved(
                &crate::dataset::masked(b, &crate::dataset::mirrored(m)),
                (dx, -dy),
            )
        })
        .collect();
    let mut mean = backs[0].clone();
    for (i, p) in mean.pixels_mut().enumerate() {
        let (x, y) = (i as u32 % side, i as u32 / side);
        let (mut sum, mut n) = ([0.0f32; 3], 0.0f32);
        for b in &backs {
            let q = b.get_pixel(x, y).0;
            if q[3] > 0 {
                for c in 0..3 {
                    sum[c] += f32::from(q[c]);
                }
                n += 1.0;
            }
        }
        if n > 0.0 {
            *p = manikin_io::Rgba([
                (sum[0] / n).round() as u8,
                (sum[1] / n).round() as u8,
                (sum[2] / n).round() as u8,
                255,
            ]);
        }
    }
    Ok(crate::dataset::masked(
        &mean,
        &crate::dataset::mirrored(mask),
    ))
}

/// `img` moved by `(dx, dy)` pixels (x right, y down), transparent black where nothing moves in.
fn moved(img: &RgbaImage, (dx, dy): (i32, i32)) -> RgbaImage {
    let (w, h) = (img.width() as i32, img.height() as i32);
    RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        let (sx, sy) = (x as i32 - dx, y as i32 - dy);
        if sx < 0 || sy < 0 || sx >= w || sy >= h {
            manikin_io::Rgba([0, 0, 0, 0])
        } else {
            *img.get_pixel(sx as u32, sy as u32)
        }
    })
}

/// Conditional PatchGAN (70×70 receptive field at 3 + 2 layers) on (front, back) pairs, returning its
/// intermediate features too (for feature matching).
#[derive(Module, Debug)]
pub struct Discriminator {
    convs: Vec<Conv2d>,
    norms: Vec<Option<BatchNorm>>,
}

impl Discriminator {
    /// A discriminator with `width` filters in its first layer.
    pub fn new(width: usize, device: &Device) -> Self {
        let pad = || PaddingConfig2d::Explicit(1, 1, 1, 1);
        let spec = [
            (6, width, 2, false),
            (width, 2 * width, 2, true),
            (2 * width, 4 * width, 2, true),
            (4 * width, 8 * width, 1, true),
            (8 * width, 1, 1, false),
        ];
        let convs = spec
            .iter()
            .map(|&(i, o, s, _)| {
                Conv2dConfig::new([i, o], [4, 4])
                    .with_stride([s, s])
                    .with_padding(pad())
                    .init(device)
            })
            .collect();
        let norms = spec
            .iter()
            .map(|&(_, o, _, n)| n.then(|| BatchNormConfig::new(o).init(device)))
            .collect();
        Self { convs, norms }
    }

    /// Patch logits and the activations after each hidden layer (the front is mirrored onto the back's frame).
    pub fn forward(&self, front: Tensor<4>, back: Tensor<4>) -> (Tensor<4>, Vec<Tensor<4>>) {
        let mut x = Tensor::cat(vec![mirror(front), back], 1);
        let mut features = Vec::new();
        let last = self.convs.len() - 1;
        for (i, (c, n)) in self.convs.iter().zip(&self.norms).enumerate() {
            x = c.forward(x);
            if i == last {
                break;
            }
            if let Some(n) = n {
                x = n.forward(x);
            }
            x = activation::leaky_relu(x, 0.2);
            features.push(x.clone());
        }
        (x, features)
    }
}

/// The adversarial loss.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Adversarial {
    /// Vanilla GAN: binary cross-entropy of the discriminator's logits (pix2pix).
    #[default]
    Bce,
    /// Least-squares GAN: squared distance of the discriminator's outputs from the labels (LSGAN).
    LeastSquares,
}

impl Adversarial {
    /// The loss of discriminator outputs `logits` against a constant `label` (1 real, 0 fake).
    fn loss(self, logits: Tensor<4>, label: f32) -> Tensor<1> {
        match self {
            Self::Bce => {
                let pos = activation::log_sigmoid(logits.clone());
                let neg = activation::log_sigmoid(logits.neg());
                (pos * label + neg * (1.0 - label)).neg().mean()
            }
            Self::LeastSquares => (logits - label).powi_scalar(2).mean(),
        }
    }

    /// By name: `bce` (or `vanilla`) or `lsgan` (or `least-squares`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "bce" | "vanilla" => Some(Self::Bce),
            "lsgan" | "least-squares" => Some(Self::LeastSquares),
            _ => None,
        }
    }
}

/// Loss weights and optimiser settings.
#[derive(Clone, Debug)]
pub struct TrainConfig {
    /// Adam learning rate (both networks).
    pub lr: f64,
    /// Weight of the L1 pixel term.
    pub l1: f32,
    /// Weight of the perceptual term: discriminator feature matching, or the VGG19 loss when `vgg` is given.
    pub perceptual: f32,
    /// VGG19 features for the perceptual term (on the training device; `None`: feature matching).
    pub vgg: Option<crate::vgg::Vgg19>,
    /// The adversarial loss.
    pub adversarial: Adversarial,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            lr: 2e-4,
            l1: 100.0,
            perceptual: 10.0,
            vgg: None,
            adversarial: Adversarial::Bce,
        }
    }
}

/// Both networks and their optimisers.
pub struct Trainer {
    /// The generator.
    pub g: Generator,
    /// The discriminator.
    pub d: Discriminator,
    opt_g: ModuleOptimizer,
    opt_d: ModuleOptimizer,
    config: TrainConfig,
}

/// Losses of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLosses {
    /// Discriminator loss.
    pub d: f32,
    /// Generator adversarial term.
    pub g_adv: f32,
    /// Generator L1 term (unweighted, on [−1, 1] images).
    pub l1: f32,
    /// Perceptual term (feature matching or VGG19; unweighted).
    pub fm: f32,
}

impl Trainer {
    /// Fresh networks (`depth` U-Net levels, `width` filters) on `device` (an autodiff device for training).
    pub fn new(depth: usize, width: usize, config: TrainConfig, device: &Device) -> Self {
        Self {
            g: Generator::new(depth, width, device),
            d: Discriminator::new(width, device),
            opt_g: adam(),
            opt_d: adam(),
            config,
        }
    }

    /// Writes both optimisers' state into `dir` (`opt_g.bpk`, `opt_d.bpk`).
    ///
    /// # Errors
    /// [`Error::Weights`](crate::Error::Weights) when either file cannot be written.
    pub fn save_optimizers(&self, dir: &std::path::Path) -> crate::Result<()> {
        let err = |e: burn::store::RecordError| crate::Error::weights(dir, e);
        self.opt_g.save(dir.join("opt_g")).map_err(err)?;
        self.opt_d.save(dir.join("opt_d")).map_err(err)
    }

    /// Reads both optimisers' state from `dir`.
    ///
    /// # Errors
    /// [`Error::Weights`](crate::Error::Weights) when either file cannot be read or decoded.
    pub fn load_optimizers(&mut self, dir: &std::path::Path) -> crate::Result<()> {
        let err = |e: burn::store::RecordError| crate::Error::weights(dir, e);
        self.opt_g = adam().load(dir.join("opt_g")).map_err(err)?;
        self.opt_d = adam().load(dir.join("opt_d")).map_err(err)?;
        Ok(())
    }

    /// One pix2pix step on a batch at learning rate `config.lr · lr_scale`: D on real and detached fake pairs,
    /// then G on a fresh D pass.
    pub fn step(
        &mut self,
        front: Tensor<4>,
        mask: Tensor<4>,
        back: Tensor<4>,
        lr_scale: f64,
    ) -> StepLosses {
        // On a worker of rayon's pool (joined with nothing): the step's many parallel regions (convolutions,
        // products, large copies) then start from a worker's own queue instead of each waking the pool from
        // outside and blocking this thread until it is done.
        rayon::join(|| self.step_here(front, mask, back, lr_scale), || ()).0
    }

    fn step_here(
        &mut self,
        front: Tensor<4>,
        mask: Tensor<4>,
        back: Tensor<4>,
        lr_scale: f64,
    ) -> StepLosses {
        let lr = self.config.lr * lr_scale;
        let fake = self.g.forward(front.clone(), mask.clone());
        let (real_logits, real_features) = self.d.forward(front.clone(), back.clone());
        let (fake_logits, _) = self.d.forward(front.clone(), fake.clone().detach());
        let gan = self.config.adversarial;
        let loss_d = (gan.loss(real_logits, 1.0) + gan.loss(fake_logits, 0.0)) * 0.5;
        let d_value = loss_d.clone().into_scalar::<f32>();
        let grads = GradientsParams::from_grads(loss_d.backward(), &self.d);
        self.d = self.opt_d.step(lr, self.d.clone(), grads);

        let (logits, features) = self.d.forward(front, fake.clone());
        let adv = gan.loss(logits, 1.0);
        let l1 = (fake.clone() - back.clone()).abs().mean();
        let fm = match &self.config.vgg {
            Some(vgg) => vgg.loss(fake.clone(), back),
            None => features
                .into_iter()
                .zip(real_features)
                .map(|(f, r)| (f - r.detach()).abs().mean())
                .reduce(|a, b| a + b)
                .expect("hidden layers"),
        };
        let (adv_v, l1_v, fm_v) = (
            adv.clone().into_scalar::<f32>(),
            l1.clone().into_scalar::<f32>(),
            fm.clone().into_scalar::<f32>(),
        );
        let loss_g = adv + l1 * self.config.l1 + fm * self.config.perceptual;
        let grads = GradientsParams::from_grads(loss_g.backward(), &self.g);
        self.g = self.opt_g.step(lr, self.g.clone(), grads);
        self.g.sync_batch_norms();
        for n in self.d.norms.iter().flatten() {
            n.running_mean.value_sync();
            n.running_var.value_sync();
        }
        StepLosses {
            d: d_value,
            g_adv: adv_v,
            l1: l1_v,
            fm: fm_v,
        }
    }
}

/// A batch of RGBA images as a `[B, 3, H, W]` tensor in [−1, 1] (or `[B, 1, H, W]` in {0, 1} for masks).
pub fn to_tensor(images: &[&RgbaImage], mask: bool, device: &Device) -> Tensor<4> {
    let (w, h) = images[0].dimensions();
    let (w, h) = (w as usize, h as usize);
    let c = if mask { 1 } else { 3 };
    let mut data = Vec::with_capacity(images.len() * c * w * h);
    for img in images {
        for ch in 0..c {
            data.extend(img.pixels().map(|p| {
                let v = f32::from(p.0[ch]) / 255.0;
                if mask {
                    v.round()
                } else {
                    v * 2.0 - 1.0
                }
            }));
        }
    }
    Tensor::from_data(TensorData::new(data, [images.len(), c, h, w]), device)
}

/// The first image of a `[B, 3, H, W]` tensor in [−1, 1] as RGBA.
pub fn to_image(t: Tensor<4>) -> RgbaImage {
    to_images(t.narrow(0, 0, 1)).remove(0)
}

/// Every image of a `[B, 3, H, W]` tensor in [−1, 1] as RGBA.
pub fn to_images(t: Tensor<4>) -> Vec<RgbaImage> {
    let [b, _, h, w] = t.dims();
    let v: Vec<f32> = t.into_data().try_to_vec::<f32>().expect("f32 data");
    (0..b)
        .map(|k| {
            let v = &v[k * 3 * h * w..(k + 1) * 3 * h * w];
            RgbaImage::from_fn(w as u32, h as u32, |x, y| {
                let i = y as usize * w + x as usize;
                let px = |c: usize| {
                    (((v[c * h * w + i] + 1.0) * 0.5).clamp(0.0, 1.0) * 255.0).round() as u8
                };
                manikin_io::Rgba([px(0), px(1), px(2), 255])
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The folded transposed convolution is the upsample-then-convolve it replaces: outputs and the gradients
    /// of the weights, the bias and the input agree.
    #[test]
    fn up_conv_equals_nearest_upsampling_then_conv() {
        let device = Device::flex().autodiff();
        with_seed(&device, 3, || {
            let conv = Conv2dConfig::new([5, 6], [3, 3])
                .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                .init(&device);
            let x = Tensor::<4>::random(
                [2, 5, 7, 9],
                burn::tensor::Distribution::Normal(0.0, 1.0),
                &device,
            )
            .require_grad();
            let target =
                Tensor::<4>::random([2, 6, 14, 18], burn::tensor::Distribution::Default, &device);
            let run = |f: fn(&Conv2d, Tensor<4>) -> Tensor<4>| {
                let y = f(&conv, x.clone());
                let grads = (y.clone() * target.clone()).sum().backward();
                let g = |t: Tensor<4>| t.grad(&grads).expect("gradient").into_data();
                (
                    y.into_data(),
                    g(conv.weight.val()),
                    conv.bias
                        .as_ref()
                        .unwrap()
                        .val()
                        .grad(&grads)
                        .unwrap()
                        .into_data(),
                    g(x.clone()),
                )
            };
            let (fast, slow) = (run(up_conv), run(up_conv_reference));
            // Sums of up to 252 products in another order: f32 rounding, relative to the sums' size.
            let tol = burn::tensor::Tolerance::<f32>::rel_abs(1e-5, 2e-5);
            // The weight and bias gradients sum x · target over all 2 · 14 · 18 = 504 output positions, signs
            // mixed: two summation orders differ by up to 2 · n · ε · Σ|terms| (the recursive-summation bound),
            // Σ|terms| ≤ max|x| · Σ|target|.
            let values = |t: Tensor<4>| {
                t.into_data()
                    .convert::<f32>()
                    .try_into_vec::<f32>()
                    .unwrap()
            };
            let max_x = values(x.clone()).iter().fold(0.0f32, |m, v| m.max(v.abs()));
            let sum_t: f32 = values(target.clone()).iter().map(|v| v.abs()).sum();
            let bound = 2.0 * 504.0 * f32::EPSILON * max_x.max(1.0) * sum_t;
            let sum_tol = burn::tensor::Tolerance::<f32>::rel_abs(1e-5, bound);
            fast.0.assert_approx_eq(&slow.0, tol);
            fast.1.assert_approx_eq(&slow.1, sum_tol);
            fast.2.assert_approx_eq(&slow.2, sum_tol);
            fast.3.assert_approx_eq(&slow.3, tol);
            assert_eq!(fast.0.shape().to_vec(), vec![2, 6, 14, 18]);
        });
    }

    #[test]
    fn a_few_steps_fit_one_pair() {
        let device = Device::flex().autodiff();
        with_seed(&device, 7, || fit_one_pair(&device, Adversarial::Bce));
    }

    #[test]
    fn a_few_lsgan_steps_fit_one_pair() {
        let device = Device::flex().autodiff();
        with_seed(&device, 7, || {
            fit_one_pair(&device, Adversarial::LeastSquares)
        });
    }

    #[test]
    fn the_averaged_back_is_the_mean_of_the_backs_of_the_moved_fronts() {
        let device = Device::flex();
        let g = with_seed(&device, 11, || Generator::new(4, 4, &device));
        let side = g.side();
        // An off-centre figure, so that a shift undone the wrong way would not meet the mirrored mask.
        let inside = |x: u32, y: u32| (3..9).contains(&x) && (4..13).contains(&y);
        let front = RgbaImage::from_fn(side, side, |x, y| {
            if inside(x, y) {
                manikin_io::Rgba([(x * 20) as u8, (y * 15) as u8, 90, 255])
            } else {
                manikin_io::Rgba([0, 0, 0, 0])
            }
        });
        let mask = RgbaImage::from_fn(side, side, |x, y| {
            manikin_io::Rgba(if inside(x, y) {
                [255; 4]
            } else {
                [0, 0, 0, 255]
            })
        });
        let silhouette = crate::dataset::mirrored(&mask);
        let mut backs = Vec::new();
        for d in AVERAGED_SHIFTS {
            let b = predict_back(&g, &moved(&front, d), &moved(&mask, d)).unwrap();
            let back = moved(&b, (d.0, -d.1));
            // Moved back, each prediction paints exactly the mirrored mask.
            for (p, m) in back.pixels().zip(silhouette.pixels()) {
                assert_eq!(p.0[3] > 0, m.0[0] > 127, "shift {d:?}");
            }
            backs.push(back);
        }
        let averaged = predict_back_averaged(&g, &front, &mask).unwrap();
        for (i, p) in averaged.pixels().enumerate() {
            let (x, y) = (i as u32 % side, i as u32 / side);
            if silhouette.get_pixel(x, y).0[0] <= 127 {
                assert_eq!(p.0, [0, 0, 0, 0]);
                continue;
            }
            for c in 0..3 {
                let mean = backs
                    .iter()
                    .map(|b| f32::from(b.get_pixel(x, y).0[c]))
                    .sum::<f32>()
                    / backs.len() as f32;
                // One batch against five single predictions: the same up to rounding.
                assert!(
                    (f32::from(p.0[c]) - mean).abs() <= 1.0,
                    "({x}, {y}) {c}: {} vs {mean}",
                    p.0[c]
                );
            }
        }
        assert!(predict_back_averaged(&g, &moved(&front, (0, 0)), &RgbaImage::new(8, 8)).is_err());
    }

    #[test]
    fn averaging_generators_averages_every_weight() {
        let device = Device::flex();
        let (a, b) = with_seed(&device, 5, || {
            (Generator::new(4, 4, &device), Generator::new(4, 4, &device))
        });
        let mean = average(&[a.clone(), b.clone()]).expect("same shape");
        let w = |g: &Generator| g.downs[1].conv.weight.val();
        let expected = (w(&a) + w(&b)) / 2.0;
        w(&mean).into_data().assert_approx_eq::<f32>(
            &expected.into_data(),
            burn::tensor::Tolerance::absolute(1e-7),
        );
        assert!(average(&[a.clone(), Generator::new(4, 8, &device)]).is_none());
        assert!(average(&[]).is_none());
        // Averaging one generator changes nothing.
        let one = average(std::slice::from_ref(&a)).unwrap();
        w(&one).into_data().assert_eq(&w(&a).into_data(), true);
    }

    #[test]
    fn adversarial_losses_have_their_textbook_values() {
        let device = Device::flex();
        let at = |v: f32| Tensor::<4>::full([1, 1, 2, 2], v, &device);
        let value =
            |gan: Adversarial, v: f32, label: f32| gan.loss(at(v), label).into_scalar::<f32>();
        // BCE: −log σ(0) = ln 2 for either label; LSGAN: (x − label)².
        assert!((value(Adversarial::Bce, 0.0, 1.0) - std::f32::consts::LN_2).abs() < 1e-6);
        assert!((value(Adversarial::Bce, 3.0, 0.0) - (1.0 + 3f32.exp()).ln()).abs() < 1e-5);
        assert!((value(Adversarial::LeastSquares, 0.25, 1.0) - 0.5625).abs() < 1e-7);
        assert!(value(Adversarial::LeastSquares, 0.0, 0.0).abs() < 1e-9);
        assert_eq!(
            Adversarial::from_name("lsgan"),
            Some(Adversarial::LeastSquares)
        );
        assert_eq!(Adversarial::from_name("hinge"), None);
    }

    fn fit_one_pair(device: &Device, adversarial: Adversarial) {
        let size = 32u32;
        let front = RgbaImage::from_fn(size, size, |x, y| {
            manikin_io::Rgba([(x * 8) as u8, (y * 8) as u8, 128, 255])
        });
        let back = RgbaImage::from_fn(size, size, |x, y| {
            manikin_io::Rgba([255 - (x * 8) as u8, (y * 4) as u8, 60, 255])
        });
        let mask = RgbaImage::from_fn(size, size, |_, _| manikin_io::Rgba([255, 255, 255, 255]));
        let (f, m, b) = (
            to_tensor(&[&front], false, device),
            to_tensor(&[&mask], true, device),
            to_tensor(&[&back], false, device),
        );
        let mut t = Trainer::new(
            5,
            8,
            TrainConfig {
                lr: 1e-3,
                adversarial,
                ..TrainConfig::default()
            },
            device,
        );
        let untrained = to_tensor(
            &[&to_image(t.g.forward(f.clone(), m.clone()))],
            false,
            device,
        );
        // The front mirrored (and pulled 2 % towards grey), up to 8-bit rounding.
        let mirrored = mirror(f.clone()) * 0.98;
        let start = (untrained - mirrored).abs().max().into_scalar::<f32>();
        assert!(
            start < 0.005,
            "untrained G is the mirrored front (off by {start})"
        );
        let first = t.step(f.clone(), m.clone(), b.clone(), 1.0);
        let mut last = first;
        for _ in 0..60 {
            last = t.step(f.clone(), m.clone(), b.clone(), 1.0);
        }
        assert!(first.l1.is_finite() && last.d.is_finite());
        assert!(last.l1 < 0.5 * first.l1, "L1 {} → {}", first.l1, last.l1);
        let out = to_image(t.g.forward(f, m));
        assert_eq!(out.dimensions(), (size, size));
    }
}
