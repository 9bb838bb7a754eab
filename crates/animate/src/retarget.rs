//! Retargeting motion onto the SMPL-X skeleton: joint-name maps for the common conventions, up-axis and unit
//! detection, rest-pose alignment by global-rotation transfer, root translation scaled by the leg-length ratio.

use std::collections::BTreeMap;

use glam::{DQuat, DVec3};

use crate::clip::{kabsch_rotation, Clip, Skeleton};
use crate::{Error, Result};

/// SMPL-X joints 0–21 (pelvis to wrists): the body, without jaw, eyes and fingers.
const BODY_JOINTS: usize = 22;

/// SMPL-X joints every map must reach: the core of the body (hips, both legs to the knee, both arms to the
/// elbow), and one of [`SPINE`]. Hands, feet and the head may be missing: they stay at rest relative to their
/// parent, and [`JointMap::unmapped`] lists them.
pub const REQUIRED: [&str; 9] = [
    "pelvis",
    "left_hip",
    "right_hip",
    "left_knee",
    "right_knee",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
];

/// The spine joints; a map must reach at least one.
pub const SPINE: [&str; 3] = ["spine1", "spine2", "spine3"];

/// The highest joints that tell where "up" is, best first.
const TOPS: [&str; 5] = ["head", "neck", "spine3", "spine2", "spine1"];

/// SMPL-X joint index of a name it has.
fn smplx_index(name: &str) -> usize {
    manikin_smplx::joints::JOINT_NAMES
        .iter()
        .position(|n| *n == name)
        .expect("an SMPL-X joint name")
}

/// A naming convention: for each SMPL-X joint, the source names that mean it (compared after [`normalize`]).
pub struct Convention {
    /// The convention's name.
    pub name: &'static str,
    /// `(SMPL-X joint, source names)`; `{s}` stands for the side (`Left`/`Right`, `l`/`r`, …, see `sides`).
    pub joints: &'static [(&'static str, &'static [&'static str])],
    /// How the side is spelled: (left, right).
    pub sides: (&'static str, &'static str),
}

