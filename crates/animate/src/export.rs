//! A skinned, animated glTF model of an SMPL-X body: rest mesh shaped by the betas, 55-joint skeleton, top-4
//! skin weights, expression morph targets, UVs and texture when given, and the clip as one animation.

use glam::{DQuat, DVec3, Vec3};
use manikin_io::gltf::{
    top4_weights, Animation, Channel, Document, Interpolation, Joint, MorphTarget, Property,
};
use manikin_io::{Mesh, RgbaImage};
use manikin_smplx::Model;

use crate::clip::{Clip, Skeleton};
use crate::Result;

/// What goes into the exported model besides the body.
#[derive(Clone, Debug, Default)]
pub struct ExportOptions {
    /// The model's name.
    pub name: String,
    /// Base-colour texture (needs the model's UV layout).
    pub texture: Option<RgbaImage>,
    /// Name of the animation.
    pub animation_name: String,
    /// Where the character stands (default: on the ground, as character assets do).
    pub frame: ExportFrame,
    /// What happens to the root's travel (default: kept).
    pub root_motion: RootMotion,
}

/// The frame an exported character is placed in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ExportFrame {
    /// As character assets stand (Mixamo, Ready Player Me, VRM; what Blender, three.js, Unity and Godot scenes
    /// expect): the feet on y = 0 — at rest, and at the clip's lowest foot contact —, facing +Z at the first
    /// frame, the first frame's root over the origin.
    #[default]
    Character,
    /// The body model's own frame (SMPL-X: origin near the pelvis, feet at y ≈ −1.2 m).
    Model,
}

/// What happens to the root's travel in an exported clip.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RootMotion {
    /// The root travels as the motion does.
    #[default]
    World,
    /// In place: the root's travel on the ground plane removed (height and turns kept), as games loop clips
    /// and move the character themselves.
    InPlace,
}

/// A skinned character moved into an [`ExportFrame`] (what [`gltf_skinned`] writes).
#[derive(Clone, Debug)]
pub struct Placed {
    /// The skeleton, its root's rest position moved with the mesh.
    pub skeleton: Skeleton,
    /// The rest positions, moved.
    pub positions: Vec<[f32; 3]>,
    /// The clip, turned, moved and (in place) without horizontal travel.
    pub clip: Option<Clip>,
    /// Height the rest mesh was lifted by (m).
    pub rest_lift: f64,
    /// Height the clip was lifted by (m): minus its lowest foot point in the model frame.
    pub clip_lift: f64,
    /// Turn about the vertical applied to the clip (rad).
    pub turn: f64,
}

