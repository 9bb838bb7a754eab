//! Replacing parts of a body mesh: the hands are cut off at the wrists, replaced by a finer hand (the body's
//! own, refined by Loop subdivision) or a user's mesh, and joined to the forearm by the B-spline stitch of
//! [`manikin_bspline::stitch`], so the result is watertight and the seam has no crease.
//!
//! Per-vertex data that skinning, texturing and morphing need (skin weights, rest-frame positions, morph offsets)
//! rides along as linear [`PartMesh::attributes`]: subdivision applies its stencils to them, new bridge vertices
//! take them from the closest point of the original surface.
//!
//! ```
//! use manikin::smplx::{builtin, LoadOptions};
//! use manikin::stitch::{replace_hands, HandOptions, PartMesh};
//! let model = builtin::model(&LoadOptions::default())?;
//! let body = PartMesh::of_model(&model, &[], 0)?;
//! let out = replace_hands(&body, &model, &HandOptions::default())?;
//! assert!(out.watertight);
//! assert!(out.mesh.positions.len() > body.positions.len()); // the hands are finer now
//! # Ok::<(), manikin::Error>(())
//! ```

use std::collections::HashMap;

use glam::Vec3;
use manikin_bspline::{boundary_loops, max_dihedral, stitch, Stitch, StitchOptions};
use manikin_smplx::{joints, Model, Params};

use crate::{Error, Result};

/// A triangle mesh with linear per-vertex attributes (`stride` floats per vertex).
#[derive(Clone, Debug, PartialEq)]
pub struct PartMesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Consistently oriented triangles.
    pub triangles: Vec<[u32; 3]>,
    /// `positions.len() × stride` values, interpolated like positions.
    pub attributes: Vec<f32>,
    /// Attribute values per vertex.
    pub stride: usize,
}

/// Where the attributes of [`PartMesh::of_model`] sit in each vertex's row.
pub mod layout {
    /// The template (mean-shape rest) position, 3 values: the frame of the UV layout.
    pub const TEMPLATE: usize = 0;
    /// Skin weights, one per joint, from here on.
    pub const WEIGHTS: usize = 3;
}

impl PartMesh {
    /// The shaped rest mesh of `model` (T-pose, `betas`) with attributes: template position, the dense skin
    /// weights of every joint, then `expressions` expression offsets (3 values each), see [`layout`].
    pub fn of_model(model: &Model, betas: &[f32], expressions: usize) -> Result<Self> {
        let rest = model.forward(&Params {
            betas: betas.to_vec(),
            ..Default::default()
        })?;
        let template = model.template();
        let nj = model.num_joints();
        let ne = expressions.min(model.num_expression());
        let dirs: Vec<Vec<Vec3>> = (0..ne)
            .map(|e| {
                model
                    .blend_direction(model.num_betas() + e)
                    .expect("index below num_expression")
            })
            .collect();
        let stride = 3 + nj + 3 * ne;
        let mut attributes = vec![0.0f32; template.len() * stride];
        for (v, row) in attributes.chunks_exact_mut(stride).enumerate() {
            row[..3].copy_from_slice(&template[v].to_array());
            for (j, w) in model.skinning_weights().row(v) {
                row[layout::WEIGHTS + j] = w;
            }
            for (e, d) in dirs.iter().enumerate() {
                row[3 + nj + 3 * e..3 + nj + 3 * e + 3].copy_from_slice(&d[v].to_array());
            }
        }
        Ok(Self {
            positions: rest.v_shaped.iter().map(|v| v.to_array()).collect(),
            triangles: model.faces().to_vec(),
            attributes,
            stride,
        })
    }

    /// The attribute row of vertex `v`.
    pub fn row(&self, v: usize) -> &[f32] {
        &self.attributes[v * self.stride..(v + 1) * self.stride]
    }

    fn check(&self) -> Result<()> {
        let n = self.positions.len();
        if self.attributes.len() != n * self.stride
            || self.triangles.iter().flatten().any(|&i| i as usize >= n)
        {
            return Err(Error::Input(format!(
                "mesh arrays do not fit: {n} vertices, {} attribute values at stride {}, a triangle index ≥ {n}",
                self.attributes.len(),
                self.stride
            )));
        }
        if self.positions.iter().flatten().any(|x| !x.is_finite()) {
            return Err(Error::Input("mesh positions must be finite".into()));
        }
        Ok(())
    }