/// The built-in conventions, tried in order.
pub const CONVENTIONS: &[Convention] = &[
    Convention {
        name: "CMU/MotionBuilder BVH",
        sides: ("Left", "Right"),
        joints: &[
            ("pelvis", &["Hips"]),
            ("{s}_hip", &["{s}UpLeg"]),
            ("{s}_knee", &["{s}Leg"]),
            ("{s}_ankle", &["{s}Foot"]),
            ("{s}_foot", &["{s}ToeBase"]),
            ("spine1", &["LowerBack"]),
            ("spine2", &["Spine"]),
            ("spine3", &["Spine1"]),
            ("neck", &["Neck", "Neck1"]),
            ("head", &["Head"]),
            ("{s}_collar", &["{s}Shoulder"]),
            ("{s}_shoulder", &["{s}Arm"]),
            ("{s}_elbow", &["{s}ForeArm"]),
            ("{s}_wrist", &["{s}Hand"]),
        ],
    },
    Convention {
        name: "Mixamo / Hips-LeftUpLeg-Spine2",
        sides: ("Left", "Right"),
        joints: &[
            ("pelvis", &["Hips"]),
            ("{s}_hip", &["{s}UpLeg"]),
            ("{s}_knee", &["{s}Leg"]),
            ("{s}_ankle", &["{s}Foot"]),
            ("{s}_foot", &["{s}ToeBase", "{s}Toe"]),
            ("spine1", &["Spine"]),
            ("spine2", &["Spine1"]),
            ("spine3", &["Spine2"]),
            ("neck", &["Neck"]),
            ("head", &["Head"]),
            ("{s}_collar", &["{s}Shoulder"]),
            ("{s}_shoulder", &["{s}Arm"]),
            ("{s}_elbow", &["{s}ForeArm"]),
            ("{s}_wrist", &["{s}Hand"]),
            ("{s}_index1", &["{s}HandIndex1"]),
            ("{s}_index2", &["{s}HandIndex2"]),
            ("{s}_index3", &["{s}HandIndex3"]),
            ("{s}_middle1", &["{s}HandMiddle1"]),
            ("{s}_middle2", &["{s}HandMiddle2"]),
            ("{s}_middle3", &["{s}HandMiddle3"]),
            ("{s}_ring1", &["{s}HandRing1"]),
            ("{s}_ring2", &["{s}HandRing2"]),
            ("{s}_ring3", &["{s}HandRing3"]),
            ("{s}_pinky1", &["{s}HandPinky1"]),
            ("{s}_pinky2", &["{s}HandPinky2"]),
            ("{s}_pinky3", &["{s}HandPinky3"]),
            ("{s}_thumb1", &["{s}HandThumb1"]),
            ("{s}_thumb2", &["{s}HandThumb2"]),
            ("{s}_thumb3", &["{s}HandThumb3"]),
        ],
    },
    Convention {
        name: "CMU ASF",
        sides: ("l", "r"),
        joints: &[
            ("pelvis", &["root", "hips"]),
            ("{s}_hip", &["{s}femur"]),
            ("{s}_knee", &["{s}tibia"]),
            ("{s}_ankle", &["{s}foot"]),
            ("{s}_foot", &["{s}toes"]),
            ("spine1", &["lowerback"]),
            ("spine2", &["upperback"]),
            ("spine3", &["thorax"]),
            ("neck", &["lowerneck"]),
            ("head", &["head"]),
            ("{s}_collar", &["{s}clavicle"]),
            ("{s}_shoulder", &["{s}humerus"]),
            ("{s}_elbow", &["{s}radius"]),
            ("{s}_wrist", &["{s}wrist"]),
        ],
    },
    Convention {
        name: "Hips/Chest/LeftCollar/LeftShoulder/LeftElbow/LeftWrist/LeftHip/LeftKnee/LeftAnkle",
        sides: ("Left", "Right"),
        joints: &[
            ("pelvis", &["Hips"]),
            ("{s}_hip", &["{s}Hip"]),
            ("{s}_knee", &["{s}Knee"]),
            ("{s}_ankle", &["{s}Ankle"]),
            ("{s}_foot", &["{s}Toe"]),
            ("spine2", &["Chest"]),
            ("spine3", &["Chest2"]),
            ("neck", &["Neck"]),
            ("head", &["Head"]),
            ("{s}_collar", &["{s}Collar"]),
            ("{s}_shoulder", &["{s}Shoulder"]),
            ("{s}_elbow", &["{s}Elbow"]),
            ("{s}_wrist", &["{s}Wrist"]),
        ],
    },
    Convention {
        name: "Rigify",
        sides: (".L", ".R"),
        joints: &[
            ("pelvis", &["spine", "hips"]),
            ("{s}_hip", &["thigh{s}"]),
            ("{s}_knee", &["shin{s}"]),
            ("{s}_ankle", &["foot{s}"]),
            ("{s}_foot", &["toe{s}"]),
            ("spine1", &["spine.001"]),
            ("spine2", &["spine.002"]),
            ("spine3", &["spine.003"]),
            ("neck", &["spine.004", "neck"]),
            ("head", &["spine.006", "head"]),
            ("{s}_collar", &["shoulder{s}"]),
            ("{s}_shoulder", &["upper_arm{s}"]),
            ("{s}_elbow", &["forearm{s}"]),
            ("{s}_wrist", &["hand{s}"]),
        ],
    },
    Convention {
        name: "Kinect v1 (20 joints)",
        sides: ("Left", "Right"),
        joints: &[
            ("pelvis", &["HipCenter"]),
            ("{s}_hip", &["Hip{s}"]),
            ("{s}_knee", &["Knee{s}"]),
            ("{s}_ankle", &["Ankle{s}"]),
            ("{s}_foot", &["Foot{s}"]),
            ("spine2", &["Spine"]),
            ("spine3", &["ShoulderCenter"]),
            ("head", &["Head"]),
            ("{s}_shoulder", &["Shoulder{s}"]),
            ("{s}_elbow", &["Elbow{s}"]),
            ("{s}_wrist", &["Wrist{s}"]),
            ("{s}_middle1", &["Hand{s}"]),
        ],
    },
];

/// A name compared across conventions: lower case, namespace (`mixamorig:`) and `DEF-` prefixes dropped,
/// separators removed except the `.` of Rigify's side suffix.
pub fn normalize(name: &str) -> String {
    let name = name.rsplit(':').next().unwrap_or(name);
    let name = name
        .strip_prefix("DEF-")
        .or_else(|| name.strip_prefix("ORG-"))
        .unwrap_or(name);
    name.chars()
        .filter(|c| !matches!(c, '_' | ' ' | '-'))
        .flat_map(char::to_lowercase)
        .collect()
}

/// Which source joint drives which SMPL-X joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointMap {
    /// The convention's name (or "user map").
    pub convention: String,
    /// `target (SMPL-X) joint index → source joint index`.
    pub pairs: BTreeMap<usize, usize>,
}

impl JointMap {
    /// Builds the map of one convention against a source skeleton.
    fn of(convention: &Convention, source: &Skeleton) -> Self {
        let by_name: BTreeMap<String, usize> = source
            .names
            .iter()
            .enumerate()
            .map(|(i, n)| (normalize(n), i))
            .collect();
        let mut pairs = BTreeMap::new();
        for (target, names) in convention.joints {
            let sides: &[(&str, &str)] = if target.contains("{s}") {
                &[("left", convention.sides.0), ("right", convention.sides.1)]
            } else {
                &[("", "")]
            };
            for &(side, spelled) in sides {
                let t = target.replace("{s}", side);
                let Some(ti) = manikin_smplx::joints::JOINT_NAMES
                    .iter()
                    .position(|n| *n == t)
                else {
                    continue;
                };
                if let Some(&si) = names
                    .iter()
                    .find_map(|n| by_name.get(&normalize(&n.replace("{s}", spelled))))
                {
                    pairs.insert(ti, si);
                }
            }
        }
        Self {
            convention: convention.name.to_string(),
            pairs,
        }
    }