/// Places a skinned character (`skeleton`, rest `positions`, dense `weights`, `clip`) in `frame`, its clip's root
/// travel as `root_motion` says. The lowest foot point is measured on the vertices that follow the feet most
/// (joints named `…ankle`, `…foot`, `…toe…`; all vertices when there are none), skinned at every frame.
pub fn place_character(
    skeleton: &Skeleton,
    positions: &[[f32; 3]],
    weights: &[f32],
    clip: Option<&Clip>,
    frame: ExportFrame,
    root_motion: RootMotion,
) -> Placed {
    let nj = skeleton.len();
    let is_foot = |j: usize| {
        let n = skeleton.names[j].to_lowercase();
        n.contains("ankle") || n.contains("foot") || n.contains("toe")
    };
    let dominant = |v: usize| {
        (0..nj)
            .max_by(|&a, &b| weights[v * nj + a].total_cmp(&weights[v * nj + b]))
            .unwrap_or(0)
    };
    let mut feet: Vec<usize> = (0..positions.len())
        .filter(|&v| nj > 0 && is_foot(dominant(v)))
        .collect();
    if feet.is_empty() {
        feet = (0..positions.len()).collect();
    }
    let rest = skeleton.rest_positions();
    let rest_rot_inv: Vec<DQuat> = skeleton
        .rest_world_rotations()
        .iter()
        .map(|q| q.inverse())
        .collect();
    // Lowest skinned foot point of frame `f` (linear blend skinning in f64).
    let lowest_at = |c: &Clip, f: usize| -> f64 {
        let world = c.world(skeleton, f);
        feet.iter()
            .map(|&v| {
                let p = DVec3::from(Vec3::from(positions[v]));
                (0..nj)
                    .filter(|&j| weights[v * nj + j] != 0.0)
                    .map(|j| {
                        let (q, t) = world[j];
                        (q * rest_rot_inv[j] * (p - rest[j]) + t) * f64::from(weights[v * nj + j])
                    })
                    .sum::<DVec3>()
                    .y
            })
            .fold(f64::INFINITY, f64::min)
    };
    let rest_low = feet
        .iter()
        .map(|&v| f64::from(positions[v][1]))
        .fold(f64::INFINITY, f64::min);
    let rest_lift = match frame {
        ExportFrame::Character if rest_low.is_finite() => -rest_low,
        _ => 0.0,
    };
    let mut placed_skeleton = skeleton.clone();
    placed_skeleton.offsets[0].y += rest_lift;
    let placed_positions = positions
        .iter()
        .map(|p| [p[0], p[1] + rest_lift as f32, p[2]])
        .collect();
    let (mut clip_lift, mut turn) = (0.0, 0.0);
    let placed_clip = clip.filter(|c| c.frames() > 0).map(|c| {
        let rest_root = skeleton.rest_rotations[0];
        let (q0, p0) = c.world(skeleton, 0)[0];
        let facing = q0 * rest_root.inverse() * DVec3::Z;
        let (yaw_q, start) = match frame {
            ExportFrame::Character => {
                clip_lift = -(0..c.frames())
                    .map(|f| lowest_at(c, f))
                    .fold(f64::INFINITY, f64::min);
                if !clip_lift.is_finite() {
                    clip_lift = 0.0;
                }
                if facing.x.hypot(facing.z) > 1e-6 {
                    turn = -facing.x.atan2(facing.z);
                }
                (DQuat::from_rotation_y(turn), DVec3::new(p0.x, 0.0, p0.z))
            }
            ExportFrame::Model => (DQuat::IDENTITY, DVec3::ZERO),
        };
        // The root's world rotation is `rest · local`: turning the world turns the local by the rest's conjugate.
        let local_turn = rest_root.inverse() * yaw_q * rest_root;
        let mut rotations = c.rotations.clone();
        for f in 0..c.frames() {
            let r = &mut rotations[f * c.joints];
            *r = (local_turn * *r).normalize();
        }
        let lift = DVec3::new(0.0, clip_lift, 0.0);
        let mut root: Vec<DVec3> = c.root.iter().map(|&p| yaw_q * (p - start) + lift).collect();
        if root_motion == RootMotion::InPlace {
            let first = root[0];
            for p in &mut root {
                p.x = first.x;
                p.z = first.z;
            }
        }
        Clip {
            rotations,
            root,
            ..c.clone()
        }
    });
    Placed {
        skeleton: placed_skeleton,
        positions: placed_positions,
        clip: placed_clip,
        rest_lift,
        clip_lift,
        turn,
    }
}

/// Per-corner texture coordinates: `vt`, and for each triangle the indices of its corners in `vt`.
pub type UvCorners<'a> = (&'a [[f32; 2]], &'a [[u32; 3]]);

/// A skinned mesh in its skeleton's rest pose, as plain data (what [`gltf_skinned`] exports).
#[derive(Clone, Copy, Debug)]
pub struct SkinnedMesh<'a> {
    /// Rest positions.
    pub positions: &'a [[f32; 3]],
    /// Triangles.
    pub triangles: &'a [[u32; 3]],
    /// Texture coordinates per corner: `(vt, ft)`, one UV triangle per triangle (`None`: no UVs).
    pub uv: Option<UvCorners<'a>>,
    /// Dense skin weights, `positions.len() × joints` (reduced to the top four per vertex on export).
    pub weights: &'a [f32],
    /// Morph targets: a name and one offset per vertex.
    pub morphs: &'a [(String, Vec<[f32; 3]>)],
}

/// The morph-target name of expression direction `e`: the built-in body's name for it (`brows_up`), else
/// `expression{e}`.
pub fn expression_morph_name(e: usize) -> String {
    manikin_smplx::builtin::EXPRESSIONS
        .get(e)
        .map_or(format!("expression{e}"), |n| n.replace(' ', "_"))
}

