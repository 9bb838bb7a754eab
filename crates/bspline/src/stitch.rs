//! Stitching two triangle meshes at open boundaries (the paper's "model stitching and fusion"): boundary loops
//! are fitted with closed cubic B-splines, aligned to minimise twist, and bridged by a blend surface that meets
//! both sides in position and in tangent direction, so the merged mesh is watertight with no crease at the seam.

use std::collections::HashMap;
use std::ops::Range;

use crate::fit::{interpolate_with, interpolation_knots, parameters};
use crate::point::{cross, dist, dot, norm, normalize, scale, sub};
use crate::{Curve, Error, Parameterization, Result};

/// The closed boundary loops of a triangle mesh, each as vertex indices in the direction of its triangles'
/// edges (counter-clockwise triangles give loops that run clockwise seen from outside).
///
/// An empty result means the mesh is closed. Fails on indices out of range, degenerate triangles, edges shared by
/// more than two triangles or by two triangles of opposite orientation conflicts, and boundary vertices where
/// two loops touch (non-manifold).
///
/// # Errors
/// [`Error::Mesh`] on a vertex index out of range, a triangle that repeats a vertex, an edge used twice in the
/// same direction, a boundary vertex shared by two loops, or a boundary that does not close.
pub fn boundary_loops(triangles: &[[u32; 3]], num_vertices: usize) -> Result<Vec<Vec<u32>>> {
    let mut edges: HashMap<(u32, u32), u32> = HashMap::with_capacity(triangles.len() * 3);
    for (t, tri) in triangles.iter().enumerate() {
        if tri.iter().any(|&v| v as usize >= num_vertices) {
            return Err(Error::Mesh(format!(
                "triangle {t} has a vertex index beyond {num_vertices} vertices"
            )));
        }
        if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
            return Err(Error::Mesh(format!("triangle {t} repeats a vertex")));
        }
        for k in 0..3 {
            let e = (tri[k], tri[(k + 1) % 3]);
            let count = edges.entry(e).or_insert(0);
            *count += 1;
            if *count > 1 {
                return Err(Error::Mesh(format!(
                    "edge {}–{} is used twice in the same direction (non-manifold or inconsistently oriented)",
                    e.0, e.1
                )));
            }
        }
    }
    let mut next: HashMap<u32, u32> = HashMap::new();
    for &(a, b) in edges.keys() {
        if !edges.contains_key(&(b, a)) && next.insert(a, b).is_some() {
            return Err(Error::Mesh(format!(
                "boundary vertex {a} is shared by two boundary loops"
            )));
        }
    }
    let mut starts: Vec<u32> = next.keys().copied().collect();
    starts.sort_unstable();
    let mut seen = std::collections::HashSet::new();
    let mut loops = Vec::new();
    for s in starts {
        if seen.contains(&s) {
            continue;
        }
        let mut lp = vec![s];
        seen.insert(s);
        let mut v = next[&s];
        while v != s {
            if !seen.insert(v) {
                return Err(Error::Mesh(format!(
                    "boundary through vertex {v} does not close"
                )));
            }
            lp.push(v);
            v = *next
                .get(&v)
                .ok_or_else(|| Error::Mesh(format!("boundary stops at vertex {v}")))?;
        }
        loops.push(lp);
    }
    Ok(loops)
}

/// One side of a stitch: a mesh and one of its open boundary loops.
#[derive(Clone, Copy, Debug)]
pub struct OpenPart<'a> {
    /// Vertex positions.
    pub positions: &'a [[f32; 3]],
    /// Triangles (consistently oriented).
    pub triangles: &'a [[u32; 3]],
    /// The boundary loop to stitch, as from [`boundary_loops`] (either direction is accepted).
    pub boundary: &'a [u32],
}

/// Options of [`stitch`].
#[derive(Clone, Debug, PartialEq)]
pub struct StitchOptions {
    /// Rings of new vertices between the two boundaries (0 joins the boundaries directly).
    pub rings: usize,
    /// Vertices per new ring (`None`: as many as the longer boundary).
    pub ring_vertices: Option<usize>,
    /// Length of the blend's end tangents relative to the gap between the loops (1 is a natural bulge-free
    /// value; smaller hugs the straight connection).
    pub tangent_scale: f64,
}

impl Default for StitchOptions {
    fn default() -> Self {
        Self {
            rings: 4,
            ring_vertices: None,
            tangent_scale: 1.0,
        }
    }
}

