//! The UV rule: an atlas for any mesh that carries template positions. The body is laid out front and back at
//! one scale in both directions; on an SMPL-X skeleton its arms are unrolled around their own axes and its hands
//! get charts of their own for their backs, palms and edges.

use std::collections::HashMap;
use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

use crate::bake::{
    L_ELBOW, L_HAND, L_SHOULDER, L_WRIST, R_ELBOW, R_HAND, R_SHOULDER, R_WRIST, SMPLX_JOINTS,
};
use crate::BodyMesh;

/// SMPL-X's wrists and finger joints, left then right (a mesh of any other skeleton has no arm or hand charts).
const HANDS: [(usize, std::ops::Range<usize>); 2] = [(L_WRIST, L_HAND), (R_WRIST, R_HAND)];
/// SMPL-X's upper arm and forearm joints, left then right.
const ARMS: [[usize; 2]; 2] = [[L_SHOULDER, L_ELBOW], [R_SHOULDER, R_ELBOW]];

/// The body's scale at most: a share of the atlas's side per metre, the same across and down (a taller body, or
/// one too wide for its halves beside the column, is laid out smaller).
const BODY_SCALE: f32 = 1.0 / 1.9;
/// The hands' scale against the body's: a little finer, for fingers a few texels thick.
const HAND_DENSITY: f32 = 1.1;
/// The share of the atlas's width kept for the column of arm and hand charts beside the body's halves.
const COLUMN: f32 = 0.36;
/// Empty atlas between two charts: 20 texels of a 512² atlas, room for the bake's border rings on both sides.
const GAP: f32 = 0.04;
/// Empty atlas around the edge.
const MARGIN: f32 = 0.02;

/// Which chart a triangle's corners go to.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
enum Chart {
    /// The front or the back half of the body's layout.
    Body { back: bool },
    /// An arm (0 left, 1 right), unrolled around its axis with the cut along its underside.
    Arm { side: usize },
    /// The back of a hand (`palm` false) or its palm, left (0) or right (1).
    Hand { side: usize, palm: bool },
    /// A hand's edges (thumb, little finger, fingertips) that face forwards (`back` false) or back.
    HandEdge { side: usize, back: bool },
}

impl Chart {
    /// Scale against the body's.
    fn density(self) -> f32 {
        match self {
            Chart::Hand { .. } | Chart::HandEdge { .. } => HAND_DENSITY,
            _ => 1.0,
        }
    }
}

/// What a vertex belongs to for the layout.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Piece {
    Body,
    Arm(usize),
    Hand(usize),
}

/// Per-corner UVs `(vt, ft)` of the built-in atlas for `mesh`: each corner gets the point of its chart under its
/// template position, so every body with the same template shares one layout. New vertices (refined hands,
/// seams) get UVs with no extra rule.
///
/// The left part of the atlas holds the body seen from the front and, beside it, from the back (mirrored, as
/// seen from behind), each triangle in the half its template normal faces. The scale is the same across as down,
/// so a face or a print keeps its proportions.
///
/// On an SMPL-X skeleton the arms and hands are charted apart, in the column on the right: each arm unrolled
/// around its own axis (the top of the arm down the chart's middle, the cut along its underside), so that its
/// top and underside, which a front view of the rest pose sees edge on, get as many texels as its front; each
/// hand in four pieces, seen from above (the back of the hand), from below (the palm), from the front and from
/// behind (its edges), at a little more than the body's texels per metre.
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
    let (vt, ft, _) = charted(mesh);
    (vt, ft)
}

/// A layout's UVs, per-corner UV indices and each triangle's chart.
type Charted = (Vec<[f32; 2]>, Vec<[u32; 3]>, Vec<Chart>);

