//! Fitting the built-in body to its own keypoints (synthetic ground truth).

use std::sync::OnceLock;

use manikin_io::openpose::Person;
use manikin_smplx::fit::{
    aligned_error, openpose_targets, Camera, FitOptions, KeypointParts, Target2, Target3,
};
use manikin_smplx::{builtin, Error, LoadOptions, Model, Params};

fn model() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| builtin::model(&LoadOptions::default()).unwrap())
}

#[test]
fn a_3d_fit_recovers_the_keypoints_to_a_millimetre() {
    let m = model();
    for seed in 0..3 {
        let truth = m.forward(&builtin::sample_params(m, seed)).unwrap();
        let targets: Vec<Target3> = truth
            .joints
            .iter()
            .enumerate()
            .map(|(k, &p)| Target3 {
                keypoint: k,
                position: p,
                weight: 1.0,
            })
            .collect();
        let fit = m.fit_3d(&targets, &FitOptions::for_3d()).unwrap();
        let got = m.forward(&fit.params).unwrap();
        let mean = got
            .joints
            .iter()
            .zip(&truth.joints)
            .map(|(a, b)| a.distance(*b))
            .sum::<f32>()
            / 127.0;
        assert!(
            mean < 1e-3 && (fit.mean_error - f64::from(mean)).abs() < 1e-5,
            "seed {seed}: {mean}"
        );
    }
}

#[test]
fn a_2d_fit_reprojects_to_a_pixel_and_recovers_the_body_up_to_the_view() {
    let m = model();
    let camera = Camera::for_image(1000, 1000, 1500.0);
    let mut pa = Vec::new();
    for seed in 0..6 {
        let truth = m.forward(&builtin::sample_params(m, seed)).unwrap();
        let at = glam::Vec3::new(0.05 * seed as f32, 0.3, -3.2);
        let targets: Vec<Target2> = truth
            .joints
            .iter()
            .enumerate()
            .map(|(k, &p)| Target2 {
                keypoint: k,
                pixel: camera.project(p, at),
                weight: 1.0,
            })
            .collect();
        let fit = m.fit_2d(&targets, &camera, &FitOptions::for_2d()).unwrap();
        assert!(
            fit.mean_error < 1.0,
            "seed {seed}: reprojection {} px",
            fit.mean_error
        );
        let got = m
            .forward(&Params {
                transl: [0.0; 3],
                ..fit.params.clone()
            })
            .unwrap();
        pa.push(aligned_error(&got.joints, &truth.joints));
    }
    let mean = pa.iter().sum::<f64>() / pa.len() as f64;
    assert!(mean < 0.02, "PA-MPJPE per body {pa:?}");
}

#[test]
fn bad_targets_get_typed_errors() {
    let m = model();
    let none: Vec<Target3> = vec![Target3 {
        keypoint: 0,
        position: glam::Vec3::ZERO,
        weight: 0.0,
    }];
    assert!(matches!(
        m.fit_3d(&none, &FitOptions::for_3d()),
        Err(Error::Empty(_))
    ));
    // Past the keypoints come the vertices; past those, nothing.
    let past = vec![Target3 {
        keypoint: m.num_keypoints() + m.num_vertices(),
        position: glam::Vec3::ZERO,
        weight: 1.0,
    }];
    assert!(matches!(
        m.fit_3d(&past, &FitOptions::for_3d()),
        Err(Error::Value { .. })
    ));
    let nan = vec![Target2 {
        keypoint: 0,
        pixel: glam::Vec2::new(f32::NAN, 0.0),
        weight: 1.0,
    }];
    let cam = Camera::for_image(100, 100, 100.0);
    assert!(matches!(
        m.fit_2d(&nan, &cam, &FitOptions::for_2d()),
        Err(Error::Value { .. })
    ));
    let bad_cam = Camera { focal: -1.0, ..cam };
    let ok = vec![Target2 {
        keypoint: 0,
        pixel: glam::Vec2::new(1.0, 1.0),
        weight: 1.0,
    }];
    assert!(matches!(
        m.fit_2d(&ok, &bad_cam, &FitOptions::for_2d()),
        Err(Error::Value { .. })
    ));
}

#[test]
fn openpose_points_map_to_smplx_keypoints() {
    let person = Person {
        body: (0..25).map(|i| [i as f32, 0.0, 0.9]).collect(),
        left_hand: (0..21).map(|i| [i as f32, 1.0, 0.5]).collect(),
        face: (0..70)
            .map(|i| [i as f32, 2.0, if i == 30 { 0.0 } else { 1.0 }])
            .collect(),
        ..Default::default()
    };
    let t = openpose_targets(&person, KeypointParts::ALL);
    // BODY_25 point 0 (nose) is SMPL-X keypoint 55; neck and hips (1, 9, 12) are left out.
    assert_eq!((t[0].keypoint, t[0].weight), (55, 0.9));
    assert_eq!(t.iter().filter(|x| x.pixel.y == 0.0).count(), 22);
    // Left hand point 0 is the wrist (joint 20); face point 17 is the first static landmark (76).
    assert!(t.iter().any(|x| x.keypoint == 20 && x.pixel.y == 1.0));
    assert!(t.iter().any(|x| x.keypoint == 76 && x.pixel.x == 17.0));
    // Undetected points (confidence 0) are left out.
    assert!(!t.iter().any(|x| x.pixel == glam::Vec2::new(30.0, 2.0)));
}

