//! `manikin make-body`: the built-in synthetic body as an SMPL-X `.npz` model file.

use std::path::PathBuf;

use anyhow::Result;
use manikin::smplx::builtin;

/// Writes the built-in body (synthetic, deterministic) as an SMPL-X model file that the reference Python
/// package and every SMPL-X tool read: `smplx.create("out/SMPLX_NEUTRAL.npz", model_type="smplx")`.
#[derive(clap::Args)]
pub struct Args {
    /// Where to write the model.
    #[arg(long, default_value = "out/SMPLX_NEUTRAL.npz")]
    out: PathBuf,
}

pub fn run(args: Args) -> Result<()> {
    let npz = builtin::npz();
    crate::output::create_parent(&args.out)?;
    npz.write(&args.out)?;
    let v = &npz.arrays["v_template"].shape;
    let f = &npz.arrays["f"].shape;
    println!(
        "wrote {} (synthetic built-in body: {} vertices, {} triangles, 55 joints, 300 shape + 100 expression directions)",
        args.out.display(),
        v[0],
        f[0]
    );
    Ok(())
}
