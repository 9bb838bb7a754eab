//! The whole method in one builder: a front image → a stitched, textured, rigged, animated body.
//!
//! 1. **Body**: SMPL-X parameters fitted to OpenPose keypoints when given, else the given parameters, else a
//!    demo body of the built-in model.
//! 2. **Front view**: the user's image and mask (or alpha channel), or a synthetic demo front rendered from
//!    a procedural outfit on that body.
//! 3. **Hands**: cut at the wrists, refined (or the user's), joined with the B-spline stitch.
//! 4. **Back**: predicted from the front by the back-texture GAN (the shipped weights by default).
//! 5. **Texture**: front and back projected onto the mesh's UV layout, one atlas.
//! 6. **Motion**: a BVH file or a built-in clip retargeted onto the body, smoothed with B-splines, resampled.
//! 7. **Export**: a skinned, textured, animated glTF with expression morph targets.
//!
//! ```no_run
//! use manikin::pipeline::AvatarBuilder;
//! let avatar = AvatarBuilder::default().build(|stage| println!("{}: {:.2} s", stage.name, stage.seconds))?;
//! avatar.write_glb("out/avatar.glb")?;
//! # Ok::<(), manikin::Error>(())
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;

use glam::{DQuat, Mat4, Vec3};
use manikin_animate::library::{self, Action, Variation};
use manikin_animate::{
    expression_morph_name, gltf_skinned, smooth, Clip, ExportOptions, Fit, MotionCurves, Retarget,
    Skeleton, SkinnedMesh,
};
use manikin_io::bvh::Bvh;
use manikin_io::gltf::Model as GltfModel;
use manikin_io::openpose::Person;
use manikin_io::RgbaImage;
use manikin_smplx::fit::{openpose_targets, Camera, FitOptions};
use manikin_smplx::{builtin, LoadOptions, Model, Params};
use manikin_texgan::atlas::{bake, Projected};
use manikin_texgan::dataset::{render_pair, Outfit};
use manikin_texgan::gan::{predict_back, shipped, Generator};
use manikin_texgan::render::{render, Frame, View};

use crate::stitch::{layout, replace_hands, HandOptions, PartMesh, StitchedBody};
use crate::{Error, Result};

/// Where the motion comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// A clip of the built-in **synthetic** motion library.
    Builtin(Action),
    /// A BVH file (any convention the retargeter detects).
    Bvh(PathBuf),
    /// A BVH already read.
    BvhData(Box<Bvh>),
    /// Keyframes on the SMPL-X skeleton: `(time in seconds, local rotation of each of the 55 joints, pelvis
    /// position)`, at least two; the motion is the C² B-spline through them.
    Keyframes(Vec<(f64, Vec<DQuat>, glam::DVec3)>),
    /// No motion: the rest pose only.
    Still,
}

/// Inputs and settings of the pipeline; every field has a default (the demo).
#[derive(Clone)]
pub struct AvatarBuilder {
    /// The body model (default: the built-in synthetic SMPL-X body).
    pub model: Option<Model>,
    /// The front image (default: a synthetic demo front); square, the body framed as [`Frame::fit`] does
    /// (3 % margin) unless keypoints are given.
    pub front: Option<RgbaImage>,
    /// Its mask (white = body); default: the front's alpha channel.
    pub mask: Option<RgbaImage>,
    /// OpenPose keypoints of the person in the front image: the body is fitted to them.
    pub keypoints: Option<Person>,
    /// Body parameters when no keypoints are given.
    pub params: Option<Params>,
    /// The back-texture generator (default: the shipped weights).
    pub generator: Option<Generator>,
    /// How the hands are replaced (`None`: keep the body's hands).
    pub hands: Option<HandOptions>,
    /// The motion.
    pub motion: Motion,
    /// Side of the texture atlas in pixels.
    pub texture_size: u32,
    /// Expression morph targets in the export.
    pub expressions: usize,
    /// Frames per second of the exported animation.
    pub fps: f64,
    /// Smoothing of the retargeted motion (expected capture noise, degrees; 0: none).
    pub smooth_deg: f64,
}

impl Default for AvatarBuilder {
    fn default() -> Self {
        Self {
            model: None,
            front: None,
            mask: None,
            keypoints: None,
            params: None,
            generator: None,
            hands: Some(HandOptions::default()),
            motion: Motion::Builtin(Action::Walk),
            texture_size: 512,
            expressions: 10,
            fps: 30.0,
            smooth_deg: 1.0,
        }
    }
}