/// [`uv_layout`] with each triangle's chart.
fn charted(mesh: &BodyMesh) -> Charted {
    let template = |v: u32| mesh.template(v as usize);
    let pieces = pieces(mesh);
    let arms = [0, 1].map(|side| {
        let points: Vec<Vec3> = (0..pieces.len())
            .filter(|&v| pieces[v] == Piece::Arm(side))
            .map(|v| mesh.template(v))
            .collect();
        Axis::fit(&points, if side == 0 { Vec3::X } else { Vec3::NEG_X })
    });
    // Each hand's extent at rest: x along the hand, y through it, z across it.
    let mut hand = [(Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)); 2];
    for (v, piece) in pieces.iter().enumerate() {
        if let Piece::Hand(s) = *piece {
            let p = mesh.template(v);
            hand[s] = (hand[s].0.min(p), hand[s].1.max(p));
        }
    }
    // Each corner's point on its chart, in metres: across the chart, then down it. Every chart shows its surface
    // as seen from outside, as the front half shows the front (never its mirror image).
    let local = |chart: Chart, p: Vec3, turn: f32| -> Vec2 {
        match chart {
            Chart::Body { back } => Vec2::new(if back { -p.x } else { p.x }, -p.y),
            Chart::Arm { side } => {
                let q = arms[side].unrolled(p, turn);
                // Out along the arm down the chart; the front towards the body's middle on the right arm and
                // away from it on the left.
                Vec2::new(if side == 0 { -q.x } else { q.x }, q.y)
            }
            Chart::Hand { side, palm } => {
                let (lo, hi) = hand[side];
                // Out along the hand down the chart, across it (front to back) across.
                let across = if palm == (side == 0) {
                    p.z - lo.z
                } else {
                    hi.z - p.z
                };
                let along = if side == 0 { p.x - lo.x } else { hi.x - p.x };
                Vec2::new(across, along)
            }
            Chart::HandEdge { side, back } => {
                let (lo, hi) = hand[side];
                let along = if back { hi.x - p.x } else { p.x - lo.x };
                Vec2::new(along, hi.y - p.y)
            }
        }
    };

    // Each UV's chart and point on it, in metres.
    let mut points: Vec<(Chart, Vec2)> = Vec::new();
    // A UV per vertex, chart and the turns an arm's angle was moved by to stay beside its triangle. Lookups only:
    // the numbering follows the triangles' order, never the map's.
    let mut index = HashMap::new();
    let mut charts = Vec::with_capacity(mesh.triangles.len());
    let ft = mesh
        .triangles
        .iter()
        .map(|t| {
            let corners = t.map(template);
            let chart = chart_of(t.map(|v| pieces[v as usize]), corners);
            charts.push(chart);
            // An arm's triangle across the cut: each corner's angle within half a turn of the triangle's.
            let centre = corners.iter().sum::<Vec3>() / 3.0;
            let turns = match chart {
                Chart::Arm { side } => {
                    let mid = arms[side].angle(centre);
                    corners.map(|p| ((mid - arms[side].angle(p)) / TAU).round() as i32)
                }
                _ => [0; 3],
            };
            [0, 1, 2].map(|k| {
                let v = t[k];
                *index.entry((v, chart, turns[k])).or_insert_with(|| {
                    points.push((chart, local(chart, template(v), turns[k] as f32)));
                    (points.len() - 1) as u32
                })
            })
        })
        .collect();

    let placed = place(&points);
    let vt = points
        .iter()
        .map(|(chart, p)| {
            let (origin, scale) = placed[chart];
            (origin + *p * scale).to_array()
        })
        .collect();
    (vt, ft, charts)
}

/// The chart of a triangle whose corners belong to `pieces` and lie at `corners` in the template.
fn chart_of(pieces: [Piece; 3], corners: [Vec3; 3]) -> Chart {
    let [a, b, c] = corners;
    let normal = (b - a).cross(c - a);
    let body = Chart::Body {
        back: normal.z < 0.0,
    };
    if pieces.contains(&Piece::Body) {
        return body;
    }
    let arm = pieces.iter().find_map(|p| match p {
        Piece::Arm(s) => Some(*s),
        _ => None,
    });
    match (arm, pieces[0]) {
        // Arm and wrist meet on the arm's chart.
        (Some(side), _)
            if pieces
                .iter()
                .all(|&p| p == Piece::Arm(side) || p == Piece::Hand(side)) =>
        {
            Chart::Arm { side }
        }
        (None, Piece::Hand(side)) if pieces.iter().all(|&p| p == pieces[0]) => {
            if normal.y.abs() > normal.z.abs() {
                Chart::Hand {
                    side,
                    palm: normal.y < 0.0,
                }
            } else {
                Chart::HandEdge {
                    side,
                    back: normal.z < 0.0,
                }
            }
        }
        // The two sides meet (they never do on a body at rest).
        _ => body,
    }
}

