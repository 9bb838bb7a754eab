//! Retargeting synthetic source skeletons of every convention (other units, Z up, an A-pose rest) onto SMPL-X.

use glam::{DQuat, DVec3};
use manikin_animate::{Clip, Retarget, Skeleton, CONVENTIONS};

/// A generic humanoid in SMPL-X terms: (joint, parent, rest offset in metres, Y up, facing +Z, left +X).
const BODY: &[(&str, &str, [f64; 3])] = &[
    ("pelvis", "", [0.0, 0.95, 0.0]),
    ("left_hip", "pelvis", [0.09, -0.07, 0.0]),
    ("left_knee", "left_hip", [0.0, -0.42, 0.01]),
    ("left_ankle", "left_knee", [0.0, -0.41, -0.02]),
    ("left_foot", "left_ankle", [0.0, -0.05, 0.12]),
    ("right_hip", "pelvis", [-0.09, -0.07, 0.0]),
    ("right_knee", "right_hip", [0.0, -0.42, 0.01]),
    ("right_ankle", "right_knee", [0.0, -0.41, -0.02]),
    ("right_foot", "right_ankle", [0.0, -0.05, 0.12]),
    ("spine1", "pelvis", [0.0, 0.12, -0.01]),
    ("spine2", "spine1", [0.0, 0.13, 0.0]),
    ("spine3", "spine2", [0.0, 0.12, 0.0]),
    ("neck", "spine3", [0.0, 0.17, 0.0]),
    ("head", "neck", [0.0, 0.09, 0.02]),
    ("left_collar", "spine3", [0.07, 0.1, 0.0]),
    ("left_shoulder", "left_collar", [0.11, 0.0, 0.0]),
    ("left_elbow", "left_shoulder", [0.27, 0.0, 0.0]),
    ("left_wrist", "left_elbow", [0.25, 0.0, 0.0]),
    ("right_collar", "spine3", [-0.07, 0.1, 0.0]),
    ("right_shoulder", "right_collar", [-0.11, 0.0, 0.0]),
    ("right_elbow", "right_shoulder", [-0.27, 0.0, 0.0]),
    ("right_wrist", "right_elbow", [-0.25, 0.0, 0.0]),
];

/// The humanoid named in `convention`, scaled by `unit`, turned by `axes`, optionally with the arms down 45°
/// in its rest pose. Joints the convention has no name for are left out (their children attach above).
fn source(convention: usize, unit: f64, axes: DQuat, a_pose: bool) -> Skeleton {
    let c = &CONVENTIONS[convention];
    let name_of = |j: &str| -> Option<String> {
        c.joints.iter().find_map(|(t, names)| {
            for (side, spelled) in [("left", c.sides.0), ("right", c.sides.1), ("", "")] {
                if t.replace("{s}", side) == j && (side.is_empty() != t.contains("{s}")) {
                    return Some(names[0].replace("{s}", spelled));
                }
            }
            None
        })
    };
    let mut names = Vec::new();
    let mut parents = Vec::new();
    let mut offsets = Vec::new();
    let mut world = std::collections::HashMap::new();
    for &(j, p, o) in BODY {
        let mut o = DVec3::from(o);
        if a_pose && (j.contains("elbow") || j.contains("wrist")) {
            let s = if j.starts_with("left") { -1.0 } else { 1.0 };
            o = DQuat::from_rotation_z(s * std::f64::consts::FRAC_PI_4) * o;
        }
        let pw = if p.is_empty() { DVec3::ZERO } else { world[p] };
        world.insert(j, pw + o);
        let Some(name) = name_of(j) else { continue };
        // The nearest ancestor with a name is the parent.
        let mut anc = p;
        let parent = loop {
            if anc.is_empty() {
                break None;
            }
            if let Some(n) = name_of(anc) {
                break names.iter().position(|x| *x == n);
            }
            anc = BODY.iter().find(|b| b.0 == anc).unwrap().1;
        };
        let base = if anc.is_empty() {
            DVec3::ZERO
        } else {
            world[anc]
        };
        names.push(name);
        parents.push(parent);
        offsets.push(axes * ((pw + o - base) * unit));
    }
    Skeleton::new(names, parents, offsets).unwrap()
}

