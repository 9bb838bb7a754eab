//! Writes the **synthetic** front/back data set for the back-texture GAN: random plausible bodies of the
//! built-in model (shape, pose, expression), facing the camera, in procedural outfits (shirts, trousers,
//! dresses, patterns, chest prints on the front only, hair longer at the back, skin tones, shoes), rendered
//! orthographically front and back with the front mask.
//!
//! Layout: `OUT/{train,val,test}/{front,back,mask}/NAME.png`, split by garment so the test garments are never
//! seen in training. Also writes a preview grid (`out/texture_pairs.png`: fronts above, backs below).
//!
//! ```text
//! cargo run --release --example make_texture_dataset -- [--out out/texture_dataset] [--count 500] [--size 128]
//! ```

use std::path::PathBuf;
use std::process::exit;

use manikin::avatar::demo::synthetic_pair;
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::dataset::write_pair;

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

fn main() {
    let (mut out, mut count, mut size) = (PathBuf::from("out/texture_dataset"), 500u32, 128u32);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut v = || {
            args.next()
                .unwrap_or_else(|| fail(&format!("{a} needs a value")))
        };
        match a.as_str() {
            "--out" => out = v().into(),
            "--count" => {
                count = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--count needs a number"))
            }
            "--size" => {
                size = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--size needs a number"))
            }
            other => fail(&format!("unknown argument {other}")),
        }
    }
    let model = builtin::model(&LoadOptions::default()).unwrap_or_else(|e| fail(&e.to_string()));
    let preview_n = count.min(8);
    let mut preview = image::RgbaImage::new(size * preview_n, size * 2);
    let mut per_split = [0u32; 3];
    for i in 0..count {
        let p = synthetic_pair(&model, i, size).unwrap_or_else(|e| fail(&e.to_string()));
        per_split[p.split as usize] += 1;
        write_pair(&out, p.split, &p.name, &p.pair).unwrap_or_else(|e| fail(&e.to_string()));
        if i < preview_n {
            image::imageops::overlay(&mut preview, &p.pair.front, i64::from(i * size), 0);
            image::imageops::overlay(
                &mut preview,
                &p.pair.back,
                i64::from(i * size),
                i64::from(size),
            );
        }
    }
    std::fs::create_dir_all("out").unwrap_or_else(|e| fail(&e.to_string()));
    manikin::io::image::write_png("out/texture_pairs.png", &preview)
        .unwrap_or_else(|e| fail(&e.to_string()));
    println!(
        "wrote {count} synthetic pairs ({size}×{size}) to {}: {} train, {} val, {} test (unseen garments); preview out/texture_pairs.png",
        out.display(),
        per_split[0],
        per_split[1],
        per_split[2]
    );
}
