//! Criterion benchmarks of manikin-smplx (BENCHMARKS.md): the forward pass at batch 1 and 64 on a real-size
//! random model (V = 10,475, 400 shape and 486 pose directions, sparse weights and regressor like the official
//! file) and on the built-in body, next to the floor for batch 1: streaming `posedirs` once from memory; and
//! the real-size model on one thread with every instruction set this CPU runs (`LoadOptions::simd`), side by
//! side.
//!
//! `cargo bench --bench smplx`

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use manikin::io::npz::{Array, Data, Npz};
use manikin::smplx::{builtin, joints::PARENTS, LoadOptions, Model, Params, Simd};

/// A random model with the official file's sizes and sparsity (synthetic; timing only), its products run with
/// `simd`.
fn real_size_model(simd: Simd) -> Model {
    let (v, f, j) = (10_475usize, 20_908usize, 55usize);
    let mut rng = manikin::rng::SplitMix64::new(0x1234_5678_9abc_def0);
    let mut rnd = move || rng.next_f64();
    let mut npz = Npz::default();
    let floats = |n: usize, s: f64, r: &mut dyn FnMut() -> f64| {
        (0..n).map(|_| ((r() - 0.5) * s) as f32).collect::<Vec<_>>()
    };
    npz.insert(
        "v_template",
        Array::f32(&[v, 3], floats(v * 3, 1.0, &mut rnd)).unwrap(),
    );
    let faces: Vec<u32> = (0..f * 3).map(|_| (rnd() * v as f64) as u32).collect();
    npz.insert("f", Array::new(&[f, 3], Data::U32(faces)).unwrap());
    npz.insert(
        "shapedirs",
        Array::f32(&[v, 3, 400], floats(v * 3 * 400, 0.01, &mut rnd)).unwrap(),
    );
    npz.insert(
        "posedirs",
        Array::f32(&[v, 3, 486], floats(v * 3 * 486, 0.01, &mut rnd)).unwrap(),
    );
    let mut jr = vec![0.0f32; j * v];
    for row in jr.chunks_mut(v) {
        for _ in 0..20 {
            row[(rnd() * v as f64) as usize] = 0.05;
        }
    }
    npz.insert("J_regressor", Array::f32(&[j, v], jr).unwrap());
    let mut w = vec![0.0f32; v * j];
    for row in w.chunks_mut(j) {
        for _ in 0..4 {
            row[(rnd() * j as f64) as usize] += 0.25;
        }
    }
    npz.insert("weights", Array::f32(&[v, j], w).unwrap());
    let mut kin: Vec<i64> = vec![-1];
    kin.extend(PARENTS[1..].iter().map(|p| i64::from(p.unwrap())));
    kin.extend(0..j as i64);
    npz.insert("kintree_table", Array::i64(&[2, j], kin).unwrap());
    for s in ["l", "r"] {
        let eye: Vec<f32> = (0..45 * 45)
            .map(|i| if i % 46 == 0 { 1.0 } else { 0.0 })
            .collect();
        npz.insert(
            format!("hands_components{s}"),
            Array::f32(&[45, 45], eye).unwrap(),
        );
        npz.insert(
            format!("hands_mean{s}"),
            Array::f32(&[45], vec![0.1; 45]).unwrap(),
        );
    }
    npz.insert(
        "lmk_faces_idx",
        Array::i64(&[51], (0..51).collect()).unwrap(),
    );
    npz.insert(
        "lmk_bary_coords",
        Array::f32(&[51, 3], vec![1.0 / 3.0; 153]).unwrap(),
    );
    Model::from_npz(
        &npz,
        &LoadOptions {
            simd,
            ..LoadOptions::axis_angle_hands()
        },
    )
    .unwrap()
}

fn random_params(n: usize) -> Vec<Params> {
    (0..n)
        .map(|i| {
            let s = |k: usize| ((i * 7919 + k * 104_729) % 1000) as f32 / 1000.0 - 0.5;
            Params {
                betas: (0..10).map(s).collect(),
                expression: (0..10).map(|k| s(k + 10)).collect(),
                global_orient: [s(20), s(21), s(22)],
                body_pose: (0..63).map(|k| 0.6 * s(k + 30)).collect(),
                left_hand_pose: (0..45).map(|k| 0.6 * s(k + 100)).collect(),
                right_hand_pose: (0..45).map(|k| 0.6 * s(k + 150)).collect(),
                ..Default::default()
            }
        })
        .collect()
}

