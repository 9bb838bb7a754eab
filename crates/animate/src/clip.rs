//! Skeletons (named joints, parents, rest offsets) and clips (per-frame local rotations plus root position).

use glam::{DQuat, DVec3};
use manikin_io::bvh::Bvh;

use crate::error::{shape_error, value_error};
use crate::Result;

/// A joint hierarchy in its rest pose: every local rotation is the identity there, so the offsets alone give
/// the rest geometry (as in BVH and SMPL-X).
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    /// Joint names.
    pub names: Vec<String>,
    /// Parent of each joint; parents come before their children.
    pub parents: Vec<Option<usize>>,
    /// Rest offset of each joint from its parent, in the parent's frame (the root's: its rest position).
    pub offsets: Vec<DVec3>,
    /// Rest orientation of each joint relative to its parent (identity for BVH and SMPL-X skeletons; a rig's
    /// oriented bones otherwise): a joint's frame is `parent · rest · local`, clip rotations being the `local`.
    pub rest_rotations: Vec<DQuat>,
}

impl Skeleton {
    /// A skeleton from its parts, checked: equal lengths, parents before children, finite offsets.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when `names`, `parents` and `offsets` differ in length or are empty;
    /// [`Error::Value`](crate::Error::Value) when a parent does not come before its child, a joint other than the
    /// first has no parent, or an offset is not finite.
    pub fn new(
        names: Vec<String>,
        parents: Vec<Option<usize>>,
        offsets: Vec<DVec3>,
    ) -> Result<Self> {
        if names.len() != parents.len() || names.len() != offsets.len() || names.is_empty() {
            return Err(shape_error(
                "skeleton",
                "as many names, parents and offsets (at least one)",
                format!("{} / {} / {}", names.len(), parents.len(), offsets.len()),
            ));
        }
        for (i, p) in parents.iter().enumerate() {
            if matches!(p, Some(p) if *p >= i) || (i > 0 && p.is_none()) {
                return Err(value_error(
                    "skeleton",
                    format!(
                        "joint {i} ({}): parent must come before it; one root",
                        names[i]
                    ),
                ));
            }
        }
        if offsets.iter().any(|o| !o.is_finite()) {
            return Err(value_error("skeleton", "offsets must be finite"));
        }
        let rest_rotations = vec![DQuat::IDENTITY; names.len()];
        Ok(Self {
            names,
            parents,
            offsets,
            rest_rotations,
        })
    }

    /// The skeleton with oriented rest joints (one unit quaternion per joint, relative to its parent).
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when `rest` is not one rotation per joint;
    /// [`Error::Value`](crate::Error::Value) when one is not a finite unit quaternion.
    pub fn with_rest_rotations(mut self, rest: Vec<DQuat>) -> Result<Self> {
        if rest.len() != self.len() {
            return Err(shape_error(
                "rest rotations",
                format!("{} (one per joint)", self.len()),
                rest.len().to_string(),
            ));
        }
        if rest
            .iter()
            .any(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-6)
        {
            return Err(value_error(
                "rest rotations",
                "must be finite unit quaternions",
            ));
        }
        self.rest_rotations = rest;
        Ok(self)
    }

    /// World rotation of every joint in the rest pose (all clip rotations identity).
    pub fn rest_world_rotations(&self) -> Vec<DQuat> {
        let mut w: Vec<DQuat> = Vec::with_capacity(self.len());
        for (j, parent) in self.parents.iter().enumerate() {
            w.push(parent.map_or(self.rest_rotations[j], |p| w[p] * self.rest_rotations[j]));
        }
        w
    }

    /// The hierarchy of a BVH file (end sites dropped).
    ///
    /// # Errors
    /// As [`Skeleton::new`] (e.g. a file with several roots).
    pub fn from_bvh(bvh: &Bvh) -> Result<Self> {
        Self::new(
            bvh.joints.iter().map(|j| j.name.clone()).collect(),
            bvh.joints.iter().map(|j| j.parent).collect(),
            bvh.joints.iter().map(|j| j.offset).collect(),
        )
    }