    /// The triangles whose three vertices satisfy `keep`, with the vertices they use (renumbered).
    pub fn select(&self, keep: impl Fn(usize) -> bool) -> PartMesh {
        let mut map = vec![u32::MAX; self.positions.len()];
        let mut out = PartMesh {
            positions: Vec::new(),
            triangles: Vec::new(),
            attributes: Vec::new(),
            stride: self.stride,
        };
        for t in &self.triangles {
            if !t.iter().all(|&v| keep(v as usize)) {
                continue;
            }
            out.triangles.push(t.map(|v| {
                let v = v as usize;
                if map[v] == u32::MAX {
                    map[v] = out.positions.len() as u32;
                    out.positions.push(self.positions[v]);
                    out.attributes.extend_from_slice(self.row(v));
                }
                map[v]
            }));
        }
        out
    }

    /// One step of Loop subdivision (Warren's weights; boundaries follow the cubic B-spline rule and stay open),
    /// applied to positions and attributes alike. Errors on a non-manifold edge.
    pub fn loop_subdivide(&self) -> Result<PartMesh> {
        self.check()?;
        let n = self.positions.len();
        let w = 3 + self.stride;
        // One row per vertex: position then attributes.
        let rows: Vec<f32> = (0..n)
            .flat_map(|v| {
                self.positions[v]
                    .into_iter()
                    .chain(self.row(v).iter().copied())
            })
            .collect();
        let row = |v: usize| &rows[v * w..(v + 1) * w];
        // Edges with their opposite vertices.
        let mut edges: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
                edges.entry((a.min(b), a.max(b))).or_default().push(c);
            }
        }
        // Edges in a fixed order: neighbour lists (and so the order of every f32 sum below) and the numbering
        // of edge points must not depend on hashing, or two runs give different meshes.
        let mut keys: Vec<(u32, u32)> = edges.keys().copied().collect();
        keys.sort_unstable();
        let mut neighbours = vec![Vec::new(); n];
        let mut boundary_nb = vec![Vec::new(); n];
        for &(a, b) in &keys {
            let opp = &edges[&(a, b)];
            if opp.len() > 2 {
                return Err(Error::Input(format!(
                    "edge {a}–{b} has {} triangles: Loop subdivision needs a manifold mesh",
                    opp.len()
                )));
            }
            neighbours[a as usize].push(b);
            neighbours[b as usize].push(a);
            if opp.len() == 1 {
                boundary_nb[a as usize].push(b);
                boundary_nb[b as usize].push(a);
            }
        }
        let mut out_rows = vec![0.0f32; n * w];
        let add = |dst: &mut [f32], src: &[f32], s: f32| {
            for (d, x) in dst.iter_mut().zip(src) {
                *d += s * x;
            }
        };
        for v in 0..n {
            let dst = &mut out_rows[v * w..(v + 1) * w];
            if boundary_nb[v].len() == 2 {
                add(dst, row(v), 0.75);
                for &u in &boundary_nb[v] {
                    add(dst, row(u as usize), 0.125);
                }
            } else if !boundary_nb[v].is_empty() || neighbours[v].is_empty() {
                // A corner where boundaries meet (or an isolated vertex): keep it.
                add(dst, row(v), 1.0);
            } else {
                let k = neighbours[v].len();
                let beta = if k == 3 {
                    3.0 / 16.0
                } else {
                    3.0 / (8.0 * k as f32)
                };
                add(dst, row(v), 1.0 - k as f32 * beta);
                for &u in &neighbours[v] {
                    add(dst, row(u as usize), beta);
                }
            }
        }
        let mut edge_id = HashMap::with_capacity(keys.len());
        for (i, &(a, b)) in keys.iter().enumerate() {
            edge_id.insert((a, b), (n + i) as u32);
            let opp = &edges[&(a, b)];
            let mut r = vec![0.0f32; w];
            if opp.len() == 1 {
                add(&mut r, row(a as usize), 0.5);
                add(&mut r, row(b as usize), 0.5);
            } else {
                add(&mut r, row(a as usize), 0.375);
                add(&mut r, row(b as usize), 0.375);
                add(&mut r, row(opp[0] as usize), 0.125);
                add(&mut r, row(opp[1] as usize), 0.125);
            }
            out_rows.extend_from_slice(&r);
        }
        let e = |a: u32, b: u32| edge_id[&(a.min(b), a.max(b))];
        let mut triangles = Vec::with_capacity(4 * self.triangles.len());
        for &[a, b, c] in &self.triangles {
            let (ab, bc, ca) = (e(a, b), e(b, c), e(c, a));
            triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
        }
        let total = out_rows.len() / w;
        let mut out = PartMesh {
            positions: Vec::with_capacity(total),
            triangles,
            attributes: Vec::with_capacity(total * self.stride),
            stride: self.stride,
        };
        for r in out_rows.chunks_exact(w) {
            out.positions.push([r[0], r[1], r[2]]);
            out.attributes.extend_from_slice(&r[3..]);
        }
        Ok(out)
    }

    /// Attributes at `p` taken from the closest point of this mesh's surface (barycentric blend of its triangle).
    pub fn attributes_at(&self, p: Vec3) -> Vec<f32> {
        let mut best = (f32::MAX, 0usize, [1.0f32, 0.0, 0.0]);
        for (i, t) in self.triangles.iter().enumerate() {
            let [a, b, c] = t.map(|v| Vec3::from(self.positions[v as usize]));
            let (q, bary) = closest_on_triangle(p, a, b, c);
            let d = q.distance_squared(p);
            if d < best.0 {
                best = (d, i, bary);
            }
        }
        let mut out = vec![0.0f32; self.stride];
        if self.triangles.is_empty() {
            return out;
        }
        for (k, &v) in self.triangles[best.1].iter().enumerate() {
            for (o, x) in out.iter_mut().zip(self.row(v as usize)) {
                *o += best.2[k] * x;
            }
        }
        out
    }
}

