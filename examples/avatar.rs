//! The whole pipeline in a few calls: a front image → a stitched, textured, rigged, animated GLB.
//!
//! ```text
//! cargo run --release --example avatar            # synthetic demo → out/avatar.glb, out/avatar_preview.png
//! cargo run --release --example avatar -- me.jpg  # your photo, any size: the person is found in it
//! ```
//! The `manikin avatar` command (`crates/cli`) does the same with every option, pictures and a summary.

use manikin::prelude::*;

fn main() -> manikin::Result<()> {
    let mut builder = AvatarBuilder::default(); // built-in body, shipped GAN weights, built-in walk
    if let Some(photo) = std::env::args().nth(1) {
        // The person, their mask and keypoints are found in the photo; `builder.mask` and
        // `builder.keypoints` override them, `builder.person` picks another person.
        builder.front = Some(manikin::io::image::read_rgba8(photo)?);
    }
    let avatar = builder.build(|stage| {
        println!(
            "{:>8} {:6.2} s  {}",
            stage.name, stage.seconds, stage.detail
        )
    })?;
    avatar.write_glb("out/avatar.glb")?;
    let halfway = 0.5 * avatar.clip.duration();
    manikin::io::image::write_png("out/avatar_preview.png", &avatar.render(halfway, 0.5, 512))?;
    let s = &avatar.summary;
    println!(
        "{} vertices, watertight {}, {} frames; wrote out/avatar.glb and out/avatar_preview.png{}",
        s.vertices,
        s.watertight,
        s.frames,
        if s.synthetic_input {
            " (synthetic demo input)"
        } else {
            ""
        }
    );
    Ok(())
}
