//! The pipeline on its defaults (synthetic demo input): a watertight stitched body, a textured skinned GLB
//! with expression morphs and one animation whose bones, read back, follow the retargeted motion.

use manikin::animate::{place_character, ExportFrame, RootMotion};
use manikin::avatar::Error;
use manikin::io::gltf::read_glb;
use manikin::pipeline::{AvatarBuilder, Motion, Stage};

#[test]
fn the_default_avatar_is_watertight_textured_and_animated() {
    let mut stages = Vec::new();
    let avatar = AvatarBuilder::default()
        .build(|s| stages.push(s.name))
        .expect("defaults run");
    assert_eq!(stages, Stage::ALL);
    // The same input gives the same file, byte for byte.
    let again = AvatarBuilder::default()
        .build(|_| {})
        .expect("defaults run");
    assert!(
        avatar.glb().unwrap() == again.glb().unwrap(),
        "two runs on the defaults wrote different GLBs"
    );
    let s = &avatar.summary;
    assert!(s.watertight, "stitched body has no open boundary");
    assert!(
        avatar.body.seams.len() == 2 && s.vertices > 13_826,
        "both hands refined"
    );
    for seam in &avatar.body.seams {
        // No crease: the blend bends at most a little more than the forearm's own facets.
        assert!(
            seam.bridge_dihedral <= 1.25 * seam.forearm_dihedral,
            "{} seam bends {:.1}° vs forearm {:.1}°",
            seam.side.name(),
            seam.bridge_dihedral.to_degrees(),
            seam.forearm_dihedral.to_degrees()
        );
    }
    // The layout the views are trusted for: 0.83 of it, the rest near edges, seen edge-on or (the back of the
    // head, under a predicted back) left to the fill; the plain projection takes 0.99.
    assert!(
        s.texture_seen > 0.8,
        "front and back cover the atlas: {}",
        s.texture_seen
    );
    assert!(s.synthetic_input);

    let back = read_glb(&avatar.glb().unwrap()).expect("our GLB reads back");
    assert_eq!(back.skeleton.len(), 55);
    assert_eq!(back.animations.len(), 1);
    assert_eq!(back.morphs.len(), 10);
    let tex = back.texture.as_ref().expect("texture");
    assert_eq!(tex.dimensions(), (512, 512));
    // Bone world positions in the file at a few frames = the retargeted clip's forward kinematics, placed as
    // a character stands (feet on y = 0, facing +Z).
    let placed = place_character(
        &avatar.skeleton,
        &avatar.body.mesh.positions,
        &avatar.body.mesh.dense_weights(),
        Some(&avatar.clip),
        ExportFrame::Character,
        RootMotion::World,
    );
    let clip = placed.clip.as_ref().expect("animated");
    assert!(
        placed.clip_lift > 1.0,
        "SMPL-X's feet sit 1.2 m below its origin"
    );
    let mut worst = 0.0f64;
    for f in [0, clip.frames() / 3, clip.frames() - 1] {
        let t = (f as f64 / clip.fps) as f32;
        let file = back.pose(&back.animations[0], t);
        let ours = clip.positions(&placed.skeleton, f);
        for (j, m) in file.iter().enumerate() {
            let p = m.w_axis.truncate().as_dvec3();
            worst = worst.max((p - ours[j]).length());
        }
    }
    assert!(worst < 1e-4, "bones read back differ by {worst} m");

    // As VRM 1.0: a GLB whose JSON names the humanoid bones and the expressions.
    let vrm = avatar.vrm(manikin::io::vrm::Meta::default()).unwrap();
    let json_len = u32::from_le_bytes(vrm[12..16].try_into().unwrap()) as usize;
    let json: serde_json::Value = serde_json::from_slice(&vrm[20..20 + json_len]).unwrap();
    let ext = &json["extensions"]["VRMC_vrm"];
    assert_eq!(ext["specVersion"], "1.0");
    let bones = ext["humanoid"]["humanBones"].as_object().unwrap();
    for b in manikin::io::vrm::REQUIRED_BONES {
        assert!(bones.contains_key(b), "{b}");
    }
    assert_eq!(bones.len(), 55);
    let presets = ext["expressions"]["preset"].as_object().unwrap();
    assert!(
        presets.contains_key("happy")
            && presets.contains_key("blink")
            && presets.contains_key("aa")
    );
    assert!(read_glb(&vrm).is_ok(), "a VRM is a GLB");
}

#[test]
fn bad_inputs_get_clear_errors() {
    // An opaque photo with nobody in it: the photo front end finds no person.
    let opaque =
        manikin::io::RgbaImage::from_pixel(64, 64, manikin::io::Rgba([200, 180, 160, 255]));
    let err = AvatarBuilder {
        front: Some(opaque.clone()),
        motion: Motion::Still,
        ..Default::default()
    }
    .build(|_| {})
    .err()
    .expect("nobody in it");
    assert!(
        matches!(err, Error::Vision(manikin::vision::Error::NoPerson { .. })),
        "{err}"
    );
    // A mask of another size than the photo.
    let err = AvatarBuilder {
        front: Some(opaque.clone()),
        mask: Some(manikin::io::RgbaImage::new(32, 32)),
        ..Default::default()
    }
    .build(|_| {})
    .err()
    .expect("mask size");
    assert!(matches!(err, Error::MaskSize { .. }), "{err}");
    // Keypoints for no person, with a mask: nothing to fit.
    let err = AvatarBuilder {
        front: Some(opaque.clone()),
        mask: Some(opaque),
        keypoints: Some(manikin::io::openpose::Person::default()),
        ..Default::default()
    }
    .build(|_| {})
    .err()
    .expect("no person");
    assert!(
        matches!(err, Error::TooFewKeypoints { found: 0, .. }),
        "{err}"
    );
    // A motion of an unknown skeleton lists what it could not map.
    let bvh = manikin::io::bvh::Bvh::parse(
        "HIERARCHY\nROOT Thing\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation Zrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.033\n0 0 0\n",
    )
    .unwrap();
    let err = AvatarBuilder {
        motion: Motion::BvhData(Box::new(bvh)),
        ..Default::default()
    }
    .build(|_| {})
    .err()
    .expect("unknown skeleton");
    assert!(
        matches!(
            err,
            Error::Animate(manikin::animate::Error::UnknownSkeleton { .. })
        ),
        "{err}"
    );
}

#[test]
fn keyframes_animate_the_avatar_through_every_key() {
    use glam::{DQuat, DVec3};
    let rest = vec![DQuat::IDENTITY; 55];
    let mut bent = rest.clone();
    bent[18] = DQuat::from_rotation_y(-1.2); // left elbow
    let root = DVec3::new(0.0, 0.0, 0.0);
    let avatar = AvatarBuilder {
        motion: Motion::Keyframes(vec![
            (0.0, rest.clone(), root),
            (0.5, bent, root),
            (1.0, rest, root),
        ]),
        hands: None,
        ..Default::default()
    }
    .build(|_| {})
    .expect("keyframes run");
    assert_eq!(avatar.clip.frames(), 31, "1 s at 30 fps");
    let angle = |f: usize| avatar.clip.frame(f)[18].angle_between(DQuat::IDENTITY);
    assert!(angle(0) < 1e-6 && angle(30) < 1e-6);
    assert!(
        (angle(15) - 1.2).abs() < 1e-3,
        "passes through the middle key: {}",
        angle(15)
    );
    assert!(avatar.body.seams.is_empty(), "hands kept");
    assert!(avatar.summary.watertight, "the built-in body is closed");
}