    /// The convention that maps the most body joints of `source` (then the most joints); fails listing the required joints it leaves out.
    ///
    /// # Errors
    /// [`Error::UnknownSkeleton`] when no known convention maps every joint of [`REQUIRED`].
    pub fn detect(source: &Skeleton) -> Result<Self> {
        // Body joints (SMPL-X 0–21) first, then everything else: finger names shared between conventions
        // (a CMU file's `LeftHandIndex1`) must not outvote the spine they name differently.
        let score = |m: &Self| {
            let body = m.pairs.keys().filter(|&&t| t < BODY_JOINTS).count();
            (body, m.pairs.len())
        };
        let best = CONVENTIONS
            .iter()
            .map(|c| Self::of(c, source))
            // The first convention among the best scoring.
            .rev()
            .max_by_key(score)
            .expect("conventions exist");
        let mut best = best;
        best.find_head(source);
        best.check()?;
        Ok(best)
    }

    /// A user map from JSON `{"source joint": "smplx joint", …}`.
    ///
    /// # Errors
    /// [`Error::Value`] on malformed JSON; [`Error::UnknownJoint`] when a name is not a joint of `source` or of
    /// SMPL-X; [`Error::UnknownSkeleton`] when the map leaves out a joint of [`REQUIRED`].
    pub fn from_json(json: &str, source: &Skeleton) -> Result<Self> {
        let raw: BTreeMap<String, String> = serde_json::from_str(json)
            .map_err(|e| crate::error::value_error("joint map JSON", e.to_string()))?;
        let mut pairs = BTreeMap::new();
        for (s, t) in raw {
            let si = source
                .index(&s)
                .ok_or_else(|| Error::UnknownJoint(s.clone()))?;
            let ti = manikin_smplx::joints::JOINT_NAMES
                .iter()
                .position(|n| *n == t)
                .ok_or(Error::UnknownJoint(t))?;
            pairs.insert(ti, si);
        }
        let map = Self {
            convention: "user map".into(),
            pairs,
        };
        map.check()?;
        Ok(map)
    }

    fn check(&self) -> Result<()> {
        let mut unmapped: Vec<String> = REQUIRED
            .iter()
            .filter(|t| !self.pairs.contains_key(&smplx_index(t)))
            .map(|t| t.to_string())
            .collect();
        if !SPINE
            .iter()
            .any(|t| self.pairs.contains_key(&smplx_index(t)))
        {
            unmapped.push(format!("a spine joint ({})", SPINE.join(", ")));
        }
        if unmapped.is_empty() {
            Ok(())
        } else {
            Err(Error::UnknownSkeleton {
                unmapped,
                tried: CONVENTIONS
                    .iter()
                    .map(|c| c.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
        }
    }

    /// A lone head-like bone for an unmapped head: a joint below the mapped neck (or top of the spine) whose
    /// name says head or face (`face`, `Head.001`, `HeadTop_End`), not mapped to anything else.
    fn find_head(&mut self, source: &Skeleton) {
        let head = smplx_index("head");
        if self.pairs.contains_key(&head) {
            return;
        }
        let Some(&top) = ["neck", "spine3", "spine2", "spine1"]
            .iter()
            .find_map(|t| self.pairs.get(&smplx_index(t)))
        else {
            return;
        };
        let below = |mut j: usize| loop {
            match source.parents[j] {
                Some(p) if p == top => return true,
                Some(p) => j = p,
                None => return false,
            }
        };
        let used: Vec<usize> = self.pairs.values().copied().collect();
        if let Some(s) = (0..source.len()).find(|&s| {
            let n = normalize(&source.names[s]);
            (n.contains("head") || n.contains("face")) && !used.contains(&s) && below(s)
        }) {
            self.pairs.insert(head, s);
        }
    }

    /// SMPL-X joints without a source joint (they stay at rest relative to their parent).
    pub fn unmapped(&self, target: &Skeleton) -> Vec<String> {
        (0..target.len())
            .filter(|t| !self.pairs.contains_key(t))
            .map(|t| target.names[t].clone())
            .collect()
    }
}

/// Units a source skeleton seems to use, told by its standing height.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// Metres.
    Metres,
    /// Centimetres.
    Centimetres,
    /// Millimetres.
    Millimetres,
    /// Inches.
    Inches,
}

/// A prepared retargeting from one source skeleton onto an SMPL-X skeleton.
#[derive(Clone, Debug)]
pub struct Retarget {
    /// The joint map in use.
    pub map: JointMap,
    /// Rotation from source axes to the target's (Y up, facing +Z, left +X).
    pub axes: DQuat,
    /// Source units, as detected.
    pub units: Units,
    /// Horizontal root translation scale: target leg length / source leg length (hip to knee to ankle; includes
    /// the unit change).
    pub scale: f64,
    target: Skeleton,
    /// Per target joint: the rest alignment `Q_j` (target rest → source rest, in target axes).
    align: Vec<DQuat>,
    /// Per target joint: the source joint whose world rotation drives it.
    driver: Vec<Option<usize>>,
    /// Local rotation of each joint no source joint drives (fingers, jaw, eyes): identity unless set.
    rest_pose: Vec<DQuat>,
    source_floor: f64,
    target_floor: f64,
    /// Where the up axis and units were read from.
    pub up_from: UpFrom,
}

/// Where a source's up axis and units were read from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UpFrom {
    /// The motion: the head's side of the feet over the clip ([`Retarget::with_motion`]).
    Motion,
    /// The rest pose (no clip given, or one without usable motion).
    RestPose,
}

impl std::fmt::Display for UpFrom {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            UpFrom::Motion => "the motion",
            UpFrom::RestPose => "the rest pose",
        })
    }
}

