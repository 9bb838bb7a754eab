//! Polygon-cage modelling for the built-in body: region extrusion and Catmull–Clark subdivision of a closed
//! manifold polygon mesh whose vertices carry attribute vectors (skinning weights) along with positions.

use std::collections::HashMap;

use glam::DVec3;

/// A closed polygon mesh; `attrs[v]` is a dense attribute vector subdivided like the positions.
pub(crate) struct Cage {
    pub pos: Vec<DVec3>,
    pub attrs: Vec<Vec<f64>>,
    pub faces: Vec<Vec<u32>>,
}

/// Where the ring of a region extrusion goes: an ellipse around `center` in the plane spanned by `u` and `w`.
pub(crate) struct Ring {
    pub center: DVec3,
    pub u: DVec3,
    pub w: DVec3,
    /// Half-axes along `u`; along `w` on its positive and negative side (front/back of a head, top/bottom of a foot).
    pub ru: f64,
    pub rw_pos: f64,
    pub rw_neg: f64,
    /// Skinning weights of the ring's vertices.
    pub attr: Vec<f64>,
    /// How far the patch's interior vertices bulge past the ring, along `u × w`.
    pub bulge: f64,
}

impl Ring {
    /// A circle-like ring (`rw_pos == rw_neg`).
    pub fn ellipse(center: DVec3, u: DVec3, w: DVec3, ru: f64, rw: f64, attr: Vec<f64>) -> Self {
        Self {
            center,
            u,
            w,
            ru,
            rw_pos: rw,
            rw_neg: rw,
            attr,
            bulge: 0.0,
        }
    }

    fn place(&self, angle: f64) -> DVec3 {
        let (s, c) = angle.sin_cos();
        let rw = if s >= 0.0 { self.rw_pos } else { self.rw_neg };
        self.center + self.u * (self.ru * c) + self.w * (rw * s)
    }
}

impl Cage {
    /// Boundary of a patch of faces as directed edges `(a, b)` in face winding order.
    fn boundary(&self, patch: &[usize]) -> Vec<(u32, u32)> {
        let mut directed = std::collections::HashSet::new();
        for &f in patch {
            let face = &self.faces[f];
            for i in 0..face.len() {
                directed.insert((face[i], face[(i + 1) % face.len()]));
            }
        }
        let mut edges: Vec<(u32, u32)> = directed
            .iter()
            .copied()
            .filter(|&(a, b)| !directed.contains(&(b, a)))
            .collect();
        edges.sort_unstable();
        edges
    }

    /// Extrudes a patch of faces: its boundary vertices are copied onto `ring` (keeping each vertex's angle about
    /// the old ring's centre), side quads join old and new ring, interior vertices move along with the patch.
    pub fn extrude(&mut self, patch: &[usize], ring: &Ring) {
        let edges = self.boundary(patch);
        let mut boundary: Vec<u32> = edges.iter().map(|e| e.0).collect();
        boundary.sort_unstable();
        boundary.dedup();
        let old_center = boundary
            .iter()
            .map(|&v| self.pos[v as usize])
            .sum::<DVec3>()
            / boundary.len() as f64;
        let mut copy = HashMap::new();
        for &v in &boundary {
            let d = self.pos[v as usize] - old_center;
            let angle = d.dot(ring.w).atan2(d.dot(ring.u));
            copy.insert(v, self.pos.len() as u32);
            self.pos.push(ring.place(angle));
            self.attrs.push(ring.attr.clone());
        }
        for &(a, b) in &edges {
            self.faces.push(vec![a, b, copy[&b], copy[&a]]);
        }
        let mut interior = Vec::new();
        for &f in patch {
            for v in self.faces[f].iter_mut() {
                match copy.get(v) {
                    Some(&c) => *v = c,
                    None => interior.push(*v),
                }
            }
        }
        interior.sort_unstable();
        interior.dedup();
        // Interior vertices keep their in-plane offset (scaled to the new ring) and bulge along the axis.
        let axis = ring.u.cross(ring.w).normalize();
        let (old_extent, new_extent) = (
            boundary
                .iter()
                .map(|&v| (self.pos[v as usize] - old_center).length())
                .fold(0.0f64, f64::max)
                .max(1e-9),
            ring.ru.max(ring.rw_pos).max(ring.rw_neg),
        );
        for v in interior {
            let d = self.pos[v as usize] - old_center;
            let (du, dw) = (d.dot(ring.u), d.dot(ring.w));
            let s = new_extent / old_extent;
            let radial = ((du * du + dw * dw).sqrt() * s / new_extent).min(1.0);
            self.pos[v as usize] = ring.center
                + ring.u * (du * s * 0.8)
                + ring.w * (dw * s * 0.8)
                + axis * ring.bulge * (1.0 - radial * radial);
            self.attrs[v as usize] = ring.attr.clone();
        }
    }

