//! The body's rules for baking a texture: which parts the fill keeps to themselves (the back of the head with
//! the crown, each arm, hand, leg and foot), which limb vertex takes its mirror twin's colour when unseen, and that a
//! predicted back view never paints the back of the head (it would carry the face there).

use glam::Vec3;
use manikin_texgan::atlas::{Around, BakeOptions, Limb};
use manikin_texgan::render::Frame;

use crate::uv::Axis;
use crate::BodyMesh;

/// Where the back view comes from, which decides how far the bake trusts it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BackSource {
    /// A real view of the back (a render, a photo from behind): used everywhere it sees.
    Seen,
    /// Predicted from the front (the back-texture network, a mirrored front): kept off the back of the head,
    /// which continues the colours of the crown seen from the front instead.
    Predicted,
}

/// Fill regions of [`bake_options`].
pub mod region {
    /// Everything not below.
    pub const BODY: u16 = 0;
    /// The back of the head and the crown: filled from the top of the head only, never from the face.
    pub const CROWN: u16 = 1;
    /// The left hand (from the wrist).
    pub const LEFT_HAND: u16 = 2;
    /// The right hand.
    pub const RIGHT_HAND: u16 = 3;
    /// The left foot.
    pub const LEFT_FOOT: u16 = 4;
    /// The right foot.
    pub const RIGHT_FOOT: u16 = 5;
    /// The left arm, shoulder to wrist: its unseen underside never takes the torso's colours, nor the reverse.
    pub const LEFT_ARM: u16 = 6;
    /// The right arm.
    pub const RIGHT_ARM: u16 = 7;
    /// The left leg, hip to ankle.
    pub const LEFT_LEG: u16 = 8;
    /// The right leg.
    pub const RIGHT_LEG: u16 = 9;
}

// SMPL-X joint numbers (the layout of every SMPL-X model, built-in or official).
const L_HIP: usize = 1;
const R_HIP: usize = 2;
const L_KNEE: usize = 4;
const R_KNEE: usize = 5;
const L_ANKLE: usize = 7;
const R_ANKLE: usize = 8;
const L_FOOT: usize = 10;
const R_FOOT: usize = 11;
pub(crate) const HEAD: usize = 15;
pub(crate) const L_SHOULDER: usize = 16;
pub(crate) const R_SHOULDER: usize = 17;
pub(crate) const L_ELBOW: usize = 18;
pub(crate) const R_ELBOW: usize = 19;
pub(crate) const L_WRIST: usize = 20;
pub(crate) const R_WRIST: usize = 21;
const JAW: usize = 22;
const R_EYE: usize = 24;
pub(crate) const L_HAND: std::ops::Range<usize> = 25..40;
pub(crate) const R_HAND: std::ops::Range<usize> = 40..55;
pub(crate) const SMPLX_JOINTS: usize = 55;

/// The share of the head's height (chin to crown) above which the front view's head is hair or the top of
/// the scalp: the colours the back of the head continues.
const CROWN_FROM: f32 = 0.72;
/// Heel and sole: ankle vertices this close to the floor belong to the foot.
const SOLE_HEIGHT: f32 = 0.08;
/// A mirror twin must lie this close to the mirrored position (metres, template frame).
const TWIN_DISTANCE: f32 = 0.01;

