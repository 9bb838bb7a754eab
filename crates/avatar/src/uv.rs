//! The UV rule: the built-in body's front/back atlas for any mesh that carries template positions, with charts
//! of their own for the backs and palms of the hands.

use std::collections::HashMap;

use glam::Vec3;
use manikin_smplx::builtin;

use crate::bake::{L_HAND, L_WRIST, R_HAND, R_WRIST, SMPLX_JOINTS};
use crate::BodyMesh;

/// SMPL-X's wrists and finger joints, left then right (a mesh of any other skeleton has no hand charts).
const HANDS: [(usize, std::ops::Range<usize>); 2] = [(L_WRIST, L_HAND), (R_WRIST, R_HAND)];

/// Texels per metre of the hand charts, as a share of the atlas's side per metre (the body's own layout has
/// 0.26 across and 0.53 down).
const HAND_SCALE: f32 = 0.58;

/// Where each hand chart starts (u, v), left hand then right, back of the hand then palm: in the free space
/// below the arms of the front half, beside the legs, 20 texels of a 512² atlas apart.
const HAND_CHARTS: [[[f32; 2]; 2]; 2] =
    [[[0.045, 0.36], [0.045, 0.53]], [[0.37, 0.36], [0.37, 0.53]]];

/// Which chart a triangle's corners go to.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Chart {
    /// The front or the back half of the body's layout.
    Body { back: bool },
    /// The back of a hand (`palm` false) or its palm, left (0) or right (1).
    Hand { side: usize, palm: bool },
}

/// Per-corner UVs `(vt, ft)` of the built-in atlas for `mesh`: each triangle goes to the front or the back half
/// by its template normal (as the built-in body's own layout does), each corner to the point of that half under
/// its template position. New vertices (refined hands, seams) get UVs with no extra rule.
///
/// The hands lie palm down at rest, so the front/back halves see them edge on and give them a sliver of
/// texels. On an SMPL-X skeleton, the triangles of a hand that face up or down (more than forwards or back) go
/// instead to charts of their own below the arms, seen from above (the back of the hand) and from below (the
/// palm), at about twice the body's texels per metre.
///
/// ```
/// use manikin_avatar::{uv_layout, BodyMesh};
/// use manikin_smplx::{builtin, LoadOptions};
/// let model = builtin::model(&LoadOptions::default())?;
/// let (vt, ft) = uv_layout(&BodyMesh::of_model(&model, &[], 0)?);
/// assert_eq!(ft.len(), model.faces().len());
/// assert!(vt.iter().flatten().all(|c| (0.0..=1.0).contains(c)));
/// # Ok::<(), manikin_avatar::Error>(())
/// ```
pub fn uv_layout(mesh: &BodyMesh) -> (Vec<[f32; 2]>, Vec<[u32; 3]>) {
    let (vt, ft, _) = charted(mesh);
    (vt, ft)
}

/// [`uv_layout`] with each triangle's chart.
fn charted(mesh: &BodyMesh) -> (Vec<[f32; 2]>, Vec<[u32; 3]>, Vec<Chart>) {
    let template = |v: u32| mesh.template(v as usize);
    let hand_of = hand_sides(mesh);
    // Each hand's extent at rest across x (along the hand) and z (across it).
    let mut extent = [(Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)); 2];
    for (v, side) in hand_of.iter().enumerate() {
        if let Some(s) = side {
            let p = mesh.template(v);
            extent[*s] = (extent[*s].0.min(p), extent[*s].1.max(p));
        }
    }
    let mut vt = Vec::new();
    // Lookups only: the numbering follows the triangles' order, never the map's.
    let mut index = HashMap::new();
    let mut charts = Vec::with_capacity(mesh.triangles.len());
    let ft = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(template);
            let normal = (b - a).cross(c - a);
            let side = hand_of[t[0] as usize]
                .filter(|&s| t.iter().all(|&v| hand_of[v as usize] == Some(s)));
            let chart = match side {
                Some(side) if normal.y.abs() > normal.z.abs() => Chart::Hand {
                    side,
                    palm: normal.y < 0.0,
                },
                _ => Chart::Body {
                    back: normal.z < 0.0,
                },
            };
            charts.push(chart);
            t.map(|v| {
                *index.entry((v, chart)).or_insert_with(|| {
                    let p = template(v);
                    vt.push(match chart {
                        Chart::Body { back } => builtin::uv_of_point(p.to_array(), back),
                        Chart::Hand { side, palm } => {
                            let (lo, hi) = extent[side];
                            let [u0, v0] = HAND_CHARTS[side][usize::from(palm)];
                            // Along the hand down the chart, across it (front to back) across; the palm
                            // mirrored, so that both read as seen from outside.
                            let across = if palm { hi.z - p.z } else { p.z - lo.z };
                            let along = if side == 0 { p.x - lo.x } else { hi.x - p.x };
                            [u0 + across * HAND_SCALE, v0 + along * HAND_SCALE]
                        }
                    });
                    (vt.len() - 1) as u32
                })
            })
        })
        .collect();
    (vt, ft, charts)
}

