//! Motion capture onto the SMPL-X body: read a BVH, retarget it (the naming convention is detected), smooth it
//! with B-splines and write a skinned, animated GLB.
//!
//! ```text
//! cargo run --release --example retarget_bvh              # the built-in synthetic walk
//! cargo run --release --example retarget_bvh -- walk.bvh  # a file of yours
//! ```
//! The `manikin retarget` command (`crates/cli`) adds joint maps, resampling and a report of what was mapped.

use manikin::animate::library::{self, Action, Variation};
use manikin::animate::{gltf_model, smooth, Clip, ExportOptions, Retarget, Skeleton};
use manikin::io::bvh::Bvh;
use manikin::smplx::{builtin, LoadOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let bvh = match std::env::args().nth(1) {
        Some(path) => Bvh::read(path)?,
        None => library::record(Action::Walk, Variation::default())?.to_bvh(),
    };
    let (source, motion) = Clip::from_bvh(&bvh)?;
    let body = builtin::model(&LoadOptions::default())?;
    let target = Skeleton::smplx(&body, &[])?;
    let retarget = Retarget::with_motion(&source, &motion, &target, None)?;
    let moved = smooth(&retarget.apply(&source, &motion)?, 1.0)?;
    let q = retarget.quality(&source, &motion, &moved);
    println!(
        "{} convention, {} frames: bones within {:.1}° of the source, lowest foot {:+.3} m",
        retarget.map.convention,
        moved.frames(),
        q.max_bone_deg,
        q.lowest_foot_m
    );
    let doc = gltf_model(&body, &[], 10, Some(&moved), &ExportOptions::default())?;
    std::fs::create_dir_all("out")?;
    manikin::io::gltf::write_glb("out/retarget.glb", &doc)?;
    println!("wrote out/retarget.glb");
    Ok(())
}
