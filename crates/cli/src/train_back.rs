//! `manikin train-back`: the back-texture GAN trained on the synthetic data set or a user's folders.

use std::ops::ControlFlow;
use std::path::PathBuf;

use anyhow::{anyhow, bail, Context, Result};
use manikin::avatar::demo::{mixed_split, synthetic_split};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::module::Module;
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::dataset::{masked, mirrored, read_split, Sample, Split};
use manikin::texgan::gan::{
    average, to_image, to_tensor, Adversarial, Backend, Generator, GeneratorConfig, TrainConfig,
};
use manikin::texgan::metrics::{psnr, ssim, Planes};
use manikin::texgan::train::{train, TrainOptions};
use plotters::prelude::*;

use crate::output::create_dir;

/// Train the back-texture GAN (resumes from its checkpoint when run again).
///
/// Trains on the synthetic front/back data set (or `--dataset DIR` with
/// `{train,val,test}/{front,back,mask}`), with a progress bar, periodic validation PSNR/SSIM, sample grids, a
/// loss curve and checkpoints that resume after an interruption (run the same command again). The defaults are
/// the shipped weights' recipe.
///
/// Writes `OUT/checkpoint/` (every 100 steps), `OUT/samples_STEP.png` (validation fronts, true backs,
/// predictions), `OUT/losses.png`, `OUT/best.bpk` (the best validation PSNR so far; `best.json`) and
/// `OUT/generator.bpk` at the end. Every validation step from `--average-from` also keeps a snapshot
/// (`OUT/snapshots/`), and the end writes their weight average as `OUT/averaged.bpk` (the shipped generator is
/// this average).
#[derive(clap::Args)]
pub struct Args {
    /// A data-set folder (`{train,val,test}/{front,back,mask}/*.png`); default: the synthetic set in memory.
    #[arg(long)]
    dataset: Option<PathBuf>,
    /// Output folder (checkpoints, samples, weights).
    #[arg(long, default_value = "out/gan")]
    out: PathBuf,
    /// Training steps.
    #[arg(long, default_value_t = 8000)]
    steps: usize,
    /// Pairs per step.
    #[arg(long, default_value_t = 4)]
    batch: usize,
    /// Seed of the weights, data order and dropout.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Side of the synthetic images (a power of two).
    #[arg(long, default_value_t = 128)]
    size: u32,
    /// Filters in the first layer of both networks.
    #[arg(long, default_value_t = 16)]
    width: usize,
    /// Synthetic bodies to render (70 % train, 10 % validation, 20 % test, split by garment).
    #[arg(long, default_value_t = 3000)]
    count: u32,
    /// Validate (and snapshot) every this many steps; 0: never.
    #[arg(long, default_value_t = 500)]
    validate_every: usize,
    /// flex (default), or ndarray, wgpu, cuda when built with that feature.
    #[arg(long, default_value = "flex")]
    backend: String,
    /// Torchvision's VGG19 `state_dict`: the perceptual loss instead of discriminator feature matching.
    #[arg(long)]
    vgg19: Option<PathBuf>,
    /// Adversarial loss: lsgan or bce.
    #[arg(long, default_value = "lsgan")]
    gan_loss: String,
    /// Train on clean renders only. By default one synthetic pair in `--photo-every` is made to look like a
    /// photo (`texgan::perturb`: light, white balance, blur, noise, JPEG, a mask over clutter; an arm across the
    /// torso in one pair in three), as the shipped weights were trained.
    #[arg(long)]
    clean: bool,
    /// Make one synthetic pair in this many photo-like (2: the second pair of each garment, as the shipped
    /// weights were trained; 1: all of them).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..), conflicts_with = "clean")]
    photo_every: u32,
    /// Average the validation snapshots from this step on (default: one interval into the second half; 0: none).
    #[arg(long)]
    average_from: Option<usize>,
}