/// The mapped joints that touch the ground, `(target, source)`: ankles and feet, else the knees (a skeleton
/// without feet).
fn ground_joints(map: &JointMap, target: &Skeleton) -> Vec<(usize, usize)> {
    let pick = |names: &[&str]| -> Vec<(usize, usize)> {
        names
            .iter()
            .filter_map(|n| target.index(n))
            .filter_map(|t| map.pairs.get(&t).map(|&s| (t, s)))
            .collect()
    };
    let feet = pick(&["left_ankle", "right_ankle", "left_foot", "right_foot"]);
    if feet.is_empty() {
        pick(&["left_knee", "right_knee"])
    } else {
        feet
    }
}

/// The axis (±X, ±Y, ±Z) closest to `v`.
fn snap(v: DVec3) -> DVec3 {
    let a = v.abs();
    if a.x >= a.y && a.x >= a.z {
        DVec3::X * v.x.signum()
    } else if a.y >= a.z {
        DVec3::Y * v.y.signum()
    } else {
        DVec3::Z * v.z.signum()
    }
}

impl Retarget {
    /// Prepares retargeting from `source` (its rest pose as the reference) onto `target`, with `map` (or the
    /// detected convention when `None`).
    ///
    /// # Errors
    /// [`Error::Value`] when a pair of `map` is out of range of the skeletons, or the source's up and left
    /// directions coincide; [`Error::UnknownSkeleton`] when the map (given or detected) leaves out a joint of
    /// [`REQUIRED`]; [`Error::UnknownJoint`] when `target` lacks an SMPL-X joint name it is measured by (hips,
    /// knees, ankles, shoulders, head).
    pub fn new(source: &Skeleton, target: &Skeleton, map: Option<JointMap>) -> Result<Self> {
        Self::prepare(source, None, target, map)
    }

    /// As [`Retarget::new`], the up axis and units read from `clip` (the source's motion): where the head is
    /// relative to the feet over the clip. Files whose rest pose says nothing about "up" (LAFAN1's: every bone
    /// along its parent's +X) then stand up as their motion does; a clip without usable motion falls back to the
    /// rest pose. [`Retarget::up_from`] says which was used.
    ///
    /// # Errors
    /// As [`Retarget::new`].
    pub fn with_motion(
        source: &Skeleton,
        clip: &Clip,
        target: &Skeleton,
        map: Option<JointMap>,
    ) -> Result<Self> {
        Self::prepare(source, Some(clip), target, map)
    }

