//! The whole method in one builder: a front image → a stitched, textured, rigged, animated body.
//!
//! [`AvatarBuilder::build`] runs these stages in order, each a function of this module:
//!
//! 1. [`Stage::Photo`]: the user's photo (any size and aspect) cut to a square around the person, with the
//!    person's mask and keypoints: the user's where given, else found by the photo front end
//!    ([`manikin_vision`]); skipped for the demo and for a square photo that comes with both.
//! 2. [`Stage::Body`]: SMPL-X parameters fitted to the keypoints, else the given parameters, else the
//!    synthetic demo body of the built-in model.
//! 3. [`Stage::Front`]: the front view and its mask, or the synthetic demo front.
//! 4. [`Stage::Hands`]: cut at the wrists, refined (or the user's), joined with the B-spline stitch.
//! 5. [`Stage::Back`]: predicted from the front by the back-texture GAN (the shipped weights by default).
//! 6. [`Stage::Texture`]: front and back projected onto the mesh's UV layout, one atlas.
//! 7. [`Stage::Motion`]: a BVH file or a built-in clip retargeted onto the body, smoothed with B-splines,
//!    resampled; or keyframes.
//! 8. [`Stage::Export`]: a skinned, textured, animated glTF document with expression morph targets.
//!
//! ```no_run
//! use manikin_avatar::pipeline::AvatarBuilder;
//! let avatar = AvatarBuilder::default().build(|stage| println!("{}: {:.2} s", stage.name, stage.seconds))?;
//! avatar.write_glb("out/avatar.glb")?;
//! # Ok::<(), manikin_avatar::Error>(())
//! ```

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use glam::{DQuat, DVec3, Mat4, Vec3};
use manikin_animate::library::{self, Action, Variation};
use manikin_animate::{
    expression_morph_name, gltf_skinned, smooth, Clip, CurveFit, ExportFrame, ExportOptions,
    MotionCurves, Retarget, RootMotion, Skeleton, SkinnedMesh,
};
use manikin_io::bvh::Bvh;
use manikin_io::gltf::Document;
use manikin_io::openpose::Person;
use manikin_io::RgbaImage;
use manikin_smplx::fit::{
    is_face_keypoint, openpose_targets, Camera, FitOptions, KeypointParts, Silhouette,
    SilhouetteOptions, Target2, FACE_WEIGHT_2D,
};
use manikin_smplx::{builtin, LoadOptions, Model, Output, Params};
use manikin_texgan::atlas::{bake_with, lookup, Atlas, Projected};
use manikin_texgan::dataset::{limit_chroma, masked, mirrored};
use manikin_texgan::gan::{predict_back_averaged, shipped, Backend, Generator};
use manikin_texgan::render::{render, Frame, Shading, View};

use crate::bake::{bake_options, forearm_limbs, BackSource};
use crate::camera::{as_seen_through, frame_from_keypoints};
use crate::hands::{replace_hands, HandOptions, StitchedBody};
use crate::photo::{self, Detected, PreparedPhoto};
use crate::{demo, uv_layout, BodyMesh, Error, Result};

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
    Keyframes(Vec<(f64, Vec<DQuat>, DVec3)>),
    /// No motion: the rest pose only.
    Still,
}

/// Inputs and settings of the pipeline; every field has a default (the demo).
#[derive(Clone)]
pub struct AvatarBuilder {
    /// The body model (default: the built-in synthetic SMPL-X body).
    pub model: Option<Model>,
    /// The front photo (default: the synthetic demo front), any size and aspect.
    pub front: Option<RgbaImage>,
    /// Its person mask (white = person); default: the photo's alpha channel, else found in the photo.
    pub mask: Option<RgbaImage>,
    /// OpenPose keypoints of the person in the photo (the body is fitted to them); default: found in it.
    pub keypoints: Option<Person>,
    /// Which person of the photo, when they are found in it (0: the largest).
    pub person: usize,
    /// The photo's focal length in its own pixels, when known (a phone's main camera: about 0.8 × the longer
    /// side; from a 35 mm-equivalent focal length `f35`: `f35 / 36 × width` for a landscape photo). Default:
    /// 1.2 × the side of the square cut around the person. The camera looks through the cut's centre (the
    /// photo's own centre, tried, fitted worse), and the texture is baked through it. Unused without
    /// `front`.
    pub focal: Option<f32>,
    /// Body parameters when no keypoints are given.
    pub params: Option<Params>,
    /// The back-texture generator (default: the shipped weights on `backend`); it predicts at its own size.
    pub generator: Option<Generator>,
    /// Where the shipped generator runs (default: burn's Flex CPU backend).
    pub backend: Backend,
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
    /// Where the exported character stands (default: on y = 0 facing +Z, as character assets do; the body
    /// model's frame on request). The [`Avatar`]'s own skeleton and clip stay in the model frame.
    pub frame: ExportFrame,
    /// The exported clip's root travel: kept, or removed on the ground plane (in place).
    pub root_motion: RootMotion,
}

