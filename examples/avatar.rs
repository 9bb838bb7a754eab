//! The whole pipeline: a front image → a stitched, textured, rigged, animated glTF.
//!
//! ```text
//! cargo run --release --example avatar                       # embedded defaults (synthetic demo)
//! cargo run --release --example avatar -- --front me.png [--mask mask.png] [--keypoints me_keypoints.json] \
//!     [--model SMPLX_NEUTRAL.npz] [--motion walk.bvh | --motion wave] [--out out] [--keep-hands]
//! ```
//! Without arguments it runs on the built-in synthetic body, a synthetic demo front (a procedural outfit the
//! GAN never saw in training), the shipped GAN weights and the built-in synthetic walk. Writes `OUT/avatar.glb`,
//! `OUT/preview.png` (a frame of the animated, textured avatar), `OUT/turntable.gif`, `OUT/summary.json`
//! (stage timings and counts), the views used (`OUT/front.png`, `OUT/back.png`, `OUT/texture.png`) and
//! `OUT/overview.png` (front, predicted back, atlas, three turntable frames).

use std::path::PathBuf;
use std::process::exit;
use std::time::Instant;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame};
use indicatif::{ProgressBar, ProgressStyle};
use manikin::animate::library::Action;
use manikin::io::openpose::Keypoints;
use manikin::pipeline::{AvatarBuilder, Motion};
use manikin::smplx::{LoadOptions, Model};

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn main() {
    let mut b = AvatarBuilder::default();
    let (mut out, mut expect) = (PathBuf::from("out"), None::<PathBuf>);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--front" => {
                let p = v();
                b.front = Some(
                    manikin::io::image::read_rgba8(&p).unwrap_or_else(|e| fail(&e.to_string())),
                )
            }
            "--mask" => {
                let p = v();
                b.mask = Some(
                    manikin::io::image::read_rgba8(&p).unwrap_or_else(|e| fail(&e.to_string())),
                )
            }
            "--keypoints" => {
                let p = v();
                let k = Keypoints::read(&p).unwrap_or_else(|e| fail(&e.to_string()));
                let Some(person) = k.people.into_iter().next() else {
                    fail(&format!("{p}: the file has keypoints for no person"))
                };
                b.keypoints = Some(person);
            }
            "--model" => {
                b.model = Some(
                    Model::read(v(), &LoadOptions::default())
                        .unwrap_or_else(|e| fail(&e.to_string())),
                )
            }
            "--motion" => {
                let m = v();
                b.motion = match Action::from_label(&m) {
                    Some(action) => Motion::Builtin(action),
                    None if m == "none" => Motion::Still,
                    None => Motion::Bvh(m.into()),
                }
            }
            "--out" => out = v().into(),
            "--expect" => expect = Some(v().into()),
            "--keep-hands" => b.hands = None,
            other => fail(&format!(
                "unknown argument {other} (see the example's header for usage)"
            )),
        }
    }
    if b.keypoints.is_some() && b.front.is_none() {
        fail("--keypoints needs --front (the image they were detected on)");
    }
    std::fs::create_dir_all(&out)
        .unwrap_or_else(|e| fail(&format!("cannot write to {}: {e}", out.display())));
    let bar = ProgressBar::new(9);
    bar.set_style(ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").expect("template"));
    bar.set_message("body");
    let t0 = Instant::now();
    let avatar = b
        .build(|s| {
            bar.inc(1);
            bar.suspend(|| println!("{:>8}  {:6.2} s  {}", s.name, s.seconds, s.detail));
        })
        .unwrap_or_else(|e| {
            bar.abandon();
            fail(&e.to_string())
        });
    let write_png = |name: &str, img: &manikin::io::RgbaImage| {
        manikin::io::image::write_png(out.join(name), img).unwrap_or_else(|e| fail(&e.to_string()))
    };
    avatar
        .write_glb(out.join("avatar.glb"))
        .unwrap_or_else(|e| fail(&e.to_string()));
    write_png("front.png", &avatar.front);
    write_png("back.png", &avatar.back);
    write_png("texture.png", &avatar.texture);
    bar.set_message("preview");
    let t = Instant::now();
    let d = avatar.clip.duration();
    write_png("preview.png", &avatar.render(0.4 * d, 0.5, 512));
    bar.inc(1);
    let preview_s = t.elapsed().as_secs_f64();
    bar.set_message("turntable");
    let t = Instant::now();
    let frames: Vec<image::RgbaImage> = (0..24)
        .map(|k| {
            let yaw = std::f32::consts::TAU * k as f32 / 24.0;
            flatten(&avatar.render(d * k as f64 / 24.0, yaw, 256))
        })
        .collect();
    // One picture of it all: front in, predicted back, the atlas, three turntable frames.
    let mut overview = image::RgbaImage::from_pixel(256 * 6, 256, image::Rgba([255; 4]));
    let small = |img: &manikin::io::RgbaImage| {
        flatten(&image::imageops::resize(
            img,
            256,
            256,
            image::imageops::FilterType::Triangle,
        ))
    };
    for (k, img) in [
        small(&avatar.front),
        small(&avatar.back),
        small(&avatar.texture),
        frames[3].clone(),
        frames[9].clone(),
        frames[15].clone(),
    ]
    .iter()
    .enumerate()
    {
        image::imageops::overlay(&mut overview, img, 256 * k as i64, 0);
    }
    write_png("overview.png", &overview);
    let turntable = frames
        .into_iter()
        .map(|f| Frame::from_parts(f, 0, 0, Delay::from_numer_denom_ms(1000 / 12, 1)));
    let mut gif = Vec::new();
    {
        let mut enc = GifEncoder::new_with_speed(&mut gif, 10);
        enc.set_repeat(Repeat::Infinite)
            .unwrap_or_else(|e| fail(&e.to_string()));
        enc.encode_frames(turntable)
            .unwrap_or_else(|e| fail(&e.to_string()));
    }
    manikin::io::write_atomic(out.join("turntable.gif"), &gif)
        .unwrap_or_else(|e| fail(&e.to_string()));
    bar.inc(1);
    bar.finish_and_clear();
    let turntable_s = t.elapsed().as_secs_f64();
    let s = &avatar.summary;
    let mut json = serde_json::to_value(s).expect("plain data");
    json["preview_seconds"] = preview_s.into();
    json["turntable_seconds"] = turntable_s.into();
    json["wall_seconds"] = t0.elapsed().as_secs_f64().into();
    manikin::io::write_atomic(
        out.join("summary.json"),
        serde_json::to_string_pretty(&json)
            .expect("json")
            .as_bytes(),
    )
    .unwrap_or_else(|e| fail(&e.to_string()));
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
        "pipeline {:.2} s, preview {:.2} s, turntable {:.2} s, total {:.2} s; wrote {}/avatar.glb, preview.png, turntable.gif, summary.json",
        s.total_seconds,
        preview_s,
        turntable_s,
        t0.elapsed().as_secs_f64(),
        out.display()
    );
    if let Some(path) = expect {
        let e = manikin::io::gltf::client_expectations(
            &avatar.gltf,
            &["pelvis", "left_wrist", "right_ankle", "head"],
            &[0.0, 0.3 * d as f32, 0.77 * d as f32],
        )
        .unwrap_or_else(|e| fail(&e.to_string()));
        manikin::io::write_atomic(&path, serde_json::to_string_pretty(&e).unwrap().as_bytes())
            .unwrap_or_else(|e| fail(&e.to_string()));
    }
}

/// Transparent pixels onto white (GIF has one-bit transparency).
fn flatten(img: &manikin::io::RgbaImage) -> image::RgbaImage {
    image::RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        let p = img.get_pixel(x, y).0;
        let a = f32::from(p[3]) / 255.0;
        let mix = |c: u8| (f32::from(c) * a + 255.0 * (1.0 - a)).round() as u8;
        image::Rgba([mix(p[0]), mix(p[1]), mix(p[2]), 255])
    })
}
