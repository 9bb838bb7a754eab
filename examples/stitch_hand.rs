//! Cuts both hands off the built-in body at the wrists, replaces them by finer ones (Loop subdivision of the
//! body's own hands, or `--hand hand.obj` for a user's left hand, mirrored for the right) and joins each to its
//! forearm with the B-spline stitch. Prints the seams' numbers, checks the result is watertight and writes
//! `out/stitched_body.obj` and a close-up `out/stitch_hand.png` (left: before, right: after, seam in red).
//!
//! ```text
//! cargo run --release --example stitch_hand -- [--levels 1] [--rings 6] [--hand hand.obj]
//! ```

use std::process::exit;

use glam::Vec3;
use manikin::avatar::{replace_hands, BodyMesh, HandOptions, HandSource};
use manikin::io::obj;
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::render::{render, Frame, Shading, View};

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn main() {
    let mut options = HandOptions::default();
    let mut args = std::env::args().skip(1);
    let mut hand_file = None;
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--levels" => {
                options.source = HandSource::Refined(
                    v().parse()
                        .unwrap_or_else(|_| fail("--levels needs a number")),
                )
            }
            "--rings" => {
                options.stitch.rings = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--rings needs a number"))
            }
            "--hand" => hand_file = Some(v()),
            other => fail(&format!("unknown argument {other}")),
        }
    }
    let model = builtin::model(&LoadOptions::default()).unwrap_or_else(|e| fail(&e.to_string()));
    let body = BodyMesh::of_model(&model, &[], 0).unwrap_or_else(|e| fail(&e.to_string()));
    if let Some(path) = hand_file {
        let mesh = obj::read_obj(&path).unwrap_or_else(|e| fail(&e.to_string()));
        let part = |flip: f32| manikin::io::Mesh {
            positions: mesh
                .positions
                .iter()
                .map(|p| [p[0] * flip, p[1], p[2]])
                .collect(),
            // Mirroring turns the orientation over: swap two corners back.
            triangles: mesh
                .triangles
                .iter()
                .map(|t| if flip < 0.0 { [t[0], t[2], t[1]] } else { *t })
                .collect(),
            ..Default::default()
        };
        options.source = HandSource::Meshes {
            left: part(1.0),
            right: part(-1.0),
        };
    }
    let out = replace_hands(&body, &model, &options).unwrap_or_else(|e| fail(&e.to_string()));
    for s in &out.seams {
        println!(
            "{:>5} hand: forearm loop {} vertices, hand loop {}, bridge {} new vertices; largest bend across the bridge {:.1}° (the forearm's own facets: {:.1}°)",
            s.side.name(),
            s.loop_vertices[0],
            s.loop_vertices[1],
            s.bridge_vertices.len(),
            s.bridge_dihedral.to_degrees(),
            s.forearm_dihedral.to_degrees()
        );
    }
    println!(
        "{} → {} vertices, {} → {} triangles, watertight: {}",
        body.positions.len(),
        out.mesh.positions.len(),
        body.triangles.len(),
        out.mesh.triangles.len(),
        out.watertight
    );
    std::fs::create_dir_all("out").unwrap_or_else(|e| fail(&e.to_string()));
    let mesh = manikin::io::Mesh {
        positions: out.mesh.positions.clone(),
        normals: None,
        uvs: None,
        triangles: out.mesh.triangles.clone(),
    };
    obj::write_obj("out/stitched_body.obj", &mesh).unwrap_or_else(|e| fail(&e.to_string()));
    // Close-up of the left wrist, before and after, the new (bridge and hand) triangles tinted.
    let wrist = Vec3::new(0.70, 0.09, 0.0);
    let view = |positions: &[[f32; 3]], tris: &[[u32; 3]], seam: &dyn Fn(u32) -> bool| {
        let p: Vec<Vec3> = positions.iter().map(|&q| Vec3::from(q)).collect();
        let near: Vec<Vec3> = p
            .iter()
            .copied()
            .filter(|q| q.distance(wrist) < 0.16)
            .collect();
        let frame = Frame::fit(&near, 400, 0.05);
        render(&p, tris, &frame, View::Front, Shading::Lit, &|t, _| {
            if tris[t as usize].iter().any(|&v| seam(v)) {
                Vec3::new(0.9, 0.35, 0.3)
            } else {
                Vec3::splat(0.8)
            }
        })
        .image
    };
    let before = view(&body.positions, &body.triangles, &|_| false);
    let after = view(&out.mesh.positions, &out.mesh.triangles, &|v| {
        out.seams
            .iter()
            .any(|s| s.bridge_vertices.contains(&(v as usize)))
    });
    let mut pic = manikin::io::RgbaImage::new(800, 400);
    image::imageops::overlay(&mut pic, &before, 0, 0);
    image::imageops::overlay(&mut pic, &after, 400, 0);
    manikin::io::image::write_png("out/stitch_hand.png", &pic)
        .unwrap_or_else(|e| fail(&e.to_string()));
    println!("wrote out/stitched_body.obj and out/stitch_hand.png");
}