/// The glTF document of `model` shaped by `betas`, with its first `expressions` expression directions as morph
/// targets, animated by `clip` (on [`Skeleton::smplx`] of the same betas).
///
/// The mesh is the shaped rest mesh (all joints at identity: flat hands, T-pose) split at UV seams when the
/// model has a UV layout; pose correctives are not part of glTF skinning and are left out.
///
/// # Errors
/// When the forward pass refuses `betas`, or `clip` does not fit the skeleton.
///
/// ```
/// use manikin_animate::{gltf_model, ExportOptions};
/// use manikin_smplx::{builtin, LoadOptions};
/// let model = builtin::model(&LoadOptions::default())?;
/// let doc = gltf_model(&model, &[], 4, None, &ExportOptions::default())?;
/// assert_eq!((doc.skeleton.len(), doc.morphs.len()), (55, 4));
/// # Ok::<(), manikin_animate::Error>(())
/// ```
pub fn gltf_model(
    model: &Model,
    betas: &[f32],
    expressions: usize,
    clip: Option<&Clip>,
    options: &ExportOptions,
) -> Result<Document> {
    let skeleton = Skeleton::smplx(model, betas)?;
    let rest = model.forward(&manikin_smplx::Params {
        betas: betas.to_vec(),
        ..Default::default()
    })?;
    let positions: Vec<[f32; 3]> = rest.v_shaped.iter().map(|v| v.to_array()).collect();
    let dense = model.dense_skinning_weights();
    let morphs: Vec<(String, Vec<[f32; 3]>)> = model
        .expression_directions(expressions)
        .into_iter()
        .enumerate()
        .map(|(e, dir)| {
            (
                expression_morph_name(e),
                dir.iter().map(|d| d.to_array()).collect(),
            )
        })
        .collect();
    let mesh = SkinnedMesh {
        positions: &positions,
        triangles: model.faces(),
        uv: model.uv().map(|uv| (&uv.vt[..], &uv.ft[..])),
        weights: &dense,
        morphs: &morphs,
    };
    gltf_skinned(&skeleton, &mesh, clip, options)
}

/// The glTF model of a skinned `mesh` on `skeleton` (its rest pose), animated by `clip`, placed in
/// `options.frame` (see [`place_character`]).
///
/// # Errors
/// [`Error::Shape`](crate::Error::Shape) when `mesh.weights` is not vertices × joints, a morph has not one offset
/// per vertex, a triangle indexes past the positions, or `clip` is for another number of joints;
/// [`Error::Io`](crate::Error::Io) when the UV triangles do not fit the triangles or the UVs, or a position or UV
/// is not finite.
pub fn gltf_skinned(
    skeleton: &Skeleton,
    mesh: &SkinnedMesh,
    clip: Option<&Clip>,
    options: &ExportOptions,
) -> Result<Document> {
    let nj = skeleton.len();
    let nv = mesh.positions.len();
    if mesh.weights.len() != nv * nj
        || mesh.morphs.iter().any(|m| m.1.len() != nv)
        || mesh.triangles.iter().flatten().any(|&i| i as usize >= nv)
    {
        return Err(crate::Error::Shape {
            what: "skinned mesh (weights, morph offsets, triangle indices)".into(),
            expected: format!(
                "{} weights ({nv} vertices × {nj} joints), {nv} offsets per morph, indices < {nv}",
                nv * nj
            ),
            got: format!(
                "{} weights, morphs of {:?} offsets",
                mesh.weights.len(),
                mesh.morphs.iter().map(|m| m.1.len()).collect::<Vec<_>>()
            ),
        });
    }
    if let Some(c) = clip.filter(|c| c.joints != nj) {
        return Err(crate::error::shape_error(
            "clip",
            format!("{nj} joints (the skeleton's)"),
            format!("{} joints", c.joints),
        ));
    }
    let placed = place_character(
        skeleton,
        mesh.positions,
        mesh.weights,
        clip,
        options.frame,
        options.root_motion,
    );
    let (skeleton, clip) = (&placed.skeleton, placed.clip.as_ref());
    let (geometry, origin) = match mesh.uv {
        Some((vt, ft)) => Mesh::split_uv_seams(&placed.positions, mesh.triangles, vt, ft)?,
        None => (
            Mesh {
                positions: placed.positions.clone(),
                normals: None,
                uvs: None,
                triangles: mesh.triangles.to_vec(),
            },
            (0..nv as u32).collect(),
        ),
    };
    let remap = |v: &[f32], stride: usize| -> Vec<f32> {
        origin
            .iter()
            .flat_map(|&o| {
                v[o as usize * stride..(o as usize + 1) * stride]
                    .iter()
                    .copied()
            })
            .collect()
    };
    let skin = top4_weights(&remap(mesh.weights, nj), nj)?;
    let normals = manikin_io::vertex_normals(&geometry.positions, &geometry.triangles)
        .into_iter()
        .map(|n| n.to_array())
        .collect();
    let geometry = Mesh {
        normals: Some(normals),
        ..geometry
    };
    let morphs = mesh
        .morphs
        .iter()
        .map(|(name, offsets)| MorphTarget {
            name: name.clone(),
            positions: origin.iter().map(|&o| offsets[o as usize]).collect(),
        })
        .collect();
    let joints = (0..nj)
        .map(|j| Joint {
            name: skeleton.names[j].clone(),
            parent: skeleton.parents[j],
            translation: skeleton.offsets[j].as_vec3(),
            rotation: skeleton.rest_rotations[j].as_quat().normalize(),
            scale: Vec3::ONE,
        })
        .collect();
    // glTF animates a node's whole rotation: oriented rest joints get `rest · local`.
    let oriented;
    let clip = match clip {
        Some(c)
            if skeleton
                .rest_rotations
                .iter()
                .any(|q| *q != glam::DQuat::IDENTITY) =>
        {
            let rotations = (0..c.frames())
                .flat_map(|f| {
                    c.frame(f)
                        .iter()
                        .zip(&skeleton.rest_rotations)
                        .map(|(l, r)| (*r * *l).normalize())
                })
                .collect();
            oriented = Clip::new(c.fps, c.joints, rotations, c.root.clone())?;
            Some(&oriented)
        }
        other => other,
    };
    let animations = match clip {
        None => Vec::new(),
        Some(c) => vec![gltf_animation(
            c,
            if options.animation_name.is_empty() {
                "motion"
            } else {
                &options.animation_name
            },
        )],
    };
    Ok(Document {
        name: if options.name.is_empty() {
            "body".into()
        } else {
            options.name.clone()
        },
        mesh: geometry,
        skeleton: joints,
        skin: Some(skin),
        morphs,
        texture: options.texture.clone(),
        animations,
    })
}

