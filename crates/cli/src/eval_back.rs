//! `manikin eval-back`: back-texture methods compared on a test split.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use manikin::avatar::demo::{photo_like_split, synthetic_split};
use manikin::io::{Rgba, RgbaImage};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::dataset::{limit_chroma, masked, mirrored, read_split, Sample, Split};
use manikin::texgan::gan::{
    predict_back, predict_back_averaged, shipped, Backend, Generator, GeneratorConfig, Kind,
    TrainConfig,
};
use manikin::texgan::metrics::{mse, psnr, ssim, vifp, Planes};
use manikin::texgan::train::{train_baseline, TrainOptions};

/// Evaluate back-texture methods (PSNR, SSIM, MSE, VIFp) on a test split.
///
/// Each method predicts the back view from the front view and its mask; the table
/// gives PSNR, SSIM, MSE (0–255) and VIFp (sewar's per-channel convention), mean ± standard deviation over the
/// test split (garments unseen in training).
///
/// Methods: the front copied as the back, the front mirrored, the mean training back (masked to the
/// silhouette), and the conditional GAN (the shipped weights, or `--generator DIR/generator` from `train-back`).
/// `--train-baselines STEPS` also trains an autoencoder and a VAE of the same encoder and decoder (no skips) in
/// the same run. Without `--dataset`, a synthetic data set of `--count` bodies at the
/// generator's size (128² for the shipped one) is generated in memory.
#[derive(clap::Args)]
pub struct Args {
    /// A data-set folder (`{train,val,test}/{front,back,mask}/*.png`).
    #[arg(long)]
    dataset: Option<PathBuf>,
    /// Write the table as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
    /// A generator written by `train-back` (path without extension); default: the shipped weights.
    #[arg(long)]
    generator: Option<PathBuf>,
    /// Synthetic bodies to render without `--dataset`.
    #[arg(long, default_value_t = 1000)]
    count: u32,
    /// Train the autoencoder and VAE baselines for this many steps (0: leave them out).
    #[arg(long = "train-baselines", default_value_t = 0)]
    baseline_steps: usize,
    /// Make the synthetic pairs look like photos (light, white balance, blur, noise, JPEG, a mask over a
    /// cluttered background, an arm across the torso in one pair in three; `texgan::perturb`).
    #[arg(long = "photo-like")]
    photo_like: bool,
    /// The picture of predictions to write.
    #[arg(long, default_value = "out/back_texture_eval.png")]
    picture: PathBuf,
}

