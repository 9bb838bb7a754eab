//! Texture completion on the mesh: the front image and the (predicted) back image are projected onto the
//! surface, each texel of the UV atlas taking the views that see its surface point (z-buffer visibility),
//! blended by how squarely each view faces the surface so the silhouette leaves no seam; texels no view sees
//! are filled from their neighbours.

use glam::{Vec2, Vec3};
use manikin_io::{Rgba, RgbaImage};

use crate::render::{raster, render, Frame, Shading, View};
use crate::{Error, Result};

/// An image seen from one side, with the orthographic frame it was taken in.
pub struct Projected<'a> {
    /// Which side.
    pub view: View,
    /// The image (RGBA; alpha 0 marks pixels without information).
    pub image: &'a RgbaImage,
    /// Its frame.
    pub frame: Frame,
}

/// The baked atlas and how it was covered.
#[derive(Clone, Debug)]
pub struct Atlas {
    /// The texture.
    pub image: RgbaImage,
    /// Fraction of the mesh's texels that some view saw (the rest were filled from neighbours).
    pub seen: f64,
}

fn sample(img: &RgbaImage, p: Vec2) -> Option<Vec3> {
    let (w, h) = (img.width() as i64, img.height() as i64);
    let (x, y) = (p.x - 0.5, p.y - 0.5);
    let (x0, y0) = (x.floor() as i64, y.floor() as i64);
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let mut acc = Vec3::ZERO;
    let mut wsum = 0.0;
    for (dx, dy, w8) in [
        (0, 0, (1.0 - fx) * (1.0 - fy)),
        (1, 0, fx * (1.0 - fy)),
        (0, 1, (1.0 - fx) * fy),
        (1, 1, fx * fy),
    ] {
        let (xi, yi) = (x0 + dx, y0 + dy);
        if xi < 0 || yi < 0 || xi >= w || yi >= h {
            continue;
        }
        let px = img.get_pixel(xi as u32, yi as u32).0;
        if px[3] == 0 {
            continue;
        }
        acc += Vec3::new(f32::from(px[0]), f32::from(px[1]), f32::from(px[2])) * w8;
        wsum += w8;
    }
    (wsum > 1e-6).then(|| acc / wsum)
}

/// Bakes `views` into a `width × height` atlas of the mesh's UV layout (`vt`, per-corner `ft`, UV origin top-left).
///
/// # Errors
/// [`Error::MeshShape`] when `ft` and `triangles` differ in length or an index is past `positions` or `vt`.
pub fn bake(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    vt: &[[f32; 2]],
    ft: &[[u32; 3]],
    views: &[Projected],
    width: u32,
    height: u32,
) -> Result<Atlas> {
    if ft.len() != triangles.len()
        || triangles
            .iter()
            .flatten()
            .any(|&i| i as usize >= positions.len())
        || ft.iter().flatten().any(|&i| i as usize >= vt.len())
    {
        return Err(Error::MeshShape("atlas triangles, UV triangles and UVs"));
    }
    // Visibility: each view's depth buffer of the mesh itself.
    let depth: Vec<Vec<f32>> = views
        .iter()
        .map(|v| {
            render(
                positions,
                triangles,
                &v.frame,
                v.view,
                Shading::Flat,
                &|_, _| Vec3::ONE,
            )
            .depth
        })
        .collect();
    let (w, h) = (width as usize, height as usize);
    let mut colour = vec![Vec3::ZERO; w * h];
    let mut state = vec![0u8; w * h]; // 0 outside the layout, 1 inside but unseen, 2 seen
    for (tri, uvt) in triangles.iter().zip(ft) {
        let p = tri.map(|i| positions[i as usize]);
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        let q = uvt.map(|i| {
            Vec2::new(
                vt[i as usize][0] * width as f32,
                vt[i as usize][1] * height as f32,
            )
        });
        // Texels a little outside the triangle too, so UV-island borders get colour (no dark seams).
        raster(q, w, h, 0.05, |x, y, [b0, b1, b2]| {
            let at = p[0] * b0 + p[1] * b1 + p[2] * b2;
            let (mut acc, mut wsum) = (Vec3::ZERO, 0.0f32);
            for (v, d) in views.iter().zip(&depth) {
                let facing = match v.view {
                    View::Front => n.z,
                    View::Back => -n.z,
                };
                if facing <= 0.0 {
                    continue;
                }
                let px = v.frame.project(at, v.view);
                let (ix, iy) = (px.x.floor() as i64, px.y.floor() as i64);
                let size = v.frame.size as i64;
                if ix < 0 || iy < 0 || ix >= size || iy >= size {
                    continue;
                }
                let nearest = d[(iy * size + ix) as usize];
                let tolerance = 2.0 * v.frame.span / v.frame.size as f32;
                if Frame::depth(at, v.view) < nearest - tolerance {
                    continue; // hidden behind a nearer surface
                }
                if let Some(c) = sample(v.image, px) {
                    let weight = facing * facing;
                    acc += c * weight;
                    wsum += weight;
                }
            }
            let i = y * w + x;
            if wsum > 0.0 {
                if state[i] < 2 {
                    colour[i] = acc / wsum;
                    state[i] = 2;
                }
            } else if state[i] == 0 {
                state[i] = 1;
            }
        });
    }
    let inside = state.iter().filter(|&&s| s > 0).count();
    let seen = state.iter().filter(|&&s| s == 2).count();
    // Fill unseen texels (and a border around the layout) from seen neighbours, ring by ring.
    for _ in 0..64 {
        let mut changed = false;
        let snapshot = state.clone();
        for y in 0..h {
            for x in 0..w {
                let i = y * w + x;
                if snapshot[i] == 2 {
                    continue;
                }
                let (mut acc, mut n) = (Vec3::ZERO, 0.0);
                for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (xx, yy) = (x as i64 + dx, y as i64 + dy);
                    if xx >= 0
                        && yy >= 0
                        && (xx as usize) < w
                        && (yy as usize) < h
                        && snapshot[yy as usize * w + xx as usize] == 2
                    {
                        acc += colour[yy as usize * w + xx as usize];
                        n += 1.0;
                    }
                }
                if n > 0.0 {
                    colour[i] = acc / n;
                    state[i] = 2;
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    let mut image = RgbaImage::new(width, height);
    for (i, c) in colour.iter().enumerate() {
        let c = c.clamp(Vec3::ZERO, Vec3::splat(255.0));
        image.put_pixel(
            (i % w) as u32,
            (i / w) as u32,
            Rgba([c.x.round() as u8, c.y.round() as u8, c.z.round() as u8, 255]),
        );
    }
    Ok(Atlas {
        image,
        seen: seen as f64 / inside.max(1) as f64,
    })
}
