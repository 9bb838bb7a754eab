//! The built-in motion library (**synthetic**): parametric, deterministic clips of the ten UTKinect-Action3D
//! actions on a Kinect v1 20-joint skeleton, varied per "subject" (body proportions), speed, amplitude and
//! capture noise; as positions-only tracks (what a Kinect records) and as BVH with CMU/MotionBuilder names.

use glam::{DQuat, DVec3};
use manikin_io::bvh::{Bvh, Channel as BvhChannel, Joint as BvhJoint};
use manikin_rng::SplitMix64;

use crate::clip::{Clip, Skeleton};
use crate::Result;

/// The ten actions, in UTKinect-Action3D's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Action {
    /// Walking forward.
    Walk,
    /// Sitting down on an unseen chair.
    SitDown,
    /// Standing up from it.
    StandUp,
    /// Bending to pick something up.
    PickUp,
    /// Walking with both arms holding something.
    Carry,
    /// Throwing overhand with the right arm.
    Throw,
    /// Pushing forward with both arms.
    Push,
    /// Pulling back with both arms.
    Pull,
    /// Waving with raised hands.
    WaveHands,
    /// Clapping in front of the chest.
    ClapHands,
}

impl Action {
    /// All ten, in order.
    pub const ALL: [Action; 10] = [
        Action::Walk,
        Action::SitDown,
        Action::StandUp,
        Action::PickUp,
        Action::Carry,
        Action::Throw,
        Action::Push,
        Action::Pull,
        Action::WaveHands,
        Action::ClapHands,
    ];

    /// The label as `actionLabel.txt` spells it.
    pub fn label(self) -> &'static str {
        [
            "walk",
            "sitDown",
            "standUp",
            "pickUp",
            "carry",
            "throw",
            "push",
            "pull",
            "waveHands",
            "clapHands",
        ][self as usize]
    }

    /// The action of a label (as spelled in `actionLabel.txt`).
    pub fn from_label(label: &str) -> Option<Self> {
        Self::ALL
            .iter()
            .copied()
            .find(|a| a.label().eq_ignore_ascii_case(label))
    }
}

/// Kinect v1 joint names in the SDK's order.
pub const KINECT_JOINTS: [&str; 20] = [
    "HipCenter",
    "Spine",
    "ShoulderCenter",
    "Head",
    "ShoulderLeft",
    "ElbowLeft",
    "WristLeft",
    "HandLeft",
    "ShoulderRight",
    "ElbowRight",
    "WristRight",
    "HandRight",
    "HipLeft",
    "KneeLeft",
    "AnkleLeft",
    "FootLeft",
    "HipRight",
    "KneeRight",
    "AnkleRight",
    "FootRight",
];
/// Parent of each Kinect joint.
pub const KINECT_PARENTS: [Option<usize>; 20] = [
    None,
    Some(0),
    Some(1),
    Some(2),
    Some(2),
    Some(4),
    Some(5),
    Some(6),
    Some(2),
    Some(8),
    Some(9),
    Some(10),
    Some(0),
    Some(12),
    Some(13),
    Some(14),
    Some(0),
    Some(16),
    Some(17),
    Some(18),
];
/// The CMU/MotionBuilder names the BVH export gives the Kinect joints.
pub const KINECT_BVH_NAMES: [&str; 20] = [
    "Hips",
    "Spine",
    "Spine1",
    "Head",
    "LeftArm",
    "LeftForeArm",
    "LeftHand",
    "LeftHandEnd",
    "RightArm",
    "RightForeArm",
    "RightHand",
    "RightHandEnd",
    "LeftUpLeg",
    "LeftLeg",
    "LeftFoot",
    "LeftToeBase",
    "RightUpLeg",
    "RightLeg",
    "RightFoot",
    "RightToeBase",
];
/// The SMPL-X joint each Kinect joint is read back from (for matching generated animations).
pub const KINECT_FROM_SMPLX: [usize; 20] = [
    0, 6, 12, 15, 16, 18, 20, 28, 17, 19, 21, 43, 1, 4, 7, 10, 2, 5, 8, 11,
];

