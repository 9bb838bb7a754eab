//! The pipeline from a photo alone: the photo front end finds the person, the body is fitted to what it
//! found. On a **synthetic** render of the built-in body (exact ground truth: joints and silhouette) and on a
//! real photo (`crates/vision/tests/photos/`), plus the errors users meet.

use manikin::avatar::Error;
use manikin::io::RgbaImage;
use manikin::pipeline::{AvatarBuilder, Motion};
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::render::View;

fn real_photo(name: &str) -> RgbaImage {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates/vision/tests/photos")
        .join(name);
    manikin::io::image::read_rgba8(path).unwrap()
}

/// A focal length, in units of the photo's width, that makes the fit's camera all but orthographic, like the
/// synthetic renders.
const ORTHOGRAPHIC_FOCAL: f32 = 50.0;

/// BlazePose's points in the BODY_25 layout and the SMPL-X joints they stand for: shoulders, elbows, wrists,
/// knees and ankles.
const BODY25_JOINTS: [(usize, usize); 10] = [
    (2, 17),
    (3, 19),
    (4, 21),
    (5, 16),
    (6, 18),
    (7, 20),
    (10, 5),
    (11, 8),
    (13, 4),
    (14, 7),
];

/// The BlazePose landmarks those BODY_25 points come from (`manikin_vision::openpose`), in the same order.
const BLAZEPOSE_OF_BODY25_JOINTS: [usize; 10] = [12, 14, 16, 11, 13, 15, 26, 28, 25, 27];

/// Where the 512² render sits on the 640 × 512 backdrop: this many pixels from the left.
const BACKDROP_X: u32 = 64;

/// A synthetic body of the data set rendered at 512² on a 640 × 512 grey backdrop ([`BACKDROP_X`] in): the
/// photo, the render and the true posed body. `photo_like`: the data set's photo-like pair instead, taken as a
/// whole photo (`demo::photo_like_photo`: light, clutter all around, blur, noise, JPEG, richer cloth, one arm
/// across the torso for one body in three); the render is the pair before the camera.
fn synthetic_photo(
    model: &manikin::smplx::Model,
    body: u32,
    photo_like: bool,
) -> (
    RgbaImage,
    manikin::texgan::dataset::Pair,
    manikin::smplx::Output,
) {
    use manikin::avatar::demo;
    let (photo, params, pair) = if photo_like {
        let (photo, pair) =
            demo::photo_like_photo(model, body, 512, (640, 512), (BACKDROP_X, 0)).unwrap();
        (photo, demo::photo_like_params(model, body), pair.pair)
    } else {
        let pair = demo::synthetic_pair(model, body, 512).unwrap().pair;
        let mut photo = RgbaImage::from_pixel(640, 512, image::Rgba([128, 128, 128, 255]));
        image::imageops::overlay(&mut photo, &pair.front, BACKDROP_X.into(), 0);
        (photo, demo::body_params(model, body), pair)
    };
    (photo, pair, model.forward(&params).unwrap())
}

/// A point of the front end's cut (`Avatar::front` pixels) in pixels of the render: the backdrop taken off.
fn in_render(detected: &manikin::avatar::photo::Detected, p: [f32; 2]) -> glam::Vec2 {
    let q = detected.crop.unapply(p);
    glam::vec2(q[0] - BACKDROP_X as f32, q[1])
}

/// BODY_25 point `i` as the front end found it, in pixels of the render.
fn found_point(avatar: &manikin::pipeline::Avatar, i: usize) -> glam::Vec2 {
    let detected = avatar.detected.as_ref().expect("the front end ran");
    let body = &avatar.keypoints.as_ref().expect("keypoints found").body;
    in_render(detected, [body[i][0], body[i][1]])
}

/// SMPL-X joint `joint` of the true body, in pixels of the render.
fn true_point(
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
    joint: usize,
) -> glam::Vec2 {
    let t = pair.frame.project(truth.joints[joint], View::Front);
    glam::vec2(t.x, t.y)
}