/// Per vertex, the hand it belongs to (0 left, 1 right): its main joint is that wrist or one of its fingers.
fn hand_sides(mesh: &BodyMesh) -> Vec<Option<usize>> {
    let n = mesh.positions.len();
    if mesh.layout.joints != SMPLX_JOINTS {
        return vec![None; n];
    }
    (0..n)
        .map(|v| {
            let main = mesh.main_joint(v);
            HANDS
                .iter()
                .position(|(wrist, fingers)| main == *wrist || fingers.contains(&main))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::LoadOptions;

    /// Which chart covers each texel of a `n`² atlas (`usize::MAX` for none; triangles' own texels only).
    fn coverage(
        vt: &[[f32; 2]],
        ft: &[[u32; 3]],
        chart: impl Fn(usize) -> usize,
        n: usize,
    ) -> Vec<Vec<usize>> {
        let mut covered = vec![Vec::new(); n * n];
        for (t, uv) in ft.iter().enumerate() {
            let q = uv.map(|i| glam::Vec2::from(vt[i as usize]) * n as f32);
            manikin_texgan::render::raster(q, n, n, 0.0, |x, y, _| {
                let c = chart(t);
                if !covered[y * n + x].contains(&c) {
                    covered[y * n + x].push(c);
                }
            });
        }
        covered
    }

    #[test]
    fn the_hands_get_charts_of_their_own_apart_from_the_body() {
        let model = builtin::model(&LoadOptions::default()).unwrap();
        let mesh = BodyMesh::of_model(&model, &[], 0).unwrap();
        let (vt, ft, charts) = charted(&mesh);
        assert!(vt.iter().flatten().all(|c| (0.0..=1.0).contains(c)));
        let chart_of = |t: usize| match charts[t] {
            Chart::Hand { side, palm } => 2 * side + usize::from(palm),
            Chart::Body { .. } => 4,
        };
        let n = 512;
        let covered = coverage(&vt, &ft, chart_of, n);
        // No texel is covered by two charts, and none of the body's lies within 8 texels of a hand chart (the
        // bake's border rings).
        assert!(covered.iter().all(|c| c.len() <= 1));
        let hand_texels: Vec<usize> = (0..n * n)
            .filter(|&i| covered[i].first().is_some_and(|&c| c < 4))
            .collect();
        for &i in &hand_texels {
            let (x, y) = ((i % n) as i64, (i / n) as i64);
            for dy in -16..=16 {
                for dx in -16..=16 {
                    let (u, v) = (x + dx, y + dy);
                    if u >= 0 && v >= 0 && u < n as i64 && v < n as i64 {
                        let c = &covered[v as usize * n + u as usize];
                        assert!(
                            c.is_empty() || *c == covered[i],
                            "charts {c:?} and {:?} meet at ({u}, {v})",
                            covered[i]
                        );
                    }
                }
            }
        }
        // Each hand chart holds about as many texels as that side of the hand has area: far more than the
        // sliver the front/back halves gave it.
        for chart in 0..4 {
            let texels = covered.iter().filter(|c| **c == [chart]).count();
            assert!(texels > 600, "hand chart {chart}: {texels} texels");
        }
    }
}
