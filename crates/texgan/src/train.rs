//! Training the GAN on a data set with checkpoints that survive interruption: a resumed run continues from the
//! last checkpoint and ends with the same weights as an uninterrupted run at the same seed (weights, both
//! optimisers' state and the step are saved; data order and dropout masks are functions of seed and step).

use std::path::{Path, PathBuf};

use burn::module::Module;
use burn::tensor::Device;

use crate::dataset::Sample;
use crate::gan::{to_tensor, Discriminator, Generator, StepLosses, TrainConfig, Trainer};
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
}

fn io(path: &Path, e: std::io::Error) -> Error {
    Error::Io(manikin_io::Error::Io {
        path: path.to_path_buf(),
        source: e,
    })
}

fn record(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Input(format!("{}: {e}", path.display()))
}

/// The pairs of step `step`: a permutation of the data set per epoch, seeded by (seed, epoch).
fn batch_indices(n: usize, batch: usize, seed: u64, step: usize) -> Vec<usize> {
    (0..batch)
        .map(|k| {
            let i = step * batch + k;
            let (epoch, pos) = (i / n, i % n);
            let mut order: Vec<usize> = (0..n).collect();
            let mut s = seed ^ (epoch as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
            for j in (1..n).rev() {
                s = s
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                order.swap(j, (s >> 33) as usize % (j + 1));
            }
            order[pos]
        })
        .collect()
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

/// Trains on `data`, calling `on_step(step, losses)` after every step; resumes from `options.dir` if a checkpoint
/// is there.
pub fn train(
    data: &[Sample],
    options: &TrainOptions,
    mut on_step: impl FnMut(usize, StepLosses),
) -> Result<Trainer> {
    if data.is_empty() || options.batch == 0 {
        return Err(Error::Input(
            "training needs pairs and a batch size above 0".into(),
        ));
    }
    let device = Device::flex().autodiff();
    device.seed(options.seed);
    let mut trainer = Trainer::new(
        options.depth,
        options.width,
        options.config.clone(),
        &device,
    );
    let ckpt = options.dir.join("checkpoint");
    let mut start = 0;
    if ckpt.join("step").exists() {
        let step: usize = std::fs::read_to_string(ckpt.join("step"))
            .map_err(|e| io(&ckpt, e))?
            .trim()
            .parse()
            .map_err(|e| record(&ckpt, e))?;
        trainer.g = Generator::new(options.depth, options.width, &device).load_file(ckpt.join("g"));
        trainer.d = Discriminator::new(options.width, &device).load_file(ckpt.join("d"));
        trainer.load_optimizers(&ckpt)?;
        start = step;
    }
    for step in start..options.steps {
        device.seed(options.seed.wrapping_add(1 + step as u64));
        let idx = batch_indices(data.len(), options.batch, options.seed, step);
        let pick = |f: fn(&Sample) -> &manikin_io::RgbaImage| {
            idx.iter().map(|&i| f(&data[i])).collect::<Vec<_>>()
        };
        let front = to_tensor(&pick(|s| &s.front), false, &device);
        let mask = to_tensor(&pick(|s| &s.mask), true, &device);
        let back = to_tensor(&pick(|s| &s.back), false, &device);
        let losses = trainer.step(front, mask, back);
        on_step(step, losses);
        if options.checkpoint_every > 0 && (step + 1) % options.checkpoint_every == 0 {
            save_checkpoint(&options.dir, &trainer, step + 1)?;
        }
    }
    Ok(trainer)
}

#[cfg(test)]
mod tests {
    use super::*;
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
        let whole = train(&d, &options(base.join("a"), 6), |_, _| {}).unwrap();
        let again = train(&d, &options(base.join("c"), 6), |_, _| {}).unwrap();
        let (a0, c0) = (output(&whole, &d[0]), output(&again, &d[0]));
        assert_eq!(
            a0, c0,
            "two uninterrupted runs at one seed agree bit for bit"
        );
        // "Killed" after step 3 (its checkpoint written), then started again with the full step count.
        let three = train(&d, &options(base.join("b"), 3), |_, _| {}).unwrap();
        let reloaded = train(&d, &options(base.join("b"), 3), |_, _| {}).unwrap();
        assert_eq!(
            output(&three, &d[0]),
            output(&reloaded, &d[0]),
            "a checkpoint reloads exactly"
        );
        let mut seen = Vec::new();
        let resumed = train(&d, &options(base.join("b"), 6), |s, _| seen.push(s)).unwrap();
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
}