    /// The SMPL-X skeleton of `model` with shape `betas` (rest joints regressed from the shaped mesh).
    ///
    /// # Errors
    /// [`Error::Body`](crate::Error::Body) when the forward pass refuses `betas` (too many values, NaN).
    pub fn smplx(model: &manikin_smplx::Model, betas: &[f32]) -> Result<Self> {
        let rest = model
            .forward(&manikin_smplx::Params {
                betas: betas.to_vec(),
                ..Default::default()
            })?
            .rest_joints;
        let parents = model.parents().to_vec();
        let offsets = rest
            .iter()
            .enumerate()
            .map(|(j, p)| p.as_dvec3() - parents[j].map_or(DVec3::ZERO, |q| rest[q].as_dvec3()))
            .collect();
        let names = manikin_smplx::joints::JOINT_NAMES[..rest.len()]
            .iter()
            .map(|s| s.to_string())
            .collect();
        Self::new(names, parents, offsets)
    }

    /// Number of joints.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether the skeleton has no joints (never true for a checked skeleton).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The index of a joint by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Children of joint `j`.
    pub fn children(&self, j: usize) -> Vec<usize> {
        (0..self.len())
            .filter(|&c| self.parents[c] == Some(j))
            .collect()
    }

    /// Rest-pose world positions.
    pub fn rest_positions(&self) -> Vec<DVec3> {
        self.world(&vec![DQuat::IDENTITY; self.len()], self.offsets[0])
            .into_iter()
            .map(|w| w.1)
            .collect()
    }

    /// World rotation and position of every joint for local rotations `local` and root position `root`.
    pub fn world(&self, local: &[DQuat], root: DVec3) -> Vec<(DQuat, DVec3)> {
        let mut w: Vec<(DQuat, DVec3)> = Vec::with_capacity(self.len());
        for (j, parent) in self.parents.iter().enumerate() {
            let own = self.rest_rotations[j] * local[j];
            w.push(match *parent {
                None => (own, root),
                Some(p) => {
                    let (rp, tp) = w[p];
                    (rp * own, tp + rp * self.offsets[j])
                }
            });
        }
        w
    }
}

/// Motion on a skeleton: local rotations of every joint and the root's world position, frame by frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    /// Frames per second.
    pub fps: f64,
    /// Joints per frame.
    pub joints: usize,
    /// `frames × joints` unit quaternions, frame after frame.
    pub rotations: Vec<DQuat>,
    /// Root world position per frame.
    pub root: Vec<DVec3>,
}

