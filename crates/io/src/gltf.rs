//! glTF 2.0: a skinned, morph-targeted, textured, animated model written as one `.glb` (or `.gltf` + `.bin` +
//! `.png`) with `gltf-json`, and read back with `gltf`.
//!
//! The layout is what viewers expect: the mesh node sits at the scene root with no transform, the joints form
//! their own node tree, inverse bind matrices are the inverses of the joints' rest world transforms, weights are
//! at most four per vertex and sum to one in `f32` exactly as the Khronos validator adds them, and morph target
//! names go to `mesh.extras.targetNames`. Y up, metres, rotations as unit quaternions `(x, y, z, w)`.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::Path;

use glam::{Mat4, Quat, Vec3};
use gltf_json as json;
use json::validation::{Checked::Valid, USize64};

use crate::error::format_error;
use crate::{Error, Mesh, Result, RgbaImage};

/// A joint of a skeleton, with its rest transform relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// Index of the parent joint (parents come first); `None` for a root.
    pub parent: Option<usize>,
    /// Rest translation relative to the parent (metres).
    pub translation: Vec3,
    /// Rest rotation relative to the parent.
    pub rotation: Quat,
    /// Rest scale.
    pub scale: Vec3,
}

/// Per-vertex skinning: up to four joints and weights per vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct Skin {
    /// Joint indices (into the skeleton) per vertex; unused slots are 0 with weight 0.
    pub joints: Vec<[u16; 4]>,
    /// Weights per vertex, summing to 1.
    pub weights: Vec<[f32; 4]>,
}

/// A morph target (blend shape): per-vertex position offsets.
#[derive(Clone, Debug, PartialEq)]
pub struct MorphTarget {
    /// The target's name (e.g. an expression).
    pub name: String,
    /// Position offsets, one per vertex (metres).
    pub positions: Vec<[f32; 3]>,
}

/// How an animation channel interpolates between keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Linear (spherical for rotations).
    Linear,
    /// Hold each key until the next.
    Step,
    /// Cubic Hermite: each key stores in-tangent, value, out-tangent.
    CubicSpline,
}

/// What an animation channel drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Property {
    /// A joint's translation (3 values a key).
    Translation(usize),
    /// A joint's rotation (4 values a key: x, y, z, w).
    Rotation(usize),
    /// A joint's scale (3 values a key).
    Scale(usize),
    /// The mesh's morph target weights (one value per target a key).
    MorphWeights,
}

/// One animated property: key times and values.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// What is animated.
    pub property: Property,
    /// How keys are interpolated.
    pub interpolation: Interpolation,
    /// Key times in seconds, strictly increasing.
    pub times: Vec<f32>,
    /// Key values, key after key (for cubic splines: in-tangent, value, out-tangent per key).
    pub values: Vec<f32>,
}

/// A named animation.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    /// The animation's name.
    pub name: String,
    /// Its channels; at most one per property.
    pub channels: Vec<Channel>,
}

impl Channel {
    /// The channel's value at time `t` (seconds), as glTF viewers interpolate it: clamped outside the keys,
    /// LINEAR as lerp (slerp for rotations), STEP holding each key, CUBICSPLINE as the spec's Hermite form;
    /// rotations come out normalised.
    pub fn sample(&self, t: f32) -> Vec<f32> {
        let keys = self.times.len();
        let cubic = self.interpolation == Interpolation::CubicSpline;
        let width = self.values.len() / keys / if cubic { 3 } else { 1 };
        let value = |k: usize| -> &[f32] {
            let start = if cubic {
                (3 * k + 1) * width
            } else {
                k * width
            };
            &self.values[start..start + width]
        };
        let is_rotation = matches!(self.property, Property::Rotation(_));
        let k = self.times.partition_point(|&x| x <= t);
        let mut out: Vec<f32> = if k == 0 {
            value(0).to_vec()
        } else if k == keys {
            value(keys - 1).to_vec()
        } else {
            let (k0, k1) = (k - 1, k);
            let td = self.times[k1] - self.times[k0];
            let s = (t - self.times[k0]) / td;
            match self.interpolation {
                Interpolation::Step => value(k0).to_vec(),
                Interpolation::Linear if is_rotation => {
                    let q = |v: &[f32]| Quat::from_xyzw(v[0], v[1], v[2], v[3]);
                    q(value(k0)).slerp(q(value(k1)), s).to_array().to_vec()
                }
                Interpolation::Linear => value(k0)
                    .iter()
                    .zip(value(k1))
                    .map(|(a, b)| a + s * (b - a))
                    .collect(),
                Interpolation::CubicSpline => {
                    let out_tangent = &self.values[(3 * k0 + 2) * width..(3 * k0 + 3) * width];
                    let in_tangent = &self.values[(3 * k1) * width..(3 * k1 + 1) * width];
                    let (s2, s3) = (s * s, s * s * s);
                    (0..width)
                        .map(|i| {
                            (2.0 * s3 - 3.0 * s2 + 1.0) * value(k0)[i]
                                + td * (s3 - 2.0 * s2 + s) * out_tangent[i]
                                + (-2.0 * s3 + 3.0 * s2) * value(k1)[i]
                                + td * (s3 - s2) * in_tangent[i]
                        })
                        .collect()
                }
            }
        };
        if is_rotation {
            let n = out.iter().map(|x| x * x).sum::<f32>().sqrt();
            out.iter_mut().for_each(|x| *x /= n);
        }
        out
    }
}

impl Animation {
    /// The clip's length in seconds (its last key time).
    pub fn duration(&self) -> f32 {
        self.channels
            .iter()
            .filter_map(|c| c.times.last().copied())
            .fold(0.0, f32::max)
    }
}

/// A complete model: mesh, optional skeleton and skin, morph targets, a base-colour texture and animations.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Document {
    /// The model's name.
    pub name: String,
    /// The mesh (UVs needed for the texture).
    pub mesh: Mesh,
    /// The joints, parents before children.
    pub skeleton: Vec<Joint>,
    /// Skinning of the mesh to the skeleton (`None`: rigid).
    pub skin: Option<Skin>,
    /// Morph targets.
    pub morphs: Vec<MorphTarget>,
    /// Base-colour texture.
    pub texture: Option<RgbaImage>,
    /// Animations.
    pub animations: Vec<Animation>,
}

impl Document {
    /// Each joint's rest transform in world space.
    pub fn rest_world(&self) -> Vec<Mat4> {
        let mut world: Vec<Mat4> = Vec::with_capacity(self.skeleton.len());
        for j in &self.skeleton {
            let local = Mat4::from_scale_rotation_translation(j.scale, j.rotation, j.translation);
            world.push(match j.parent {
                Some(p) => world[p] * local,
                None => local,
            });
        }
        world
    }

    /// World transforms of every joint at time `t` of `clip` (rest transforms where the clip has no channel).
    pub fn pose(&self, clip: &Animation, t: f32) -> Vec<Mat4> {
        let mut local: Vec<(Vec3, Quat, Vec3)> = self
            .skeleton
            .iter()
            .map(|j| (j.translation, j.rotation, j.scale))
            .collect();
        for c in &clip.channels {
            let v = c.sample(t);
            match c.property {
                Property::Translation(j) => local[j].0 = Vec3::new(v[0], v[1], v[2]),
                Property::Rotation(j) => local[j].1 = Quat::from_xyzw(v[0], v[1], v[2], v[3]),
                Property::Scale(j) => local[j].2 = Vec3::new(v[0], v[1], v[2]),
                Property::MorphWeights => {}
            }
        }
        let mut world: Vec<Mat4> = Vec::with_capacity(local.len());
        for (j, (t, r, s)) in local.into_iter().enumerate() {
            let m = Mat4::from_scale_rotation_translation(s, r, t);
            world.push(match self.skeleton[j].parent {
                Some(p) => world[p] * m,
                None => m,
            });
        }
        world
    }

