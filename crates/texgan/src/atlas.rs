//! Texture completion on the mesh: the front image and the (predicted) back image are projected onto the
//! surface, each view first moved to where the body's outline best meets its mask, each texel of the UV atlas
//! taking only the views in which its surface point is the visible surface (z-buffer and triangle visibility),
//! away from occlusion and mask edges, blended by how squarely each view faces it so the silhouette leaves no
//! seam. Where a view sees a texel but refuses its sample for being at such an edge, the texel takes the
//! nearest trusted pixel of the same surface in that view. Surface no view sees is filled over the mesh, not
//! across the atlas: a harmonic
//! (smooth) continuation of the seen colours along the surface, from the mirrored twin where one was seen, and
//! within regions (the back of the head, a hand, a foot) when the caller marks them. Where the caller places the
//! surface around axes (a limb's, the torso's), an unseen texel there takes the seen texels nearest it on the
//! surface unrolled around its axis instead, so a stripe or a check carries on round a sleeve where one colour per
//! vertex would blur it.
//!
//! ```
//! use glam::Vec3;
//! use manikin_io::{Rgba, RgbaImage};
//! use manikin_texgan::atlas::{bake, Projected};
//! use manikin_texgan::render::{Frame, View};
//! // A unit square facing the front camera, its UVs covering the atlas, and a red front view.
//! let positions = [Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(-1.0, 1.0, 0.0)];
//! let triangles = [[0, 1, 2], [0, 2, 3]];
//! let vt = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
//! let front = RgbaImage::from_pixel(64, 64, Rgba([200, 30, 30, 255]));
//! let frame = Frame { x0: -1.5, y0: 1.5, span: 3.0, size: 64 };
//! let views = [Projected { view: View::Front, image: &front, frame }];
//! let atlas = bake(&positions, &triangles, &vt, &triangles, &views, 32, 32)?;
//! assert_eq!(atlas.image.get_pixel(16, 16).0, [200, 30, 30, 255]);
//! assert!(atlas.seen > 0.9);
//! # Ok::<(), manikin_texgan::Error>(())
//! ```

use std::collections::{HashMap, VecDeque};
use std::f32::consts::{PI, TAU};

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

/// How texels no view sees get their colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fill {
    /// A smooth continuation of the seen colours over the mesh surface (harmonic in the mesh's edge graph),
    /// respecting [`BakeOptions::regions`] and [`BakeOptions::mirror`]; texels take it by their barycentrics,
    /// so UV islands never leak into each other and nothing is stretched across the atlas.
    Surface,
    /// Ring by ring across the atlas from the nearest seen texels, at most 64 rings (fast, but leaves streaks
    /// over large unseen areas and ignores the surface).
    Rings,
}

/// A limb where the view's image shows it, found from the image itself (its keypoints) rather than from the
/// body baked onto: a capsule in the view's pixels (x right, y down). Inside it only the parts it names take
/// the view's colour. A fitted forearm that lies a few pixels off the photo's leaves the photo's forearm over
/// the torso behind it, and the torso would take the arm's colour there.
#[derive(Clone, Debug, PartialEq)]
pub struct Limb {
    /// One end of the limb's axis (an elbow), pixels.
    pub from: [f32; 2],
    /// The other end (a wrist), pixels.
    pub to: [f32; 2],
    /// How far the limb reaches from its axis, pixels.
    pub radius: f32,
    /// The parts ([`BakeOptions::parts`]) of the limb itself, which alone take their colour inside it.
    pub parts: Vec<u16>,
}