impl Default for AvatarBuilder {
    fn default() -> Self {
        Self {
            model: None,
            front: None,
            mask: None,
            keypoints: None,
            person: 0,
            focal: None,
            params: None,
            generator: None,
            backend: Backend::default(),
            hands: Some(HandOptions::default()),
            motion: Motion::Builtin(Action::Walk),
            texture_size: 512,
            expressions: 10,
            fps: 30.0,
            smooth_deg: 1.0,
            frame: ExportFrame::default(),
            root_motion: RootMotion::default(),
        }
    }
}

/// A stage of the pipeline, in the order they run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    /// The photo cut around the person, with mask and keypoints.
    Photo,
    /// Body parameters: fitted, given or the demo's.
    Body,
    /// The front view and where the body sits in it.
    Front,
    /// Hand replacement and stitching.
    Hands,
    /// The predicted back view.
    Back,
    /// The texture atlas.
    Texture,
    /// The motion on the body's skeleton.
    Motion,
    /// The glTF document.
    Export,
}

impl Stage {
    /// Every stage in the order they run.
    pub const ALL: [Stage; 8] = [
        Stage::Photo,
        Stage::Body,
        Stage::Front,
        Stage::Hands,
        Stage::Back,
        Stage::Texture,
        Stage::Motion,
        Stage::Export,
    ];

    /// The stage's name in reports (`body`, `front`, …).
    pub const fn name(self) -> &'static str {
        match self {
            Stage::Photo => "photo",
            Stage::Body => "body",
            Stage::Front => "front",
            Stage::Hands => "hands",
            Stage::Back => "back",
            Stage::Texture => "texture",
            Stage::Motion => "motion",
            Stage::Export => "export",
        }
    }
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

/// What one stage did.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StageReport {
    /// The stage.
    pub name: Stage,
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
    /// Animation frames.
    pub frames: usize,
    /// Frames per second.
    pub fps: f64,
    /// Animation length in seconds.
    pub duration: f64,
    /// Morph targets.
    pub morph_targets: usize,
    /// Whether the front image (and motion) were the built-in **synthetic** demo.
    pub synthetic_input: bool,
    /// How well the body fits the photo, when it was fitted to keypoints.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<FitReport>,
    /// How well the textured body, drawn again from the front view's camera, reproduces the front image
    /// inside its mask.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub front_reprojection: Option<Reprojection>,
}

/// The textured body drawn from the front view's camera (flat, in the pose of the photo) against the front
/// image, over the pixels inside both the person mask and the drawn body.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Reprojection {
    /// Peak signal-to-noise ratio over those pixels, dB.
    pub psnr: f64,
    /// Structural similarity over the mask's bounding box, the front image kept outside those pixels.
    pub ssim: f64,
    /// How many pixels were compared.
    pub pixels: usize,
}

/// How well the fitted body matches the photo.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FitReport {
    /// Mean distance between the body and hand keypoints and the fitted body's projected joints, front-view
    /// pixels.
    pub reprojection_px_mean: f64,
    /// The same for the face landmarks, when the photo shows a face.
    pub face_px_mean: Option<f64>,
    /// Intersection over union of the fitted body's silhouette and the person mask.
    pub mask_iou: f64,
    /// Keypoints the fit used (confidence above 0), face landmarks included.
    pub keypoints: usize,
}