/// The closest point of triangle `abc` to `p` and its barycentric coordinates (Ericson, *Real-Time Collision
/// Detection*, 5.1.5).
fn closest_on_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> (Vec3, [f32; 3]) {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return (a, [1.0, 0.0, 0.0]);
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return (b, [0.0, 1.0, 0.0]);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, [1.0 - v, v, 0.0]);
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return (c, [0.0, 0.0, 1.0]);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, [1.0 - w, 0.0, w]);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, [0.0, 1.0 - w, w]);
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (a + ab * v + ac * w, [1.0 - v - w, v, w])
}

/// What replaces the hands.
#[derive(Clone, Debug, PartialEq)]
pub enum HandSource {
    /// The body's own hands, refined by this many Loop subdivision steps (1 quadruples their triangles).
    Refined(usize),
    /// A user's left hand and right hand, in the body's rest frame (T-pose, wrist joints where the body's are);
    /// each must have one open boundary at the wrist. Attributes are taken from the body's hand surface.
    Meshes {
        /// The left hand.
        left: PartMesh,
        /// The right hand.
        right: PartMesh,
    },
}

/// How the hands are cut and joined.
#[derive(Clone, Debug, PartialEq)]
pub struct HandOptions {
    /// The replacement.
    pub source: HandSource,
    /// The forearm is cut this far (m) before the wrist joint, along the forearm …
    pub body_cut: f32,
    /// … and the hand part starts this far after it (negative: before it, on the forearm); the gap between
    /// is bridged. Cutting well before the wrist keeps the loops round: at the joint itself the cut would run
    /// through the thumb's root.
    pub hand_cut: f32,
    /// Options of the B-spline bridge.
    pub stitch: StitchOptions,
}

impl Default for HandOptions {
    fn default() -> Self {
        Self {
            source: HandSource::Refined(1),
            body_cut: 0.08,
            hand_cut: -0.05,
            stitch: StitchOptions {
                rings: 6,
                ..Default::default()
            },
        }
    }
}