pub fn run(args: Args) -> Result<()> {
    let Args {
        dataset,
        out,
        steps,
        batch,
        seed,
        size,
        width,
        count,
        validate_every: every,
        backend,
        vgg19,
        gan_loss,
        average_from,
        clean,
        photo_every,
    } = args;
    let photo_like = (!clean).then_some(photo_every);
    let backend = Backend::from_name(&backend).with_context(|| {
        format!(
            "backend {backend} is not in this build (flex; ndarray, wgpu, cuda with the cargo features of those names)"
        )
    })?;
    let adversarial = Adversarial::from_name(&gan_loss)
        .with_context(|| format!("--gan-loss {gan_loss}: bce or lsgan"))?;
    let (train_set, val) = match &dataset {
        Some(dir) => (read_split(dir, Split::Train)?, read_split(dir, Split::Val)?),
        None => synthetic(count, size, photo_like)?,
    };
    let side = train_set
        .first()
        .map(|s| s.front.width())
        .context("no training pairs")?;
    let depth = (side as f64).log2().round() as usize;
    if 1u32 << depth != side {
        bail!("images must be square powers of two, got {side}");
    }
    create_dir(&out)?;
    println!(
        "{} training pairs, {} validation pairs, {side}² (U-Net depth {depth})",
        train_set.len(),
        val.len()
    );
    let bar = crate::output::bar(steps as u64);
    let options = TrainOptions {
        steps,
        batch,
        seed,
        checkpoint_every: 100,
        dir: out.clone(),
        depth,
        width,
        config: TrainConfig {
            adversarial,
            ..TrainConfig::default()
        },
        backend,
        vgg19,
    };
    let average_from = match average_from {
        Some(0) => None,
        Some(from) => Some(from),
        None => (every > 0).then_some(steps / 2 + every),
    };
    let mut history = Vec::new();
    let mut curve = Vec::new();
    let snapshots = out.join("snapshots");
    if average_from.is_some() {
        create_dir(&snapshots)?;
    }
    // The generator with the best validation PSNR so far (kept across a resume through `best.json`).
    let best_json = out.join("best.json");
    let mut best = std::fs::read_to_string(&best_json)
        .ok()
        .and_then(|s| serde_json::from_str::<serde_json::Value>(&s).ok())
        .and_then(|v| v["psnr"].as_f64())
        .unwrap_or(f64::NEG_INFINITY);
    let config = GeneratorConfig { depth, width };
    let trainer = train(&train_set, &options, |step, l, t| {
        bar.set_position(step as u64 + 1);
        history.push((step, l.d, l.l1));
        if every > 0 && ((step + 1) % every == 0 || step + 1 == steps) {
            let g = t.g.clone().valid();
            let (p, s, grid) = validate(&g, &val, side);
            curve.push((step + 1, p, s));
            bar.suspend(|| println!("step {}: validation PSNR {p:.2} dB, SSIM {s:.3}", step + 1));
            if average_from.is_some_and(|from| step + 1 >= from) {
                let saved = config.save(&g, &snapshots.join(format!("g_{}", step + 1)));
                if let Err(e) = saved {
                    bar.suspend(|| eprintln!("could not save a snapshot: {e}"));
                }
            }
            if p > best {
                best = p;
                let saved = config.save(&g, &out.join("best")).and_then(|()| {
                    let record = serde_json::json!({ "step": step + 1, "psnr": p, "ssim": s });
                    Ok(manikin::io::write_atomic(
                        &best_json,
                        record.to_string().as_bytes(),
                    )?)
                });
                if let Err(e) = saved {
                    bar.suspend(|| eprintln!("could not save the best generator: {e}"));
                }
            }
            if let Err(e) =
                manikin::io::image::write_png(out.join(format!("samples_{}.png", step + 1)), &grid)
            {
                bar.suspend(|| eprintln!("could not write the sample grid: {e}"));
            }
        }
        bar.set_message(format!(
            "D {:.3}  G adv {:.3}  L1 {:.3}  FM {:.3}",
            l.d, l.g_adv, l.l1, l.fm
        ));
        ControlFlow::Continue(())
    })?;
    bar.finish();
    let (p, s, _) = validate(&trainer.g.clone().valid(), &val, side);
    println!("validation: PSNR {p:.2} dB, SSIM {s:.3}");
    let losses = out.join("losses.png");
    plot_losses(&losses, &history).map_err(|e| anyhow!("{}: {e}", losses.display()))?;
    config.save(&trainer.g, &out.join("generator"))?;
    if let Some(from) = average_from {
        average_snapshots(&snapshots, from, every, steps, config, &val, side, &out)?;
    }
    println!(
        "wrote {}/generator.bpk (+ generator.json), best.bpk (best validation PSNR, {best:.2} dB; best.json), \
         samples_STEP.png and losses.png; validation curve {curve:?}",
        out.display()
    );
    Ok(())
}

