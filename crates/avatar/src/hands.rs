//! Hand replacement: both hands are cut off well before the wrists, replaced by a finer hand (the body's own,
//! refined by Loop subdivision) or a user's mesh, and joined to the forearm by the B-spline bridge of
//! [`manikin_bspline::stitch`], so the result is watertight and the seam has no crease.
//!
//! ```
//! use manikin_avatar::{replace_hands, BodyMesh, HandOptions};
//! use manikin_smplx::{builtin, LoadOptions};
//! let model = builtin::model(&LoadOptions::default())?;
//! let body = BodyMesh::of_model(&model, &[], 0)?;
//! let out = replace_hands(&body, &model, &HandOptions::default())?;
//! assert!(out.watertight);
//! assert!(out.mesh.positions.len() > body.positions.len()); // the hands are finer now
//! # Ok::<(), manikin_avatar::Error>(())
//! ```

use std::collections::HashSet;

use glam::Vec3;
use manikin_bspline::{boundary_loops, max_dihedral, stitch, OpenPart, StitchOptions};
use manikin_io::Mesh;
use manikin_smplx::{joints, Model};

use crate::{BodyMesh, Error, Result};

/// What replaces the hands.
#[derive(Clone, Debug, PartialEq)]
pub enum HandSource {
    /// The body's own hands, refined by this many Loop subdivision steps (1 quadruples their triangles).
    Refined(usize),
    /// A user's left hand and right hand, in the body's rest frame (T-pose, wrist joints where the body's are);
    /// each must have one open boundary at the wrist. Skin weights, template positions and expression offsets
    /// are taken from the body's own hand surface.
    Meshes {
        /// The left hand.
        left: Mesh,
        /// The right hand.
        right: Mesh,
    },
}

/// How the hands are cut and joined.
#[derive(Clone, Debug, PartialEq)]
pub struct HandOptions {
    /// The replacement.
    pub source: HandSource,
    /// The forearm is cut this far (m) before the wrist joint, along the forearm …
    pub body_cut: f32,
    /// … and the hand part starts this far after it (negative: before it, on the forearm); the gap between
    /// is bridged. Cutting well before the wrist keeps the loops round: at the joint itself the cut would run
    /// through the thumb's root.
    pub hand_cut: f32,
    /// Options of the B-spline bridge.
    pub stitch: StitchOptions,
}

impl Default for HandOptions {
    fn default() -> Self {
        Self {
            source: HandSource::Refined(1),
            body_cut: 0.08,
            hand_cut: -0.05,
            stitch: StitchOptions {
                rings: 6,
                ..Default::default()
            },
        }
    }
}

/// A side of the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The person's left.
    Left,
    /// The person's right.
    Right,
}

impl Side {
    /// `"left"` or `"right"`.
    pub const fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// The seam of one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct SeamReport {
    /// Which hand.
    pub side: Side,
    /// Vertices on the forearm's and the hand's boundary loops.
    pub loop_vertices: [usize; 2],
    /// New vertices of the bridge: where they sit in [`StitchedBody::mesh`].
    pub bridge_vertices: std::ops::Range<usize>,
    /// Largest angle between neighbouring bridge triangles (rad) …
    pub bridge_dihedral: f64,
    /// … and on the forearm next to it, for comparison (the bridge should bend no more than the surface does).
    pub forearm_dihedral: f64,
}

/// The body with new hands.
#[derive(Clone, Debug)]
pub struct StitchedBody {
    /// The merged mesh with attributes.
    pub mesh: BodyMesh,
    /// One report per hand.
    pub seams: Vec<SeamReport>,
    /// No open boundary left.
    pub watertight: bool,
}

impl StitchedBody {
    /// `mesh` as it is, hands kept.
    ///
    /// # Errors
    /// When the triangles index past the positions.
    pub fn unchanged(mesh: BodyMesh) -> Result<Self> {
        let watertight = boundary_loops(&mesh.triangles, mesh.positions.len())?.is_empty();
        Ok(Self {
            mesh,
            seams: Vec::new(),
            watertight,
        })
    }
}