/// A clip on the SMPL-X skeleton as a glTF animation: LINEAR rotation channels for every joint, the root's
/// translation (its world position, the pelvis having no parent node).
pub fn gltf_animation(clip: &Clip, name: &str) -> Animation {
    let times: Vec<f32> = (0..clip.frames())
        .map(|f| (f as f64 / clip.fps) as f32)
        .collect();
    let mut channels = Vec::with_capacity(clip.joints + 1);
    for j in 0..clip.joints {
        let mut prev = glam::DQuat::IDENTITY;
        let values = (0..clip.frames())
            .flat_map(|f| {
                // Keep neighbouring keys in one hemisphere so viewers slerp the short way.
                let q = clip.frame(f)[j];
                let q = if prev.dot(q) < 0.0 { -q } else { q };
                prev = q;
                q.as_quat().normalize().to_array()
            })
            .collect();
        channels.push(Channel {
            property: Property::Rotation(j),
            interpolation: Interpolation::Linear,
            times: times.clone(),
            values,
        });
    }
    channels.push(Channel {
        property: Property::Translation(0),
        interpolation: Interpolation::Linear,
        times,
        values: clip
            .root
            .iter()
            .flat_map(|p| p.as_vec3().to_array())
            .collect(),
    });
    Animation {
        name: name.to_string(),
        channels,
    }
}