/// The merged mesh of [`stitch`]: side `a`'s vertices, then side `b`'s, then the bridge's.
#[derive(Clone, Debug)]
pub struct Stitched {
    /// All positions: `a`'s, then `b`'s, then the bridge's new vertices.
    pub positions: Vec<[f32; 3]>,
    /// All triangles: `a`'s, `b`'s (re-indexed), then the bridge.
    pub triangles: Vec<[u32; 3]>,
    /// Where the bridge's new vertices sit in `positions`.
    pub bridge_vertices: Range<usize>,
    /// Where the bridge's triangles sit in `triangles`.
    pub bridge_triangles: Range<usize>,
    /// The closed cubic B-spline through side `a`'s boundary (parameter `s ∈ [0, 1)`).
    pub curve_a: Curve<3>,
    /// The closed cubic B-spline through side `b`'s boundary, in the bridge's direction.
    pub curve_b: Curve<3>,
    /// Parameter offset applied to `curve_b` so that `curve_a(s)` faces `curve_b(s + offset)` (twist removed).
    pub offset: f64,
}

/// Joins two meshes at one open boundary each with a smooth B-spline blend.
///
/// Each boundary loop is interpolated by a closed cubic B-spline in position and in its outward tangent (the
/// direction in which its surface leaves the boundary). The loops are aligned (direction from the meshes'
/// orientation, start by the least-squares rotation offset that minimises twist) and joined by the cubic Hermite
/// blend `S(s, w) = h₀₀(w)A(s) + h₁₀(w)λT_A(s) + h₀₁(w)B(s+φ) − h₁₁(w)λT_B(s+φ)`, which leaves side `a` along its
/// surface and enters side `b` along its surface. The blend is tessellated into rings; the first and last ring
/// are the original boundary vertices, so the merged mesh has no gap and, when both inputs had only this one
/// boundary, is watertight.
///
/// # Errors
/// [`Error::InvalidArgument`] on a negative or non-finite `tangent_scale`, more than 1024 rings or `ring_vertices`
/// outside `3..=2^20`; [`Error::TooFewPoints`] on a boundary of fewer than 4 vertices; [`Error::NonFinite`] on a
/// NaN or infinite position; [`Error::Mesh`] on an index out of range, a loop that is not an open boundary of its
/// mesh, or a boundary vertex without a surface direction; [`Error::DuplicatePoints`] or [`Error::Singular`] when
/// a boundary's spline cannot be fitted.
pub fn stitch(a: &OpenPart, b: &OpenPart, opts: &StitchOptions) -> Result<Stitched> {
    if !(opts.tangent_scale.is_finite() && opts.tangent_scale >= 0.0) {
        return Err(Error::InvalidArgument(format!(
            "tangent_scale {} must be finite and ≥ 0",
            opts.tangent_scale
        )));
    }
    if opts.rings > 1024
        || opts
            .ring_vertices
            .is_some_and(|n| !(3..=1 << 20).contains(&n))
    {
        return Err(Error::InvalidArgument(
            "rings ≤ 1024 and 3 ≤ ring_vertices ≤ 2^20".into(),
        ));
    }
    let side_a = Side::new(a, "a")?;
    let side_b = Side::new(b, "b")?;
    // The bridge runs along a's loop direction; its edges on b's ring run the other way round than b's own
    // boundary edges, so b's loop is read reversed.
    let loop_a = side_a.boundary.clone();
    let loop_b: Vec<u32> = side_b.boundary.iter().rev().copied().collect();
    let (curve_a, tangent_a, params_a) = side_a.fit(&loop_a)?;
    let (curve_b, tangent_b, params_b) = side_b.fit(&loop_b)?;
    let offset = untwist(&curve_a, &curve_b);

    let ring_n = opts.ring_vertices.unwrap_or(loop_a.len().max(loop_b.len()));
    let base_b = a.positions.len() as u32;
    let first_new = base_b as usize + b.positions.len();
    let mut positions: Vec<[f32; 3]> = Vec::with_capacity(first_new + ring_n * opts.rings);
    positions.extend_from_slice(a.positions);
    positions.extend_from_slice(b.positions);
    let mut triangles: Vec<[u32; 3]> =
        Vec::with_capacity(a.triangles.len() + b.triangles.len() + 2 * ring_n * (opts.rings + 1));
    triangles.extend_from_slice(a.triangles);
    triangles.extend(b.triangles.iter().map(|t| t.map(|v| v + base_b)));
    let first_bridge_triangle = triangles.len();

    // Ring 0 is a's boundary at its own parameters; the last ring is b's boundary at its parameters shifted by
    // the offset; the rings between are sampled from the blend at uniform s.
    let mut rings: Vec<(Vec<u32>, Vec<f64>)> = vec![(loop_a.clone(), params_a)];
    let s_ring: Vec<f64> = (0..ring_n).map(|j| j as f64 / ring_n as f64).collect();
    for r in 1..=opts.rings {
        let w = r as f64 / (opts.rings + 1) as f64;
        let start = positions.len() as u32;
        for &s in &s_ring {
            let pa = curve_a.point(s);
            let pb = curve_b.point(s + offset);
            let ta = normalize(&tangent_a.point(s));
            let tb = normalize(&tangent_b.point(s + offset));
            let lambda = opts.tangent_scale * dist(&pa, &pb);
            let (h00, h10, h01, h11) = hermite(w);
            let p: [f64; 3] = std::array::from_fn(|k| {
                h00 * pa[k] + h10 * lambda * ta[k] + h01 * pb[k] - h11 * lambda * tb[k]
            });
            positions.push(p.map(|x| x as f32));
        }
        rings.push(((start..start + ring_n as u32).collect(), s_ring.clone()));
    }
    let shifted_b: Vec<f64> = params_b
        .iter()
        .map(|&s| (s - offset).rem_euclid(1.0))
        .collect();
    rings.push((loop_b.iter().map(|&v| v + base_b).collect(), shifted_b));
    for pair in rings.windows(2) {
        zip_rings(&pair[0], &pair[1], &mut triangles);
    }
    Ok(Stitched {
        positions,
        bridge_vertices: first_new..first_new + ring_n * opts.rings,
        bridge_triangles: first_bridge_triangle..triangles.len(),
        triangles,
        curve_a,
        curve_b,
        offset,
    })
}

