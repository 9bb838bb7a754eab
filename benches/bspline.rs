//! Criterion benchmarks of manikin-bspline on the workloads of the scipy baseline (BENCHMARKS.md).
//!
//! `cargo bench --bench bspline` (all), or e.g. `cargo bench --bench bspline -- curve_eval`.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use manikin::bspline::{
    fit_tolerance, interpolate, least_squares, Curve, Knots, LeastSquares, Parameterization,
    Surface, SurfaceFit, ToleranceFit,
};
use manikin::rng::SplitMix64;

fn random_walk_curve(n: usize) -> Curve<3> {
    let mut rng = SplitMix64::new(1);
    let mut acc = [0.0; 3];
    let ctrl = (0..n)
        .map(|_| {
            for a in &mut acc {
                *a += 0.01 * rng.normal();
            }
            acc
        })
        .collect();
    Curve::new(Knots::clamped_uniform(n, 3).unwrap(), ctrl).unwrap()
}

fn bezier_samples(m: usize, sigma: f64) -> Vec<[f64; 3]> {
    const P: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [0.25, 0.75, 0.25],
        [0.75, -0.25, 0.5],
        [1.0, 0.5, 0.0],
    ];
    let mut rng = SplitMix64::new(0);
    (0..m)
        .map(|i| {
            let t = i as f64 / (m - 1) as f64;
            let s = 1.0 - t;
            let b = [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t];
            std::array::from_fn(|k| {
                (0..4).map(|j| b[j] * P[j][k]).sum::<f64>() + sigma * rng.normal()
            })
        })
        .collect()
}

/// The baseline's "half torso" patch on a `rows × cols` grid.
fn torso_grid(rows: usize, cols: usize) -> Vec<[f64; 3]> {
    (0..rows)
        .flat_map(|k| {
            (0..cols).map(move |l| {
                let th = std::f64::consts::PI * k as f64 / (rows - 1) as f64;
                let v = l as f64 / (cols - 1) as f64;
                let r = 0.15 + 0.03 * (std::f64::consts::TAU * v).sin() + 0.01 * (3.0 * th).cos();
                [
                    r * th.cos() * (1.0 + 0.3 * v),
                    0.7 * r * th.sin(),
                    0.6 * v + 0.02 * (4.0 * th).sin() * v,
                ]
            })
        })
        .collect()
}

fn curve_evaluation(c: &mut Criterion) {
    let curve = random_walk_curve(1000);
    let sorted: Vec<f64> = (0..1_000_000).map(|i| i as f64 / 999_999.0).collect();
    let mut rng = SplitMix64::new(3);
    let unsorted: Vec<f64> = (0..1_000_000).map(|_| rng.next_f64()).collect();
    let mut out = vec![[0.0; 3]; sorted.len()];
    let mut g = c.benchmark_group("curve_eval_1e6");
    g.throughput(Throughput::Elements(sorted.len() as u64));
    g.sample_size(20);
    g.bench_function("sorted", |b| {
        b.iter(|| curve.points_into(black_box(&sorted), &mut out))
    });
    g.bench_function("unsorted", |b| {
        b.iter(|| curve.points_into(black_box(&unsorted), &mut out))
    });
    g.bench_function("sorted_rayon", |b| {
        b.iter(|| curve.par_points_into(black_box(&sorted), &mut out))
    });
    g.finish();
}

fn curve_fitting(c: &mut Criterion) {
    let noisy = bezier_samples(10_000, 1e-3);
    let clean = bezier_samples(10_000, 0.0);
    let mut g = c.benchmark_group("curve_fit_10k");
    g.bench_function("least_squares_100_ctrl", |b| {
        b.iter(|| least_squares(black_box(&noisy), &LeastSquares::new(100)).unwrap())
    });
    g.bench_function("interpolate", |b| {
        b.iter(|| interpolate(black_box(&clean), 3, Parameterization::ChordLength).unwrap())
    });
    g.finish();

    let mut g = c.benchmark_group("bez3_1000_tolerance_1e-3");
    for (name, sigma) in [("clean", 0.0), ("noisy", 1e-4)] {
        let pts = bezier_samples(1000, sigma);
        g.bench_with_input(BenchmarkId::from_parameter(name), &pts, |b, pts| {
            b.iter(|| fit_tolerance(black_box(pts), &ToleranceFit::new(1e-3)).unwrap())
        });
    }
    g.finish();

    let ring: Vec<[f64; 3]> = (0..2000)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 2000.0;
            let r = 1.0 + 0.05 * (3.0 * a).cos() + 0.02 * (5.0 * a).sin();
            [
                0.16 * r * a.cos(),
                0.11 * r * a.sin(),
                0.01 * (2.0 * a).sin(),
            ]
        })
        .collect();
    c.bench_function("closed_ring_2000_tolerance_1e-4", |b| {
        b.iter(|| fit_tolerance(black_box(&ring), &ToleranceFit::new(1e-4).closed(true)).unwrap())
    });
}

fn surfaces(c: &mut Criterion) {
    let mut rng = SplitMix64::new(5);
    let net: Vec<[f64; 3]> = torso_grid(50, 50)
        .into_iter()
        .map(|p| std::array::from_fn(|k| p[k] + 1e-3 * rng.normal()))
        .collect();
    let surface = Surface::new(
        Knots::clamped_uniform(50, 3).unwrap(),
        Knots::clamped_uniform(50, 3).unwrap(),
        net,
    )
    .unwrap();
    let axis: Vec<f64> = (0..1000).map(|i| i as f64 / 999.0).collect();
    let mut g = c.benchmark_group("surface_eval_1000x1000");
    g.throughput(Throughput::Elements(1_000_000));
    g.sample_size(20);
    let mut out = vec![[0.0; 3]; axis.len() * axis.len()];
    g.bench_function("grid", |b| {
        b.iter(|| surface.grid_into(black_box(&axis), black_box(&axis), &mut out))
    });
    g.bench_function("grid_with_allocation", |b| {
        b.iter(|| surface.grid(black_box(&axis), black_box(&axis)))
    });
    g.bench_function("grid_rayon", |b| {
        b.iter(|| surface.par_grid_into(black_box(&axis), black_box(&axis), &mut out))
    });
    g.finish();

    let dense = torso_grid(200, 200);
    let grid100 = torso_grid(100, 100);
    let mut g = c.benchmark_group("surface_fit");
    g.bench_function("least_squares_200x200_to_30x30", |b| {
        let opts = SurfaceFit {
            control_points: Some((30, 30)),
            ..Default::default()
        };
        b.iter(|| Surface::fit_grid(black_box(&dense), 200, 200, &opts).unwrap())
    });
    g.bench_function("interpolate_100x100", |b| {
        b.iter(|| Surface::fit_grid(black_box(&grid100), 100, 100, &SurfaceFit::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, curve_evaluation, curve_fitting, surfaces);
criterion_main!(benches);