/// The camera the fit used over the front end's cut: the render's own, all but orthographic.
fn fit_camera(avatar: &manikin::pipeline::Avatar) -> manikin::smplx::fit::Camera {
    let detected = avatar.detected.as_ref().expect("the front end ran");
    let (w, h) = avatar.front.dimensions();
    manikin::smplx::fit::Camera::for_image(w, h, ORTHOGRAPHIC_FOCAL * 640.0 * detected.crop.scale())
}

/// The render's true silhouette over the front end's cut.
fn true_silhouette_in_cut(
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
) -> manikin::smplx::fit::Silhouette {
    let detected = avatar.detected.as_ref().expect("the front end ran");
    let (w, h) = avatar.front.dimensions();
    let (rw, rh) = pair.mask.dimensions();
    let inside = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let r = in_render(detected, [x as f32 + 0.5, y as f32 + 0.5]);
            r.x >= 0.0
                && r.y >= 0.0
                && (r.x as u32) < rw
                && (r.y as u32) < rh
                && pair.mask.get_pixel(r.x as u32, r.y as u32).0[0] > 127
        })
        .collect();
    manikin::smplx::fit::Silhouette {
        width: w,
        height: h,
        inside,
    }
}

/// The found keypoints' distances from the true joints (pixels of the render) and the body's height there.
fn keypoint_errors(
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
) -> (Vec<f32>, f32) {
    let errors = found_offsets(avatar, pair, truth)
        .iter()
        .map(|o| o.offset.length())
        .collect();
    let height =
        512.0 * (truth.joints[15].y - truth.joints[7].y.min(truth.joints[8].y)) / pair.frame.span;
    (errors, height)
}

/// Every BODY_25 point the fitter reads (SMPLify-X's correspondence, `smplx::joints::OPENPOSE_BODY25`: the limb
/// joints, the pelvis, and the model's own surface points for nose, eyes, ears, big toes and heels; not the
/// neck and hips it gives no weight, nor the small toes BlazePose has not), found against true (pixels of the
/// render).
fn fitter_keypoint_errors(
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
) -> Vec<f32> {
    use manikin::smplx::joints::{OPENPOSE_BODY25, OPENPOSE_BODY25_IGNORED};
    let body = &avatar.keypoints.as_ref().unwrap().body;
    (0..25)
        .filter(|i| !OPENPOSE_BODY25_IGNORED.contains(i) && body[*i][2] > 0.0)
        .map(|i| {
            found_point(avatar, i).distance(true_point(
                pair,
                truth,
                usize::from(OPENPOSE_BODY25[i]),
            ))
        })
        .collect()
}

/// A found point of [`BODY25_JOINTS`] against its true joint.
struct FoundOffset {
    /// Found point minus true joint (pixels of the render).
    offset: glam::Vec2,
    /// The direction of its bone as found (from the neck, shoulder, elbow, hip or knee found).
    bone: glam::Vec2,
}

impl FoundOffset {
    /// The offset along the bone and across it.
    fn in_bone_frame(&self) -> glam::Vec2 {
        glam::vec2(
            self.offset.dot(self.bone),
            self.offset.dot(self.bone.perp()),
        )
    }
}

/// The person's height in pixels of the render: crown to sole of the shaped body standing at rest. (The
/// height [`keypoint_errors`] gives, head joint to ankle joint, is about 0.8 of it.)
fn person_height(pair: &manikin::texgan::dataset::Pair, truth: &manikin::smplx::Output) -> f32 {
    let (lo, hi) = truth
        .v_shaped
        .iter()
        .fold((f32::MAX, f32::MIN), |(lo, hi), v| {
            (lo.min(v.y), hi.max(v.y))
        });
    512.0 * (hi - lo) / pair.frame.span
}

