//! Properties of the forward pass on the built-in body, and typed errors for bad input.

use std::sync::OnceLock;

use glam::{DMat3, Vec3};
use manikin_io::npz::{Array, Npz};
use manikin_smplx::{builtin, rotation, Error, LoadOptions, Model, Params};
use proptest::prelude::*;

fn flat() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        builtin::model(&LoadOptions {
            flat_hand_mean: true,
            ..Default::default()
        })
        .unwrap()
    })
}

#[test]
fn zero_parameters_give_the_template() {
    let m = flat();
    let out = m.forward(&Params::default()).unwrap();
    for (p, q) in out.vertices.iter().zip(m.template()) {
        assert!(p.distance(q) < 1e-6);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn a_global_rotation_turns_the_body_rigidly(r in prop::array::uniform3(-2.0f32..2.0), pose in prop::collection::vec(-0.5f32..0.5, 63)) {
        let m = flat();
        let base = m.forward(&Params { body_pose: pose.clone(), ..Default::default() }).unwrap();
        let turned = m.forward(&Params { body_pose: pose, global_orient: r, ..Default::default() }).unwrap();
        let rot = rotation::rodrigues(r.map(f64::from)).as_mat3();
        let pelvis = base.joints[0];
        for (a, b) in base.vertices.iter().zip(&turned.vertices) {
            prop_assert!((rot * (*a - pelvis) + pelvis).distance(*b) < 2e-5);
        }
    }

    #[test]
    fn rotation_matrices_and_axis_angle_agree(pose in prop::collection::vec(-1.0f32..1.0, 63), betas in prop::collection::vec(-2.0f32..2.0, 10)) {
        let m = flat();
        let params = Params { body_pose: pose, betas: betas.clone(), ..Default::default() };
        let a = m.forward(&params).unwrap();
        let full = m.full_pose(&params).unwrap();
        let rotations = full.chunks(3).map(|r| rotation::rodrigues([r[0], r[1], r[2]]).as_mat3()).collect();
        let b = m.forward_rotations(&manikin_smplx::RotationParams { betas, rotations, ..Default::default() }).unwrap();
        for (p, q) in a.vertices.iter().zip(&b.vertices) {
            prop_assert!(p.distance(*q) < 1e-5);
        }
    }
}

#[test]
fn a_batch_of_several_blocks_equals_one_body_at_a_time() {
    // 70 bodies: a full block of 64 and a partial one, through the tiled kernel; one body at a time takes the
    // streaming kernel. With and without pose correctives (the blend then stops before their columns).
    let mut m = flat().clone();
    let params: Vec<Params> = (0..70).map(|s| builtin::sample_params(&m, s)).collect();
    for correctives in [true, false] {
        m.set_pose_correctives(correctives);
        let batch = m.forward_batch(&params).unwrap();
        assert_eq!(batch.len(), params.len());
        for i in [0, 7, 63, 64, 69] {
            let one = m.forward(&params[i]).unwrap();
            let most = |a: &[Vec3], b: &[Vec3]| {
                a.iter()
                    .zip(b)
                    .map(|(p, q)| p.distance(*q))
                    .fold(0.0f32, f32::max)
            };
            assert!(most(&batch[i].vertices, &one.vertices) < 1e-5, "body {i}");
            assert!(most(&batch[i].v_shaped, &one.v_shaped) < 1e-5, "body {i}");
            assert!(most(&batch[i].joints, &one.joints) < 1e-5, "body {i}");
        }
    }
}

#[test]
fn pose_correctives_can_be_switched_off() {
    let mut m = flat().clone();
    let mut params = Params {
        body_pose: vec![0.0; 63],
        ..Default::default()
    };
    params.body_pose[3 * 3] = 1.5; // left knee bends
    let with = m.forward(&params).unwrap();
    m.set_pose_correctives(false);
    let without = m.forward(&params).unwrap();
    let most = with
        .vertices
        .iter()
        .zip(&without.vertices)
        .map(|(a, b)| a.distance(*b))
        .fold(0.0f32, f32::max);
    assert!(
        most > 1e-3 && most < 0.03,
        "correctives move the knee by {most}"
    );
    assert_eq!(with.joints[..55], without.joints[..55]);
}

#[test]
fn bad_parameters_get_typed_errors() {
    let m = flat();
    let nan = Params {
        betas: vec![f32::NAN; 10],
        ..Default::default()
    };
    assert!(matches!(m.forward(&nan), Err(Error::Value { key, .. }) if key == "betas"));
    let short = Params {
        body_pose: vec![0.0; 60],
        ..Default::default()
    };
    assert!(matches!(m.forward(&short), Err(Error::Shape { key, .. }) if key == "body_pose"));
    let inf = Params {
        transl: [0.0, f32::INFINITY, 0.0],
        ..Default::default()
    };
    assert!(matches!(m.forward(&inf), Err(Error::Value { .. })));
    let hands = Params {
        left_hand_pose: vec![0.0; 45],
        ..Default::default()
    }; // PCA-6 model
    assert!(matches!(m.forward(&hands), Err(Error::Shape { key, .. }) if key == "left_hand_pose"));
    assert!(matches!(
        manikin_smplx::joints::keypoint_index("tail"),
        Err(Error::Unknown { .. })
    ));
    let _ = Vec3::ZERO;
    let _ = DMat3::IDENTITY;
}

fn tampered(edit: impl FnOnce(&mut Npz)) -> Result<Model, Error> {
    let mut npz = builtin::npz().clone();
    edit(&mut npz);
    Model::from_npz(&npz, &LoadOptions::default())
}

#[test]
fn bad_model_files_get_errors_naming_the_key() {
    let missing = tampered(|n| {
        n.arrays.remove("posedirs");
    });
    assert!(matches!(missing, Err(Error::Missing { key: "posedirs" })));
    let wrong = tampered(|n| n.insert("weights", Array::f32(&[10, 55], vec![0.0; 550]).unwrap()));
    assert!(matches!(wrong, Err(Error::Shape { key, .. }) if key == "weights"));
    let nv = builtin::npz().get("v_template").unwrap().shape[0];
    let bad_face = tampered(|n| {
        let f = n.arrays.get_mut("f").unwrap();
        let mut v = f.to_i64().unwrap();
        v[7] = nv as i64 + 5;
        *f = Array::i64(&f.shape.clone(), v).unwrap();
    });
    assert!(matches!(bad_face, Err(Error::Value { key, .. }) if key == "f"));
    let cycle = tampered(|n| {
        let k = n.arrays.get_mut("kintree_table").unwrap();
        let mut v = k.to_i64().unwrap();
        v[3] = 30; // joint 3's parent after it
        *k = Array::i64(&[2, 55], v).unwrap();
    });
    assert!(matches!(cycle, Err(Error::Value { key, .. }) if key == "kintree_table"));
    let nan = tampered(|n| {
        let a = n.arrays.get_mut("v_template").unwrap();
        let mut v = a.to_f32();
        v[5] = f32::NAN;
        *a = Array::f32(&a.shape.clone(), v).unwrap();
    });
    assert!(matches!(nan, Err(Error::Value { key, .. }) if key == "v_template"));
    let joints =
        tampered(|n| n.insert("kintree_table", Array::i64(&[2, 30], vec![0; 60]).unwrap()));
    assert!(matches!(joints, Err(Error::Value { key, .. }) if key == "kintree_table"));
}

#[test]
fn loader_applies_the_reference_clamps() {
    let m = builtin::model(&LoadOptions {
        num_betas: 500,
        num_expression: 200,
        num_pca_comps: 60,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(
        (m.num_betas(), m.num_expression(), m.hand_pose_len()),
        (300, 100, 45)
    );
}