/// Where each chart's local metres go in the atlas: its origin and its scale (share of the atlas per metre).
/// The body's halves stand side by side on the left; the arms and hands fill the column beside them in rows,
/// all of them smaller alike when they would not fit.
fn place(points: &[(Chart, Vec2)]) -> HashMap<Chart, (Vec2, f32)> {
    let mut bounds: HashMap<Chart, (Vec2, Vec2)> = HashMap::new();
    for &(chart, p) in points {
        let b = bounds.entry(chart).or_insert((p, p));
        *b = (b.0.min(p), b.1.max(p));
    }
    let size = |c: &Chart| bounds[c].1 - bounds[c].0;
    let mut placed = HashMap::new();
    let halves = [false, true].map(|back| Chart::Body { back });
    let body_size = halves
        .iter()
        .filter(|c| bounds.contains_key(c))
        .fold(Vec2::ZERO, |m, c| m.max(size(c)));
    // The body's scale: its height fills the atlas at most, its two halves leave room for the column beside them.
    let others: Vec<Chart> = {
        let mut v: Vec<Chart> = bounds
            .keys()
            .copied()
            .filter(|c| !halves.contains(c))
            .collect();
        v.sort();
        v
    };
    let column_share = if others.is_empty() { 0.0 } else { COLUMN };
    let s = BODY_SCALE
        .min((1.0 - 2.0 * MARGIN) / body_size.y.max(1e-6))
        .min((1.0 - 2.0 * MARGIN - GAP - column_share) / (2.0 * body_size.x).max(1e-6));
    let mut x = MARGIN;
    for c in halves {
        if let Some(&(lo, _)) = bounds.get(&c) {
            placed.insert(c, (Vec2::new(x, MARGIN) - lo * s, s));
        }
        x += body_size.x * s + GAP;
    }
    // The column, packed in rows; shrunk until it fits in height and width.
    let left = x;
    let mut shrink = 1.0f32;
    loop {
        let (mut cx, mut cy, mut row, mut right) = (left, MARGIN, 0.0f32, left);
        let mut column = HashMap::new();
        for &c in &others {
            let k = s * c.density() * shrink;
            let extent = size(&c) * k;
            if cx + extent.x > 1.0 - MARGIN && cx > left {
                (cx, cy, row) = (left, cy + row + GAP, 0.0);
            }
            column.insert(c, (Vec2::new(cx, cy) - bounds[&c].0 * k, k));
            right = right.max(cx + extent.x);
            cx += extent.x + GAP;
            row = row.max(extent.y);
        }
        let fits = cy + row <= 1.0 - MARGIN && right <= 1.0 - MARGIN;
        // Past a hundredfold shrink the charts are degenerate (nothing but zero-sized ones is left to place).
        if fits || shrink < 0.01 {
            placed.extend(column);
            return placed;
        }
        shrink *= 0.95;
    }
}

/// Per vertex, what it belongs to: an arm or a hand by its main joint, on an SMPL-X skeleton.
fn pieces(mesh: &BodyMesh) -> Vec<Piece> {
    let n = mesh.positions.len();
    if mesh.layout.joints != SMPLX_JOINTS {
        return vec![Piece::Body; n];
    }
    (0..n)
        .map(|v| {
            let main = mesh.main_joint(v);
            if let Some(side) = HANDS
                .iter()
                .position(|(wrist, fingers)| main == *wrist || fingers.contains(&main))
            {
                Piece::Hand(side)
            } else if let Some(side) = ARMS.iter().position(|a| a.contains(&main)) {
                Piece::Arm(side)
            } else {
                Piece::Body
            }
        })
        .collect()
}

/// A limb's axis at rest and the cylinder around it that unrolls it.
pub(crate) struct Axis {
    centre: Vec3,
    along: Vec3,
    up: Vec3,
    forward: Vec3,
    /// The limb's median distance from the axis: one radius for the whole cylinder, so the unrolled chart never
    /// folds where the limb narrows.
    radius: f32,
}