/// Cuts both hands of `body` (a [`BodyMesh::of_model`] of `model`) at the wrists, replaces them as `options`
/// says and stitches each to its forearm.
///
/// # Errors
/// A model without the 55 SMPL-X joints, cuts that leave no gap, a user hand without exactly one open boundary,
/// a mesh whose arrays do not fit, or a bridge the B-spline stitch refuses.
pub fn replace_hands(
    body: &BodyMesh,
    model: &Model,
    options: &HandOptions,
) -> Result<StitchedBody> {
    body.check()?;
    if model.num_joints() != joints::NUM_JOINTS {
        return Err(Error::NotSmplx(model.num_joints()));
    }
    if !(options.body_cut.is_finite() && options.hand_cut.is_finite())
        || options.body_cut + options.hand_cut <= 0.0
    {
        return Err(Error::HandCuts {
            body_cut: options.body_cut,
            hand_cut: options.hand_cut,
        });
    }
    // Joints of the rest mesh `body` is (its own positions regressed).
    let rest_joints = regress_joints(model, &body.positions);
    let name = |n: &str| {
        joints::JOINT_NAMES
            .iter()
            .position(|&x| x == n)
            .expect("SMPL-X joint name")
    };
    let sides = [
        (Side::Left, name("left_elbow"), name("left_wrist")),
        (Side::Right, name("right_elbow"), name("right_wrist")),
    ];
    // Signed distance past each wrist along its forearm, for vertices near that arm.
    let along = |v: usize, elbow: usize, wrist: usize| -> Option<f32> {
        let (e, w) = (rest_joints[elbow], rest_joints[wrist]);
        let d = (w - e).normalize_or_zero();
        let p = Vec3::from(body.positions[v]) - w;
        let s = p.dot(d);
        let radial = (p - d * s).length();
        // Within reach of the hand (fingers spread ≈ 12 cm from the forearm's axis), past the elbow.
        (radial < 0.15 && s > -(w - e).length() * 0.5).then_some(s)
    };
    let past = |v: usize, by: f32| {
        sides
            .iter()
            .any(|&(_, e, w)| along(v, e, w).is_some_and(|s| s > by))
    };
    let mut mesh = body.select(|v| !past(v, -options.body_cut));
    let mut seams = Vec::new();
    for &(side, elbow, wrist) in &sides {
        let original =
            body.select(|v| along(v, elbow, wrist).is_some_and(|s| s > -options.body_cut - 0.01));
        let hand = match &options.source {
            HandSource::Refined(levels) => {
                let mut h =
                    body.select(|v| along(v, elbow, wrist).is_some_and(|s| s > options.hand_cut));
                for _ in 0..*levels {
                    h = h.loop_subdivide()?;
                }
                h
            }
            HandSource::Meshes { left, right } => {
                let user = if side == Side::Left { left } else { right };
                if user.positions.is_empty() {
                    return Err(Error::HandBoundary {
                        side: side.name(),
                        boundaries: 0,
                    });
                }
                let mut h = BodyMesh {
                    positions: user.positions.clone(),
                    triangles: user.triangles.clone(),
                    attributes: Vec::with_capacity(user.positions.len() * body.layout.stride()),
                    layout: body.layout,
                };
                for p in &user.positions {
                    h.attributes.extend(original.attributes_at(Vec3::from(*p)));
                }
                h.check()?;
                h
            }
        };
        let hand_loops = boundary_loops(&hand.triangles, hand.positions.len())?;
        if hand_loops.len() != 1 {
            return Err(Error::HandBoundary {
                side: side.name(),
                boundaries: hand_loops.len(),
            });
        }
        // The forearm's open loop nearest this wrist.
        let w = rest_joints[wrist];
        let loops = boundary_loops(&mesh.triangles, mesh.positions.len())?;
        let centre = |lp: &[u32], pos: &[[f32; 3]]| {
            lp.iter()
                .map(|&v| Vec3::from(pos[v as usize]))
                .sum::<Vec3>()
                / lp.len().max(1) as f32
        };
        let arm_loop = loops
            .iter()
            .min_by(|a, b| {
                centre(a, &mesh.positions)
                    .distance(w)
                    .total_cmp(&centre(b, &mesh.positions).distance(w))
            })
            .filter(|lp| centre(lp, &mesh.positions).distance(w) < 0.05 + options.body_cut)
            .ok_or(Error::NoForearmLoop(side.name()))?
            .clone();
        let joined = stitch(
            &OpenPart {
                positions: &mesh.positions,
                triangles: &mesh.triangles,
                boundary: &arm_loop,
            },
            &OpenPart {
                positions: &hand.positions,
                triangles: &hand.triangles,
                boundary: &hand_loops[0],
            },
            &options.stitch,
        )?;
        let mut attributes = mesh.attributes.clone();
        attributes.extend_from_slice(&hand.attributes);
        for p in &joined.positions[joined.bridge_vertices.clone()] {
            attributes.extend(original.attributes_at(Vec3::from(*p)));
        }
        // The forearm triangles touching the loop, for comparison with the bridge.
        let on_loop: HashSet<u32> = arm_loop.iter().copied().collect();
        let near: Vec<[u32; 3]> = mesh
            .triangles
            .iter()
            .filter(|t| t.iter().any(|v| on_loop.contains(v)))
            .copied()
            .collect();
        seams.push(SeamReport {
            side,
            loop_vertices: [arm_loop.len(), hand_loops[0].len()],
            bridge_vertices: joined.bridge_vertices.clone(),
            bridge_dihedral: max_dihedral(
                &joined.positions,
                &joined.triangles,
                joined.bridge_triangles.clone(),
            ),
            forearm_dihedral: max_dihedral(&mesh.positions, &near, 0..near.len()),
        });
        mesh = BodyMesh {
            positions: joined.positions,
            triangles: joined.triangles,
            attributes,
            layout: body.layout,
        };
    }
    let watertight = boundary_loops(&mesh.triangles, mesh.positions.len())?.is_empty();
    Ok(StitchedBody {
        mesh,
        seams,
        watertight,
    })
}

