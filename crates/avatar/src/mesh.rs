//! The attributed body mesh: a triangle mesh whose vertices carry, beside their position, everything skinning,
//! texturing and morphing need — the template position (the frame of the UV rule), dense skin weights and
//! expression offsets — as one row of linear attributes. Every edit (selection, Loop subdivision, closest-point
//! transfer) treats the row like a position, so new vertices get interpolated attributes, never guessed ones.

use std::collections::HashMap;
use std::ops::Range;

use glam::{Mat4, Vec3};
use manikin_smplx::{Model, Params};

use crate::{Error, Result};

/// Where each attribute sits in a vertex's row of a [`BodyMesh`]: the template position, one skin weight per
/// joint, then three offsets per expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Skin weights per vertex (the skeleton's joints).
    pub joints: usize,
    /// Expression directions carried (3 values each).
    pub expressions: usize,
}

impl Layout {
    /// The template (mean-shape rest) position.
    pub const fn template(&self) -> Range<usize> {
        0..3
    }

    /// The skin weights, one per joint.
    pub const fn weights(&self) -> Range<usize> {
        3..3 + self.joints
    }

    /// The offset of expression direction `e`.
    pub const fn expression(&self, e: usize) -> Range<usize> {
        let o = 3 + self.joints + 3 * e;
        o..o + 3
    }

    /// Values per vertex.
    pub const fn stride(&self) -> usize {
        3 + self.joints + 3 * self.expressions
    }
}

/// A triangle mesh with a row of linear per-vertex attributes laid out as [`Layout`] says.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyMesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Consistently oriented triangles.
    pub triangles: Vec<[u32; 3]>,
    /// `positions.len() × layout.stride()` values, interpolated like positions.
    pub attributes: Vec<f32>,
    /// What the attribute values are.
    pub layout: Layout,
}

impl BodyMesh {
    /// The shaped rest mesh of `model` (T-pose, `betas`) with the template position, the dense skin weights of
    /// every joint and the first `expressions` expression offsets of each vertex.
    ///
    /// # Errors
    /// When the forward pass refuses `betas` (too many values, NaN).
    ///
    /// ```
    /// use manikin_avatar::BodyMesh;
    /// use manikin_smplx::{builtin, LoadOptions};
    /// let model = builtin::model(&LoadOptions::default())?;
    /// let body = BodyMesh::of_model(&model, &[], 2)?;
    /// let w: f32 = body.weights(0).iter().sum();
    /// assert!((w - 1.0).abs() < 1e-5 && body.layout.expressions == 2);
    /// # Ok::<(), manikin_avatar::Error>(())
    /// ```
    pub fn of_model(model: &Model, betas: &[f32], expressions: usize) -> Result<Self> {
        let rest = model.forward(&Params {
            betas: betas.to_vec(),
            ..Default::default()
        })?;
        let template = model.template();
        let dirs = model.expression_directions(expressions);
        let layout = Layout {
            joints: model.num_joints(),
            expressions: dirs.len(),
        };
        let weights = model.dense_skinning_weights();
        let mut attributes = vec![0.0f32; template.len() * layout.stride()];
        for (v, row) in attributes.chunks_exact_mut(layout.stride()).enumerate() {
            row[layout.template()].copy_from_slice(&template[v].to_array());
            row[layout.weights()]
                .copy_from_slice(&weights[v * layout.joints..(v + 1) * layout.joints]);
            for (e, d) in dirs.iter().enumerate() {
                row[layout.expression(e)].copy_from_slice(&d[v].to_array());
            }
        }
        Ok(Self {
            positions: rest.v_shaped.iter().map(|v| v.to_array()).collect(),
            triangles: model.faces().to_vec(),
            attributes,
            layout,
        })
    }

    /// The attribute row of vertex `v`.
    pub fn row(&self, v: usize) -> &[f32] {
        let s = self.layout.stride();
        &self.attributes[v * s..(v + 1) * s]
    }

    /// The template position of vertex `v`.
    pub fn template(&self, v: usize) -> Vec3 {
        Vec3::from_slice(&self.row(v)[self.layout.template()])
    }

    /// The skin weights of vertex `v`, one per joint.
    pub fn weights(&self, v: usize) -> &[f32] {
        &self.row(v)[self.layout.weights()]
    }

    /// The joint that moves vertex `v` most (its largest skin weight; the first of equals).
    pub fn main_joint(&self, v: usize) -> usize {
        let w = self.weights(v);
        (0..w.len()).fold(0, |best, j| if w[j] > w[best] { j } else { best })
    }

    /// The offset of vertex `v` along expression direction `e`.
    pub fn expression(&self, v: usize, e: usize) -> Vec3 {
        Vec3::from_slice(&self.row(v)[self.layout.expression(e)])
    }

    /// Dense skin weights of every vertex, `positions.len() × layout.joints`, as exporters take them.
    pub fn dense_weights(&self) -> Vec<f32> {
        (0..self.positions.len())
            .flat_map(|v| self.weights(v).iter().copied())
            .collect()
    }

