//! The forward pass against golden outputs of the reference Python package (`scripts/reference/smplx_vectors.py`).
//!
//! The committed fixtures use a tiny random model in the SMPL-X layout; set `MANIKIN_SMPLX_FIXTURES` to a folder
//! with `SMPLX_NEUTRAL_small_synthetic.npz` and `vectors_small_*.npz` (same keys) to check those too.

use std::path::{Path, PathBuf};

use manikin_io::npz::Npz;
use manikin_smplx::{LoadOptions, Model, Params, Simd};

/// The accuracy the forward pass promises against the reference, in metres (f32 computation).
const TOLERANCE: f64 = 1e-5;

fn array(npz: &Npz, key: &str) -> Vec<f64> {
    npz.get(key)
        .unwrap_or_else(|| panic!("fixture lacks {key}"))
        .to_f64()
}

fn flag(npz: &Npz, key: &str, default: i64) -> i64 {
    npz.get(key).map_or(default, |a| a.to_i64().unwrap()[0])
}

/// Runs one vector file with one SIMD path; returns the largest vertex and joint differences.
fn check(model_path: &Path, vectors: &Path, simd: Simd) -> (f64, f64) {
    let v = Npz::read(vectors).unwrap();
    // The SMPL and SMPL+H cases use their own models.
    let name = vectors.file_name().unwrap().to_string_lossy().to_string();
    let own = ["smplh", "smpl"]
        .iter()
        .find(|k| name.starts_with(&format!("vectors_tiny_{k}")))
        .map(|k| vectors.with_file_name(format!("{}_NEUTRAL_tiny.npz", k.to_uppercase())));
    let model_path = own.as_deref().unwrap_or(model_path);
    let ids_key = if v.get("vertex_ids").is_some() {
        "vertex_ids"
    } else {
        "vertex_ids_values"
    };
    let options = LoadOptions {
        num_betas: flag(&v, "cfg_num_betas", 10) as usize,
        num_expression: flag(
            &v,
            "cfg_num_expression",
            flag(&v, "cfg_num_expression_coeffs", 10),
        ) as usize,
        use_pca: flag(&v, "cfg_use_pca", 1) != 0,
        num_pca_comps: flag(&v, "cfg_num_pca_comps", 6) as usize,
        flat_hand_mean: flag(&v, "cfg_flat_hand_mean", 0) != 0,
        use_face_contour: flag(&v, "cfg_use_face_contour", 0) != 0,
        vertex_joint_ids: Some(
            v.get(ids_key)
                .unwrap()
                .to_i64()
                .unwrap()
                .iter()
                .map(|&i| i as u32)
                .collect(),
        ),
        simd,
    };
    let model = Model::read(model_path, &options).unwrap();
    let f32s = |key: &str| -> Vec<f32> { array(&v, key).iter().map(|&x| x as f32).collect() };
    let batch = v.get("in_betas").unwrap().shape[0];
    // Inputs the case does not have (expression, jaw, eyes, hands of SMPL) are empty, i.e. zeros.
    let rows = |key: &str| -> Vec<Vec<f32>> {
        if v.get(key).is_none() {
            return vec![Vec::new(); batch];
        }
        let all = f32s(key);
        let n = all.len() / batch;
        all.chunks(n).map(<[f32]>::to_vec).collect()
    };
    let three = |x: &[f32]| {
        if x.is_empty() {
            [0.0; 3]
        } else {
            [x[0], x[1], x[2]]
        }
    };
    let (betas, expr, go, body, jaw, le, re, lh, rh, tr) = (
        rows("in_betas"),
        rows("in_expression"),
        rows("in_global_orient"),
        rows("in_body_pose"),
        rows("in_jaw_pose"),
        rows("in_leye_pose"),
        rows("in_reye_pose"),
        rows("in_left_hand_pose"),
        rows("in_right_hand_pose"),
        rows("in_transl"),
    );
    let params: Vec<Params> = (0..batch)
        .map(|b| Params {
            betas: betas[b].clone(),
            expression: expr[b].clone(),
            global_orient: three(&go[b]),
            body_pose: body[b].clone(),
            jaw_pose: three(&jaw[b]),
            leye_pose: three(&le[b]),
            reye_pose: three(&re[b]),
            left_hand_pose: lh[b].clone(),
            right_hand_pose: rh[b].clone(),
            transl: three(&tr[b]),
        })
        .collect();
    let batched = model.forward_batch(&params).unwrap();
    let (want_v, want_j) = (array(&v, "out_vertices"), array(&v, "out_joints"));
    // SMPL and SMPL+H outputs of the package have no v_shaped.
    let (want_p, want_s) = (
        array(&v, "out_full_pose"),
        v.get("out_v_shaped").map(|a| a.to_f64()),
    );
    let (mut dv, mut dj) = (0.0f64, 0.0f64);
    for (b, out) in batched.iter().enumerate() {
        // One body at a time takes the matrix-vector path: it must agree with the batch.
        let single = model.forward(&params[b]).unwrap();
        let nv = out.vertices.len();
        let nk = out.joints.len();
        assert_eq!(
            nk * batch * 3,
            want_j.len(),
            "{}: keypoint count",
            vectors.display()
        );
        for (i, (p, q)) in out.vertices.iter().zip(&single.vertices).enumerate() {
            for c in 0..3 {
                dv = dv.max((f64::from(p[c]) - want_v[(b * nv + i) * 3 + c]).abs());
                assert!((p[c] - q[c]).abs() < 1e-5, "batch vs single");
            }
        }
        for (i, p) in out.joints.iter().enumerate() {
            for c in 0..3 {
                dj = dj.max((f64::from(p[c]) - want_j[(b * nk + i) * 3 + c]).abs());
            }
        }
        let np = out.full_pose.len();
        for (i, &x) in out.full_pose.iter().enumerate() {
            assert!(
                (f64::from(x) - want_p[b * np + i]).abs() < 1e-6,
                "full_pose[{i}]"
            );
        }
        if let Some(want_s) = &want_s {
            for (i, p) in out.v_shaped.iter().enumerate() {
                for c in 0..3 {
                    assert!(
                        (f64::from(p[c]) - want_s[(b * nv + i) * 3 + c]).abs() < TOLERANCE,
                        "v_shaped"
                    );
                }
            }
        }
    }
    (dv, dj)
}

fn run_dir(dir: &Path, model: &str, prefix: &str) -> usize {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with(prefix))
        .collect();
    cases.sort();
    // Every instruction set this CPU runs computes the same bodies.
    for simd in Simd::available() {
        for case in &cases {
            let (dv, dj) = check(&dir.join(model), case, simd);
            println!(
                "{} ({simd}): max |Δ| vertices {dv:.2e}, joints {dj:.2e}",
                case.file_name().unwrap().to_string_lossy()
            );
            assert!(
                dv <= TOLERANCE && dj <= TOLERANCE,
                "{} ({simd}): {dv:e} {dj:e}",
                case.display()
            );
        }
    }
    cases.len()
}

#[test]
fn matches_the_reference_package_on_the_tiny_model() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    assert_eq!(run_dir(&dir, "SMPLX_NEUTRAL_tiny.npz", "vectors_tiny_"), 8);
}

#[test]
fn matches_the_reference_package_on_external_fixtures() {
    let Ok(dir) = std::env::var("MANIKIN_SMPLX_FIXTURES") else {
        eprintln!("MANIKIN_SMPLX_FIXTURES not set: external fixtures not checked");
        return;
    };
    assert!(
        run_dir(
            Path::new(&dir),
            "SMPLX_NEUTRAL_small_synthetic.npz",
            "vectors_small_"
        ) > 0
    );
}
