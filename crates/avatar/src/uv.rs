//! The UV rule: the built-in body's front/back atlas for any mesh that carries template positions.

use std::collections::HashMap;

use manikin_smplx::builtin;

use crate::BodyMesh;

/// Per-corner UVs `(vt, ft)` of the built-in atlas for `mesh`: each triangle goes to the front or the back half
/// by its template normal (as the built-in body's own layout does), each corner to the point of that half under
/// its template position. New vertices (refined hands, seams) get UVs with no extra rule.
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
    let template = |v: u32| mesh.template(v as usize);
    let mut vt = Vec::new();
    // Lookups only: the numbering follows the triangles' order, never the map's.
    let mut index = HashMap::new();
    let ft = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(template);
            let back = (b - a).cross(c - a).z < 0.0;
            t.map(|v| {
                *index.entry((v, back)).or_insert_with(|| {
                    vt.push(builtin::uv_of_point(template(v).to_array(), back));
                    (vt.len() - 1) as u32
                })
            })
        })
        .collect();
    (vt, ft)
}
