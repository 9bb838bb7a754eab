//! Motion curves, the synthetic library, BVH round trips, glTF export read back, the UTKinect loader and the
//! classifier.

use glam::{DQuat, DVec3};
use manikin_animate::classify::{dtw, evaluate, features, Method, Sequence};
use manikin_animate::library::{self, Action, Variation};
use manikin_animate::{
    angle_between, blend, gltf_model, largest_step_deg, smooth, Clip, CurveFit, ExportFrame,
    ExportOptions, MotionCurves, RootMotion, Skeleton,
};

fn recording(action: Action, noise_m: f64) -> library::Recording {
    library::record(
        action,
        Variation {
            subject: 3,
            trial: 1,
            noise_m,
        },
    )
    .unwrap()
}

/// Largest angle between two clips' rotations over all frames and joints (degrees).
fn max_angle(a: &Clip, b: &Clip) -> f64 {
    a.rotations
        .iter()
        .zip(&b.rotations)
        .map(|(p, q)| angle_between(*p, *q).to_degrees())
        .fold(0.0, f64::max)
}

fn noisy(clip: &Clip, deg: f64, seed: u64) -> Clip {
    let mut rng = manikin_rng::SplitMix64::new(seed);
    let mut n = || rng.next_f64() - 0.5;
    let rotations = clip
        .rotations
        .iter()
        .map(|q| {
            (*q * DQuat::from_scaled_axis(DVec3::new(n(), n(), n()) * (deg.to_radians() * 3.4)))
                .normalize()
        })
        .collect();
    Clip::new(clip.fps, clip.joints, rotations, clip.root.clone()).unwrap()
}

#[test]
fn smoothing_removes_most_capture_noise() {
    let clean = recording(Action::Walk, 0.0).clip;
    // Uniform noise of ±3.4° per axis: σ = 2° per axis.
    let dirty = noisy(&clean, 2.0, 7);
    let smoothed = smooth(&dirty, 2.0).unwrap();
    let rms = |a: &Clip, b: &Clip| {
        (a.rotations
            .iter()
            .zip(&b.rotations)
            .map(|(p, q)| angle_between(*p, *q).powi(2))
            .sum::<f64>()
            / a.rotations.len() as f64)
            .sqrt()
            .to_degrees()
    };
    let (before, after) = (rms(&dirty, &clean), rms(&smoothed, &clean));
    assert!(after < 0.6 * before, "noise {before:.2}° → {after:.2}°");
}

#[test]
fn compression_keeps_every_joint_within_the_tolerance() {
    let clip = recording(Action::Throw, 0.0).clip;
    let c = MotionCurves::compress(&clip, 0.5, 1e-3).unwrap();
    assert!(
        c.max_error_deg <= 0.5 + 1e-9 && c.max_root_error_m <= 1e-3,
        "{} {}",
        c.max_error_deg,
        c.max_root_error_m
    );
    assert!(
        c.keys_after < c.keys_before / 2,
        "{} of {}",
        c.keys_after,
        c.keys_before
    );
    let back = c.curves.resample(clip.fps, Some(clip.duration())).unwrap();
    assert_eq!(back.frames(), clip.frames());
    assert!(max_angle(&back, &clip) <= 0.5 + 1e-6);
}

#[test]
fn resampling_time_warps_and_blends() {
    let clip = recording(Action::WaveHands, 0.0).clip;
    let curves = MotionCurves::fit(&clip, CurveFit::Interpolate).unwrap();
    // Interpolation passes through the frames; resampling at the same rate gives them back.
    let same = curves.resample(clip.fps, None).unwrap();
    assert!(max_angle(&same, &clip) < 1e-6);
    let slow = curves
        .warp(60.0, 2.0 * curves.duration, |t| t / 2.0)
        .unwrap();
    assert_eq!(slow.frames(), 4 * (clip.frames() - 1) + 1);
    assert!(angle_between(slow.frame(4)[9], clip.frame(1)[9]) < 1e-6);
    let other = recording(Action::ClapHands, 0.0).clip;
    let b0 = blend(&clip, &other, 0.0).unwrap();
    assert!(max_angle(&b0, &clip) < 1e-9);
    let half = blend(&clip, &other, 0.5).unwrap();
    let a_to_half = max_angle(&half, &clip);
    assert!(a_to_half > 1.0 && a_to_half < max_angle(&blend(&clip, &other, 1.0).unwrap(), &clip));
}

