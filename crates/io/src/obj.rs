//! Wavefront OBJ meshes: written here (positions, normals, UVs), read with `tobj` (triangulated, one index per
//! vertex).

use std::fmt::Write;

use crate::error::format_error;
use crate::{Error, Mesh, Result};

/// Writes `mesh` as OBJ text. UVs are written with OBJ's bottom-left origin (`v_obj = 1 − v`), matching
/// [`read_obj`], which flips them back.
///
/// # Errors
/// As [`Mesh::validate`].
pub fn obj_text(mesh: &Mesh) -> Result<String> {
    mesh.validate()?;
    let mut s = String::with_capacity(mesh.positions.len() * 40);
    s.push_str("# written by manikin-io\n");
    for p in &mesh.positions {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    if let Some(uv) = &mesh.uvs {
        for t in uv {
            let _ = writeln!(s, "vt {} {}", t[0], 1.0 - t[1]);
        }
    }
    if let Some(n) = &mesh.normals {
        for v in n {
            let _ = writeln!(s, "vn {} {} {}", v[0], v[1], v[2]);
        }
    }
    let (has_uv, has_n) = (mesh.uvs.is_some(), mesh.normals.is_some());
    for t in &mesh.triangles {
        s.push('f');
        for &i in t {
            let i = i + 1;
            let _ = match (has_uv, has_n) {
                (false, false) => write!(s, " {i}"),
                (true, false) => write!(s, " {i}/{i}"),
                (false, true) => write!(s, " {i}//{i}"),
                (true, true) => write!(s, " {i}/{i}/{i}"),
            };
        }
        s.push('\n');
    }
    Ok(s)
}

/// Writes `mesh` to an `.obj` file atomically.
///
/// # Errors
/// As [`Mesh::validate`]; [`Error::Io`] when the file cannot be written.
pub fn write_obj(path: impl AsRef<std::path::Path>, mesh: &Mesh) -> Result<()> {
    crate::write_atomic(path, obj_text(mesh)?.as_bytes())
}

/// Reads the first model of an `.obj` file as one indexed triangle mesh (vertices split where positions, UVs or
/// normals differ; UVs flipped to the top-left origin used by glTF and this crate).
///
/// # Errors
/// [`Error::Io`] when the file cannot be opened or read; [`Error::Format`] when `tobj` cannot parse it or it holds
/// no mesh; errors of [`Mesh::validate`] on what was read.
pub fn read_obj(path: impl AsRef<std::path::Path>) -> Result<Mesh> {
    let path = path.as_ref();
    let opts = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _) = tobj::load_obj(path, &opts).map_err(|e| match e {
        tobj::LoadError::OpenFileFailed | tobj::LoadError::ReadError => Error::Io {
            path: path.to_path_buf(),
            source: std::io::Error::other(e.to_string()),
        },
        e => format_error("OBJ", format!("{}: {e}", path.display())),
    })?;
    let m = &models
        .first()
        .ok_or_else(|| format_error("OBJ", format!("{}: no mesh", path.display())))?
        .mesh;
    let positions: Vec<[f32; 3]> = m
        .positions
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let n = positions.len();
    let normals = (m.normals.len() == 3 * n && n > 0).then(|| {
        m.normals
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect()
    });
    let uvs = (m.texcoords.len() == 2 * n && n > 0).then(|| {
        m.texcoords
            .chunks_exact(2)
            .map(|c| [c[0], 1.0 - c[1]])
            .collect()
    });
    let triangles = m
        .indices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let mesh = Mesh {
        positions,
        normals,
        uvs,
        triangles,
    };
    mesh.validate()?;
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_with_uvs_and_normals() {
        let mesh = Mesh {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.5],
                [1.0, 1.0, 0.25],
            ],
            normals: Some(vec![[0.0, 0.0, 1.0]; 4]),
            uvs: Some(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.75]]),
            triangles: vec![[0, 1, 2], [1, 3, 2]],
        };
        let dir = std::env::temp_dir().join(format!("manikin-io-obj-{}", std::process::id()));
        let path = dir.join("quad.obj");
        write_obj(&path, &mesh).unwrap();
        let back = read_obj(&path).unwrap();
        assert_eq!(back, mesh);
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(read_obj(dir.join("missing.obj")).is_err());
    }
}