/// The built-in body's skeleton, the retargeting target.
fn smplx_skeleton() -> Skeleton {
    Skeleton::smplx(
        &manikin_smplx::builtin::model(&Default::default()).unwrap(),
        &[],
    )
    .unwrap()
}

fn motion(skeleton: &Skeleton, frames: usize, unit: f64, axes: DQuat) -> Clip {
    let mut rotations = Vec::new();
    let mut root = Vec::new();
    for f in 0..frames {
        let t = f as f64 / 30.0;
        for j in 0..skeleton.len() {
            let k = j as f64;
            let r = DVec3::new(
                (t * 1.3 + k).sin(),
                (t * 0.7 + 2.0 * k).cos(),
                (t * 1.1 + 0.5 * k).sin(),
            ) * 0.35;
            rotations.push(DQuat::from_scaled_axis(r));
        }
        root.push(
            skeleton.offsets[0]
                + axes * (DVec3::new(0.1 * t, 0.02 * (3.0 * t).sin(), 0.4 * t) * unit),
        );
    }
    Clip::new(30.0, skeleton.len(), rotations, root).unwrap()
}

#[test]
fn every_convention_is_detected_and_bone_directions_follow() {
    let target = smplx_skeleton();
    let z_up = DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
    let cases = [
        (1.0, DQuat::IDENTITY, false),
        (100.0, DQuat::IDENTITY, true),
        (39.37, z_up, false),
        (1000.0, z_up, true),
    ];
    for (i, convention) in CONVENTIONS.iter().enumerate() {
        for &(unit, axes, a_pose) in &cases {
            let src = source(i, unit, axes, a_pose);
            let clip = motion(&src, 60, unit, axes);
            let r = Retarget::new(&src, &target, None).unwrap();
            assert_eq!(r.map.convention, convention.name, "detected convention");
            let out = r.apply(&src, &clip).unwrap();
            let q = r.quality(&src, &clip, &out);
            let what = format!("{} unit {unit} a-pose {a_pose}: {q:?}", convention.name);
            assert!(q.max_bone_deg < 8.0 && q.mean_bone_deg < 2.0, "{what}");
            assert!(q.lowest_foot_m >= -1e-9, "{what}: a foot below the floor");
            // The target is 1.7 m tall whatever the source's units.
            let height = out.positions(&target, 0)[15].y - out.positions(&target, 0)[7].y;
            assert!((0.5..2.0).contains(&height), "{what}: height {height}");
        }
    }
}

#[test]
fn an_unknown_skeleton_lists_what_is_missing() {
    let s = Skeleton::new(
        vec!["root".into(), "tail".into()],
        vec![None, Some(0)],
        vec![DVec3::ZERO, DVec3::Y],
    )
    .unwrap();
    let target = smplx_skeleton();
    match Retarget::new(&s, &target, None) {
        Err(manikin_animate::Error::UnknownSkeleton { unmapped, .. }) => {
            assert!(unmapped.contains(&"left_knee".to_string()))
        }
        other => panic!("expected UnknownSkeleton, got {other:?}"),
    }
}