    fn prepare(
        source: &Skeleton,
        clip: Option<&Clip>,
        target: &Skeleton,
        map: Option<JointMap>,
    ) -> Result<Self> {
        let map = match map {
            Some(m) => {
                // A map built by hand: every pair must name real joints, and the required ones must be there.
                if let Some((&t, &s)) = m
                    .pairs
                    .iter()
                    .find(|(&t, &s)| t >= target.len() || s >= source.len())
                {
                    return Err(crate::error::value_error(
                        "joint map",
                        format!(
                            "pair (target {t}, source {s}) is out of range ({} target, {} source joints)",
                            target.len(),
                            source.len()
                        ),
                    ));
                }
                m.check()?;
                m
            }
            None => JointMap::detect(source)?,
        };
        let t_index = |n: &str| {
            target
                .index(n)
                .ok_or_else(|| Error::UnknownJoint(n.to_string()))
        };
        let src_rest = source.rest_positions();
        let tgt_rest = target.rest_positions();
        let s_of = |n: &str| -> Result<DVec3> { Ok(src_rest[map.pairs[&t_index(n)?]]) };
        let t_of = |n: &str| -> Result<DVec3> { Ok(tgt_rest[t_index(n)?]) };
        // Up: feet (ankles, else knees) to the highest mapped joint of the spine; left: right hip to left hip.
        // Snapped to axes, then turned onto +Y and +X.
        let mapped = |n: &str| t_index(n).is_ok_and(|t| map.pairs.contains_key(&t));
        let lower = if mapped("left_ankle") && mapped("right_ankle") {
            ["left_ankle", "right_ankle"]
        } else {
            ["left_knee", "right_knee"]
        };
        let top = *TOPS
            .iter()
            .find(|n| mapped(n))
            .expect("a spine joint is required");
        let feet = (s_of(lower[0])? + s_of(lower[1])?) * 0.5;
        let lateral_rest = (s_of("left_hip")? - s_of("right_hip")?)
            + (s_of("left_shoulder")? - s_of("right_shoulder")?);
        // The motion's view of the body: head over feet (mean and median height) and the first frame's left.
        let src = |n: &str| -> Result<usize> { Ok(map.pairs[&t_index(n)?]) };
        let (s_top, s_low) = (src(top)?, [src(lower[0])?, src(lower[1])?]);
        let (s_lh, s_rh, s_ls, s_rs) = (
            src("left_hip")?,
            src("right_hip")?,
            src("left_shoulder")?,
            src("right_shoulder")?,
        );
        let motion = clip
            .filter(|c| c.frames() > 0 && c.joints == source.len())
            .and_then(|c| {
                // At most 200 frames, evenly spread: enough to tell up from a whole clip.
                let step = c.frames().div_ceil(200);
                let spans: Vec<DVec3> = (0..c.frames())
                    .step_by(step)
                    .map(|f| {
                        let p = c.positions(source, f);
                        p[s_top] - (p[s_low[0]] + p[s_low[1]]) * 0.5
                    })
                    .collect();
                let mean = spans.iter().sum::<DVec3>() / spans.len() as f64;
                let p0 = c.positions(source, 0);
                let lateral = (p0[s_lh] - p0[s_rh]) + (p0[s_ls] - p0[s_rs]);
                // Unusable: the head does not stay on one side of the feet (a tumble, a still heap).
                (mean.length() > 0.5 * (s_of(top).ok()? - feet).length())
                    .then_some((mean, spans, lateral))
            });
        let (up, up_from) = match &motion {
            Some((mean, _, _)) => (snap(*mean), UpFrom::Motion),
            None => (snap(s_of(top)? - feet), UpFrom::RestPose),
        };
        // Left across the hips and shoulders at rest, or in the first frame when the rest pose lays it along up.
        let mut left = snap(lateral_rest);
        if up.dot(left).abs() > 0.5 {
            if let Some((_, _, lateral)) = &motion {
                left = snap(*lateral - up * lateral.dot(up));
            }
        }
        if up.dot(left).abs() > 0.5 {
            return Err(crate::error::value_error(
                "source skeleton",
                "its up and left directions coincide",
            ));
        }
        let forward = left.cross(up);
        let from = glam::DMat3::from_cols(left, up, forward);
        let axes = DQuat::from_mat3(&from.transpose()).normalize();
        // Units from the standing height, scaled up from the joints there are (a neck sits at ≈ 0.85 of the
        // head's height above the ankles, a spine joint lower; knees ≈ 0.28 above them).
        let (t_feet, t_top) = ((t_of(lower[0])? + t_of(lower[1])?) * 0.5, t_of(top)?);
        let t_full = (t_of("head")? - (t_of("left_ankle")? + t_of("right_ankle")?) * 0.5).y;
        let span = match &motion {
            Some((_, spans, _)) => {
                let mut h: Vec<f64> = spans.iter().map(|v| v.dot(up).abs()).collect();
                h.sort_by(f64::total_cmp);
                h[h.len() / 2]
            }
            None => (s_of(top)? - feet).dot(up).abs(),
        };
        let height = span * t_full / (t_top - t_feet).y.max(1e-9);
        let units = match height {
            h if h < 5.0 => Units::Metres,
            h if h < 120.0 => Units::Inches,
            h if h < 500.0 => Units::Centimetres,
            _ => Units::Millimetres,
        };
        // Leg length over the segments both skeletons have (hip → knee, and knee → ankle when mapped).
        let with_shins = lower[0] == "left_ankle";
        let leg = |rest: &dyn Fn(&str) -> Result<DVec3>| -> Result<f64> {
            Ok(["left", "right"]
                .iter()
                .map(|s| {
                    let thigh = (rest(&format!("{s}_hip"))? - rest(&format!("{s}_knee"))?).length();
                    let shin = if with_shins {
                        (rest(&format!("{s}_knee"))? - rest(&format!("{s}_ankle"))?).length()
                    } else {
                        0.0
                    };
                    Ok(thigh + shin)
                })
                .collect::<Result<Vec<f64>>>()?
                .iter()
                .sum::<f64>()
                / 2.0)
        };
        let ground = ground_joints(&map, target);
        let source_floor = ground
            .iter()
            .map(|&(_, s)| (axes * src_rest[s]).y)
            .fold(f64::INFINITY, f64::min);
        let target_floor = ground
            .iter()
            .map(|&(t, _)| tgt_rest[t].y)
            .fold(f64::INFINITY, f64::min);
        // Leg-length ratio (includes the unit change). The height is not scaled but set from the feet in
        // `apply`.
        let scale = leg(&t_of)? / leg(&s_of)?.max(1e-12);

        // Which source joint's rotation drives each target joint: its own when mapped; for an unmapped joint
        // between mapped ones (a collar, an extra spine or neck link), its nearest mapped ancestor's; none for
        // joints with nothing mapped below (fingers, jaw, eyes), which stay at rest relative to their parent.
        let mapped_ancestor = |mut j: usize| loop {
            match target.parents[j] {
                Some(p) if map.pairs.contains_key(&p) => return Some(p),
                Some(p) => j = p,
                None => return None,
            }
        };
        let has_mapped_below = |j: usize| {
            let mut stack = target.children(j);
            while let Some(d) = stack.pop() {
                if map.pairs.contains_key(&d) {
                    return true;
                }
                stack.extend(target.children(d));
            }
            false
        };
        let driver: Vec<Option<usize>> = (0..target.len())
            .map(|j| match map.pairs.get(&j) {
                Some(&s) => Some(s),
                None if has_mapped_below(j) => mapped_ancestor(j).map(|t| map.pairs[&t]),
                None => None,
            })
            .collect();
        // Rest alignment Q_j of each driven joint: the segment into every mapped child must point along the
        // source's bone (from that child's nearest mapped ancestor); mapped joints further down (through
        // unmapped links) add their chords. One direction: shortest arc; several: Kabsch.
        let mut align = vec![DQuat::IDENTITY; target.len()];
        for j in 0..target.len() {
            if driver[j].is_none() {
                continue;
            }
            let mut pairs = Vec::new();
            for c in target.children(j) {
                let mut stack = vec![c];
                while let Some(d) = stack.pop() {
                    match map.pairs.get(&d) {
                        Some(&sd) => {
                            let st = map.pairs[&mapped_ancestor(d).expect("below a driven joint")];
                            pairs.push((
                                tgt_rest[d] - tgt_rest[j],
                                axes * (src_rest[sd] - src_rest[st]),
                            ));
                        }
                        None => stack.extend(target.children(d)),
                    }
                }
            }
            pairs.retain(|(a, b)| a.length() > 1e-9 && b.length() > 1e-9);
            align[j] = match pairs.len() {
                0 => DQuat::IDENTITY,
                1 => DQuat::from_rotation_arc(pairs[0].0.normalize(), pairs[0].1.normalize()),
                _ => kabsch_rotation(&pairs).unwrap_or_else(|| {
                    DQuat::from_rotation_arc(pairs[0].0.normalize(), pairs[0].1.normalize())
                }),
            };
        }
        Ok(Self {
            map,
            axes,
            units,
            scale,
            target: target.clone(),
            align,
            driver,
            rest_pose: vec![DQuat::IDENTITY; target.len()],
            source_floor,
            target_floor,
            up_from,
        })
    }

