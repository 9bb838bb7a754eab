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
}