/// The seam of one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct SeamReport {
    /// `"left"` or `"right"`.
    pub side: &'static str,
    /// Vertices on the forearm's and the hand's boundary loops.
    pub loop_vertices: [usize; 2],
    /// New vertices of the bridge: where they sit in [`StitchedBody::mesh`].
    pub bridge_vertices: std::ops::Range<usize>,
    /// Largest angle between neighbouring bridge triangles (rad) …
    pub bridge_dihedral: f64,
    /// … and on the forearm next to it, for comparison (the bridge should bend no more than the surface does).
    pub forearm_dihedral: f64,
}

/// The body with new hands.
#[derive(Clone, Debug)]
pub struct StitchedBody {
    /// The merged mesh with attributes.
    pub mesh: PartMesh,
    /// One report per hand.
    pub seams: Vec<SeamReport>,
    /// No open boundary left.
    pub watertight: bool,
}

/// Cuts both hands of `body` (a [`PartMesh::of_model`] of `model`) at the wrists, replaces them as `options`
/// says and stitches each to its forearm.
pub fn replace_hands(
    body: &PartMesh,
    model: &Model,
    options: &HandOptions,
) -> Result<StitchedBody> {
    body.check()?;
    if model.num_joints() != joints::NUM_JOINTS {
        return Err(Error::Input(format!(
            "hand replacement needs the 55 SMPL-X joints, the model has {}",
            model.num_joints()
        )));
    }
    if !(options.body_cut.is_finite() && options.hand_cut.is_finite())
        || options.body_cut + options.hand_cut <= 0.0
    {
        return Err(Error::Input(format!(
            "the cuts must leave a gap to bridge: body_cut {} + hand_cut {} must be > 0",
            options.body_cut, options.hand_cut
        )));
    }
    // Joints of the rest mesh `body` is (its own positions regressed).
    let rest_joints = regress_joints(model, &body.positions);
    let name = |n: &str| {
        joints::JOINT_NAMES
            .iter()
            .position(|&x| x == n)
            .expect("SMPL-X joint name")
    };
    let sides = [
        ("left", name("left_elbow"), name("left_wrist")),
        ("right", name("right_elbow"), name("right_wrist")),
    ];
    // Signed distance past each wrist along its forearm, for vertices near that arm.
    let along = |v: usize, elbow: usize, wrist: usize| -> Option<f32> {
        let (e, w) = (rest_joints[elbow], rest_joints[wrist]);
        let d = (w - e).normalize_or_zero();
        let p = Vec3::from(body.positions[v]) - w;
        let s = p.dot(d);
        let radial = (p - d * s).length();
        // Within reach of the hand (fingers spread ≈ 12 cm from the forearm's axis), past the elbow.
        (radial < 0.15 && s > -(w - e).length() * 0.5).then_some(s)
    };
    let past = |v: usize, by: f32| {
        sides
            .iter()
            .any(|&(_, e, w)| along(v, e, w).is_some_and(|s| s > by))
    };
    let mut mesh = body.select(|v| !past(v, -options.body_cut));
    let mut seams = Vec::new();
    for (k, &(side, elbow, wrist)) in sides.iter().enumerate() {
        let original =
            body.select(|v| along(v, elbow, wrist).is_some_and(|s| s > -options.body_cut - 0.01));
        let hand = match &options.source {
            HandSource::Refined(levels) => {
                let mut h =
                    body.select(|v| along(v, elbow, wrist).is_some_and(|s| s > options.hand_cut));
                for _ in 0..*levels {
                    h = h.loop_subdivide()?;
                }
                h
            }
            HandSource::Meshes { left, right } => {
                let user = if k == 0 { left } else { right };
                if user.positions.is_empty() {
                    return Err(Error::Input(format!("the {side} hand mesh is empty")));
                }
                let mut h = PartMesh {
                    positions: user.positions.clone(),
                    triangles: user.triangles.clone(),
                    attributes: Vec::with_capacity(user.positions.len() * body.stride),
                    stride: body.stride,
                };
                for p in &user.positions {
                    h.attributes.extend(original.attributes_at(Vec3::from(*p)));
                }
                h.check()?;
                h
            }
        };
        let hand_loops = boundary_loops(&hand.triangles, hand.positions.len())?;
        if hand_loops.len() != 1 {
            return Err(Error::Input(format!(
                "the {side} hand must have exactly one open boundary (at the wrist), it has {}",
                hand_loops.len()
            )));
        }
        // The forearm's open loop nearest this wrist.
        let w = rest_joints[wrist];
        let loops = boundary_loops(&mesh.triangles, mesh.positions.len())?;
        let centre = |lp: &[u32], pos: &[[f32; 3]]| {
            lp.iter()
                .map(|&v| Vec3::from(pos[v as usize]))
                .sum::<Vec3>()
                / lp.len().max(1) as f32
        };
        let arm_loop = loops
            .iter()
            .min_by(|a, b| {
                centre(a, &mesh.positions)
                    .distance(w)
                    .total_cmp(&centre(b, &mesh.positions).distance(w))
            })
            .filter(|lp| centre(lp, &mesh.positions).distance(w) < 0.05 + options.body_cut)
            .ok_or_else(|| Error::Input(format!("no open forearm boundary near the {side} wrist")))?
            .clone();
        let joined = stitch(
            &Stitch {
                positions: &mesh.positions,
                triangles: &mesh.triangles,
                boundary: &arm_loop,
            },
            &Stitch {
                positions: &hand.positions,
                triangles: &hand.triangles,
                boundary: &hand_loops[0],
            },
            &options.stitch,
        )?;
        let mut attributes = mesh.attributes.clone();
        attributes.extend_from_slice(&hand.attributes);
        for p in &joined.positions[joined.bridge_vertices.clone()] {
            attributes.extend(original.attributes_at(Vec3::from(*p)));
        }
        // The forearm triangles touching the loop, for comparison with the bridge.
        let on_loop: std::collections::HashSet<u32> = arm_loop.iter().copied().collect();
        let near: Vec<[u32; 3]> = mesh
            .triangles
            .iter()
            .filter(|t| t.iter().any(|v| on_loop.contains(v)))
            .copied()
            .collect();
        seams.push(SeamReport {
            side,
            loop_vertices: [arm_loop.len(), hand_loops[0].len()],
            bridge_vertices: joined.bridge_vertices.clone(),
            bridge_dihedral: max_dihedral(
                &joined.positions,
                &joined.triangles,
                joined.bridge_triangles.clone(),
            ),
            forearm_dihedral: max_dihedral(&mesh.positions, &near, 0..near.len()),
        });
        mesh = PartMesh {
            positions: joined.positions,
            triangles: joined.triangles,
            attributes,
            stride: body.stride,
        };
    }
    let watertight = boundary_loops(&mesh.triangles, mesh.positions.len())?.is_empty();
    Ok(StitchedBody {
        mesh,
        seams,
        watertight,
    })
}