#[test]
fn a_looped_clip_has_no_seam() {
    let clip = recording(Action::Walk, 0.0).clip;
    let seam_before = largest_step_deg(&clip, true);
    let looped = MotionCurves::fit_loop(&clip, CurveFit::ControlPoints(24)).unwrap();
    let once = looped
        .resample(clip.fps, Some(looped.duration - 1.0 / clip.fps))
        .unwrap();
    let seam_after = largest_step_deg(&once, true);
    let inner = largest_step_deg(&once, false);
    assert!(
        seam_after <= 1.5 * inner + 0.1,
        "seam {seam_after:.2}° vs steps {inner:.2}° (before {seam_before:.2}°)"
    );
    // The root advances by one period's drift per loop.
    let (_, r0) = looped.sample(0.0);
    let (_, r1) = looped.sample(looped.duration);
    assert!((r1 - r0 - looped.drift).length() < 1e-9);
}

#[test]
fn keyframes_give_a_smooth_motion_through_the_keys() {
    let keys: Vec<(f64, Vec<DQuat>, DVec3)> = (0..5)
        .map(|k| {
            let t = k as f64 * 0.5;
            (
                t,
                vec![
                    DQuat::from_rotation_y(t),
                    DQuat::from_rotation_x(0.3 * (k % 2) as f64),
                ],
                DVec3::new(t, 0.9, 0.0),
            )
        })
        .collect();
    let m = MotionCurves::keyframes(&keys).unwrap();
    for (t, q, p) in &keys {
        let (r, root) = m.sample(*t);
        assert!(
            angle_between(r[0], q[0]) < 1e-9
                && angle_between(r[1], q[1]) < 1e-9
                && root.distance(*p) < 1e-9
        );
    }
    // C²: second differences of the sampled rotation vector stay bounded across the keys.
    let clip = m.resample(200.0, None).unwrap();
    let steps: Vec<f64> = (1..clip.frames())
        .map(|f| angle_between(clip.frame(f - 1)[1], clip.frame(f)[1]))
        .collect();
    let jerk = steps
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(jerk < 1e-3, "{jerk}");
    assert!(MotionCurves::keyframes(&keys[..1]).is_err());
}

#[test]
fn bvh_round_trip_reproduces_the_motion() {
    let rec = recording(Action::PickUp, 0.0);
    let text = rec.to_bvh().to_text();
    let bvh = manikin_io::bvh::Bvh::parse(&text).unwrap();
    let (skeleton, clip) = Clip::from_bvh(&bvh).unwrap();
    for f in [0, clip.frames() / 2, clip.frames() - 1] {
        for (a, b) in clip
            .positions(&skeleton, f)
            .iter()
            .zip(rec.clip.positions(&rec.skeleton, f))
        {
            assert!(a.distance(b) < 1e-4, "frame {f}: {a} vs {b}");
        }
    }
}

#[test]
fn exported_animation_reads_back_as_retargeted() {
    let model = manikin_smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let rec = recording(Action::Push, 0.0);
    let r = manikin_animate::Retarget::new(&rec.skeleton, &target, None).unwrap();
    let clip = r.apply(&rec.skeleton, &rec.clip).unwrap();
    let model_frame = ExportOptions {
        frame: ExportFrame::Model,
        ..Default::default()
    };
    let m = gltf_model(&model, &[], 10, Some(&clip), &model_frame).unwrap();
    let back = manikin_io::gltf::read_glb(&manikin_io::gltf::glb_bytes(&m).unwrap()).unwrap();
    assert_eq!(
        (
            back.skeleton.len(),
            back.morphs.len(),
            back.animations.len()
        ),
        (55, 10, 1)
    );
    for f in [0, 17, clip.frames() - 1] {
        let world = back.pose(&back.animations[0], (f as f64 / clip.fps) as f32);
        for (j, p) in clip.positions(&target, f).iter().enumerate() {
            assert!(
                world[j].w_axis.truncate().as_dvec3().distance(*p) < 1e-4,
                "joint {j} frame {f}"
            );
        }
    }
}