/// How one synthetic recording varies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variation {
    /// Subject number: fixes body proportions and personal style.
    pub subject: u32,
    /// Trial number: a different take by the same subject.
    pub trial: u32,
    /// Capture noise on every joint position (metres, standard deviation).
    pub noise_m: f64,
}

impl Default for Variation {
    /// The first subject's first take, without capture noise (the pipeline's built-in motion).
    fn default() -> Self {
        Self {
            subject: 1,
            trial: 1,
            noise_m: 0.0,
        }
    }
}

/// A subject's body: scale of the whole, of the arms, of the legs.
fn subject_skeleton(subject: u32) -> Skeleton {
    let mut r = SplitMix64::new(0xB0D1_0000 + u64::from(subject));
    let (s, arm, leg) = (
        r.uniform(0.88, 1.1),
        r.uniform(0.94, 1.06),
        r.uniform(0.94, 1.06),
    );
    let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z) * s;
    let offsets = vec![
        v(0.0, 0.95 * leg, 0.0),
        v(0.0, 0.20, -0.01),
        v(0.0, 0.25, 0.0),
        v(0.0, 0.18, 0.01),
        v(0.17, -0.03, 0.0),
        v(0.27 * arm, 0.0, 0.0),
        v(0.25 * arm, 0.0, 0.0),
        v(0.08, 0.0, 0.0),
        v(-0.17, -0.03, 0.0),
        v(-0.27 * arm, 0.0, 0.0),
        v(-0.25 * arm, 0.0, 0.0),
        v(-0.08, 0.0, 0.0),
        v(0.09, -0.06, 0.0),
        v(0.0, -0.42 * leg, 0.0),
        v(0.0, -0.41 * leg, 0.0),
        v(0.0, -0.05, 0.11),
        v(-0.09, -0.06, 0.0),
        v(0.0, -0.42 * leg, 0.0),
        v(0.0, -0.41 * leg, 0.0),
        v(0.0, -0.05, 0.11),
    ];
    Skeleton::new(
        KINECT_JOINTS.iter().map(|s| s.to_string()).collect(),
        KINECT_PARENTS.to_vec(),
        offsets,
    )
    .expect("a valid skeleton")
}

/// The Kinect skeleton of a subject (T-pose rest, metres), for [`Clip::from_positions`].
pub fn kinect_skeleton(subject: u32) -> Skeleton {
    subject_skeleton(subject)
}

/// One synthetic recording: joint rotations on the subject's Kinect skeleton and the tracked positions.
#[derive(Clone, Debug)]
pub struct Recording {
    /// The action performed.
    pub action: Action,
    /// Its variation.
    pub variation: Variation,
    /// The subject's skeleton (T-pose rest).
    pub skeleton: Skeleton,
    /// The noise-free rotational motion.
    pub clip: Clip,
    /// Joint positions as a Kinect would track them (noise added), 20 per frame.
    pub positions: Vec<Vec<DVec3>>,
}

const FPS: f64 = 30.0;

