//! A small z-buffer rasteriser: orthographic front and back views of a triangle mesh, each pixel coloured by a
//! function of the surface point (so procedural patterns stay sharp), Lambert-shaded, with a coverage mask.

use glam::{Vec2, Vec3};
use manikin_io::{Rgba, RgbaImage};

/// Which side the orthographic camera looks from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// From +Z, looking down −Z (the body's front; its left on the image's right).
    Front,
    /// From −Z, looking down +Z (the back, as seen from behind: the body's left on the image's left).
    Back,
}

/// An orthographic frame: world rectangle `[x0, x0 + span] × [y0 − span, y0]` onto a square image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// World x at the image's left edge (front view).
    pub x0: f32,
    /// World y at the image's top edge.
    pub y0: f32,
    /// World size of the image's side.
    pub span: f32,
    /// Image side in pixels.
    pub size: u32,
}

impl Frame {
    /// Depth of a world point toward the camera of `view` (larger is nearer).
    pub fn depth(p: Vec3, view: View) -> f32 {
        match view {
            View::Front => p.z,
            View::Back => -p.z,
        }
    }

    /// The square frame that fits `positions` with a margin of `margin` (fraction of the span) on each side.
    pub fn fit(positions: &[Vec3], size: u32, margin: f32) -> Self {
        let (lo, hi) = positions.iter().fold(
            (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
            |(a, b), p| (a.min(*p), b.max(*p)),
        );
        let span = (hi.x - lo.x).max(hi.y - lo.y) * (1.0 + 2.0 * margin);
        let c = (lo + hi) * 0.5;
        Self {
            x0: c.x - span / 2.0,
            y0: c.y + span / 2.0,
            span,
            size,
        }
    }

    /// The frame moved so that what `view` drew at pixel `p` lands at `p + by` (pixels, x right, y down).
    pub fn moved(&self, view: View, by: [f32; 2]) -> Self {
        let per_pixel = self.span / self.size as f32;
        let dx = match view {
            View::Front => -by[0],
            View::Back => by[0],
        };
        Self {
            x0: self.x0 + dx * per_pixel,
            y0: self.y0 + by[1] * per_pixel,
            ..*self
        }
    }

    /// Pixel coordinates (x right, y down, pixel centres at .5) of a world point seen from `view`.
    pub fn project(&self, p: Vec3, view: View) -> Vec2 {
        let s = self.size as f32 / self.span;
        let u = (p.x - self.x0) * s;
        let x = match view {
            View::Front => u,
            View::Back => self.size as f32 - u,
        };
        Vec2::new(x, (self.y0 - p.y) * s)
    }
}

/// One rendered view.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// Shaded colours (background transparent black).
    pub image: RgbaImage,
    /// 255 where the body covers the pixel, 0 elsewhere.
    pub mask: RgbaImage,
    /// For each pixel the triangle seen (`u32::MAX` for background) and its barycentrics: for texture
    /// projection.
    pub hits: Vec<(u32, [f32; 3])>,
    /// For each pixel the depth toward the camera of the surface seen (`−∞` for background).
    pub depth: Vec<f32>,
}

/// Calls `f(x, y, barycentrics)` for every pixel of a `w × h` grid whose centre lies in the 2-D triangle `q`
/// (barycentrics down to `−slack` count as inside, to grow the triangle a little).
pub fn raster(
    q: [Vec2; 3],
    w: usize,
    h: usize,
    slack: f32,
    mut f: impl FnMut(usize, usize, [f32; 3]),
) {
    let area = (q[1] - q[0]).perp_dot(q[2] - q[0]);
    if area.abs() < 1e-12 || w == 0 || h == 0 {
        return;
    }
    let lo = q[0].min(q[1]).min(q[2]).floor().max(Vec2::ZERO);
    let hi = q[0]
        .max(q[1])
        .max(q[2])
        .ceil()
        .min(Vec2::new(w as f32 - 1.0, h as f32 - 1.0));
    if lo.x > hi.x || lo.y > hi.y {
        return;
    }
    for y in lo.y as usize..=hi.y as usize {
        for x in lo.x as usize..=hi.x as usize {
            let c = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let b0 = (q[1] - c).perp_dot(q[2] - c) / area;
            let b1 = (q[2] - c).perp_dot(q[0] - c) / area;
            let b2 = 1.0 - b0 - b1;
            if b0 >= -slack && b1 >= -slack && b2 >= -slack {
                f(x, y, [b0, b1, b2]);
            }
        }
    }
}