/// What one stage did.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StageReport {
    /// Stage name (`body`, `front`, `hands`, `back`, `texture`, `motion`, `export`).
    pub name: &'static str,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// One line on what it did.
    pub detail: String,
}

/// What the pipeline made, in numbers.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    /// Every stage in order.
    pub stages: Vec<StageReport>,
    /// Total seconds.
    pub total_seconds: f64,
    /// Mesh vertices (before UV seam splitting).
    pub vertices: usize,
    /// Mesh triangles.
    pub triangles: usize,
    /// Skeleton joints.
    pub joints: usize,
    /// The mesh has no open boundary.
    pub watertight: bool,
    /// Texture width and height.
    pub texture: [u32; 2],
    /// Texels of the atlas's layout seen in the front or back view (the rest is filled in).
    pub texture_seen: f64,
    /// Animation frames, fps and seconds.
    pub frames: usize,
    /// Frames per second.
    pub fps: f64,
    /// Animation length in seconds.
    pub duration: f64,
    /// Morph targets.
    pub morph_targets: usize,
    /// Whether the front image (and motion) were the built-in **synthetic** demo.
    pub synthetic_input: bool,
}

/// The result: the mesh, its texture, motion and the exported glTF model.
pub struct Avatar {
    /// The body parameters used.
    pub params: Params,
    /// The stitched mesh with attributes ([`layout`]) in the shaped rest pose.
    pub body: StitchedBody,
    /// Per-corner texture coordinates of `body.mesh`: `vt` …
    pub vt: Vec<[f32; 2]>,
    /// … and one UV triangle per triangle.
    pub ft: Vec<[u32; 3]>,
    /// The front view used and the predicted back.
    pub front: RgbaImage,
    /// The predicted back view.
    pub back: RgbaImage,
    /// The texture atlas.
    pub texture: RgbaImage,
    /// The SMPL-X skeleton of the body.
    pub skeleton: Skeleton,
    /// The motion on it.
    pub clip: Clip,
    /// The exported model.
    pub gltf: GltfModel,
    /// Numbers.
    pub summary: Summary,
}

const DEMO_SEED: u64 = 1_000 + 7;
/// A garment of the test split (never seen in training).
const DEMO_GARMENT: u32 = 9;

fn bad(msg: impl Into<String>) -> Error {
    Error::Input(msg.into())
}

