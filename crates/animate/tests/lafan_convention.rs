//! A BVH in LAFAN1's convention (Ubisoft La Forge): at rest every bone points along its parent's +X, left and
//! right split along ±Z, so the zero-rotation pose is a straight line and only the motion stands the body up in
//! a Y-up world; centimetres. Built here from the library's synthetic walk: the retargeted body must stand up as
//! the motion does, not lie on its back as the rest pose would have it.

use glam::{DQuat, DVec3, EulerRot};
use manikin_animate::library::{self, Action, Variation, KINECT_BVH_NAMES};
use manikin_animate::{Clip, Retarget, Skeleton, UpFrom};
use manikin_io::bvh::{Bvh, Channel, Joint};

/// The walk as a LAFAN-style BVH (text, as a user's file would be).
fn lafan_walk() -> String {
    let rec = library::record(Action::Walk, Variation::default()).unwrap();
    let skel = &rec.skeleton;
    // The walk's skeleton (T-pose, identity rest rotations: offsets are world directions) laid out the LAFAN
    // way: each joint's offsets expressed in a frame that turns its first child's bone onto +X (the pelvis and
    // the top of the spine: up onto +X, left onto +Z), so that at zero rotation every bone runs along its
    // parent's +X and the sides split along ±Z.
    let trunk = glam::DMat3::from_cols(DVec3::Z, DVec3::X, DVec3::Y); // world X (left) → Z, Y (up) → X
    let frame_of = |j: usize| -> glam::DMat3 {
        let children = skel.children(j);
        match children.first() {
            _ if children.len() > 1 => trunk,
            Some(&c) => glam::DMat3::from_quat(DQuat::from_rotation_arc(
                skel.offsets[c].normalize(),
                DVec3::X,
            )),
            None => glam::DMat3::IDENTITY,
        }
    };
    let offsets: Vec<DVec3> = (0..skel.len())
        .map(|j| match skel.parents[j] {
            None => DVec3::ZERO,
            Some(p) => frame_of(p) * skel.offsets[j] * 100.0,
        })
        .collect();
    let lafan = Skeleton::new(
        KINECT_BVH_NAMES.iter().map(|s| s.to_string()).collect(),
        skel.parents.clone(),
        offsets.clone(),
    )
    .unwrap();
    let positions: Vec<Vec<DVec3>> = (0..rec.clip.frames())
        .map(|f| {
            rec.clip
                .positions(skel, f)
                .iter()
                .map(|p| *p * 100.0)
                .collect()
        })
        .collect();
    let clip = Clip::from_positions(&lafan, &positions, rec.clip.fps).unwrap();
    let mut first = 0;
    let joints = (0..lafan.len())
        .map(|j| {
            let mut channels = vec![Channel::Zrotation, Channel::Yrotation, Channel::Xrotation];
            if j == 0 {
                channels.splice(
                    0..0,
                    [Channel::Xposition, Channel::Yposition, Channel::Zposition],
                );
            }
            let joint = Joint {
                name: lafan.names[j].clone(),
                parent: lafan.parents[j],
                offset: offsets[j],
                end_site: (!lafan.parents.contains(&Some(j))).then_some(DVec3::new(5.0, 0.0, 0.0)),
                first_channel: first,
                channels,
            };
            first += joint.channels.len();
            joint
        })
        .collect();
    let mut values = Vec::new();
    for f in 0..clip.frames() {
        for (j, q) in clip.frame(f).iter().enumerate() {
            if j == 0 {
                values.extend(clip.root[f].to_array());
            }
            let (z, y, x) = q.to_euler(EulerRot::ZYX);
            values.extend([z.to_degrees(), y.to_degrees(), x.to_degrees()]);
        }
    }
    Bvh {
        joints,
        frame_time: 1.0 / clip.fps,
        values,
    }
    .to_text()
}

#[test]
fn a_lafan_style_file_stands_up_as_its_motion_does() {
    let bvh = Bvh::parse(&lafan_walk()).unwrap();
    // At rest the file is a straight line along +X: the rest pose says nothing about up.
    let (source, clip) = Clip::from_bvh(&bvh).unwrap();
    let rest = source.rest_positions();
    let (hips, head) = (source.index("Hips").unwrap(), source.index("Head").unwrap());
    assert!((rest[head] - rest[hips]).normalize().x > 0.99);

    let model = manikin_smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let retarget = Retarget::with_motion(&source, &clip, &target, None).unwrap();
    assert_eq!(retarget.up_from, UpFrom::Motion);
    assert_eq!(format!("{:?}", retarget.units), "Centimetres");
    let moved = retarget.apply(&source, &clip).unwrap();
    let q = retarget.quality(&source, &clip, &moved);
    // The body's spine (pelvis → head) against the source's, every frame, with no realignment.
    let (t_pelvis, t_head) = (
        target.index("pelvis").unwrap(),
        target.index("head").unwrap(),
    );
    let mut spine_deg = Vec::new();
    for f in 0..clip.frames() {
        let s = clip.positions(&source, f);
        let t = moved.positions(&target, f);
        let a = (s[head] - s[hips]).normalize();
        let b = (t[t_head] - t[t_pelvis]).normalize();
        spine_deg.push(a.angle_between(b).to_degrees());
        assert!(b.y > 0.9, "frame {f}: the body stands (spine {b})");
    }
    let mean = spine_deg.iter().sum::<f64>() / spine_deg.len() as f64;
    println!(
        "LAFAN-style walk: spine {mean:.2}° off the source's on average (max {:.2}°), bones {:.2}° on average (max {:.2}°)",
        spine_deg.iter().copied().fold(0.0, f64::max),
        q.mean_bone_deg,
        q.max_bone_deg
    );
    assert!(mean < 15.0, "spine {mean:.1}° off the source's on average");
    assert!(
        q.mean_bone_deg < 8.0,
        "limbs {:.1}° off on average",
        q.mean_bone_deg
    );
    // The rest pose alone would lay the body down: that is what the motion corrects.
    let from_rest = Retarget::new(&source, &target, None).unwrap();
    assert_eq!(from_rest.up_from, UpFrom::RestPose);
    let lying = from_rest.apply(&source, &clip).unwrap();
    let t = lying.positions(&target, 0);
    assert!(
        (t[t_head] - t[t_pelvis]).normalize().y < 0.5,
        "the rest pose's up is wrong"
    );
}

#[test]
fn a_t_pose_file_gets_the_same_axes_from_its_motion_and_its_rest() {
    let bvh = library::record(Action::Walk, Variation::default())
        .unwrap()
        .to_bvh();
    let (source, clip) = Clip::from_bvh(&bvh).unwrap();
    let model = manikin_smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let motion = Retarget::with_motion(&source, &clip, &target, None).unwrap();
    let rest = Retarget::new(&source, &target, None).unwrap();
    assert_eq!((motion.axes, motion.units), (rest.axes, rest.units));
    assert_eq!(
        motion.apply(&source, &clip).unwrap().rotations,
        rest.apply(&source, &clip).unwrap().rotations
    );
}