pub fn run(args: Args) -> Result<()> {
    let Args {
        dataset,
        json,
        generator,
        count,
        baseline_steps,
        photo_like,
        picture,
    } = args;
    let device = Device::flex();
    let g = match &generator {
        Some(path) => GeneratorConfig::load(path, &device)?.1,
        None => shipped(&device)?,
    };
    // Everything at the generator's own size: the synthetic pairs, the baselines, the picture.
    let side = g.side();
    let (train, test) = match &dataset {
        Some(dir) => (
            read_split(dir, Split::Train)?,
            read_split(dir, Split::Test)?,
        ),
        None => generate(count, side, photo_like)?,
    };
    if train.is_empty() || test.is_empty() {
        bail!("the data set needs train and test samples");
    }
    if let Some(s) = train.iter().chain(&test).find(|s| s.front.width() != side) {
        bail!(
            "pair {} is {}², the generator takes {side}²",
            s.name,
            s.front.width()
        );
    }
    println!(
        "{} training and {} test pairs (synthetic unless --dataset is given{}).",
        train.len(),
        test.len(),
        if photo_like { "; photo-like" } else { "" }
    );
    let mean = mean_back(&train);
    // The autoencoder baselines: the generator's encoder and decoder without skips, trained here on the
    // training split with the GAN's optimiser, batches and seed (L1, + KL for the VAE).
    let baselines: Vec<(&str, Generator)> = if baseline_steps > 0 {
        [
            ("autoencoder", Kind::Autoencoder),
            ("VAE", Kind::Variational),
        ]
        .into_iter()
        .map(|(name, kind)| {
            let options = TrainOptions {
                steps: baseline_steps,
                batch: 4,
                seed: 1,
                checkpoint_every: 0,
                dir: PathBuf::new(),
                depth: side.ilog2() as usize,
                width: 16,
                config: TrainConfig::default(),
                backend: Backend::Flex,
                vgg19: None,
            };
            let t = std::time::Instant::now();
            let g = train_baseline(&train, kind, &options, |step, l1| {
                if (step + 1) % 250 == 0 {
                    println!("  {name}: step {} L1 {l1:.3}", step + 1);
                }
            })?;
            println!(
                "trained the {name} for {baseline_steps} steps in {:.0} s",
                t.elapsed().as_secs_f64()
            );
            Ok((name, g))
        })
        .collect::<Result<_>>()?
    } else {
        Vec::new()
    };
    type Predictor<'a> = Box<dyn Fn(&Sample) -> Result<RgbaImage> + 'a>;
    let mut methods: Vec<(&str, Predictor)> = vec![
        ("copy front", Box::new(|s: &Sample| Ok(s.front.clone()))),
        (
            "mirrored front",
            Box::new(|s: &Sample| Ok(masked(&mirrored(&s.front), &mirrored(&s.mask)))),
        ),
        (
            "mean training back",
            Box::new(|s: &Sample| Ok(masked(&mean, &mirrored(&s.mask)))),
        ),
        (
            "GAN (ours)",
            Box::new(|s: &Sample| Ok(predict_back(&g, &s.front, &s.mask)?)),
        ),
        (
            "GAN, five shifts averaged",
            Box::new(|s: &Sample| Ok(predict_back_averaged(&g, &s.front, &s.mask)?)),
        ),
        // As the pipeline uses it: five shifts averaged, no more colourful than the front.
        (
            "GAN, averaged, front's colours",
            Box::new(|s: &Sample| {
                Ok(limit_chroma(
                    &predict_back_averaged(&g, &s.front, &s.mask)?,
                    &s.front,
                    &s.mask,
                ))
            }),
        ),
    ];
    for (name, g) in &baselines {
        methods.insert(
            methods.len() - 3,
            (
                name,
                Box::new(move |s: &Sample| Ok(predict_back(g, &s.front, &s.mask)?)),
            ),
        );
    }
    let mut rows = Vec::new();
    let mut grid = RgbaImage::new(side * (methods.len() as u32 + 2), side * 4);
    // The metrics' limits: same shapes; SSIM's 11 × 11 window, VIFp's four scales need 41 × 41.
    let undefined = |metric: &str| {
        format!("{metric} is not defined for {side}² images (SSIM needs 11², VIFp 41²)")
    };
    let progress = crate::output::bar((methods.len() * test.len()) as u64);
    for (name, predict) in &methods {
        progress.set_message(*name);
        let mut values: [Vec<f64>; 4] = Default::default();
        for (k, s) in test.iter().enumerate() {
            progress.inc(1);
            let pred = predict(s)?;
            let (truth, guess) = (Planes::rgb(&s.back), Planes::rgb(&pred));
            values[0].push(psnr(&truth, &guess).context(undefined("PSNR"))?);
            values[1].push(ssim(&truth, &guess).context(undefined("SSIM"))?);
            values[2].push(mse(&truth, &guess).context(undefined("MSE"))?);
            values[3].push(vifp(&truth, &guess).context(undefined("VIFp"))?);
            if k < 4 {
                let (x, y) = (i64::from(side), k as i64 * i64::from(side));
                let col = 2 + rows.len() as u32;
                image::imageops::overlay(&mut grid, &pred, i64::from(col) * x, y);
                image::imageops::overlay(&mut grid, &s.front, 0, y);
                image::imageops::overlay(&mut grid, &s.back, x, y);
            }
        }
        rows.push(Row {
            method: name,
            values,
        });
    }
    progress.finish_and_clear();
    println!("\n| method | PSNR (dB) | SSIM | MSE | VIFp |\n|---|---|---|---|---|");
    for r in &rows {
        let f = |i: usize, d: usize| {
            let (m, s) = mean_std(&r.values[i]);
            format!("{m:.d$} ± {s:.d$}")
        };
        println!(
            "| {} | {} | {} | {} | {} |",
            r.method,
            f(0, 2),
            f(1, 3),
            f(2, 1),
            f(3, 3)
        );
    }
    crate::output::write_png(&picture, &grid)?;
    println!(
        "\nwrote {} (columns: front, true back, then each method; 4 test pairs)",
        picture.display()
    );
    if let Some(path) = json {
        let table: Vec<serde_json::Value> = rows
            .iter()
            .map(|r| {
                let ms = |i: usize| {
                    let (m, s) = mean_std(&r.values[i]);
                    serde_json::json!({ "mean": m, "std": s })
                };
                serde_json::json!({ "method": r.method, "psnr_db": ms(0), "ssim": ms(1), "mse": ms(2), "vifp": ms(3) })
            })
            .collect();
        let doc = serde_json::json!({ "test_pairs": test.len(), "train_pairs": train.len(), "synthetic": dataset.is_none(), "photo_like": photo_like, "methods": table });
        crate::output::write_json(&path, &doc)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn generate(count: u32, size: u32, photo_like: bool) -> Result<(Vec<Sample>, Vec<Sample>)> {
    let model = builtin::model(&LoadOptions::default())?;
    let split = |which| {
        if photo_like {
            photo_like_split(&model, count, size, which)
        } else {
            synthetic_split(&model, count, size, which)
        }
    };
    Ok((split(Split::Train)?, split(Split::Test)?))
}

fn mean_back(train: &[Sample]) -> RgbaImage {
    let (w, h) = train[0].back.dimensions();
    let mut acc = vec![[0.0f64; 3]; (w * h) as usize];
    for s in train {
        for (a, p) in acc.iter_mut().zip(s.back.pixels()) {
            for (x, &v) in a.iter_mut().zip(&p.0[..3]) {
                *x += f64::from(v);
            }
        }
    }
    let n = train.len() as f64;
    let mut out = RgbaImage::new(w, h);
    for (i, a) in acc.iter().enumerate() {
        out.put_pixel(
            i as u32 % w,
            i as u32 / w,
            Rgba([(a[0] / n) as u8, (a[1] / n) as u8, (a[2] / n) as u8, 255]),
        );
    }
    out
}

struct Row {
    method: &'static str,
    values: [Vec<f64>; 4],
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (
        m,
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt(),
    )
}