impl AvatarBuilder {
    /// Runs the pipeline, calling `on_stage` after each stage.
    pub fn build(self, mut on_stage: impl FnMut(&StageReport)) -> Result<Avatar> {
        let start = Instant::now();
        let mut stages = Vec::new();
        let mut report = |name, t: Instant, detail: String| {
            let r = StageReport {
                name,
                seconds: t.elapsed().as_secs_f64(),
                detail,
            };
            on_stage(&r);
            stages.push(r);
        };
        let synthetic_input = self.front.is_none();

        // 1. Body.
        let t = Instant::now();
        let model = match self.model {
            Some(m) => m,
            None => builtin::model(&LoadOptions::default())?,
        };
        let (params, how) = match (&self.keypoints, &self.params) {
            (Some(person), _) => {
                let front = self
                    .front
                    .as_ref()
                    .ok_or_else(|| bad("keypoints need the front image they were detected on"))?;
                let targets = openpose_targets(person, true, true);
                if targets.iter().filter(|t| t.weight > 0.0).count() < 6 {
                    return Err(bad(
                        "the keypoints hold no person (fewer than 6 detected body points)",
                    ));
                }
                let (w, h) = front.dimensions();
                let camera = Camera::for_image(w, h, 1.2 * w.max(h) as f32);
                let fit = model.fit_2d(&targets, &camera, &FitOptions::for_2d())?;
                let how = format!(
                    "fitted to {} keypoints: {:.2} px mean reprojection error",
                    targets.len(),
                    fit.mean_error
                );
                (fit.params, how)
            }
            (None, Some(p)) => (p.clone(), "given parameters".to_string()),
            (None, None) if synthetic_input => (
                Params {
                    global_orient: [0.0; 3],
                    ..builtin::sample_params(&model, DEMO_SEED)
                },
                "demo body (synthetic)".to_string(),
            ),
            (None, None) => (
                Params::default(),
                "rest pose (no keypoints or parameters given)".into(),
            ),
        };
        let posed = model.forward(&params)?;
        report(
            "body",
            t,
            format!(
                "{how}; {} vertices, {} joints",
                posed.vertices.len(),
                model.num_joints()
            ),
        );

        // 2. Front view and its frame.
        let t = Instant::now();
        let (front, mask, frame, how) = match self.front {
            None => {
                let pair = render_pair(
                    &posed.vertices,
                    &model.template(),
                    model.faces(),
                    &Outfit::new(DEMO_GARMENT, DEMO_SEED as u32),
                    256,
                )?;
                (
                    pair.front,
                    pair.mask,
                    pair.frame,
                    "synthetic demo front, 256²".to_string(),
                )
            }
            Some(front) => {
                let (w, h) = front.dimensions();
                if w != h || w < 32 {
                    return Err(bad(format!(
                        "the front image must be square and at least 32 px (got {w}×{h}): pad it to a square around the person"
                    )));
                }
                let mask = match self.mask {
                    Some(m) if m.dimensions() != (w, h) => {
                        return Err(bad(format!(
                            "the mask is {:?}, the front image {w}×{h}: they must match",
                            m.dimensions()
                        )))
                    }
                    Some(m) => binary(&m, |p| p.0[0] > 127),
                    None => {
                        if front.pixels().all(|p| p.0[3] == 255) {
                            return Err(bad(
                                "the front image has no mask: give one (white = person) or save the image with an alpha channel that is transparent around the person",
                            ));
                        }
                        binary(&front, |p| p.0[3] > 127)
                    }
                };
                let frame = match &self.keypoints {
                    Some(person) => frame_from_keypoints(&posed, person, w)?,
                    None => Frame::fit(&posed.vertices, w, 0.03),
                };
                (front, mask, frame, format!("user image {w}²"))
            }
        };
        report("front", t, how);

        // 3. Hands.
        let t = Instant::now();
        let rest = PartMesh::of_model(&model, &params.betas, self.expressions)?;
        let body = match &self.hands {
            Some(opts) => replace_hands(&rest, &model, opts)?,
            None => StitchedBody {
                watertight: manikin_bspline::boundary_loops(&rest.triangles, rest.positions.len())?
                    .is_empty(),
                mesh: rest.clone(),
                seams: Vec::new(),
            },
        };
        report(
            "hands",
            t,
            match body.seams.first() {
                Some(s) => format!(
                    "hands replaced and stitched: {} → {} vertices, watertight {}, seam bends ≤ {:.1}° (forearm {:.1}°)",
                    rest.positions.len(),
                    body.mesh.positions.len(),
                    body.watertight,
                    body.seams.iter().map(|s| s.bridge_dihedral).fold(0.0, f64::max).to_degrees(),
                    s.forearm_dihedral.to_degrees()
                ),
                None => "hands kept".into(),
            },
        );

        // 4. Back view from the GAN.
        let t = Instant::now();
        let generator = match self.generator {
            Some(g) => g,
            None => shipped(&burn_device())?,
        };
        let side = front.width();
        let gan_side = 128;
        let small = |img: &RgbaImage| {
            image::imageops::resize(
                img,
                gan_side,
                gan_side,
                image::imageops::FilterType::Triangle,
            )
        };
        let (small_front, small_mask) = (small(&front), binary(&small(&mask), |p| p.0[0] > 127));
        let back_small = predict_back(&generator, &small_front, &small_mask)?;
        let back = image::imageops::resize(
            &back_small,
            side,
            side,
            image::imageops::FilterType::CatmullRom,
        );
        let back = manikin_texgan::dataset::masked(&back, &image::imageops::flip_horizontal(&mask));
        report(
            "back",
            t,
            format!("GAN back view at {gan_side}², upsampled to {side}²"),
        );

        // 5. Texture atlas.
        let t = Instant::now();
        let (vt, ft) = uv_layout(&body.mesh);
        let photo_pose = skin_with_output(&body.mesh, &model, &posed, &params);
        // Alpha 0 outside the mask: pixels the atlas must not use.
        let front_rgba = manikin_texgan::dataset::masked(&front, &mask);
        let atlas = bake(
            &photo_pose,
            &body.mesh.triangles,
            &vt,
            &ft,
            &[
                Projected {
                    view: View::Front,
                    image: &front_rgba,
                    frame,
                },
                Projected {
                    view: View::Back,
                    image: &back,
                    frame,
                },
            ],
            self.texture_size,
            self.texture_size,
        )?;
        let seen = atlas.seen;
        report(
            "texture",
            t,
            format!(
                "{0}² atlas, {1:.1} % of the layout seen",
                self.texture_size,
                100.0 * seen
            ),
        );

        // 6. Motion.
        let t = Instant::now();
        let skeleton = Skeleton::smplx(&model, &params.betas)?;
        let (clip, how) = match &self.motion {
            Motion::Still => (
                Clip::new(
                    self.fps,
                    skeleton.len(),
                    vec![DQuat::IDENTITY; skeleton.len()],
                    vec![skeleton.offsets[0]],
                )?,
                "still".to_string(),
            ),
            Motion::Keyframes(keys) => {
                if let Some((_, r, _)) = keys.iter().find(|k| k.1.len() != skeleton.len()) {
                    return Err(bad(format!(
                        "a keyframe has {} rotations, the SMPL-X skeleton {} joints",
                        r.len(),
                        skeleton.len()
                    )));
                }
                let clip = MotionCurves::keyframes(keys)?.resample(self.fps, None)?;
                let how = format!(
                    "{} keyframes → {} frames at {} fps",
                    keys.len(),
                    clip.frames(),
                    self.fps
                );
                (clip, how)
            }
            motion => {
                let (bvh, what) = match motion {
                    Motion::Builtin(action) => (
                        library::record(
                            *action,
                            Variation {
                                subject: 1,
                                trial: 1,
                                noise_m: 0.0,
                            },
                        )?
                        .to_bvh(),
                        format!("built-in synthetic {}", action.label()),
                    ),
                    Motion::Bvh(path) => (Bvh::read(path)?, path.display().to_string()),
                    Motion::BvhData(b) => ((**b).clone(), "given BVH".to_string()),
                    Motion::Still | Motion::Keyframes(_) => unreachable!("handled above"),
                };
                let (source, source_clip) = Clip::from_bvh(&bvh)?;
                let mut retarget = Retarget::new(&source, &skeleton, None)?;
                retarget.set_undriven_pose(&Retarget::relaxed_hands(&model));
                let moved = retarget.apply(&source, &source_clip)?;
                let q = retarget.quality(&source, &source_clip, &moved);
                let smoothed = if self.smooth_deg > 0.0 {
                    smooth(&moved, self.smooth_deg)?
                } else {
                    moved
                };
                let clip = MotionCurves::fit(&smoothed, Fit::Interpolate)?
                    .resample(self.fps, Some(smoothed.duration()))?;
                let how = format!(
                    "{what} ({} convention): {} frames at {} fps, bones within {:.1}° of the source",
                    retarget.map.convention,
                    clip.frames(),
                    self.fps,
                    q.max_bone_deg
                );
                (clip, how)
            }
        };
        report("motion", t, how);

        // 7. Export.
        let t = Instant::now();
        let nj = model.num_joints();
        let m = &body.mesh;
        let weights: Vec<f32> = (0..m.positions.len())
            .flat_map(|v| {
                m.row(v)[layout::WEIGHTS..layout::WEIGHTS + nj]
                    .iter()
                    .copied()
            })
            .collect();
        let ne = (m.stride - layout::WEIGHTS - nj) / 3;
        let morphs: Vec<(String, Vec<[f32; 3]>)> = (0..ne)
            .map(|e| {
                let o = layout::WEIGHTS + nj + 3 * e;
                (
                    expression_morph_name(e),
                    (0..m.positions.len())
                        .map(|v| {
                            let r = m.row(v);
                            [r[o], r[o + 1], r[o + 2]]
                        })
                        .collect(),
                )
            })
            .collect();
        let gltf = gltf_skinned(
            &skeleton,
            &SkinnedMesh {
                positions: &m.positions,
                triangles: &m.triangles,
                uv: Some((&vt, &ft)),
                weights: &weights,
                morphs: &morphs,
            },
            (!matches!(self.motion, Motion::Still)).then_some(&clip),
            &ExportOptions {
                name: "manikin avatar".into(),
                texture: Some(atlas.image.clone()),
                clip_name: "motion".into(),
                ..Default::default()
            },
        )?;
        report(
            "export",
            t,
            format!(
                "glTF: {} vertices after UV seams, {} morph targets",
                gltf.mesh.positions.len(),
                gltf.morphs.len()
            ),
        );

        let summary = Summary {
            total_seconds: start.elapsed().as_secs_f64(),
            vertices: m.positions.len(),
            triangles: m.triangles.len(),
            joints: nj,
            watertight: body.watertight,
            texture: [atlas.image.width(), atlas.image.height()],
            texture_seen: seen,
            frames: clip.frames(),
            fps: clip.fps,
            duration: clip.duration(),
            morph_targets: morphs.len(),
            synthetic_input,
            stages,
        };
        Ok(Avatar {
            params,
            vt,
            ft,
            front,
            back,
            texture: atlas.image,
            skeleton,
            clip,
            gltf,
            summary,
            body,
        })
    }
}