/// Mean reprojection error (front-view pixels) of the fitted body against the targets with weight, apart: the
/// body and hands, and the face.
fn reprojection_by_part(
    model: &Model,
    params: &Params,
    targets: &[Target2],
    camera: &Camera,
) -> Result<(f64, Option<f64>)> {
    let posed = model.forward(params)?;
    let nk = model.num_keypoints();
    let (mut body, mut face) = (Vec::new(), Vec::new());
    for t in targets.iter().filter(|t| t.weight > 0.0) {
        let p = match t.keypoint.checked_sub(nk) {
            Some(v) => posed.vertices[v],
            None => posed.joints[t.keypoint],
        };
        let e = f64::from(camera.project(p, Vec3::ZERO).distance(t.pixel));
        if is_face_keypoint(t.keypoint, model) {
            face.push(e)
        } else {
            body.push(e)
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    Ok((mean(&body), (!face.is_empty()).then(|| mean(&face))))
}

/// The result: the mesh, its texture, motion and the exported glTF document.
pub struct Avatar {
    /// The body parameters used.
    pub params: Params,
    /// The stitched mesh with attributes in the shaped rest pose.
    pub body: StitchedBody,
    /// Per-corner texture coordinates of `body.mesh`: `vt` …
    pub vt: Vec<[f32; 2]>,
    /// … and one UV triangle per triangle.
    pub ft: Vec<[u32; 3]>,
    /// The front view used.
    pub front: RgbaImage,
    /// Its person mask (white = person).
    pub mask: RgbaImage,
    /// The keypoints the body was fitted to, front-view pixels.
    pub keypoints: Option<Person>,
    /// What the photo front end found, when it ran.
    pub detected: Option<Detected>,
    /// The predicted back view.
    pub back: RgbaImage,
    /// The texture atlas.
    pub texture: RgbaImage,
    /// The SMPL-X skeleton of the body.
    pub skeleton: Skeleton,
    /// The motion on it.
    pub clip: Clip,
    /// The exported document.
    pub gltf: Document,
    /// The frame it was exported in.
    pub frame: ExportFrame,
    /// Numbers.
    pub summary: Summary,
}

/// The body stage's result.
struct Body {
    model: Model,
    params: Params,
    posed: Output,
    /// Mean reprojection errors (pixels: body and hands, face) and keypoints used, when fitted.
    fitted: Option<(f64, Option<f64>, usize)>,
    /// Whether the fit followed the front's mask with its outline, which lays the body on the mask already.
    outline_fitted: bool,
    /// The camera of the fit (pixels of the front image), when fitted to keypoints.
    camera: Option<Camera>,
}

impl Body {
    /// `vertices` (posed as this body) where the front view's frame draws them as the fit's camera sees them
    /// ([`as_seen_through`]); unchanged without a fit.
    fn as_seen(&self, vertices: &[Vec3], frame: &Frame) -> Vec<Vec3> {
        match &self.camera {
            Some(camera) => as_seen_through(camera, vertices, frame),
            None => vertices.to_vec(),
        }
    }
}

/// The front stage's result.
struct FrontView {
    image: RgbaImage,
    mask: RgbaImage,
    frame: Frame,
    /// Shoulder, elbow, wrist and middle knuckle of each arm (`[left, right]`) where the keypoints put them
    /// in `image`.
    arms: [[Option<[f32; 2]>; 4]; 2],
}

/// Times stages and reports each to the caller.
struct Stages<F> {
    on_stage: F,
    done: Vec<StageReport>,
}

impl<F: FnMut(&StageReport)> Stages<F> {
    /// Runs `f` as `stage`: its value is kept, its line of detail reported with the time it took.
    fn run<T>(&mut self, stage: Stage, f: impl FnOnce() -> Result<(T, String)>) -> Result<T> {
        let t = Instant::now();
        let (value, detail) = f()?;
        let report = StageReport {
            name: stage,
            seconds: t.elapsed().as_secs_f64(),
            detail,
        };
        (self.on_stage)(&report);
        self.done.push(report);
        Ok(value)
    }
}

impl AvatarBuilder {
    /// Runs the pipeline, calling `on_stage` after each stage.
    ///
    /// # Errors
    /// The first stage that fails says why: bad images or keypoints ([`Error::FrontImage`],
    /// [`Error::MaskSize`], [`Error::NoMask`], [`Error::TooFewKeypoints`], …), or the member crate's error.
    pub fn build(self, on_stage: impl FnMut(&StageReport)) -> Result<Avatar> {
        let start = Instant::now();
        if let Some(f) = self.focal.filter(|f| !(f.is_finite() && *f > 0.0)) {
            return Err(Error::Focal(f));
        }
        let mut stages = Stages {
            on_stage,
            done: Vec::new(),
        };
        let synthetic_input = self.front.is_none();
        // The built-in body takes a while to generate: the model is made (or the given one handed over) on a
        // thread of its own while the photo is read (a photo without a person then returns at once and leaves
        // the thread to finish the cache).
        let given = self.model;
        let model = std::thread::spawn(move || {
            given.map_or_else(|| builtin::model(&builtin_options()), Ok)
        });
        let prepared = stages.run(Stage::Photo, || {
            photo_stage(
                self.front.as_ref(),
                self.mask.as_ref(),
                self.keypoints.as_ref(),
                self.person,
            )
        })?;
        let (front_image, mask, keypoints, detected, crop) = match prepared {
            Some(p) => (
                Some(p.image),
                Some(p.mask),
                Some(p.keypoints),
                p.detected,
                Some(p.crop),
            ),
            None => (self.front, self.mask, self.keypoints, None, None),
        };
        // The photo's focal length in front-view pixels (scaled with the cut). The camera looks through the
        // cut's centre, where the person is; the texture is baked through the same camera.
        let focal = self.focal.map(|f| f * crop.map_or(1.0, |c| c.scale()));
        let body = stages.run(Stage::Body, || {
            let model = model
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))?;
            body(
                model,
                front_image.as_ref(),
                focal,
                mask.as_ref(),
                keypoints.as_ref(),
                self.params.as_ref(),
            )
        })?;
        let (front, mask_iou) = stages.run(Stage::Front, || {
            front_view(&body, front_image, mask, keypoints.as_ref())
        })?;
        let fit = body
            .fitted
            .map(|(reprojection_px_mean, face_px_mean, used)| FitReport {
                reprojection_px_mean,
                face_px_mean,
                mask_iou,
                keypoints: used,
            });
        let hands = stages.run(Stage::Hands, || {
            hands(&body, self.expressions, self.hands.as_ref())
        })?;
        let back = stages.run(Stage::Back, || {
            back_view(&front, self.generator.clone(), self.backend)
        })?;
        let (vt, ft) = uv_layout(&hands.mesh);
        let (atlas, front_reprojection) = stages.run(Stage::Texture, || {
            texture(
                &body,
                &hands.mesh,
                (&vt, &ft),
                &front,
                &back,
                self.texture_size,
            )
        })?;
        let (skeleton, clip) = stages.run(Stage::Motion, || {
            motion(&body, &self.motion, self.fps, self.smooth_deg)
        })?;
        let animated = !matches!(self.motion, Motion::Still);
        let gltf = stages.run(Stage::Export, || {
            export(
                &skeleton,
                &hands.mesh,
                (&vt, &ft),
                &atlas.image,
                animated.then_some(&clip),
                (self.frame, self.root_motion),
            )
        })?;

        let m = &hands.mesh;
        let summary = Summary {
            total_seconds: start.elapsed().as_secs_f64(),
            vertices: m.positions.len(),
            triangles: m.triangles.len(),
            joints: body.model.num_joints(),
            watertight: hands.watertight,
            texture: [atlas.image.width(), atlas.image.height()],
            texture_seen: atlas.seen,
            frames: clip.frames(),
            fps: clip.fps,
            duration: clip.duration(),
            morph_targets: m.layout.expressions,
            synthetic_input,
            fit,
            front_reprojection,
            stages: stages.done,
        };
        Ok(Avatar {
            params: body.params,
            vt,
            ft,
            front: front.image,
            mask: front.mask,
            keypoints,
            detected,
            back,
            texture: atlas.image,
            skeleton,
            clip,
            gltf,
            frame: self.frame,
            summary,
            body: hands,
        })
    }
}

