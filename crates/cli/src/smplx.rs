//! `manikin smplx`: bodies posed from a parameter file, for side-by-side checks against the reference package.

use std::path::PathBuf;

use anyhow::{anyhow, bail, Result};
use manikin::io::npz::{Array, Npz};
use manikin::smplx::{builtin, LoadOptions, Model, Params, Simd};

/// Pose SMPL-X bodies from a parameter file (`.npz`, the reference package's names).
///
/// The parameter file holds the reference package's names, batch first (`betas`, `expression`, `global_orient`,
/// `body_pose`, `jaw_pose`, `leye_pose`, `reye_pose`, `left_hand_pose`, `right_hand_pose`, `transl`); missing
/// keys are zeros. The output holds `vertices`, `joints`, `full_pose` and `v_shaped` (float32, batch first).
#[derive(clap::Args)]
pub struct Args {
    /// The parameter file (`.npz`).
    #[arg(long)]
    params: PathBuf,
    /// Where to write the posed bodies (`.npz`).
    #[arg(long)]
    out: PathBuf,
    /// An SMPL-X (or SMPL+H, SMPL) model file; default: the built-in synthetic body.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Shape coefficients used (as the reference package's `num_betas`).
    #[arg(long, default_value_t = LoadOptions::default().num_betas)]
    num_betas: usize,
    /// Expression coefficients used.
    #[arg(long, default_value_t = LoadOptions::default().num_expression)]
    num_expression: usize,
    /// Hand poses as this many PCA components (default: 6, as the reference package).
    #[arg(long)]
    pca: Option<usize>,
    /// Hand poses as axis-angles of every finger joint instead of PCA components.
    #[arg(long, conflicts_with = "pca")]
    no_pca: bool,
    /// Hand poses relative to the mean hand.
    #[arg(long)]
    flat_hand_mean: bool,
    /// The 17 face-contour keypoints too.
    #[arg(long)]
    face_contour: bool,
    /// Time this many forward passes of the whole batch; print the median and the best.
    #[arg(long, default_value_t = 1)]
    repeat: usize,
    /// The instruction set of the blends and skinning: auto (the widest this CPU runs), plain, avx2, avx512
    /// or neon.
    #[arg(long, default_value_t = Simd::Auto)]
    simd: Simd,
}

/// Rows of a batch-first parameter array, or `None` when the key is absent.
fn rows(npz: &Npz, key: &str, batch: usize) -> Result<Option<Vec<Vec<f32>>>> {
    let Some(a) = npz.get(key) else {
        return Ok(None);
    };
    if a.shape.first() != Some(&batch) {
        bail!(
            "{key}: batch {:?} differs from betas' {batch}",
            a.shape.first()
        );
    }
    let v = a.to_f32();
    Ok(Some(
        v.chunks(v.len() / batch.max(1))
            .map(<[f32]>::to_vec)
            .collect(),
    ))
}

pub fn run(args: Args) -> Result<()> {
    let options = LoadOptions {
        num_betas: args.num_betas,
        num_expression: args.num_expression,
        use_pca: !args.no_pca,
        num_pca_comps: args.pca.unwrap_or(LoadOptions::default().num_pca_comps),
        flat_hand_mean: args.flat_hand_mean,
        use_face_contour: args.face_contour,
        simd: args.simd,
        ..LoadOptions::default()
    };
    let repeat = args.repeat.max(1);
    let model = match &args.model {
        Some(p) => crate::output::reading(p, Model::read(p, &options))?,
        None => builtin::model(&options)?,
    };
    let p = crate::output::reading(&args.params, Npz::read(&args.params))?;
    let batch = ["betas", "global_orient", "body_pose", "transl"]
        .iter()
        .find_map(|k| p.get(k).and_then(|a| a.shape.first().copied()))
        .unwrap_or(1);
    let get = |key: &str| rows(&p, key, batch);
    let three = |v: &[f32]| -> Result<[f32; 3]> {
        v.try_into()
            .map_err(|_| anyhow!("a 3-vector parameter has {} values", v.len()))
    };
    let (betas, expr, go, body, jaw, le, re, lh, rh, tr) = (
        get("betas")?,
        get("expression")?,
        get("global_orient")?,
        get("body_pose")?,
        get("jaw_pose")?,
        get("leye_pose")?,
        get("reye_pose")?,
        get("left_hand_pose")?,
        get("right_hand_pose")?,
        get("transl")?,
    );
    let pick =
        |v: &Option<Vec<Vec<f32>>>, b: usize| v.as_ref().map(|r| r[b].clone()).unwrap_or_default();
    let pick3 = |v: &Option<Vec<Vec<f32>>>, b: usize| -> Result<[f32; 3]> {
        v.as_ref().map_or(Ok([0.0; 3]), |r| three(&r[b]))
    };
    let mut params = Vec::with_capacity(batch);
    for b in 0..batch {
        params.push(Params {
            betas: pick(&betas, b),
            expression: pick(&expr, b),
            global_orient: pick3(&go, b)?,
            body_pose: pick(&body, b),
            jaw_pose: pick3(&jaw, b)?,
            leye_pose: pick3(&le, b)?,
            reye_pose: pick3(&re, b)?,
            left_hand_pose: pick(&lh, b),
            right_hand_pose: pick(&rh, b),
            transl: pick3(&tr, b)?,
        });
    }
    let mut times = Vec::with_capacity(repeat);
    let mut outs = Vec::new();
    for _ in 0..repeat {
        // The previous result is freed before the clock starts (as the reference script does on its side).
        drop(std::mem::take(&mut outs));
        let t0 = std::time::Instant::now();
        outs = model.forward_batch(&params)?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let (nv, nk) = (model.num_vertices(), model.num_keypoints());
    let flat = |f: &dyn Fn(&manikin::smplx::Output) -> Vec<f32>| {
        outs.iter().flat_map(f).collect::<Vec<f32>>()
    };
    let mut o = Npz::default();
    let arr = |shape: &[usize], data: Vec<f32>| Array::f32(shape, data);
    o.insert(
        "vertices",
        arr(
            &[batch, nv, 3],
            flat(&|x| x.vertices.iter().flat_map(|v| v.to_array()).collect()),
        )?,
    );
    o.insert(
        "joints",
        arr(
            &[batch, nk, 3],
            flat(&|x| x.joints.iter().flat_map(|v| v.to_array()).collect()),
        )?,
    );
    o.insert(
        "full_pose",
        arr(
            &[batch, 3 * model.num_joints()],
            flat(&|x| x.full_pose.clone()),
        )?,
    );
    o.insert(
        "v_shaped",
        arr(
            &[batch, nv, 3],
            flat(&|x| x.v_shaped.iter().flat_map(|v| v.to_array()).collect()),
        )?,
    );
    crate::output::create_parent(&args.out)?;
    o.write(&args.out)?;
    println!(
        "{batch} bodies posed in {:.3} ms (median of {}, best {:.3} ms, {}), wrote {}",
        times[times.len() / 2],
        times.len(),
        times[0],
        model.simd(),
        args.out.display()
    );
    Ok(())
}
