//! Joint and keypoint names, the SMPL-X kinematic tree and the OpenPose correspondences, as the reference
//! package numbers them (output `joints` of a forward pass: 55 skeleton joints, 21 vertex joints, 51 static face
//! landmarks, optionally 17 contour landmarks).

/// Number of skeleton joints of SMPL-X, root included.
pub const NUM_JOINTS: usize = 55;
/// Joints driven by `body_pose` (after the root).
pub const NUM_BODY_JOINTS: usize = 21;
/// Joints per hand.
pub const NUM_HAND_JOINTS: usize = 15;
/// Index of the neck joint (start of the head chain used by the face contour).
pub const NECK: usize = 12;
/// Left and right wrist joints.
pub const WRISTS: [usize; 2] = [20, 21];
/// Number of output keypoints without / with the 17 face-contour landmarks.
pub const NUM_KEYPOINTS: [usize; 2] = [127, 144];

/// The 55 skeleton joints in SMPL-X order.
pub const JOINT_NAMES: [&str; 55] = [
    "pelvis",
    "left_hip",
    "right_hip",
    "spine1",
    "left_knee",
    "right_knee",
    "spine2",
    "left_ankle",
    "right_ankle",
    "spine3",
    "left_foot",
    "right_foot",
    "neck",
    "left_collar",
    "right_collar",
    "head",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "jaw",
    "left_eye_smplhf",
    "right_eye_smplhf",
    "left_index1",
    "left_index2",
    "left_index3",
    "left_middle1",
    "left_middle2",
    "left_middle3",
    "left_pinky1",
    "left_pinky2",
    "left_pinky3",
    "left_ring1",
    "left_ring2",
    "left_ring3",
    "left_thumb1",
    "left_thumb2",
    "left_thumb3",
    "right_index1",
    "right_index2",
    "right_index3",
    "right_middle1",
    "right_middle2",
    "right_middle3",
    "right_pinky1",
    "right_pinky2",
    "right_pinky3",
    "right_ring1",
    "right_ring2",
    "right_ring3",
    "right_thumb1",
    "right_thumb2",
    "right_thumb3",
];

/// Parent of each skeleton joint (`None` for the root), the SMPL-X `kintree_table[0]`.
pub const PARENTS: [Option<u8>; 55] = [
    None,
    Some(0),
    Some(0),
    Some(0),
    Some(1),
    Some(2),
    Some(3),
    Some(4),
    Some(5),
    Some(6),
    Some(7),
    Some(8),
    Some(9),
    Some(9),
    Some(9),
    Some(12),
    Some(13),
    Some(14),
    Some(16),
    Some(17),
    Some(18),
    Some(19),
    Some(15),
    Some(15),
    Some(15),
    Some(20),
    Some(25),
    Some(26),
    Some(20),
    Some(28),
    Some(29),
    Some(20),
    Some(31),
    Some(32),
    Some(20),
    Some(34),
    Some(35),
    Some(20),
    Some(37),
    Some(38),
    Some(21),
    Some(40),
    Some(41),
    Some(21),
    Some(43),
    Some(44),
    Some(21),
    Some(46),
    Some(47),
    Some(21),
    Some(49),
    Some(50),
    Some(21),
    Some(52),
    Some(53),
];

/// The 21 keypoints picked from vertices (output joints 55..76): face, feet, fingertips.
pub const VERTEX_JOINT_NAMES: [&str; 21] = [
    "nose",
    "right_eye",
    "left_eye",
    "right_ear",
    "left_ear",
    "left_big_toe",
    "left_small_toe",
    "left_heel",
    "right_big_toe",
    "right_small_toe",
    "right_heel",
    "left_thumb",
    "left_index",
    "left_middle",
    "left_ring",
    "left_pinky",
    "right_thumb",
    "right_index",
    "right_middle",
    "right_ring",
    "right_pinky",
];

/// The vertex each of [`VERTEX_JOINT_NAMES`] is picked from in the official SMPL-X mesh (10,475 vertices).
pub const SMPLX_VERTEX_JOINT_IDS: [u32; 21] = [
    9120, 9929, 9448, 616, 6, 5770, 5780, 8846, 8463, 8474, 8635, 5361, 4933, 5058, 5169, 5286,
    8079, 7669, 7794, 7905, 8022,
];

