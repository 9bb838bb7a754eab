//! `manikin avatar`: the whole pipeline, with pictures and a summary.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame};
use manikin::animate::library::Action;
use manikin::animate::{ExportFrame, RootMotion};
use manikin::io::openpose::Keypoints;
use manikin::io::RgbaImage;
use manikin::pipeline::{Avatar, AvatarBuilder, Motion, Stage};
use manikin::smplx::{LoadOptions, Model};
use manikin::texgan::gan::Backend;

use crate::output::{bar, create_dir, reading, write_json, write_png};

/// Photo (or the synthetic demo) → stitched, textured, animated GLB, with pictures and a summary.
///
/// Without `--front` it runs on the built-in synthetic body, a synthetic demo front (a procedural outfit the GAN
/// never saw in training), the shipped GAN weights and the built-in synthetic walk. Writes `OUT/avatar.glb`,
/// `OUT/preview.png`, `OUT/turntable.gif`, `OUT/summary.json`, the views used (`front.png`, `back.png`,
/// `texture.png`) and `OUT/overview.png` (what was found in the photo, front, predicted back, atlas, three
/// turntable frames). With a photo, also the person's keypoints and mask on `front.png` (`keypoints.json` in
/// OpenPose's layout, `mask.png`): found in the photo where `--keypoints` or `--mask` do not give them.
#[derive(clap::Args)]
pub struct Args {
    /// The front photo (PNG or JPEG, any size); without it, the synthetic demo.
    #[arg(long)]
    front: Option<PathBuf>,
    /// Its person mask (white = person, the photo's size); default: the photo's alpha channel, else found.
    #[arg(long, requires = "front")]
    mask: Option<PathBuf>,
    /// OpenPose JSON of the person in the photo (the body is fitted to it); default: found in the photo.
    #[arg(long, requires = "front")]
    keypoints: Option<PathBuf>,
    /// Which person of the photo when they are found in it (0: the largest).
    #[arg(long, default_value_t = 0, requires = "front")]
    person: usize,
    /// The photo's focal length in its pixels, when known (a phone's main camera: about 0.8 × the longer
    /// side); default: 1.2 × the side of the square cut around the person.
    #[arg(long, requires = "front")]
    focal: Option<f32>,
    /// An SMPL-X model file (`SMPLX_NEUTRAL.npz`); default: the built-in synthetic body.
    #[arg(long)]
    model: Option<PathBuf>,
    /// A BVH file, a built-in action (`walk`, `sitDown`, `waveHands`, …) or `none`.
    #[arg(long, default_value = "walk")]
    motion: String,
    /// Output folder.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Keep the body's own hands (no replacement and stitching).
    #[arg(long)]
    keep_hands: bool,
    /// Side of the texture atlas in pixels.
    #[arg(long, default_value_t = 512)]
    texture_size: u32,
    /// Frames per second of the exported animation.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// Keep the body model's frame (SMPL-X: feet at y ≈ −1.2 m) instead of standing on y = 0 facing +Z.
    #[arg(long)]
    model_frame: bool,
    /// Remove the root's travel on the ground plane (the clip plays in place).
    #[arg(long)]
    in_place: bool,
    /// Also write `OUT/avatar.vrm` (VRM 1.0: humanoid bones, expressions, licence; for VRoid, VSeeFace, UniVRM,
    /// three-vrm).
    #[arg(long, conflicts_with = "model_frame")]
    vrm: bool,
    /// Where the back-texture GAN runs: flex (default), or ndarray, wgpu, cuda when built with that feature.
    #[arg(long, default_value = "flex")]
    backend: String,
    /// Also write what a glTF client should find in the GLB (for `tests/clients/check.mjs`).
    #[arg(long)]
    expect: Option<PathBuf>,
    /// Print the summary as JSON on standard output (instead of the report lines).
    #[arg(long)]
    json: bool,
    /// Skip the preview, turntable and overview pictures.
    #[arg(long)]
    no_pictures: bool,
}