impl Limb {
    /// Whether pixel point `p` lies inside the capsule.
    fn covers(&self, p: Vec2) -> bool {
        let (a, b) = (Vec2::from(self.from), Vec2::from(self.to));
        let ab = b - a;
        let t = ((p - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
        p.distance(a + ab * t) <= self.radius
    }

    /// Whether it keeps part `part` (`None`: the mesh has no parts) from taking the colour at `p`.
    fn keeps_off(&self, part: Option<u16>, p: Vec2) -> bool {
        part.is_some_and(|q| !self.parts.contains(&q)) && self.covers(p)
    }
}

/// Where a vertex lies around an axis (a limb's or the torso's, in the body's rest frame), for the fill around
/// it ([`BakeOptions::around`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Around {
    /// Which axis (the vertices of one limb share one).
    pub axis: u16,
    /// How far along the axis, metres.
    pub along: f32,
    /// The angle around it, radians.
    pub angle: f32,
}

/// What a bake trusts and how it fills the rest. The per-vertex hints (`exclude`, `mirror`, `parts`,
/// `regions`, with `uniform` naming regions) are empty by default; the body assembly knows which vertices are heads, hands and limbs and sets
/// them (`manikin_avatar::bake::bake_options`).
#[derive(Clone, Debug, PartialEq)]
pub struct BakeOptions {
    /// Width of the band along occlusion edges (an arm in front of the torso: a depth jump, or parts side by
    /// side that do not meet on the mesh) in which a view's pixels are trusted less, as a fraction of the
    /// view's side: a fitted body never meets the photo exactly there, and a sample across such an edge takes
    /// the other surface's colour. The trust rises linearly from 0 at the edge to 1 at this distance; 0 turns
    /// the band off. The body's outline against the background is no such edge: beyond it lies no other
    /// surface, and what the photo shows there is the mask's business ([`BakeOptions::mask_erosion`]).
    pub edge_margin: f32,
    /// How far the view's mask (alpha > 0) is eroded, as a fraction of the view's side: pixels this close to
    /// the background are not used (a mask edge holds some background), unless their colour is the colour two
    /// pixels further in and beyond the erosion (then they show the surface, not a blend with the background).
    /// 0 turns it off.
    pub mask_erosion: f32,
    /// Each view is shifted by up to this (fraction of its side) to where the body's outline best meets the
    /// view's mask (largest intersection over union, to a tenth of a pixel): a fitted body sits a pixel or two
    /// off its photo, and every texel would take its neighbour's colour. 0 keeps the frames as given.
    pub align: f32,
    /// Views that face a surface point less squarely than this (cosine of the angle to the view direction)
    /// give it nothing: a grazing view smears one pixel over a long strip of surface.
    pub min_facing: f32,
    /// How unseen texels are filled.
    pub fill: Fill,
    /// Per view (in the order of the views), the vertices that view must not colour; an empty list or an empty
    /// entry excludes nothing.
    pub exclude: Vec<Vec<bool>>,
    /// Per vertex, its mirror twin (left ↔ right) whose seen colour it takes when no view sees it itself;
    /// empty for none.
    pub mirror: Vec<Option<u32>>,
    /// Per vertex, the surface part it belongs to (for a body: its main joint). Where a view shows two parts
    /// side by side that do not meet on the mesh (a forearm across the belly, even one that sinks into it),
    /// that is an occlusion edge like a depth jump. Empty: depth and outlines alone find the edges.
    pub parts: Vec<u16>,
    /// Per vertex, the region it belongs to: the fill reaches a vertex only from seen vertices of its own
    /// region (a region no view sees is filled from everything around it). Empty: one region.
    pub regions: Vec<u16>,
    /// Regions (values of `regions`) whose unseen surface takes one colour, the median of what the views saw of
    /// the region, instead of the smooth fill: a hand or a shoe is of one colour where it is not seen, and a
    /// few wrong samples on it (a ball held in the hand) must not spread over it. A vertex that took its mirror
    /// twin's colour keeps it; a region nothing saw keeps the smooth fill.
    pub uniform: Vec<u16>,
    /// Per view (in the order of the views), the limbs its image shows where they are ([`Limb`]); needs
    /// `parts`. Empty: the body baked onto alone says where its limbs are.
    pub limbs: Vec<Vec<Limb>>,
    /// Per vertex, where it lies around an axis ([`Around`]); empty, or `None` for a vertex, for none. An unseen
    /// texel whose corners share an axis is filled texel by texel from the seen texels nearest it on the surface
    /// unrolled round that axis: on its own ring (the same distance along the axis) either side, and in its
    /// column (the same angle) above and below, the nearer weighing more. A stripe or a check carries on around
    /// a sleeve, a trouser leg or the waist, where the fill over the mesh, one colour per vertex, blurs it.
    /// Texels whose ring and column saw too little keep the fill over the mesh.
    pub around: Vec<Option<Around>>,
}

impl Default for BakeOptions {
    fn default() -> Self {
        Self {
            edge_margin: 0.005,
            mask_erosion: 0.002,
            align: 0.01,
            min_facing: 0.05,
            fill: Fill::Surface,
            exclude: Vec::new(),
            mirror: Vec::new(),
            parts: Vec::new(),
            regions: Vec::new(),
            uniform: Vec::new(),
            limbs: Vec::new(),
            around: Vec::new(),
        }
    }
}

impl BakeOptions {
    /// Projection with visibility and facing weights only: no alignment, edge band or erosion, no grazing
    /// cut-off, ring fill.
    pub fn plain() -> Self {
        Self {
            edge_margin: 0.0,
            mask_erosion: 0.0,
            align: 0.0,
            min_facing: 0.0,
            fill: Fill::Rings,
            ..Self::default()
        }
    }
}

/// The baked atlas and how it was covered.
#[derive(Clone, Debug)]
pub struct Atlas {
    /// The texture.
    pub image: RgbaImage,
    /// Fraction of the mesh's texels that some view saw (the rest were filled).
    pub seen: f64,
    /// Share of the mesh's texel colour that comes from the fill: the mean of `1 − confidence`.
    pub fill_share: f64,
    /// Per texel (row-major), how much of its colour comes from the views (1) rather than from the fill (0);
    /// `None` outside the mesh's layout.
    pub confidence: Vec<Option<f32>>,
    /// How far each view was moved to meet the body's outline ([`BakeOptions::align`]), pixels (x right, y
    /// down in the view's image).
    pub shifts: Vec<[f32; 2]>,
}

/// A view facing a surface point this squarely (cosine squared: 72.5° from its normal) is trusted alone; less
/// squarely, its colour is blended with the fill in proportion.
const FULL_WEIGHT: f32 = 0.09;
/// Unseen atlas texels around the layout get colour this many rings out, so filtering and mipmaps at UV
/// island borders show no dark seams.
const BORDER_RINGS: usize = 8;
const CONF_FULL: f32 = 0.02;
/// A refused sample's texel takes the nearest trusted pixel of its surface in proportion to how near it is,
/// down to nothing this far (pixels of the view, over the surface in 3-D).
const NEARBY_PX: f32 = 7.0;
/// How many pixels inwards a mask's rim pixel is compared with what lies inside it, and how close (0–255, each
/// channel) its colour must be to count as the surface rather than a blend with the background.
const RIM_LOOK: usize = 2;
const RIM_AGREE: f32 = 12.0;

/// Views one bake takes: each texel records which views coloured it in one bit apiece.
const MAX_VIEWS: usize = 64;

/// View `k`'s bit in a texel's record of the views that coloured it.
fn view_bit(k: usize) -> u64 {
    1 << k
}

/// The 2 × 2 pixels a bilinear sample at `p` reads, with their weights.
fn footprint(p: Vec2) -> [(i64, i64, f32); 4] {
    let (x, y) = (p.x - 0.5, p.y - 0.5);
    let (x0, y0) = (x.floor() as i64, y.floor() as i64);
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    [
        (x0, y0, (1.0 - fx) * (1.0 - fy)),
        (x0 + 1, y0, fx * (1.0 - fy)),
        (x0, y0 + 1, (1.0 - fx) * fy),
        (x0 + 1, y0 + 1, fx * fy),
    ]
}

/// The bilinear colour at `p` from the pixels with information (alpha > 0).
fn sample(img: &RgbaImage, p: Vec2) -> Option<Vec3> {
    let (w, h) = (img.width() as i64, img.height() as i64);
    let mut acc = Vec3::ZERO;
    let mut wsum = 0.0;
    for (xi, yi, w8) in footprint(p) {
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

/// One view's depth and triangle buffers and, per pixel, how far to trust it: 0 on both sides of an occlusion
/// edge rising to 1 at the edge margin, and 0 within the erosion of the view's mask (its background and holes).
struct ViewBuffers {
    depth: Vec<f32>,
    /// The triangle seen at each pixel (`u32::MAX` for none).
    hit: Vec<u32>,
    trust: Vec<f32>,
    /// Per pixel of the body, the nearest pixel of the same surface with some trust (itself if it has some;
    /// reached without crossing an occlusion edge; `u32::MAX` for none): where a sample is refused, its fill
    /// comes from there. Empty when every pixel is trusted.
    source: Vec<u32>,
}

/// Which surface parts meet on the mesh (share an edge).
struct Meeting<'a> {
    parts: &'a [u16],
    pairs: std::collections::HashSet<(u16, u16)>,
}

impl<'a> Meeting<'a> {
    fn new(triangles: &[[u32; 3]], parts: &'a [u16]) -> Self {
        let mut pairs = std::collections::HashSet::new();
        if !parts.is_empty() {
            for t in triangles {
                for k in 0..3 {
                    let (a, b) = (parts[t[k] as usize], parts[t[(k + 1) % 3] as usize]);
                    pairs.insert((a.min(b), a.max(b)));
                }
            }
        }
        Self { parts, pairs }
    }

    /// The part a triangle belongs to (its first corner's).
    fn part(&self, triangles: &[[u32; 3]], t: u32) -> Option<u16> {
        (t != u32::MAX && !self.parts.is_empty())
            .then(|| self.parts[triangles[t as usize][0] as usize])
    }

    /// Whether two triangles belong to one part.
    fn same(&self, triangles: &[[u32; 3]], t: u32, u: u32) -> bool {
        matches!((self.part(triangles, t), self.part(triangles, u)), (Some(a), Some(b)) if a == b)
    }

    /// Whether two triangles seen side by side belong to parts that are not neighbours on the mesh.
    fn apart(&self, triangles: &[[u32; 3]], t: u32, u: u32) -> bool {
        match (self.part(triangles, t), self.part(triangles, u)) {
            (Some(a), Some(b)) => a != b && !self.pairs.contains(&(a.min(b), a.max(b))),
            _ => false,
        }
    }
}

fn view_buffers(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    v: &Projected,
    options: &BakeOptions,
    meeting: &Meeting,
) -> ViewBuffers {
    let drawn = render(
        positions,
        triangles,
        &v.frame,
        v.view,
        Shading::Flat,
        &|_, _| Vec3::ONE,
    );
    let (depth, hit): (Vec<f32>, Vec<u32>) =
        (drawn.depth, drawn.hits.iter().map(|h| h.0).collect());
    let n = v.frame.size as usize;
    let margin = options.edge_margin * n as f32;
    let erosion = options.mask_erosion * n as f32;
    if margin < 0.5 && erosion < 0.5 {
        return ViewBuffers {
            depth,
            hit,
            trust: vec![1.0; n * n],
            source: Vec::new(),
        };
    }
    // A jump of more than a few pixels' depth between neighbours is an occlusion edge, not a slope.
    let jump = 4.0 * v.frame.span / n as f32;
    let hole = |x: usize, y: usize| {
        (x as u32) >= v.image.width()
            || (y as u32) >= v.image.height()
            || v.image.get_pixel(x as u32, y as u32).0[3] == 0
    };
    // Neighbouring pixels on one stretch of surface show touching triangles or (given parts) one part,
    // however steep the slope; two surfaces meet at a jump in depth, or where parts that are no neighbours on
    // the mesh lie side by side.
    let split = |i: usize, j: usize| {
        let (a, b) = (hit[i], hit[j]);
        a != u32::MAX
            && b != u32::MAX
            && !touch(triangles, a, b)
            && (meeting.apart(triangles, a, b)
                || (!meeting.same(triangles, a, b) && (depth[i] - depth[j]).abs() > jump))
    };
    let mut to_edge = vec![f32::INFINITY; n * n];
    let mut to_hole = vec![f32::INFINITY; n * n];
    for y in 0..n {
        for x in 0..n {
            let i = y * n + x;
            if hole(x, y) {
                to_hole[i] = 0.0;
            }
            if (x + 1 < n && split(i, i + 1))
                || (y + 1 < n && split(i, i + n))
                || (x > 0 && split(i, i - 1))
                || (y > 0 && split(i, i - n))
            {
                to_edge[i] = 0.0;
            }
        }
    }
    chamfer(&mut to_edge, n);
    chamfer(&mut to_hole, n);
    let colour = |i: usize| {
        let (x, y) = ((i % n) as u32, (i / n) as u32);
        if x < v.image.width() && y < v.image.height() {
            let [r, g, b, _] = v.image.get_pixel(x, y).0;
            Vec3::new(f32::from(r), f32::from(g), f32::from(b))
        } else {
            Vec3::ZERO
        }
    };
    // A rim pixel whose colour continues the surface just inside it holds no background: the pixel
    // `RIM_LOOK` steps inwards (up the distance to the background) shows the same colour.
    let continues_inside = |i: usize| {
        let mut j = i;
        for _ in 0..RIM_LOOK {
            let (x, y) = ((j % n) as i64, (j / n) as i64);
            let next = (-1..=1)
                .flat_map(|dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
                .filter(|&(a, b)| a >= 0 && b >= 0 && a < n as i64 && b < n as i64)
                .map(|(a, b)| b as usize * n + a as usize)
                .max_by(|&a, &b| to_hole[a].total_cmp(&to_hole[b]));
            match next {
                Some(k) if to_hole[k] > to_hole[j] => j = k,
                _ => break,
            }
        }
        j != i
            && to_hole[j] > erosion.max(0.5)
            && (colour(i) - colour(j)).abs().max_element() <= RIM_AGREE
    };
    let trust = (0..n * n)
        .map(|i| {
            let (e, h) = (to_edge[i], to_hole[i]);
            let band = if margin < 0.5 {
                1.0
            } else {
                (e / margin).min(1.0)
            };
            // The pixels next to the background are 1 px from it: erosion by k pixels drops those up to k,
            // unless they show what lies inside them.
            let inside = if h > erosion.max(0.5) || (h > 0.0 && continues_inside(i)) {
                1.0
            } else {
                0.0
            };
            band * inside
        })
        .collect::<Vec<f32>>();
    // Farther than `NEARBY_PX` in the image is farther on the surface too: no source is needed there.
    let source = same_surface_sources(&depth, &trust, n, NEARBY_PX.ceil() as usize, split);
    ViewBuffers {
        depth,
        hit,
        trust,
        source,
    }
}

/// For each pixel of the drawn body, the nearest pixel with some trust (itself if it has some) reached in at
/// most `reach` steps through body pixels without crossing a `split` (an occlusion edge); `u32::MAX` for
/// none. A pixel trusted enough to give its own texel a sample is trusted enough to lend it to a neighbour.
fn same_surface_sources(
    depth: &[f32],
    trust: &[f32],
    n: usize,
    reach: usize,
    split: impl Fn(usize, usize) -> bool,
) -> Vec<u32> {
    let mut source = vec![u32::MAX; n * n];
    let mut steps = vec![0u16; n * n];
    let mut queue = VecDeque::new();
    for (i, &t) in trust.iter().enumerate() {
        if t > 0.0 && depth[i] > f32::NEG_INFINITY {
            source[i] = i as u32;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        if usize::from(steps[i]) >= reach {
            continue;
        }
        let (x, y) = (i % n, i / n);
        let next = [
            (x > 0).then(|| i - 1),
            (x + 1 < n).then(|| i + 1),
            (y > 0).then(|| i - n),
            (y + 1 < n).then(|| i + n),
        ];
        for j in next.into_iter().flatten() {
            if source[j] == u32::MAX && depth[j] > f32::NEG_INFINITY && !split(i, j) {
                source[j] = source[i];
                steps[j] = steps[i] + 1;
                queue.push_back(j);
            }
        }
    }
    source
}

/// Whether triangles `a` and `b` are one or share a corner (`u32::MAX`, no triangle, touches nothing).
fn touch(triangles: &[[u32; 3]], a: u32, b: u32) -> bool {
    a == b
        || (a != u32::MAX
            && b != u32::MAX
            && triangles[a as usize]
                .iter()
                .any(|v| triangles[b as usize].contains(v)))
}

/// Two-pass chamfer distance (1, √2) from the zero pixels of an `n × n` grid, in pixels.
fn chamfer(d: &mut [f32], n: usize) {
    const D: f32 = std::f32::consts::SQRT_2;
    for y in 0..n {
        for x in 0..n {
            let i = y * n + x;
            let mut v = d[i];
            if x > 0 {
                v = v.min(d[i - 1] + 1.0);
            }
            if y > 0 {
                v = v.min(d[i - n] + 1.0);
                if x > 0 {
                    v = v.min(d[i - n - 1] + D);
                }
                if x + 1 < n {
                    v = v.min(d[i - n + 1] + D);
                }
            }
            d[i] = v;
        }
    }
    for y in (0..n).rev() {
        for x in (0..n).rev() {
            let i = y * n + x;
            let mut v = d[i];
            if x + 1 < n {
                v = v.min(d[i + 1] + 1.0);
            }
            if y + 1 < n {
                v = v.min(d[i + n] + 1.0);
                if x + 1 < n {
                    v = v.min(d[i + n + 1] + D);
                }
                if x > 0 {
                    v = v.min(d[i + n - 1] + D);
                }
            }
            d[i] = v;
        }
    }
}

/// The shift (pixels, within `reach` of the view's side) that best lays the body's outline drawn in the
/// view's frame onto the view's mask (alpha > 0): the largest intersection over union over whole pixels, then
/// a parabola through the neighbours of the best for each axis.
fn best_shift(positions: &[Vec3], triangles: &[[u32; 3]], v: &Projected, reach: f32) -> Vec2 {
    let n = v.frame.size as usize;
    let r = (reach * n as f32).round() as i64;
    if r < 1 || v.image.width() as usize != n || v.image.height() as usize != n {
        return Vec2::ZERO;
    }
    let body = render(
        positions,
        triangles,
        &v.frame,
        v.view,
        Shading::Flat,
        &|_, _| Vec3::ONE,
    )
    .depth;
    let mask: Vec<bool> = v.image.pixels().map(|p| p.0[3] > 0).collect();
    let covered: Vec<(i64, i64)> = (0..n * n)
        .filter(|&i| body[i] > f32::NEG_INFINITY)
        .map(|i| ((i % n) as i64, (i / n) as i64))
        .collect();
    let in_mask = mask.iter().filter(|&&m| m).count() as f64;
    if covered.is_empty() || in_mask == 0.0 {
        return Vec2::ZERO;
    }
    let iou = |dx: i64, dy: i64| {
        let both = covered
            .iter()
            .filter(|&&(x, y)| {
                let (xx, yy) = (x + dx, y + dy);
                xx >= 0
                    && yy >= 0
                    && (xx as usize) < n
                    && (yy as usize) < n
                    && mask[yy as usize * n + xx as usize]
            })
            .count() as f64;
        both / (covered.len() as f64 + in_mask - both)
    };
    let side = (2 * r + 1) as usize;
    let scores: Vec<f64> = (0..side * side)
        .map(|k| iou(k as i64 % side as i64 - r, k as i64 / side as i64 - r))
        .collect();
    let at = |dx: i64, dy: i64| scores[((dy + r) * side as i64 + dx + r) as usize];
    let (mut bx, mut by) = (0i64, 0i64);
    for dy in -r..=r {
        for dx in -r..=r {
            // Ties keep the smaller shift: no move without a reason.
            if at(dx, dy) > at(bx, by) + 1e-9 {
                (bx, by) = (dx, dy);
            }
        }
    }
    let refine = |minus: f64, mid: f64, plus: f64| {
        let curve = minus - 2.0 * mid + plus;
        if curve < -1e-12 {
            (0.5 * (minus - plus) / curve).clamp(-0.5, 0.5)
        } else {
            0.0
        }
    };
    let fx = if bx.abs() < r {
        refine(at(bx - 1, by), at(bx, by), at(bx + 1, by))
    } else {
        0.0
    };
    let fy = if by.abs() < r {
        refine(at(bx, by - 1), at(bx, by), at(bx, by + 1))
    } else {
        0.0
    };
    let q = |v: f64| ((v * 10.0).round() / 10.0) as f32;
    Vec2::new(q(bx as f64 + fx), q(by as f64 + fy))
}

/// Area-weighted vertex normals.
fn vertex_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut n = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let p = t.map(|i| positions[i as usize]);
        let f = (p[1] - p[0]).cross(p[2] - p[0]);
        for &i in t {
            n[i as usize] += f;
        }
    }
    n.iter().map(|v| v.normalize_or_zero()).collect()
}

/// Bakes `views` into a `width × height` atlas of the mesh's UV layout (`vt`, per-corner `ft`, UV origin
/// top-left) with the default [`BakeOptions`].
///
/// # Errors
/// As [`bake_with`].
pub fn bake(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    vt: &[[f32; 2]],
    ft: &[[u32; 3]],
    views: &[Projected],
    width: u32,
    height: u32,
) -> Result<Atlas> {
    bake_with(
        positions,
        triangles,
        vt,
        ft,
        views,
        width,
        height,
        &BakeOptions::default(),
    )
}

/// Bakes `views` into a `width × height` atlas of the mesh's UV layout (`vt`, per-corner `ft`, UV origin
/// top-left) as `options` say.
///
/// # Errors
/// [`Error::MeshShape`] when `ft` and `triangles` differ in length, an index is past `positions` or `vt`, or a
/// per-vertex hint in `options` has another length than `positions` (or a twin past it);
/// [`Error::ImageSize`] for an empty atlas.
#[allow(clippy::too_many_arguments)]
pub fn bake_with(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    vt: &[[f32; 2]],
    ft: &[[u32; 3]],
    views: &[Projected],
    width: u32,
    height: u32,
    options: &BakeOptions,
) -> Result<Atlas> {
    let nv = positions.len();
    if ft.len() != triangles.len()
        || triangles.iter().flatten().any(|&i| i as usize >= nv)
        || ft.iter().flatten().any(|&i| i as usize >= vt.len())
    {
        return Err(Error::MeshShape("atlas triangles, UV triangles and UVs"));
    }
    let per_vertex = |len: usize| len == 0 || len == nv;
    if views.len() > MAX_VIEWS {
        return Err(Error::MeshShape("at most 64 views"));
    }
    if options.exclude.len() > views.len()
        || options.exclude.iter().any(|e| !per_vertex(e.len()))
        || !per_vertex(options.mirror.len())
        || options.mirror.iter().flatten().any(|&t| t as usize >= nv)
        || !per_vertex(options.regions.len())
        || !per_vertex(options.parts.len())
        || !per_vertex(options.around.len())
        || options.limbs.len() > views.len()
    {
        return Err(Error::MeshShape(
            "bake hints (exclude, mirror, parts, regions, limbs) and views or positions",
        ));
    }
    if options.limbs.iter().flatten().any(|l| {
        !(l.from.iter().chain(&l.to).all(|c| c.is_finite())
            && l.radius.is_finite()
            && l.radius >= 0.0)
    }) {
        return Err(Error::MeshShape("bake limbs: finite ends and a radius ≥ 0"));
    }
    if options
        .around
        .iter()
        .flatten()
        .any(|a| !(a.along.is_finite() && a.angle.is_finite()))
    {
        return Err(Error::MeshShape("bake axes: finite distances and angles"));
    }
    if width == 0 || height == 0 {
        return Err(Error::ImageSize {
            what: "atlas".into(),
            expected: "at least 1 × 1".into(),
            got: format!("{width} × {height}"),
        });
    }
    let shifts: Vec<Vec2> = views
        .iter()
        .map(|v| best_shift(positions, triangles, v, options.align))
        .collect();
    let views: Vec<Projected> = views
        .iter()
        .zip(&shifts)
        .map(|(v, &d)| Projected {
            view: v.view,
            image: v.image,
            frame: v.frame.moved(v.view, d.to_array()),
        })
        .collect();
    let meeting = Meeting::new(triangles, &options.parts);
    let buffers: Vec<ViewBuffers> = views
        .iter()
        .map(|v| view_buffers(positions, triangles, v, options, &meeting))
        .collect();
    let normals = vertex_normals(positions, triangles);
    let (w, h) = (width as usize, height as usize);

    // Each texel of the layout belongs to the triangle it lies deepest inside (texels a little outside a
    // triangle count too, so UV-island borders get colour).
    let mut owner = vec![(u32::MAX, [0.0f32; 3], f32::NEG_INFINITY); w * h];
    for (t, uvt) in ft.iter().enumerate() {
        let q = uvt.map(|i| Vec2::new(vt[i as usize][0] * w as f32, vt[i as usize][1] * h as f32));
        raster(q, w, h, 0.05, |x, y, b| {
            let inside = b[0].min(b[1]).min(b[2]);
            let o = &mut owner[y * w + x];
            if inside > o.2 {
                *o = (t as u32, b, inside);
            }
        });
    }

    // What the views see of each texel: a colour and how much to trust it.
    let mut colour = vec![Vec3::ZERO; w * h];
    let mut confidence: Vec<Option<f32>> = vec![None; w * h];
    // Where a view sees a texel but its sample is refused (an occlusion edge, the mask's rim), the colour of
    // the nearest trusted pixel of the same surface: the fill there, sharper than the one over the mesh.
    // With it, how much of the fill it takes: all of it at distance 0, falling to none at `NEARBY_PX` (farther
    // off, a copied pixel of a print is no likelier right than the smooth fill).
    let mut nearby: Vec<Option<(Vec3, f32)>> = vec![None; w * h];
    // Which views each texel's colour came from (one bit per view), so the fill keeps a view off the vertices
    // it is excluded from.
    let mut used = vec![0u64; w * h];
    for (i, &(t, b, _)) in owner.iter().enumerate() {
        if t == u32::MAX {
            continue;
        }
        let tri = triangles[t as usize];
        let at = on_triangle(positions, tri, b);
        let normal = on_triangle(&normals, tri, b).normalize_or_zero();
        let (mut acc, mut wsum, mut trusted) = (Vec3::ZERO, 0.0f32, 0.0f32);
        let (mut near, mut near_w, mut refused_w) = (Vec3::ZERO, 0.0f32, 0.0f32);
        for (k, (v, buf)) in views.iter().zip(&buffers).enumerate() {
            let facing = match v.view {
                View::Front => normal.z,
                View::Back => -normal.z,
            };
            if facing <= options.min_facing.max(0.0) {
                continue;
            }
            if let Some(ex) = options.exclude.get(k).filter(|e| !e.is_empty()) {
                let share: f32 = tri
                    .iter()
                    .zip(b)
                    .filter(|(&v, _)| ex[v as usize])
                    .map(|(_, bk)| bk)
                    .sum();
                if share > 0.5 {
                    continue;
                }
            }
            let px = v.frame.project(at, v.view);
            let size = v.frame.size as i64;
            let (ix, iy) = (px.x.floor() as i64, px.y.floor() as i64);
            if ix < 0 || iy < 0 || ix >= size || iy >= size {
                continue;
            }
            // Visible: the pixel shows this triangle or one touching it, or a surface of a neighbouring part
            // at about the same depth (an arm resting on the belly is a nearer surface).
            let pixel = (iy * size + ix) as usize;
            let shown = buf.hit[pixel];
            let touching = touch(triangles, shown, t);
            let tolerance = 1.5 * v.frame.span / v.frame.size as f32;
            if !touching
                && (Frame::depth(at, v.view) < buf.depth[pixel] - tolerance
                    || meeting.apart(triangles, shown, t))
            {
                continue; // hidden behind a nearer surface
            }
            let limbs = options.limbs.get(k).map_or(&[][..], Vec::as_slice);
            let part = meeting.part(triangles, t);
            if limbs.iter().any(|l| l.keeps_off(part, px)) {
                continue; // the image shows a limb there, whatever the body says
            }
            // The least trusted pixel of the drawn body the sample reads: a bilinear sample beside an edge
            // mixes across it. Pixels past the body's outline hold no other surface (the mask keeps the
            // background out).
            let trust = footprint(px)
                .iter()
                .map(|&(x, y, _)| (y.clamp(0, size - 1) * size + x.clamp(0, size - 1)) as usize)
                .filter(|&j| buf.depth[j] > f32::NEG_INFINITY)
                .map(|j| buf.trust[j])
                .fold(1.0f32, f32::min);
            if trust < 1.0 {
                refused_w += facing * facing;
                let from = buf.source.get(pixel).copied().unwrap_or(u32::MAX);
                if from != u32::MAX {
                    let (sx, sy) = (from % size as u32, from / size as u32);
                    let q = v.image.get_pixel(sx, sy).0;
                    // Near on the surface, not only in the image: at a grazing angle a few pixels inwards
                    // lie far along the surface.
                    let per_pixel = v.frame.size as f32 / v.frame.span;
                    let along = Vec3::new(
                        sx as f32 + 0.5 - px.x,
                        sy as f32 + 0.5 - px.y,
                        (buf.depth[from as usize] - Frame::depth(at, v.view)) * per_pixel,
                    );
                    let shown = buf.hit[from as usize];
                    let kin = meeting.parts.is_empty()
                        || touch(triangles, shown, t)
                        || meeting.same(triangles, shown, t);
                    let close = 1.0 - along.length() / NEARBY_PX;
                    let lent_at = Vec2::new(sx as f32 + 0.5, sy as f32 + 0.5);
                    let own = !limbs.iter().any(|l| l.keeps_off(part, lent_at));
                    if q[3] > 0 && kin && close > 0.0 && own {
                        let wk = facing * facing * close;
                        near += Vec3::new(f32::from(q[0]), f32::from(q[1]), f32::from(q[2])) * wk;
                        near_w += wk;
                    }
                }
            }
            if trust <= 0.0 {
                continue;
            }
            if let Some(c) = sample(v.image, px) {
                let weight = facing * facing * trust;
                acc += c * weight;
                wsum += weight;
                used[i] |= view_bit(k);
                trusted += (facing * facing / FULL_WEIGHT).min(1.0) * trust;
            }
        }
        if wsum > 0.0 {
            colour[i] = acc / wsum;
        }
        if near_w > 0.0 {
            nearby[i] = Some((near / near_w, near_w / refused_w));
        }
        confidence[i] = Some(match options.fill {
            Fill::Surface => (trusted / CONF_FULL).min(1.0),
            Fill::Rings => f32::from(u8::from(wsum > 0.0)),
        });
    }

    let inside = confidence.iter().flatten().count();
    let seen = confidence.iter().flatten().filter(|&&c| c > 0.0).count();
    let fill_share = confidence
        .iter()
        .flatten()
        .map(|&c| 1.0 - f64::from(c))
        .sum::<f64>();
    match options.fill {
        Fill::Surface => {
            let rings = Rings::new(
                &owner,
                (triangles, positions),
                &options.around,
                &colour,
                &confidence,
                texel_pitch(positions, triangles, vt, ft, w, h),
            );
            let filled = surface_fill(
                nv,
                triangles,
                &owner,
                (&colour, &used),
                &confidence,
                options,
            );
            for (i, &(t, b, _)) in owner.iter().enumerate() {
                let Some(c) = confidence[i].filter(|&c| c < 1.0) else {
                    continue;
                };
                let fill = rings.colour(i).unwrap_or_else(|| {
                    triangles[t as usize]
                        .iter()
                        .zip(b)
                        .map(|(&v, bk)| filled[v as usize] * bk.clamp(0.0, 1.0))
                        .sum::<Vec3>()
                        / b.iter().map(|bk| bk.clamp(0.0, 1.0)).sum::<f32>().max(1e-6)
                });
                let fill = match nearby[i] {
                    Some((near, k)) => near * k + fill * (1.0 - k),
                    None => fill,
                };
                colour[i] = colour[i] * c + fill * (1.0 - c);
            }
            let mut known: Vec<bool> = confidence.iter().map(Option::is_some).collect();
            grow_rings(&mut colour, &mut known, w, h, BORDER_RINGS);
        }
        Fill::Rings => {
            let mut known: Vec<bool> = confidence
                .iter()
                .map(|c| c.is_some_and(|c| c > 0.0))
                .collect();
            grow_rings(&mut colour, &mut known, w, h, 64);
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
        fill_share: fill_share / inside.max(1) as f64,
        confidence,
        shifts: shifts.iter().map(|d| d.to_array()).collect(),
    })
}

/// Where the point `b` (barycentrics) of triangle `tri` lies around its axis: `(axis, along, angle)`, when all
/// three corners lie around the same one (angles taken the short way round from the first corner's).
fn texel_around(around: &[Option<Around>], tri: [u32; 3], b: [f32; 3]) -> Option<(u16, f32, f32)> {
    let corners = tri.map(|v| around.get(v as usize).copied().flatten());
    let first = corners[0]?;
    let (mut along, mut angle) = (0.0, 0.0);
    for (corner, bk) in corners.iter().zip(b) {
        let a = corner.filter(|a| a.axis == first.axis)?;
        along += a.along * bk;
        angle += (first.angle + wrap_angle(a.angle - first.angle)) * bk;
    }
    Some((first.axis, along, wrap_angle(angle)))
}

/// An angle in [−π, π).
fn wrap_angle(a: f32) -> f32 {
    (a + PI).rem_euclid(TAU) - PI
}

/// The point `b` (barycentrics) of triangle `tri` of a per-vertex quantity `values`.
fn on_triangle(values: &[Vec3], tri: [u32; 3], b: [f32; 3]) -> Vec3 {
    tri.iter()
        .zip(b)
        .map(|(&v, bk)| values[v as usize] * bk)
        .sum()
}

/// The median of `values` (reordered), `None` when there are none.
fn median(values: &mut [f32]) -> Option<f32> {
    if values.is_empty() {
        return None;
    }
    let mid = values.len() / 2;
    Some(*values.select_nth_unstable_by(mid, f32::total_cmp).1)
}

/// The median side of a texel on the surface, metres.
fn texel_pitch(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    vt: &[[f32; 2]],
    ft: &[[u32; 3]],
    w: usize,
    h: usize,
) -> f32 {
    let mut ratios: Vec<f32> = triangles
        .iter()
        .zip(ft)
        .filter_map(|(t, uv)| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let [p, q, r] =
                uv.map(|i| Vec2::new(vt[i as usize][0] * w as f32, vt[i as usize][1] * h as f32));
            let texels = 0.5 * (q - p).perp_dot(r - p).abs();
            let metres = 0.5 * (b - a).cross(c - a).length();
            (texels > 1e-6 && metres.is_finite()).then(|| (metres / texels).sqrt())
        })
        .collect();
    median(&mut ratios).unwrap_or(0.0)
}

/// The seen texels around each axis ([`BakeOptions::around`]), on its surface unrolled: by ring (a slice of one
/// texel's pitch along the axis) sorted by angle, and by column (a slice of about one texel's pitch around it)
/// sorted by distance along it.
struct Rings {
    pitch: f32,
    /// Per texel, where it lies around its axis (`(axis, along, angle)`), if it does.
    places: Vec<Option<(u16, f32, f32)>>,
    /// Per axis and slice: the ring's radius (metres) and its seen texels' angles and colours.
    rings: HashMap<(u16, i64), (f32, Line)>,
    /// Per axis, how many columns go round it.
    columns_round: HashMap<u16, usize>,
    /// Per axis and column: its seen texels' distances along the axis and colours.
    columns: HashMap<(u16, i64), Line>,
}

/// The seen texels of a ring or a column: where each lies on it (the angle, or the distance along the axis) and
/// its colour, in order.
type Line = Vec<(f32, Vec3)>;

impl Rings {
    /// How many seen texels on either side of an unseen one each of its neighbours' colours is the mean of.
    const EACH_SIDE: usize = 2;

