//! Poses bodies from a parameter file, for side-by-side checks against the reference Python package.
//!
//! The parameter file holds the reference's names, batch first (`betas`, `expression`, `global_orient`,
//! `body_pose`, `jaw_pose`, `leye_pose`, `reye_pose`, `left_hand_pose`, `right_hand_pose`, `transl`); missing keys
//! are zeros. The output holds `vertices`, `joints`, `full_pose` and `v_shaped` (float32, batch first).
//!
//! ```text
//! cargo run --release --example smplx_forward -- --params P.npz --out O.npz            # built-in body
//! cargo run --release --example smplx_forward -- --model SMPLX_NEUTRAL.npz --params P.npz --out O.npz \
//!     [--num-betas N] [--num-expression N] [--pca N | --no-pca] [--flat-hand-mean] [--face-contour]
//!     [--repeat N]      # time N forward passes of the whole batch, print median and best
//! ```

use std::path::PathBuf;
use std::process::exit;

use manikin::io::npz::{Array, Npz};
use manikin::smplx::{builtin, LoadOptions, Model, Params};

struct Args {
    model: Option<PathBuf>,
    params: PathBuf,
    out: PathBuf,
    options: LoadOptions,
    repeat: usize,
}

fn usage(msg: &str) -> ! {
    eprintln!("error: {msg}");
    eprintln!(
        "usage: smplx_forward [--model M.npz] --params P.npz --out O.npz [--num-betas N] [--num-expression N] \
         [--pca N | --no-pca] [--flat-hand-mean] [--face-contour] [--repeat N]"
    );
    exit(2)
}

fn parse() -> Args {
    let (mut model, mut params, mut out, mut repeat) = (None, None, None, 1);
    let mut options = LoadOptions::default();
    let mut args = std::env::args().skip(1);
    let number = |v: Option<String>, name: &str| -> usize {
        v.and_then(|s| s.parse().ok())
            .unwrap_or_else(|| usage(&format!("{name} needs a number")))
    };
    while let Some(a) = args.next() {
        match a.as_str() {
            "--model" => model = args.next().map(PathBuf::from),
            "--params" => params = args.next().map(PathBuf::from),
            "--out" => out = args.next().map(PathBuf::from),
            "--num-betas" => options.num_betas = number(args.next(), "--num-betas"),
            "--num-expression" => options.num_expression = number(args.next(), "--num-expression"),
            "--pca" => {
                options.use_pca = true;
                options.num_pca_comps = number(args.next(), "--pca");
            }
            "--no-pca" => options.use_pca = false,
            "--flat-hand-mean" => options.flat_hand_mean = true,
            "--face-contour" => options.use_face_contour = true,
            "--repeat" => repeat = number(args.next(), "--repeat").max(1),
            other => usage(&format!("unknown argument {other}")),
        }
    }
    Args {
        model,
        params: params.unwrap_or_else(|| usage("--params is required")),
        out: out.unwrap_or_else(|| usage("--out is required")),
        options,
        repeat,
    }
}

/// Rows of a batch-first parameter array, or `None` when the key is absent.
fn rows(npz: &Npz, key: &str, batch: usize) -> Result<Option<Vec<Vec<f32>>>, String> {
    let Some(a) = npz.get(key) else {
        return Ok(None);
    };
    if a.shape.first() != Some(&batch) {
        return Err(format!(
            "{key}: batch {:?} differs from betas' {batch}",
            a.shape.first()
        ));
    }
    let v = a.to_f32();
    Ok(Some(
        v.chunks(v.len() / batch.max(1))
            .map(<[f32]>::to_vec)
            .collect(),
    ))
}

fn run(args: &Args) -> Result<(), String> {
    let model = match &args.model {
        Some(p) => Model::read(p, &args.options),
        None => builtin::model(&args.options),
    }
    .map_err(|e| e.to_string())?;
    let p = Npz::read(&args.params).map_err(|e| e.to_string())?;
    let batch = ["betas", "global_orient", "body_pose", "transl"]
        .iter()
        .find_map(|k| p.get(k).and_then(|a| a.shape.first().copied()))
        .unwrap_or(1);
    let get = |key: &str| rows(&p, key, batch);
    let three = |v: &[f32]| -> Result<[f32; 3], String> {
        v.try_into()
            .map_err(|_| format!("a 3-vector parameter has {} values", v.len()))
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
    let pick3 = |v: &Option<Vec<Vec<f32>>>, b: usize| -> Result<[f32; 3], String> {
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
    let mut times = Vec::with_capacity(args.repeat);
    let mut outs = Vec::new();
    for _ in 0..args.repeat {
        // The previous result is freed before the clock starts (as the reference script does on its side).
        drop(std::mem::take(&mut outs));
        let t0 = std::time::Instant::now();
        outs = model.forward_batch(&params).map_err(|e| e.to_string())?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let (nv, nk) = (model.num_vertices(), model.num_keypoints());
    let flat = |f: &dyn Fn(&manikin::smplx::Output) -> Vec<f32>| {
        outs.iter().flat_map(f).collect::<Vec<f32>>()
    };
    let mut o = Npz::default();
    let arr = |shape: &[usize], data: Vec<f32>| Array::f32(shape, data).map_err(|e| e.to_string());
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
    o.write(&args.out).map_err(|e| e.to_string())?;
    println!(
        "{batch} bodies posed in {:.3} ms (median of {}, best {:.3} ms), wrote {}",
        times[times.len() / 2],
        times.len(),
        times[0],
        args.out.display()
    );
    Ok(())
}

fn main() {
    let args = parse();
    if let Err(e) = run(&args) {
        eprintln!("error: {e}");
        exit(1);
    }
}