    /// The mesh as a viewer draws it at time `t` of `clip` (`None`: at rest): morph targets at the clip's
    /// weights (zero without a weights channel), then each vertex skinned by its four joints (world pose times
    /// inverse rest). A rigid mesh is only morphed.
    pub fn skinned_positions(&self, clip: Option<&Animation>, t: f32) -> Vec<Vec3> {
        let weights: Vec<f32> = clip
            .and_then(|c| {
                c.channels
                    .iter()
                    .find(|ch| ch.property == Property::MorphWeights)
            })
            .map(|ch| ch.sample(t))
            .unwrap_or_default();
        let positions = self.mesh.positions.iter().enumerate().map(|(v, &p)| {
            self.morphs
                .iter()
                .zip(&weights)
                .fold(Vec3::from(p), |acc, (m, &w)| {
                    acc + Vec3::from(m.positions[v]) * w
                })
        });
        let Some(skin) = &self.skin else {
            return positions.collect();
        };
        let pose = match clip {
            Some(c) => self.pose(c, t),
            None => self.rest_world(),
        };
        let m: Vec<Mat4> = pose
            .iter()
            .zip(self.rest_world())
            .map(|(w, r)| *w * r.inverse())
            .collect();
        positions
            .zip(skin.joints.iter().zip(&skin.weights))
            .map(|(p, (j, w))| {
                (0..4)
                    .map(|k| m[usize::from(j[k])].transform_point3(p) * w[k])
                    .sum()
            })
            .collect()
    }

    /// Checks every count, index, time and quaternion the writer relies on.
    ///
    /// # Errors
    /// [`Error::Shape`] / [`Error::Value`] from [`Mesh::validate`]; [`Error::Value`] for the rest: a joint before
    /// its parent or with a non-finite transform, a skin or morph target that does not fit the mesh and skeleton,
    /// a texture without UVs, or an animation channel that is not well formed (no target, animated twice, wrong
    /// value count, bad times, a non-unit rotation).
    pub fn validate(&self) -> Result<()> {
        self.mesh.validate()?;
        let n = self.mesh.positions.len();
        let nj = self.skeleton.len();
        let bad = |what: &str, message: String| {
            Err(Error::Value {
                what: what.into(),
                message,
            })
        };
        for (i, j) in self.skeleton.iter().enumerate() {
            if j.parent.is_some_and(|p| p >= i) {
                return bad(
                    "skeleton",
                    format!("joint {i} ({}) comes before its parent", j.name),
                );
            }
            if !(j.translation.is_finite() && j.rotation.is_finite() && j.scale.is_finite()) {
                return bad(
                    "skeleton",
                    format!("joint {i} ({}) has a non-finite transform", j.name),
                );
            }
        }
        if let Some(s) = &self.skin {
            if nj == 0 || s.joints.len() != n || s.weights.len() != n {
                return bad(
                    "skin",
                    format!("needs a skeleton and {n} joint/weight quadruples"),
                );
            }
            for (v, (js, ws)) in s.joints.iter().zip(&s.weights).enumerate() {
                if js.iter().any(|&j| j as usize >= nj)
                    || ws.iter().any(|w| !(w.is_finite() && *w >= 0.0))
                {
                    return bad(
                        "skin",
                        format!("vertex {v}: joint out of range or bad weight"),
                    );
                }
                if (f32_sum(ws) - 1.0).abs() > 2e-7 * ws.iter().filter(|w| **w > 0.0).count() as f32
                {
                    return bad(
                        "skin",
                        format!("vertex {v}: weights sum to {}, not 1", f32_sum(ws)),
                    );
                }
            }
        }
        for m in &self.morphs {
            if m.positions.len() != n || m.positions.iter().flatten().any(|c| !c.is_finite()) {
                return bad(
                    "morph target",
                    format!("{}: needs {n} finite offsets", m.name),
                );
            }
        }
        if self.texture.is_some() && self.mesh.uvs.is_none() {
            return bad("texture", "a texture needs UVs on the mesh".into());
        }
        for clip in &self.animations {
            let mut seen = std::collections::HashSet::new();
            for c in &clip.channels {
                let what = format!("animation {} channel {:?}", clip.name, c.property);
                if !seen.insert(c.property) {
                    return bad(&what, "animated twice".into());
                }
                let width = match c.property {
                    Property::Translation(j) | Property::Scale(j) if j < nj => 3,
                    Property::Rotation(j) if j < nj => 4,
                    Property::MorphWeights if !self.morphs.is_empty() => self.morphs.len(),
                    _ => return bad(&what, "targets a joint or morph that does not exist".into()),
                };
                let per_key = if c.interpolation == Interpolation::CubicSpline {
                    3 * width
                } else {
                    width
                };
                let min_keys = if c.interpolation == Interpolation::CubicSpline {
                    2
                } else {
                    1
                };
                if c.times.len() < min_keys || c.values.len() != c.times.len() * per_key {
                    return bad(
                        &what,
                        format!(
                            "{} keys need {} values, got {}",
                            c.times.len(),
                            c.times.len() * per_key,
                            c.values.len()
                        ),
                    );
                }
                if c.times.iter().chain(&c.values).any(|x| !x.is_finite())
                    || c.times.windows(2).any(|w| w[1] <= w[0])
                    || c.times[0] < 0.0
                {
                    return bad(
                        &what,
                        "times must be finite, non-negative and strictly increasing".into(),
                    );
                }
                if let Property::Rotation(_) = c.property {
                    let values = if c.interpolation == Interpolation::CubicSpline {
                        c.values
                            .chunks_exact(12)
                            .map(|k| &k[4..8])
                            .collect::<Vec<_>>()
                    } else {
                        c.values.chunks_exact(4).collect()
                    };
                    if let Some(k) = values.iter().position(|q| {
                        (q.iter().map(|x| x * x).sum::<f32>().sqrt() - 1.0).abs() > 1e-5
                    }) {
                        return bad(&what, format!("key {k} is not a unit quaternion"));
                    }
                }
            }
        }
        Ok(())
    }
}

/// The validator's weight sum: float32, in slot order.
fn f32_sum(w: &[f32; 4]) -> f32 {
    ((w[0] + w[1]) + w[2]) + w[3]
}

