//! Back-texture evaluation on the **synthetic** front/back data set: each method predicts the back view from
//! the front view and its mask; the table gives PSNR, SSIM, MSE (0–255) and VIFp (sewar's per-channel
//! convention), mean ± standard deviation over the test split (garments unseen in training).
//!
//! Methods: the non-learned baselines — the front copied as the back, the front mirrored (the back view is seen
//! from behind, so a mirrored front matches its silhouette), the mean training back (masked to the
//! silhouette) — and the conditional GAN (the shipped weights, or `--generator DIR/generator` from
//! `train_back_gan`). `--train-baselines STEPS` also trains an autoencoder and a VAE of the same encoder and
//! decoder (no skips) in the same run and adds their rows.
//!
//! ```text
//! cargo run --release --example back_texture_eval                     # table + out/back_texture_eval.png
//! cargo run --release --example back_texture_eval -- --dataset DIR --json out/back_texture_eval.json
//! ```
//! Without `--dataset`, a data set of `--count` bodies (1,000) at 128² is generated in memory (like
//! `make_texture_dataset`; 70 % train, 20 % test pairs, split by garment).

use std::path::PathBuf;
use std::process::exit;

use manikin::io::{Rgba, RgbaImage};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::dataset::{masked, read_split, Sample, Split};
use manikin::texgan::gan::{
    predict_back, shipped, Backend, Generator, GeneratorConfig, Kind, TrainConfig,
};
use manikin::texgan::metrics::{mse, psnr, ssim, vifp, Planes};
use manikin::texgan::train::{train_baseline, TrainOptions};
use manikin::texture::synthetic_split;

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn generate(count: u32, size: u32) -> (Vec<Sample>, Vec<Sample>) {
    let model = builtin::model(&LoadOptions::default()).unwrap_or_else(|e| fail(&e.to_string()));
    let split = |which| {
        synthetic_split(&model, count, size, which).unwrap_or_else(|e| fail(&e.to_string()))
    };
    (split(Split::Train), split(Split::Test))
}

fn mirrored(img: &RgbaImage) -> RgbaImage {
    image::imageops::flip_horizontal(img)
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

fn main() {
    let (mut dataset, mut json, mut generator) =
        (None::<PathBuf>, None::<PathBuf>, None::<PathBuf>);
    let mut baseline_steps = 0usize;
    let mut count = 1000u32;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--dataset" => dataset = Some(v().into()),
            "--json" => json = Some(v().into()),
            "--generator" => generator = Some(v().into()),
            "--count" => {
                count = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--count needs a number of bodies"))
            }
            "--train-baselines" => {
                baseline_steps = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--train-baselines needs a step count"))
            }
            other => fail(&format!("unknown argument {other}")),
        }
    }
    let (train, test) = match &dataset {
        Some(dir) => (
            read_split(dir, Split::Train).unwrap_or_else(|e| fail(&e.to_string())),
            read_split(dir, Split::Test).unwrap_or_else(|e| fail(&e.to_string())),
        ),
        None => generate(count, 128),
    };
    if train.is_empty() || test.is_empty() {
        fail("the data set needs train and test samples");
    }
    println!(
        "{} training and {} test pairs (synthetic unless --dataset is given).",
        train.len(),
        test.len()
    );
    let mean = mean_back(&train);
    let device = Device::flex();
    let g = match &generator {
        Some(path) => GeneratorConfig::load(path, &device).map(|(_, g)| g),
        None => shipped(&device),
    }
    .unwrap_or_else(|e| fail(&e.to_string()));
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
                depth: 7,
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
            })
            .unwrap_or_else(|e| fail(&e.to_string()));
            println!(
                "trained the {name} for {baseline_steps} steps in {:.0} s",
                t.elapsed().as_secs_f64()
            );
            (name, g)
        })
        .collect()
    } else {
        Vec::new()
    };
    type Predictor<'a> = Box<dyn Fn(&Sample) -> RgbaImage + 'a>;
    let mut methods: Vec<(&str, Predictor)> = vec![
        ("copy front", Box::new(|s: &Sample| s.front.clone())),
        (
            "mirrored front",
            Box::new(|s: &Sample| masked(&mirrored(&s.front), &mirrored(&s.mask))),
        ),
        (
            "mean training back",
            Box::new(|s: &Sample| masked(&mean, &mirrored(&s.mask))),
        ),
        (
            "GAN (ours)",
            Box::new(|s: &Sample| {
                predict_back(&g, &s.front, &s.mask).unwrap_or_else(|e| fail(&e.to_string()))
            }),
        ),
    ];
    for (name, g) in &baselines {
        methods.insert(
            methods.len() - 1,
            (
                name,
                Box::new(move |s: &Sample| {
                    predict_back(g, &s.front, &s.mask).unwrap_or_else(|e| fail(&e.to_string()))
                }),
            ),
        );
    }
    let mut rows = Vec::new();
    let mut grid = RgbaImage::new(128 * (methods.len() as u32 + 2), 128 * 4);
    for (name, predict) in &methods {
        let mut values: [Vec<f64>; 4] = Default::default();
        for (k, s) in test.iter().enumerate() {
            let pred = predict(s);
            let (truth, guess) = (Planes::rgb(&s.back), Planes::rgb(&pred));
            values[0].push(psnr(&truth, &guess).expect("same size"));
            values[1].push(ssim(&truth, &guess).expect("same size"));
            values[2].push(mse(&truth, &guess).expect("same size"));
            values[3].push(vifp(&truth, &guess).expect("same size"));
            if k < 4 && s.front.width() == 128 {
                let col = 2 + rows.len() as u32;
                image::imageops::overlay(&mut grid, &pred, i64::from(col * 128), k as i64 * 128);
                image::imageops::overlay(&mut grid, &s.front, 0, k as i64 * 128);
                image::imageops::overlay(&mut grid, &s.back, 128, k as i64 * 128);
            }
        }
        rows.push(Row {
            method: name,
            values,
        });
    }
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
    std::fs::create_dir_all("out").unwrap_or_else(|e| fail(&e.to_string()));
    manikin::io::image::write_png("out/back_texture_eval.png", &grid)
        .unwrap_or_else(|e| fail(&e.to_string()));
    println!("\nwrote out/back_texture_eval.png (columns: front, true back, then each method; 4 test pairs)");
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
        let doc = serde_json::json!({ "test_pairs": test.len(), "train_pairs": train.len(), "synthetic": dataset.is_none(), "methods": table });
        manikin::io::write_atomic(
            &path,
            serde_json::to_string_pretty(&doc).unwrap().as_bytes(),
        )
        .unwrap_or_else(|e| fail(&e.to_string()));
        println!("wrote {}", path.display());
    }
}