#[test]
fn characters_stand_on_the_ground_facing_forward() {
    let model = manikin_smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let rec = recording(Action::Walk, 0.0);
    let r = manikin_animate::Retarget::new(&rec.skeleton, &target, None).unwrap();
    let clip = r.apply(&rec.skeleton, &rec.clip).unwrap();
    let read = |options: &ExportOptions, clip: Option<&Clip>| {
        let m = gltf_model(&model, &[], 0, clip, options).unwrap();
        manikin_io::gltf::read_glb(&manikin_io::gltf::glb_bytes(&m).unwrap()).unwrap()
    };
    let lowest = |doc: &manikin_io::gltf::Document, t: f32| {
        doc.skinned_positions(doc.animations.first(), t)
            .iter()
            .map(|p| p.y)
            .fold(f32::INFINITY, f32::min)
    };
    let times: Vec<f32> = (0..clip.frames())
        .map(|f| (f as f64 / clip.fps) as f32)
        .collect();
    // The model frame keeps SMPL-X's origin: the feet are well below y = 0.
    let model_frame = ExportOptions {
        frame: ExportFrame::Model,
        ..Default::default()
    };
    assert!(lowest(&read(&model_frame, None), 0.0) < -1.0);
    // At rest, and over the clip: the lowest point touches y = 0 (to 1 mm) and never goes below.
    let still = read(&ExportOptions::default(), None);
    assert!(lowest(&still, 0.0).abs() < 1e-3, "{}", lowest(&still, 0.0));
    let walk = read(&ExportOptions::default(), Some(&clip));
    let per_frame: Vec<f32> = times.iter().map(|&t| lowest(&walk, t)).collect();
    let low = per_frame.iter().copied().fold(f32::INFINITY, f32::min);
    assert!(low.abs() < 1e-3, "lowest foot point {low}");
    assert!(
        per_frame.iter().all(|&y| y < 0.05),
        "a foot touches the ground in every frame: {per_frame:?}"
    );
    // Facing +Z at the first frame, starting over the origin.
    let root = |doc: &manikin_io::gltf::Document, t: f32| doc.pose(&doc.animations[0], t)[0];
    let r0 = root(&walk, 0.0);
    let forward = r0.transform_vector3(glam::Vec3::Z).with_y(0.0).normalize();
    assert!(forward.z > 0.9999, "{forward}");
    assert!(
        r0.w_axis.x.abs() < 1e-5 && r0.w_axis.z.abs() < 1e-5,
        "{:?}",
        r0.w_axis
    );
    // The walk travels; in place, it does not (height kept).
    let end = root(&walk, *times.last().unwrap()).w_axis;
    assert!(
        end.truncate().with_y(0.0).length() > 0.5,
        "the walk travels: {end}"
    );
    let in_place = read(
        &ExportOptions {
            root_motion: RootMotion::InPlace,
            ..Default::default()
        },
        Some(&clip),
    );
    for &t in &times {
        let w = root(&in_place, t).w_axis;
        assert!(w.x.abs() < 1e-5 && w.z.abs() < 1e-5, "{t}: {w}");
        assert!((w.y - root(&walk, t).w_axis.y).abs() < 1e-5);
    }
}

