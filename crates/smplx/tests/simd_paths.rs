//! Every instruction set this CPU runs poses the same bodies (`LoadOptions::simd`), and one it cannot run is
//! refused at load time.

use manikin_smplx::{builtin, LoadOptions, Model, Params, Simd};

fn model(simd: Simd) -> manikin_smplx::Result<Model> {
    builtin::model(&LoadOptions {
        simd,
        ..LoadOptions::axis_angle_hands()
    })
}

/// 19 bodies (two full groups of the many-body tile and a partial one) with shape, expression, body and hand
/// poses, so that every block of the direction matrix is summed.
fn bodies() -> Vec<Params> {
    let mut rng = manikin_rng::SplitMix64::new(17);
    let mut r = |s: f64| ((rng.next_f64() - 0.5) * s) as f32;
    (0..19)
        .map(|_| Params {
            betas: (0..10).map(|_| r(3.0)).collect(),
            expression: (0..10).map(|_| r(2.0)).collect(),
            global_orient: [r(0.5), r(3.0), r(0.5)],
            body_pose: (0..63).map(|_| r(0.8)).collect(),
            jaw_pose: [r(0.3), 0.0, 0.0],
            left_hand_pose: (0..45).map(|_| r(0.8)).collect(),
            right_hand_pose: (0..45).map(|_| r(0.8)).collect(),
            transl: [r(1.0), r(1.0), r(1.0)],
            ..Default::default()
        })
        .collect()
}

#[test]
fn every_path_poses_the_same_bodies() {
    let params = bodies();
    let plain = model(Simd::Plain).unwrap();
    let want = plain.forward_batch(&params).unwrap();
    let available = Simd::available();
    assert_eq!(
        model(Simd::Auto).unwrap().simd(),
        *available.last().unwrap()
    );
    for simd in available {
        let m = model(simd).unwrap();
        assert_eq!(m.simd(), simd);
        assert_eq!(m.options().simd, simd);
        let batch = m.forward_batch(&params).unwrap();
        let mut worst = 0.0f32;
        for (b, (got, want)) in batch.iter().zip(&want).enumerate() {
            let one = m.forward(&params[b]).unwrap();
            for ((g, o), w) in got.vertices.iter().zip(&one.vertices).zip(&want.vertices) {
                worst = worst.max((*g - *w).abs().max_element());
                worst = worst.max((*o - *w).abs().max_element());
            }
            for (g, w) in got.joints.iter().zip(&want.joints) {
                worst = worst.max((*g - *w).abs().max_element());
            }
        }
        println!("{simd}: max |Δ| against plain loops {worst:.2e} m");
        assert!(worst <= 1e-5, "{simd}: {worst:e} m from the plain loops");
    }
}

#[test]
fn a_path_the_cpu_cannot_run_is_refused() {
    for simd in [Simd::Avx2, Simd::Avx512, Simd::Neon] {
        if simd.is_available() {
            continue;
        }
        let err = model(simd).unwrap_err().to_string();
        assert!(
            err.contains("simd") && err.contains(simd.name()) && err.contains("plain"),
            "{err}"
        );
    }
}