fn forward(c: &mut Criterion) {
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for (name, model) in [
        ("real_size_random", real_size_model(Simd::Auto)),
        (
            "builtin",
            builtin::model(&LoadOptions::axis_angle_hands()).unwrap(),
        ),
    ] {
        let mut g = c.benchmark_group(format!("smplx_forward/{name}"));
        g.sample_size(20);
        let p1 = random_params(1);
        g.throughput(Throughput::Elements(1));
        g.bench_function("batch1_1thread", |b| {
            b.iter(|| one_thread.install(|| model.forward(black_box(&p1[0])).unwrap()))
        });
        g.bench_function("batch1", |b| {
            b.iter(|| model.forward(black_box(&p1[0])).unwrap())
        });
        let p64 = random_params(64);
        g.throughput(Throughput::Elements(64));
        g.bench_function("batch64_1thread", |b| {
            b.iter(|| one_thread.install(|| model.forward_batch(black_box(&p64)).unwrap()))
        });
        g.bench_function("batch64", |b| {
            b.iter(|| model.forward_batch(black_box(&p64)).unwrap())
        });
        g.finish();
    }
    // Every instruction set side by side, one thread.
    let mut g = c.benchmark_group("smplx_forward/real_size_random_by_simd");
    g.sample_size(20);
    let (p1, p64) = (random_params(1), random_params(64));
    for simd in Simd::available() {
        let model = real_size_model(simd);
        g.throughput(Throughput::Elements(1));
        g.bench_function(format!("{simd}/batch1_1thread"), |b| {
            b.iter(|| one_thread.install(|| model.forward(black_box(&p1[0])).unwrap()))
        });
        g.throughput(Throughput::Elements(64));
        g.bench_function(format!("{simd}/batch64_1thread"), |b| {
            b.iter(|| one_thread.install(|| model.forward_batch(black_box(&p64)).unwrap()))
        });
    }
    g.finish();
    // The same product (64 bodies' 506 coefficients by the 31,425 × 506 directions, 2 GFLOP) with the `gemm`
    // crate (run-time dispatch to AVX2/AVX-512/NEON), column-major as its kernel prefers; our forward pass does
    // this product and everything else (skinning, joints).
    let (m, k, n) = (31_425usize, 506usize, 64usize);
    let lhs: Vec<f32> = (0..m * k).map(|i| (i % 97) as f32 * 1e-3).collect();
    let rhs: Vec<f32> = (0..k * n).map(|i| (i % 89) as f32 * 1e-2).collect();
    let mut dst = vec![0.0f32; m * n];
    let mut g = c.benchmark_group("smplx_forward/gemm_crate");
    g.sample_size(20);
    g.throughput(Throughput::Elements(64));
    // One thread, beside `real_size_random/batch64_1thread` (our whole pass).
    g.bench_function("product_only_batch64_1thread", |b| {
        b.iter(|| {
            // SAFETY: the three buffers are m × n, m × k and k × n, column-major, and do not overlap.
            unsafe {
                gemm::gemm(
                    m,
                    n,
                    k,
                    dst.as_mut_ptr(),
                    m as isize,
                    1,
                    false,
                    lhs.as_ptr(),
                    m as isize,
                    1,
                    rhs.as_ptr(),
                    k as isize,
                    1,
                    0.0,
                    1.0,
                    false,
                    false,
                    false,
                    gemm::Parallelism::None,
                )
            };
            black_box(&dst);
        })
    });
    g.finish();
    // The floor for batch 1: read 10,475 × 3 × 486 f32 (61 MB) once, from 4 KiB pages and from 2 MiB pages
    // (as the model stores its directions).
    let n = 10_475 * 3 * 486;
    let stream = vec![1.0f32; n];
    let mut g = c.benchmark_group("smplx_forward/floor");
    g.sample_size(20);
    g.bench_function("stream_posedirs_61MB", |b| {
        b.iter(|| stream_sum(black_box(&stream)))
    });
    #[cfg(target_os = "linux")]
    {
        let huge = huge_page_ones(n);
        g.bench_function("stream_posedirs_61MB_huge_pages", |b| {
            b.iter(|| stream_sum(black_box(huge)))
        });
    }
    g.finish();
}

/// `n` ones in memory aligned to 2 MiB and marked for transparent huge pages before first touch (leaked).
#[cfg(target_os = "linux")]
fn huge_page_ones(n: usize) -> &'static [f32] {
    const HUGE: usize = 2 << 20;
    let layout = std::alloc::Layout::array::<f32>(n)
        .and_then(|l| l.align_to(HUGE))
        .unwrap();
    // SAFETY: a non-empty layout; the range advised and filled is the allocation.
    unsafe {
        let ptr = std::alloc::alloc(layout).cast::<f32>();
        assert!(!ptr.is_null());
        libc::madvise(ptr.cast(), layout.size(), libc::MADV_HUGEPAGE);
        for i in 0..n {
            ptr.add(i).write(1.0);
        }
        std::slice::from_raw_parts(ptr, n)
    }
}

/// Sum of all values with 32 independent partial sums, bound by memory bandwidth, not by the latency of the adds
/// (AVX2 when the CPU has it, like the forward pass's kernel).
fn stream_sum(v: &[f32]) -> f32 {
    #[inline(always)]
    fn sum(v: &[f32]) -> f32 {
        let mut acc = [0.0f32; 32];
        for c in v.chunks_exact(32) {
            for i in 0..32 {
                acc[i] += c[i];
            }
        }
        acc.iter().sum()
    }
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        unsafe fn sum_avx2(v: &[f32]) -> f32 {
            sum(v)
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above).
            return unsafe { sum_avx2(v) };
        }
    }
    sum(v)
}

criterion_group!(benches, forward);
criterion_main!(benches);