/// The [`BakeOptions`] for `mesh` baked from the views `[front, back]` in that order: the default trust and
/// surface fill, with each vertex's main joint as its part (so a limb across the body is an occlusion edge),
/// regions for the crown, hands and feet (the unseen surface of a hand or a foot of one colour, the median of what
/// the views saw of it), mirror twins for the arms and legs, each arm's, leg's and the torso's vertices placed
/// around its axis (the fill carries a print on round them), and (for a [`BackSource::Predicted`] back) the back view kept off the back of the head. A mesh whose skeleton is not
/// SMPL-X's 55 joints gets the defaults alone.
///
/// ```
/// use manikin_avatar::bake::{bake_options, region, BackSource};
/// use manikin_avatar::BodyMesh;
/// use manikin_smplx::{builtin, LoadOptions};
/// let model = builtin::model(&LoadOptions::default())?;
/// let mesh = BodyMesh::of_model(&model, &[], 0)?;
/// let options = bake_options(&mesh, BackSource::Predicted);
/// assert!(options.regions.contains(&region::CROWN) && options.regions.contains(&region::LEFT_HAND));
/// assert!(options.exclude[1].iter().any(|&e| e), "the back view is kept off the back of the head");
/// assert!(options.around.iter().any(|a| a.is_some_and(|a| a.axis == 1)), "the left arm has its axis");
/// # Ok::<(), manikin_avatar::Error>(())
/// ```
pub fn bake_options(mesh: &BodyMesh, back: BackSource) -> BakeOptions {
    let nv = mesh.positions.len();
    if mesh.layout.joints != SMPLX_JOINTS || nv == 0 {
        return BakeOptions::default();
    }
    let template: Vec<Vec3> = (0..nv).map(|v| mesh.template(v)).collect();
    let dominant: Vec<usize> = (0..nv).map(|v| mesh.main_joint(v)).collect();
    let is_head = |j: usize| j == HEAD || (JAW..=R_EYE).contains(&j);
    let head: Vec<usize> = (0..nv).filter(|&v| is_head(dominant[v])).collect();
    let (chin, crown, centre_z) = if head.is_empty() {
        (0.0, 0.0, 0.0)
    } else {
        let ys = head.iter().map(|&v| template[v].y);
        let (lo, hi) = ys.fold((f32::MAX, f32::MIN), |(a, b), y| (a.min(y), b.max(y)));
        let z = head.iter().map(|&v| template[v].z).sum::<f32>() / head.len() as f32;
        (lo, hi, z)
    };
    let floor = template.iter().map(|p| p.y).fold(f32::MAX, f32::min);
    let back_of_head = |v: usize| is_head(dominant[v]) && template[v].z < centre_z;
    let regions: Vec<u16> = (0..nv)
        .map(|v| {
            let (j, p) = (dominant[v], template[v]);
            let sole = p.y < floor + SOLE_HEIGHT;
            if is_head(j) && (p.z < centre_z || p.y > chin + CROWN_FROM * (crown - chin)) {
                region::CROWN
            } else if j == L_WRIST || L_HAND.contains(&j) {
                region::LEFT_HAND
            } else if j == R_WRIST || R_HAND.contains(&j) {
                region::RIGHT_HAND
            } else if j == L_FOOT || (j == L_ANKLE && sole) {
                region::LEFT_FOOT
            } else if j == R_FOOT || (j == R_ANKLE && sole) {
                region::RIGHT_FOOT
            } else if j == L_SHOULDER || j == L_ELBOW {
                region::LEFT_ARM
            } else if j == R_SHOULDER || j == R_ELBOW {
                region::RIGHT_ARM
            } else if matches!(j, L_HIP | L_KNEE | L_ANKLE) {
                region::LEFT_LEG
            } else if matches!(j, R_HIP | R_KNEE | R_ANKLE) {
                region::RIGHT_LEG
            } else {
                region::BODY
            }
        })
        .collect();
    let limb = |j: usize| {
        matches!(
            j,
            L_HIP
                | R_HIP
                | L_KNEE
                | R_KNEE
                | L_ANKLE
                | R_ANKLE
                | L_FOOT
                | R_FOOT
                | L_SHOULDER
                | R_SHOULDER
                | L_ELBOW
                | R_ELBOW
                | L_WRIST
                | R_WRIST
        ) || L_HAND.contains(&j)
            || R_HAND.contains(&j)
    };
    let twins = mirror_twins(&template);
    let mirror = (0..nv)
        .map(|v| twins[v].filter(|_| limb(dominant[v])))
        .collect();
    let exclude = match back {
        BackSource::Seen => Vec::new(),
        BackSource::Predicted => vec![Vec::new(), (0..nv).map(back_of_head).collect()],
    };
    let around = around_axes(&template, &regions, &dominant);
    BakeOptions {
        exclude,
        mirror,
        around,
        parts: dominant.iter().map(|&j| part_of(j)).collect(),
        regions,
        uniform: vec![
            region::LEFT_HAND,
            region::RIGHT_HAND,
            region::LEFT_FOOT,
            region::RIGHT_FOOT,
        ],
        ..BakeOptions::default()
    }
}