#[test]
fn a_face_of_its_own_stage_cannot_inflate_the_shape() {
    // Body keypoints from a synthetic body; face points that do not fit it (the face blown up 1.6× about the
    // nose, as a mismatched landmark table does): fitted in every stage they drag the shape and the distance,
    // in a stage of their own (`face_weight`) they cannot.
    let m = model();
    let camera = Camera::for_image(1000, 1000, 1500.0);
    let truth = m.forward(&builtin::sample_params(m, 4)).unwrap();
    let at = glam::Vec3::new(0.0, 0.3, -3.2);
    let nose = camera.project(truth.joints[55], at);
    let targets: Vec<Target2> = truth
        .joints
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            let px = camera.project(p, at);
            let pixel = if k >= 76 {
                nose + 1.6 * (px - nose)
            } else {
                px
            };
            Target2 {
                keypoint: k,
                pixel,
                weight: 1.0,
            }
        })
        .collect();
    let body_only: Vec<Target2> = targets
        .iter()
        .copied()
        .filter(|t| t.keypoint < 76)
        .collect();
    let max_beta = |p: &Params| p.betas.iter().fold(0.0f32, |a, b| a.max(b.abs()));
    let reference = m
        .fit_2d(&body_only, &camera, &FitOptions::for_2d())
        .unwrap();
    let every_stage = m.fit_2d(&targets, &camera, &FitOptions::for_2d()).unwrap();
    let staged = m
        .fit_2d(
            &targets,
            &camera,
            &FitOptions {
                face_weight: Some(1.0),
                ..FitOptions::for_2d()
            },
        )
        .unwrap();
    assert_eq!(staged.stages.last().unwrap().name, "face");
    let shift = |p: &Params| {
        p.betas
            .iter()
            .zip(&reference.params.betas)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max)
    };
    let (d_every, d_staged) = (shift(&every_stage.params), shift(&staged.params));
    // The face stage moves neither shape nor distance; what is left of a difference comes from the hands stage
    // running without the expression free.
    println!(
        "shape moved by the face: {d_every:.3} fitted everywhere, {d_staged:.3} in its own stage"
    );
    assert!(
        d_staged < 0.05 && d_every > 10.0 * d_staged,
        "{d_staged} vs {d_every}"
    );
    assert!((staged.params.transl[2] - reference.params.transl[2]).abs() < 0.01);
    assert!(max_beta(&staged.params) <= max_beta(&reference.params) + 0.05);
}

#[test]
fn the_outline_follows_the_mask_after_a_silhouette_fit() {
    // Synthetic: a body's silhouette and its 25 BODY_25-like joints (no hands, no face), fitted from the
    // joints alone, then refined to the silhouette.
    use manikin_smplx::fit::SilhouetteOptions;
    let m = model();
    let camera = Camera::for_image(512, 512, 600.0);
    for seed in [5, 6] {
        let truth_params = Params {
            transl: [0.0, 0.2, -3.0],
            ..builtin::sample_params(m, seed)
        };
        let truth = m.forward(&truth_params).unwrap();
        let mask = m.silhouette(&truth_params, &camera, 512, 512).unwrap();
        let joints = [
            0usize, 1, 2, 4, 5, 7, 8, 10, 11, 12, 15, 16, 17, 18, 19, 20, 21,
        ];
        let targets: Vec<Target2> = joints
            .iter()
            .map(|&k| Target2 {
                keypoint: k,
                pixel: camera.project(truth.joints[k], glam::Vec3::ZERO),
                weight: 1.0,
            })
            .collect();
        let fit = m.fit_2d(&targets, &camera, &FitOptions::for_2d()).unwrap();
        let refined = m
            .fit_silhouette(
                &fit.params,
                &targets,
                &camera,
                &mask,
                &SilhouetteOptions::default(),
            )
            .unwrap();
        println!(
            "seed {seed}: IoU {:.3} → {:.3} ({} outline points), reprojection {:.2} → {:.2} px",
            refined.iou_before,
            refined.iou_after,
            refined.matched,
            fit.mean_error,
            refined.fit.mean_error
        );
        // 0.900 → 0.965 and 0.945 → 0.965 when written.
        assert!(
            refined.iou_after > refined.iou_before + 0.015 && refined.iou_after > 0.95,
            "seed {seed}"
        );
        assert!(
            refined.fit.mean_error < fit.mean_error + 1.0,
            "the keypoints still hold"
        );
    }
}