/// The vertices of [`VERTEX_JOINT_NAMES`] in the official SMPL and SMPL+H mesh (6,890 vertices).
pub const SMPLH_VERTEX_JOINT_IDS: [u32; 21] = [
    332, 6260, 2800, 4071, 583, 3216, 3226, 3387, 6617, 6624, 6787, 2746, 2319, 2445, 2556, 2673,
    6191, 5782, 5905, 6016, 6133,
];

/// The 51 static face landmarks (output joints 76..127).
pub const LANDMARK_NAMES: [&str; 51] = [
    "right_eye_brow1",
    "right_eye_brow2",
    "right_eye_brow3",
    "right_eye_brow4",
    "right_eye_brow5",
    "left_eye_brow5",
    "left_eye_brow4",
    "left_eye_brow3",
    "left_eye_brow2",
    "left_eye_brow1",
    "nose1",
    "nose2",
    "nose3",
    "nose4",
    "right_nose_2",
    "right_nose_1",
    "nose_middle",
    "left_nose_1",
    "left_nose_2",
    "right_eye1",
    "right_eye2",
    "right_eye3",
    "right_eye4",
    "right_eye5",
    "right_eye6",
    "left_eye4",
    "left_eye3",
    "left_eye2",
    "left_eye1",
    "left_eye6",
    "left_eye5",
    "right_mouth_1",
    "right_mouth_2",
    "right_mouth_3",
    "mouth_top",
    "left_mouth_3",
    "left_mouth_2",
    "left_mouth_1",
    "left_mouth_5",
    "left_mouth_4",
    "mouth_bottom",
    "right_mouth_4",
    "right_mouth_5",
    "right_lip_1",
    "right_lip_2",
    "lip_top",
    "left_lip_2",
    "left_lip_1",
    "left_lip_3",
    "lip_bottom",
    "right_lip_3",
];

/// The 17 face-contour landmarks (output joints 127..144, with `use_face_contour`).
pub const CONTOUR_NAMES: [&str; 17] = [
    "right_contour_1",
    "right_contour_2",
    "right_contour_3",
    "right_contour_4",
    "right_contour_5",
    "right_contour_6",
    "right_contour_7",
    "right_contour_8",
    "contour_middle",
    "left_contour_8",
    "left_contour_7",
    "left_contour_6",
    "left_contour_5",
    "left_contour_4",
    "left_contour_3",
    "left_contour_2",
    "left_contour_1",
];

/// Plausible ranges (radians, per axis x, y, z) of the 21 body joints' axis-angle rotations for a body in the
/// SMPL-X rest pose (T-pose, facing +Z): knees flex about +x, elbows about −y (left) / +y (right), the spine and
/// neck turn little. Used by [`crate::builtin::sample_params`] and, as a Gaussian (mean = midpoint,
/// σ = half-range), by the fitting pose prior.
pub const BODY_POSE_RANGES: [[(f64, f64); 3]; 21] = [
    [(-0.8, 0.2), (-0.2, 0.2), (-0.1, 0.4)],     // left hip
    [(-0.8, 0.2), (-0.2, 0.2), (-0.4, 0.1)],     // right hip
    [(-0.1, 0.1), (-0.1, 0.1), (-0.1, 0.1)],     // spine1
    [(0.0, 1.0), (-0.05, 0.05), (-0.05, 0.05)],  // left knee
    [(0.0, 1.0), (-0.05, 0.05), (-0.05, 0.05)],  // right knee
    [(-0.1, 0.1), (-0.1, 0.1), (-0.1, 0.1)],     // spine2
    [(-0.2, 0.2), (-0.1, 0.1), (-0.1, 0.1)],     // left ankle
    [(-0.2, 0.2), (-0.1, 0.1), (-0.1, 0.1)],     // right ankle
    [(-0.1, 0.1), (-0.1, 0.1), (-0.1, 0.1)],     // spine3
    [(-0.1, 0.1), (-0.05, 0.05), (-0.05, 0.05)], // left foot
    [(-0.1, 0.1), (-0.05, 0.05), (-0.05, 0.05)], // right foot
    [(-0.15, 0.15), (-0.15, 0.15), (-0.1, 0.1)], // neck
    [(-0.1, 0.1), (-0.1, 0.1), (-0.1, 0.1)],     // left collar
    [(-0.1, 0.1), (-0.1, 0.1), (-0.1, 0.1)],     // right collar
    [(-0.2, 0.2), (-0.3, 0.3), (-0.1, 0.1)],     // head
    [(-0.5, 0.5), (-0.6, 0.4), (-1.0, 0.4)],     // left shoulder (z < 0 lowers the arm)
    [(-0.5, 0.5), (-0.4, 0.6), (-0.4, 1.0)],     // right shoulder
    [(-0.1, 0.1), (-1.4, 0.0), (-0.1, 0.1)],     // left elbow (flexes about −y)
    [(-0.1, 0.1), (0.0, 1.4), (-0.1, 0.1)],      // right elbow
    [(-0.3, 0.3), (-0.3, 0.3), (-0.4, 0.4)],     // left wrist
    [(-0.3, 0.3), (-0.3, 0.3), (-0.4, 0.4)],     // right wrist
];