    /// One Catmull–Clark step (any polygons in, quads out). Vertices: old, then edge points, then face points.
    pub fn subdivide(&self) -> Cage {
        let nv = self.pos.len();
        let dim = self.attrs.first().map_or(0, Vec::len);
        let mut edge_index: HashMap<(u32, u32), usize> = HashMap::new();
        let mut edge_faces: Vec<[usize; 2]> = Vec::new();
        let mut edge_verts: Vec<(u32, u32)> = Vec::new();
        for (f, face) in self.faces.iter().enumerate() {
            for i in 0..face.len() {
                let (a, b) = (face[i], face[(i + 1) % face.len()]);
                let key = (a.min(b), a.max(b));
                match edge_index.get(&key) {
                    Some(&e) => edge_faces[e][1] = f,
                    None => {
                        edge_index.insert(key, edge_verts.len());
                        edge_verts.push(key);
                        edge_faces.push([f, usize::MAX]);
                    }
                }
            }
        }
        assert!(
            edge_faces.iter().all(|e| e[1] != usize::MAX),
            "cage is not closed"
        );
        let blend =
            |items: &[(usize, f64)], pos: &[DVec3], attrs: &[Vec<f64>]| -> (DVec3, Vec<f64>) {
                let mut p = DVec3::ZERO;
                let mut a = vec![0.0; dim];
                for &(i, w) in items {
                    p += pos[i] * w;
                    for (x, y) in a.iter_mut().zip(&attrs[i]) {
                        *x += w * y;
                    }
                }
                (p, a)
            };
        let mut face_pts = Vec::with_capacity(self.faces.len());
        for face in &self.faces {
            let w = 1.0 / face.len() as f64;
            let items: Vec<(usize, f64)> = face.iter().map(|&v| (v as usize, w)).collect();
            face_pts.push(blend(&items, &self.pos, &self.attrs));
        }
        let fp_pos: Vec<DVec3> = face_pts.iter().map(|f| f.0).collect();
        let fp_attr: Vec<Vec<f64>> = face_pts.iter().map(|f| f.1.clone()).collect();
        let mut edge_pts = Vec::with_capacity(edge_verts.len());
        for (e, &(a, b)) in edge_verts.iter().enumerate() {
            let (p0, a0) = blend(
                &[(a as usize, 0.5), (b as usize, 0.5)],
                &self.pos,
                &self.attrs,
            );
            let [f0, f1] = edge_faces[e];
            let (p1, a1) = blend(&[(f0, 0.5), (f1, 0.5)], &fp_pos, &fp_attr);
            let attr: Vec<f64> = a0.iter().zip(&a1).map(|(x, y)| 0.5 * (x + y)).collect();
            edge_pts.push(((p0 + p1) * 0.5, attr));
        }
        // Vertex points: (Q + 2R + (n − 3)P) / n.
        let mut vf: Vec<Vec<usize>> = vec![Vec::new(); nv];
        for (f, face) in self.faces.iter().enumerate() {
            for &v in face {
                vf[v as usize].push(f);
            }
        }
        let mut ve: Vec<Vec<usize>> = vec![Vec::new(); nv];
        for (e, &(a, b)) in edge_verts.iter().enumerate() {
            ve[a as usize].push(e);
            ve[b as usize].push(e);
        }
        let mut out = Cage {
            pos: Vec::with_capacity(nv + edge_verts.len() + self.faces.len()),
            attrs: Vec::with_capacity(nv + edge_verts.len() + self.faces.len()),
            faces: Vec::new(),
        };
        for v in 0..nv {
            let n = ve[v].len() as f64;
            let mut p = self.pos[v] * ((n - 3.0) / n);
            let mut a: Vec<f64> = self.attrs[v].iter().map(|x| x * (n - 3.0) / n).collect();
            let qf = 1.0 / (vf[v].len() as f64 * n);
            for &f in &vf[v] {
                p += fp_pos[f] * qf;
                for (x, y) in a.iter_mut().zip(&fp_attr[f]) {
                    *x += qf * y;
                }
            }
            let rf = 2.0 / (ve[v].len() as f64 * n);
            for &e in &ve[v] {
                let (i, j) = edge_verts[e];
                p += (self.pos[i as usize] + self.pos[j as usize]) * (0.5 * rf);
                for ((x, y), z) in a
                    .iter_mut()
                    .zip(&self.attrs[i as usize])
                    .zip(&self.attrs[j as usize])
                {
                    *x += 0.5 * rf * (y + z);
                }
            }
            out.pos.push(p);
            out.attrs.push(a);
        }
        for (p, a) in edge_pts {
            out.pos.push(p);
            out.attrs.push(a);
        }
        for (p, a) in face_pts {
            out.pos.push(p);
            out.attrs.push(a);
        }
        let edge_id = |a: u32, b: u32| (nv + edge_index[&(a.min(b), a.max(b))]) as u32;
        for (f, face) in self.faces.iter().enumerate() {
            let k = face.len();
            let fp = (nv + edge_verts.len() + f) as u32;
            for i in 0..k {
                let (prev, cur, next) = (face[(i + k - 1) % k], face[i], face[(i + 1) % k]);
                out.faces
                    .push(vec![cur, edge_id(cur, next), fp, edge_id(prev, cur)]);
            }
        }
        out
    }

