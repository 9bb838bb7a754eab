//! A skinned, animated glTF model of an SMPL-X body: rest mesh shaped by the betas, 55-joint skeleton, top-4
//! skin weights, expression morph targets, UVs and texture when given, and the clip as one animation.

use glam::{Quat, Vec3};
use manikin_io::gltf::{
    top4_weights, Channel, Clip as GltfClip, Interpolation, Joint, Model as GltfModel, MorphTarget,
    Property,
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
    /// Shape coefficients of the body (empty: the mean shape).
    pub betas: Vec<f32>,
    /// Expression morph targets to include (the first ones of the model; 0 for none).
    pub expressions: usize,
    /// Base-colour texture (needs the model's UV layout).
    pub texture: Option<RgbaImage>,
    /// Name of the animation.
    pub clip_name: String,
}

/// The glTF model of `model` with `options.betas`, animated by `clip` (on [`Skeleton::smplx`] of the same betas).
///
/// The mesh is the shaped rest mesh (all joints at identity: flat hands, T-pose) split at UV seams when the
/// model has a UV layout; pose correctives are not part of glTF skinning and are left out.
pub fn gltf_model(
    model: &Model,
    clip: Option<&Clip>,
    options: &ExportOptions,
) -> Result<GltfModel> {
    let skeleton = Skeleton::smplx(model, &options.betas)?;
    let rest = model.forward(&manikin_smplx::Params {
        betas: options.betas.clone(),
        ..Default::default()
    })?;
    let positions: Vec<[f32; 3]> = rest.v_shaped.iter().map(|v| v.to_array()).collect();
    let nj = model.num_joints();
    let mut dense = vec![0.0f32; positions.len() * nj];
    for v in 0..positions.len() {
        for (j, w) in model.skinning_weights().row(v) {
            dense[v * nj + j] = w;
        }
    }
    let (mesh, origin) = match model.uv() {
        Some(uv) => Mesh::split_uv_seams(&positions, model.faces(), &uv.vt, &uv.ft)?,
        None => (
            Mesh {
                positions: positions.clone(),
                normals: None,
                uvs: None,
                triangles: model.faces().to_vec(),
            },
            (0..positions.len() as u32).collect(),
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
    let skin = top4_weights(&remap(&dense, nj), nj)?;
    let normals = manikin_io::vertex_normals(&mesh.positions, &mesh.triangles)
        .into_iter()
        .map(|n| n.to_array())
        .collect();
    let mesh = Mesh {
        normals: Some(normals),
        ..mesh
    };
    let mut morphs = Vec::new();
    let expression_names = manikin_smplx::builtin::EXPRESSIONS;
    for e in 0..options.expressions.min(model.num_expression()) {
        let dir = model
            .blend_direction(model.num_betas() + e)
            .expect("in range");
        morphs.push(MorphTarget {
            name: expression_names
                .get(e)
                .map_or(format!("expression{e}"), |n| n.replace(' ', "_")),
            positions: origin.iter().map(|&o| dir[o as usize].to_array()).collect(),
        });
    }
    let joints = (0..nj)
        .map(|j| Joint {
            name: skeleton.names[j].clone(),
            parent: skeleton.parents[j],
            translation: skeleton.offsets[j].as_vec3(),
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        })
        .collect();
    let clips = match clip {
        None => Vec::new(),
        Some(c) => vec![gltf_clip(
            c,
            if options.clip_name.is_empty() {
                "motion"
            } else {
                &options.clip_name
            },
        )],
    };
    Ok(GltfModel {
        name: if options.name.is_empty() {
            "body".into()
        } else {
            options.name.clone()
        },
        mesh,
        skeleton: joints,
        skin: Some(skin),
        morphs,
        texture: options.texture.clone(),
        clips,
    })
}

/// A clip on the SMPL-X skeleton as a glTF animation: LINEAR rotation channels for every joint, the root's
/// translation (its world position, the pelvis having no parent node).
pub fn gltf_clip(clip: &Clip, name: &str) -> GltfClip {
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
    GltfClip {
        name: name.to_string(),
        channels,
    }
}
