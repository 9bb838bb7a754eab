//! Training the back-texture GAN: a few steps on a small **synthetic** data set, with burn's Flex CPU backend,
//! then the trained generator's first prediction. The shipped weights' recipe (8,000 steps, validation,
//! averaging, resumable checkpoints) is `manikin train-back` (`crates/cli`).
//!
//! ```text
//! cargo run --release --example train_back_gan
//! ```

use std::ops::ControlFlow;

use manikin::avatar::demo::synthetic_split;
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::module::Module;
use manikin::texgan::dataset::Split;
use manikin::texgan::gan::{predict_back, Backend, TrainConfig};
use manikin::texgan::train::{train, TrainOptions};

fn main() -> manikin::Result<()> {
    let model = builtin::model(&LoadOptions::default())?;
    // 64² pairs of the training split (garments of the test split are never among them).
    let data = synthetic_split(&model, 40, 64, Split::Train)?;
    let options = TrainOptions {
        steps: 20,
        batch: 4,
        seed: 1,
        checkpoint_every: 0, // no checkpoints, so nothing is resumed either
        dir: "out/train_back_gan".into(),
        depth: 6, // 2⁶ = 64 pixels
        width: 8,
        config: TrainConfig::default(),
        backend: Backend::Flex,
        vgg19: None,
    };
    let trainer = train(&data, &options, |step, losses, _| {
        println!("step {step:>2}: D {:.3}, G L1 {:.3}", losses.d, losses.l1);
        ControlFlow::Continue(())
    })?;
    let back = predict_back(&trainer.g.clone().valid(), &data[0].front, &data[0].mask)?;
    std::fs::create_dir_all("out").ok();
    manikin::io::image::write_png("out/train_back_gan.png", &back)?;
    println!("{} pairs, wrote out/train_back_gan.png", data.len());
    Ok(())
}