#[test]
fn the_face_keeps_its_own_last_stage_through_the_outline_fit() {
    // Synthetic: a body with an expression and a turned head; its joints and 51 face landmarks projected, the
    // landmarks shifted 2 px the way a detector misses them. Fitted with the face last, then refined to the
    // silhouette with and without the face's own stage after the outline rounds.
    use manikin_smplx::fit::{is_face_keypoint, SilhouetteOptions, FACE_WEIGHT_2D};
    let m = model();
    let camera = Camera::for_image(512, 512, 900.0);
    let mut body_pose = builtin::sample_params(m, 8).body_pose;
    body_pose[14 * 3 + 1] = 0.3; // the head turned
    let truth_params = Params {
        transl: [0.0, 0.2, -3.0],
        expression: vec![1.5, -1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        body_pose,
        ..builtin::sample_params(m, 8)
    };
    let truth = m.forward(&truth_params).unwrap();
    let mask = m.silhouette(&truth_params, &camera, 512, 512).unwrap();
    let keypoints = [0usize, 1, 2, 4, 5, 7, 8, 12, 15, 16, 17, 18, 19, 20, 21]
        .into_iter()
        .chain(76..127);
    let targets: Vec<Target2> = keypoints
        .map(|k| Target2 {
            keypoint: k,
            pixel: camera.project(truth.joints[k], glam::Vec3::ZERO)
                + if k >= 76 {
                    glam::Vec2::new(2.0, -2.0) * ((k % 3) as f32 - 1.0)
                } else {
                    glam::Vec2::ZERO
                },
            weight: 1.0,
        })
        .collect();
    let options = FitOptions {
        face_weight: Some(FACE_WEIGHT_2D),
        ..FitOptions::for_2d()
    };
    let fit = m.fit_2d(&targets, &camera, &options).unwrap();
    let max_beta = |p: &Params| p.betas.iter().fold(0.0f32, |a, b| a.max(b.abs()));
    let face_error = |params: &Params| {
        let out = m.forward(params).unwrap();
        let e: Vec<f32> = targets
            .iter()
            .filter(|t| is_face_keypoint(t.keypoint, m))
            .map(|t| {
                camera
                    .project(out.joints[t.keypoint], glam::Vec3::ZERO)
                    .distance(t.pixel)
            })
            .collect();
        e.iter().sum::<f32>() / e.len() as f32
    };
    let outline = |face_weight| {
        m.fit_silhouette(
            &fit.params,
            &targets,
            &camera,
            &mask,
            &SilhouetteOptions {
                face_weight,
                ..SilhouetteOptions::default()
            },
        )
        .unwrap()
    };
    let (last, plain) = (outline(Some(FACE_WEIGHT_2D)), outline(None));
    let (before, with_stage, without) = (
        face_error(&fit.params),
        face_error(&last.fit.params),
        face_error(&plain.fit.params),
    );
    println!(
        "face {before:.2} px after the keypoint fit; after the outline {with_stage:.2} px with its own stage, {without:.2} px without; IoU {:.3} / {:.3}, |β| {:.2} / {:.2}",
        last.iou_after,
        plain.iou_after,
        max_beta(&last.fit.params),
        max_beta(&plain.fit.params)
    );
    assert!(with_stage < before + 0.5, "the outline undid the face");
    assert!(
        last.iou_after > last.iou_before,
        "the outline still improves"
    );
    assert!(
        max_beta(&last.fit.params) <= max_beta(&plain.fit.params) + 0.05,
        "the face's stage leaves the shape alone"
    );
}

#[test]
fn a_given_start_pose_is_where_a_2d_fit_begins() {
    // A body turned 90° to the side, fitted from a start with that orientation (and the rest pose): the fit
    // begins there, keeps the orientation and reprojects as well as from the default starts (mean pose facing
    // the camera or turned away).
    let m = model();
    let camera = Camera::for_image(1000, 1000, 1500.0);
    let truth_params = Params {
        global_orient: [0.0, std::f32::consts::FRAC_PI_2, 0.0],
        ..builtin::sample_params(m, 2)
    };
    let truth = m.forward(&truth_params).unwrap();
    let at = glam::Vec3::new(0.0, 0.3, -3.2);
    let targets: Vec<Target2> = (0..22)
        .map(|k| Target2 {
            keypoint: k,
            pixel: camera.project(truth.joints[k], at),
            weight: 1.0,
        })
        .collect();
    let start = Params {
        global_orient: truth_params.global_orient,
        ..Params::default()
    };
    let from_start = m
        .fit_2d(
            &targets,
            &camera,
            &FitOptions {
                init: Some(start),
                ..FitOptions::for_2d()
            },
        )
        .unwrap();
    let turned = |p: &Params| p.global_orient[1];
    assert!(
        (turned(&from_start.params) - std::f32::consts::FRAC_PI_2).abs() < 0.2,
        "{:?}",
        from_start.params.global_orient
    );
    let default = m.fit_2d(&targets, &camera, &FitOptions::for_2d()).unwrap();
    println!(
        "turned body: from the given start {:.2} px, from the default starts {:.2} px",
        from_start.mean_error, default.mean_error
    );
    assert!(from_start.mean_error <= default.mean_error + 0.05);
}