#[test]
fn utkinect_segments_are_cut_by_frame_number() {
    let dir = std::env::temp_dir().join(format!("utk_{}", std::process::id()));
    std::fs::create_dir_all(dir.join("joints")).unwrap();
    // Frame numbers jump (tracking gaps): 10, 12, 13, 20, 21; rows ≠ frames.
    let mut text = String::new();
    for frame in [10, 12, 13, 20, 21] {
        text.push_str(&frame.to_string());
        for j in 0..20 {
            text.push_str(&format!(
                " {} {} {}",
                j as f64 * 0.01,
                frame as f64 * 0.01,
                2.0
            ));
        }
        text.push('\n');
    }
    std::fs::write(dir.join("joints/joints_s01_e01.txt"), text).unwrap();
    std::fs::write(
        dir.join("actionLabel.txt"),
        "s01_e01\nwalk: 12 20\nsitDown: NaN NaN\n",
    )
    .unwrap();
    let seqs = manikin_animate::utkinect::load(&dir).unwrap();
    assert_eq!(seqs.len(), 1);
    assert_eq!(
        (seqs[0].subject, seqs[0].action, seqs[0].frames.len()),
        (1, Action::Walk, 3)
    );
    // Sensor frame (x to the sensor's left, facing −Z) turned half about Y.
    assert!(
        (seqs[0].frames[0][1].x + 0.01).abs() < 1e-12
            && (seqs[0].frames[0][1].z + 2.0).abs() < 1e-12
    );
    std::fs::write(dir.join("actionLabel.txt"), "s01_e01\njump: 1 2\n").unwrap();
    assert!(manikin_animate::utkinect::load(&dir).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_classifier_tells_the_actions_apart_and_leaves_the_subject_out() {
    let recs = library::dataset(3, 1, 0.01).unwrap();
    let seqs: Vec<Sequence> = recs
        .iter()
        .map(|r| Sequence {
            subject: r.variation.subject,
            action: r.action,
            frames: r.positions.clone(),
        })
        .collect();
    let f = features(&seqs[0], 30.0).unwrap();
    assert!(dtw(&f, &f, 6) < 1e-12);
    let labels: Vec<Action> = seqs.iter().map(|s| s.action).collect();
    for method in [Method::Dtw, Method::Covariance] {
        let r = evaluate(&seqs, &seqs, &labels, method, (30.0, 30.0)).unwrap();
        // With the query's own recording in the gallery every query would match itself; left out, it cannot.
        assert!(r.accuracy >= 0.9, "{method:?}: {}", r.accuracy);
        assert_eq!(r.confusion.iter().flatten().sum::<u32>(), 30);
    }
}

#[test]
fn the_classifier_refuses_bad_sequences() {
    let recs = library::dataset(2, 1, 0.01).unwrap();
    let seq = |subject: u32, frames: Vec<Vec<glam::DVec3>>| Sequence {
        subject,
        action: Action::Walk,
        frames,
    };
    let good = seq(0, recs[0].positions.clone());
    let other = seq(1, recs[1].positions.clone());
    let labels = [Action::Walk, Action::Walk];
    let run = |q: &Sequence, fps: f64| {
        evaluate(
            std::slice::from_ref(q),
            &[good.clone(), other.clone()],
            &labels,
            Method::Dtw,
            (fps, 30.0),
        )
    };
    assert!(run(&good, 30.0).is_ok());
    assert!(run(&seq(0, Vec::new()), 30.0).is_err(), "no frames");
    assert!(
        run(&seq(0, vec![vec![glam::DVec3::ZERO; 12]]), 30.0).is_err(),
        "12 joints"
    );
    let mut nan = recs[0].positions.clone();
    nan[3][5].y = f64::NAN;
    assert!(run(&seq(0, nan), 30.0).is_err(), "NaN");
    assert!(run(&good, 0.0).is_err(), "zero fps");
    // Only the query's own subject in the gallery: nothing to match against.
    let one = std::slice::from_ref(&good);
    assert!(evaluate(one, one, &labels[..1], Method::Dtw, (30.0, 30.0)).is_err());
    assert!(
        evaluate(
            one,
            std::slice::from_ref(&other),
            &labels,
            Method::Dtw,
            (30.0, 30.0)
        )
        .is_err(),
        "labels"
    );
}

/// A root pivoting three and a half turns while it sways: the sliding heading keeps the curve continuous
/// through every full turn (a fixed-reference rotation vector jumps there), and a compressed fit stays within
/// its tolerance on every frame.
#[test]
fn a_spinning_root_stays_continuous_through_every_turn() {
    let frames = 240;
    let rotations: Vec<DQuat> = (0..frames)
        .map(|f| {
            let t = f as f64 / 60.0;
            let heading = DQuat::from_rotation_y(3.5 * std::f64::consts::TAU * t / 4.0);
            let sway = DQuat::from_rotation_x(0.25 * (5.0 * t).sin())
                * DQuat::from_rotation_z(0.15 * (3.0 * t).cos());
            heading * sway
        })
        .collect();
    let root = vec![DVec3::new(0.0, 0.9, 0.0); frames];
    let clip = Clip::new(60.0, 1, rotations, root).unwrap();
    let c = MotionCurves::compress(&clip, 0.2, 1e-3).unwrap();
    assert!(c.max_error_deg <= 0.2 + 1e-9, "{}", c.max_error_deg);
    assert!(c.keys_after < 60, "{} control points", c.keys_after);
    let back = c.curves.resample(clip.fps, None).unwrap();
    assert!(max_angle(&back, &clip) <= 0.2 + 1e-6);
    // Sampled 10× finer than the frames, the motion never jumps: steps stay near the data's own.
    let fine = c.curves.resample(600.0, None).unwrap();
    let (data, sampled) = (
        largest_step_deg(&clip, false),
        largest_step_deg(&fine, false),
    );
    assert!(
        sampled < 0.2 * data,
        "step {sampled:.3}° at 600 fps vs {data:.3}° at 60 fps"
    );
    // The heading is the sliding reference: it covers all three and a half turns.
    let psi = |u: f64| c.curves.joints[0].curve.point(u)[3];
    let turned = (psi(1.0) - psi(0.0)).abs() / std::f64::consts::TAU;
    assert!(
        (turned - 3.5 * 239.0 / 240.0).abs() < 0.01,
        "{turned} turns"
    );
}