/// Output keypoint of each OpenPose BODY_25 point (SMPLify-X's `smpl_to_openpose`).
pub const OPENPOSE_BODY25: [u8; 25] = [
    55, 12, 17, 19, 21, 16, 18, 20, 0, 2, 5, 8, 1, 4, 7, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65,
];
/// BODY_25 points SMPLify-X gives weight 0 (OpenPose's neck and hips sit elsewhere than SMPL-X's joints).
pub const OPENPOSE_BODY25_IGNORED: [usize; 3] = [1, 9, 12];
/// Output keypoint of each of the 21 OpenPose left-hand points.
pub const OPENPOSE_LEFT_HAND: [u8; 21] = [
    20, 37, 38, 39, 66, 25, 26, 27, 67, 28, 29, 30, 68, 34, 35, 36, 69, 31, 32, 33, 70,
];
/// Output keypoint of each of the 21 OpenPose right-hand points.
pub const OPENPOSE_RIGHT_HAND: [u8; 21] = [
    21, 52, 53, 54, 71, 40, 41, 42, 72, 43, 44, 45, 73, 49, 50, 51, 74, 46, 47, 48, 75,
];
/// OpenPose face points 17..68 are the 51 static landmarks (output keypoints 76..127).
pub const OPENPOSE_FACE_FIRST: usize = 17;

/// The name of output keypoint `index` (127 or 144 in all), or `None` past the end.
pub fn keypoint_name(index: usize) -> Option<&'static str> {
    let tables: [&[&str]; 4] = [
        &JOINT_NAMES,
        &VERTEX_JOINT_NAMES,
        &LANDMARK_NAMES,
        &CONTOUR_NAMES,
    ];
    let mut i = index;
    for t in tables {
        if i < t.len() {
            return Some(t[i]);
        }
        i -= t.len();
    }
    None
}

/// The index of an output keypoint by name (skeleton joints, vertex joints, landmarks, contour).
///
/// # Errors
/// [`Error::Unknown`](crate::Error::Unknown) when no keypoint has that name.
pub fn keypoint_index(name: &str) -> crate::Result<usize> {
    (0..NUM_KEYPOINTS[1])
        .find(|&i| keypoint_name(i) == Some(name))
        .ok_or_else(|| crate::Error::Unknown {
            what: "keypoint",
            name: name.to_string(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_tree_are_consistent() {
        assert_eq!(keypoint_index("left_wrist").unwrap(), 20);
        assert_eq!(keypoint_index("nose").unwrap(), 55);
        assert_eq!(keypoint_index("right_eye_brow1").unwrap(), 76);
        assert_eq!(keypoint_index("left_contour_1").unwrap(), 143);
        assert!(keypoint_index("tail").is_err());
        assert!(keypoint_name(144).is_none());
        for (i, p) in PARENTS.iter().enumerate().skip(1) {
            assert!((p.unwrap() as usize) < i);
        }
    }
}