/// A validated side: the boundary in the direction of its triangles, and the mesh's third vertex opposite each
/// boundary edge (to tell the surface's direction at the boundary).
struct Side<'a> {
    positions: &'a [[f32; 3]],
    boundary: Vec<u32>,
    /// For boundary edge `(v, next)`: the third vertex of its triangle.
    opposite: HashMap<(u32, u32), u32>,
}

impl<'a> Side<'a> {
    fn new(s: &OpenPart<'a>, name: &str) -> Result<Self> {
        let nv = s.positions.len();
        if s.boundary.len() < 4 {
            return Err(Error::TooFewPoints {
                what: "stitch boundary loop",
                need: 4,
                got: s.boundary.len(),
            });
        }
        if let Some(i) = s
            .positions
            .iter()
            .position(|p| p.iter().any(|c| !c.is_finite()))
        {
            return Err(Error::NonFinite {
                what: "mesh positions",
                index: i,
            });
        }
        if s.boundary.iter().any(|&v| v as usize >= nv) {
            return Err(Error::Mesh(format!(
                "side {name}: boundary index beyond {nv} vertices"
            )));
        }
        let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
        for (t, tri) in s.triangles.iter().enumerate() {
            if tri.iter().any(|&v| v as usize >= nv) {
                return Err(Error::Mesh(format!(
                    "side {name}: triangle {t} indexes beyond {nv} vertices"
                )));
            }
            for k in 0..3 {
                directed.insert((tri[k], tri[(k + 1) % 3]), tri[(k + 2) % 3]);
            }
        }
        let n = s.boundary.len();
        let edge = |i: usize| (s.boundary[i], s.boundary[(i + 1) % n]);
        let forward = (0..n).all(|i| {
            directed.contains_key(&edge(i)) && !directed.contains_key(&(edge(i).1, edge(i).0))
        });
        let backward = (0..n).all(|i| {
            directed.contains_key(&(edge(i).1, edge(i).0)) && !directed.contains_key(&edge(i))
        });
        let boundary: Vec<u32> = match (forward, backward) {
            (true, _) => s.boundary.to_vec(),
            (_, true) => s.boundary.iter().rev().copied().collect(),
            _ => {
                return Err(Error::Mesh(format!(
                    "side {name}: the loop is not an open boundary of the mesh (every consecutive pair must be an edge of exactly one triangle)"
                )))
            }
        };
        let opposite = (0..n)
            .map(|i| {
                let e = (boundary[i], boundary[(i + 1) % n]);
                (e, directed[&e])
            })
            .collect();
        Ok(Self {
            positions: s.positions,
            boundary,
            opposite,
        })
    }