/// How a rendered surface point's colour is shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// Lambert-shaded by a light from the camera side.
    Lit,
    /// The colour as given (an already shaded texture, a depth or label pass).
    Flat,
}

/// Renders `positions`/`triangles` seen from `view` in `frame`; `colour(triangle, barycentrics)` gives each
/// visible surface point's albedo (RGB 0–1), shaded as `shading` says.
pub fn render(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    frame: &Frame,
    view: View,
    shading: Shading,
    colour: &dyn Fn(u32, [f32; 3]) -> Vec3,
) -> Rendered {
    let n = frame.size as usize;
    let mut depth = vec![f32::NEG_INFINITY; n * n];
    let mut hits = vec![(u32::MAX, [0.0f32; 3]); n * n];
    // Depth toward the camera: +z for the front view, −z for the back.
    let toward = match view {
        View::Front => 1.0,
        View::Back => -1.0,
    };
    for (t, tri) in triangles.iter().enumerate() {
        let p = tri.map(|i| positions[i as usize]);
        let q = p.map(|v| frame.project(v, view));
        raster(q, n, n, 0.0, |x, y, [w0, w1, w2]| {
            let z = toward * (w0 * p[0].z + w1 * p[1].z + w2 * p[2].z);
            let i = y * n + x;
            if z > depth[i] {
                depth[i] = z;
                hits[i] = (t as u32, [w0, w1, w2]);
            }
        });
    }
    let light = Vec3::new(0.3 * toward, 0.5, 0.8 * toward).normalize();
    let mut image = RgbaImage::new(frame.size, frame.size);
    let mut mask = RgbaImage::new(frame.size, frame.size);
    for (i, &(t, b)) in hits.iter().enumerate() {
        let (x, y) = ((i % n) as u32, (i / n) as u32);
        if t == u32::MAX {
            mask.put_pixel(x, y, Rgba([0, 0, 0, 255]));
            continue;
        }
        let p = triangles[t as usize].map(|v| positions[v as usize]);
        let normal = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        let shade = if shading == Shading::Lit {
            0.35 + 0.65 * normal.dot(light).abs()
        } else {
            1.0
        };
        let c = (colour(t, b) * shade).clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
        image.put_pixel(
            x,
            y,
            Rgba([c.x.round() as u8, c.y.round() as u8, c.z.round() as u8, 255]),
        );
        mask.put_pixel(x, y, Rgba([255, 255, 255, 255]));
    }
    Rendered {
        image,
        mask,
        hits,
        depth,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_covers_its_pixels_and_the_nearer_face_wins() {
        // Two squares, one in front of the other, red behind, green in front (front view).
        let sq = |z: f32| {
            [
                Vec3::new(-1.0, -1.0, z),
                Vec3::new(1.0, -1.0, z),
                Vec3::new(1.0, 1.0, z),
                Vec3::new(-1.0, 1.0, z),
            ]
        };
        let positions: Vec<Vec3> = sq(0.0).into_iter().chain(sq(0.5)).collect();
        let triangles = vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]];
        let frame = Frame {
            x0: -2.0,
            y0: 2.0,
            span: 4.0,
            size: 16,
        };
        let colour = |t: u32, _: [f32; 3]| if t < 2 { Vec3::X } else { Vec3::Y };
        let front = render(
            &positions,
            &triangles,
            &frame,
            View::Front,
            Shading::Lit,
            &colour,
        );
        let px = front.image.get_pixel(8, 8).0;
        assert!(px[1] > 0 && px[0] == 0, "{px:?}");
        let back = render(
            &positions,
            &triangles,
            &frame,
            View::Back,
            Shading::Lit,
            &colour,
        );
        assert!(back.image.get_pixel(8, 8).0[0] > 0);
        let covered = front.mask.pixels().filter(|p| p.0[0] == 255).count();
        assert_eq!(covered, 64, "an 8 × 8 pixel square");
    }
}