/// Per point of [`BODY25_JOINTS`], the found point against the true joint.
fn found_offsets(
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
) -> Vec<FoundOffset> {
    // BODY_25: 1 neck, 2–4 right arm, 5–7 left arm, 9–11 right leg, 12–14 left leg.
    let parent = |i: usize| if i == 2 || i == 5 { 1 } else { i - 1 };
    BODY25_JOINTS
        .iter()
        .map(|&(i, joint)| {
            let (p, q) = (found_point(avatar, i), found_point(avatar, parent(i)));
            FoundOffset {
                offset: p - true_point(pair, truth, joint),
                bone: (p - q).normalize_or_zero(),
            }
        })
        .collect()
}

/// The fitted body's joints, drawn with the fit's camera, against the true joints (pixels of the render): what
/// the fit made of the front end's surface points.
fn fitted_joint_errors(
    model: &manikin::smplx::Model,
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
) -> Vec<f32> {
    let detected = avatar.detected.as_ref().expect("the front end ran");
    let fitted = model.forward(&avatar.params).unwrap();
    let camera = fit_camera(avatar);
    BODY25_JOINTS
        .iter()
        .map(|&(_, joint)| {
            let q = camera.project(fitted.joints[joint], glam::Vec3::ZERO);
            in_render(detected, [q.x, q.y]).distance(true_point(pair, truth, joint))
        })
        .collect()
}

/// The fitted body's silhouette, drawn with the fit's camera, against the render's true silhouette (both over
/// the front end's cut): the target's IoU. `fit.mask_iou` is against the mask the front end found.
fn fitted_iou_with_truth(
    model: &manikin::smplx::Model,
    avatar: &manikin::pipeline::Avatar,
    pair: &manikin::texgan::dataset::Pair,
) -> f64 {
    model
        .silhouette_iou(
            &avatar.params,
            &fit_camera(avatar),
            &true_silhouette_in_cut(avatar, pair),
        )
        .unwrap()
}

/// The fitted shape's largest |β|: the real-photo target keeps every one ≤ 3.
fn largest_beta(avatar: &manikin::pipeline::Avatar) -> f32 {
    avatar
        .params
        .betas
        .iter()
        .fold(0.0f32, |m, b| m.max(b.abs()))
}

/// What `scripts/vision/survey_reference.py` recorded of MediaPipe's own pipeline on the survey's photos.
fn mediapipe_survey_fixture() -> serde_json::Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/survey_mediapipe.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// MediaPipe's reading of survey photo `name` in `fixture` ([`mediapipe_survey_fixture`]): the points of
/// [`BODY25_JOINTS`] in pixels of the render, read as a still image and as the second frame of a still video
/// (`None` where it found nobody). Panics when `photo` is not the photo the script read.
fn mediapipe_survey_reading(
    fixture: &serde_json::Value,
    name: &str,
    photo: &RgbaImage,
) -> [Option<Vec<glam::Vec2>>; 2] {
    let entry = &fixture["photos"][name];
    let pixels = f64::from(photo.width() * photo.height());
    for c in 0..3 {
        let mean = photo.pixels().map(|p| f64::from(p.0[c])).sum::<f64>() / pixels;
        let theirs = entry["mean_rgb"][c]
            .as_f64()
            .expect("a mean colour per photo");
        assert!(
            (mean - theirs).abs() < 0.05,
            "{name} is not the photo the reference read (mean channel {c}: {mean:.3} against {theirs:.3}): \
             rerun scripts/vision/survey_reference.py"
        );
    }
    ["landmarks", "tracked"].map(|reading| {
        entry[reading].as_array().map(|points| {
            BLAZEPOSE_OF_BODY25_JOINTS
                .iter()
                .map(|&k| {
                    let p = &points[k];
                    // MediaPipe's pixel i has its centre at i, ours at i + ½.
                    let at = |c: usize| p[c].as_f64().unwrap() as f32 + 0.5;
                    glam::vec2(at(0) - BACKDROP_X as f32, at(1))
                })
                .collect()
        })
    })
}

