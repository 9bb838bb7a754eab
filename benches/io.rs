//! Criterion benchmarks of manikin-io (BENCHMARKS.md): writing an SMPL-X-sized animated GLB.
//!
//! `cargo bench --bench io`

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use manikin::io::gltf::{glb_bytes, read_glb};

#[path = "../crates/io/examples/client_models/models.rs"]
#[allow(dead_code)]
mod models;

fn glb(c: &mut Criterion) {
    // 55 joints, 10,476 vertices, 20 morph targets, 1,000 frames (synthetic).
    let model = models::stress();
    let bytes = glb_bytes(&model).unwrap();
    let mut g = c.benchmark_group("glb_55j_10k_verts_1000_frames_20_morphs");
    g.sample_size(20);
    g.bench_function("write", |b| {
        b.iter(|| glb_bytes(black_box(&model)).unwrap())
    });
    g.bench_function("read", |b| b.iter(|| read_glb(black_box(&bytes)).unwrap()));
    g.finish();
}

criterion_group!(benches, glb);
criterion_main!(benches);
