//! The body's outline fitted to a person mask: after a keypoint fit, points on the body's rendered outline are
//! matched with the mask's edge along their normals and pulled there together with the keypoints (ICP on the
//! silhouette), a few rounds.

use glam::{Vec2, Vec3};

use super::{
    errors, face_scaled, params_of, stage, Camera, Data, FitOptions, Free, Layout, Target2,
};
use crate::error::value_error;
use crate::{Model, Params, Result};

/// A person mask over the image the keypoints came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Silhouette {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Row-major: whether the pixel shows the person.
    pub inside: Vec<bool>,
}

impl Silhouette {
    fn at(&self, p: Vec2) -> bool {
        p.x >= 0.0
            && p.y >= 0.0
            && (p.x as u32) < self.width
            && (p.y as u32) < self.height
            && self.inside[(p.y as u32 * self.width + p.x as u32) as usize]
    }
}

/// Settings of [`Model::fit_silhouette`].
#[derive(Clone, Debug, PartialEq)]
pub struct SilhouetteOptions {
    /// Rounds of matching and fitting.
    pub rounds: usize,
    /// Weight of the outline against the keypoints: all outline points together count `weight` times as much
    /// as all keypoints together.
    pub weight: f32,
    /// How far from the body's outline the mask's edge is looked for, as a fraction of the image height.
    pub search: f32,
    /// Outline points matched per round at most.
    pub max_points: usize,
    /// `Some(w)`: face keypoints stay out of the outline rounds and get a last stage of their own, their
    /// weights scaled by `w`, moving expression, jaw and pose against the last round's outline (as
    /// [`FitOptions::face_weight`] does for [`Model::fit_2d`]). `None`: they count in every round like the body's.
    pub face_weight: Option<f32>,
}

impl Default for SilhouetteOptions {
    fn default() -> Self {
        Self {
            rounds: 6,
            weight: 2.0,
            search: 0.05,
            max_points: 400,
            face_weight: None,
        }
    }
}

/// The result of [`Model::fit_silhouette`].
#[derive(Clone, Debug, PartialEq)]
pub struct SilhouetteFit {
    /// The refined fit (errors against the keypoint targets).
    pub fit: super::BodyFit,
    /// Intersection over union of the body's silhouette and the mask before …
    pub iou_before: f64,
    /// … and after.
    pub iou_after: f64,
    /// Outline points matched in the last round.
    pub matched: usize,
}

impl Model {
    /// Refines a 2-D fit (`params` from [`Model::fit_2d`] on `targets`, `camera`) so that the body's outline
    /// follows `mask`: global orientation, body pose, shape and translation move; the keypoints stay targets.
    ///
    /// # Errors
    /// [`crate::Error::Value`] for a mask whose size does not match its pixels, or targets as [`Model::fit_2d`].
    pub fn fit_silhouette(
        &self,
        params: &Params,
        targets: &[Target2],
        camera: &Camera,
        mask: &Silhouette,
        options: &SilhouetteOptions,
    ) -> Result<SilhouetteFit> {
        if mask.inside.len() != (mask.width as usize) * (mask.height as usize) || mask.width == 0 {
            return Err(value_error(
                "silhouette",
                "the mask's size does not match its pixels",
            ));
        }
        super::check_targets(
            self,
            targets
                .iter()
                .map(|t| (t.keypoint, t.weight, [t.pixel.x, t.pixel.y, 0.0])),
        )?;
        let lay = Layout::new(self);
        let mut x = x_of(&lay, params);
        let fit_options = FitOptions::for_2d();
        let free = lay.free_mask(Free {
            global: true,
            body: true,
            hands: false,
            face: false,
            shape: true,
            transl: true,
        });
        let face_last = options.face_weight.filter(|_| {
            targets
                .iter()
                .any(|t| t.weight > 0.0 && super::is_face_keypoint(t.keypoint, self))
        });
        let rounds_targets =
            face_scaled(targets, if face_last.is_some() { 0.0 } else { 1.0 }, self);
        let keypoint_weight: f32 = rounds_targets.iter().map(|t| t.weight).sum();
        let mut last = Vec::new();
        let iou_before = self.silhouette_iou(&params_of(self, &lay, &x), camera, mask)?;
        let mut matched = 0;
        for _ in 0..options.rounds {
            let outline =
                self.outline_matches(&params_of(self, &lay, &x), camera, mask, options)?;
            matched = outline.len();
            if outline.is_empty() {
                break;
            }
            let each = options.weight * keypoint_weight / outline.len() as f32;
            let nk = self.num_keypoints();
            let all: Vec<Target2> = rounds_targets
                .iter()
                .copied()
                .chain(outline.iter().map(|&(v, pixel)| Target2 {
                    keypoint: nk + v,
                    pixel,
                    weight: each,
                }))
                .collect();
            stage(
                self,
                &lay,
                &mut x,
                &Data::Pixels(&all, *camera),
                &free,
                &fit_options,
                fit_options.final_prior_scale,
            );
            last = all;
        }
        if let (Some(w), false) = (face_last, last.is_empty()) {
            // The face's own stage, the body held to the last outline it was matched to.
            let outline = &last[rounds_targets.len()..];
            let with_face: Vec<Target2> = face_scaled(targets, w, self)
                .into_iter()
                .chain(outline.iter().copied())
                .collect();
            let free = lay.free_mask(Free {
                global: false,
                body: true,
                hands: false,
                face: true,
                shape: false,
                transl: false,
            });
            stage(
                self,
                &lay,
                &mut x,
                &Data::Pixels(&with_face, *camera),
                &free,
                &fit_options,
                fit_options.final_prior_scale,
            );
        }
        let refined = params_of(self, &lay, &x);
        let iou_after = self.silhouette_iou(&refined, camera, mask)?;
        let (mean_error, max_error) = errors(self, &lay, &x, &Data::Pixels(targets, *camera));
        Ok(SilhouetteFit {
            fit: super::BodyFit {
                params: refined,
                mean_error,
                max_error,
                stages: Vec::new(),
            },
            iou_before,
            iou_after,
            matched,
        })
    }