/// Per vertex, where it lies around the axis of its limb or of the torso (for the fill around it,
/// [`BakeOptions::around`]): each arm and leg around its own fitted axis, the torso from the hips to the neck
/// around the upright; the head, hands and feet around none. Axis 0 is the torso's, 1 and 2 the left and right
/// arm's, 3 and 4 the left and right leg's.
fn around_axes(template: &[Vec3], regions: &[u16], dominant: &[usize]) -> Vec<Option<Around>> {
    const TORSO: [usize; 7] = [0, 3, 6, 9, 12, 13, 14];
    let pieces: [(u16, Vec3); 5] = [
        (region::BODY, Vec3::NEG_Y),
        (region::LEFT_ARM, Vec3::X),
        (region::RIGHT_ARM, Vec3::NEG_X),
        (region::LEFT_LEG, Vec3::NEG_Y),
        (region::RIGHT_LEG, Vec3::NEG_Y),
    ];
    let piece: Vec<Option<usize>> = (0..template.len())
        .map(|v| {
            pieces.iter().position(|&(r, _)| {
                regions[v] == r && (r != region::BODY || TORSO.contains(&dominant[v]))
            })
        })
        .collect();
    let axes: Vec<Axis> = pieces
        .iter()
        .enumerate()
        .map(|(k, &(_, out))| {
            let points: Vec<Vec3> = (0..template.len())
                .filter(|&v| piece[v] == Some(k))
                .map(|v| template[v])
                .collect();
            Axis::fit(&points, out)
        })
        .collect();
    (0..template.len())
        .map(|v| {
            piece[v].map(|k| Around {
                axis: k as u16,
                along: axes[k].along(template[v]),
                angle: axes[k].angle(template[v]),
            })
        })
        .collect()
}

/// The bake part of a vertex whose main joint is `joint`: the joint itself, but one part for each hand with its
/// wrist. Fingers side by side or over the palm are one surface to the bake: as parts of their own, every gap
/// between two fingers would be an occlusion edge, and a hand held up to the camera would be refused almost
/// everywhere.
fn part_of(joint: usize) -> u16 {
    let joint = if L_HAND.contains(&joint) {
        L_WRIST
    } else if R_HAND.contains(&joint) {
        R_WRIST
    } else {
        joint
    };
    joint as u16
}

/// For each vertex, the vertex nearest its mirror image across x = 0, if one lies within
/// [`TWIN_DISTANCE`] (a grid of that cell size keeps it linear).
fn mirror_twins(template: &[Vec3]) -> Vec<Option<u32>> {
    use std::collections::HashMap;
    let cell = |p: Vec3| (p / TWIN_DISTANCE).floor().as_ivec3();
    let mut grid: HashMap<glam::IVec3, Vec<u32>> = HashMap::new();
    for (v, &p) in template.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(v as u32);
    }
    template
        .iter()
        .map(|&p| {
            let q = Vec3::new(-p.x, p.y, p.z);
            let c = cell(q);
            let mut best: Option<(f32, u32)> = None;
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let Some(list) = grid.get(&(c + glam::IVec3::new(dx, dy, dz))) else {
                            continue;
                        };
                        for &u in list {
                            let d = template[u as usize].distance(q);
                            if d <= TWIN_DISTANCE && best.is_none_or(|(bd, _)| d < bd) {
                                best = Some((d, u));
                            }
                        }
                    }
                }
            }
            best.map(|(_, u)| u)
        })
        .collect()
}

/// Pixels added to a limb's own radius in [`forearm_limbs`]: a photo's edge is a pixel or so soft, and a
/// bilinear sample reads half a pixel around it.
const LIMB_MARGIN_PX: f32 = 1.5;

/// How far past the wrist the hand reaches when no knuckle is known, as a share of the forearm's length.
const HAND_REACH: f32 = 0.4;