/// 1. The photo: cut to a square around the person, with mask and keypoints (found where not given); `None`
///    for the demo and for a square photo that comes with mask (or alpha) and keypoints.
fn photo_stage(
    front: Option<&RgbaImage>,
    mask: Option<&RgbaImage>,
    keypoints: Option<&Person>,
    person: usize,
) -> Result<(Option<PreparedPhoto>, String)> {
    let Some(image) = front else {
        return Ok((None, "no photo: the synthetic demo".into()));
    };
    if photo::is_ready(image, mask, keypoints) {
        return Ok((
            None,
            format!(
                "photo {}² with mask and keypoints, used as given",
                image.width()
            ),
        ));
    }
    let p = photo::prepare(image, mask, keypoints, person)?;
    let found = match &p.detected {
        Some(d) => format!(
            "person {} of {} found{}, {}; ",
            d.index,
            d.people,
            if d.turned {
                " (read from behind, turned to face the camera)"
            } else {
                ""
            },
            if d.missing.is_empty() {
                "whole body in the picture".to_string()
            } else {
                format!("not in the picture: {}", d.missing.join(", "))
            }
        ),
        None => String::new(),
    };
    let how = format!(
        "{found}photo {}×{} cut to {}² around the person",
        image.width(),
        image.height(),
        p.image.width()
    );
    Ok((Some(p), how))
}

/// Body keypoints a fit needs at the least.
const MIN_FIT_KEYPOINTS: usize = 6;

/// How the pipeline loads the built-in body: with the plain blend kernels, so that a photo gives the same avatar
/// on every CPU. The fit to a photo is sensitive to the last bits of its forward passes: through the AVX-512
/// kernels basketball1's fit lands in another minimum (|β| 3.05 against 2.31, the redrawn front 27.40 against
/// 27.55 dB), and the photo tests run no slower with the plain kernels (`BENCHMARKS.md`).
fn builtin_options() -> LoadOptions {
    LoadOptions {
        simd: manikin_smplx::Simd::Plain,
        ..LoadOptions::default()
    }
}

/// The fit's focal length when the photo's is not given, in units of the front view's side.
const DEFAULT_FOCAL: f32 = 1.2;

