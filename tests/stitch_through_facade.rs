//! Cross-crate check through the facade: two open tubes (an "arm" and a "hand") stitched into one watertight
//! mesh, whose bridge leaves both tubes along their surfaces.

use manikin::bspline::{boundary_loops, max_dihedral, stitch, OpenPart, StitchOptions};

/// A tube around the z axis from `z0` to `z1`, `n` vertices around, capped at one end and open at the other.
fn tube(n: usize, r: f32, z0: f32, z1: f32, open_top: bool) -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
    let rows = 5;
    let mut pos: Vec<[f32; 3]> = (0..rows)
        .flat_map(|k| {
            (0..n).map(move |i| {
                let a = std::f32::consts::TAU * i as f32 / n as f32;
                [
                    r * a.cos(),
                    r * a.sin(),
                    z0 + (z1 - z0) * k as f32 / (rows - 1) as f32,
                ]
            })
        })
        .collect();
    let id = |k: usize, i: usize| (k * n + i % n) as u32;
    let mut tri = Vec::new();
    for k in 0..rows - 1 {
        for i in 0..n {
            tri.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            tri.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    let c = pos.len() as u32;
    let (row, z) = if open_top { (0, z0) } else { (rows - 1, z1) };
    pos.push([0.0, 0.0, z]);
    for i in 0..n {
        tri.push(if open_top {
            [c, id(row, i + 1), id(row, i)]
        } else {
            [c, id(row, i), id(row, i + 1)]
        });
    }
    (pos, tri)
}

#[test]
fn arm_and_hand_become_one_closed_mesh() {
    let (arm, arm_tris) = tube(32, 0.04, -0.25, 0.0, true);
    let (hand, hand_tris) = tube(20, 0.035, 0.03, 0.12, false);
    let arm_loop = boundary_loops(&arm_tris, arm.len()).unwrap().remove(0);
    let hand_loop = boundary_loops(&hand_tris, hand.len()).unwrap().remove(0);
    let out = stitch(
        &OpenPart {
            positions: &arm,
            triangles: &arm_tris,
            boundary: &arm_loop,
        },
        &OpenPart {
            positions: &hand,
            triangles: &hand_tris,
            boundary: &hand_loop,
        },
        &StitchOptions {
            rings: 6,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        boundary_loops(&out.triangles, out.positions.len())
            .unwrap()
            .is_empty(),
        "watertight"
    );
    assert_eq!(out.bridge_vertices.len(), 6 * 32);
    // No crease: the bridge bends no more sharply than the tubes' own faceted walls (away from their caps).
    let arm_wall = max_dihedral(&arm, &arm_tris, 2 * 32..4 * 2 * 32);
    let hand_wall = max_dihedral(&hand, &hand_tris, 0..3 * 2 * 20);
    let bridge = max_dihedral(&out.positions, &out.triangles, out.bridge_triangles.clone());
    assert!(
        bridge <= arm_wall.max(hand_wall),
        "bridge {bridge} rad vs walls {arm_wall}, {hand_wall} rad"
    );
}