/// What a glTF client should find in `model` (the expectations `tests/clients/check.mjs` reads): bone and morph
/// counts, the animations and their durations, the texture size, the world positions of `bones` at `times`
/// in the first animation as [`Document::pose`] computes them, and the lowest point of the drawn mesh
/// ([`Document::skinned_positions`]) at rest and at those times.
///
/// # Errors
/// [`Error::Value`] when a name in `bones` is not a joint of the skeleton.
pub fn client_expectations(
    model: &Document,
    bones: &[&str],
    times: &[f32],
) -> Result<serde_json::Value> {
    let mut samples = Vec::new();
    if let Some(clip) = model.animations.first() {
        for &t in times {
            let pose = model.pose(clip, t);
            for &b in bones {
                let j = model
                    .skeleton
                    .iter()
                    .position(|x| x.name == b)
                    .ok_or_else(|| Error::Value {
                        what: "expectations".into(),
                        message: format!("no bone {b}"),
                    })?;
                let p = pose[j].w_axis.truncate();
                samples.push(serde_json::json!({ "animation": clip.name, "time": t, "bone": b, "world_position": [p.x, p.y, p.z] }));
            }
        }
    }
    // The lowest point of the drawn mesh at rest and at each time: where the character stands.
    let lowest = |clip: Option<&Animation>, t: f32| {
        model
            .skinned_positions(clip, t)
            .iter()
            .map(|p| p.y)
            .fold(f32::INFINITY, f32::min)
    };
    let mut lowest_points =
        vec![serde_json::json!({ "animation": null, "time": 0.0, "y": lowest(None, 0.0) })];
    if let Some(clip) = model.animations.first() {
        for &t in times {
            lowest_points.push(serde_json::json!({ "animation": clip.name, "time": t, "y": lowest(Some(clip), t) }));
        }
    }
    Ok(serde_json::json!({
        "bones": model.skeleton.len(),
        "morph_targets": model.morphs.iter().map(|m| m.name.clone()).collect::<Vec<_>>(),
        "animations": model.animations.iter().map(|c| serde_json::json!({ "name": c.name, "duration": c.duration() })).collect::<Vec<_>>(),
        "texture": model.texture.as_ref().map(|t| [t.width(), t.height()]),
        "samples": samples,
        "lowest_points": lowest_points,
    }))
}

/// Reduces dense per-vertex weights (`num_vertices × num_joints`, row-major) to the four largest per vertex,
/// renormalised so that their `f32` sum in slot order is 1 within the validator's tolerance (the residual goes to
/// the largest weight). Weights below 1e-6 are dropped; a vertex with no weight is bound fully to joint 0.
///
/// # Errors
/// [`Error::Shape`] when `num_joints` is 0 or above 65 536, or `dense.len()` is not a multiple of it.
pub fn top4_weights(dense: &[f32], num_joints: usize) -> Result<Skin> {
    if num_joints == 0
        || !dense.len().is_multiple_of(num_joints)
        || num_joints > u16::MAX as usize + 1
    {
        return Err(Error::Shape {
            what: "skin weights".into(),
            expected: format!("a multiple of {num_joints}"),
            got: dense.len().to_string(),
        });
    }
    let mut joints = Vec::with_capacity(dense.len() / num_joints);
    let mut weights = Vec::with_capacity(dense.len() / num_joints);
    for row in dense.chunks_exact(num_joints) {
        let mut best: Vec<(usize, f64)> = row
            .iter()
            .enumerate()
            .map(|(j, &w)| (j, f64::from(w.max(0.0))))
            .filter(|x| x.1 >= 1e-6)
            .collect();
        best.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        best.truncate(4);
        let total: f64 = best.iter().map(|x| x.1).sum();
        let (mut js, mut ws) = ([0u16; 4], [0f32; 4]);
        if total <= 0.0 {
            ws[0] = 1.0;
        } else {
            for (k, (j, w)) in best.iter().enumerate() {
                js[k] = *j as u16;
                ws[k] = (w / total) as f32;
            }
            ws[0] += 1.0 - f32_sum(&ws);
        }
        joints.push(js);
        weights.push(ws);
    }
    Ok(Skin { joints, weights })
}

/// Where the buffer and image of a written model go.
enum Container<'a> {
    /// One `.glb`: buffer and image in the binary chunk.
    Glb,
    /// `.gltf` JSON with the buffer and the PNG next to it under these file names.
    Separate { bin: &'a str, png: &'a str },
}

/// The model as `.glb` bytes.
///
/// # Errors
/// As [`Document::validate`]; [`Error::Format`] when the texture, the JSON or the GLB container cannot be encoded.
pub fn glb_bytes(model: &Document) -> Result<Vec<u8>> {
    let (root, bin, _) = build(model, Container::Glb)?;
    let json = json::serialize::to_vec(&root).map_err(|e| format_error("glTF", e.to_string()))?;
    pack_glb(json, bin)
}

/// [`glb_bytes`] with the glTF JSON changed by `edit` before it is packed (extensions such as VRM's).
pub(crate) fn glb_bytes_with(
    model: &Document,
    edit: impl FnOnce(&mut serde_json::Value) -> Result<()>,
) -> Result<Vec<u8>> {
    let (root, bin, _) = build(model, Container::Glb)?;
    let mut value = serde_json::to_value(&root).map_err(|e| format_error("glTF", e.to_string()))?;
    edit(&mut value)?;
    let json = serde_json::to_vec(&value).map_err(|e| format_error("glTF", e.to_string()))?;
    pack_glb(json, bin)
}

fn pack_glb(json: Vec<u8>, bin: Vec<u8>) -> Result<Vec<u8>> {
    let glb = gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: 0,
        },
        json: Cow::Owned(json),
        bin: Some(Cow::Owned(bin)),
    };
    glb.to_vec().map_err(|e| format_error("GLB", e.to_string()))
}

/// Writes the model as one `.glb` file, atomically.
///
/// # Errors
/// As [`glb_bytes`]; [`Error::Io`] when the file cannot be written.
pub fn write_glb(path: impl AsRef<Path>, model: &Document) -> Result<()> {
    crate::write_atomic(path, &glb_bytes(model)?)
}

/// Writes the model as `NAME.gltf` with `NAME.bin` and (with a texture) `NAME.png` beside it, each atomically.
///
/// # Errors
/// As [`Document::validate`]; [`Error::Format`] when the texture or the JSON cannot be encoded; [`Error::Io`] when
/// one of the files cannot be written.
pub fn write_gltf(path: impl AsRef<Path>, model: &Document) -> Result<()> {
    let path = path.as_ref();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "model".into());
    let (bin_name, png_name) = (format!("{stem}.bin"), format!("{stem}.png"));
    let (root, bin, png) = build(
        model,
        Container::Separate {
            bin: &bin_name,
            png: &png_name,
        },
    )?;
    let json = json::serialize::to_string_pretty(&root)
        .map_err(|e| format_error("glTF", e.to_string()))?;
    crate::write_atomic(path.with_file_name(&bin_name), &bin)?;
    if let Some(png) = png {
        crate::write_atomic(path.with_file_name(&png_name), &png)?;
    }
    crate::write_atomic(path, json.as_bytes())
}

/// Collects bufferViews in one binary buffer, each 4-byte aligned.
struct Bin {
    data: Vec<u8>,
}