/// 1. The body: fitted to `keypoints` (on the `front` image), else `params`, else the demo's (no front image)
///    or the rest pose.
fn body(
    model: Model,
    front: Option<&RgbaImage>,
    focal: Option<f32>,
    mask: Option<&RgbaImage>,
    keypoints: Option<&Person>,
    params: Option<&Params>,
) -> Result<(Body, String)> {
    let (mut report, mut outline_fitted, mut fit_camera) = (None, false, None);
    let (params, how) = match (keypoints, params) {
        (Some(person), _) => {
            let front = front.ok_or(Error::KeypointsWithoutFront)?;
            // Body, hands and face; the face in a stage of its own, so that its many points cannot inflate the
            // shape.
            let targets = openpose_targets(person, KeypointParts::ALL);
            let found = targets.iter().filter(|t| t.weight > 0.0).count();
            if found < MIN_FIT_KEYPOINTS {
                return Err(Error::TooFewKeypoints {
                    found,
                    needed: MIN_FIT_KEYPOINTS,
                });
            }
            let (w, h) = front.dimensions();
            let focal = focal.unwrap_or(DEFAULT_FOCAL * w.max(h) as f32);
            let camera = Camera::for_image(w, h, focal);
            let options = FitOptions {
                face_weight: Some(FACE_WEIGHT_2D),
                ..FitOptions::for_2d()
            };
            let fit = model.fit_2d(&targets, &camera, &options)?;
            let mut how = format!(
                "fitted to {found} keypoints: {:.2} px mean reprojection error",
                fit.mean_error
            );
            let fit = match mask.map(silhouette_of) {
                Some(mask) if mask.width == w && mask.height == h => {
                    // The outline follows the person mask: shape and pose refined against it, then the face
                    // in a stage of its own again.
                    let s = model.fit_silhouette(
                        &fit.params,
                        &targets,
                        &camera,
                        &mask,
                        &SilhouetteOptions {
                            face_weight: Some(FACE_WEIGHT_2D),
                            ..SilhouetteOptions::default()
                        },
                    )?;
                    how = format!(
                        "{how}; outline fitted to the mask: silhouette IoU {:.3} → {:.3}, {:.2} px",
                        s.iou_before, s.iou_after, s.fit.mean_error
                    );
                    outline_fitted = true;
                    s.fit
                }
                _ => fit,
            };
            let (body, face) = reprojection_by_part(&model, &fit.params, &targets, &camera)?;
            how = format!(
                "{how}; body and hands {body:.2} px{}",
                face.map_or(String::new(), |f| format!(", face {f:.2} px"))
            );
            report = Some((body, face, found));
            fit_camera = Some(camera);
            (fit.params, how)
        }
        (None, Some(p)) => (p.clone(), "given parameters".to_string()),
        (None, None) if front.is_none() => (
            demo::body_params(&model, demo::DEMO_PAIR),
            "demo body (synthetic)".to_string(),
        ),
        (None, None) => (
            Params::default(),
            "rest pose (no keypoints or parameters given)".into(),
        ),
    };
    let posed = model.forward(&params)?;
    let how = format!(
        "{how}; {} vertices, {} joints",
        posed.vertices.len(),
        model.num_joints()
    );
    Ok((
        Body {
            model,
            params,
            posed,
            fitted: report,
            outline_fitted,
            camera: fit_camera,
        },
        how,
    ))
}

/// A mask image (white = person) as the fitter's silhouette.
fn silhouette_of(mask: &RgbaImage) -> Silhouette {
    Silhouette {
        width: mask.width(),
        height: mask.height(),
        inside: mask.pixels().map(|p| p.0[0] > 127).collect(),
    }
}

/// Keypoints less sure than this do not place an arm for the bake.
const MIN_ARM_CONFIDENCE: f32 = 0.3;

/// 2. The front view: the user's image with its mask (or alpha) and the body's frame in it, or the demo front.
fn front_view(
    body: &Body,
    front: Option<RgbaImage>,
    mask: Option<RgbaImage>,
    keypoints: Option<&Person>,
) -> Result<((FrontView, f64), String)> {
    let Some(image) = front else {
        let pair = demo::demo_front(&body.model, &body.posed)?;
        let how = format!("synthetic demo front, {}²", demo::DEMO_SIDE);
        let front = FrontView {
            image: pair.front,
            mask: pair.mask,
            frame: pair.frame,
            arms: [[None; 4]; 2],
        };
        let iou = silhouette_iou(body, &front);
        return Ok(((front, iou), how));
    };
    let (w, h) = image.dimensions();
    if w != h || w < 32 {
        return Err(Error::FrontImage {
            width: w,
            height: h,
        });
    }
    let mask = match mask {
        Some(m) if m.dimensions() != (w, h) => {
            return Err(Error::MaskSize {
                mask: m.dimensions(),
                front: (w, h),
            })
        }
        Some(m) => binary(&m, |p| p.0[0] > 127),
        None => {
            if image.pixels().all(|p| p.0[3] == 255) {
                return Err(Error::NoMask);
            }
            binary(&image, |p| p.0[3] > 127)
        }
    };
    let frame = match keypoints {
        Some(person) => frame_from_keypoints(&body.posed, person, w)?,
        None => Frame::fit(&body.posed.vertices, w, 0.03),
    };
    let arms = keypoints.map_or([[None; 4]; 2], |person| {
        let sure = |points: &[[f32; 3]], i: usize| {
            points
                .get(i)
                .filter(|p| p[2] > MIN_ARM_CONFIDENCE)
                .map(|p| [p[0], p[1]])
        };
        // BODY_25: left shoulder, elbow and wrist 5, 6 and 7, right 2, 3 and 4; hand point 9: the middle
        // finger's base.
        [
            ([5, 6, 7], &person.left_hand),
            ([2, 3, 4], &person.right_hand),
        ]
        .map(|(arm, hand)| {
            let [s, e, w] = arm.map(|i| sure(&person.body, i));
            [s, e, w, sure(hand, 9)]
        })
    });
    let front = FrontView {
        image,
        mask,
        frame,
        arms,
    };
    let iou = silhouette_iou(body, &front);
    Ok((
        (front, iou),
        format!("user image {w}²; body silhouette vs mask IoU {iou:.3}"),
    ))
}

