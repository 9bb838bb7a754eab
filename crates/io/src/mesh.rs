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

    /// Area-weighted vertex normals (zero for vertices of no triangle).
    pub fn vertex_normals(&self) -> Vec<[f32; 3]> {
        let mut acc = vec![glam::Vec3::ZERO; self.positions.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| glam::Vec3::from(self.positions[i as usize]));
            let n = (b - a).cross(c - a);
            for &i in t {
                acc[i as usize] += n;
            }
        }
        acc.into_iter()
            .map(|n| n.normalize_or_zero().to_array())
            .collect()
    }
}