impl Axis {
    /// The line that best fits `points` (their main direction, pointing like `out`).
    pub(crate) fn fit(points: &[Vec3], out: Vec3) -> Self {
        let centre = points.iter().sum::<Vec3>() / points.len().max(1) as f32;
        // Power iteration on the scatter matrix, from the expected direction.
        let mut along = out;
        for _ in 0..16 {
            let next = points.iter().fold(Vec3::ZERO, |acc, &p| {
                let d = p - centre;
                acc + d * d.dot(along)
            });
            along = next.try_normalize().unwrap_or(out);
        }
        if along.dot(out) < 0.0 {
            along = -along;
        }
        let up = (Vec3::Y - along * along.y)
            .try_normalize()
            .unwrap_or_else(|| along.any_orthonormal_vector());
        let mut forward = along.cross(up);
        if forward.z < 0.0 {
            forward = -forward;
        }
        let mut radii: Vec<f32> = points
            .iter()
            .map(|&p| {
                let d = p - centre;
                (d - along * d.dot(along)).length()
            })
            .filter(|r| r.is_finite())
            .collect();
        let radius = if radii.is_empty() {
            0.0
        } else {
            let mid = radii.len() / 2;
            *radii.select_nth_unstable_by(mid, f32::total_cmp).1
        };
        Self {
            centre,
            along,
            up,
            forward,
            radius,
        }
    }

    /// The angle of `p` around the axis: 0 on top, a quarter turn in front, half a turn underneath.
    pub(crate) fn angle(&self, p: Vec3) -> f32 {
        let d = p - self.centre;
        d.dot(self.forward).atan2(d.dot(self.up))
    }

    /// How far along the axis `p` lies from the limb's middle, metres.
    pub(crate) fn along(&self, p: Vec3) -> f32 {
        (p - self.centre).dot(self.along)
    }