    /// The posed body's silhouette seen by `camera` in a `width × height` image.
    ///
    /// # Errors
    /// As [`Model::forward`].
    pub fn silhouette(
        &self,
        params: &Params,
        camera: &Camera,
        width: u32,
        height: u32,
    ) -> Result<Silhouette> {
        let out = self.forward(params)?;
        let depth = raster(&out.vertices, &self.faces, camera, width, height);
        Ok(Silhouette {
            width,
            height,
            inside: depth.iter().map(|d| d.is_finite()).collect(),
        })
    }

    /// IoU of the posed body's silhouette seen by `camera` and `mask`.
    ///
    /// # Errors
    /// As [`Model::forward`].
    pub fn silhouette_iou(
        &self,
        params: &Params,
        camera: &Camera,
        mask: &Silhouette,
    ) -> Result<f64> {
        let out = self.forward(params)?;
        let drawn = raster(&out.vertices, &self.faces, camera, mask.width, mask.height);
        let (mut both, mut either) = (0usize, 0usize);
        for (d, &m) in drawn.iter().zip(&mask.inside) {
            let d = d.is_finite();
            both += usize::from(d && m);
            either += usize::from(d || m);
        }
        Ok(if either == 0 {
            0.0
        } else {
            both as f64 / either as f64
        })
    }

    /// Visible vertices on the body's outline and where the mask's edge is along their outward normals.
    fn outline_matches(
        &self,
        params: &Params,
        camera: &Camera,
        mask: &Silhouette,
        options: &SilhouetteOptions,
    ) -> Result<Vec<(usize, Vec2)>> {
        let out = self.forward(params)?;
        let (w, h) = (mask.width, mask.height);
        let depth = raster(&out.vertices, &self.faces, camera, w, h);
        let normals = vertex_normals(&out.vertices, &self.faces);
        let covered = |p: Vec2| {
            p.x >= 0.0
                && p.y >= 0.0
                && (p.x as u32) < w
                && (p.y as u32) < h
                && depth[(p.y as u32 * w + p.x as u32) as usize].is_finite()
        };
        let search = options.search * h as f32;
        let mut found = Vec::new();
        for (v, (&p, &n)) in out.vertices.iter().zip(&normals).enumerate() {
            let ray = p.normalize_or_zero();
            if n.dot(ray).abs() > 0.3 {
                continue; // facing the camera or away: not on the outline
            }
            let px = camera.project(p, Vec3::ZERO);
            if !covered(px) || -p.z > depth[(px.y as u32 * w + px.x as u32) as usize] + 0.03 {
                continue; // outside the picture or hidden behind another part
            }
            let out2 = Vec2::new(n.x, -n.y).normalize_or_zero();
            // On the rendered outline: a step outward leaves the body's silhouette.
            if out2 == Vec2::ZERO || covered(px + 2.0 * out2) {
                continue;
            }
            if let Some(edge) = mask_edge(mask, px, out2, search) {
                found.push((v, edge));
            }
        }
        let stride = found.len().div_ceil(options.max_points.max(1)).max(1);
        Ok(found.into_iter().step_by(stride).collect())
    }
}