/// The distances of `points` (in the order of [`BODY25_JOINTS`]) from the true joints, the body taken the way
/// round that fits it better: MediaPipe's graph does not turn a body read from behind, as the front end does.
fn errors_either_way_round(
    points: &[glam::Vec2],
    pair: &manikin::texgan::dataset::Pair,
    truth: &manikin::smplx::Output,
) -> Vec<f32> {
    // Right arm ↔ left arm, right leg ↔ left leg.
    const TURNED: [usize; 10] = [3, 4, 5, 0, 1, 2, 8, 9, 6, 7];
    let errors = |order: &dyn Fn(usize) -> usize| -> Vec<f32> {
        BODY25_JOINTS
            .iter()
            .enumerate()
            .map(|(k, &(_, joint))| points[order(k)].distance(true_point(pair, truth, joint)))
            .collect()
    };
    let (as_read, turned) = (errors(&|k| k), errors(&|k| TURNED[k]));
    if median(&turned) < median(&as_read) {
        turned
    } else {
        as_read
    }
}

/// The median of a non-empty list.
fn median(v: &[f32]) -> f32 {
    assert!(!v.is_empty(), "the median of nothing");
    let mut v = v.to_vec();
    v.sort_by(f32::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The avatar of a synthetic render alone, the fit given the render's own (all but orthographic) camera.
fn found_in_render(photo: RgbaImage) -> manikin::pipeline::Avatar {
    AvatarBuilder {
        focal: Some(ORTHOGRAPHIC_FOCAL * photo.width() as f32),
        ..quick(photo)
    }
    .build(|_| {})
    .expect("the photo alone is enough")
}

fn quick(front: RgbaImage) -> AvatarBuilder {
    AvatarBuilder {
        front: Some(front),
        motion: Motion::Still,
        hands: None,
        ..Default::default()
    }
}

#[test]
fn a_synthetic_render_alone_is_found_and_fitted_against_ground_truth() {
    // A synthetic body of the data set, rendered at 512² and put on a grey backdrop: no mask, no keypoints.
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let (photo, pair, truth) = synthetic_photo(&model, 3, false);
    let avatar = found_in_render(photo);
    let detected = avatar.detected.as_ref().expect("the front end ran");
    assert_eq!((detected.people, detected.index), (1, 0));
    // Detected keypoints against the true joints (SMPL-X joints projected in the render's frame).
    // BlazePose marks surface points (the shoulder's top, the ankle bones), SMPL-X's joints sit inside.
    let (errors, height) = keypoint_errors(&avatar, &pair, &truth);
    let mean = errors.iter().sum::<f32>() / errors.len() as f32;
    let median_px = median(&errors);
    assert!(
        mean < 0.04 * height,
        "keypoints {mean:.1} px from the true joints (body {height:.0} px): {errors:?}"
    );
    // The detected mask against the true silhouette, both on the front view.
    let truth_mask = true_silhouette_in_cut(&avatar, &pair);
    let (mut both, mut either) = (0u32, 0u32);
    for (p, &t) in avatar.mask.pixels().zip(&truth_mask.inside) {
        let d = p.0[0] > 127;
        both += u32::from(t && d);
        either += u32::from(t || d);
    }
    let iou = both as f64 / either as f64;
    assert!(iou > 0.9, "detected mask vs true silhouette IoU {iou:.3}");
    let fit = avatar.summary.fit.as_ref().expect("fitted");
    assert!(
        fit.reprojection_px_mean < 0.02 * avatar.front.width() as f64,
        "{fit:?}"
    );
    // The outline fitted to the detected mask: 0.853 with the render's camera (0.821 when the fit assumes a
    // phone's lens, 0.72 from the joints alone).
    assert!(fit.mask_iou > 0.84, "{fit:?}");
    println!(
        "synthetic render: keypoints {mean:.2} px (median {median_px:.2} px) from the true joints (body {height:.0} px), \
         per joint {errors:.1?}, mask IoU {iou:.3}, {fit:?}"
    );
    assert!(fit.keypoints >= 20);
}

/// A body with its arms held out level (data-set body 1), which BlazePose reads from behind: the front photo's
/// premise turns it to face the camera, so its left shoulder lies right of its right one and the keypoints land
/// on the true joints' sides.
#[test]
fn arms_held_out_are_read_facing_the_camera() {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let (photo, pair, truth) = synthetic_photo(&model, 1, false);
    let avatar = found_in_render(photo);
    let body = &avatar.keypoints.as_ref().unwrap().body;
    assert!(
        body[5][0] > body[2][0],
        "left shoulder {:?}, right {:?}",
        body[5],
        body[2]
    );
    let (errors, height) = keypoint_errors(&avatar, &pair, &truth);
    // 2.6 % of the height by median (27.6 % read from behind).
    assert!(median(&errors) < 0.05 * height, "{errors:?}");
    let fit = avatar.summary.fit.as_ref().expect("fitted");
    assert!(fit.mask_iou > 0.8, "{fit:?}");
}

/// Eight synthetic bodies of the data set, each rendered and found as in the test above: the front end's
/// keypoint error and the fitted outline's IoU (with the mask found and with the true silhouette, the target's),
/// body by body and their medians; then the same bodies made photo-like. Each set's keypoint error is held to
/// the error of Google's own pipeline on the same photos (`tests/fixtures/survey_mediapipe.json`, from
/// `scripts/vision/survey_reference.py`; `SURVEY_PHOTOS=DIR` writes the photos it reads). Run with
/// `cargo test --release --features pipeline --test photo -- --ignored --nocapture`.
#[test]
#[ignore = "a survey of eight bodies, clean and photo-like (about 30 s in release)"]
fn synthetic_bodies_survey() {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let iou = survey(&model, false);
    assert!(iou >= 0.85, "median IoU {iou:.3} with the true silhouette");
    // The same bodies as photos, clutter all around them: harder to find and to meet.
    let iou = survey(&model, true);
    assert!(iou >= 0.8, "median IoU {iou:.3} on the photos");
}

/// [`synthetic_bodies_survey`] on the clean or the photo-like renders: prints the figures, returns the
/// fitted outline's median IoU with the true silhouette.
fn survey(model: &manikin::smplx::Model, photo_like: bool) -> f32 {
    println!(
        "{} renders:",
        if photo_like { "photo-like" } else { "clean" }
    );
    let (mut relative, mut fitted, mut ious) = (Vec::new(), Vec::new(), Vec::new());
    let (mut of_person, mut true_ious, mut all_points) = (Vec::new(), Vec::new(), Vec::new());
    let mut fitted_of_person = Vec::new();
    let mut mediapipe = [Vec::new(), Vec::new()];
    let fixture = mediapipe_survey_fixture();
    let mut offsets = Vec::new();
    for body in 0..8 {
        let (photo, pair, truth) = synthetic_photo(model, body, photo_like);
        let name = format!("{}{body}.png", if photo_like { "photo" } else { "clean" });
        if let Ok(dir) = std::env::var("SURVEY_PHOTOS") {
            photo.save(std::path::Path::new(&dir).join(&name)).unwrap();
        }
        let theirs = mediapipe_survey_reading(&fixture, &name, &photo);
        let avatar = found_in_render(photo);
        let (errors, height) = keypoint_errors(&avatar, &pair, &truth);
        let person = person_height(&pair, &truth);
        offsets.push((found_offsets(&avatar, &pair, &truth), height, person));
        for (reading, points) in mediapipe.iter_mut().zip(&theirs) {
            let points = points.as_ref().expect("MediaPipe finds every survey body");
            reading.extend(
                errors_either_way_round(points, &pair, &truth)
                    .iter()
                    .map(|e| e / person),
            );
        }
        let joints = fitted_joint_errors(model, &avatar, &pair, &truth);
        let fit = avatar.summary.fit.as_ref().expect("fitted");
        let true_iou = fitted_iou_with_truth(model, &avatar, &pair);
        all_points.extend(
            fitter_keypoint_errors(&avatar, &pair, &truth)
                .iter()
                .map(|e| e / person),
        );
        println!(
            "body {body}: keypoints median {:.1} px = {:.1} % of {height:.0} px (head to ankle joints), {:.1} % of \
             the person's {person:.0} px; fitted joints {:.1} %, fitted outline IoU {:.3} with the mask found, \
             {true_iou:.3} with the true silhouette",
            median(&errors),
            100.0 * median(&errors) / height,
            100.0 * median(&errors) / person,
            100.0 * median(&joints) / height,
            fit.mask_iou
        );
        true_ious.push(true_iou as f32);
        relative.extend(errors.iter().map(|e| e / height));
        of_person.extend(errors.iter().map(|e| e / person));
        fitted.extend(joints.iter().map(|e| e / height));
        fitted_of_person.extend(joints.iter().map(|e| e / person));
        ious.push(fit.mask_iou as f32);
    }
    let (kp, iou) = (median(&relative), median(&ious));
    println!(
        "all bodies: keypoint error median {:.1} % of the head-to-ankle height, {:.2} % of the person's height \
         (fitted joints {:.1} % of the head-to-ankle height, {:.1} % of the person's), fitted outline IoU median \
         {iou:.3} with the mask found, {:.3} with the true silhouette",
        100.0 * kp,
        100.0 * median(&of_person),
        100.0 * median(&fitted),
        100.0 * median(&fitted_of_person),
        median(&true_ious)
    );
    println!(
        "all {} BODY_25 points the fitter reads (limb joints, pelvis, nose, eyes, ears, big toes, heels): error \
         median {:.2} % of the person's height",
        all_points.len(),
        100.0 * median(&all_points)
    );
    let (ours, still, tracked) = (
        100.0 * median(&of_person),
        100.0 * median(&mediapipe[0]),
        100.0 * median(&mediapipe[1]),
    );
    println!(
        "the same points as MediaPipe's own pipeline reads them (each body taken the way round that fits it \
         better): {still:.2} % of the person's height as a still image, {tracked:.2} % as a still video's \
         second frame; the front end: {ours:.2} %"
    );
    assert!(
        ours <= still.min(tracked),
        "the front end reads the bodies worse than Google's runtime: {ours:.2} % against {still:.2} / {tracked:.2} %"
    );
    // How much of the keypoint error is a fixed difference of convention (BlazePose's surface points against
    // SMPL-X's joints)? Each point's offset from its joint, in the frame of its bone (along, across), as the
    // median of the other half of the bodies (even against odd): the error left after taking it away.
    let (mut corrected, mut corrected_of_person) = (Vec::new(), Vec::new());
    let median_in_bone_frame = |j: usize, from: &dyn Fn(usize) -> bool| {
        let local: Vec<glam::Vec2> = offsets
            .iter()
            .enumerate()
            .filter(|&(b, _)| from(b))
            .map(|(_, (p, _, _))| p[j].in_bone_frame())
            .collect();
        glam::vec2(
            median(&local.iter().map(|v| v.x).collect::<Vec<_>>()),
            median(&local.iter().map(|v| v.y).collect::<Vec<_>>()),
        )
    };
    for (body, (points, height, person)) in offsets.iter().enumerate() {
        for (j, p) in points.iter().enumerate() {
            let m = median_in_bone_frame(j, &|b| b % 2 != body % 2);
            let fix = m.x * p.bone + m.y * p.bone.perp();
            corrected.push((p.offset - fix).length() / height);
            corrected_of_person.push((p.offset - fix).length() / person);
        }
    }
    let per_joint: Vec<String> = (0..BODY25_JOINTS.len())
        .map(|j| {
            let m = median_in_bone_frame(j, &|_| true);
            format!("BODY_25 {}: {:+.1} / {:+.1}", BODY25_JOINTS[j].0, m.x, m.y)
        })
        .collect();
    println!(
        "the detected points' offsets from the true joints along / across their bones (px, median): {}; \
         with the other half's median offsets taken away, the keypoint error median is {:.1} % of the \
         head-to-ankle height, {:.1} % of the person's height",
        per_joint.join(", "),
        100.0 * median(&corrected),
        100.0 * median(&corrected_of_person)
    );
    median(&true_ious)
}

#[test]
fn a_real_photo_alone_makes_an_avatar() {
    let avatar = quick(real_photo("basketball1.png"))
        .build(|_| {})
        .expect("the photo alone is enough");
    let d = avatar.detected.as_ref().unwrap();
    assert!(
        d.missing.iter().all(|m| m.ends_with("foot_index")),
        "{:?}",
        d.missing
    );
    assert!(avatar.front.width() == avatar.front.height() && avatar.front.width() < 640);
    let fit = avatar.summary.fit.as_ref().unwrap();
    // The fitted body drawn through the fit's own camera covers the mask found at IoU 0.82 (0.78 through one
    // weak-perspective frame, before 2026-12-22).
    assert!(
        fit.reprojection_px_mean < 3.0 && fit.mask_iou > 0.8,
        "{fit:?}"
    );
    // The face in its own last stage: its landmarks within a few pixels, the shape not inflated by them.
    let face = fit.face_px_mean.expect("a face in the photo");
    assert!(face < 4.0, "face landmarks {face:.2} px");
    let beta = largest_beta(&avatar);
    assert!(beta <= 3.0, "|β| {beta}");
    // The bake keeps the predicted back off the back of the head and trusts no view at depth and mask edges:
    // 0.73 of the layout seen since the arms are unrolled, their top and underside no longer slivers (0.76
    // before; 0.81 with the plain projection, `BakeOptions::plain`, on the unrolled layout).
    assert!(
        avatar.summary.texture_seen > 0.6,
        "{}",
        avatar.summary.texture_seen
    );
    let redrawn = avatar
        .summary
        .front_reprojection
        .expect("a front to compare");
    // 27.5 dB / 0.967 since the atlas has one scale across and down (twice the face's texels across) with the
    // arms unrolled, and the hands' unseen surface takes the median of what was seen of them. 25.6 / 0.944
    // before that, with the bake drawing the body through the fit's own camera, keeping the rest off the photo's
    // forearms and hands, and the hands on charts of their own (all of it 2026-12-22). Before, one
    // weak-perspective frame put the forearm held up before the chest 8–11 px below the photo's; the torso
    // took the photo's forearm there, which redrew the photo well (26.7 dB / 0.938) while the avatar wore the
    // forearm on its chest. (26.4 / 0.929 before the front end read MediaPipe's landmarks; 24.0 / 0.897 before
    // refused samples borrowed their surface's nearest trusted pixel and the outline fit replaced the bake's
    // own shift.)
    assert!(redrawn.psnr > 27.0 && redrawn.ssim > 0.96, "{redrawn:?}");
    println!("basketball1.png: {fit:?}, |β| {beta:.2}, redrawn front {redrawn:?}");
}

/// The real-photo targets on a person cut at the waist: reprojection within 3 px and no |β| above 3.
#[test]
fn a_real_half_body_photo_meets_the_fit_targets() {
    let avatar = quick(real_photo("astronaut.jpg"))
        .build(|_| {})
        .expect("the photo alone is enough");
    let fit = avatar.summary.fit.as_ref().unwrap();
    assert!(fit.reprojection_px_mean < 3.0, "{fit:?}");
    let beta = largest_beta(&avatar);
    assert!(beta <= 3.0, "|β| {beta}");
    println!("astronaut.jpg: {fit:?}, |β| {beta:.2}");
}

#[test]
fn a_photo_without_a_person_or_past_the_people_found_is_a_clear_error() {
    match quick(real_photo("rocket.jpg")).build(|_| {}) {
        Err(Error::Vision(manikin::vision::Error::NoPerson { .. })) => {}
        Err(e) => panic!("expected NoPerson, got {e}"),
        Ok(_) => panic!("expected NoPerson, got an avatar"),
    }
    let builder = AvatarBuilder {
        person: 3,
        ..quick(real_photo("basketball1.png"))
    };
    match builder.build(|_| {}) {
        Err(Error::Vision(manikin::vision::Error::PersonIndex { index: 3, found: 1 })) => {}
        Err(e) => panic!("expected PersonIndex, got {e}"),
        Ok(_) => panic!("expected PersonIndex, got an avatar"),
    }
}
