//! Criterion benchmarks of the back-texture GAN (BENCHMARKS.md): inference of one image with the shipped 128²
//! generator and with a 256² one, a pipeline run, and one training step (G + D) at ngf 32, 128², batch 4.
//!
//! `RAYON_NUM_THREADS=1 cargo bench --bench texgan` (one core) or `cargo bench --bench texgan`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use manikin::avatar::demo::synthetic_pair;
use manikin::pipeline::{AvatarBuilder, Motion};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::gan::{
    predict_back, shipped, to_tensor, with_seed, Generator, TrainConfig, Trainer,
};

fn benches(c: &mut Criterion) {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let pair = |size| synthetic_pair(&model, 300, size).unwrap().pair;
    let device = Device::flex();
    let small = pair(128);
    let g = shipped(&device).unwrap();
    c.bench_function("predict_back 128² (shipped)", |b| {
        b.iter(|| predict_back(&g, black_box(&small.front), &small.mask).unwrap())
    });
    let large = pair(256);
    let g256 = with_seed(&device, 1, || Generator::new(8, 16, &device));
    c.bench_function("predict_back 256² (depth 8, width 16)", |b| {
        b.iter(|| predict_back(&g256, black_box(&large.front), &large.mask).unwrap())
    });
    let train_device = Device::flex().autodiff();
    let mut t = with_seed(&train_device, 1, || {
        Trainer::new(7, 32, TrainConfig::default(), &train_device)
    });
    let batch = |f: fn(&manikin::texgan::dataset::Pair) -> &manikin::io::RgbaImage, mask| {
        let imgs: Vec<&manikin::io::RgbaImage> = std::iter::repeat_n(f(&small), 4).collect();
        to_tensor(&imgs, mask, &train_device)
    };
    let (front, mask, back) = (
        batch(|p| &p.front, false),
        batch(|p| &p.mask, true),
        batch(|p| &p.back, false),
    );
    let mut group = c.benchmark_group("train");
    group.sample_size(10);
    group.bench_function("G+D step, ngf 32, 128², batch 4", |b| {
        b.iter(|| t.step(front.clone(), mask.clone(), back.clone(), 1.0))
    });
    group.bench_function("avatar pipeline, defaults, still", |b| {
        b.iter(|| {
            AvatarBuilder {
                motion: Motion::Still,
                ..Default::default()
            }
            .build(|_| {})
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(texgan, benches);
criterion_main!(texgan);