impl Clip {
    /// A clip from its parts, checked (sizes, finite values, unit quaternions, positive fps).
    ///
    /// # Errors
    /// [`Error::Value`](crate::Error::Value) when `fps` is not positive and finite, a rotation is not a finite
    /// unit quaternion or a root position is not finite; [`Error::Shape`](crate::Error::Shape) when `joints` is 0,
    /// `root` is empty or `rotations` is not `joints × root.len()` long.
    pub fn new(fps: f64, joints: usize, rotations: Vec<DQuat>, root: Vec<DVec3>) -> Result<Self> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(value_error(
                "clip fps",
                format!("{fps} is not a positive frame rate"),
            ));
        }
        if joints == 0 || rotations.len() != joints * root.len() || root.is_empty() {
            return Err(shape_error(
                "clip",
                format!(
                    "{} rotations for {} frames of {joints} joints",
                    joints * root.len(),
                    root.len()
                ),
                rotations.len().to_string(),
            ));
        }
        if let Some(i) = rotations
            .iter()
            .position(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-6)
        {
            return Err(value_error(
                "clip rotations",
                format!("rotation {i} is not a finite unit quaternion"),
            ));
        }
        if root.iter().any(|p| !p.is_finite()) {
            return Err(value_error("clip root", "positions must be finite"));
        }
        Ok(Self {
            fps,
            joints,
            rotations,
            root,
        })
    }

    /// Number of frames.
    pub fn frames(&self) -> usize {
        self.root.len()
    }

    /// Length in seconds (first to last frame).
    pub fn duration(&self) -> f64 {
        (self.frames() - 1) as f64 / self.fps
    }

    /// The local rotations of frame `f`.
    pub fn frame(&self, f: usize) -> &[DQuat] {
        &self.rotations[f * self.joints..(f + 1) * self.joints]
    }

    /// World rotations and positions of frame `f` on `skeleton`.
    pub fn world(&self, skeleton: &Skeleton, f: usize) -> Vec<(DQuat, DVec3)> {
        skeleton.world(self.frame(f), self.root[f])
    }

    /// World joint positions of frame `f`.
    pub fn positions(&self, skeleton: &Skeleton, f: usize) -> Vec<DVec3> {
        self.world(skeleton, f).into_iter().map(|w| w.1).collect()
    }

    /// The skeleton and motion of a BVH file (Euler channels composed in their listed order).
    ///
    /// # Errors
    /// As [`Skeleton::new`]; [`Error::Value`](crate::Error::Value) when the file has no frames.
    pub fn from_bvh(bvh: &Bvh) -> Result<(Skeleton, Clip)> {
        let skeleton = Skeleton::from_bvh(bvh)?;
        let (nj, nf) = (bvh.joints.len(), bvh.num_frames());
        if nf == 0 {
            return Err(value_error("BVH", "the file has no frames"));
        }
        let mut rotations = Vec::with_capacity(nf * nj);
        let mut root = Vec::with_capacity(nf);
        for f in 0..nf {
            for j in 0..nj {
                let (t, r) = bvh.local_transform(j, f);
                rotations.push(r.normalize());
                if j == 0 {
                    root.push(t);
                }
            }
        }
        let fps = if bvh.frame_time > 0.0 {
            1.0 / bvh.frame_time
        } else {
            30.0
        };
        Ok((skeleton, Clip::new(fps, nj, rotations, root)?))
    }

    /// Rotations solved from joint positions only (Kinect-style tracks): each joint's world rotation turns its
    /// rest child directions onto the observed ones — the shortest arc from the parent's frame for one child
    /// (twist is not observable), Kabsch for several (pelvis, chest). `skeleton` gives the rest directions.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when a frame has not one position per joint of `skeleton`, or
    /// `positions` is empty; [`Error::Value`](crate::Error::Value) when a position is not finite or `fps` is not
    /// positive and finite.
    pub fn from_positions(skeleton: &Skeleton, positions: &[Vec<DVec3>], fps: f64) -> Result<Clip> {
        let nj = skeleton.len();
        let rest = skeleton.rest_positions();
        let rest_world = skeleton.rest_world_rotations();
        let children: Vec<Vec<usize>> = (0..nj).map(|j| skeleton.children(j)).collect();
        let mut rotations = Vec::with_capacity(positions.len() * nj);
        let mut root = Vec::with_capacity(positions.len());
        for (f, p) in positions.iter().enumerate() {
            if p.len() != nj {
                return Err(shape_error(
                    format!("frame {f}"),
                    format!("{nj} joint positions"),
                    p.len().to_string(),
                ));
            }
            if p.iter().any(|v| !v.is_finite()) {
                return Err(value_error(
                    format!("frame {f}"),
                    "positions must be finite",
                ));
            }
            // `world`: each joint's world rotation relative to its rest (rest directions → observed ones).
            let mut world = vec![DQuat::IDENTITY; nj];
            for j in 0..nj {
                let parent = skeleton.parents[j].map_or(DQuat::IDENTITY, |q| world[q]);
                let pairs: Vec<(DVec3, DVec3)> = children[j]
                    .iter()
                    .map(|&c| (rest[c] - rest[j], p[c] - p[j]))
                    .filter(|(a, b)| a.length() > 1e-9 && b.length() > 1e-9)
                    .collect();
                world[j] = match pairs.len() {
                    0 => parent,
                    1 => {
                        DQuat::from_rotation_arc(
                            (parent * pairs[0].0).normalize(),
                            pairs[0].1.normalize(),
                        ) * parent
                    }
                    _ => kabsch_rotation(&pairs).unwrap_or(parent),
                };
            }
            // Joint frames `world · rest_world`; local = rest⁻¹ · parent frame⁻¹ · frame.
            let frame = |j: usize| world[j] * rest_world[j];
            for j in 0..nj {
                let parent = skeleton.parents[j].map_or(DQuat::IDENTITY, frame);
                rotations.push(
                    (skeleton.rest_rotations[j].inverse() * parent.inverse() * frame(j))
                        .normalize(),
                );
            }
            root.push(p[0]);
        }
        Clip::new(fps, nj, rotations, root)
    }
}

/// The rotation that best turns each `a` onto its `b` (unit directions weighted equally), or `None` when the
/// directions do not fix a rotation (all parallel).
pub(crate) fn kabsch_rotation(pairs: &[(DVec3, DVec3)]) -> Option<DQuat> {
    manikin_smplx::rotation::best_rotation(
        pairs
            .iter()
            .map(|(a, b)| (a.normalize(), b.normalize(), 1.0)),
    )
    .map(|(m, _)| DQuat::from_mat3(&m).normalize())
}
