//! The neutral triangle mesh the formats exchange.

use crate::{Error, Result};

/// An indexed triangle mesh with optional per-vertex normals and UVs (UV origin top-left).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions (metres).
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per vertex.
    pub normals: Option<Vec<[f32; 3]>>,
    /// Texture coordinates, one per vertex.
    pub uvs: Option<Vec<[f32; 2]>>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Checks that attribute lengths match, indices are in range and coordinates are finite.
    ///
    /// # Errors
    /// [`Error::Shape`] when `normals` or `uvs` are not one per vertex; [`Error::Value`] on a triangle index out
    /// of range or a non-finite position, normal or UV.
    pub fn validate(&self) -> Result<()> {
        let n = self.positions.len();
        let attr = |what: &str, len: Option<usize>| match len {
            Some(l) if l != n => Err(Error::Shape {
                what: format!("mesh {what}"),
                expected: format!("{n} (one per vertex)"),
                got: l.to_string(),
            }),
            _ => Ok(()),
        };
        attr("normals", self.normals.as_ref().map(Vec::len))?;
        attr("uvs", self.uvs.as_ref().map(Vec::len))?;
        if let Some(t) = self
            .triangles
            .iter()
            .position(|t| t.iter().any(|&i| i as usize >= n))
        {
            return Err(Error::Value {
                what: "mesh triangles".into(),
                message: format!("triangle {t} indexes beyond {n} vertices"),
            });
        }
        let finite = self
            .positions
            .iter()
            .flatten()
            .chain(self.normals.iter().flatten().flatten());
        if finite
            .chain(self.uvs.iter().flatten().flatten())
            .any(|c| !c.is_finite())
        {
            return Err(Error::Value {
                what: "mesh".into(),
                message: "non-finite coordinate".into(),
            });
        }
        Ok(())
    }

    /// A mesh with one UV per vertex from a mesh whose UVs have their own indices (OBJ `vt`/`ft`, SMPL-X
    /// `vt`/`ft`): every distinct (position, UV) pair of the triangles becomes a vertex, so vertices on UV seams
    /// are split. Also returns, for every new vertex, the original vertex it copies (to carry skin weights and
    /// morph offsets over).
    ///
    /// # Errors
    /// [`Error::Shape`] when `uv_triangles` and `triangles` differ in length; [`Error::Value`] on an index out of
    /// range or a non-finite position or UV.
    pub fn split_uv_seams(
        positions: &[[f32; 3]],
        triangles: &[[u32; 3]],
        uvs: &[[f32; 2]],
        uv_triangles: &[[u32; 3]],
    ) -> Result<(Mesh, Vec<u32>)> {
        if triangles.len() != uv_triangles.len() {
            return Err(Error::Shape {
                what: "UV triangles".into(),
                expected: format!("{} (one per triangle)", triangles.len()),
                got: uv_triangles.len().to_string(),
            });
        }
        let bad = triangles
            .iter()
            .flatten()
            .any(|&i| i as usize >= positions.len())
            || uv_triangles
                .iter()
                .flatten()
                .any(|&i| i as usize >= uvs.len());
        if bad {
            return Err(Error::Value {
                what: "UV seam split".into(),
                message: "an index is out of range".into(),
            });
        }
        let mut index: std::collections::HashMap<(u32, u32), u32> =
            std::collections::HashMap::new();
        let (mut pos, mut uv, mut source) = (Vec::new(), Vec::new(), Vec::new());
        let mut tris = Vec::with_capacity(triangles.len());
        for (t, ut) in triangles.iter().zip(uv_triangles) {
            let mut out = [0u32; 3];
            for k in 0..3 {
                out[k] = *index.entry((t[k], ut[k])).or_insert_with(|| {
                    pos.push(positions[t[k] as usize]);
                    uv.push(uvs[ut[k] as usize]);
                    source.push(t[k]);
                    (pos.len() - 1) as u32
                });
            }
            tris.push(out);
        }
        let mesh = Mesh {
            positions: pos,
            normals: None,
            uvs: Some(uv),
            triangles: tris,
        };
        mesh.validate()?;
        Ok((mesh, source))
    }

    /// Area-weighted vertex normals (zero for vertices of no triangle).
    pub fn vertex_normals(&self) -> Vec<[f32; 3]> {
        vertex_normals(&self.positions, &self.triangles)
            .into_iter()
            .map(|n| n.to_array())
            .collect()
    }
}

