//! Real files lack parts: trimmed and renamed copies of the built-in library's BVH (no hands, no head, a head
//! called `face`, no feet, Blender-style `.L`/`.R` names) still retarget; only a missing core is refused.

use manikin_animate::library::{self, Action, Variation};
use manikin_animate::{Clip, Error, Retarget, Skeleton};
use manikin_io::bvh::Bvh;

fn walk() -> Bvh {
    library::record(Action::Walk, Variation::default())
        .unwrap()
        .to_bvh()
}

/// `bvh` without the joints named in `drop` and everything below them; a parent left without children ends
/// in an End Site where the dropped joint was (as exporters write it).
fn trim(bvh: &Bvh, drop: &[&str]) -> Bvh {
    let n = bvh.joints.len();
    let mut gone = vec![false; n];
    for (j, joint) in bvh.joints.iter().enumerate() {
        gone[j] = drop.contains(&joint.name.as_str()) || joint.parent.is_some_and(|p| gone[p]);
    }
    let mut index = vec![usize::MAX; n];
    let mut joints = Vec::new();
    let mut first = 0;
    for (j, joint) in bvh.joints.iter().enumerate().filter(|(j, _)| !gone[*j]) {
        index[j] = joints.len();
        let mut kept = joint.clone();
        kept.parent = joint.parent.map(|p| index[p]);
        kept.first_channel = first;
        first += kept.channels.len();
        let children: Vec<usize> = (0..n)
            .filter(|&c| bvh.joints[c].parent == Some(j))
            .collect();
        if !children.is_empty() && children.iter().all(|&c| gone[c]) {
            kept.end_site.get_or_insert(bvh.joints[children[0]].offset);
        }
        joints.push(kept);
    }
    let per_frame: usize = bvh.joints.iter().map(|j| j.channels.len()).sum();
    let values = bvh
        .values
        .chunks(per_frame)
        .flat_map(|frame| {
            bvh.joints
                .iter()
                .enumerate()
                .filter(|(j, _)| !gone[*j])
                .flat_map(move |(_, joint)| {
                    frame[joint.first_channel..joint.first_channel + joint.channels.len()].to_vec()
                })
        })
        .collect();
    let trimmed = Bvh {
        joints,
        frame_time: bvh.frame_time,
        values,
    };
    // Through text and back: what a user's file would be.
    Bvh::parse(&trimmed.to_text()).unwrap()
}

fn renamed(bvh: &Bvh, names: &[(&str, &str)]) -> Bvh {
    let mut out = bvh.clone();
    for j in &mut out.joints {
        if let Some((_, new)) = names.iter().find(|(old, _)| *old == j.name) {
            j.name = new.to_string();
        }
    }
    out
}

struct Outcome {
    retarget: Retarget,
    undriven: Vec<String>,
    max_bone_deg: f64,
}

fn retarget(bvh: &Bvh) -> Result<Outcome, Error> {
    let model = manikin_smplx::builtin::model(&Default::default()).unwrap();
    let target = Skeleton::smplx(&model, &[]).unwrap();
    let (source, clip) = Clip::from_bvh(bvh).unwrap();
    let retarget = Retarget::new(&source, &target, None)?;
    let moved = retarget.apply(&source, &clip)?;
    let q = retarget.quality(&source, &clip, &moved);
    Ok(Outcome {
        undriven: retarget.map.unmapped(&target),
        retarget,
        max_bone_deg: q.max_bone_deg,
    })
}

#[test]
fn partial_skeletons_retarget_what_they_have() {
    let full = retarget(&walk()).unwrap();
    assert!(full.max_bone_deg < 10.0, "{}", full.max_bone_deg);
    let cases: [(&str, Bvh, &[&str]); 3] = [
        (
            "no hands",
            trim(&walk(), &["LeftHand", "RightHand"]),
            &["left_wrist", "right_wrist"],
        ),
        ("no head", trim(&walk(), &["Head"]), &["head"]),
        (
            "no feet",
            trim(&walk(), &["LeftFoot", "RightFoot"]),
            &["left_ankle", "right_ankle", "left_foot", "right_foot"],
        ),
    ];
    for (what, bvh, missing) in cases {
        let out = retarget(&bvh).unwrap_or_else(|e| panic!("{what}: {e}"));
        for m in missing {
            assert!(
                out.undriven.iter().any(|u| u == m),
                "{what}: {m} reported undriven"
            );
        }
        assert_eq!(
            out.retarget.axes, full.retarget.axes,
            "{what}: same up axis"
        );
        assert_eq!(
            out.retarget.units, full.retarget.units,
            "{what}: same units"
        );
        assert!(
            out.max_bone_deg < 10.0,
            "{what}: the bones there are follow the source ({:.1}°)",
            out.max_bone_deg
        );
    }
}

#[test]
fn a_lone_head_like_bone_is_the_head_and_blender_names_map() {
    let face = retarget(&renamed(&walk(), &[("Head", "face")])).unwrap();
    let (source, _) = Clip::from_bvh(&renamed(&walk(), &[("Head", "face")])).unwrap();
    let head = manikin_smplx::joints::JOINT_NAMES
        .iter()
        .position(|n| *n == "head")
        .unwrap();
    assert_eq!(
        face.retarget.map.pairs.get(&head),
        source.index("face").as_ref()
    );
    // A Rigify-like export: `.L`/`.R` names, the forearms ending in End Sites.
    let blender = renamed(
        &trim(&walk(), &["LeftHand", "RightHand"]),
        &[
            ("Hips", "DEF-hips"),
            ("Spine", "DEF-spine.002"),
            ("Spine1", "DEF-spine.003"),
            ("Head", "DEF-head"),
            ("LeftUpLeg", "DEF-thigh.L"),
            ("LeftLeg", "DEF-shin.L"),
            ("LeftFoot", "DEF-foot.L"),
            ("LeftToeBase", "DEF-toe.L"),
            ("RightUpLeg", "DEF-thigh.R"),
            ("RightLeg", "DEF-shin.R"),
            ("RightFoot", "DEF-foot.R"),
            ("RightToeBase", "DEF-toe.R"),
            ("LeftArm", "DEF-upper_arm.L"),
            ("LeftForeArm", "DEF-forearm.L"),
            ("RightArm", "DEF-upper_arm.R"),
            ("RightForeArm", "DEF-forearm.R"),
        ],
    );
    let out = retarget(&blender).unwrap();
    assert_eq!(out.retarget.map.convention, "Rigify");
    assert!(out.max_bone_deg < 10.0, "{:.1}°", out.max_bone_deg);
    assert!(out.undriven.iter().any(|u| u == "left_wrist"));
}

#[test]
fn only_a_missing_core_is_refused() {
    let err = retarget(&trim(&walk(), &["LeftForeArm"]))
        .err()
        .expect("no left elbow");
    match err {
        Error::UnknownSkeleton { unmapped, .. } => {
            assert!(unmapped.contains(&"left_elbow".to_string()), "{unmapped:?}")
        }
        other => panic!("{other}"),
    }
    let err = retarget(&trim(&walk(), &["Spine"]))
        .err()
        .expect("no spine");
    assert!(matches!(err, Error::UnknownSkeleton { .. }), "{err}");
}