/// The mask's edge along `dir` from `from`: outward to the last pixel inside when `from` is inside, inward to
/// the first pixel inside when it is outside; `None` when no edge is within `search` pixels.
fn mask_edge(mask: &Silhouette, from: Vec2, dir: Vec2, search: f32) -> Option<Vec2> {
    let step = 0.5;
    let inside = mask.at(from);
    let toward = if inside { dir } else { -dir };
    let mut t = step;
    while t <= search {
        let p = from + toward * t;
        if mask.at(p) != inside {
            return Some(if inside {
                from + toward * (t - step)
            } else {
                p
            });
        }
        t += step;
    }
    None
}

/// Depth (distance along the view axis, metres) of the nearest surface per pixel, `∞` where the body is not.
fn raster(vertices: &[Vec3], faces: &[[u32; 3]], camera: &Camera, w: u32, h: u32) -> Vec<f32> {
    let (wu, hu) = (w as usize, h as usize);
    let mut depth = vec![f32::INFINITY; wu * hu];
    let projected: Vec<(Vec2, f32)> = vertices
        .iter()
        .map(|&p| (camera.project(p, Vec3::ZERO), -p.z))
        .collect();
    for f in faces {
        let [a, b, c] = f.map(|i| projected[i as usize]);
        if a.1 <= 0.0 || b.1 <= 0.0 || c.1 <= 0.0 {
            continue;
        }
        let area = (b.0 - a.0).perp_dot(c.0 - a.0);
        if area.abs() < 1e-9 {
            continue;
        }
        let lo = a.0.min(b.0).min(c.0).floor().max(Vec2::ZERO);
        let hi =
            a.0.max(b.0)
                .max(c.0)
                .ceil()
                .min(Vec2::new(w as f32 - 1.0, h as f32 - 1.0));
        if lo.x > hi.x || lo.y > hi.y {
            continue;
        }
        for y in lo.y as usize..=hi.y as usize {
            for x in lo.x as usize..=hi.x as usize {
                let q = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                let (l0, l1) = (
                    (b.0 - q).perp_dot(c.0 - q) / area,
                    (c.0 - q).perp_dot(a.0 - q) / area,
                );
                let l2 = 1.0 - l0 - l1;
                if l0 >= 0.0 && l1 >= 0.0 && l2 >= 0.0 {
                    let z = l0 * a.1 + l1 * b.1 + l2 * c.1;
                    let d = &mut depth[y * wu + x];
                    *d = d.min(z);
                }
            }
        }
    }
    depth
}

fn vertex_normals(vertices: &[Vec3], faces: &[[u32; 3]]) -> Vec<Vec3> {
    let mut n = vec![Vec3::ZERO; vertices.len()];
    for f in faces {
        let [a, b, c] = f.map(|i| vertices[i as usize]);
        let face = (b - a).cross(c - a);
        for &i in f {
            n[i as usize] += face;
        }
    }
    n.into_iter().map(Vec3::normalize_or_zero).collect()
}

/// The optimisation vector of `params` (inverse of `params_of`).
pub(super) fn x_of(lay: &Layout, p: &Params) -> Vec<f64> {
    let mut x = vec![0.0; lay.len];
    let mut put = |at: usize, v: &[f32], max: usize| {
        for (i, &val) in v.iter().take(max).enumerate() {
            x[at + i] = f64::from(val);
        }
    };
    put(0, &p.global_orient, 3);
    put(lay.body, &p.body_pose, lay.jaw - lay.body);
    put(lay.jaw, &p.jaw_pose, lay.hands - lay.jaw);
    put(lay.hands, &p.left_hand_pose, lay.hand_len);
    put(lay.hands + lay.hand_len, &p.right_hand_pose, lay.hand_len);
    put(lay.betas, &p.betas, lay.expr - lay.betas);
    put(lay.expr, &p.expression, lay.transl - lay.expr);
    put(lay.transl, &p.transl, 3);
    x
}