/// Where along the upper arm (shoulder 0, elbow 1) its limb starts: the part next to the elbow, where a
/// forearm held across the body starts too. The rest of the upper arm hangs beside the torso, and a limb
/// there took the torso's own side from it (on basketball1, from 0.3 of the way down, 2.2 dB of the redrawn
/// front, and nothing on the synthetic bodies).
const UPPER_ARM_FROM: f32 = 0.6;

/// The forearms and hands where a photo shows them, for the front view's [`BakeOptions::limbs`]: from each
/// arm's shoulder, elbow, wrist and middle knuckle (the middle finger's base) as the photo's keypoints place
/// them (`[left, right]`, pixels of the view; `None` where a keypoint is missing), one limb from the elbow to
/// the wrist, one from the wrist to the knuckle (without one, 0.4 of the forearm's length on along it) and one
/// over the upper arm's last 40 % before the elbow, each as thick as `mesh`'s own forearm, hand or upper arm
/// drawn with `frame`. Inside them only that arm and its hand take the photo's colour, wherever the fitted arm
/// lies: a forearm held across the body is what paints the torso. A mesh whose skeleton is not SMPL-X's 55
/// joints gets none.
///
/// ```
/// use manikin_avatar::bake::forearm_limbs;
/// use manikin_avatar::BodyMesh;
/// use manikin_smplx::{builtin, LoadOptions};
/// use manikin_texgan::render::Frame;
/// let model = builtin::model(&LoadOptions::default())?;
/// let mesh = BodyMesh::of_model(&model, &[], 0)?;
/// let frame = Frame { x0: -1.0, y0: 1.0, span: 2.0, size: 512 };
/// let right = [Some([220.0, 120.0]), Some([300.0, 200.0]), Some([250.0, 180.0]), None];
/// let limbs = forearm_limbs(&mesh, &frame, [[None; 4], right]);
/// assert_eq!(limbs.len(), 3, "forearm, hand and the upper arm next to the elbow");
/// assert!(limbs[0].radius > 5.0 && limbs[0].radius < 15.0, "{} px", limbs[0].radius);
/// # Ok::<(), manikin_avatar::Error>(())
/// ```
pub fn forearm_limbs(
    mesh: &BodyMesh,
    frame: &Frame,
    arms: [[Option<[f32; 2]>; 4]; 2],
) -> Vec<Limb> {
    let nv = mesh.positions.len();
    if mesh.layout.joints != SMPLX_JOINTS || nv == 0 || frame.span <= 0.0 {
        return Vec::new();
    }
    let dominant: Vec<usize> = (0..nv).map(|v| mesh.main_joint(v)).collect();
    // A bone's radius at rest, where the arms lie along x (SMPL-X's T pose): the median distance of the
    // vertices it moves from their axis, in pixels of `frame`.
    let radius = |joint: usize| {
        let bone: Vec<Vec3> = (0..nv)
            .filter(|&v| dominant[v] == joint)
            .map(|v| mesh.template(v))
            .collect();
        let centre = bone.iter().sum::<Vec3>() / bone.len().max(1) as f32;
        let mut radii: Vec<f32> = bone
            .iter()
            .map(|p| (p.y - centre.y).hypot(p.z - centre.z))
            .collect();
        radii.sort_by(f32::total_cmp);
        let r = radii.get(radii.len() / 2)?;
        Some(r * frame.size as f32 / frame.span + LIMB_MARGIN_PX)
    };
    let sides = [
        (L_SHOULDER, L_ELBOW, L_WRIST, L_HAND),
        (R_SHOULDER, R_ELBOW, R_WRIST, R_HAND),
    ];
    let mut limbs = Vec::new();
    for ((shoulder, elbow, wrist, hand), [sh, e, w, k]) in sides.into_iter().zip(arms) {
        let (Some(e), Some(w)) = (e, w) else {
            continue;
        };
        let parts: Vec<u16> = [shoulder, elbow, wrist]
            .into_iter()
            .chain(hand)
            .map(|j| j as u16)
            .collect();
        let knuckle = k.unwrap_or([
            w[0] + HAND_REACH * (w[0] - e[0]),
            w[1] + HAND_REACH * (w[1] - e[1]),
        ]);
        let mut bones = vec![(e, w, elbow), (w, knuckle, wrist)];
        if let Some(s) = sh {
            let from = [
                s[0] + UPPER_ARM_FROM * (e[0] - s[0]),
                s[1] + UPPER_ARM_FROM * (e[1] - s[1]),
            ];
            bones.push((from, e, shoulder));
        }
        for (from, to, bone) in bones {
            if let Some(radius) = radius(bone) {
                limbs.push(Limb {
                    from,
                    to,
                    radius,
                    parts: parts.clone(),
                });
            }
        }
    }
    limbs
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::{builtin, LoadOptions};

    #[test]
    fn twins_mirror_the_limbs_and_regions_split_the_head() {
        let model = builtin::model(&LoadOptions::default()).unwrap();
        let mesh = BodyMesh::of_model(&model, &[], 0).unwrap();
        let o = bake_options(&mesh, BackSource::Seen);
        assert!(o.exclude.is_empty());
        let twinned = o.mirror.iter().flatten().count();
        assert!(twinned > mesh.positions.len() / 4, "{twinned} limb twins");
        for (v, t) in o.mirror.iter().enumerate() {
            if let Some(t) = t {
                let (a, b) = (mesh.template(v), mesh.template(*t as usize));
                assert!(
                    (a.x + b.x).abs() < 0.011 && (a.y - b.y).abs() < 0.011,
                    "{a} vs {b}"
                );
            }
        }
        // The crown region holds the top and back of the head, not the face.
        let crown: Vec<Vec3> = (0..mesh.positions.len())
            .filter(|&v| o.regions[v] == region::CROWN)
            .map(|v| mesh.template(v))
            .collect();
        let top = crown.iter().map(|p| p.y).fold(f32::MIN, f32::max);
        assert!(!crown.is_empty() && top > 0.4);
        let front_low = crown
            .iter()
            .filter(|p| p.z > 0.05 && p.y < top - 0.12)
            .count();
        assert_eq!(front_low, 0, "no face vertex in the crown region");
        // Each arm and leg, and the torso, around an axis of its own: the left arm's runs out to the hand and
        // goes all the way round; the head and the hands lie around none.
        let left_arm: Vec<(Vec3, Around)> = (0..mesh.positions.len())
            .filter_map(|v| {
                o.around[v]
                    .filter(|a| a.axis == 1)
                    .map(|a| (mesh.template(v), a))
            })
            .collect();
        assert!(left_arm.len() > 100 && left_arm.iter().all(|(p, _)| p.x > 0.1));
        let by_along =
            |(_, a): &&(Vec3, Around), (_, b): &&(Vec3, Around)| a.along.total_cmp(&b.along);
        let (first, last) = (
            left_arm.iter().min_by(by_along).unwrap(),
            left_arm.iter().max_by(by_along).unwrap(),
        );
        assert!(
            last.0.x - first.0.x > 0.3 && last.1.along - first.1.along > 0.3,
            "along runs out to the hand: {first:?} to {last:?}"
        );
        let quarters = left_arm.iter().fold([false; 4], |mut q, (_, a)| {
            q[((a.angle + std::f32::consts::PI) / std::f32::consts::FRAC_PI_2).floor() as usize
                % 4] = true;
            q
        });
        assert_eq!(quarters, [true; 4], "round the whole arm");
        let axes: std::collections::BTreeSet<u16> =
            o.around.iter().flatten().map(|a| a.axis).collect();
        assert_eq!(axes.into_iter().collect::<Vec<_>>(), [0, 1, 2, 3, 4]);
        for v in 0..mesh.positions.len() {
            let j = mesh.main_joint(v);
            if j == HEAD || L_HAND.contains(&j) || R_HAND.contains(&j) {
                assert_eq!(o.around[v], None, "vertex {v} of joint {j}");
            }
        }
        // Other skeletons: the defaults.
        let mut other = mesh.clone();
        other.layout.joints = 24;
        assert_eq!(
            bake_options(&other, BackSource::Predicted),
            BakeOptions::default()
        );
    }
}
