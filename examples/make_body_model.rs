//! Writes the built-in body (synthetic, deterministic) as an SMPL-X model file that the reference Python package
//! and every SMPL-X tool read: `smplx.create("out/SMPLX_NEUTRAL.npz", model_type="smplx")`.
//!
//! ```text
//! cargo run --release --example make_body_model                       # out/SMPLX_NEUTRAL.npz
//! cargo run --release --example make_body_model -- --out body/SMPLX_NEUTRAL.npz
//! ```

use std::path::PathBuf;

use manikin::smplx::builtin;

fn main() {
    let mut out = PathBuf::from("out/SMPLX_NEUTRAL.npz");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match (a.as_str(), args.next()) {
            ("--out", Some(p)) => out = p.into(),
            _ => {
                eprintln!("usage: make_body_model [--out FILE.npz]");
                std::process::exit(2);
            }
        }
    }
    let npz = builtin::npz();
    if let Err(e) = npz.write(&out) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    let v = &npz.arrays["v_template"].shape;
    let f = &npz.arrays["f"].shape;
    println!(
        "wrote {} (synthetic built-in body: {} vertices, {} triangles, 55 joints, 300 shape + 100 expression directions)",
        out.display(),
        v[0],
        f[0]
    );
}