pub fn run(args: Args) -> Result<()> {
    let read_image = |p: &PathBuf| reading(p, manikin::io::image::read_rgba8(p));
    let keypoints = match &args.keypoints {
        Some(p) => {
            let k = reading(p, Keypoints::read(p))?;
            let Some(person) = k.people.into_iter().next() else {
                bail!("{}: the file has keypoints for no person", p.display())
            };
            Some(person)
        }
        None => None,
    };
    let motion = match Action::from_label(&args.motion) {
        Some(action) => Motion::Builtin(action),
        None if args.motion == "none" => Motion::Still,
        None => Motion::Bvh(args.motion.clone().into()),
    };
    let builder = AvatarBuilder {
        model: match &args.model {
            Some(p) => Some(reading(p, Model::read(p, &LoadOptions::default()))?),
            None => None,
        },
        front: args.front.as_ref().map(read_image).transpose()?,
        mask: args.mask.as_ref().map(read_image).transpose()?,
        keypoints,
        person: args.person,
        focal: args.focal,
        backend: Backend::from_name(&args.backend).with_context(|| {
            format!(
                "--backend {}: not in this build (flex always; ndarray, wgpu, cuda with their cargo features)",
                args.backend
            )
        })?,
        hands: if args.keep_hands {
            None
        } else {
            AvatarBuilder::default().hands
        },
        motion,
        texture_size: args.texture_size,
        fps: args.fps,
        frame: frame_of(args.model_frame),
        root_motion: root_motion_of(args.in_place),
        ..Default::default()
    };
    create_dir(&args.out)?;
    let t0 = Instant::now();
    let pictures = if args.no_pictures { 0 } else { 2 };
    let progress = bar((Stage::ALL.len() + pictures) as u64);
    progress.set_message(Stage::ALL[0].name());
    let json = args.json;
    let avatar = builder
        .build(|s| {
            progress.inc(1);
            if !json {
                progress.suspend(|| println!("{:>8}  {:6.2} s  {}", s.name, s.seconds, s.detail));
            }
            if let Some(next) = Stage::ALL.iter().skip_while(|&&x| x != s.name).nth(1) {
                progress.set_message(next.name());
            }
        })
        .inspect_err(|_| progress.abandon())?;
    avatar.write_glb(args.out.join("avatar.glb"))?;
    if args.vrm {
        let meta = manikin::io::vrm::Meta {
            name: "manikin avatar".into(),
            copyright: if avatar.summary.synthetic_input {
                "synthetic: the built-in body and a procedural demo outfit, no human data".into()
            } else {
                "made by manikin from the user's photo".into()
            },
            ..Default::default()
        };
        manikin::io::write_atomic(args.out.join("avatar.vrm"), &avatar.vrm(meta)?)?;
    }
    write_png(&args.out.join("front.png"), &avatar.front)?;
    write_png(&args.out.join("back.png"), &avatar.back)?;
    write_png(&args.out.join("texture.png"), &avatar.texture)?;
    let mut summary = serde_json::to_value(&avatar.summary)?;
    if args.front.is_some() {
        // What the body was fitted to, on front.png (found in the photo unless given).
        write_png(&args.out.join("mask.png"), &avatar.mask)?;
        if let Some(k) = &avatar.keypoints {
            let json = Keypoints {
                people: vec![k.clone()],
            }
            .to_json();
            manikin::io::write_atomic(args.out.join("keypoints.json"), json.as_bytes())?;
        }
    }
    if let Some(d) = &avatar.detected {
        summary["photo"] = serde_json::json!({ "people": d.people, "person": d.index, "turned": d.turned, "missing": d.missing });
    }
    if !args.no_pictures {
        let (preview_s, turntable_s) = pictures_of(&avatar, &args.out, &progress)?;
        summary["preview_seconds"] = preview_s.into();
        summary["turntable_seconds"] = turntable_s.into();
    }
    progress.finish_and_clear();
    summary["wall_seconds"] = t0.elapsed().as_secs_f64().into();
    write_json(&args.out.join("summary.json"), &summary)?;
    if let Some(path) = &args.expect {
        let d = avatar.clip.duration() as f32;
        let e = manikin::io::gltf::client_expectations(
            &avatar.gltf,
            &["pelvis", "left_wrist", "right_ankle", "head"],
            &[0.0, 0.3 * d, 0.77 * d],
        )?;
        let mut e = e;
        e["ground"] = (!args.model_frame).into();
        if args.vrm {
            // What three-vrm must find in `avatar.vrm`.
            let morphs = &avatar.gltf.morphs;
            let vrm = avatar.vrm_description(Default::default());
            e["vrm"] = serde_json::json!({
                "bones": vrm.bones.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
                "expressions": vrm.expressions.iter().map(|x| serde_json::json!({
                    "name": x.name,
                    "preset": x.preset,
                    "binds": x.binds.iter().map(|(m, w)| serde_json::json!([morphs[*m].name, w])).collect::<Vec<_>>(),
                })).collect::<Vec<_>>(),
            });
        }
        write_json(path, &e)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(());
    }
    let s = &avatar.summary;
    println!(
        "{} vertices, {} triangles, {} joints, watertight {}, texture {}×{}, {} frames at {} fps ({:.2} s), {} morph targets{}",
        s.vertices,
        s.triangles,
        s.joints,
        s.watertight,
        s.texture[0],
        s.texture[1],
        s.frames,
        s.fps,
        s.duration,
        s.morph_targets,
        if s.synthetic_input { " — synthetic demo input" } else { "" }
    );
    println!(
        "pipeline {:.2} s, total {:.2} s; wrote {}/avatar.glb, summary.json, front/back/texture.png{}",
        s.total_seconds,
        t0.elapsed().as_secs_f64(),
        args.out.display(),
        if args.no_pictures {
            ""
        } else {
            ", preview.png, turntable.gif, overview.png"
        }
    );
    Ok(())
}

