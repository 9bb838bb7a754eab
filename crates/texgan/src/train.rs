//! Training the GAN on a data set with checkpoints that survive interruption: a resumed run continues from the
//! last checkpoint and ends with the same weights as an uninterrupted run at the same seed (weights, both
//! optimisers' state and the step are saved; data order and dropout masks are functions of seed and step).

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use burn::module::Module;
use manikin_rng::Lcg64;

use crate::dataset::Sample;
use crate::gan::{
    to_tensor, with_seed, Backend, Discriminator, Generator, StepLosses, TrainConfig, Trainer,
};
use crate::{Error, Result};

/// How to train.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// Total optimisation steps.
    pub steps: usize,
    /// Pairs per step.
    pub batch: usize,
    /// Seed of initialisation, data order and dropout.
    pub seed: u64,
    /// Write a checkpoint every this many steps (0: never).
    pub checkpoint_every: usize,
    /// Where checkpoints go (`DIR/checkpoint/`); an existing one is resumed.
    pub dir: PathBuf,
    /// U-Net levels (7 for 128², 8 for 256²) and width.
    pub depth: usize,
    /// Filters in the first layer of both networks.
    pub width: usize,
    /// Losses and learning rate.
    pub config: TrainConfig,
    /// Where to run.
    pub backend: Backend,
    /// torchvision VGG19 weights (`.pth`) for a VGG perceptual loss instead of feature matching.
    pub vgg19: Option<PathBuf>,
}

fn io(path: &Path, e: std::io::Error) -> Error {
    Error::Io(manikin_io::Error::Io {
        path: path.to_path_buf(),
        source: e,
    })
}

/// Every pair's three images are `2^depth` square, as the networks take them.
fn check_sizes(data: &[Sample], depth: usize) -> Result<()> {
    let side = 1u32 << depth.min(12);
    let bad = data.iter().find(|s| {
        let d = (side, side);
        depth > 12
            || s.front.dimensions() != d
            || s.back.dimensions() != d
            || s.mask.dimensions() != d
    });
    match bad {
        None => Ok(()),
        Some(s) => Err(Error::ImageSize {
            what: format!("training pair {}", s.name),
            expected: format!("2^{depth} square front, back and mask (depth ≤ 12)"),
            got: format!(
                "{:?}, {:?}, {:?}",
                s.front.dimensions(),
                s.back.dimensions(),
                s.mask.dimensions()
            ),
        }),
    }
}

fn record(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::weights(path, e)
}

