//! Retargets a BVH file onto the SMPL-X body and writes a skinned, animated GLB.
//!
//! Any of the supported naming conventions (CMU/MotionBuilder, Mixamo, CMU ASF, LAFAN-style, "Chest/Collar"
//! style, Rigify, Kinect) is detected from the joint names, or given with `--map`. Units and up axis are told
//! from the skeleton. Without `--bvh`, a walk from the built-in synthetic motion library is used (and written
//! to `out/walk.bvh`).
//!
//! ```text
//! cargo run --release --example retarget_bvh -- --bvh IN.bvh --out OUT.glb [--fps 30] [--smooth 1.0] \
//!     [--map MAP.json] [--model SMPLX_NEUTRAL.npz] [--flat-hands] [--expect OUT.json]
//! ```
//! Fingers the source does not drive get the model's relaxed hand (`--flat-hands`: flat).
//! `MAP.json` is `{"source joint": "smplx joint", …}`; `--smooth DEG` is the capture noise per axis to smooth
//! away (0 keeps every frame); `--expect` writes what a glTF client should find (for `tests/clients/check.mjs`).

use std::path::PathBuf;
use std::process::exit;

use manikin::animate::library::{self, Action, Variation};
use manikin::animate::{
    gltf_model, smooth, Clip, ExportOptions, Fit, JointMap, MotionCurves, Retarget, Skeleton,
};
use manikin::io::bvh::Bvh;
use manikin::io::gltf::{client_expectations, glb_bytes};
use manikin::smplx::{builtin, LoadOptions, Model};

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn main() {
    let (mut bvh, mut out, mut fps, mut smooth_deg, mut map, mut model, mut expect) = (
        None,
        PathBuf::from("out/retarget.glb"),
        None,
        0.0,
        None,
        None,
        None,
    );
    let mut flat_hands = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--bvh" => bvh = Some(PathBuf::from(v())),
            "--out" => out = v().into(),
            "--fps" => {
                fps = Some(
                    v().parse::<f64>()
                        .unwrap_or_else(|_| fail("--fps needs a number")),
                )
            }
            "--smooth" => {
                smooth_deg = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--smooth needs degrees"))
            }
            "--map" => map = Some(PathBuf::from(v())),
            "--model" => model = Some(PathBuf::from(v())),
            "--expect" => expect = Some(PathBuf::from(v())),
            "--flat-hands" => flat_hands = true,
            other => fail(&format!(
                "unknown argument {other} (see the example's header for usage)"
            )),
        }
    }
    let source_bvh = match &bvh {
        Some(p) => Bvh::read(p).unwrap_or_else(|e| fail(&e.to_string())),
        None => {
            let rec = library::record(
                Action::Walk,
                Variation {
                    subject: 1,
                    trial: 1,
                    noise_m: 0.0,
                },
            )
            .unwrap_or_else(|e| fail(&e.to_string()));
            let b = rec.to_bvh();
            std::fs::create_dir_all("out").unwrap_or_else(|e| fail(&e.to_string()));
            b.write("out/walk.bvh")
                .unwrap_or_else(|e| fail(&e.to_string()));
            println!("no --bvh: using the built-in synthetic walk (written to out/walk.bvh)");
            b
        }
    };
    let (skeleton, clip) = Clip::from_bvh(&source_bvh).unwrap_or_else(|e| fail(&e.to_string()));
    let body = match &model {
        Some(p) => Model::read(p, &LoadOptions::default()),
        None => builtin::model(&LoadOptions::default()),
    }
    .unwrap_or_else(|e| fail(&e.to_string()));
    let target = Skeleton::smplx(&body, &[]).unwrap_or_else(|e| fail(&e.to_string()));
    let joint_map = map.map(|p| {
        let text =
            std::fs::read_to_string(&p).unwrap_or_else(|e| fail(&format!("{}: {e}", p.display())));
        JointMap::from_json(&text, &skeleton).unwrap_or_else(|e| fail(&e.to_string()))
    });
    let mut retarget =
        Retarget::new(&skeleton, &target, joint_map).unwrap_or_else(|e| fail(&e.to_string()));
    if !flat_hands {
        retarget.set_undriven_pose(&Retarget::relaxed_hands(&body));
    }
    let unmapped_source: Vec<&str> = (0..skeleton.len())
        .filter(|s| !retarget.map.pairs.values().any(|v| v == s))
        .map(|s| skeleton.names[s].as_str())
        .collect();
    println!(
        "joint map: {} ({} SMPL-X joints driven; source units {:?}, leg scale {:.3})",
        retarget.map.convention,
        retarget.map.pairs.len(),
        retarget.units,
        retarget.scale
    );
    println!(
        "source joints not used: {}",
        if unmapped_source.is_empty() {
            "none".into()
        } else {
            unmapped_source.join(", ")
        }
    );
    let undriven = retarget.map.unmapped(&target);
    println!(
        "SMPL-X joints without a source joint ({}; links between mapped joints follow them, the others keep their rest pose, fingers {}): {}",
        undriven.len(),
        if flat_hands { "flat" } else { "relaxed" },
        undriven.join(", ")
    );
    let moved = retarget
        .apply(&skeleton, &clip)
        .unwrap_or_else(|e| fail(&e.to_string()));
    let q = retarget.quality(&skeleton, &clip, &moved);
    println!(
        "retargeted {} frames at {:.1} fps ({:.2} s): bones within {:.2}° of the source (mean {:.2}°), lowest foot {:+.3} m",
        moved.frames(),
        moved.fps,
        moved.duration(),
        q.max_bone_deg,
        q.mean_bone_deg,
        q.lowest_foot_m
    );
    let smoothed = if smooth_deg > 0.0 {
        smooth(&moved, smooth_deg).unwrap_or_else(|e| fail(&e.to_string()))
    } else {
        moved
    };
    let final_clip = match fps {
        Some(f) => MotionCurves::fit(&smoothed, Fit::Interpolate)
            .and_then(|c| c.resample(f, Some(smoothed.duration())))
            .unwrap_or_else(|e| fail(&e.to_string())),
        None => smoothed,
    };
    let glb = gltf_model(
        &body,
        Some(&final_clip),
        &ExportOptions {
            expressions: 10,
            name: "manikin body".into(),
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| fail(&e.to_string()));
    let bytes = glb_bytes(&glb).unwrap_or_else(|e| fail(&e.to_string()));
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(&format!("{}: {e}", dir.display())));
    }
    manikin::io::write_atomic(&out, &bytes).unwrap_or_else(|e| fail(&e.to_string()));
    println!(
        "wrote {} ({} frames at {} fps, {:.2} s, {:.1} MB)",
        out.display(),
        final_clip.frames(),
        final_clip.fps,
        final_clip.duration(),
        bytes.len() as f64 / 1e6
    );
    if let Some(path) = expect {
        let d = final_clip.duration() as f32;
        let e = client_expectations(
            &glb,
            &["pelvis", "left_wrist", "right_ankle", "head"],
            &[0.0, 0.3 * d, 0.77 * d, 0.95 * d],
        )
        .unwrap_or_else(|e| fail(&e.to_string()));
        manikin::io::write_atomic(&path, serde_json::to_string_pretty(&e).unwrap().as_bytes())
            .unwrap_or_else(|e| fail(&e.to_string()));
        println!("wrote {}", path.display());
    }
}