/// The export frame `--model-frame` asks for.
pub fn frame_of(model_frame: bool) -> ExportFrame {
    if model_frame {
        ExportFrame::Model
    } else {
        ExportFrame::Character
    }
}

/// The root motion `--in-place` asks for.
pub fn root_motion_of(in_place: bool) -> RootMotion {
    if in_place {
        RootMotion::InPlace
    } else {
        RootMotion::World
    }
}

/// `img` scaled to fit a `side`² square, centred on white.
fn letterbox(img: &RgbaImage, side: u32) -> RgbaImage {
    let s = side as f32 / img.width().max(img.height()) as f32;
    let (w, h) = (
        ((img.width() as f32 * s).round() as u32).max(1),
        ((img.height() as f32 * s).round() as u32).max(1),
    );
    let scaled = image::imageops::resize(img, w, h, image::imageops::FilterType::Triangle);
    let mut out = RgbaImage::from_pixel(side, side, image::Rgba([255; 4]));
    image::imageops::overlay(
        &mut out,
        &scaled,
        ((side - w) / 2) as i64,
        ((side - h) / 2) as i64,
    );
    out
}

/// Writes the preview, the turntable GIF and the overview strip; returns the seconds the first two took.
fn pictures_of(
    avatar: &Avatar,
    out: &std::path::Path,
    progress: &indicatif::ProgressBar,
) -> Result<(f64, f64)> {
    progress.set_message("preview");
    let t = Instant::now();
    let d = avatar.clip.duration();
    write_png(&out.join("preview.png"), &avatar.render(0.4 * d, 0.5, 512))?;
    progress.inc(1);
    let preview_s = t.elapsed().as_secs_f64();
    progress.set_message("turntable");
    let t = Instant::now();
    let frames: Vec<image::RgbaImage> = (0..24)
        .map(|k| {
            let yaw = std::f32::consts::TAU * k as f32 / 24.0;
            flatten(&avatar.render(d * k as f64 / 24.0, yaw, 256))
        })
        .collect();
    // One picture of it all: what was found in the photo, front in, predicted back, the atlas, three
    // turntable frames.
    let found = avatar.detected.as_ref().map(|d| letterbox(&d.overlay, 256));
    let tiles = 6 + usize::from(found.is_some());
    let mut overview = image::RgbaImage::from_pixel(256 * tiles as u32, 256, image::Rgba([255; 4]));
    let small = |img: &RgbaImage| {
        flatten(&image::imageops::resize(
            img,
            256,
            256,
            image::imageops::FilterType::Triangle,
        ))
    };
    let strip: Vec<RgbaImage> = found
        .into_iter()
        .chain([
            small(&avatar.front),
            small(&avatar.back),
            small(&avatar.texture),
            frames[3].clone(),
            frames[9].clone(),
            frames[15].clone(),
        ])
        .collect();
    for (k, img) in strip.iter().enumerate() {
        image::imageops::overlay(&mut overview, img, 256 * k as i64, 0);
    }
    write_png(&out.join("overview.png"), &overview)?;
    let turntable = frames
        .into_iter()
        .map(|f| Frame::from_parts(f, 0, 0, Delay::from_numer_denom_ms(1000 / 12, 1)));
    let mut gif = Vec::new();
    {
        let mut enc = GifEncoder::new_with_speed(&mut gif, 10);
        enc.set_repeat(Repeat::Infinite)?;
        enc.encode_frames(turntable)?;
    }
    manikin::io::write_atomic(out.join("turntable.gif"), &gif)?;
    progress.inc(1);
    Ok((preview_s, t.elapsed().as_secs_f64()))
}

/// Transparent pixels onto white (GIF has one-bit transparency).
fn flatten(img: &RgbaImage) -> image::RgbaImage {
    image::RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        let p = img.get_pixel(x, y).0;
        let a = f32::from(p[3]) / 255.0;
        let mix = |c: u8| (f32::from(c) * a + 255.0 * (1.0 - a)).round() as u8;
        image::Rgba([mix(p[0]), mix(p[1]), mix(p[2]), 255])
    })
}