    /// The motion of `clip` (on the source skeleton) on the target skeleton: world rotations transferred relative
    /// to each skeleton's rest (`G_t = C·G_s·C⁻¹·Q`, keeping twist), local rotations for unmapped joints at
    /// identity, root translation scaled with the floor kept.
    ///
    /// # Errors
    /// [`Error::Shape`] when `clip` does not have one rotation per joint of `source`.
    pub fn apply(&self, source: &Skeleton, clip: &Clip) -> Result<Clip> {
        if let Some(&s) = self.map.pairs.values().find(|&&s| s >= source.len()) {
            return Err(crate::error::shape_error(
                "source skeleton",
                format!("the skeleton the retargeting was made for (joint {s} mapped)"),
                format!("{} joints", source.len()),
            ));
        }
        if clip.joints != source.len() {
            return Err(crate::error::shape_error(
                "clip",
                format!("{} joints", source.len()),
                clip.joints.to_string(),
            ));
        }
        let nt = self.target.len();
        let feet = self.feet();
        let (lowest, source_floor) = self.source_floor(source, clip);
        let mut rotations = Vec::with_capacity(clip.frames() * nt);
        let mut root = Vec::with_capacity(clip.frames());
        let mut world = vec![DQuat::IDENTITY; nt];
        let mut src_world = vec![DQuat::IDENTITY; source.len()];
        // Oriented rest joints (none in BVH or SMPL-X): motion is transferred as each source joint's world
        // rotation relative to its rest, `Δ = G·G_rest⁻¹`, and a target frame is `Δ'·G_rest'`.
        let src_rest_inv: Vec<DQuat> = source
            .rest_world_rotations()
            .iter()
            .map(|q| q.inverse())
            .collect();
        let tgt_rest = self.target.rest_world_rotations();
        for f in 0..clip.frames() {
            let local = clip.frame(f);
            for (j, parent) in source.parents.iter().enumerate() {
                let own = source.rest_rotations[j] * local[j];
                src_world[j] = parent.map_or(own, |p| src_world[p] * own);
            }
            for t in 0..nt {
                let parent = self.target.parents[t].map_or(DQuat::IDENTITY, |p| world[p]);
                let rest = self.target.rest_rotations[t];
                world[t] = match self.driver[t] {
                    Some(s) => (self.axes
                        * src_world[s]
                        * src_rest_inv[s]
                        * self.axes.inverse()
                        * self.align[t]
                        * tgt_rest[t])
                        .normalize(),
                    None => parent * rest * self.rest_pose[t],
                };
                rotations.push((rest.inverse() * parent.inverse() * world[t]).normalize());
            }
            // Horizontal motion scales with the leg-length ratio. Vertically the target's lowest foot keeps the
            // source's (scaled) height above the floor, so contacts stay on the ground whatever the proportions;
            // where the source's foot dips below its floor (capture noise) the target's stays on it.
            let p = self.axes * clip.root[f];
            let mut r = DVec3::new(p.x * self.scale, 0.0, p.z * self.scale);
            let pose = self.target.world(&rotations[f * nt..], r);
            let target_lowest = feet
                .iter()
                .map(|&(t, _)| pose[t].1.y)
                .fold(f64::INFINITY, f64::min);
            r.y = self.target_floor + (lowest[f] - source_floor).max(0.0) * self.scale
                - target_lowest;
            root.push(r);
        }
        Clip::new(clip.fps, nt, rotations, root)
    }