    /// `p` unrolled, in metres: across by its angle (moved by `turn` turns) on the cylinder, down by how far along
    /// the axis it lies.
    fn unrolled(&self, p: Vec3, turn: f32) -> Vec2 {
        let along = self.along(p);
        Vec2::new((self.angle(p) + turn * TAU) * self.radius, along)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::{builtin, LoadOptions};

    /// Which chart covers each texel of a `n`² atlas (`usize::MAX` for none; triangles' own texels only).
    fn coverage(
        vt: &[[f32; 2]],
        ft: &[[u32; 3]],
        chart: impl Fn(usize) -> usize,
        n: usize,
    ) -> Vec<Vec<usize>> {
        let mut covered = vec![Vec::new(); n * n];
        for (t, uv) in ft.iter().enumerate() {
            let q = uv.map(|i| glam::Vec2::from(vt[i as usize]) * n as f32);
            manikin_texgan::render::raster(q, n, n, 0.0, |x, y, _| {
                let c = chart(t);
                if !covered[y * n + x].contains(&c) {
                    covered[y * n + x].push(c);
                }
            });
        }
        covered
    }

    fn layout() -> (BodyMesh, Charted) {
        let model = builtin::model(&LoadOptions::default()).unwrap();
        let mesh = BodyMesh::of_model(&model, &[], 0).unwrap();
        let charted = charted(&mesh);
        (mesh, charted)
    }

    #[test]
    fn every_chart_lies_apart_from_the_others() {
        let (_, (vt, ft, charts)) = layout();
        assert!(vt.iter().flatten().all(|c| (0.0..=1.0).contains(c)));
        let mut kinds: Vec<Chart> = charts.clone();
        kinds.sort();
        kinds.dedup();
        // Front, back, two arms, four hand charts and four hand edges.
        assert_eq!(kinds.len(), 12, "{kinds:?}");
        let id = |t: usize| kinds.binary_search(&charts[t]).unwrap();
        let n = 512;
        let covered = coverage(&vt, &ft, id, n);
        // No texel is covered by two charts, and none of a chart's lies within 16 texels of another chart (the
        // bake's border rings on either side).
        assert!(covered.iter().all(|c| c.len() <= 1));
        for i in (0..n * n).filter(|&i| !covered[i].is_empty()) {
            let (x, y) = ((i % n) as i64, (i / n) as i64);
            for dy in -16..=16 {
                for dx in -16..=16 {
                    let (u, v) = (x + dx, y + dy);
                    if u >= 0 && v >= 0 && u < n as i64 && v < n as i64 {
                        let c = &covered[v as usize * n + u as usize];
                        assert!(
                            c.is_empty() || *c == covered[i],
                            "charts {:?} and {:?} meet at ({u}, {v})",
                            c.iter().map(|&k| kinds[k]).collect::<Vec<_>>(),
                            kinds[covered[i][0]]
                        );
                    }
                }
            }
        }
        // Each chart holds a patch of texels, not a sliver.
        for (k, chart) in kinds.iter().enumerate() {
            let texels = covered.iter().filter(|c| **c == [k]).count();
            let least = match chart {
                Chart::HandEdge { .. } => 150,
                _ => 600,
            };
            assert!(texels > least, "{chart:?}: {texels} texels");
        }
    }

    #[test]
    fn every_chart_shows_its_surface_from_outside_and_never_folds() {
        let (mesh, (vt, ft, charts)) = layout();
        // Every triangle keeps the turning sense the front half gives it: a chart seen from inside (a mirror
        // image) would flip all of its triangles, a fold some of them.
        let mut senses: HashMap<Chart, [usize; 2]> = HashMap::new();
        for (t, uv) in ft.iter().enumerate() {
            let [p, q, r] = uv.map(|i| Vec2::from(vt[i as usize]));
            let area = (q - p).perp_dot(r - p);
            let [a, b, c] = mesh.triangles[t].map(|v| mesh.template(v as usize));
            // Slivers seen edge on at the halves' rims have no sense to speak of.
            if area.abs() < 1e-9 || (b - a).cross(c - a).length() < 1e-9 {
                continue;
            }
            senses.entry(charts[t]).or_default()[usize::from(area > 0.0)] += 1;
        }
        assert_eq!(senses.len(), 12, "{senses:?}");
        // With v down the atlas, a surface seen from outside turns clockwise.
        for (chart, [clockwise, anticlockwise]) in senses {
            assert!(
                anticlockwise == 0 && clockwise > 0,
                "{chart:?}: {clockwise} as seen from outside, {anticlockwise} mirrored or folded"
            );
        }
    }

    #[test]
    fn arms_and_hands_get_as_many_texels_per_area_as_the_body() {
        let (mesh, (vt, ft, charts)) = layout();
        // Atlas area per square metre of surface, summed over each kind of chart.
        let mut density: HashMap<&str, (f32, f32)> = HashMap::new();
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let [a, b, c] = tri.map(|v| mesh.template(v as usize));
            let [p, q, r] = ft[t].map(|i| Vec2::from(vt[i as usize]));
            let kind = match charts[t] {
                Chart::Body { .. } => "body",
                Chart::Arm { .. } => "arm",
                _ => "hand",
            };
            let d = density.entry(kind).or_default();
            d.0 += 0.5 * (q - p).perp_dot(r - p).abs();
            d.1 += 0.5 * (b - a).cross(c - a).length();
        }
        let ratio = |k: &str| density[k].0 / density[k].1 / (BODY_SCALE * BODY_SCALE);
        // The body's own halves lose what their sides, seen edge on, leave out; the unrolled arms lose little.
        assert!(
            (0.6..1.0).contains(&ratio("body")),
            "body {}",
            ratio("body")
        );
        assert!((0.8..1.2).contains(&ratio("arm")), "arms {}", ratio("arm"));
        assert!(ratio("hand") > 0.8, "hands {}", ratio("hand"));
    }

    #[test]
    fn the_face_keeps_its_proportions() {
        let (mesh, (vt, ft, charts)) = layout();
        let (mut uv, mut rest) = ((Vec2::MAX, Vec2::MIN), (Vec3::MAX, Vec3::MIN));
        for (t, tri) in mesh.triangles.iter().enumerate() {
            if charts[t] != (Chart::Body { back: false }) {
                continue;
            }
            for k in 0..3 {
                let v = tri[k] as usize;
                let p = mesh.template(v);
                if mesh.main_joint(v) == crate::bake::HEAD && p.z > 0.0 {
                    let q = Vec2::from(vt[ft[t][k] as usize]);
                    uv = (uv.0.min(q), uv.1.max(q));
                    rest = (rest.0.min(p), rest.1.max(p));
                }
            }
        }
        let (w, h) = (uv.1 - uv.0).into();
        let (rw, rh) = ((rest.1 - rest.0).x, (rest.1 - rest.0).y);
        assert!(
            ((w / h) / (rw / rh) - 1.0).abs() < 0.01,
            "{w}×{h} for {rw}×{rh}"
        );
        // At 512² the face is about as many texels wide as a photo at 512 px person height shows it.
        assert!(w * 512.0 > 40.0, "{} texels", w * 512.0);
    }
}
