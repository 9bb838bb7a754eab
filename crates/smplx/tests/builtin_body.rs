//! The built-in body: agreement with the reference package, a closed manifold mesh, plausible shape and
//! expression directions, separate fingers.

use std::collections::HashMap;
use std::path::Path;

use glam::Vec3;
use manikin_io::npz::Npz;
use manikin_smplx::{builtin, joints, LoadOptions, Model, Params};

fn model(options: LoadOptions) -> Model {
    builtin::model(&options).unwrap()
}

#[test]
fn the_reference_package_agrees_on_the_builtin_body() {
    // Written by scripts/reference/smplx_builtin_check.py: the package loaded make_body_model's file unchanged.
    let f = Npz::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/builtin_reference.npz"),
    )
    .unwrap();
    let m = model(LoadOptions {
        use_pca: false,
        use_face_contour: true,
        ..Default::default()
    });
    let get = |k: &str| f.get(k).unwrap().to_f32();
    let batch = 4;
    let rows = |k: &str| -> Vec<Vec<f32>> {
        let v = get(k);
        v.chunks(v.len() / batch).map(<[f32]>::to_vec).collect()
    };
    let t = |v: &[f32]| [v[0], v[1], v[2]];
    let (be, ex, go, bo, ja, le, re, lh, rh, tr) = (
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
    let want_j = f.get("out_joints").unwrap().to_f64();
    let want_v = f.get("out_vertices_every16").unwrap().to_f64();
    let per_body_v = want_v.len() / batch / 3;
    let (mut dj, mut dv) = (0.0f64, 0.0f64);
    for b in 0..batch {
        let out = m
            .forward(&Params {
                betas: be[b].clone(),
                expression: ex[b].clone(),
                global_orient: t(&go[b]),
                body_pose: bo[b].clone(),
                jaw_pose: t(&ja[b]),
                leye_pose: t(&le[b]),
                reye_pose: t(&re[b]),
                left_hand_pose: lh[b].clone(),
                right_hand_pose: rh[b].clone(),
                transl: t(&tr[b]),
            })
            .unwrap();
        assert_eq!(out.joints.len(), 144);
        for (i, p) in out.joints.iter().enumerate() {
            for c in 0..3 {
                dj = dj.max((f64::from(p[c]) - want_j[(b * 144 + i) * 3 + c]).abs());
            }
        }
        for (k, p) in out.vertices.iter().step_by(16).enumerate() {
            for c in 0..3 {
                dv = dv.max((f64::from(p[c]) - want_v[(b * per_body_v + k) * 3 + c]).abs());
            }
        }
    }
    assert!(dj < 1e-5 && dv < 1e-5, "joints {dj:e}, vertices {dv:e}");
}

#[test]
fn the_mesh_is_one_closed_consistently_oriented_manifold() {
    let m = model(LoadOptions::default());
    let nv = m.num_vertices();
    assert!((10_000..16_000).contains(&nv), "{nv} vertices");
    let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
    for t in m.faces() {
        for i in 0..3 {
            *directed.entry((t[i], t[(i + 1) % 3])).or_default() += 1;
        }
    }
    // Closed and oriented: every directed edge once, and its reverse present.
    for (&(a, b), &n) in &directed {
        assert_eq!(n, 1, "edge {a}-{b} used twice in one direction");
        assert!(directed.contains_key(&(b, a)), "boundary edge {a}-{b}");
    }
    let edges = directed.len() / 2;
    assert_eq!(
        nv as i64 - edges as i64 + m.faces().len() as i64,
        2,
        "Euler characteristic of a sphere"
    );
    // One connected component.
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    fn find(p: &mut [u32], x: u32) -> u32 {
        let mut r = x;
        while p[r as usize] != r {
            r = p[r as usize];
        }
        p[x as usize] = r;
        r
    }
    for &(a, b) in directed.keys() {
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        parent[ra as usize] = rb;
    }
    let roots = (0..nv as u32)
        .filter(|&v| find(&mut parent, v) == v)
        .count();
    assert_eq!(roots, 1);
    // Outward orientation: positive enclosed volume, about a person's (0.05–0.09 m³).
    let t = m.template();
    let volume: f32 = m
        .faces()
        .iter()
        .map(|f| t[f[0] as usize].dot(t[f[1] as usize].cross(t[f[2] as usize])) / 6.0)
        .sum();
    assert!((0.05..0.09).contains(&volume), "volume {volume}");
}