/// The model's skeleton joints regressed from `positions` (its vertex layout).
fn regress_joints(model: &Model, positions: &[[f32; 3]]) -> Vec<Vec3> {
    let r = model.joint_regressor();
    (0..model.num_joints())
        .map(|j| {
            r.row(j)
                .map(|(v, w)| Vec3::from(positions[v]) * w)
                .sum::<Vec3>()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::LoadOptions;

    #[test]
    fn user_hands_are_stitched_like_the_refined_ones() {
        let model = manikin_smplx::builtin::model(&LoadOptions::default()).unwrap();
        let body = BodyMesh::of_model(&model, &[], 0).unwrap();
        let refined = replace_hands(&body, &model, &HandOptions::default()).unwrap();
        // A "user" hand: the body's own hand past the cut, as a plain mesh.
        let rest_joints = regress_joints(&model, &body.positions);
        let hand = |wrist: usize, elbow: usize| {
            let d = (rest_joints[wrist] - rest_joints[elbow]).normalize();
            let part = body.select(|v| {
                let p = Vec3::from(body.positions[v]) - rest_joints[wrist];
                p.dot(d) > -0.05 && (p - d * p.dot(d)).length() < 0.15
            });
            Mesh {
                positions: part.positions,
                triangles: part.triangles,
                ..Default::default()
            }
        };
        let options = HandOptions {
            source: HandSource::Meshes {
                left: hand(20, 18),
                right: hand(21, 19),
            },
            ..HandOptions::default()
        };
        let user = replace_hands(&body, &model, &options).unwrap();
        assert!(refined.watertight && user.watertight);
        // Skin weights of every new vertex still sum to one.
        for v in 0..user.mesh.positions.len() {
            let w: f32 = user.mesh.weights(v).iter().sum();
            assert!((w - 1.0).abs() < 1e-4, "vertex {v}: weights sum to {w}");
        }
        // An open tube (two boundaries) is refused, naming the hand and the count.
        let ring = |z: f32| {
            (0..4).map(move |i| {
                let a = std::f32::consts::FRAC_PI_2 * i as f32;
                [0.7 + z, 0.09 + 0.03 * a.cos(), 0.03 * a.sin()]
            })
        };
        let tube = Mesh {
            positions: ring(0.0).chain(ring(0.05)).collect(),
            triangles: (0..4u32)
                .flat_map(|i| {
                    let j = (i + 1) % 4;
                    [[i, j, j + 4], [i, j + 4, i + 4]]
                })
                .collect(),
            ..Default::default()
        };
        let bad = HandOptions {
            source: HandSource::Meshes {
                left: tube,
                right: hand(21, 19),
            },
            ..HandOptions::default()
        };
        let err = replace_hands(&body, &model, &bad).expect_err("refused");
        assert!(
            matches!(
                err,
                Error::HandBoundary {
                    side: "left",
                    boundaries: 2
                }
            ),
            "{err}"
        );
        let no_gap = HandOptions {
            body_cut: 0.02,
            hand_cut: -0.05,
            ..HandOptions::default()
        };
        assert!(matches!(
            replace_hands(&body, &model, &no_gap),
            Err(Error::HandCuts { .. })
        ));
    }
}