    fn new(
        owner: &[(u32, [f32; 3], f32)],
        (triangles, positions): (&[[u32; 3]], &[Vec3]),
        around: &[Option<Around>],
        colour: &[Vec3],
        confidence: &[Option<f32>],
        pitch: f32,
    ) -> Self {
        let mut rings = Self {
            pitch,
            places: Vec::new(),
            rings: HashMap::new(),
            columns_round: HashMap::new(),
            columns: HashMap::new(),
        };
        if around.is_empty() || pitch <= 0.0 {
            return rings;
        }
        rings.places = owner
            .iter()
            .zip(confidence)
            .map(|(&(t, b, _), c)| c.and_then(|_| texel_around(around, triangles[t as usize], b)))
            .collect();
        // A ring's radius: the mean distance of its texels from their middle.
        let at = |i: usize| {
            let (t, b, _) = owner[i];
            on_triangle(positions, triangles[t as usize], b)
        };
        let placed = || {
            rings
                .places
                .iter()
                .enumerate()
                .filter_map(|(i, p)| p.map(|p| (i, p)))
        };
        let mut middles: HashMap<(u16, i64), (Vec3, usize)> = HashMap::new();
        for (i, (axis, along, _)) in placed() {
            let m = middles.entry((axis, rings.slice(along))).or_default();
            m.0 += at(i);
            m.1 += 1;
        }
        let mut by_ring: HashMap<(u16, i64), (f32, Line)> = HashMap::new();
        for (i, (axis, along, angle)) in placed() {
            let key = (axis, rings.slice(along));
            let (sum, n) = middles[&key];
            let ring = by_ring.entry(key).or_default();
            ring.0 += at(i).distance(sum / n as f32) / n as f32;
            if confidence[i].is_some_and(|c| c >= 1.0) {
                ring.1.push((angle, colour[i]));
            }
        }
        // Columns about one pitch wide at the axis's typical radius.
        let mut radii: HashMap<u16, Vec<f32>> = HashMap::new();
        for (&(axis, _), &(r, _)) in &by_ring {
            radii.entry(axis).or_default().push(r);
        }
        let columns_round: HashMap<u16, usize> = radii
            .into_iter()
            .map(|(axis, mut r)| {
                let radius = median(&mut r).unwrap_or(0.0);
                (axis, ((TAU * radius / pitch).round() as usize).max(1))
            })
            .collect();
        let mut columns: HashMap<(u16, i64), Line> = HashMap::new();
        for (i, (axis, along, angle)) in placed() {
            if confidence[i].is_some_and(|c| c >= 1.0) {
                let column = Self::column(columns_round[&axis], angle);
                columns
                    .entry((axis, column))
                    .or_default()
                    .push((along, colour[i]));
            }
        }
        for (_, line) in by_ring.values_mut() {
            line.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        for line in columns.values_mut() {
            line.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        rings.rings = by_ring;
        rings.columns_round = columns_round;
        rings.columns = columns;
        rings
    }

    /// The ring of a texel `along` the axis.
    fn slice(&self, along: f32) -> i64 {
        (along / self.pitch).floor() as i64
    }

    /// The column of `angle` among `round` going round.
    fn column(round: usize, angle: f32) -> i64 {
        ((wrap_angle(angle) + PI) / TAU * round as f32).floor() as i64 % round as i64
    }

    /// The colour of texel `i` from the seen texels nearest it on the unrolled surface: on its ring either side
    /// (round the axis) and in its column either side (along it), each the mean of a few, weighted by how near
    /// each lies; `None` where it lies round no axis or neither saw enough.
    fn colour(&self, i: usize) -> Option<Vec3> {
        let (axis, along, angle) = self.places.get(i).copied().flatten()?;
        let mut sides: Vec<(Vec3, f32)> = Vec::with_capacity(4);
        let mean = |texels: &mut dyn Iterator<Item = Vec3>| {
            texels.take(Self::EACH_SIDE).sum::<Vec3>() / Self::EACH_SIDE as f32
        };
        if let Some((radius, ring)) = self.rings.get(&(axis, self.slice(along))) {
            let n = ring.len();
            if n >= 2 * Self::EACH_SIDE {
                let k = ring.partition_point(|&(a, _)| a < angle);
                let before = mean(&mut (0..n).map(|j| ring[(k + 2 * n - 1 - j) % n].1));
                let after = mean(&mut (0..n).map(|j| ring[(k + j) % n].1));
                let gap_before = (angle - ring[(k + n - 1) % n].0).rem_euclid(TAU) * radius;
                let gap_after = (ring[k % n].0 - angle).rem_euclid(TAU) * radius;
                sides.push((before, gap_before));
                sides.push((after, gap_after));
            }
        }
        let round = self.columns_round.get(&axis).copied().unwrap_or(1);
        if let Some(column) = self.columns.get(&(axis, Self::column(round, angle))) {
            let k = column.partition_point(|&(a, _)| a < along);
            if k >= Self::EACH_SIDE {
                let below = mean(&mut column[..k].iter().rev().map(|t| t.1));
                sides.push((below, along - column[k - 1].0));
            }
            if column.len() - k >= Self::EACH_SIDE {
                let above = mean(&mut column[k..].iter().map(|t| t.1));
                sides.push((above, column[k].0 - along));
            }
        }
        if sides.is_empty() {
            return None;
        }
        // Inverse distances: between two sides, the linear blend across the gap.
        let floor = 0.5 * self.pitch;
        let weights = sides.iter().map(|&(_, d)| 1.0 / d.max(floor));
        let total: f32 = weights.clone().sum();
        Some(
            sides
                .iter()
                .zip(weights)
                .map(|(&(c, _), wk)| c * wk)
                .sum::<Vec3>()
                / total,
        )
    }
}

/// The colour (RGB, 0–1) of `texture` at the point `bary` (barycentrics) of triangle `triangle` of a UV
/// layout (`vt`, per-corner `ft`, origin top-left), from the nearest texel: for rendering a baked mesh.
pub fn lookup(
    texture: &RgbaImage,
    vt: &[[f32; 2]],
    ft: &[[u32; 3]],
    triangle: u32,
    bary: [f32; 3],
) -> Vec3 {
    let (tw, th) = (texture.width() as f32, texture.height() as f32);
    let uv = ft[triangle as usize]
        .iter()
        .zip(bary)
        .fold(Vec2::ZERO, |acc, (&i, b)| {
            acc + Vec2::from(vt[i as usize]) * b
        });
    let (x, y) = (
        (uv.x * tw).clamp(0.0, tw - 1.0) as u32,
        (uv.y * th).clamp(0.0, th - 1.0) as u32,
    );
    let p = texture.get_pixel(x, y).0;
    Vec3::new(f32::from(p[0]), f32::from(p[1]), f32::from(p[2])) / 255.0
}

/// Colours every texel that is not `known` from its known 4-neighbours, ring by ring, at most `rings` times.
fn grow_rings(colour: &mut [Vec3], known: &mut [bool], w: usize, h: usize, rings: usize) {
    for _ in 0..rings {
        let snapshot = known.to_vec();
        let mut changed = false;
        for y in 0..h {
            for x in 0..w {
                let i = y * w + x;
                if snapshot[i] {
                    continue;
                }
                let (mut acc, mut n) = (Vec3::ZERO, 0.0);
                for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (xx, yy) = (x as i64 + dx, y as i64 + dy);
                    if xx >= 0 && yy >= 0 && (xx as usize) < w && (yy as usize) < h {
                        let j = yy as usize * w + xx as usize;
                        if snapshot[j] {
                            acc += colour[j];
                            n += 1.0;
                        }
                    }
                }
                if n > 0.0 {
                    colour[i] = acc / n;
                    known[i] = true;
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// The fill over the mesh: per-vertex colours where the views saw enough of a vertex's texels, the mirror
/// twin's colour where that one was seen, then a smooth (harmonic) continuation along the mesh edges within
/// each region, and across regions for a region nothing in it was seen. A vertex takes no colour from a view
/// [`BakeOptions::exclude`] keeps off it, even where a texel beside it took that view.
fn surface_fill(
    nv: usize,
    triangles: &[[u32; 3]],
    owner: &[(u32, [f32; 3], f32)],
    (colour, used): (&[Vec3], &[u64]),
    confidence: &[Option<f32>],
    options: &BakeOptions,
) -> Vec<Vec3> {
    // A view excluded from vertex `v` (the texel took it where its other corners allow it).
    let kept_off = |v: usize, used: u64| {
        options
            .exclude
            .iter()
            .enumerate()
            .any(|(k, ex)| used & view_bit(k) != 0 && ex.get(v).copied().unwrap_or(false))
    };
    // Seen colour per vertex from the texels around it.
    let mut acc = vec![Vec3::ZERO; nv];
    let mut weight = vec![0.0f32; nv];
    for (i, &(t, b, _)) in owner.iter().enumerate() {
        let Some(c) = confidence[i].filter(|&c| c > 0.0) else {
            continue;
        };
        for (&v, bk) in triangles[t as usize].iter().zip(b) {
            if kept_off(v as usize, used[i]) {
                continue;
            }
            let wk = c * bk.max(0.0);
            acc[v as usize] += colour[i] * wk;
            weight[v as usize] += wk;
        }
    }
    // A vertex is seen when about one fully trusted texel's worth of views lies on it.
    let seen: Vec<bool> = weight.iter().map(|&wv| wv >= 0.5).collect();
    let mut value: Vec<Vec3> = acc
        .iter()
        .zip(&weight)
        .map(|(a, &wv)| if wv > 0.0 { *a / wv } else { Vec3::ZERO })
        .collect();
    let mut fixed = seen.clone();
    for (v, twin) in options.mirror.iter().enumerate() {
        if let Some(t) = *twin {
            if !fixed[v] && seen[t as usize] {
                value[v] = value[t as usize];
                fixed[v] = true;
            }
        }
    }
    let region = |v: usize| options.regions.get(v).copied().unwrap_or(0);
    // Uniform regions: the median of their seen vertices' colours (per channel) wherever they were not seen,
    // fixed before the smooth fill so that the regions around them continue the median.
    for &r in &options.uniform {
        let mut seen_colours: Vec<Vec3> = (0..nv)
            .filter(|&v| seen[v] && region(v) == r)
            .map(|v| value[v])
            .collect();
        if seen_colours.is_empty() {
            continue;
        }
        let mid = seen_colours.len() / 2;
        let median = Vec3::from_array([0, 1, 2].map(|c| {
            seen_colours
                .select_nth_unstable_by(mid, |a, b| a[c].total_cmp(&b[c]))
                .1[c]
        }));
        for v in 0..nv {
            if !fixed[v] && region(v) == r {
                value[v] = median;
                fixed[v] = true;
            }
        }
    }
    // The mesh's edge graph (compressed rows).
    let mut degree = vec![0usize; nv + 1];
    for t in triangles {
        for k in 0..3 {
            degree[t[k] as usize + 1] += 2;
        }
    }
    for v in 0..nv {
        degree[v + 1] += degree[v];
    }
    let mut next = degree.clone();
    let mut neighbours = vec![0u32; degree[nv]];
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            neighbours[next[a as usize]] = b;
            next[a as usize] += 1;
            neighbours[next[b as usize]] = a;
            next[b as usize] += 1;
        }
    }
    let around = |v: usize| &neighbours[degree[v]..degree[v + 1]];

    // Start values: the nearest fixed vertex by edges, within the region first, then across regions.
    let mut assigned = fixed.clone();
    for within in [true, false] {
        let mut queue: VecDeque<usize> = (0..nv).filter(|&v| assigned[v]).collect();
        while let Some(v) = queue.pop_front() {
            for &u in around(v) {
                let u = u as usize;
                if !assigned[u] && (!within || region(u) == region(v)) {
                    value[u] = value[v];
                    assigned[u] = true;
                    queue.push_back(u);
                }
            }
        }
    }
    // Then relax to the harmonic continuation (Gauss–Seidel on the free vertices, within their regions where a
    // region has anything fixed in it).
    let mut region_fixed = std::collections::HashSet::new();
    for v in (0..nv).filter(|&v| fixed[v]) {
        region_fixed.insert(region(v));
    }
    let free: Vec<usize> = (0..nv).filter(|&v| !fixed[v] && assigned[v]).collect();
    for _ in 0..300 {
        let mut change = 0.0f32;
        for &v in &free {
            let own = region(v);
            let keep_within = region_fixed.contains(&own);
            let (mut sum, mut n) = (Vec3::ZERO, 0.0f32);
            for &u in around(v) {
                let u = u as usize;
                if assigned[u] && (!keep_within || region(u) == own) {
                    sum += value[u];
                    n += 1.0;
                }
            }
            if n > 0.0 {
                let new = sum / n;
                change = change.max((new - value[v]).abs().max_element());
                value[v] = new;
            }
        }
        if change < 0.05 {
            break;
        }
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The front view of [`strip`]'s strip: 120 px across 2.4 m, the strip in its middle.
    const STRIP_VIEW: Frame = Frame {
        x0: -1.2,
        y0: 1.2,
        span: 2.4,
        size: 120,
    };

    /// A strip of quads along x at z = 0 facing the front, with UVs spread over the atlas.
    fn strip(n: usize) -> (Vec<Vec3>, Vec<[u32; 3]>, Vec<[f32; 2]>) {
        let mut p = Vec::new();
        let mut uv = Vec::new();
        for i in 0..=n {
            for j in 0..=1 {
                let x = -1.0 + 2.0 * i as f32 / n as f32;
                p.push(Vec3::new(x, j as f32 * 0.5 - 0.25, 0.0));
                uv.push([i as f32 / n as f32, 1.0 - j as f32]);
            }
        }
        let mut t = Vec::new();
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
        (p, t, uv)
    }

    #[test]
    fn unseen_surface_is_filled_smoothly_between_what_was_seen() {
        // Left end red, right end blue, the middle third of the strip hidden (alpha 0) in the view.
        let (p, t, uv) = strip(30);
        let img = RgbaImage::from_fn(120, 120, |x, _| {
            if x < 43 {
                Rgba([255, 0, 0, 255])
            } else if x > 77 {
                Rgba([0, 0, 255, 255])
            } else {
                Rgba([0, 0, 0, 0])
            }
        });
        let views = [Projected {
            view: View::Front,
            image: &img,
            frame: STRIP_VIEW,
        }];
        let atlas = bake(&p, &t, &uv, &t, &views, 60, 8).unwrap();
        let red = |x: u32| f32::from(atlas.image.get_pixel(x, 4).0[0]);
        let blue = |x: u32| f32::from(atlas.image.get_pixel(x, 4).0[2]);
        // Seen ends keep their colours; the hidden middle runs from red to blue without a jump.
        assert!(red(3) > 250.0 && blue(56) > 250.0);
        let steps: Vec<f32> = (15..45).map(|x| (red(x + 1) - red(x)).abs()).collect();
        assert!(
            steps.iter().all(|&s| s < 40.0),
            "a jump in the fill: {steps:?}"
        );
        assert!(
            red(20) > red(30) && red(30) > red(40),
            "the fill runs red to blue"
        );
        assert!(atlas.seen < 0.8 && atlas.fill_share > 0.2);
    }

    /// A cylinder of radius 0.3 m around the y axis from y = −0.5 to 0.5 (48 segments around, rows 0.25 m apart),
    /// unrolled onto the atlas (angle across, height down), with each vertex's place around its axis.
    #[allow(clippy::type_complexity)]
    fn cylinder() -> (
        Vec<Vec3>,
        Vec<[u32; 3]>,
        Vec<[f32; 2]>,
        Vec<[u32; 3]>,
        Vec<Option<Around>>,
    ) {
        const AROUND: usize = 48;
        const ROWS: usize = 4;
        let (mut p, mut around, mut vt) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..=ROWS {
            let y = -0.5 + j as f32 / ROWS as f32;
            for i in 0..=AROUND {
                let angle = TAU * i as f32 / AROUND as f32;
                vt.push([i as f32 / AROUND as f32, 1.0 - j as f32 / ROWS as f32]);
                if i < AROUND {
                    p.push(Vec3::new(0.3 * angle.sin(), y, 0.3 * angle.cos()));
                    around.push(Some(Around {
                        axis: 0,
                        along: y,
                        angle: wrap_angle(angle),
                    }));
                }
            }
        }
        let (mut t, mut ft) = (Vec::new(), Vec::new());
        for j in 0..ROWS {
            for i in 0..AROUND {
                let v = |di: usize, dj: usize| ((j + dj) * AROUND + (i + di) % AROUND) as u32;
                let uv = |di: usize, dj: usize| ((j + dj) * (AROUND + 1) + i + di) as u32;
                t.push([v(0, 0), v(1, 0), v(1, 1)]);
                t.push([v(0, 0), v(1, 1), v(0, 1)]);
                ft.push([uv(0, 0), uv(1, 0), uv(1, 1)]);
                ft.push([uv(0, 0), uv(1, 1), uv(0, 1)]);
            }
        }
        (p, t, vt, ft, around)
    }

    /// Red and blue stripes 5 cm wide, by the place `s` across them (metres).
    fn stripe(s: f32) -> Vec3 {
        if (s / 0.1).rem_euclid(1.0) < 0.5 {
            Vec3::new(230.0, 40.0, 40.0)
        } else {
            Vec3::new(30.0, 60.0, 220.0)
        }
    }

    /// The [`cylinder`] seen by `views` of one image (`paint` at each point `(x, y)` of the frame, metres, or
    /// nothing), baked into a 192 × 80 atlas with and without its axis: the error (RMS, 0–255) over the texels
    /// no view saw for which `truth` (at each texel's angle and height) gives a colour, with its axis and
    /// without, and how many texels it counted.
    fn unseen_error(
        views: &[View],
        paint: impl Fn(f32, f32) -> Option<Vec3>,
        truth: impl Fn(f32, f32) -> Option<Vec3>,
    ) -> (f32, f32, usize) {
        let (p, t, vt, ft, around) = cylinder();
        let frame = Frame {
            x0: -0.6,
            y0: 0.6,
            span: 1.2,
            size: 120,
        };
        let img = RgbaImage::from_fn(120, 120, |x, y| {
            let (wx, wy) = (
                -0.6 + (x as f32 + 0.5) * 0.01,
                0.6 - (y as f32 + 0.5) * 0.01,
            );
            match paint(wx, wy) {
                Some(c) => Rgba([c.x as u8, c.y as u8, c.z as u8, 255]),
                None => Rgba([0, 0, 0, 0]),
            }
        });
        let views: Vec<Projected> = views
            .iter()
            .map(|&view| Projected {
                view,
                image: &img,
                frame,
            })
            .collect();
        let (w, h) = (192u32, 80u32);
        let error = |around: Vec<Option<Around>>| {
            let options = BakeOptions {
                around,
                ..BakeOptions::default()
            };
            let atlas = bake_with(&p, &t, &vt, &ft, &views, w, h, &options).unwrap();
            let (mut sq, mut n) = (0.0f32, 0usize);
            for (i, c) in atlas.confidence.iter().enumerate() {
                let (x, y) = (i as u32 % w, i as u32 / w);
                let angle = TAU * (x as f32 + 0.5) / w as f32;
                let height = 0.5 - (y as f32 + 0.5) / h as f32;
                if let (Some(0.0), Some(want)) = (c, truth(angle, height)) {
                    let q = atlas.image.get_pixel(x, y).0;
                    let got = Vec3::new(f32::from(q[0]), f32::from(q[1]), f32::from(q[2]));
                    sq += (got - want).length_squared() / 3.0;
                    n += 1;
                }
            }
            ((sq / n.max(1) as f32).sqrt(), n)
        };
        let ((with, n), (without, _)) = (error(around), error(Vec::new()));
        (with, without, n)
    }

    #[test]
    fn stripes_carry_on_around_an_axis_where_no_view_sees_them() {
        // Horizontal stripes 5 cm wide; each view shows the cylinder's middle only (|x| < 0.18 m), so four bands
        // of 106° down its sides are unseen. The rows of vertices lie 0.25 m apart: one colour per vertex cannot
        // hold the stripes.
        let (with, without, n) = unseen_error(
            &[View::Front, View::Back],
            |x, y| (x.abs() < 0.18 && y.abs() < 0.5).then(|| stripe(y)),
            // The sides, away from the stripes' edges, where a texel straddles two.
            |angle, height| {
                let off_edge = ((height / 0.05).rem_euclid(1.0) - 0.5).abs() < 0.3;
                (angle.sin().abs() > 0.7 && off_edge).then(|| stripe(height))
            },
        );
        assert!(n > 1000, "{n} unseen texels");
        println!("unseen stripes: RMS error {with:.1} around the axis, {without:.1} over the mesh");
        assert!(
            without > 50.0,
            "the fill over the mesh blurs the stripes: {without:.1}"
        );
        assert!(
            with < 10.0,
            "the stripes carry on around the axis: {with:.1}"
        );
    }

    #[test]
    fn stripes_carry_on_along_an_axis_across_a_band_no_view_sees() {
        // Upright stripes 5 cm wide across the front, and a band 20 cm high round the middle that no view shows
        // (as an arm across the belly hides it): the band takes its colours from above and below it, where the
        // ring round it saw nothing. The vertices lie 3.9 cm apart round the cylinder: too far for the stripes.
        let (with, without, n) = unseen_error(
            &[View::Front],
            |x, y| (x.abs() < 0.18 && y.abs() < 0.5 && y.abs() > 0.1).then(|| stripe(x)),
            // The band's front, away from the stripes' edges.
            |angle, height| {
                let across = 0.3 * angle.sin();
                let off_edge = ((across / 0.05).rem_euclid(1.0) - 0.5).abs() < 0.3;
                (angle.cos() > 0.85 && height.abs() < 0.08 && off_edge).then(|| stripe(across))
            },
        );
        assert!(n > 100, "{n} unseen texels");
        println!("a band unseen: RMS error {with:.1} along the axis, {without:.1} over the mesh");
        assert!(
            without > 30.0,
            "the fill over the mesh blurs the stripes: {without:.1}"
        );
        assert!(
            with < 10.0,
            "the stripes carry on along the axis: {with:.1}"
        );
    }

    #[test]
    fn a_uniform_region_takes_the_median_of_what_was_seen_of_it() {
        // The left third seen: mostly skin, a stripe of something held in the hand at the unseen side's edge.
        let (p, t, uv) = strip(30);
        let img = RgbaImage::from_fn(120, 120, |x, _| match x {
            0..30 => Rgba([220, 170, 140, 255]),
            30..43 => Rgba([40, 30, 20, 255]),
            _ => Rgba([0, 0, 0, 0]),
        });
        let views = [Projected {
            view: View::Front,
            image: &img,
            frame: STRIP_VIEW,
        }];
        let bake_at = |uniform: Vec<u16>| {
            let options = BakeOptions {
                uniform,
                ..BakeOptions::default()
            };
            bake_with(&p, &t, &uv, &t, &views, 60, 8, &options).unwrap()
        };
        let smooth = bake_at(Vec::new());
        let uniform = bake_at(vec![0]);
        let red = |a: &Atlas, x: u32| i32::from(a.image.get_pixel(x, 4).0[0]);
        // The smooth fill continues the dark stripe over the unseen part; the uniform region is skin there.
        assert!(red(&smooth, 50) < 100, "{}", red(&smooth, 50));
        assert!(
            (red(&uniform, 50) - 220).abs() <= 2,
            "{}",
            red(&uniform, 50)
        );
        // What was seen is kept.
        assert!((red(&uniform, 5) - 220).abs() <= 2 && red(&uniform, 18) < 60);
    }

    #[test]
    fn regions_and_mirror_twins_choose_where_the_fill_comes_from() {
        let (p, t, uv) = strip(20);
        // Only the leftmost quarter is seen, green.
        let img = RgbaImage::from_fn(120, 120, |x, _| {
            if x < 40 {
                Rgba([0, 255, 0, 255])
            } else {
                Rgba([0, 0, 0, 0])
            }
        });
        let views = [Projected {
            view: View::Front,
            image: &img,
            frame: STRIP_VIEW,
        }];
        let nv = p.len();
        // The right half is its own region, with no seen vertex in it except through its twins.
        let regions: Vec<u16> = p.iter().map(|q| u16::from(q.x > 0.0)).collect();
        let mirror: Vec<Option<u32>> = (0..nv)
            .map(|v| {
                let i = v / 2;
                Some((2 * (20 - i) + v % 2) as u32)
            })
            .collect();
        let opts = BakeOptions {
            regions,
            ..BakeOptions::default()
        };
        let atlas = bake_with(&p, &t, &uv, &t, &views, 40, 8, &opts).unwrap();
        // A region with nothing seen still takes the colour around it.
        assert!(atlas.image.get_pixel(36, 4).0[1] > 200);
        let blank = RgbaImage::from_pixel(120, 120, Rgba([0, 0, 0, 0]));
        fn both(img: &RgbaImage) -> Vec<Projected<'_>> {
            vec![Projected {
                view: View::Front,
                image: img,
                frame: STRIP_VIEW,
            }]
        }
        // Red seen on the right end: the left end's unseen vertices take their twins' red.
        let right = RgbaImage::from_fn(120, 120, |x, _| {
            if x > 100 {
                Rgba([255, 0, 0, 255])
            } else {
                Rgba([0, 0, 0, 0])
            }
        });
        let opts = BakeOptions {
            mirror,
            ..BakeOptions::default()
        };
        let atlas = bake_with(&p, &t, &uv, &t, &both(&right), 40, 8, &opts).unwrap();
        assert!(atlas.image.get_pixel(1, 4).0[0] > 200, "the twin's colour");
        // Nothing seen at all: no panic, everything from the (black) fill.
        let atlas = bake_with(&p, &t, &uv, &t, &both(&blank), 40, 8, &opts).unwrap();
        assert_eq!(atlas.seen, 0.0);
        // Hints of the wrong length are refused.
        let bad = BakeOptions {
            regions: vec![0; 3],
            ..BakeOptions::default()
        };
        assert!(matches!(
            bake_with(&p, &t, &uv, &t, &both(&blank), 40, 8, &bad),
            Err(Error::MeshShape(_))
        ));
    }

    #[test]
    fn samples_near_a_depth_edge_are_not_trusted() {
        // A front square at z = 0.5 half covering a back square at z = 0: the back square's texels just past
        // the front square's edge must not take the front square's colour.
        let sq = |x0: f32, x1: f32, z: f32| {
            [
                Vec3::new(x0, -1.0, z),
                Vec3::new(x1, -1.0, z),
                Vec3::new(x1, 1.0, z),
                Vec3::new(x0, 1.0, z),
            ]
        };
        let p: Vec<Vec3> = sq(-1.0, 1.0, 0.0)
            .into_iter()
            .chain(sq(-1.0, 0.0, 0.5))
            .collect();
        let t = vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]];
        // The back square fills the left half of the atlas, the front square the right half.
        let vt = vec![
            [0.0, 1.0],
            [0.5, 1.0],
            [0.5, 0.0],
            [0.0, 0.0],
            [0.5, 1.0],
            [1.0, 1.0],
            [1.0, 0.0],
            [0.5, 0.0],
        ];
        let frame = Frame {
            x0: -1.25,
            y0: 1.25,
            span: 2.5,
            size: 400,
        };
        // The photo's front square reaches one pixel further right than the mesh's (a fit off by a pixel):
        // the mesh's edge x = 0 lies at pixel 200.
        let img = RgbaImage::from_fn(400, 400, |x, _| {
            if x < 201 {
                Rgba([255, 255, 255, 255])
            } else {
                Rgba([0, 0, 0, 255])
            }
        });
        let views = [Projected {
            view: View::Front,
            image: &img,
            frame,
        }];
        let plain = bake_with(&p, &t, &vt, &t, &views, 800, 50, &BakeOptions::plain()).unwrap();
        let guarded = bake(&p, &t, &vt, &t, &views, 800, 50).unwrap();
        // The back square from x = −0.3 (hidden) to x = 0.03 (seen): u 0.175 to 0.2575.
        let white = |a: &Atlas| {
            (140..206)
                .map(|x| a.image.get_pixel(x, 25).0[0])
                .max()
                .unwrap()
        };
        assert!(
            white(&plain) > 100,
            "the plain bake takes the edge's colour"
        );
        assert!(white(&guarded) < 30, "{}", white(&guarded));

        // The front square's own texels at that edge are refused too; they take the nearest trusted pixel of
        // their surface (a white stripe along the edge), not the smooth fill of a mostly green square.
        let striped = RgbaImage::from_fn(400, 400, |x, _| match x {
            0..190 => Rgba([0, 255, 0, 255]),
            190..201 => Rgba([255, 255, 255, 255]),
            _ => Rgba([0, 0, 0, 255]),
        });
        let views = [Projected {
            view: View::Front,
            image: &striped,
            frame,
        }];
        let atlas = bake(&p, &t, &vt, &t, &views, 800, 50).unwrap();
        let i = 25 * 800 + 799;
        assert!(
            atlas.confidence[i].unwrap() < 1.0,
            "the edge texel is refused"
        );
        let red = atlas.image.get_pixel(799, 25).0[0];
        assert!(
            red > 120,
            "the stripe's white, not the square's green: {red}"
        );
    }

    /// Corners, triangles, UVs and the view of [`square_in_view`].
    type SquareInView = ([Vec3; 4], [[u32; 3]; 2], [[f32; 2]; 4], Frame);

    /// A 2 × 2 square facing the front, its UVs covering the atlas, and a 400² view that shows it at pixels 40
    /// to 360.
    fn square_in_view() -> SquareInView {
        let p = [
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(-1.0, 1.0, 0.0),
        ];
        let frame = Frame {
            x0: -1.25,
            y0: 1.25,
            span: 2.5,
            size: 400,
        };
        let vt = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
        (p, [[0, 1, 2], [0, 2, 3]], vt, frame)
    }

    #[test]
    fn a_limb_the_image_shows_keeps_other_parts_off_it() {
        // A square of part 0 facing the front (pixels 40 to 360 of the view); the image shows a limb of part 1
        // across its middle (a band 20 px high), which the mesh does not have.
        let (p, t, vt, frame) = square_in_view();
        let image = RgbaImage::from_fn(400, 400, |_, y| {
            if (190..210).contains(&y) {
                Rgba([255, 0, 0, 255])
            } else {
                Rgba([0, 255, 0, 255])
            }
        });
        let views = [Projected {
            view: View::Front,
            image: &image,
            frame,
        }];
        let limb = Limb {
            from: [0.0, 200.0],
            to: [400.0, 200.0],
            radius: 11.0,
            parts: vec![1],
        };
        let options = |parts: u16| BakeOptions {
            parts: vec![parts; 4],
            limbs: vec![vec![limb.clone()]],
            ..BakeOptions::default()
        };
        let red_texels = |a: &Atlas| a.image.pixels().filter(|q| q.0[0] > 100).count();
        // The square's own part: the limb's colour is its own there.
        let own = bake_with(&p, &t, &vt, &t, &views, 200, 200, &options(1)).unwrap();
        assert!(red_texels(&own) > 1000, "{}", red_texels(&own));
        // Another part: nothing of the limb, the band filled from the green around it.
        let other = bake_with(&p, &t, &vt, &t, &views, 200, 200, &options(0)).unwrap();
        assert_eq!(red_texels(&other), 0);
        assert_eq!(other.confidence[100 * 200 + 100], Some(0.0));
        assert_eq!(other.confidence[50 * 200 + 100], Some(1.0));
        // A limb without a size is refused, not baked.
        let mut bad = options(0);
        bad.limbs[0][0].radius = f32::NAN;
        assert!(bake_with(&p, &t, &vt, &t, &views, 200, 200, &bad).is_err());
    }

    #[test]
    fn the_outline_against_the_background_is_left_to_the_mask() {
        // A square facing the front (pixels 40 to 360 of the view), a red rim of 4 px along its left side; its
        // outermost pixel column either red too or, as in a photo, blended with the blue background.
        let (p, t, vt, frame) = square_in_view();
        let photo = |alpha_outside: u8, blended: bool| {
            RgbaImage::from_fn(400, 400, |x, _| match x {
                0..40 => Rgba([0, 0, 255, alpha_outside]),
                40 if blended => Rgba([128, 0, 128, 255]),
                40..44 => Rgba([255, 0, 0, 255]),
                _ => Rgba([0, 255, 0, 255]),
            })
        };
        // The photo's person reaches past the square's outline (a fit a little thin): the outline's texels
        // take their own pixels, with full trust, and nothing of the blue beyond.
        let wide = photo(255, false);
        let views = [Projected {
            view: View::Front,
            image: &wide,
            frame,
        }];
        let atlas = bake(&p, &t, &vt, &t, &views, 200, 200).unwrap();
        let i = 100 * 200;
        assert_eq!(atlas.confidence[i], Some(1.0));
        let [r, g, _, _] = atlas.image.get_pixel(0, 100).0;
        assert!(r > 200 && g < 40, "{:?}", atlas.image.get_pixel(0, 100).0);
        // The mask ends at the outline: its eroded rim (1.5 px here) gives nothing where it blends in the
        // background, and its own colour where it shows what lies inside it.
        let eroded = BakeOptions {
            mask_erosion: 1.5 / 400.0,
            ..BakeOptions::default()
        };
        let bake_tight = |blended: bool| {
            let tight = photo(0, blended);
            let views = [Projected {
                view: View::Front,
                image: &tight,
                frame,
            }];
            bake_with(&p, &t, &vt, &t, &views, 200, 200, &eroded).unwrap()
        };
        let atlas = bake_tight(true);
        assert!(
            atlas.confidence[i].unwrap() < 1.0,
            "the mask's blended rim is refused"
        );
        let atlas = bake_tight(false);
        assert_eq!(
            atlas.confidence[i],
            Some(1.0),
            "a rim that continues inside is kept"
        );
        let [r, g, b, _] = atlas.image.get_pixel(0, 100).0;
        assert!(r > 250 && g < 5 && b < 5, "{:?}", [r, g, b]);
    }
}