    fn pos(&self, v: u32) -> [f64; 3] {
        self.positions[v as usize].map(f64::from)
    }

    /// Closed cubic B-splines through the loop's positions and through its outward tangents, with the
    /// parameters of the loop vertices. `order` is the loop as the bridge runs (the boundary or its reverse).
    fn fit(&self, order: &[u32]) -> Result<(Curve<3>, Curve<3>, Vec<f64>)> {
        let pts: Vec<[f64; 3]> = order.iter().map(|&v| self.pos(v)).collect();
        let u = parameters(&pts, Parameterization::Centripetal, true)?;
        let n = order.len();
        // Outward tangent at a boundary vertex: away from the opposite vertices of its two boundary edges,
        // perpendicular to the boundary.
        let tangents: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let v = order[i];
                let (prev, next) = (order[(i + n - 1) % n], order[(i + 1) % n]);
                let along = normalize(&sub(&self.pos(next), &self.pos(prev)));
                let mut inward = [0.0; 3];
                for e in [(prev, v), (v, prev), (v, next), (next, v)] {
                    if let Some(&o) = self.opposite.get(&e) {
                        let mid = scale(&crate::point::add(&self.pos(e.0), &self.pos(e.1)), 0.5);
                        let d = sub(&self.pos(o), &mid);
                        let perp = sub(&d, &scale(&along, dot(&d, &along)));
                        inward = crate::point::add(&inward, &normalize(&perp));
                    }
                }
                scale(&normalize(&inward), -1.0)
            })
            .collect();
        if let Some(i) = tangents.iter().position(|t| norm(t) == 0.0) {
            return Err(Error::Mesh(format!(
                "boundary vertex {} has no surface direction (degenerate triangles)",
                order[i]
            )));
        }
        let knots = interpolation_knots(&u, 3, true)?;
        let curve = interpolate_with(&pts, &u, knots.clone())?;
        let tangent = interpolate_with(&tangents, &u, knots)?;
        Ok((curve, tangent, u))
    }
}

