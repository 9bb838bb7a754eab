//! The built-in body (synthetic, deterministic) as an SMPL-X model file that the reference Python package and
//! every SMPL-X tool read: `smplx.create("out/SMPLX_NEUTRAL.npz", model_type="smplx")`.
//!
//! ```text
//! cargo run --release --example make_body_model     # out/SMPLX_NEUTRAL.npz (also: manikin make-body)
//! ```

use manikin::smplx::builtin;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    std::fs::create_dir_all("out")?;
    let npz = builtin::npz();
    npz.write("out/SMPLX_NEUTRAL.npz")?;
    println!(
        "wrote out/SMPLX_NEUTRAL.npz: vertices {:?}, triangles {:?} (synthetic built-in body)",
        npz.arrays["v_template"].shape, npz.arrays["f"].shape
    );
    Ok(())
}