    /// Two triangles per quad (all faces are quads after one subdivision step).
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let mut tris = Vec::with_capacity(self.faces.len() * 2);
        for f in &self.faces {
            for i in 1..f.len() - 1 {
                tris.push([f[0], f[i], f[i + 1]]);
            }
        }
        tris
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Cage {
        let pos = (0..8)
            .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let faces = vec![
            vec![0, 2, 3, 1],
            vec![4, 5, 7, 6],
            vec![0, 1, 5, 4],
            vec![2, 6, 7, 3],
            vec![0, 4, 6, 2],
            vec![1, 3, 7, 5],
        ];
        Cage {
            pos,
            attrs: vec![vec![1.0]; 8],
            faces,
        }
    }

    fn euler(c: &Cage) -> i64 {
        let mut edges = std::collections::HashSet::new();
        for f in &c.faces {
            for i in 0..f.len() {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                edges.insert((a.min(b), a.max(b)));
            }
        }
        c.pos.len() as i64 - edges.len() as i64 + c.faces.len() as i64
    }

    #[test]
    fn extrusion_and_subdivision_keep_a_closed_sphere() {
        let mut c = cube();
        let ring = Ring::ellipse(
            DVec3::new(0.5, 0.5, 2.0),
            DVec3::X,
            DVec3::Y,
            0.3,
            0.3,
            vec![1.0],
        );
        c.extrude(&[1], &ring);
        assert_eq!(euler(&c), 2);
        let s = c.subdivide().subdivide();
        assert_eq!(euler(&s), 2);
        // Attributes are affine combinations: a constant stays constant.
        assert!(s.attrs.iter().all(|a| (a[0] - 1.0).abs() < 1e-12));
    }
}