fn synthetic(count: u32, size: u32, photo_like: Option<u32>) -> Result<(Vec<Sample>, Vec<Sample>)> {
    let model = builtin::model(&LoadOptions::default())?;
    let split = |which| match photo_like {
        Some(every) => mixed_split(&model, count, size, which, every),
        None => synthetic_split(&model, count, size, which),
    };
    Ok((split(Split::Train)?, split(Split::Val)?))
}

/// Mean PSNR and SSIM of the generator on `val`, and a grid of the first six (fronts, true backs, predictions).
fn validate(g: &Generator, val: &[Sample], side: u32) -> (f64, f64, manikin::io::RgbaImage) {
    let device = Device::flex();
    let (mut p, mut s) = (0.0, 0.0);
    let shown = val.len().min(6) as u32;
    let mut grid = manikin::io::RgbaImage::new(side * shown.max(1), side * 3);
    for (k, v) in val.iter().enumerate() {
        let pred = masked(
            &to_image(g.forward(
                to_tensor(&[&v.front], false, &device),
                to_tensor(&[&v.mask], true, &device),
            )),
            &mirrored(&v.mask),
        );
        p += psnr(&Planes::rgb(&v.back), &Planes::rgb(&pred)).unwrap_or(0.0);
        s += ssim(&Planes::rgb(&v.back), &Planes::rgb(&pred)).unwrap_or(0.0);
        if (k as u32) < shown {
            let x = i64::from(k as u32 * side);
            image::imageops::overlay(&mut grid, &v.front, x, 0);
            image::imageops::overlay(&mut grid, &v.back, x, i64::from(side));
            image::imageops::overlay(&mut grid, &pred, x, i64::from(2 * side));
        }
    }
    let n = val.len().max(1) as f64;
    (p / n, s / n, grid)
}

fn plot_losses(
    path: &std::path::Path,
    history: &[(usize, f32, f32)],
) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (800, 400)).into_drawing_area();
    root.fill(&WHITE)?;
    let top = history
        .iter()
        .map(|h| h.1.max(h.2))
        .fold(0.0f32, f32::max)
        .max(1e-3)
        * 1.1;
    let mut chart = ChartBuilder::on(&root)
        .caption("GAN losses", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(50)
        .build_cartesian_2d(0usize..history.last().map_or(1, |h| h.0 + 1), 0f32..top)?;
    chart.configure_mesh().x_desc("step").draw()?;
    chart
        .draw_series(LineSeries::new(history.iter().map(|h| (h.0, h.1)), &BLUE))?
        .label("D")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLUE));
    chart
        .draw_series(LineSeries::new(history.iter().map(|h| (h.0, h.2)), &RED))?
        .label("G L1")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], RED));
    chart
        .configure_series_labels()
        .background_style(WHITE)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Averages the snapshots of validation steps `from..=steps` into `OUT/averaged` and reports its validation.
#[allow(clippy::too_many_arguments)]
fn average_snapshots(
    dir: &std::path::Path,
    from: usize,
    every: usize,
    steps: usize,
    config: GeneratorConfig,
    val: &[Sample],
    side: u32,
    out: &std::path::Path,
) -> Result<()> {
    let device = Device::flex();
    let at: Vec<usize> = (1..=steps)
        .filter(|s| every > 0 && (s % every == 0 || *s == steps) && *s >= from)
        .collect();
    let generators: Vec<Generator> = at
        .iter()
        .map(|s| {
            GeneratorConfig::load(&dir.join(format!("g_{s}")), &device)
                .map(|(_, g)| g)
                .with_context(|| format!("snapshot of step {s}"))
        })
        .collect::<Result<_>>()?;
    let Some(averaged) = average(&generators) else {
        println!("no validation snapshots from step {from} on: nothing averaged");
        return Ok(());
    };
    let (p, s, _) = validate(&averaged, val, side);
    println!(
        "averaged {} snapshots (steps {at:?}): validation PSNR {p:.2} dB, SSIM {s:.3}",
        generators.len()
    );
    config.save(&averaged, &out.join("averaged"))?;
    Ok(())
}