/// cgspeed's CMU BVH files carry `LeftHandIndex1`/`RightHandIndex1`, names the Mixamo convention also knows:
/// they must not make it win over the CMU spine (`LowerBack`, `Spine`, `Spine1`).
#[test]
fn cmu_files_with_finger_joints_stay_cmu() {
    let target = smplx_skeleton();
    let body = source(0, 1.0, DQuat::IDENTITY, false);
    let (mut names, mut parents, mut offsets) = (
        body.names.clone(),
        body.parents.clone(),
        body.offsets.clone(),
    );
    for side in ["Left", "Right"] {
        let hand = names
            .iter()
            .position(|n| *n == format!("{side}Hand"))
            .unwrap();
        names.push(format!("{side}HandIndex1"));
        parents.push(Some(hand));
        offsets.push(DVec3::new(0.05, 0.0, 0.0));
    }
    let src = Skeleton::new(names, parents, offsets).unwrap();
    let r = Retarget::new(&src, &target, None).unwrap();
    assert_eq!(r.map.convention, CONVENTIONS[0].name);
    let spine1 = manikin_smplx::joints::JOINT_NAMES
        .iter()
        .position(|n| *n == "spine1")
        .unwrap();
    assert_eq!(src.names[r.map.pairs[&spine1]], "LowerBack");
}

/// The same motion on a rig with oriented rest joints (offsets in each parent's rotated frame, clip rotations
/// relative to those rests) has the same joint positions and retargets to the same SMPL-X motion.
#[test]
fn oriented_rest_joints_retarget_like_plain_ones() {
    let target = smplx_skeleton();
    let plain = source(0, 1.0, DQuat::IDENTITY, false);
    let clip = motion(&plain, 20, 1.0, DQuat::IDENTITY);
    let n = plain.len();
    let rest: Vec<DQuat> = (0..n)
        .map(|j| {
            DQuat::from_scaled_axis(
                DVec3::new(0.7, -0.4 * j as f64, 0.3).normalize() * (0.2 + 0.1 * j as f64),
            )
        })
        .collect();
    // Offsets re-expressed in each parent's oriented rest frame, so the rest positions stay put.
    let mut oriented = plain.clone().with_rest_rotations(rest.clone()).unwrap();
    let rest_world = oriented.rest_world_rotations();
    for j in 1..n {
        let p = plain.parents[j].unwrap();
        oriented.offsets[j] = rest_world[p].inverse() * plain.offsets[j];
    }
    for (a, b) in plain.rest_positions().iter().zip(oriented.rest_positions()) {
        assert!(a.distance(b) < 1e-12);
    }
    // The clip's world rotations relative to rest, carried onto the oriented rig.
    let mut rotations = Vec::new();
    for f in 0..clip.frames() {
        let delta: Vec<DQuat> = clip.world(&plain, f).iter().map(|w| w.0).collect();
        let frame: Vec<DQuat> = (0..n).map(|j| delta[j] * rest_world[j]).collect();
        for j in 0..n {
            let parent = plain.parents[j].map_or(DQuat::IDENTITY, |p| frame[p]);
            rotations.push(rest[j].inverse() * parent.inverse() * frame[j]);
        }
    }
    let moved = Clip::new(clip.fps, n, rotations, clip.root.clone()).unwrap();
    let same_positions = |a: &Clip, sa: &Skeleton, b: &Clip, sb: &Skeleton, what: &str| {
        for f in [0, 7, 19] {
            for (p, q) in a.positions(sa, f).iter().zip(b.positions(sb, f)) {
                assert!(p.distance(q) < 1e-9, "{what}, frame {f}: {p} vs {q}");
            }
        }
    };
    same_positions(&clip, &plain, &moved, &oriented, "the rigs");
    let on_plain = Retarget::new(&plain, &target, None)
        .unwrap()
        .apply(&plain, &clip)
        .unwrap();
    let on_oriented = Retarget::new(&oriented, &target, None)
        .unwrap()
        .apply(&oriented, &moved)
        .unwrap();
    same_positions(&on_plain, &target, &on_oriented, &target, "retargeted");
    // Positions-only solving recovers the rig's own clip.
    let tracks: Vec<Vec<DVec3>> = (0..moved.frames())
        .map(|f| moved.positions(&oriented, f))
        .collect();
    let solved = Clip::from_positions(&oriented, &tracks, 30.0).unwrap();
    same_positions(
        &moved,
        &oriented,
        &solved,
        &oriented,
        "solved from positions",
    );
}