/// SMPL-X joints as VRM 1.0 humanoid bones (`(VRM bone, SMPL-X joint)`): the trunk, eyes and jaw, arms, legs,
/// toes and every finger bone (SMPL-X's thumb1–3 are VRM's metacarpal, proximal and distal).
pub const VRM_BONES: [(&str, &str); 55] = [
    ("hips", "pelvis"),
    ("spine", "spine1"),
    ("chest", "spine2"),
    ("upperChest", "spine3"),
    ("neck", "neck"),
    ("head", "head"),
    ("jaw", "jaw"),
    ("leftEye", "left_eye_smplhf"),
    ("rightEye", "right_eye_smplhf"),
    ("leftUpperLeg", "left_hip"),
    ("leftLowerLeg", "left_knee"),
    ("leftFoot", "left_ankle"),
    ("leftToes", "left_foot"),
    ("rightUpperLeg", "right_hip"),
    ("rightLowerLeg", "right_knee"),
    ("rightFoot", "right_ankle"),
    ("rightToes", "right_foot"),
    ("leftShoulder", "left_collar"),
    ("leftUpperArm", "left_shoulder"),
    ("leftLowerArm", "left_elbow"),
    ("leftHand", "left_wrist"),
    ("rightShoulder", "right_collar"),
    ("rightUpperArm", "right_shoulder"),
    ("rightLowerArm", "right_elbow"),
    ("rightHand", "right_wrist"),
    ("leftThumbMetacarpal", "left_thumb1"),
    ("leftThumbProximal", "left_thumb2"),
    ("leftThumbDistal", "left_thumb3"),
    ("leftIndexProximal", "left_index1"),
    ("leftIndexIntermediate", "left_index2"),
    ("leftIndexDistal", "left_index3"),
    ("leftMiddleProximal", "left_middle1"),
    ("leftMiddleIntermediate", "left_middle2"),
    ("leftMiddleDistal", "left_middle3"),
    ("leftRingProximal", "left_ring1"),
    ("leftRingIntermediate", "left_ring2"),
    ("leftRingDistal", "left_ring3"),
    ("leftLittleProximal", "left_pinky1"),
    ("leftLittleIntermediate", "left_pinky2"),
    ("leftLittleDistal", "left_pinky3"),
    ("rightThumbMetacarpal", "right_thumb1"),
    ("rightThumbProximal", "right_thumb2"),
    ("rightThumbDistal", "right_thumb3"),
    ("rightIndexProximal", "right_index1"),
    ("rightIndexIntermediate", "right_index2"),
    ("rightIndexDistal", "right_index3"),
    ("rightMiddleProximal", "right_middle1"),
    ("rightMiddleIntermediate", "right_middle2"),
    ("rightMiddleDistal", "right_middle3"),
    ("rightRingProximal", "right_ring1"),
    ("rightRingIntermediate", "right_ring2"),
    ("rightRingDistal", "right_ring3"),
    ("rightLittleProximal", "right_pinky1"),
    ("rightLittleIntermediate", "right_pinky2"),
    ("rightLittleDistal", "right_pinky3"),
];

/// VRM presets from the built-in body's named expressions: `(preset, [(morph name, weight)])`. Every morph
/// target a preset does not use becomes a custom expression of its own name.
pub const VRM_PRESETS: [(&str, &[(&str, f32)]); 12] = [
    ("happy", &[("smile", 1.0)]),
    ("sad", &[("frown", 1.0)]),
    ("angry", &[("brows_furrow", 1.0), ("frown", 0.5)]),
    ("surprised", &[("brows_up", 1.0), ("mouth_wide", 0.5)]),
    ("relaxed", &[("smile", 0.4)]),
    (
        "blink",
        &[("left_eye_closed", 1.0), ("right_eye_closed", 1.0)],
    ),
    ("blinkLeft", &[("left_eye_closed", 1.0)]),
    ("blinkRight", &[("right_eye_closed", 1.0)]),
    ("aa", &[("mouth_wide", 1.0)]),
    ("ou", &[("lips_pucker", 1.0)]),
    ("oh", &[("lips_pucker", 0.6), ("mouth_wide", 0.5)]),
    ("ee", &[("smile", 0.6), ("mouth_wide", 0.3)]),
];

/// The VRM description of a document exported from the SMPL-X skeleton: the humanoid bones of [`VRM_BONES`]
/// that `skeleton` has, the presets of [`VRM_PRESETS`] whose morph targets `morphs` has (by name), and one
/// custom expression per morph target no preset uses.
pub fn vrm_avatar(
    skeleton: &Skeleton,
    morphs: &[String],
    meta: manikin_io::vrm::Meta,
) -> manikin_io::vrm::Vrm {
    use manikin_io::vrm::{Expression, Vrm};
    let bones = VRM_BONES
        .iter()
        .filter_map(|(vrm, smplx)| skeleton.index(smplx).map(|j| (vrm.to_string(), j)))
        .collect();
    let index = |name: &str| morphs.iter().position(|m| m == name);
    let mut used = vec![false; morphs.len()];
    let mut expressions: Vec<Expression> = VRM_PRESETS
        .iter()
        .filter_map(|(preset, parts)| {
            let binds: Option<Vec<(usize, f32)>> = parts
                .iter()
                .map(|(n, w)| index(n).map(|m| (m, *w)))
                .collect();
            let binds = binds?;
            for &(m, _) in &binds {
                used[m] = true;
            }
            Some(Expression {
                name: preset.to_string(),
                preset: true,
                binds,
            })
        })
        .collect();
    expressions.extend(
        morphs
            .iter()
            .enumerate()
            .filter(|(m, _)| !used[*m])
            .map(|(m, name)| Expression {
                name: name.clone(),
                preset: false,
                binds: vec![(m, 1.0)],
            }),
    );
    Vrm {
        meta,
        bones,
        expressions,
    }
}