/// The offset `φ` minimising `Σ |(A(s) − Ā) − (B(s + φ) − B̄)|²`: coarse scan then golden-section refinement.
fn untwist(a: &Curve<3>, b: &Curve<3>) -> f64 {
    const N: usize = 128;
    let s: Vec<f64> = (0..N).map(|j| j as f64 / N as f64).collect();
    let pa = a.points(&s);
    let centroid = |p: &[[f64; 3]]| {
        scale(
            &p.iter().fold([0.0; 3], |acc, x| crate::point::add(&acc, x)),
            1.0 / p.len() as f64,
        )
    };
    let ca = centroid(&pa);
    let cb = centroid(&b.points(&s));
    let cost = |phi: f64| -> f64 {
        s.iter()
            .zip(&pa)
            .map(|(&t, p)| {
                let q = sub(&b.point(t + phi), &cb);
                let d = sub(&sub(p, &ca), &q);
                dot(&d, &d)
            })
            .sum()
    };
    let best = (0..N)
        .map(|j| j as f64 / N as f64)
        .min_by(|&x, &y| cost(x).total_cmp(&cost(y)))
        .unwrap_or(0.0);
    let (mut lo, mut hi) = (best - 1.0 / N as f64, best + 1.0 / N as f64);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..30 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if cost(x1) < cost(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    (0.5 * (lo + hi)).rem_euclid(1.0)
}

/// Cubic Hermite basis `(h₀₀, h₁₀, h₀₁, h₁₁)` at `w ∈ [0, 1]`.
fn hermite(w: f64) -> (f64, f64, f64, f64) {
    let (w2, w3) = (w * w, w * w * w);
    (
        2.0 * w3 - 3.0 * w2 + 1.0,
        w3 - 2.0 * w2 + w,
        -2.0 * w3 + 3.0 * w2,
        w3 - w2,
    )
}

/// Triangulates the band between two closed rings (vertex ids with increasing cyclic parameters in `[0, 1)`),
/// advancing along whichever ring's next vertex comes first. Triangles use each lower-ring edge backwards and
/// each upper-ring edge forwards, matching the orientation of the bridge.
fn zip_rings(lower: &(Vec<u32>, Vec<f64>), upper: &(Vec<u32>, Vec<f64>), out: &mut Vec<[u32; 3]>) {
    let order = |params: &[f64]| {
        let start = (0..params.len())
            .min_by(|&x, &y| params[x].total_cmp(&params[y]))
            .unwrap_or(0);
        let n = params.len();
        (0..=n)
            .map(|k| {
                let i = (start + k) % n;
                // Unwrap the cyclic parameters into an increasing sequence.
                let lap = if k == n || params[i] < params[start] {
                    1.0
                } else {
                    0.0
                };
                (i, params[i] + lap)
            })
            .collect::<Vec<_>>()
    };
    let (lo, up) = (order(&lower.1), order(&upper.1));
    let (mut i, mut j) = (0, 0);
    while i + 1 < lo.len() || j + 1 < up.len() {
        let advance_lower = j + 1 >= up.len() || (i + 1 < lo.len() && lo[i + 1].1 <= up[j + 1].1);
        let (x, y) = (lower.0[lo[i].0], upper.0[up[j].0]);
        if advance_lower {
            out.push([lower.0[lo[i + 1].0], x, y]);
            i += 1;
        } else {
            out.push([x, y, upper.0[up[j + 1].0]]);
            j += 1;
        }
    }
}

/// Largest angle (radians) between the normals of triangles that share an edge, over the given triangles'
/// edges: a measure of how visible a seam is.
pub fn max_dihedral(positions: &[[f32; 3]], triangles: &[[u32; 3]], which: Range<usize>) -> f64 {
    let normal = |t: &[u32; 3]| {
        let p = t.map(|v| positions[v as usize].map(f64::from));
        normalize(&cross(&sub(&p[1], &p[0]), &sub(&p[2], &p[0])))
    };
    let mut by_edge: HashMap<(u32, u32), usize> = HashMap::new();
    for (k, t) in triangles.iter().enumerate() {
        for e in 0..3 {
            by_edge.insert((t[e], t[(e + 1) % 3]), k);
        }
    }
    let mut worst = 0.0f64;
    for t in &triangles[which] {
        for e in 0..3 {
            if let Some(&k) = by_edge.get(&(t[(e + 1) % 3], t[e])) {
                let c = dot(&normal(t), &normal(&triangles[k])).clamp(-1.0, 1.0);
                worst = worst.max(c.acos());
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A capped tube along z from `z0` to `z1`, radius `r`, open at the `open_top` end (or bottom), `n` around.
    pub(crate) fn open_tube(
        n: usize,
        rows: usize,
        r: f32,
        z0: f32,
        z1: f32,
        open_top: bool,
        twist: f32,
    ) -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
        let mut pos = Vec::new();
        for k in 0..rows {
            let z = z0 + (z1 - z0) * k as f32 / (rows - 1) as f32;
            for i in 0..n {
                let a = std::f32::consts::TAU * i as f32 / n as f32 + twist;
                pos.push([r * a.cos(), r * a.sin(), z]);
            }
        }
        let id = |k: usize, i: usize| (k * n + i % n) as u32;
        let mut tri = Vec::new();
        for k in 0..rows - 1 {
            for i in 0..n {
                tri.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
                tri.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
            }
        }
        // Cap the closed end with a fan around a centre vertex.
        let c = pos.len() as u32;
        if open_top {
            pos.push([0.0, 0.0, z0]);
            for i in 0..n {
                tri.push([c, id(0, i + 1), id(0, i)]);
            }
        } else {
            pos.push([0.0, 0.0, z1]);
            for i in 0..n {
                tri.push([c, id(rows - 1, i), id(rows - 1, i + 1)]);
            }
        }
        (pos, tri)
    }

    #[test]
    fn loops_of_an_open_tube() {
        let (pos, tri) = open_tube(12, 3, 1.0, 0.0, 1.0, true, 0.0);
        let loops = boundary_loops(&tri, pos.len()).unwrap();
        assert_eq!(loops.len(), 1);
        assert_eq!(loops[0].len(), 12);
        assert!(boundary_loops(&[[0, 1, 5]], 3).is_err());
        assert!(boundary_loops(&[[0, 1, 1]], 3).is_err());
        assert!(boundary_loops(&[[0, 1, 2], [0, 1, 3]], 4).is_err());
    }

    #[test]
    fn stitching_two_tubes_is_watertight_and_smooth() {
        // An "arm" open at its top end and a "hand" open at its bottom, with different vertex counts and a twist.
        let (pa, ta) = open_tube(24, 6, 0.05, -0.3, 0.0, true, 0.0);
        let (pb, tb) = open_tube(17, 5, 0.045, 0.04, 0.2, false, 0.4);
        let la = boundary_loops(&ta, pa.len()).unwrap().remove(0);
        let lb = boundary_loops(&tb, pb.len()).unwrap().remove(0);
        let out = stitch(
            &OpenPart {
                positions: &pa,
                triangles: &ta,
                boundary: &la,
            },
            &OpenPart {
                positions: &pb,
                triangles: &tb,
                boundary: &lb,
            },
            &StitchOptions::default(),
        )
        .unwrap();
        assert!(
            boundary_loops(&out.triangles, out.positions.len())
                .unwrap()
                .is_empty(),
            "not watertight"
        );
        // Both sides kept their vertices exactly: no gap at either seam.
        assert_eq!(&out.positions[..pa.len()], &pa[..]);
        assert_eq!(&out.positions[pa.len()..pa.len() + pb.len()], &pb[..]);
        // The bridge bends smoothly: no fold between neighbouring triangles.
        let worst = max_dihedral(&out.positions, &out.triangles, out.bridge_triangles.clone());
        // The tubes' own walls, away from their caps.
        let own = max_dihedral(&pa, &ta, 48..240).max(max_dihedral(&pb, &tb, 0..102));
        assert!(
            worst <= own,
            "the bridge folds ({worst} rad) more than the tubes themselves ({own} rad)"
        );
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]

        #[test]
        fn any_two_tubes_stitch_watertight(
            na in 6usize..40,
            nb in 6usize..40,
            twist in 0.0f32..6.3,
            gap in 0.005f32..0.2,
            rb in 0.02f32..0.08,
            rings in 0usize..6,
        ) {
            let (pa, ta) = open_tube(na, 4, 0.05, -0.3, 0.0, true, 0.0);
            let (pb, tb) = open_tube(nb, 4, rb, gap, gap + 0.2, false, twist);
            let la = boundary_loops(&ta, pa.len()).unwrap().remove(0);
            let lb = boundary_loops(&tb, pb.len()).unwrap().remove(0);
            let out = stitch(
                &OpenPart { positions: &pa, triangles: &ta, boundary: &la },
                &OpenPart { positions: &pb, triangles: &tb, boundary: &lb },
                &StitchOptions { rings, ..Default::default() },
            )
            .unwrap();
            proptest::prop_assert!(boundary_loops(&out.triangles, out.positions.len()).unwrap().is_empty());
            // The seam has no position gap: the bridge's end rings are the original boundary vertices.
            proptest::prop_assert_eq!(&out.positions[..pa.len()], &pa[..]);
            proptest::prop_assert!(out.positions.iter().all(|p| p.iter().all(|c| c.is_finite())));
        }
    }

    #[test]
    fn bad_stitch_input_is_reported() {
        let (pa, ta) = open_tube(8, 3, 1.0, 0.0, 1.0, true, 0.0);
        let short = [0u32, 1, 2];
        let s = OpenPart {
            positions: &pa,
            triangles: &ta,
            boundary: &short,
        };
        assert!(matches!(
            stitch(&s, &s, &StitchOptions::default()),
            Err(Error::TooFewPoints { .. })
        ));
        let not_boundary = [8u32, 9, 10, 11];
        let s = OpenPart {
            positions: &pa,
            triangles: &ta,
            boundary: &not_boundary,
        };
        assert!(matches!(
            stitch(&s, &s, &StitchOptions::default()),
            Err(Error::Mesh(_))
        ));
        let mut bad = pa.clone();
        bad[0][0] = f32::NAN;
        let lp = boundary_loops(&ta, pa.len()).unwrap().remove(0);
        let s = OpenPart {
            positions: &bad,
            triangles: &ta,
            boundary: &lp,
        };
        assert!(matches!(
            stitch(&s, &s, &StitchOptions::default()),
            Err(Error::NonFinite { .. })
        ));
    }
}