/// Area-weighted unit vertex normals of a triangle mesh (zero for vertices of no triangle).
pub fn vertex_normals<P: Copy + Into<glam::Vec3>>(
    positions: &[P],
    triangles: &[[u32; 3]],
) -> Vec<glam::Vec3> {
    let mut acc = vec![glam::Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize].into());
        let n = (b - a).cross(c - a);
        for &i in t {
            acc[i as usize] += n;
        }
    }
    acc.into_iter().map(|n| n.normalize_or_zero()).collect()
}

/// One body for both precisions of the closest point on a triangle.
macro_rules! closest_on_triangle {
    ($(#[$doc:meta])* $name:ident, $v:ty, $s:ty) => {
        $(#[$doc])*
        pub fn $name(p: $v, a: $v, b: $v, c: $v) -> ($v, [$s; 3]) {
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
    };
}

closest_on_triangle!(
    /// The point of triangle `abc` closest to `p` and its barycentric coordinates (Ericson, *Real-Time
    /// Collision Detection*, 5.1.5). Degenerate triangles give a point of the triangle, never NaN from a
    /// zero-area face unless the input is NaN.
    closest_on_triangle,
    glam::Vec3,
    f32
);
closest_on_triangle!(
    /// [`closest_on_triangle`] in `f64`.
    closest_on_triangle_f64,
    glam::DVec3,
    f64
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seams_split_only_where_uvs_differ() {
        // Two triangles sharing an edge; the shared vertex 1 has two UVs (a seam), vertex 2 one.
        let positions = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        let triangles = [[0, 1, 2], [1, 3, 2]];
        let uvs = [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5], [0.6, 0.0], [0.6, 0.5]];
        let uv_triangles = [[0, 1, 2], [3, 4, 2]];
        let (mesh, source) =
            Mesh::split_uv_seams(&positions, &triangles, &uvs, &uv_triangles).unwrap();
        assert_eq!(mesh.positions.len(), 5);
        assert_eq!(source, vec![0, 1, 2, 1, 3]);
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [3, 4, 2]]);
        assert!(Mesh::split_uv_seams(&positions, &triangles, &uvs, &uv_triangles[..1]).is_err());
        assert!(Mesh::split_uv_seams(&positions, &[[0, 1, 9]], &uvs, &[[0, 1, 2]]).is_err());
    }

    #[test]
    fn closest_points_cover_vertices_edges_and_the_inside() {
        use glam::Vec3;
        let (a, b, c) = (Vec3::ZERO, Vec3::X, Vec3::Y);
        let cases = [
            (Vec3::new(-1.0, -1.0, 0.0), a, [1.0, 0.0, 0.0]),
            (Vec3::new(2.0, -0.5, 0.0), b, [0.0, 1.0, 0.0]),
            (
                Vec3::new(0.5, -1.0, 0.0),
                Vec3::new(0.5, 0.0, 0.0),
                [0.5, 0.5, 0.0],
            ),
            (
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.5, 0.5, 0.0),
                [0.0, 0.5, 0.5],
            ),
            (
                Vec3::new(0.25, 0.25, 3.0),
                Vec3::new(0.25, 0.25, 0.0),
                [0.5, 0.25, 0.25],
            ),
        ];
        for (p, want, bary) in cases {
            let (q, w) = closest_on_triangle(p, a, b, c);
            assert!(q.distance(want) < 1e-6, "{p}: {q} vs {want}");
            assert!(
                w.iter().zip(bary).all(|(x, y)| (x - y).abs() < 1e-6),
                "{p}: {w:?}"
            );
            let (q64, _) =
                closest_on_triangle_f64(p.as_dvec3(), a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
            assert!(q64.distance(want.as_dvec3()) < 1e-9);
        }
    }
}