    /// For each expression direction, its offset of every vertex (morph targets).
    pub fn expression_offsets(&self) -> Vec<Vec<[f32; 3]>> {
        (0..self.layout.expressions)
            .map(|e| {
                (0..self.positions.len())
                    .map(|v| self.expression(v, e).to_array())
                    .collect()
            })
            .collect()
    }

    /// Linear blend skinning by skinning matrices `m` (one per joint: world transform times inverse rest
    /// position) of the rest positions plus `expression` times the expression offsets.
    pub fn skin(&self, m: &[Mat4], expression: &[f32]) -> Vec<Vec3> {
        (0..self.positions.len())
            .map(|v| {
                let mut p = Vec3::from(self.positions[v]);
                for (e, &c) in expression.iter().take(self.layout.expressions).enumerate() {
                    p += self.expression(v, e) * c;
                }
                let mut out = Vec3::ZERO;
                for (j, &w) in self.weights(v).iter().enumerate() {
                    if w != 0.0 {
                        out += m[j].transform_point3(p) * w;
                    }
                }
                out
            })
            .collect()
    }

    /// Checks that the arrays fit together and positions are finite.
    pub(crate) fn check(&self) -> Result<()> {
        let n = self.positions.len();
        if self.attributes.len() != n * self.layout.stride()
            || self.triangles.iter().flatten().any(|&i| i as usize >= n)
        {
            return Err(Error::MeshShape {
                vertices: n,
                attributes: self.attributes.len(),
                stride: self.layout.stride(),
            });
        }
        if self.positions.iter().flatten().any(|x| !x.is_finite()) {
            return Err(Error::NonFinite);
        }
        Ok(())
    }

    /// The triangles whose three vertices satisfy `keep`, with the vertices they use (renumbered).
    pub fn select(&self, keep: impl Fn(usize) -> bool) -> BodyMesh {
        let mut map = vec![u32::MAX; self.positions.len()];
        let mut out = BodyMesh {
            positions: Vec::new(),
            triangles: Vec::new(),
            attributes: Vec::new(),
            layout: self.layout,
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
    /// applied to positions and attributes alike.
    ///
    /// # Errors
    /// [`Error::NonManifold`] on an edge of more than two triangles; [`Error::MeshShape`] / [`Error::NonFinite`]
    /// on arrays that do not fit.
    pub fn loop_subdivide(&self) -> Result<BodyMesh> {
        self.check()?;
        let n = self.positions.len();
        let stride = self.layout.stride();
        let w = 3 + stride;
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
                return Err(Error::NonManifold {
                    a,
                    b,
                    triangles: opp.len(),
                });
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
        let mut out = BodyMesh {
            positions: Vec::with_capacity(total),
            triangles,
            attributes: Vec::with_capacity(total * stride),
            layout: self.layout,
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
            let (q, bary) = manikin_io::closest_on_triangle(p, a, b, c);
            let d = q.distance_squared(p);
            if d < best.0 {
                best = (d, i, bary);
            }
        }
        let mut out = vec![0.0f32; self.layout.stride()];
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use manikin_bspline::boundary_loops;

    /// An octahedron with two skin weights per vertex that sum to 1, its template the positions.
    pub(crate) fn octahedron() -> BodyMesh {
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
                [p[0], p[1], p[2], w, 1.0 - w]
            })
            .collect();
        BodyMesh {
            positions,
            triangles,
            attributes,
            layout: Layout {
                joints: 2,
                expressions: 0,
            },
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
            let w = m.weights(v);
            assert!((w[0] + w[1] - 1.0).abs() < 1e-6 && w[0] >= 0.0 && w[1] >= 0.0);
        }
        // Loop's limit surface lies inside the control mesh: the old vertices move inwards.
        assert!(m.positions[0][0] < 1.0 && m.positions[0][0] > 0.5);
        // A broken mesh is refused with what is wrong.
        let mut bad = octahedron();
        bad.attributes.pop();
        assert!(matches!(bad.loop_subdivide(), Err(Error::MeshShape { .. })));
        let mut fan = octahedron();
        fan.triangles.push([0, 2, 5]);
        fan.triangles.push([0, 2, 3]);
        assert!(matches!(
            fan.loop_subdivide(),
            Err(Error::NonManifold { .. })
        ));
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
        assert!((a[3] - 1.0).abs() < 1e-6, "{a:?}");
        let mid = m.attributes_at(Vec3::new(0.0, 0.0, 1.5));
        assert!((mid[3] - 0.5).abs() < 1e-6, "{mid:?}");
    }

    #[test]
    fn skinning_by_identities_returns_the_rest_mesh() {
        let m = octahedron();
        let posed = m.skin(&[Mat4::IDENTITY; 2], &[]);
        for (p, q) in posed.iter().zip(&m.positions) {
            assert!(p.distance(Vec3::from(*q)) < 1e-6);
        }
        let shifted = m.skin(&[Mat4::from_translation(Vec3::X); 2], &[]);
        assert!((shifted[1].x - 0.0).abs() < 1e-6);
    }
}
