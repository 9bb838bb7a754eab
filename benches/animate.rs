//! Criterion benchmarks of manikin-animate (BENCHMARKS.md): retargeting frames per second from a 22-joint
//! source, and fitting / compressing a 1,000-frame 55-joint SMPL-X clip.
//!
//! `cargo bench --bench animate`

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use glam::{DQuat, DVec3};
use manikin::animate::library::{self, Action, Variation};
use manikin::animate::{Clip, CurveFit, MotionCurves, Retarget, Skeleton};

/// A 22-joint source with CMU/MotionBuilder names (synthetic, T-pose rest, metres).
fn source() -> Skeleton {
    let joints: [(&str, Option<usize>, [f64; 3]); 22] = [
        ("Hips", None, [0.0, 0.95, 0.0]),
        ("LeftUpLeg", Some(0), [0.09, -0.07, 0.0]),
        ("LeftLeg", Some(1), [0.0, -0.42, 0.0]),
        ("LeftFoot", Some(2), [0.0, -0.41, 0.0]),
        ("LeftToeBase", Some(3), [0.0, -0.05, 0.12]),
        ("RightUpLeg", Some(0), [-0.09, -0.07, 0.0]),
        ("RightLeg", Some(5), [0.0, -0.42, 0.0]),
        ("RightFoot", Some(6), [0.0, -0.41, 0.0]),
        ("RightToeBase", Some(7), [0.0, -0.05, 0.12]),
        ("LowerBack", Some(0), [0.0, 0.12, 0.0]),
        ("Spine", Some(9), [0.0, 0.13, 0.0]),
        ("Spine1", Some(10), [0.0, 0.12, 0.0]),
        ("Neck", Some(11), [0.0, 0.17, 0.0]),
        ("Head", Some(12), [0.0, 0.09, 0.0]),
        ("LeftShoulder", Some(11), [0.07, 0.1, 0.0]),
        ("LeftArm", Some(14), [0.11, 0.0, 0.0]),
        ("LeftForeArm", Some(15), [0.27, 0.0, 0.0]),
        ("LeftHand", Some(16), [0.25, 0.0, 0.0]),
        ("RightShoulder", Some(11), [-0.07, 0.1, 0.0]),
        ("RightArm", Some(18), [-0.11, 0.0, 0.0]),
        ("RightForeArm", Some(19), [-0.27, 0.0, 0.0]),
        ("RightHand", Some(20), [-0.25, 0.0, 0.0]),
    ];
    Skeleton::new(
        joints.iter().map(|j| j.0.to_string()).collect(),
        joints.iter().map(|j| j.1).collect(),
        joints.iter().map(|j| DVec3::from(j.2)).collect(),
    )
    .unwrap()
}

fn motion(s: &Skeleton, frames: usize) -> Clip {
    let mut rotations = Vec::with_capacity(frames * s.len());
    let mut root = Vec::with_capacity(frames);
    for f in 0..frames {
        let t = f as f64 / 30.0;
        for j in 0..s.len() {
            let k = j as f64;
            rotations.push(DQuat::from_scaled_axis(
                DVec3::new((t + k).sin(), (0.7 * t + k).cos(), (1.3 * t).sin()) * 0.3,
            ));
        }
        root.push(DVec3::new(0.0, 0.95, 0.5 * t));
    }
    Clip::new(30.0, s.len(), rotations, root).unwrap()
}

fn bench(c: &mut Criterion) {
    let model = manikin::smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let src = source();
    let clip = motion(&src, 1000);
    let retarget = Retarget::new(&src, &target, None).unwrap();
    let mut g = c.benchmark_group("animate");
    g.sample_size(20);
    g.throughput(Throughput::Elements(1000));
    g.bench_function("retarget_1000_frames_22_joints", |b| {
        b.iter(|| retarget.apply(black_box(&src), black_box(&clip)).unwrap())
    });

    // 1,000 frames of SMPL-X motion: the library's walk, looped and resampled to 33.3 s, retargeted.
    let rec = library::record(Action::Walk, Variation::default()).unwrap();
    let long = MotionCurves::fit_loop(&rec.clip, CurveFit::ControlPoints(30))
        .unwrap()
        .resample(30.0, Some(999.0 / 30.0))
        .unwrap();
    let r = Retarget::new(&rec.skeleton, &target, None).unwrap();
    let smplx_clip = r.apply(&rec.skeleton, &long).unwrap();
    assert_eq!((smplx_clip.frames(), smplx_clip.joints), (1000, 55));
    g.throughput(Throughput::Elements(1));
    g.bench_function("compress_1000_frames_55_joints_0.5deg", |b| {
        b.iter(|| MotionCurves::compress(black_box(&smplx_clip), 0.5, 1e-3).unwrap())
    });
    g.bench_function("smooth_fit_1000_frames_55_joints", |b| {
        b.iter(|| {
            MotionCurves::fit(black_box(&smplx_clip), CurveFit::Smooth { noise_deg: 1.0 }).unwrap()
        })
    });
    g.bench_function("fit_40_control_points_1000_frames_55_joints", |b| {
        b.iter(|| MotionCurves::fit(black_box(&smplx_clip), CurveFit::ControlPoints(40)).unwrap())
    });
    g.finish();
    let comp = MotionCurves::compress(&smplx_clip, 0.5, 1e-3).unwrap();
    println!(
        "compression at 0.5°/1 mm: {} → {} keys (CR {:.1} %), max error {:.3}°",
        comp.keys_before,
        comp.keys_after,
        100.0 * comp.compression_rate(),
        comp.max_error_deg
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
