//! Criterion benchmarks of manikin-vision (BENCHMARKS.md): the photo front end on real photos.
//!
//! `cargo bench --bench vision`

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use manikin::vision::Vision;

fn photo(name: &str) -> manikin::io::RgbaImage {
    manikin::io::image::read_rgba8(format!("crates/vision/tests/photos/{name}")).unwrap()
}

fn front_end(c: &mut Criterion) {
    let vision = Vision::new().unwrap();
    let mut g = c.benchmark_group("vision");
    g.sample_size(10);
    g.bench_function("load_networks", |b| b.iter(|| Vision::new().unwrap()));
    for name in ["basketball1.png", "astronaut.jpg"] {
        let img = photo(name);
        // The detector alone (one window for these photos), then everything: two pose passes, mask, hands,
        // face, and the round that finds nobody else.
        g.bench_function(format!("detect/{name}"), |b| {
            b.iter(|| vision.detect(black_box(&img)).unwrap())
        });
        g.bench_function(format!("people/{name}"), |b| {
            b.iter(|| vision.people(black_box(&img)).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, front_end);
criterion_main!(benches);
