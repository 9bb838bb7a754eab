//! Writes GLB test models and what real clients must find in them, for `tests/clients/check.mjs`:
//! a small bending bar (three bones, a morph target, a texture, LINEAR/STEP/CUBICSPLINE channels) and a
//! SMPL-X-sized stress model (55 joints, 10,475 vertices, 20 morph targets, 1,000 frames). Both are synthetic.
//!
//! ```text
//! cargo run --release -p manikin-io --example client_models -- out/clients
//! node tests/clients/check.mjs out/clients/bar.glb out/clients/bar.json out/clients/stress.glb out/clients/stress.json
//! node tests/clients/check.mjs --validate out/clients/bar.gltf out/clients/stress.gltf
//! ```

use std::path::PathBuf;

use manikin_io::gltf::{glb_bytes, write_gltf};
use manikin_io::write_atomic;

mod models;
use models::{bar, stress};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir: PathBuf = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/clients".into())
        .into();
    for (name, model, bones) in [
        ("bar", bar(), ["mid", "tip"]),
        ("stress", stress(), ["j27", "j54"]),
    ] {
        let bytes = glb_bytes(&model)?;
        write_atomic(dir.join(format!("{name}.glb")), &bytes)?;
        let times = [0.0, 0.37, 0.5, 1.25, model.animations[0].duration() * 0.9];
        let expected = manikin_io::gltf::client_expectations(&model, &bones, &times)?;
        write_atomic(
            dir.join(format!("{name}.json")),
            serde_json::to_string_pretty(&expected)?.as_bytes(),
        )?;
        println!(
            "wrote {} ({} bytes) and its expectations",
            dir.join(format!("{name}.glb")).display(),
            bytes.len()
        );
        // The same model as .gltf JSON with .bin and .png beside it.
        write_gltf(dir.join(format!("{name}.gltf")), &model)?;
    }
    Ok(())
}