/// Intersection over union of the posed body's silhouette in the front view's frame and the front's mask.
fn silhouette_iou(body: &Body, front: &FrontView) -> f64 {
    let drawn = render(
        &body.as_seen(&body.posed.vertices, &front.frame),
        body.model.faces(),
        &front.frame,
        View::Front,
        Shading::Flat,
        &|_, _| Vec3::ONE,
    );
    let (mut both, mut either) = (0usize, 0usize);
    for (a, b) in drawn.mask.pixels().zip(front.mask.pixels()) {
        let (a, b) = (a.0[0] > 127, b.0[0] > 127);
        both += usize::from(a && b);
        either += usize::from(a || b);
    }
    if either == 0 {
        0.0
    } else {
        both as f64 / either as f64
    }
}

/// 3. The shaped rest mesh with attributes, its hands replaced as `options` say (or kept).
fn hands(
    body: &Body,
    expressions: usize,
    options: Option<&HandOptions>,
) -> Result<(StitchedBody, String)> {
    let rest = BodyMesh::of_model(&body.model, &body.params.betas, expressions)?;
    let before = rest.positions.len();
    let stitched = match options {
        Some(opts) => replace_hands(&rest, &body.model, opts)?,
        None => StitchedBody::unchanged(rest)?,
    };
    let how = match stitched.seams.first() {
        Some(s) => format!(
            "hands replaced and stitched: {} → {} vertices, watertight {}, seam bends ≤ {:.1}° (forearm {:.1}°)",
            before,
            stitched.mesh.positions.len(),
            stitched.watertight,
            stitched
                .seams
                .iter()
                .map(|s| s.bridge_dihedral)
                .fold(0.0, f64::max)
                .to_degrees(),
            s.forearm_dihedral.to_degrees()
        ),
        None => "hands kept".into(),
    };
    Ok((stitched, how))
}

/// 4. The back view: the generator's prediction (from the front cut by its mask) at its own size, scaled to
///    the front's, cut to the back's silhouette and kept to the front's range of colour.
fn back_view(
    front: &FrontView,
    generator: Option<Generator>,
    backend: Backend,
) -> Result<(RgbaImage, String)> {
    let generator = match generator {
        Some(g) => g,
        None => shipped(&backend.device())?,
    };
    let side = front.image.width();
    let gan_side = generator.side();
    let small = |img: &RgbaImage| {
        image::imageops::resize(
            img,
            gan_side,
            gan_side,
            image::imageops::FilterType::Triangle,
        )
    };
    let small_mask = binary(&small(&front.mask), |p| p.0[0] > 127);
    // The generator learnt on fronts cut by their mask: the photo's background is not shown to it.
    let cut = masked(&front.image, &front.mask);
    let back_small = predict_back_averaged(&generator, &small(&cut), &small_mask)?;
    let back = image::imageops::resize(
        &back_small,
        side,
        side,
        image::imageops::FilterType::CatmullRom,
    );
    // Where the generator is unsure it paints colour noise; the back keeps to the front's range of colour.
    let back = limit_chroma(&masked(&back, &mirrored(&front.mask)), &cut, &front.mask);
    Ok((
        back,
        format!(
            "GAN back view at {gan_side}², upsampled to {side}², no more colourful than the front"
        ),
    ))
}

/// 5. The atlas: front and back projected onto the mesh posed as in the photo, by the body's bake rules (the
///    back is predicted), and how well the textured mesh redraws the front.
fn texture(
    body: &Body,
    mesh: &BodyMesh,
    (vt, ft): (&[[f32; 2]], &[[u32; 3]]),
    front: &FrontView,
    back: &RgbaImage,
    size: u32,
) -> Result<((Atlas, Option<Reprojection>), String)> {
    let photo_pose = body.as_seen(
        &mesh.skin(&skinning_matrices(&body.posed), &body.params.expression),
        &front.frame,
    );
    // Alpha 0 outside the mask: pixels the atlas must not use.
    let front_rgba = masked(&front.image, &front.mask);
    let mut options = bake_options(mesh, BackSource::Predicted);
    // Where the photo shows a forearm or hand, only that arm takes its colour, wherever the fit laid it.
    options.limbs = vec![forearm_limbs(mesh, &front.frame, front.arms)];
    if body.outline_fitted {
        // The outline fit has laid the body on the mask; a further shift of the whole view to the mask moves
        // the parts the keypoints placed (on fitted photos, real and synthetic, it made the atlas worse).
        options.align = 0.0;
    }
    let atlas = bake_with(
        &photo_pose,
        &mesh.triangles,
        vt,
        ft,
        &[
            Projected {
                view: View::Front,
                image: &front_rgba,
                frame: front.frame,
            },
            Projected {
                view: View::Back,
                image: back,
                frame: front.frame,
            },
        ],
        size,
        size,
        &options,
    )?;
    // From the camera the bake settled on (the keypoints' frame moved to the mask's outline).
    let again = render(
        &photo_pose,
        &mesh.triangles,
        &front.frame.moved(View::Front, atlas.shifts[0]),
        View::Front,
        Shading::Flat,
        &|tri, bary| lookup(&atlas.image, vt, ft, tri, bary),
    );
    let reprojection = reprojection(&front.image, &front.mask, &again.image, &again.mask);
    let how = format!(
        "{size}² atlas, {:.1} % of the layout seen, {:.1} % of its colour filled, front moved by ({:.1}, {:.1}) px \
         to the body's outline{}",
        100.0 * atlas.seen,
        100.0 * atlas.fill_share,
        atlas.shifts[0][0],
        atlas.shifts[0][1],
        reprojection.map_or(String::new(), |r| format!(
            "; redrawn front {:.2} dB PSNR, SSIM {:.3}",
            r.psnr, r.ssim
        ))
    );
    Ok(((atlas, reprojection), how))
}