fn burn_device() -> manikin_texgan::burn::tensor::Device {
    manikin_texgan::burn::tensor::Device::flex()
}

/// `img` as a black/white mask by `inside`.
fn binary(img: &RgbaImage, inside: impl Fn(&manikin_io::Rgba<u8>) -> bool) -> RgbaImage {
    RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        if inside(img.get_pixel(x, y)) {
            manikin_io::Rgba([255; 4])
        } else {
            manikin_io::Rgba([0, 0, 0, 255])
        }
    })
}

/// The weak-perspective frame of a keypoint fit: the orthographic scale and offset that best map the fitted
/// body's joints onto the detected keypoints (least squares).
fn frame_from_keypoints(
    posed: &manikin_smplx::Output,
    person: &Person,
    size: u32,
) -> Result<Frame> {
    let targets = openpose_targets(person, false, false);
    // x_img = s·(X − x0), y_img = s·(y0 − Y): linear in (s, a = −s·x0, b = s·y0).
    let (mut sxx, mut sx, mut n, mut sxu, mut su) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut syy, mut sy, mut syv, mut sv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for t in targets.iter().filter(|t| t.weight > 0.0) {
        let p = posed.joints[t.keypoint];
        let (x, y) = (f64::from(p.x), f64::from(p.y));
        let (u, v) = (f64::from(t.pixel.x), f64::from(t.pixel.y));
        sxx += x * x;
        sx += x;
        sxu += x * u;
        su += u;
        syy += y * y;
        sy += y;
        syv += y * v;
        sv += v;
        n += 1.0;
    }
    if n < 3.0 {
        return Err(bad("too few body keypoints to place the body in the image"));
    }
    // Joint normal equations for s shared by both axes: minimise Σ(s·x + a − u)² + (−s·y + b − v)².
    let num = (sxu - sx * su / n) - (syv - sy * sv / n);
    let den = (sxx - sx * sx / n) + (syy - sy * sy / n);
    if den <= 1e-12 {
        return Err(bad("the keypoints do not span the body"));
    }
    let s = num / den;
    if !(s.is_finite() && s > 0.0) {
        return Err(bad("the keypoints do not fit an upright front view"));
    }
    let a = (su - s * sx) / n;
    let b = (sv + s * sy) / n;
    let span = size as f64 / s;
    Ok(Frame {
        x0: (-a / s) as f32,
        y0: (b / s) as f32,
        span: span as f32,
        size,
    })
}