    /// Poses the joints no source joint drives (typically the fingers) with local axis-angle rotations, e.g. a
    /// hand preset: `(joint index, rotation vector)`. Driven joints are not affected.
    pub fn set_undriven_pose(&mut self, rotations: &[(usize, DVec3)]) {
        for &(j, r) in rotations {
            if j < self.rest_pose.len() && self.driver[j].is_none() {
                self.rest_pose[j] = DQuat::from_scaled_axis(r);
            }
        }
    }

    /// The relaxed hand of an SMPL-X model (its mean hand pose, the reference package's default for zero hand
    /// parameters) as input for [`Retarget::set_undriven_pose`].
    pub fn relaxed_hands(model: &manikin_smplx::Model) -> Vec<(usize, DVec3)> {
        let Some(h) = model.hands() else {
            return Vec::new();
        };
        let first = [25usize, 40];
        (0..2)
            .flat_map(|side| {
                (0..15).map(move |k| {
                    let m = &h.mean[side][3 * k..3 * k + 3];
                    (
                        first[side] + k,
                        DVec3::new(f64::from(m[0]), f64::from(m[1]), f64::from(m[2])),
                    )
                })
            })
            .collect()
    }

    /// (target joint, source joint) of the mapped ankles and toes.
    fn feet(&self) -> Vec<(usize, usize)> {
        ground_joints(&self.map, &self.target)
    }