/// [`Reprojection`] of `drawn` (with its coverage `drawn_mask`) against `image` inside `mask`; `None` when they
/// share no pixel or differ in size.
pub fn reprojection(
    image: &RgbaImage,
    mask: &RgbaImage,
    drawn: &RgbaImage,
    drawn_mask: &RgbaImage,
) -> Option<Reprojection> {
    use manikin_texgan::metrics::{ssim, Planes};
    let (w, h) = image.dimensions();
    if mask.dimensions() != (w, h)
        || drawn.dimensions() != (w, h)
        || drawn_mask.dimensions() != (w, h)
    {
        return None;
    }
    let both =
        |x: u32, y: u32| mask.get_pixel(x, y).0[0] > 127 && drawn_mask.get_pixel(x, y).0[0] > 127;
    let (mut sq, mut n) = (0.0f64, 0usize);
    let (mut lo, mut hi) = ([w, h], [0u32, 0u32]);
    for (x, y, p) in image.enumerate_pixels() {
        if mask.get_pixel(x, y).0[0] > 127 {
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x + 1), hi[1].max(y + 1)];
        }
        if both(x, y) {
            let q = drawn.get_pixel(x, y);
            sq += (0..3)
                .map(|c| (f64::from(p.0[c]) - f64::from(q.0[c])).powi(2))
                .sum::<f64>();
            n += 1;
        }
    }
    if n == 0 {
        return None;
    }
    let mse = sq / (3 * n) as f64;
    let psnr = if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    // SSIM on the mask's box, the image kept wherever the drawn body is not compared.
    let (bw, bh) = (
        (hi[0] - lo[0]).max(11).min(w),
        (hi[1] - lo[1]).max(11).min(h),
    );
    let (x0, y0) = (lo[0].min(w - bw), lo[1].min(h - bh));
    let crop = |f: &dyn Fn(u32, u32) -> manikin_io::Rgba<u8>| {
        RgbaImage::from_fn(bw, bh, |x, y| f(x0 + x, y0 + y))
    };
    let reference = crop(&|x, y| *image.get_pixel(x, y));
    let redrawn = crop(&|x, y| {
        if both(x, y) {
            *drawn.get_pixel(x, y)
        } else {
            *image.get_pixel(x, y)
        }
    });
    let ssim = ssim(&Planes::rgb(&reference), &Planes::rgb(&redrawn))?;
    Some(Reprojection {
        psnr,
        ssim,
        pixels: n,
    })
}

/// 6. The body's skeleton and the motion on it at `fps`.
fn motion(
    body: &Body,
    motion: &Motion,
    fps: f64,
    smooth_deg: f64,
) -> Result<((Skeleton, Clip), String)> {
    let skeleton = Skeleton::smplx(&body.model, &body.params.betas)?;
    let bvh = match motion {
        Motion::Still => {
            let n = skeleton.len();
            let clip = Clip::new(fps, n, vec![DQuat::IDENTITY; n], vec![skeleton.offsets[0]])?;
            return Ok(((skeleton, clip), "still".to_string()));
        }
        Motion::Keyframes(keys) => {
            if let Some((_, r, _)) = keys.iter().find(|k| k.1.len() != skeleton.len()) {
                return Err(Error::KeyframeJoints {
                    got: r.len(),
                    expected: skeleton.len(),
                });
            }
            let clip = MotionCurves::keyframes(keys)?.resample(fps, None)?;
            let how = format!(
                "{} keyframes → {} frames at {fps} fps",
                keys.len(),
                clip.frames()
            );
            return Ok(((skeleton, clip), how));
        }
        Motion::Builtin(action) => {
            let bvh = library::record(*action, Variation::default())?.to_bvh();
            (bvh, format!("built-in synthetic {}", action.label()))
        }
        Motion::Bvh(path) => (Bvh::read(path)?, path.display().to_string()),
        Motion::BvhData(b) => ((**b).clone(), "given BVH".to_string()),
    };
    let (bvh, what) = bvh;
    let (source, source_clip) = Clip::from_bvh(&bvh)?;
    let mut retarget = Retarget::with_motion(&source, &source_clip, &skeleton, None)?;
    retarget.set_undriven_pose(&Retarget::relaxed_hands(&body.model));
    let moved = retarget.apply(&source, &source_clip)?;
    let q = retarget.quality(&source, &source_clip, &moved);
    let smoothed = if smooth_deg > 0.0 {
        smooth(&moved, smooth_deg)?
    } else {
        moved
    };
    let clip = MotionCurves::fit(&smoothed, CurveFit::Interpolate)?
        .resample(fps, Some(smoothed.duration()))?;
    let undriven = retarget.map.unmapped(&skeleton).len();
    let how = format!(
        "{what} ({} convention, up from {}): {} frames at {fps} fps, bones within {:.1}° of the source, {undriven} SMPL-X joints undriven",
        retarget.map.convention,
        retarget.up_from,
        clip.frames(),
        q.max_bone_deg
    );
    Ok(((skeleton, clip), how))
}

