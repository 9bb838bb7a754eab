//! The back-texture GAN on a few **synthetic** test pairs (garments never seen in training): the shipped
//! generator predicts each back from its front and mask (the mean of its predictions for the front moved by a
//! pixel each way, as the pipeline does), scored against the true back and the mirrored front.
//!
//! ```text
//! cargo run --release --example back_texture_eval
//! ```
//! The `manikin eval-back` command (`crates/cli`) runs the full table (every baseline, four metrics).

use manikin::avatar::demo::synthetic_pair;
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::dataset::{masked, mirrored, Split};
use manikin::texgan::gan::{predict_back_averaged, shipped};
use manikin::texgan::metrics::{psnr, ssim, Planes};

fn main() -> manikin::Result<()> {
    let model = builtin::model(&LoadOptions::default())?;
    let generator = shipped(&Device::flex())?;
    let test = (0..200u32)
        .map(|i| synthetic_pair(&model, i, generator.side()))
        .filter(|p| p.as_ref().map_or(true, |p| p.split == Split::Test))
        .take(8);
    println!("| pair | GAN PSNR (dB) | GAN SSIM | mirrored front PSNR (dB) |\n|---|---|---|---|");
    let score = |f: fn(&Planes, &Planes) -> Option<f64>, a: &Planes, b: &Planes| {
        f(a, b).unwrap_or(f64::NAN)
    };
    for pair in test {
        let pair = pair?;
        let p = &pair.pair;
        let back = predict_back_averaged(&generator, &p.front, &p.mask)?;
        let mirror = masked(&mirrored(&p.front), &mirrored(&p.mask));
        let (truth, gan, mirror) = (
            Planes::rgb(&p.back),
            Planes::rgb(&back),
            Planes::rgb(&mirror),
        );
        println!(
            "| {} | {:.2} | {:.3} | {:.2} |",
            pair.name,
            score(psnr, &truth, &gan),
            score(ssim, &truth, &gan),
            score(psnr, &truth, &mirror)
        );
    }
    Ok(())
}