    /// The source's lowest foot height per frame (target axes) and its floor, taken from the motion itself: a
    /// low percentile of those heights (robust to capture noise), or the rest pose's feet for clips too short
    /// to tell.
    fn source_floor(&self, source: &Skeleton, clip: &Clip) -> (Vec<f64>, f64) {
        let feet = self.feet();
        let lowest: Vec<f64> = (0..clip.frames())
            .map(|f| {
                let p = clip.positions(source, f);
                feet.iter()
                    .map(|&(_, s)| (self.axes * p[s]).y)
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        let floor = if lowest.len() >= 10 {
            let mut sorted = lowest.clone();
            sorted.sort_by(f64::total_cmp);
            sorted[sorted.len() / 20]
        } else {
            self.source_floor
        };
        (lowest, floor)
    }

    /// The target skeleton.
    pub fn target(&self) -> &Skeleton {
        &self.target
    }

    /// Every mapped target joint below another: (joint, its nearest mapped ancestor).
    fn bones(&self) -> Vec<(usize, usize)> {
        self.map
            .pairs
            .keys()
            .filter_map(|&d| {
                let mut j = d;
                loop {
                    match self.target.parents[j] {
                        Some(p) if self.map.pairs.contains_key(&p) => return Some((d, p)),
                        Some(p) => j = p,
                        None => return None,
                    }
                }
            })
            .collect()
    }

    /// How faithful a retargeted clip is: on every frame, the angle between the target segment that ends at each
    /// mapped joint and the source bone from that joint's nearest mapped ancestor (all bones, and the limbs
    /// alone); the spine's angle (pelvis to the highest mapped of neck, head, spine3) against the source's; and
    /// how far the feet come below the target's floor. Source directions are taken through the retarget's axes only: no clip-wide realignment.
    pub fn quality(&self, source: &Skeleton, source_clip: &Clip, target_clip: &Clip) -> Quality {
        let bones = self.bones();
        let mapped = |n: &str| {
            self.target
                .index(n)
                .filter(|t| self.map.pairs.contains_key(t))
        };
        let feet: Vec<usize> = ["left_ankle", "right_ankle", "left_foot", "right_foot"]
            .iter()
            .filter_map(|n| mapped(n))
            .collect();
        let spine = mapped("pelvis").zip(["neck", "head", "spine3"].iter().find_map(|n| mapped(n)));
        let angle = |a: DVec3, b: DVec3| {
            (a.length() > 1e-9 && b.length() > 1e-9).then(|| {
                a.normalize()
                    .dot(b.normalize())
                    .clamp(-1.0, 1.0)
                    .acos()
                    .to_degrees()
            })
        };
        // The limbs: the bones ending at the knees, ankles, feet, elbows and wrists (the hip and collar links
        // and the spine's are shaped by each skeleton's own proportions, not by the motion).
        let limb_ends: Vec<usize> = ["knee", "ankle", "foot", "elbow", "wrist"]
            .iter()
            .flat_map(|n| ["left_", "right_"].map(|side| format!("{side}{n}")))
            .filter_map(|n| self.target.index(&n))
            .collect();
        let is_limb: Vec<bool> = bones.iter().map(|(d, _)| limb_ends.contains(d)).collect();
        let mut errors: Vec<f64> = Vec::new();
        let mut limb_errors: Vec<f64> = Vec::new();
        let mut per_bone = vec![(0.0f64, 0usize); bones.len()];
        let (mut spine_sum, mut spine_max, mut spine_count) = (0.0f64, 0.0f64, 0usize);
        let mut lowest = f64::INFINITY;
        for f in 0..source_clip.frames().min(target_clip.frames()) {
            let ps = source_clip.positions(source, f);
            let pt = target_clip.positions(&self.target, f);
            let source_dir = |to: usize, from: usize| {
                self.axes * (ps[self.map.pairs[&to]] - ps[self.map.pairs[&from]])
            };
            for ((&(d, t), acc), &limb) in bones.iter().zip(&mut per_bone).zip(&is_limb) {
                let last = self.target.parents[d].expect("has a mapped ancestor");
                if let Some(e) = angle(pt[d] - pt[last], source_dir(d, t)) {
                    errors.push(e);
                    if limb {
                        limb_errors.push(e);
                    }
                    acc.0 += e;
                    acc.1 += 1;
                }
            }
            if let Some((pelvis, top)) = spine {
                if let Some(e) = angle(pt[top] - pt[pelvis], source_dir(top, pelvis)) {
                    spine_sum += e;
                    spine_max = spine_max.max(e);
                    spine_count += 1;
                }
            }
            for &j in &feet {
                lowest = lowest.min(pt[j].y - self.target_floor);
            }
        }
        let (source_lowest, floor) = self.source_floor(source, source_clip);
        let source_lowest = source_lowest
            .iter()
            .fold(f64::INFINITY, |m, &h| m.min((h - floor) * self.scale));
        let mean = |e: &[f64]| e.iter().sum::<f64>() / e.len().max(1) as f64;
        let p95 = |e: &mut Vec<f64>| {
            e.sort_by(f64::total_cmp);
            e.get((e.len() as f64 * 0.95) as usize)
                .or(e.last())
                .copied()
                .unwrap_or(0.0)
        };
        let (mean_bone, mean_limb) = (mean(&errors), mean(&limb_errors));
        let (p95_bone, p95_limb) = (p95(&mut errors), p95(&mut limb_errors));
        let worst_bone = bones
            .iter()
            .zip(&per_bone)
            .filter(|(_, (_, n))| *n > 0)
            .max_by(|a, b| (a.1 .0 / a.1 .1 as f64).total_cmp(&(b.1 .0 / b.1 .1 as f64)))
            .map(|(&(d, _), &(sum, n))| (self.target.names[d].clone(), sum / n as f64));
        Quality {
            max_bone_deg: errors.last().copied().unwrap_or(0.0),
            mean_bone_deg: mean_bone,
            p95_bone_deg: p95_bone,
            mean_limb_deg: mean_limb,
            p95_limb_deg: p95_limb,
            worst_bone,
            mean_spine_deg: spine_sum / spine_count.max(1) as f64,
            max_spine_deg: spine_max,
            lowest_foot_m: lowest,
            source_lowest_foot_m: source_lowest,
        }
    }
}

/// See [`Retarget::quality`].
#[derive(Clone, Debug, PartialEq)]
pub struct Quality {
    /// Largest angle between a retargeted bone and its source bone (degrees).
    pub max_bone_deg: f64,
    /// Mean of those angles.
    pub mean_bone_deg: f64,
    /// Their 95th percentile.
    pub p95_bone_deg: f64,
    /// Mean angle of the limbs alone: the bones ending at the knees, ankles, feet, elbows and wrists (hip and
    /// collar links follow each skeleton's own proportions; 0 when none is mapped).
    pub mean_limb_deg: f64,
    /// Their 95th percentile.
    pub p95_limb_deg: f64,
    /// The target joint whose bone is furthest from its source on average, with that mean (degrees).
    pub worst_bone: Option<(String, f64)>,
    /// Mean angle between the body's spine (pelvis to the highest mapped of neck, head, spine3) and the
    /// source's (degrees; 0 when neither end is mapped).
    pub mean_spine_deg: f64,
    /// Largest of those angles.
    pub max_spine_deg: f64,
    /// Lowest height of a target foot joint above the target's floor, over all frames (metres).
    pub lowest_foot_m: f64,
    /// The same for the source (its floor taken from its motion: the 5th percentile of its lowest foot), scaled
    /// to the target; negative where capture noise pushes a foot through that floor, which the target's never do.
    pub source_lowest_foot_m: f64,
}