impl Bin {
    fn view(
        &mut self,
        root: &mut json::Root,
        bytes: &[u8],
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        while !self.data.len().is_multiple_of(4) {
            self.data.push(0);
        }
        let offset = self.data.len();
        self.data.extend_from_slice(bytes);
        root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    /// An accessor over `values` (f32/u16/u32 components), `width` components an element.
    #[allow(clippy::too_many_arguments)]
    fn accessor(
        &mut self,
        root: &mut json::Root,
        bytes: &[u8],
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: Option<json::buffer::Target>,
        bounds: Option<(Vec<f32>, Vec<f32>)>,
    ) -> json::Index<json::Accessor> {
        let view = self.view(root, bytes, target);
        let (min, max) = match bounds {
            Some((lo, hi)) => (Some(serde_json::json!(lo)), Some(serde_json::json!(hi))),
            None => (None, None),
        };
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    fn floats(
        &mut self,
        root: &mut json::Root,
        values: &[f32],
        width: usize,
        target: Option<json::buffer::Target>,
        bounds: bool,
    ) -> json::Index<json::Accessor> {
        use json::accessor::Type;
        let type_ = match width {
            1 => Type::Scalar,
            2 => Type::Vec2,
            3 => Type::Vec3,
            4 => Type::Vec4,
            _ => Type::Mat4,
        };
        let b = bounds.then(|| min_max(values, width));
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        self.accessor(
            root,
            &bytes,
            values.len() / width,
            json::accessor::ComponentType::F32,
            type_,
            target,
            b,
        )
    }
}

fn min_max(values: &[f32], width: usize) -> (Vec<f32>, Vec<f32>) {
    let mut lo = vec![f32::INFINITY; width];
    let mut hi = vec![f32::NEG_INFINITY; width];
    for e in values.chunks_exact(width) {
        for k in 0..width {
            lo[k] = lo[k].min(e[k]);
            hi[k] = hi[k].max(e[k]);
        }
    }
    (lo, hi)
}

fn name(s: &str) -> Option<String> {
    (!s.is_empty()).then(|| s.to_string())
}

/// The glTF document, its binary buffer and (for separate files) the PNG.
fn build(model: &Document, container: Container) -> Result<(json::Root, Vec<u8>, Option<Vec<u8>>)> {
    use json::accessor::{ComponentType, Type};
    use json::buffer::Target::{ArrayBuffer, ElementArrayBuffer};
    use json::mesh::Semantic;
    model.validate()?;
    let mut root = json::Root::default();
    root.asset.generator = Some("manikin-io".into());
    let mut bin = Bin { data: Vec::new() };
    let mesh = &model.mesh;
    let n = mesh.positions.len();

    let mut attributes = BTreeMap::new();
    let positions: Vec<f32> = mesh.positions.iter().flatten().copied().collect();
    attributes.insert(
        Valid(Semantic::Positions),
        bin.floats(&mut root, &positions, 3, Some(ArrayBuffer), true),
    );
    if let Some(normals) = &mesh.normals {
        let v: Vec<f32> = normals.iter().flatten().copied().collect();
        attributes.insert(
            Valid(Semantic::Normals),
            bin.floats(&mut root, &v, 3, Some(ArrayBuffer), false),
        );
    }
    if let Some(uvs) = &mesh.uvs {
        let v: Vec<f32> = uvs.iter().flatten().copied().collect();
        attributes.insert(
            Valid(Semantic::TexCoords(0)),
            bin.floats(&mut root, &v, 2, Some(ArrayBuffer), false),
        );
    }
    if let Some(skin) = &model.skin {
        let bytes: Vec<u8> = skin
            .joints
            .iter()
            .flatten()
            .flat_map(|j| j.to_le_bytes())
            .collect();
        let joints = bin.accessor(
            &mut root,
            &bytes,
            n,
            ComponentType::U16,
            Type::Vec4,
            Some(ArrayBuffer),
            None,
        );
        attributes.insert(Valid(Semantic::Joints(0)), joints);
        let w: Vec<f32> = skin.weights.iter().flatten().copied().collect();
        attributes.insert(
            Valid(Semantic::Weights(0)),
            bin.floats(&mut root, &w, 4, Some(ArrayBuffer), false),
        );
    }
    let idx: Vec<u8> = mesh
        .triangles
        .iter()
        .flatten()
        .flat_map(|i| i.to_le_bytes())
        .collect();
    let indices = bin.accessor(
        &mut root,
        &idx,
        mesh.triangles.len() * 3,
        ComponentType::U32,
        Type::Scalar,
        Some(ElementArrayBuffer),
        None,
    );
    let targets = (!model.morphs.is_empty()).then(|| {
        model
            .morphs
            .iter()
            .map(|m| {
                let d: Vec<f32> = m.positions.iter().flatten().copied().collect();
                json::mesh::MorphTarget {
                    positions: Some(bin.floats(&mut root, &d, 3, Some(ArrayBuffer), true)),
                    normals: None,
                    tangents: None,
                }
            })
            .collect()
    });

    let mut png = None;
    let material = match &model.texture {
        Some(img) => {
            let bytes = crate::image::png_bytes(img)?;
            let image = match container {
                Container::Glb => json::Image {
                    buffer_view: Some(bin.view(&mut root, &bytes, None)),
                    mime_type: Some(json::image::MimeType("image/png".into())),
                    name: Some("base_color".into()),
                    uri: None,
                    extensions: None,
                    extras: Default::default(),
                },
                Container::Separate { png: uri, .. } => {
                    png = Some(bytes);
                    json::Image {
                        buffer_view: None,
                        mime_type: None,
                        name: Some("base_color".into()),
                        uri: Some(uri.to_string()),
                        extensions: None,
                        extras: Default::default(),
                    }
                }
            };
            let image = root.push(image);
            let sampler = root.push(json::texture::Sampler {
                mag_filter: Some(Valid(json::texture::MagFilter::Linear)),
                min_filter: Some(Valid(json::texture::MinFilter::LinearMipmapLinear)),
                ..Default::default()
            });
            let texture = root.push(json::Texture {
                name: None,
                sampler: Some(sampler),
                source: image,
                extensions: None,
                extras: Default::default(),
            });
            let mut m = json::Material {
                name: Some("skin".into()),
                ..Default::default()
            };
            m.pbr_metallic_roughness.base_color_texture = Some(json::texture::Info {
                index: texture,
                tex_coord: 0,
                extensions: None,
                extras: Default::default(),
            });
            m.pbr_metallic_roughness.metallic_factor = json::material::StrengthFactor(0.0);
            m.pbr_metallic_roughness.roughness_factor = json::material::StrengthFactor(0.8);
            Some(root.push(m))
        }
        None => None,
    };
    let extras = if model.morphs.is_empty() {
        None
    } else {
        let names: Vec<&str> = model.morphs.iter().map(|m| m.name.as_str()).collect();
        let raw = serde_json::json!({ "targetNames": names }).to_string();
        Some(
            serde_json::value::RawValue::from_string(raw)
                .map_err(|e| format_error("glTF", e.to_string()))?,
        )
    };
    let gltf_mesh = root.push(json::Mesh {
        extensions: None,
        extras,
        name: name(&model.name),
        primitives: vec![json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: Default::default(),
            indices: Some(indices),
            material,
            mode: Valid(json::mesh::Mode::Triangles),
            targets,
        }],
        weights: (!model.morphs.is_empty()).then(|| vec![0.0; model.morphs.len()]),
    });

    // Node 0 is the mesh; joints follow in skeleton order, so joint j is node j + 1.
    let mesh_node = root.push(json::Node {
        mesh: Some(gltf_mesh),
        name: name(&model.name),
        ..Default::default()
    });
    let joint_node = |j: usize| json::Index::<json::Node>::new(j as u32 + 1);
    for (i, j) in model.skeleton.iter().enumerate() {
        let children: Vec<_> = (i + 1..model.skeleton.len())
            .filter(|&c| model.skeleton[c].parent == Some(i))
            .map(joint_node)
            .collect();
        let r = j.rotation.normalize();
        root.push(json::Node {
            name: name(&j.name),
            translation: Some(j.translation.to_array()),
            rotation: Some(json::scene::UnitQuaternion([r.x, r.y, r.z, r.w])),
            scale: (j.scale != Vec3::ONE).then(|| j.scale.to_array()),
            children: (!children.is_empty()).then_some(children),
            ..Default::default()
        });
    }
    let roots: Vec<_> = (0..model.skeleton.len())
        .filter(|&j| model.skeleton[j].parent.is_none())
        .map(joint_node)
        .collect();
    if model.skin.is_some() {
        let ibm: Vec<f32> = model
            .rest_world()
            .iter()
            .flat_map(|m| m.inverse().to_cols_array())
            .collect();
        let ibm = bin.floats(&mut root, &ibm, 16, None, false);
        let skin = root.push(json::Skin {
            extensions: None,
            extras: Default::default(),
            inverse_bind_matrices: Some(ibm),
            joints: (0..model.skeleton.len()).map(joint_node).collect(),
            name: None,
            skeleton: (roots.len() == 1).then(|| roots[0]),
        });
        root.nodes[0].skin = Some(skin);
    }
    let mut scene_nodes = vec![mesh_node];
    scene_nodes.extend(roots);
    let scene = root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: None,
        nodes: scene_nodes,
    });
    root.scene = Some(scene);

    for clip in &model.animations {
        let mut samplers = Vec::new();
        let mut channels = Vec::new();
        let mut inputs: Vec<(&[f32], json::Index<json::Accessor>)> = Vec::new();
        for c in &clip.channels {
            // Channels with the same key times share one input accessor.
            let input = match inputs.iter().find(|(t, _)| *t == c.times.as_slice()) {
                Some((_, i)) => *i,
                None => {
                    let i = bin.floats(&mut root, &c.times, 1, None, true);
                    inputs.push((&c.times, i));
                    i
                }
            };
            let (node, path, width) = match c.property {
                Property::Translation(j) => {
                    (joint_node(j), json::animation::Property::Translation, 3)
                }
                Property::Rotation(j) => (joint_node(j), json::animation::Property::Rotation, 4),
                Property::Scale(j) => (joint_node(j), json::animation::Property::Scale, 3),
                Property::MorphWeights => {
                    (mesh_node, json::animation::Property::MorphTargetWeights, 1)
                }
            };
            let output = bin.floats(&mut root, &c.values, width, None, false);
            let interpolation = match c.interpolation {
                Interpolation::Linear => json::animation::Interpolation::Linear,
                Interpolation::Step => json::animation::Interpolation::Step,
                Interpolation::CubicSpline => json::animation::Interpolation::CubicSpline,
            };
            let sampler = json::Index::push(
                &mut samplers,
                json::animation::Sampler {
                    extensions: None,
                    extras: Default::default(),
                    input,
                    interpolation: Valid(interpolation),
                    output,
                },
            );
            channels.push(json::animation::Channel {
                sampler,
                target: json::animation::Target {
                    extensions: None,
                    extras: Default::default(),
                    node,
                    path: Valid(path),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
        root.push(json::Animation {
            extensions: None,
            extras: Default::default(),
            channels,
            name: name(&clip.name),
            samplers,
        });
    }

    while !bin.data.len().is_multiple_of(4) {
        bin.data.push(0);
    }
    let uri = match container {
        Container::Glb => None,
        Container::Separate { bin, .. } => Some(bin.to_string()),
    };
    root.push(json::Buffer {
        byte_length: USize64::from(bin.data.len()),
        name: None,
        uri,
        extensions: None,
        extras: Default::default(),
    });
    Ok((root, bin.data, png))
}

/// Reads a `.glb` (as written by [`write_glb`], or any single-mesh skinned glTF with embedded data): the first
/// mesh's first primitive, the first skin's joints, morph targets and names, the base-colour texture and all
/// animations.
///
/// # Errors
/// [`Error::Format`] when the bytes are not a well-formed GLB with a binary chunk, or the model is not one this
/// reader takes (no mesh or positions, out-of-range accessors, an external image, an undecodable texture, …);
/// errors of [`Document::validate`] on what was read.
pub fn read_glb(bytes: &[u8]) -> Result<Document> {
    let doc = parse(bytes)?;
    let blob = doc
        .blob
        .as_deref()
        .ok_or_else(|| format_error("glTF", "no binary chunk"))?;
    read_document(&doc, blob, &|uri| {
        Err(format_error(
            "glTF",
            format!("a .glb cannot refer to the external image {uri:?}"),
        ))
    })
}

/// Reads a `.gltf` whose one buffer and images are files beside it (as [`write_gltf`] writes them).
///
/// # Errors
/// [`Error::Io`] when the file or a buffer or image beside it cannot be read; otherwise as [`read_glb`], with
/// [`Error::Format`] also for a URI that is not a plain relative file name.
pub fn read_gltf(path: impl AsRef<Path>) -> Result<Document> {
    use crate::error::IoContext;
    let path = path.as_ref();
    let dir = path.parent().unwrap_or(Path::new("."));
    let doc = parse(&std::fs::read(path).at(path)?).map_err(|e| match e {
        Error::Format { message, .. } => {
            format_error("glTF", format!("{}: {message}", path.display()))
        }
        e => e,
    })?;
    // Only plain relative file names: no data URIs, no escaping the directory.
    let file = |uri: &str| -> Result<Vec<u8>> {
        if uri.contains(':') || uri.starts_with('/') || uri.split('/').any(|c| c == "..") {
            return Err(format_error(
                "glTF",
                format!("unsupported URI {uri:?} (a relative file name is needed)"),
            ));
        }
        let p = dir.join(uri);
        std::fs::read(&p).at(&p)
    };
    let bin = match doc.buffers().next().map(|b| b.source()) {
        Some(gltf::buffer::Source::Uri(uri)) => file(uri)?,
        Some(gltf::buffer::Source::Bin) => {
            return Err(format_error(
                "glTF",
                "a .gltf cannot use a GLB binary chunk",
            ))
        }
        None => Vec::new(),
    };
    read_document(&doc, &bin, &file)
}

/// Parses and validates a glTF document (JSON or GLB). gltf-json's validator indexes a primitive's POSITION
/// accessor before checking that it exists, so that index is checked first: malformed input is an error, not a
/// panic (found by fuzzing).
fn parse(bytes: &[u8]) -> Result<gltf::Gltf> {
    // gltf subtracts the header size from the declared length unchecked (found by fuzzing): check it first.
    if bytes.starts_with(b"glTF") {
        let declared = bytes
            .get(8..12)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
        if !declared.is_some_and(|d| (12..=bytes.len()).contains(&d)) {
            return Err(format_error(
                "GLB",
                format!(
                    "declared length {declared:?} does not fit the {} bytes",
                    bytes.len()
                ),
            ));
        }
    }
    let raw = gltf::Gltf::from_slice_without_validation(bytes)
        .map_err(|e| format_error("glTF", e.to_string()))?;
    let root = raw.document.into_json();
    let accessors = root.accessors.len();
    for (m, mesh) in root.meshes.iter().enumerate() {
        for p in &mesh.primitives {
            if let Some(a) = p.attributes.get(&Valid(json::mesh::Semantic::Positions)) {
                if a.value() >= accessors {
                    return Err(format_error(
                        "glTF",
                        format!("mesh {m}: POSITION accessor {} does not exist", a.value()),
                    ));
                }
            }
        }
    }
    // gltf unwraps these enumerations when they are read (found by fuzzing): unknown values are errors here.
    use json::validation::Checked;
    let invalid = |what: &str, i: usize| {
        Err(format_error(
            "glTF",
            format!("{what} {i} has an unknown value"),
        ))
    };
    for (i, a) in root.accessors.iter().enumerate() {
        if matches!(a.component_type, Checked::Invalid) || matches!(a.type_, Checked::Invalid) {
            return invalid("accessor", i);
        }
        // The spec's minimum; gltf's readers compute `count - 1`.
        if a.count.0 == 0 {
            return Err(format_error(
                "glTF",
                format!("accessor {i} has no elements"),
            ));
        }
    }
    for (i, v) in root.buffer_views.iter().enumerate() {
        if matches!(v.target, Some(Checked::Invalid)) {
            return invalid("buffer view", i);
        }
    }
    for (i, m) in root.meshes.iter().enumerate() {
        for p in &m.primitives {
            if matches!(p.mode, Checked::Invalid)
                || p.attributes.keys().any(|k| matches!(k, Checked::Invalid))
            {
                return invalid("mesh", i);
            }
        }
    }
    for (i, a) in root.animations.iter().enumerate() {
        // gltf-json validates neither the path nor the node of a channel's target.
        let bad_channel = a.channels.iter().any(|c| {
            matches!(c.target.path, Checked::Invalid) || c.target.node.value() >= root.nodes.len()
        });
        let bad_sampler = a
            .samplers
            .iter()
            .any(|s| matches!(s.interpolation, Checked::Invalid));
        if bad_channel || bad_sampler {
            return invalid("animation", i);
        }
    }
    // gltf's image accessors unwrap these (found by fuzzing): an image is one embedded view with a MIME type,
    // or one URI.
    for (i, img) in root.images.iter().enumerate() {
        let ok = match (&img.buffer_view, &img.uri) {
            (Some(_), None) => img.mime_type.is_some(),
            (None, Some(_)) => true,
            _ => false,
        };
        if !ok {
            return Err(format_error(
                "glTF",
                format!("image {i} needs either a URI or a buffer view with a MIME type"),
            ));
        }
    }
    let document =
        gltf::Document::from_json(root).map_err(|e| format_error("glTF", e.to_string()))?;
    Ok(gltf::Gltf {
        document,
        blob: raw.blob,
    })
}

/// The model of a parsed document whose single buffer holds `blob`; `image_file` loads images given by URI.
fn read_document(
    doc: &gltf::Gltf,
    blob: &[u8],
    image_file: &dyn Fn(&str) -> Result<Vec<u8>>,
) -> Result<Document> {
    if doc.buffers().count() > 1 {
        return Err(format_error(
            "glTF",
            "only single-buffer files are supported",
        ));
    }
    check_ranges(doc, blob)?;
    check_types(doc)?;
    let buffers = |_: gltf::Buffer| Some(blob);
    let gmesh = doc
        .meshes()
        .next()
        .ok_or_else(|| format_error("glTF", "no mesh"))?;
    let prim = gmesh
        .primitives()
        .next()
        .ok_or_else(|| format_error("glTF", "mesh without primitives"))?;
    let r = prim.reader(buffers);
    let positions: Vec<[f32; 3]> = r
        .read_positions()
        .ok_or_else(|| format_error("glTF", "no positions"))?
        .collect();
    let normals = r.read_normals().map(|n| n.collect());
    let uvs = r.read_tex_coords(0).map(|t| t.into_f32().collect());
    let triangles: Vec<[u32; 3]> = match r.read_indices() {
        Some(i) => {
            let flat: Vec<u32> = i.into_u32().collect();
            flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
        }
        None => (0..positions.len() as u32 / 3)
            .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
            .collect(),
    };
    let mesh = Mesh {
        positions,
        normals,
        uvs,
        triangles,
    };

    let target_names: Vec<String> = gmesh
        .extras()
        .as_ref()
        .and_then(|raw| serde_json::from_str::<serde_json::Value>(raw.get()).ok())
        .and_then(|v| v.get("targetNames").cloned())
        .and_then(|v| serde_json::from_value(v).ok())
        .unwrap_or_default();
    let morphs = r
        .read_morph_targets()
        .enumerate()
        .map(|(i, (p, _, _))| MorphTarget {
            name: target_names
                .get(i)
                .cloned()
                .unwrap_or_else(|| format!("target_{i}")),
            positions: p
                .map(|p| p.collect())
                .unwrap_or_else(|| vec![[0.0; 3]; mesh.positions.len()]),
        })
        .collect();

    // Skeleton: the skin's joints, parents resolved through the node tree.
    let mut skeleton = Vec::new();
    let mut joint_of_node = BTreeMap::new();
    let mut skin = None;
    if let Some(gskin) = doc.skins().next() {
        let mut parent_of = BTreeMap::new();
        for node in doc.nodes() {
            for c in node.children() {
                parent_of.insert(c.index(), node.index());
            }
        }
        let nodes: Vec<gltf::Node> = gskin.joints().collect();
        for (j, node) in nodes.iter().enumerate() {
            joint_of_node.insert(node.index(), j);
        }
        for node in &nodes {
            let (t, q, s) = node.transform().decomposed();
            let parent = parent_of
                .get(&node.index())
                .and_then(|p| joint_of_node.get(p))
                .copied();
            skeleton.push(Joint {
                name: node.name().unwrap_or_default().to_string(),
                parent,
                translation: Vec3::from(t),
                rotation: Quat::from_array(q),
                scale: Vec3::from(s),
            });
        }
        if skeleton
            .iter()
            .enumerate()
            .any(|(i, j)| j.parent.is_some_and(|p| p >= i))
        {
            return Err(format_error(
                "glTF",
                "skin joints are not listed parents first",
            ));
        }
        if let (Some(js), Some(ws)) = (r.read_joints(0), r.read_weights(0)) {
            skin = Some(Skin {
                joints: js.into_u16().collect(),
                weights: ws.into_f32().collect(),
            });
        }
    }
    let mesh_node = doc
        .nodes()
        .find(|n| n.mesh().is_some_and(|m| m.index() == gmesh.index()))
        .map(|n| n.index());

    let texture = match prim
        .material()
        .pbr_metallic_roughness()
        .base_color_texture()
    {
        Some(info) => match info.texture().source().source() {
            gltf::image::Source::View { view, .. } => {
                let start = view.offset();
                let bytes = blob
                    .get(start..start + view.length())
                    .ok_or_else(|| format_error("glTF", "image view out of range"))?;
                Some(crate::image::decode_rgba8(bytes)?)
            }
            gltf::image::Source::Uri { uri, .. } => {
                Some(crate::image::decode_rgba8(&image_file(uri)?)?)
            }
        },
        None => None,
    };

    let mut animations = Vec::new();
    for anim in doc.animations() {
        let mut channels = Vec::new();
        for ch in anim.channels() {
            let node = ch.target().node().index();
            let reader = ch.reader(buffers);
            let times: Vec<f32> = reader
                .read_inputs()
                .ok_or_else(|| format_error("glTF", "animation without inputs"))?
                .collect();
            let joint = joint_of_node.get(&node).copied();
            use gltf::animation::util::ReadOutputs;
            let (property, values): (Property, Vec<f32>) = match reader
                .read_outputs()
                .ok_or_else(|| format_error("glTF", "animation without outputs"))?
            {
                ReadOutputs::Translations(v) => (
                    Property::Translation(
                        joint.ok_or_else(|| format_error("glTF", "translation of a non-joint"))?,
                    ),
                    v.flatten().collect(),
                ),
                ReadOutputs::Rotations(v) => (
                    Property::Rotation(
                        joint.ok_or_else(|| format_error("glTF", "rotation of a non-joint"))?,
                    ),
                    v.into_f32().flatten().collect(),
                ),
                ReadOutputs::Scales(v) => (
                    Property::Scale(
                        joint.ok_or_else(|| format_error("glTF", "scale of a non-joint"))?,
                    ),
                    v.flatten().collect(),
                ),
                ReadOutputs::MorphTargetWeights(v) => {
                    if Some(node) != mesh_node {
                        return Err(format_error(
                            "glTF",
                            "morph weights on another node than the mesh",
                        ));
                    }
                    (Property::MorphWeights, v.into_f32().collect())
                }
            };
            let interpolation = match ch.sampler().interpolation() {
                gltf::animation::Interpolation::Linear => Interpolation::Linear,
                gltf::animation::Interpolation::Step => Interpolation::Step,
                gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
            };
            channels.push(Channel {
                property,
                interpolation,
                times,
                values,
            });
        }
        animations.push(Animation {
            name: anim.name().unwrap_or_default().to_string(),
            channels,
        });
    }
    let model = Document {
        name: gmesh.name().unwrap_or_default().to_string(),
        mesh,
        skeleton,
        skin,
        morphs,
        texture,
        animations,
    };
    model.validate()?;
    Ok(model)
}

/// Checks that every accessor the reader uses has the element type it will be read as (gltf's readers assume it;
/// found by fuzzing).
fn check_types(doc: &gltf::Gltf) -> Result<()> {
    use gltf::accessor::{DataType as C, Dimensions as T};
    let expect = |a: &gltf::Accessor, what: &str, dims: T, types: &[C]| {
        if a.dimensions() == dims && types.contains(&a.data_type()) {
            Ok(())
        } else {
            Err(format_error(
                "glTF",
                format!(
                    "{what} accessor {} is {:?} {:?}",
                    a.index(),
                    a.dimensions(),
                    a.data_type()
                ),
            ))
        }
    };
    for mesh in doc.meshes() {
        for p in mesh.primitives() {
            for (semantic, a) in p.attributes() {
                use gltf::Semantic as S;
                match semantic {
                    S::Positions | S::Normals => expect(&a, "position/normal", T::Vec3, &[C::F32])?,
                    S::TexCoords(_) => expect(&a, "texcoord", T::Vec2, &[C::F32, C::U8, C::U16])?,
                    S::Joints(_) => expect(&a, "joints", T::Vec4, &[C::U8, C::U16])?,
                    S::Weights(_) => expect(&a, "weights", T::Vec4, &[C::F32, C::U8, C::U16])?,
                    _ => {}
                }
            }
            if let Some(i) = p.indices() {
                expect(&i, "index", T::Scalar, &[C::U8, C::U16, C::U32])?;
            }
            for t in p.morph_targets() {
                if let Some(a) = t.positions() {
                    expect(&a, "morph position", T::Vec3, &[C::F32])?;
                }
            }
        }
    }
    for skin in doc.skins() {
        if let Some(a) = skin.inverse_bind_matrices() {
            expect(&a, "inverse bind matrix", T::Mat4, &[C::F32])?;
        }
    }
    for anim in doc.animations() {
        for ch in anim.channels() {
            let s = ch.sampler();
            expect(&s.input(), "animation input", T::Scalar, &[C::F32])?;
            let (dims, types): (T, &[C]) = match ch.target().property() {
                gltf::animation::Property::Translation | gltf::animation::Property::Scale => {
                    (T::Vec3, &[C::F32])
                }
                gltf::animation::Property::Rotation => {
                    (T::Vec4, &[C::F32, C::I8, C::U8, C::I16, C::U16])
                }
                gltf::animation::Property::MorphTargetWeights => {
                    (T::Scalar, &[C::F32, C::I8, C::U8, C::I16, C::U16])
                }
            };
            expect(&s.output(), "animation output", dims, types)?;
        }
    }
    Ok(())
}

/// Checks that every buffer view lies inside the binary chunk and every accessor inside its view, so the
/// readers below never slice out of range.
fn check_ranges(doc: &gltf::Gltf, blob: &[u8]) -> Result<()> {
    for view in doc.views() {
        let end = view.offset().checked_add(view.length());
        if end.is_none_or(|e| e > blob.len()) || view.buffer().index() != 0 {
            return Err(format_error(
                "glTF",
                format!("buffer view {} lies outside the binary chunk", view.index()),
            ));
        }
    }
    for a in doc.accessors() {
        let Some(view) = a.view() else {
            return Err(format_error(
                "glTF",
                format!("accessor {} has no buffer view", a.index()),
            ));
        };
        let elem = a.size();
        let stride = view.stride().unwrap_or(elem);
        let need = a
            .count()
            .checked_sub(1)
            .map(|c| c.checked_mul(stride).and_then(|x| x.checked_add(elem)));
        let end = match need {
            None => Some(a.offset()),
            Some(n) => n.and_then(|n| n.checked_add(a.offset())),
        };
        if end.is_none_or(|e| e > view.length()) || stride < elem {
            return Err(format_error(
                "glTF",
                format!("accessor {} runs past its buffer view", a.index()),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A three-bone bending bar with one morph target, a 4×4 texture and one clip using every interpolation.
    pub(crate) fn bar() -> Document {
        let mut positions = Vec::new();
        let mut uvs = Vec::new();
        for k in 0..=6 {
            for (x, z) in [(-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)] {
                positions.push([x, k as f32 * 0.2, z]);
                uvs.push([(x + 0.1) * 5.0, k as f32 / 6.0]);
            }
        }
        let mut triangles = Vec::new();
        for k in 0..6u32 {
            for i in 0..4u32 {
                let (a, b, c, d) = (
                    4 * k + i,
                    4 * k + (i + 1) % 4,
                    4 * (k + 1) + (i + 1) % 4,
                    4 * (k + 1) + i,
                );
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
        let n = positions.len();
        let mut dense = vec![0.0f32; n * 3];
        for v in 0..n {
            let y = positions[v][1] / 1.2 * 2.0;
            let (j, f) = ((y.floor() as usize).min(1), y - y.floor().min(1.0));
            dense[v * 3 + j] = 1.0 - f.min(1.0);
            dense[v * 3 + j + 1] = f.min(1.0);
        }
        let skin = top4_weights(&dense, 3).unwrap();
        let skeleton = vec![
            Joint {
                name: "root".into(),
                parent: None,
                translation: Vec3::ZERO,
                rotation: Quat::IDENTITY,
                scale: Vec3::ONE,
            },
            Joint {
                name: "mid".into(),
                parent: Some(0),
                translation: Vec3::new(0.0, 0.6, 0.0),
                rotation: Quat::IDENTITY,
                scale: Vec3::ONE,
            },
            Joint {
                name: "tip".into(),
                parent: Some(1),
                translation: Vec3::new(0.0, 0.6, 0.0),
                rotation: Quat::IDENTITY,
                scale: Vec3::ONE,
            },
        ];
        let bulge = MorphTarget {
            name: "bulge".into(),
            positions: positions
                .iter()
                .map(|p| [p[0] * 0.5, 0.0, p[2] * 0.5])
                .collect(),
        };
        let q = |a: f32| Quat::from_rotation_z(a).to_array();
        let clip = Animation {
            name: "bend".into(),
            channels: vec![
                Channel {
                    property: Property::Rotation(1),
                    interpolation: Interpolation::Linear,
                    times: vec![0.0, 1.0, 2.0],
                    values: [q(0.0), q(0.6), q(0.0)].concat(),
                },
                Channel {
                    property: Property::Translation(0),
                    interpolation: Interpolation::Step,
                    times: vec![0.0, 1.0],
                    values: vec![0.0, 0.0, 0.0, 0.1, 0.0, 0.0],
                },
                Channel {
                    property: Property::Rotation(2),
                    interpolation: Interpolation::CubicSpline,
                    times: vec![0.0, 2.0],
                    values: [[0.0; 4], q(0.0), [0.0; 4], [0.0; 4], q(0.4), [0.0; 4]].concat(),
                },
                Channel {
                    property: Property::MorphWeights,
                    interpolation: Interpolation::Linear,
                    times: vec![0.0, 1.0, 2.0],
                    values: vec![0.0, 1.0, 0.0],
                },
            ],
        };
        let texture = RgbaImage::from_fn(4, 4, |x, y| {
            image::Rgba([x as u8 * 60, y as u8 * 60, 128, 255])
        });
        Document {
            name: "bar".into(),
            mesh: Mesh {
                positions,
                normals: None,
                uvs: Some(uvs),
                triangles,
            },
            skeleton,
            skin: Some(skin),
            morphs: vec![bulge],
            texture: Some(texture),
            animations: vec![clip],
        }
    }

    #[test]
    fn glb_round_trip_keeps_everything() {
        let mut model = bar();
        model.mesh.normals = Some(model.mesh.vertex_normals());
        let bytes = glb_bytes(&model).unwrap();
        assert_eq!(&bytes[..4], b"glTF");
        assert_eq!(bytes.len() % 4, 0);
        let back = read_glb(&bytes).unwrap();
        assert_eq!(back, model);
        assert!((back.animations[0].duration() - 2.0).abs() < 1e-6);
    }

    #[test]
    fn sampling_follows_the_interpolation_modes() {
        let m = bar();
        let clip = &m.animations[0];
        // LINEAR rotation halfway to 0.6 rad: 0.3 rad about z.
        let q = clip.channels[0].sample(0.5);
        assert!(Quat::from_slice(&q).abs_diff_eq(Quat::from_rotation_z(0.3), 1e-6));
        // STEP holds the first key until t = 1.
        assert_eq!(clip.channels[1].sample(0.99), vec![0.0, 0.0, 0.0]);
        assert_eq!(clip.channels[1].sample(1.0), vec![0.1, 0.0, 0.0]);
        // Clamped past the end.
        assert_eq!(clip.channels[3].sample(5.0), vec![0.0]);
        // Cubic with zero tangents: the smoothstep of the two values (then normalised).
        let c = clip.channels[2].sample(1.0);
        let (a, b) = (
            glam::Vec4::from(Quat::IDENTITY),
            glam::Vec4::from(Quat::from_rotation_z(0.4)),
        );
        let mid = Quat::from_vec4((0.5 * a + 0.5 * b).normalize());
        assert!(Quat::from_slice(&c).abs_diff_eq(mid, 1e-6));
        // At t = 0 every joint is at rest.
        let pose = m.pose(clip, 0.0);
        for (p, r) in pose.iter().zip(m.rest_world()) {
            assert!(p.abs_diff_eq(r, 1e-6));
        }
    }

    #[test]
    fn gltf_with_files_beside_it_round_trips() {
        let model = bar();
        let dir = std::env::temp_dir().join(format!("manikin-io-gltf-{}", std::process::id()));
        write_gltf(dir.join("bar.gltf"), &model).unwrap();
        assert!(dir.join("bar.bin").exists() && dir.join("bar.png").exists());
        assert_eq!(read_gltf(dir.join("bar.gltf")).unwrap(), model);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn weights_reduce_to_four_and_sum_like_the_validator() {
        let dense = [
            0.3, 0.05, 0.2, 0.15, 0.1, 0.2, 1e-9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.1, 0.1, 0.1, 0.1,
            0.5,
        ];
        let s = top4_weights(&dense, 6).unwrap();
        assert_eq!(s.joints[0], [0, 2, 5, 3]);
        assert_eq!(s.joints[1], [0; 4]);
        assert_eq!(s.weights[1], [1.0, 0.0, 0.0, 0.0]);
        for w in &s.weights {
            assert!((f32_sum(w) - 1.0).abs() <= 2e-7 * 4.0);
        }
        assert!(top4_weights(&dense, 7).is_err());
    }

    /// The bar's GLB with its JSON changed by `edit`: what `read_glb` says about it (it must fail).
    fn read_edited(edit: impl Fn(&str) -> String) -> String {
        let original = glb_bytes(&bar()).unwrap();
        let glb = gltf::binary::Glb::from_slice(&original).unwrap();
        let json = String::from_utf8(glb.json.to_vec()).unwrap();
        let edited = edit(&json);
        assert_ne!(edited, json, "the edit must apply");
        let glb = gltf::binary::Glb {
            json: Cow::Owned(edited.into_bytes()),
            ..glb
        };
        read_glb(&glb.to_vec().unwrap()).unwrap_err().to_string()
    }

    #[test]
    fn inconsistent_models_are_refused() {
        let mut m = bar();
        m.animations[0].channels[0].times = vec![0.0, 2.0, 1.0];
        assert!(matches!(glb_bytes(&m), Err(Error::Value { .. })));
        let mut m = bar();
        m.animations[0].channels[0].values[3] = 2.0;
        assert!(glb_bytes(&m)
            .unwrap_err()
            .to_string()
            .contains("unit quaternion"));
        let mut m = bar();
        m.skin.as_mut().unwrap().weights[0] = [0.5, 0.0, 0.0, 0.0];
        assert!(glb_bytes(&m).is_err());
        let mut m = bar();
        m.morphs[0].positions.pop();
        assert!(glb_bytes(&m).is_err());
        assert!(read_glb(b"glTF garbage").is_err());
        // Found by fuzzing: a GLB header declaring fewer bytes than the header itself.
        let mut short = glb_bytes(&bar()).unwrap();
        short[8..12].copy_from_slice(&4u32.to_le_bytes());
        assert!(read_glb(&short).is_err());
        // Found by fuzzing, each a panic inside gltf/gltf-json before the checks in `parse`:
        // POSITION as VEC2 (refused by the validator or by the type check),
        read_edited(|j| j.replacen("\"type\":\"VEC3\"", "\"type\":\"VEC2\"", 1));
        // an unknown animation path,
        assert!(
            read_edited(|j| j.replacen("\"path\":\"rotation\"", "\"path\":\"pointer\"", 1))
                .contains("unknown value")
        );
        // a channel targeting a node that does not exist,
        let retarget = |j: &str| {
            let at = j.find("\"target\":{\"node\":").unwrap();
            let end = at + j[at..].find(',').unwrap();
            format!("{}\"target\":{{\"node\":4000{}", &j[..at], &j[end..])
        };
        assert!(read_edited(retarget).contains("unknown value"));
        // an embedded image without a MIME type,
        assert!(read_edited(|j| j.replacen("\"mimeType\":\"image/png\",", "", 1)).contains("MIME"));
        // a POSITION accessor that does not exist.
        let e = read_edited(|j| j.replacen("\"POSITION\":0", "\"POSITION\":9999", 1));
        assert!(e.contains("POSITION accessor 9999 does not exist"), "{e}");
    }
}