/// Per-corner UVs of the built-in atlas for any mesh with template positions in its attributes: each
/// triangle goes to the front or back half by its template normal (as the built-in body's own layout).
pub fn uv_layout(mesh: &PartMesh) -> (Vec<[f32; 2]>, Vec<[u32; 3]>) {
    let template = |v: u32| {
        let r = mesh.row(v as usize);
        Vec3::new(
            r[layout::TEMPLATE],
            r[layout::TEMPLATE + 1],
            r[layout::TEMPLATE + 2],
        )
    };
    let mut vt = Vec::new();
    let mut index = std::collections::HashMap::new();
    let ft = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(template);
            let back = (b - a).cross(c - a).z < 0.0;
            t.map(|v| {
                *index.entry((v, back)).or_insert_with(|| {
                    vt.push(builtin::uv_of_point(template(v).to_array(), back));
                    (vt.len() - 1) as u32
                })
            })
        })
        .collect();
    (vt, ft)
}

/// Linear blend skinning of `mesh` (rest positions plus expression offsets) by skinning matrices `m`.
fn skin(mesh: &PartMesh, nj: usize, m: &[Mat4], expression: &[f32]) -> Vec<Vec3> {
    let ne = (mesh.stride - layout::WEIGHTS - nj) / 3;
    (0..mesh.positions.len())
        .map(|v| {
            let r = mesh.row(v);
            let mut p = Vec3::from(mesh.positions[v]);
            for (e, &c) in expression.iter().take(ne).enumerate() {
                let o = layout::WEIGHTS + nj + 3 * e;
                p += Vec3::new(r[o], r[o + 1], r[o + 2]) * c;
            }
            let mut out = Vec3::ZERO;
            for (j, &w) in r[layout::WEIGHTS..layout::WEIGHTS + nj].iter().enumerate() {
                if w != 0.0 {
                    out += m[j].transform_point3(p) * w;
                }
            }
            out
        })
        .collect()
}