/// The pairs of step `step`: a permutation of the data set per epoch, seeded by (seed, epoch).
fn batch_indices(n: usize, batch: usize, seed: u64, step: usize) -> Vec<usize> {
    (0..batch)
        .map(|k| {
            let i = step * batch + k;
            let (epoch, pos) = (i / n, i % n);
            let mut order: Vec<usize> = (0..n).collect();
            Lcg64::new(seed ^ (epoch as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
                .shuffle(&mut order);
            order[pos]
        })
        .collect()
}

/// The (front, mask, back) tensors of step `step`.
fn batch(
    data: &[Sample],
    options: &TrainOptions,
    step: usize,
    device: &burn::tensor::Device,
) -> (
    burn::tensor::Tensor<4>,
    burn::tensor::Tensor<4>,
    burn::tensor::Tensor<4>,
) {
    let idx = batch_indices(data.len(), options.batch, options.seed, step);
    let pick = |f: fn(&Sample) -> &manikin_io::RgbaImage| {
        idx.iter().map(|&i| f(&data[i])).collect::<Vec<_>>()
    };
    (
        to_tensor(&pick(|s| &s.front), false, device),
        to_tensor(&pick(|s| &s.mask), true, device),
        to_tensor(&pick(|s| &s.back), false, device),
    )
}

fn save_checkpoint(dir: &Path, t: &Trainer, step: usize) -> Result<()> {
    let tmp = dir.join("checkpoint.tmp");
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
    t.g.clone()
        .save_file(tmp.join("g"))
        .map_err(|e| record(&tmp, e))?;
    t.d.clone()
        .save_file(tmp.join("d"))
        .map_err(|e| record(&tmp, e))?;
    t.save_optimizers(&tmp)?;
    std::fs::write(tmp.join("step"), step.to_string()).map_err(|e| io(&tmp, e))?;
    // Swap directories so a crash leaves either the old or the new checkpoint whole.
    let (cur, old) = (dir.join("checkpoint"), dir.join("checkpoint.old"));
    let _ = std::fs::remove_dir_all(&old);
    if cur.exists() {
        std::fs::rename(&cur, &old).map_err(|e| io(&cur, e))?;
    }
    std::fs::rename(&tmp, &cur).map_err(|e| io(&tmp, e))?;
    let _ = std::fs::remove_dir_all(&old);
    Ok(())
}

/// The pix2pix schedule: the full learning rate for the first half of the run, then linearly down to zero.
pub fn lr_scale(step: usize, steps: usize) -> f64 {
    let half = steps / 2;
    if step < half {
        1.0
    } else {
        (steps - step) as f64 / (steps - half) as f64
    }
}

/// Trains on `data`, calling `on_step(step, losses, trainer)` after every step (and after that step's checkpoint, if one
/// is due); resumes from `options.dir` if a checkpoint is there. `on_step` returning `ControlFlow::Break` stops
/// at once, as a killed process would: the steps since the last checkpoint are not saved.
///
/// # Errors
/// [`Error::Options`] when `data` is empty or `options.batch` is 0; the errors of
/// [`Vgg19::load`](crate::vgg::Vgg19::load) for `options.vgg19`; [`Error::Io`] or [`Error::Weights`] when a
/// checkpoint cannot be read (on resuming) or written.
pub fn train(
    data: &[Sample],
    options: &TrainOptions,
    mut on_step: impl FnMut(usize, StepLosses, &Trainer) -> ControlFlow<()>,
) -> Result<Trainer> {
    if data.is_empty() || options.batch == 0 {
        return Err(Error::Options(
            "training needs pairs and a batch size above 0".into(),
        ));
    }
    check_sizes(data, options.depth)?;
    let device = options.backend.device().autodiff();
    let mut config = options.config.clone();
    if let Some(path) = &options.vgg19 {
        config.vgg = Some(crate::vgg::Vgg19::load(path, &device)?);
    }
    let mut trainer = with_seed(&device, options.seed, || {
        Trainer::new(options.depth, options.width, config, &device)
    });
    let ckpt = options.dir.join("checkpoint");
    let mut start = 0;
    if ckpt.join("step").exists() {
        let step: usize = std::fs::read_to_string(ckpt.join("step"))
            .map_err(|e| io(&ckpt, e))?
            .trim()
            .parse()
            .map_err(|e| record(&ckpt, e))?;
        trainer.g = with_seed(&device, options.seed, || {
            Generator::new(options.depth, options.width, &device)
        })
        .try_load_file(ckpt.join("g"))
        .map_err(|e| record(&ckpt, e))?;
        trainer.d = with_seed(&device, options.seed, || {
            Discriminator::new(options.width, &device)
        })
        .try_load_file(ckpt.join("d"))
        .map_err(|e| record(&ckpt, e))?;
        trainer.load_optimizers(&ckpt)?;
        start = step;
    }
    for step in start..options.steps {
        let (front, mask, back) = batch(data, options, step, &device);
        let scale = lr_scale(step, options.steps);
        let losses = with_seed(&device, options.seed.wrapping_add(1 + step as u64), || {
            trainer.step(front, mask, back, scale)
        });
        if options.checkpoint_every > 0 && (step + 1) % options.checkpoint_every == 0 {
            save_checkpoint(&options.dir, &trainer, step + 1)?;
        }
        if on_step(step, losses, &trainer).is_break() {
            break;
        }
    }
    Ok(trainer)
}

/// Trains a baseline of `kind` (an autoencoder or VAE with the generator's encoder and decoder) on `data`
/// with the L1 loss (+ 10⁻³·KL for the VAE), the same optimiser, schedule, batches and seeds as [`train`]; no
/// checkpoints (baselines are trained in the evaluation run). `on_step(step, l1)` after every step.
///
/// # Errors
/// [`Error::Options`] when `data` is empty or `options.batch` is 0.
pub fn train_baseline(
    data: &[Sample],
    kind: crate::gan::Kind,
    options: &TrainOptions,
    mut on_step: impl FnMut(usize, f32),
) -> Result<Generator> {
    use burn::optim::GradientsParams;
    if data.is_empty() || options.batch == 0 {
        return Err(Error::Options(
            "training needs pairs and a batch size above 0".into(),
        ));
    }
    check_sizes(data, options.depth)?;
    let device = options.backend.device().autodiff();
    let mut g = with_seed(&device, options.seed, || {
        Generator::of_kind(kind, options.depth, options.width, &device)
    });
    let mut opt = crate::adam::adam();
    for step in 0..options.steps {
        let (front, mask, back) = batch(data, options, step, &device);
        let lr = options.config.lr * lr_scale(step, options.steps);
        let l1 = with_seed(&device, options.seed.wrapping_add(1 + step as u64), || {
            let (fake, kl) = g.forward_kl(front, mask);
            let l1 = (fake - back).abs().mean();
            let value = l1.clone().into_scalar::<f32>();
            let loss = match kl {
                Some(kl) => l1 + kl * 1e-3,
                None => l1,
            };
            let grads = GradientsParams::from_grads(loss.backward(), &g);
            g = opt.step(lr, g.clone(), grads);
            g.sync_batch_norms();
            value
        });
        on_step(step, l1);
    }
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Device;
    use manikin_io::{Rgba, RgbaImage};

    fn data() -> Vec<Sample> {
        (0..3u32)
            .map(|k| Sample {
                name: k.to_string(),
                front: RgbaImage::from_fn(32, 32, |x, y| {
                    Rgba([(x * 8) as u8, (y * 8) as u8, (k * 80) as u8, 255])
                }),
                back: RgbaImage::from_fn(32, 32, |x, y| {
                    Rgba([(y * 8) as u8, (k * 70) as u8, (x * 8) as u8, 255])
                }),
                mask: RgbaImage::from_fn(32, 32, |x, _| {
                    if x > 4 {
                        Rgba([255; 4])
                    } else {
                        Rgba([0, 0, 0, 255])
                    }
                }),
            })
            .collect()
    }

    fn options(dir: PathBuf, steps: usize) -> TrainOptions {
        TrainOptions {
            steps,
            batch: 2,
            seed: 11,
            checkpoint_every: 3,
            dir,
            depth: 5,
            width: 4,
            config: TrainConfig::default(),
            backend: Backend::Flex,
            vgg19: None,
        }
    }

    fn output(t: &Trainer, s: &Sample) -> Vec<f32> {
        let device = Device::flex();
        let g = t.g.clone().valid();
        let out = g.forward(
            to_tensor(&[&s.front], false, &device),
            to_tensor(&[&s.mask], true, &device),
        );
        out.into_data().try_to_vec::<f32>().unwrap()
    }

    #[test]
    fn an_interrupted_run_resumes_to_the_same_weights() {
        let base = std::env::temp_dir().join(format!("texgan_resume_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let d = data();
        let go = |_, _, _: &Trainer| ControlFlow::Continue(());
        let whole = train(&d, &options(base.join("a"), 6), go).unwrap();
        let again = train(&d, &options(base.join("c"), 6), go).unwrap();
        assert_eq!(
            output(&whole, &d[0]),
            output(&again, &d[0]),
            "two uninterrupted runs at one seed agree bit for bit"
        );
        let reloaded = train(&d, &options(base.join("a"), 6), |s, _, _: &Trainer| {
            panic!("nothing left to do, yet step {s} ran")
        })
        .unwrap();
        assert_eq!(
            output(&whole, &d[0]),
            output(&reloaded, &d[0]),
            "the final checkpoint reloads exactly"
        );
        // "Killed" after step 4: the checkpoint of step 3 is on disk, step 4's work is lost.
        let killed = |s: usize, _, _: &Trainer| {
            if s == 4 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        };
        train(&d, &options(base.join("b"), 6), killed).unwrap();
        let mut seen = Vec::new();
        let resumed = train(&d, &options(base.join("b"), 6), |s, _, _: &Trainer| {
            seen.push(s);
            ControlFlow::Continue(())
        })
        .unwrap();
        assert_eq!(seen, vec![3, 4, 5], "resumes after the last checkpoint");
        let (a, b) = (output(&whole, &d[0]), output(&resumed, &d[0]));
        let diff = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f32, f32::max);
        assert!(diff == 0.0, "resumed run differs by {diff}");
        std::fs::remove_dir_all(&base).ok();
    }

    #[test]
    fn the_autoencoder_baselines_learn() {
        let d = data();
        for kind in [crate::gan::Kind::Autoencoder, crate::gan::Kind::Variational] {
            let mut l1 = Vec::new();
            train_baseline(&d, kind, &options(PathBuf::new(), 80), |_, l| l1.push(l)).unwrap();
            assert!(l1.iter().all(|x| x.is_finite()));
            let (first, last) = (l1[0], l1[l1.len() - 5..].iter().sum::<f32>() / 5.0);
            assert!(last < 0.7 * first, "{kind:?}: L1 {first} → {last}");
        }
    }

    #[test]
    fn the_learning_rate_decays_to_zero_over_the_second_half() {
        assert_eq!(lr_scale(0, 10), 1.0);
        assert_eq!(lr_scale(4, 10), 1.0);
        assert_eq!(lr_scale(5, 10), 1.0);
        assert!((lr_scale(9, 10) - 0.2).abs() < 1e-12);
        assert!((0..7).all(|s| lr_scale(s, 7) > 0.0 && lr_scale(s, 7) <= 1.0));
    }

    #[test]
    fn a_damaged_checkpoint_is_an_error_not_a_panic() {
        let base = std::env::temp_dir().join(format!("texgan_damaged_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let d = data();
        train(&d, &options(base.clone(), 3), |_, _, _| {
            ControlFlow::Continue(())
        })
        .unwrap();
        std::fs::write(base.join("checkpoint/g.bpk"), b"not a burnpack").unwrap();
        let err = train(&d, &options(base.clone(), 6), |_, _, _| {
            ControlFlow::Continue(())
        });
        assert!(matches!(err, Err(Error::Weights { .. })), "{:?}", err.err());
        std::fs::remove_dir_all(&base).ok();
    }

    #[test]
    fn pairs_of_another_size_are_refused_before_training() {
        let dir = std::env::temp_dir().join(format!("texgan_size_{}", std::process::id()));
        let mut d = data();
        d[1].back = RgbaImage::new(16, 32);
        let err = train(&d, &options(dir.clone(), 2), |_, _, _| {
            ControlFlow::Continue(())
        });
        assert!(
            matches!(&err, Err(Error::ImageSize { what, .. }) if what.contains("pair 1")),
            "{:?}",
            err.err()
        );
        let deep = TrainOptions {
            depth: 40,
            ..options(dir.clone(), 2)
        };
        assert!(matches!(
            train_baseline(&data(), crate::gan::Kind::Autoencoder, &deep, |_, _| {}),
            Err(Error::ImageSize { .. })
        ));
        std::fs::remove_dir_all(&dir).ok();
    }
}