/// 7. The skinned, textured glTF document with expression morphs, animated by `clip`.
fn export(
    skeleton: &Skeleton,
    mesh: &BodyMesh,
    uv: (&[[f32; 2]], &[[u32; 3]]),
    texture: &RgbaImage,
    clip: Option<&Clip>,
    (frame, root_motion): (ExportFrame, RootMotion),
) -> Result<(Document, String)> {
    let weights = mesh.dense_weights();
    let morphs: Vec<(String, Vec<[f32; 3]>)> = mesh
        .expression_offsets()
        .into_iter()
        .enumerate()
        .map(|(e, offsets)| (expression_morph_name(e), offsets))
        .collect();
    let gltf = gltf_skinned(
        skeleton,
        &SkinnedMesh {
            positions: &mesh.positions,
            triangles: &mesh.triangles,
            uv: Some(uv),
            weights: &weights,
            morphs: &morphs,
        },
        clip,
        &ExportOptions {
            name: "manikin avatar".into(),
            texture: Some(texture.clone()),
            animation_name: "motion".into(),
            frame,
            root_motion,
        },
    )?;
    let how = format!(
        "glTF: {} vertices after UV seams, {} morph targets, {}",
        gltf.mesh.positions.len(),
        gltf.morphs.len(),
        match (frame, root_motion) {
            (ExportFrame::Character, RootMotion::World) => "feet on y = 0, facing +Z",
            (ExportFrame::Character, RootMotion::InPlace) => "feet on y = 0, facing +Z, in place",
            (ExportFrame::Model, RootMotion::World) => "body-model frame",
            (ExportFrame::Model, RootMotion::InPlace) => "body-model frame, in place",
        }
    );
    Ok((gltf, how))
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

/// The skinning matrices of a forward pass (its world transforms after the inverse rest positions), without
/// pose correctives.
fn skinning_matrices(out: &Output) -> Vec<Mat4> {
    out.transforms
        .iter()
        .zip(&out.rest_joints)
        .map(|(t, j)| *t * Mat4::from_translation(-*j))
        .collect()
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
        self.body.mesh.skin(&m, &[])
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
        render(
            &positions,
            &self.body.mesh.triangles,
            &frame,
            View::Front,
            Shading::Lit,
            &|tri, bary| lookup(&self.texture, &self.vt, &self.ft, tri, bary),
        )
        .image
    }

    /// The document as GLB bytes.
    ///
    /// # Errors
    /// When the document fails validation (it cannot, as the pipeline made it) or encoding fails.
    pub fn glb(&self) -> Result<Vec<u8>> {
        Ok(manikin_io::gltf::glb_bytes(&self.gltf)?)
    }

    /// What makes the exported document a VRM 1.0 avatar: its SMPL-X humanoid bones, the built-in expressions as
    /// VRM presets (the other morph targets as custom expressions) and `meta`.
    pub fn vrm_description(&self, meta: manikin_io::vrm::Meta) -> manikin_io::vrm::Vrm {
        let morphs: Vec<String> = self.gltf.morphs.iter().map(|m| m.name.clone()).collect();
        manikin_animate::vrm_avatar(&self.skeleton, &morphs, meta)
    }

    /// The avatar as a VRM 1.0 file: the exported document with its [`Avatar::vrm_description`].
    ///
    /// # Errors
    /// [`Error::Io`] when the avatar was exported in the body model's frame (VRM stands on y = 0 facing +Z), or a
    /// required humanoid bone is missing from a custom skeleton.
    pub fn vrm(&self, meta: manikin_io::vrm::Meta) -> Result<Vec<u8>> {
        if self.frame != ExportFrame::Character {
            return Err(Error::Io(manikin_io::Error::Value {
                what: "VRM".into(),
                message: "VRM avatars stand on y = 0 facing +Z: export in the character frame"
                    .into(),
            }));
        }
        Ok(manikin_io::vrm::vrm_bytes(
            &self.gltf,
            &self.vrm_description(meta),
        )?)
    }

    /// Writes the GLB to `path` atomically (its folder is created).
    ///
    /// # Errors
    /// When the folder cannot be created or the file cannot be written.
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