/// The mesh in the pose of a forward pass (its world transforms), without pose correctives.
fn skin_with_output(
    mesh: &PartMesh,
    model: &Model,
    out: &manikin_smplx::Output,
    params: &Params,
) -> Vec<Vec3> {
    let m: Vec<Mat4> = out
        .transforms
        .iter()
        .zip(&out.rest_joints)
        .map(|(t, j)| *t * Mat4::from_translation(-*j))
        .collect();
    skin(mesh, model.num_joints(), &m, &params.expression)
}

impl Avatar {
    /// The mesh at time `t` (seconds, clamped to the clip) of the animation.
    pub fn posed(&self, t: f64) -> Vec<Vec3> {
        let f = ((t * self.clip.fps).round().max(0.0) as usize)
            .min(self.clip.frames().saturating_sub(1));
        let world = self.clip.world(&self.skeleton, f);
        let rest = self.skeleton.rest_positions();
        let m: Vec<Mat4> = world
            .iter()
            .zip(&rest)
            .map(|(&(q, p), &r)| {
                (glam::DMat4::from_rotation_translation(q, p) * glam::DMat4::from_translation(-r))
                    .as_mat4()
            })
            .collect();
        skin(&self.body.mesh, self.skeleton.len(), &m, &[])
    }

    /// A textured, lit picture of the avatar at time `t`, turned by `yaw` (radians, about the vertical),
    /// `size` pixels square, framed to the mesh.
    pub fn render(&self, t: f64, yaw: f32, size: u32) -> RgbaImage {
        let posed = self.posed(t);
        let centre = posed.iter().copied().sum::<Vec3>() / posed.len().max(1) as f32;
        let turn = glam::Quat::from_rotation_y(yaw);
        let positions: Vec<Vec3> = posed
            .iter()
            .map(|&p| turn * (p - centre) + centre)
            .collect();
        let frame = Frame::fit(&positions, size, 0.05);
        let (tw, th) = (self.texture.width() as f32, self.texture.height() as f32);
        let texture = &self.texture;
        let ft = &self.ft;
        let vt = &self.vt;
        render(
            &positions,
            &self.body.mesh.triangles,
            &frame,
            View::Front,
            true,
            &|tri, bary| {
                let uv = ft[tri as usize]
                    .iter()
                    .zip(bary)
                    .fold(glam::Vec2::ZERO, |acc, (&i, b)| {
                        acc + glam::Vec2::from(vt[i as usize]) * b
                    });
                let (x, y) = (
                    (uv.x * tw).clamp(0.0, tw - 1.0) as u32,
                    (uv.y * th).clamp(0.0, th - 1.0) as u32,
                );
                let p = texture.get_pixel(x, y).0;
                Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) / 255.0
            },
        )
        .image
    }

    /// The model as GLB bytes.
    pub fn glb(&self) -> Result<Vec<u8>> {
        Ok(manikin_io::gltf::glb_bytes(&self.gltf)?)
    }

    /// Writes the GLB to `path` atomically (its folder is created).
    pub fn write_glb(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| manikin_io::Error::Io {
                path: dir.to_path_buf(),
                source: e,
            })?;
        }
        manikin_io::write_atomic(path, &self.glb()?)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::joints::OPENPOSE_BODY25;

    #[test]
    fn the_keypoint_frame_recovers_an_orthographic_projection() {
        let model = builtin::model(&LoadOptions::default()).unwrap();
        let posed = model.forward(&builtin::sample_params(&model, 5)).unwrap();
        let truth = Frame {
            x0: -0.9,
            y0: 0.8,
            span: 2.1,
            size: 300,
        };
        let body = OPENPOSE_BODY25
            .iter()
            .map(|&k| {
                let p = truth.project(posed.joints[k as usize], View::Front);
                [p.x, p.y, 1.0]
            })
            .collect();
        let person = Person {
            body,
            ..Default::default()
        };
        let f = frame_from_keypoints(&posed, &person, 300).unwrap();
        for (got, want) in [(f.x0, truth.x0), (f.y0, truth.y0), (f.span, truth.span)] {
            assert!((got - want).abs() < 1e-4, "{f:?} vs {truth:?}");
        }
        assert!(frame_from_keypoints(&posed, &Person::default(), 300).is_err());
    }
}