/// The model's skeleton joints regressed from `positions` (its vertex layout).
fn regress_joints(model: &Model, positions: &[[f32; 3]]) -> Vec<Vec3> {
    let r = model.joint_regressor();
    (0..model.num_joints())
        .map(|j| {
            r.row(j)
                .map(|(v, w)| Vec3::from(positions[v]) * w)
                .sum::<Vec3>()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::LoadOptions;

    /// An octahedron with two attribute channels that sum to 1 (like skin weights).
    fn octahedron() -> PartMesh {
        let positions = vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let triangles = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        let attributes = positions
            .iter()
            .flat_map(|p: &[f32; 3]| {
                let w = 0.5 + 0.5 * p[0];
                [w, 1.0 - w]
            })
            .collect();
        PartMesh {
            positions,
            triangles,
            attributes,
            stride: 2,
        }
    }

    /// Same mesh, same result to the bit: neighbour order (and so the f32 sums) must not follow hashing.
    #[test]
    fn loop_subdivision_is_deterministic() {
        let mut m = octahedron()
            .loop_subdivide()
            .unwrap()
            .loop_subdivide()
            .unwrap();
        for (i, p) in m.positions.iter_mut().enumerate() {
            for (k, c) in p.iter_mut().enumerate() {
                *c += 0.01 * ((i * 7 + k * 13) as f32).sin();
            }
        }
        let first = m.loop_subdivide().unwrap();
        for _ in 0..8 {
            let again = m.loop_subdivide().unwrap();
            assert_eq!(again.positions, first.positions);
            assert_eq!(again.attributes, first.attributes);
            assert_eq!(again.triangles, first.triangles);
        }
    }

    #[test]
    fn loop_subdivision_keeps_a_closed_mesh_closed_and_weights_summing_to_one() {
        let m = octahedron().loop_subdivide().unwrap();
        assert_eq!(m.triangles.len(), 32);
        assert_eq!(m.positions.len(), 6 + 12);
        assert!(boundary_loops(&m.triangles, m.positions.len())
            .unwrap()
            .is_empty());
        for v in 0..m.positions.len() {
            let r = m.row(v);
            assert!((r[0] + r[1] - 1.0).abs() < 1e-6 && r[0] >= 0.0 && r[1] >= 0.0);
        }
        // Loop's limit surface lies inside the control mesh: the old vertices move inwards.
        assert!(m.positions[0][0] < 1.0 && m.positions[0][0] > 0.5);
    }

    #[test]
    fn subdividing_an_open_mesh_keeps_its_boundary_open() {
        let half = octahedron().select(|v| v != 5);
        let m = half.loop_subdivide().unwrap();
        let loops = boundary_loops(&m.triangles, m.positions.len()).unwrap();
        assert_eq!(loops.len(), 1);
        assert_eq!(loops[0].len(), 8, "each boundary edge split in two");
    }

    #[test]
    fn attributes_come_from_the_closest_surface_point() {
        let m = octahedron();
        let a = m.attributes_at(Vec3::new(2.0, 0.0, 0.0));
        assert!((a[0] - 1.0).abs() < 1e-6, "{a:?}");
        let mid = m.attributes_at(Vec3::new(0.0, 0.0, 1.5));
        assert!((mid[0] - 0.5).abs() < 1e-6, "{mid:?}");
    }

    #[test]
    fn user_hands_are_stitched_like_the_refined_ones() {
        let model = manikin_smplx::builtin::model(&LoadOptions::default()).unwrap();
        let body = PartMesh::of_model(&model, &[], 0).unwrap();
        let refined = replace_hands(&body, &model, &HandOptions::default()).unwrap();
        // A "user" hand: the body's own left hand past the cut, in plain positions and triangles.
        let rest_joints = regress_joints(&model, &body.positions);
        let hand = |wrist: usize, elbow: usize| {
            let d = (rest_joints[wrist] - rest_joints[elbow]).normalize();
            let part = body.select(|v| {
                let p = Vec3::from(body.positions[v]) - rest_joints[wrist];
                p.dot(d) > -0.05 && (p - d * p.dot(d)).length() < 0.15
            });
            PartMesh {
                attributes: Vec::new(),
                ..part
            }
        };
        let options = HandOptions {
            source: HandSource::Meshes {
                left: hand(20, 18),
                right: hand(21, 19),
            },
            ..HandOptions::default()
        };
        let user = replace_hands(&body, &model, &options).unwrap();
        assert!(refined.watertight && user.watertight);
        // Skin weights of every new vertex still sum to one.
        let nj = model.num_joints();
        for v in 0..user.mesh.positions.len() {
            let w: f32 = user.mesh.row(v)[layout::WEIGHTS..layout::WEIGHTS + nj]
                .iter()
                .sum();
            assert!((w - 1.0).abs() < 1e-4, "vertex {v}: weights sum to {w}");
        }
        // An open tube (two boundaries) is refused with a message.
        let ring = |z: f32| {
            (0..4).map(move |i| {
                let a = std::f32::consts::FRAC_PI_2 * i as f32;
                [0.7 + z, 0.09 + 0.03 * a.cos(), 0.03 * a.sin()]
            })
        };
        let tube = PartMesh {
            positions: ring(0.0).chain(ring(0.05)).collect(),
            triangles: (0..4u32)
                .flat_map(|i| {
                    let j = (i + 1) % 4;
                    [[i, j, j + 4], [i, j + 4, i + 4]]
                })
                .collect(),
            attributes: Vec::new(),
            stride: 0,
        };
        let bad = HandOptions {
            source: HandSource::Meshes {
                left: tube,
                right: hand(21, 19),
            },
            ..HandOptions::default()
        };
        let err = replace_hands(&body, &model, &bad).expect_err("refused");
        assert!(err.to_string().contains("boundary"), "{err}");
    }
}