#[test]
fn weights_regressor_and_uvs_are_well_formed() {
    let m = model(LoadOptions::default());
    let w = m.skinning_weights();
    for v in 0..m.num_vertices() {
        let s: f32 = w.row(v).map(|e| e.1).sum();
        assert!((s - 1.0).abs() < 1e-5 && w.row(v).all(|e| e.1 > 0.0));
    }
    let top = m.skinning_weights_top_k(4);
    for v in top.weights.chunks(4) {
        assert!((v.iter().sum::<f32>() - 1.0).abs() < 1e-5 && v.windows(2).all(|p| p[0] >= p[1]));
    }
    // The regressed rest joints lie inside the body, where they were designed; parents come first.
    let rest = m.forward(&Params::default()).unwrap().rest_joints;
    assert!((rest[joints::WRISTS[0]].x - 0.70).abs() < 1e-4 && rest[joints::WRISTS[1]].x < -0.69);
    let uv = m.uv().expect("the built-in body has a UV layout");
    assert_eq!(uv.ft.len(), m.faces().len());
    assert!(uv
        .vt
        .iter()
        .all(|t| (0.0..=1.0).contains(&t[0]) && (0.0..=1.0).contains(&t[1])));
}

fn extent(v: &[Vec3]) -> (Vec3, Vec3) {
    v.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

#[test]
fn shape_directions_do_what_their_names_say() {
    let m = model(LoadOptions {
        flat_hand_mean: true,
        ..Default::default()
    });
    let shaped = |i: usize, x: f32| {
        let mut betas = vec![0.0; 10];
        betas[i] = x;
        m.forward(&Params {
            betas,
            ..Default::default()
        })
        .unwrap()
    };
    let base = shaped(0, 0.0);
    let (lo, hi) = extent(&base.vertices);
    let height = hi.y - lo.y;
    assert!((1.6..1.85).contains(&height), "height {height}");
    // size: +1 makes the body taller by several centimetres.
    let (lo1, hi1) = extent(&shaped(0, 1.0).vertices);
    assert!((hi1.y - lo1.y) - height > 0.04);
    // girth: the waist widens.
    let waist = |o: &manikin_smplx::Output| {
        o.vertices
            .iter()
            .filter(|p| (p.y + 0.2).abs() < 0.02)
            .map(|p| p.x.abs())
            .fold(0.0f32, f32::max)
    };
    assert!(waist(&shaped(1, 2.0)) > waist(&base) + 0.01);
    // arm length: the wrists move out; leg length: the hips rise.
    assert!(shaped(2, 1.0).joints[20].x > base.joints[20].x + 0.03);
    assert!(shaped(3, 1.0).joints[1].y > base.joints[1].y + 0.03);
}

#[test]
fn expressions_move_only_the_face_and_fingers_are_separate() {
    let m = model(LoadOptions {
        flat_hand_mean: true,
        ..Default::default()
    });
    let base = m.forward(&Params::default()).unwrap();
    for e in 0..13 {
        let mut expression = vec![0.0; 10];
        if e >= 10 {
            continue;
        }
        expression[e] = 2.0;
        let out = m
            .forward(&Params {
                expression,
                ..Default::default()
            })
            .unwrap();
        let moved: Vec<usize> = (0..base.vertices.len())
            .filter(|&v| out.vertices[v].distance(base.vertices[v]) > 1e-4)
            .collect();
        assert!(!moved.is_empty(), "expression {e} moves nothing");
        assert!(
            moved
                .iter()
                .all(|&v| base.vertices[v].y > 0.2 && base.vertices[v].z > -0.01),
            "expression {e} moves non-face vertices"
        );
    }
    // Fingertips of neighbouring fingers are apart (index/middle/ring/pinky: keypoints 67..71).
    for pair in [67, 68, 69, 70].windows(2) {
        let d = base.joints[pair[0]].distance(base.joints[pair[1]]);
        assert!(d > 0.012, "fingertips {pair:?} {d}");
    }
}

#[test]
fn the_face_landmarks_sit_on_the_front_of_the_face() {
    // The 51 static landmarks (keypoints 76..127; joint 15 is the head): each on the face's front surface, in the designed layout
    // (brows above the eyes above the nose tip above the mouth), none on the back of the head or elsewhere.
    let m = model(LoadOptions::default());
    let out = m.forward(&Params::default()).unwrap();
    let (head, nose) = (out.joints[15], out.joints[76 + 16]);
    for i in 0..51 {
        let p = out.joints[76 + i];
        assert!(
            p.x.abs() < 0.07 && p.z > 0.05 && (p.y - head.y).abs() < 0.16,
            "landmark {i} at {p} (head joint {head})"
        );
    }
    let y = |i: usize| out.joints[76 + i].y;
    assert!(
        y(2) > y(21) && y(21) > nose.y && nose.y > y(34),
        "brow, eye, nose, mouth"
    );
}
