//! Trains the back-texture GAN on the **synthetic** front/back data set (or a user's `DATASET/{train,val,test}`
//! folders), with a progress bar, periodic validation PSNR/SSIM, sample grids, a loss curve and checkpoints that
//! resume after an interruption (run the same command again). The defaults are the shipped weights' recipe.
//!
//! ```text
//! cargo run --release --example train_back_gan -- [--dataset DIR] [--out out/gan] [--steps 8000] [--batch 4] \
//!     [--seed 1] [--size 128] [--width 16] [--count 3000] [--validate-every 500] [--backend flex] \
//!     [--gan-loss lsgan|bce] [--average-from STEP]
//! ```
//! (`--backend ndarray|wgpu|cuda` needs `--features ndarray|wgpu|cuda`; `--vgg19 vgg19.pth` — torchvision's
//! VGG19 `state_dict` — uses the VGG19 perceptual loss instead of discriminator feature matching.)
//! Writes `OUT/checkpoint/` (every 100 steps), `OUT/samples_STEP.png` (validation fronts, true backs,
//! predictions), `OUT/losses.png`, `OUT/best.bpk` (the generator with the best validation PSNR so far, step and
//! scores in `OUT/best.json`) and `OUT/generator.bpk` at the end. Every validation step from `--average-from`
//! (default: one validation interval into the second half; `0`: none) also keeps a snapshot (`OUT/snapshots/`),
//! and the end writes their weight average as `OUT/averaged.bpk` with its validation scores (the shipped
//! generator is this average).

use std::ops::ControlFlow;
use std::path::PathBuf;
use std::process::exit;

use burn::module::Module;
use burn::tensor::Device;
use indicatif::{ProgressBar, ProgressStyle};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::dataset::{masked, read_split, Sample, Split};
use manikin::texgan::gan::{
    average, to_image, to_tensor, Adversarial, Backend, Generator, GeneratorConfig, TrainConfig,
};
use manikin::texgan::metrics::{psnr, ssim, Planes};
use manikin::texgan::train::{train, TrainOptions};
use manikin::texture::synthetic_split;
use plotters::prelude::*;

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn synthetic(count: u32, size: u32) -> (Vec<Sample>, Vec<Sample>) {
    let model = builtin::model(&LoadOptions::default()).unwrap_or_else(|e| fail(&e.to_string()));
    let split = |which| {
        synthetic_split(&model, count, size, which).unwrap_or_else(|e| fail(&e.to_string()))
    };
    (split(Split::Train), split(Split::Val))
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
            &image::imageops::flip_horizontal(&v.mask),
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

fn main() {
    let (mut dataset, mut out, mut steps, mut batch, mut seed, mut size, mut width, mut every) = (
        None::<PathBuf>,
        PathBuf::from("out/gan"),
        8000usize,
        4usize,
        1u64,
        128u32,
        16usize,
        500usize,
    );
    let mut count = 3000u32;
    let mut backend = Backend::Flex;
    let mut vgg19 = None::<PathBuf>;
    let mut adversarial = Adversarial::LeastSquares;
    // `None`: from one validation interval into the second half; `Some(0)`: no averaging.
    let mut average_from = None::<usize>;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--dataset" => dataset = Some(v().into()),
            "--out" => out = v().into(),
            "--steps" => {
                steps = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--steps needs a number"))
            }
            "--batch" => {
                batch = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--batch needs a number"))
            }
            "--seed" => {
                seed = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--seed needs a number"))
            }
            "--backend" => {
                let name = v();
                backend = Backend::from_name(&name).unwrap_or_else(|| {
                    fail(&format!(
                        "backend {name} is not in this build (flex; ndarray, wgpu, cuda with the cargo features of those names)"
                    ))
                })
            }
            "--vgg19" => vgg19 = Some(v().into()),
            "--gan-loss" => {
                let name = v();
                adversarial = Adversarial::from_name(&name)
                    .unwrap_or_else(|| fail(&format!("--gan-loss {name}: bce or lsgan")))
            }
            "--count" => {
                count = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--count needs a number"))
            }
            "--width" => {
                width = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--width needs a number"))
            }
            "--average-from" => {
                average_from = Some(
                    v().parse()
                        .unwrap_or_else(|_| fail("--average-from needs a step")),
                )
            }
            "--validate-every" => {
                every = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--validate-every needs a number"))
            }
            "--size" => {
                size = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--size needs a number"))
            }
            other => fail(&format!("unknown argument {other}")),
        }
    }
    let (train_set, val) = match &dataset {
        Some(dir) => (
            read_split(dir, Split::Train).unwrap_or_else(|e| fail(&e.to_string())),
            read_split(dir, Split::Val).unwrap_or_else(|e| fail(&e.to_string())),
        ),
        None => synthetic(count, size),
    };
    let side = train_set
        .first()
        .map_or_else(|| fail("no training pairs"), |s| s.front.width());
    let depth = (side as f64).log2().round() as usize;
    if 1u32 << depth != side {
        fail(&format!("images must be square powers of two, got {side}"));
    }
    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(&e.to_string()));
    println!(
        "{} training pairs, {} validation pairs, {side}² (U-Net depth {depth})",
        train_set.len(),
        val.len()
    );
    let bar = ProgressBar::new(steps as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {eta} left · {msg}")
            .expect("template"),
    );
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
        std::fs::create_dir_all(&snapshots).unwrap_or_else(|e| fail(&e.to_string()));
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
    })
    .unwrap_or_else(|e| fail(&e.to_string()));
    bar.finish();
    let (p, s, _) = validate(&trainer.g.clone().valid(), &val, side);
    println!("validation: PSNR {p:.2} dB, SSIM {s:.3}");
    plot_losses(&out.join("losses.png"), &history).unwrap_or_else(|e| fail(&e.to_string()));
    config
        .save(&trainer.g, &out.join("generator"))
        .unwrap_or_else(|e| fail(&e.to_string()));
    if let Some(from) = average_from {
        average_snapshots(&snapshots, from, every, steps, config, &val, side, &out);
    }
    println!(
        "wrote {}/generator.bpk (+ generator.json), best.bpk (best validation PSNR, {best:.2} dB; best.json), \
         samples_STEP.png and losses.png; validation curve {curve:?}",
        out.display()
    );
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
) {
    let device = Device::flex();
    let at: Vec<usize> = (1..=steps)
        .filter(|s| every > 0 && (s % every == 0 || *s == steps) && *s >= from)
        .collect();
    let generators: Vec<Generator> = at
        .iter()
        .map(|s| {
            GeneratorConfig::load(&dir.join(format!("g_{s}")), &device)
                .map(|(_, g)| g)
                .unwrap_or_else(|e| fail(&format!("snapshot of step {s}: {e}")))
        })
        .collect();
    let Some(averaged) = average(&generators) else {
        println!("no validation snapshots from step {from} on: nothing averaged");
        return;
    };
    let (p, s, _) = validate(&averaged, val, side);
    println!(
        "averaged {} snapshots (steps {at:?}): validation PSNR {p:.2} dB, SSIM {s:.3}",
        generators.len()
    );
    config
        .save(&averaged, &out.join("averaged"))
        .unwrap_or_else(|e| fail(&e.to_string()));
}