fn rx(a: f64) -> DQuat {
    DQuat::from_rotation_x(a)
}
fn ry(a: f64) -> DQuat {
    DQuat::from_rotation_y(a)
}
fn rz(a: f64) -> DQuat {
    DQuat::from_rotation_z(a)
}
fn smooth01(x: f64) -> f64 {
    let t = x.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Joint angles of a pose, by body part (radians).
#[derive(Clone, Copy, Default)]
struct Pose {
    lean: f64,     // trunk forward bend
    twist: f64,    // trunk yaw
    hip: [f64; 2], // flexion (forward) left, right
    knee: [f64; 2],
    /// Shoulder: lowering from the T-pose (0 = arm out, 1.4 = arm down), forward flexion, per side.
    arm_down: [f64; 2],
    arm_fwd: [f64; 2],
    elbow: [f64; 2],
}

fn local_rotations(p: &Pose) -> Vec<DQuat> {
    let mut q = vec![DQuat::IDENTITY; 20];
    q[1] = rx(p.lean * 0.5) * ry(p.twist * 0.5);
    q[2] = rx(p.lean * 0.5) * ry(p.twist * 0.5);
    for side in 0..2 {
        let sign = if side == 0 { 1.0 } else { -1.0 };
        let (shoulder, elbow, hip, knee) = if side == 0 {
            (4, 5, 12, 13)
        } else {
            (8, 9, 16, 17)
        };
        // Lower the arm (about z, toward −y), then swing it forward (about y, toward +z).
        q[shoulder] = ry(-sign * p.arm_fwd[side]) * rz(-sign * p.arm_down[side]);
        q[elbow] = ry(-sign * p.elbow[side]);
        q[hip] = rx(-p.hip[side]);
        q[knee] = rx(p.knee[side]);
    }
    q
}

/// Pose and root offset of `action` at phase `u ∈ [0, 1]` (cycles within for periodic actions), with
/// amplitude `a` and the subject's style `style ∈ [−1, 1]`.
fn action_pose(action: Action, u: f64, a: f64, style: f64) -> (Pose, DVec3) {
    use std::f64::consts::{PI, TAU};
    let down = 1.35;
    let mut p = Pose {
        arm_down: [down, down],
        elbow: [0.15, 0.15],
        ..Default::default()
    };
    let mut root = DVec3::ZERO;
    match action {
        Action::Walk | Action::Carry => {
            let w = TAU * 2.0 * u;
            let stride = 0.45 * a;
            p.hip = [stride * w.sin(), -stride * w.sin()];
            p.knee = [
                0.6 * a * (w + 1.2).sin().max(0.0),
                0.6 * a * (w + 1.2 + PI).sin().max(0.0),
            ];
            root = DVec3::new(0.0, 0.02 * (2.0 * w).cos(), 1.2 * u * (0.9 + 0.2 * a));
            if action == Action::Walk {
                p.arm_fwd = [-0.35 * a * w.sin(), 0.35 * a * w.sin()];
            } else {
                p.arm_down = [0.9, 0.9];
                p.arm_fwd = [1.0 + 0.1 * style, 1.0 + 0.1 * style];
                p.elbow = [1.1 * a, 1.1 * a];
            }
        }
        Action::SitDown | Action::StandUp => {
            let s = if action == Action::SitDown {
                smooth01(u * 1.2)
            } else {
                1.0 - smooth01(u * 1.2)
            };
            let lean = (PI * s).sin() * 0.5 * a;
            p.hip = [1.45 * s + lean, 1.45 * s + lean];
            p.knee = [1.55 * s, 1.55 * s];
            p.lean = lean;
            p.arm_fwd = [0.4 * s, 0.4 * s];
            root = DVec3::new(0.0, -0.42 * s, -0.18 * s);
        }
        Action::PickUp => {
            let s = (PI * u).sin().powi(2);
            p.lean = 1.25 * a * s;
            p.hip = [0.4 * s, 0.4 * s];
            p.knee = [0.7 * s, 0.7 * s];
            p.arm_down = [down, down - 0.2 * s];
            p.arm_fwd = [0.2 * s, 1.1 * s];
            root = DVec3::new(0.0, -0.12 * s, -0.08 * s);
        }
        Action::Throw => {
            // Wind up (arm raised back), then a fast forward swing, stepping onto the left leg.
            let wind = smooth01(u / 0.45);
            let swing = smooth01((u - 0.45) / 0.2);
            p.arm_down[1] = down - (down + 0.6) * wind + 0.9 * swing;
            p.arm_fwd[1] = -0.7 * wind * (1.0 - swing) + 1.3 * a * swing;
            p.elbow[1] = 1.4 * wind * (1.0 - swing) + 0.2;
            p.twist = -0.5 * a * wind + 0.7 * a * swing;
            p.hip = [0.35 * swing, -0.2 * swing];
            p.lean = 0.3 * swing;
            root = DVec3::new(0.0, 0.0, 0.25 * swing);
        }
        Action::Push | Action::Pull => {
            // Two strokes: arms extend forward from the chest (push) or are drawn back to it (pull).
            let phase = (TAU * 2.0 * u).sin() * 0.5 + 0.5;
            let out = if action == Action::Push {
                phase
            } else {
                1.0 - phase
            };
            p.arm_down = [0.35, 0.35];
            p.arm_fwd = [1.15 + 0.1 * style, 1.15 + 0.1 * style];
            p.elbow = [1.6 * a * (1.0 - out) + 0.05, 1.6 * a * (1.0 - out) + 0.05];
            let sign = if action == Action::Push { 1.0 } else { -1.0 };
            p.lean = sign * 0.2 * out;
            root = DVec3::new(0.0, 0.0, sign * 0.08 * out);
        }
        Action::WaveHands => {
            let w = (TAU * 3.0 * u).sin();
            let both = style > 0.0;
            p.arm_down[1] = -0.9;
            p.elbow[1] = 0.9 + 0.5 * a * w;
            p.arm_fwd[1] = 0.3;
            if both {
                p.arm_down[0] = -0.9;
                p.elbow[0] = 0.9 - 0.5 * a * w;
                p.arm_fwd[0] = 0.3;
            }
        }
        Action::ClapHands => {
            let w = (TAU * 4.0 * u).cos() * 0.5 + 0.5; // 1 = hands apart, 0 = together
            p.arm_down = [0.25, 0.25];
            p.arm_fwd = [1.2 + 0.35 * a * (1.0 - w), 1.2 + 0.35 * a * (1.0 - w)];
            p.elbow = [0.7 * w + 0.4, 0.7 * w + 0.4];
        }
    }
    (p, root)
}

/// One synthetic recording of `action` (deterministic in the variation).
///
/// # Errors
/// Only if the generated clip failed [`Clip::new`]'s checks ([`Error::Value`](crate::Error::Value) /
/// [`Error::Shape`](crate::Error::Shape)), which the built-in actions pass.
pub fn record(action: Action, v: Variation) -> Result<Recording> {
    let skeleton = subject_skeleton(v.subject);
    let mut style_rng = SplitMix64::new(0x57_1E00 + u64::from(v.subject));
    let style = style_rng.uniform(-1.0, 1.0);
    let mut take = SplitMix64::new(
        ((u64::from(v.subject) << 32) | (u64::from(v.trial) << 8) | action as u64) ^ 0xACE0_0000,
    );
    let speed = style_rng.uniform(0.85, 1.15) * take.uniform(0.92, 1.08);
    let amplitude = style_rng.uniform(0.85, 1.15) * take.uniform(0.92, 1.08);
    let seconds = match action {
        Action::Walk | Action::Carry => 3.0,
        Action::WaveHands | Action::ClapHands | Action::Push | Action::Pull => 2.5,
        _ => 2.0,
    } / speed;
    let frames = (seconds * FPS).round() as usize;
    let yaw = take.uniform(-0.3, 0.3);
    let start = DVec3::new(take.uniform(-0.3, 0.3), 0.0, take.uniform(-0.3, 0.3));
    let heading = DQuat::from_rotation_y(yaw);
    let mut rotations = Vec::with_capacity(frames * 20);
    let mut root = Vec::with_capacity(frames);
    // The floor: the lowest foot joint at rest. Every frame stands on it (the lowest foot touches it).
    let rest = skeleton.rest_positions();
    let feet = [14, 15, 18, 19];
    let floor = feet
        .iter()
        .map(|&j| rest[j].y)
        .fold(f64::INFINITY, f64::min);
    for f in 0..frames {
        let u = f as f64 / (frames - 1) as f64;
        let (pose, offset) = action_pose(action, u, amplitude, style);
        let mut q = local_rotations(&pose);
        q[0] = heading * q[0];
        let mut r = start + skeleton.offsets[0] + heading * offset;
        let lowest = skeleton
            .world(&q, r)
            .iter()
            .enumerate()
            .filter(|(j, _)| feet.contains(j))
            .map(|(_, w)| w.1.y)
            .fold(f64::INFINITY, f64::min);
        r.y += floor - lowest;
        rotations.extend(q);
        root.push(r);
    }
    let clip = Clip::new(FPS, 20, rotations, root)?;
    let mut noise = SplitMix64::new(take.next_u64());
    let positions = (0..frames)
        .map(|f| {
            clip.positions(&skeleton, f)
                .into_iter()
                .map(|p| p + DVec3::new(noise.normal(), noise.normal(), noise.normal()) * v.noise_m)
                .collect()
        })
        .collect();
    Ok(Recording {
        action,
        variation: v,
        skeleton,
        clip,
        positions,
    })
}

impl Recording {
    /// The noise-free motion as BVH: the subject's Kinect skeleton with CMU/MotionBuilder joint names, ZXY Euler
    /// channels (the root with positions), metres, Y up.
    pub fn to_bvh(&self) -> Bvh {
        let mut joints = Vec::with_capacity(20);
        let mut first = 0;
        for j in 0..20 {
            let channels = if j == 0 {
                vec![
                    BvhChannel::Xposition,
                    BvhChannel::Yposition,
                    BvhChannel::Zposition,
                    BvhChannel::Zrotation,
                    BvhChannel::Xrotation,
                    BvhChannel::Yrotation,
                ]
            } else {
                vec![
                    BvhChannel::Zrotation,
                    BvhChannel::Xrotation,
                    BvhChannel::Yrotation,
                ]
            };
            let n = channels.len();
            let leaf = !KINECT_PARENTS.contains(&Some(j));
            joints.push(BvhJoint {
                name: KINECT_BVH_NAMES[j].to_string(),
                parent: KINECT_PARENTS[j],
                offset: if j == 0 {
                    DVec3::ZERO
                } else {
                    self.skeleton.offsets[j]
                },
                channels,
                end_site: leaf.then(|| self.skeleton.offsets[j].normalize_or_zero() * 0.05),
                first_channel: first,
            });
            first += n;
        }
        let mut values = Vec::with_capacity(self.clip.frames() * first);
        for f in 0..self.clip.frames() {
            for j in 0..20 {
                if j == 0 {
                    values.extend(self.clip.root[f].to_array());
                }
                let (z, x, y) = self.clip.frame(f)[j].to_euler(glam::EulerRot::ZXY);
                values.extend([z.to_degrees(), x.to_degrees(), y.to_degrees()]);
            }
        }
        Bvh {
            joints,
            frame_time: 1.0 / self.clip.fps,
            values,
        }
    }
}

/// The whole synthetic data set: `subjects × 10 actions × trials` recordings.
///
/// # Errors
/// As [`record`].
pub fn dataset(subjects: u32, trials: u32, noise_m: f64) -> Result<Vec<Recording>> {
    let mut out = Vec::new();
    for subject in 1..=subjects {
        for &action in &Action::ALL {
            for trial in 1..=trials {
                out.push(record(
                    action,
                    Variation {
                        subject,
                        trial,
                        noise_m,
                    },
                )?);
            }
        }
    }
    Ok(out)
}

/// A rest skeleton for positions-only Kinect tracks: the T-pose bone directions of [`kinect_skeleton`] with
/// the median bone lengths observed in `positions` (20 joints per frame), root at the median pelvis height.
///
/// # Errors
/// [`Error::Shape`](crate::Error::Shape) when `positions` is empty or a frame does not hold 20 joints;
/// [`Error::Value`](crate::Error::Value) when the median bone lengths or pelvis height are not finite.
pub fn kinect_rest_from_positions(positions: &[Vec<DVec3>]) -> Result<Skeleton> {
    let template = subject_skeleton(0);
    if positions.is_empty() || positions.iter().any(|p| p.len() != 20) {
        return Err(crate::error::shape_error(
            "Kinect frames",
            "20 joints per frame, at least one frame",
            "other",
        ));
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut offsets = template.offsets.clone();
    for j in 1..20 {
        let p = KINECT_PARENTS[j].expect("non-root");
        let length = median(positions.iter().map(|f| (f[j] - f[p]).length()).collect());
        offsets[j] = template.offsets[j].normalize() * length;
    }
    offsets[0] = DVec3::new(0.0, median(positions.iter().map(|f| f[0].y).collect()), 0.0);
    Skeleton::new(template.names.clone(), template.parents.clone(), offsets)
}
