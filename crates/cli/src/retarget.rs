//! `manikin retarget`: BVH motion capture onto the SMPL-X body, as an animated GLB.

use std::path::PathBuf;

use anyhow::{Context, Result};
use manikin::animate::library::{self, Action, Variation};
use manikin::animate::{
    gltf_model, smooth, Clip, CurveFit, ExportOptions, JointMap, MotionCurves, Retarget, Skeleton,
};
use manikin::io::bvh::Bvh;
use manikin::io::gltf::{client_expectations, glb_bytes};
use manikin::smplx::{builtin, LoadOptions, Model};

/// BVH motion capture (any common convention) → the SMPL-X body animated, as GLB.
///
/// The naming convention (CMU/MotionBuilder, Mixamo, CMU ASF, LAFAN-style, "Chest/Collar", Rigify, Kinect) is
/// detected from the joint names, or given with `--map`; units and up axis are told from the skeleton. Fingers
/// the source does not drive get the model's relaxed hand (`--flat-hands`: flat). Without `--bvh`, the walk of
/// the built-in synthetic motion library is used (and written beside the output as `walk.bvh`).
#[derive(clap::Args)]
pub struct Args {
    /// The BVH file; default: the built-in synthetic walk.
    #[arg(long)]
    bvh: Option<PathBuf>,
    /// The GLB to write.
    #[arg(long, default_value = "out/retarget.glb")]
    out: PathBuf,
    /// Resample to this many frames per second (default: the source's frames).
    #[arg(long)]
    fps: Option<f64>,
    /// Capture noise to smooth away, degrees per axis (0 keeps every frame).
    #[arg(long, default_value_t = 0.0)]
    smooth: f64,
    /// A joint map `{"source joint": "smplx joint", …}` instead of the detected convention.
    #[arg(long)]
    map: Option<PathBuf>,
    /// An SMPL-X model file; default: the built-in synthetic body.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Leave undriven fingers flat instead of relaxed.
    #[arg(long)]
    flat_hands: bool,
    /// Also write what a glTF client should find in the GLB (for `tests/clients/check.mjs`).
    #[arg(long)]
    expect: Option<PathBuf>,
    /// Keep the body model's frame (SMPL-X: feet at y ≈ −1.2 m) instead of standing on y = 0 facing +Z.
    #[arg(long)]
    model_frame: bool,
    /// Remove the root's travel on the ground plane (the clip plays in place).
    #[arg(long)]
    in_place: bool,
    /// Print the report as JSON on standard output (instead of the report lines).
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> Result<()> {
    let Args {
        bvh,
        out,
        fps,
        smooth: smooth_deg,
        map,
        model,
        flat_hands,
        expect,
        model_frame,
        in_place,
        json,
    } = args;
    // Report lines go to standard output unless the report is printed as JSON at the end.
    macro_rules! say {
        ($($arg:tt)*) => {
            if !json {
                println!($($arg)*);
            }
        };
    }
    let source_bvh = match &bvh {
        Some(p) => crate::output::reading(p, Bvh::read(p))?,
        None => {
            let rec = library::record(Action::Walk, Variation::default())?;
            let b = rec.to_bvh();
            let walk = out.with_file_name("walk.bvh");
            crate::output::create_parent(&walk)?;
            b.write(&walk)?;
            say!(
                "no --bvh: using the built-in synthetic walk (written to {})",
                walk.display()
            );
            b
        }
    };
    let (skeleton, clip) = Clip::from_bvh(&source_bvh)?;
    let body = match &model {
        Some(p) => crate::output::reading(p, Model::read(p, &LoadOptions::default())),
        None => Ok(builtin::model(&LoadOptions::default())?),
    }?;
    let target = Skeleton::smplx(&body, &[])?;
    let joint_map = match &map {
        Some(p) => {
            let text = std::fs::read_to_string(p).with_context(|| p.display().to_string())?;
            Some(crate::output::reading(
                p,
                JointMap::from_json(&text, &skeleton),
            )?)
        }
        None => None,
    };
    let mut retarget = Retarget::with_motion(&skeleton, &clip, &target, joint_map)?;
    if !flat_hands {
        retarget.set_undriven_pose(&Retarget::relaxed_hands(&body));
    }
    let unmapped_source: Vec<&str> = (0..skeleton.len())
        .filter(|s| !retarget.map.pairs.values().any(|v| v == s))
        .map(|s| skeleton.names[s].as_str())
        .collect();
    say!(
        "joint map: {} ({} SMPL-X joints driven; source units {:?} and up axis from {}, leg scale {:.3})",
        retarget.map.convention,
        retarget.map.pairs.len(),
        retarget.units,
        retarget.up_from,
        retarget.scale
    );
    say!(
        "source joints not used: {}",
        if unmapped_source.is_empty() {
            "none".into()
        } else {
            unmapped_source.join(", ")
        }
    );
    let undriven = retarget.map.unmapped(&target);
    say!(
        "SMPL-X joints without a source joint ({}; links between mapped joints follow them, the others keep their rest pose, fingers {}): {}",
        undriven.len(),
        if flat_hands { "flat" } else { "relaxed" },
        undriven.join(", ")
    );
    let moved = retarget.apply(&skeleton, &clip)?;
    let q = retarget.quality(&skeleton, &clip, &moved);
    say!(
        "retargeted {} frames at {:.1} fps ({:.2} s): limbs within {:.2}° of the source on average ({:.2}° at the 95th percentile), all bones within {:.2}° (mean {:.2}°, 95th percentile {:.2}°{}), spine {:.2}° (max {:.2}°), lowest foot {:+.3} m",
        moved.frames(),
        moved.fps,
        moved.duration(),
        q.mean_limb_deg,
        q.p95_limb_deg,
        q.max_bone_deg,
        q.mean_bone_deg,
        q.p95_bone_deg,
        q.worst_bone
            .as_ref()
            .map_or(String::new(), |(n, d)| format!("; furthest: {n}, {d:.2}° on average")),
        q.mean_spine_deg,
        q.max_spine_deg,
        q.lowest_foot_m
    );
    let smoothed = if smooth_deg > 0.0 {
        smooth(&moved, smooth_deg)?
    } else {
        moved
    };
    let final_clip = match fps {
        Some(f) => MotionCurves::fit(&smoothed, CurveFit::Interpolate)
            .and_then(|c| c.resample(f, Some(smoothed.duration())))?,
        None => smoothed,
    };
    let glb = gltf_model(
        &body,
        &[],
        10,
        Some(&final_clip),
        &ExportOptions {
            name: "manikin body".into(),
            frame: crate::avatar::frame_of(model_frame),
            root_motion: crate::avatar::root_motion_of(in_place),
            ..Default::default()
        },
    )?;
    let bytes = glb_bytes(&glb)?;
    crate::output::create_parent(&out)?;
    manikin::io::write_atomic(&out, &bytes)?;
    say!(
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
        )?;
        let mut e = e;
        e["ground"] = (!model_frame).into();
        crate::output::write_json(&path, &e)?;
        say!("wrote {}", path.display());
    }
    if json {
        let report = serde_json::json!({
            "convention": retarget.map.convention.to_string(),
            "driven_joints": retarget.map.pairs.len(),
            "undriven_joints": undriven,
            "unused_source_joints": unmapped_source,
            "source_units": format!("{:?}", retarget.units),
            "up_from": retarget.up_from.to_string(),
            "leg_scale": retarget.scale,
            "frames": final_clip.frames(),
            "fps": final_clip.fps,
            "duration_s": final_clip.duration(),
            "max_bone_deg": q.max_bone_deg,
            "mean_bone_deg": q.mean_bone_deg,
            "p95_bone_deg": q.p95_bone_deg,
            "mean_limb_deg": q.mean_limb_deg,
            "p95_limb_deg": q.p95_limb_deg,
            "worst_bone": q.worst_bone.as_ref().map(|(n, d)| serde_json::json!({"joint": n, "mean_deg": d})),
            "mean_spine_deg": q.mean_spine_deg,
            "max_spine_deg": q.max_spine_deg,
            "lowest_foot_m": q.lowest_foot_m,
            "glb": out,
            "glb_bytes": bytes.len(),
        });
        println!("{}", serde_json::to_string_pretty(&report)?);
    }
    Ok(())
}
