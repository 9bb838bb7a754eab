//! Fitting a body to keypoints: 3-D targets, or 2-D targets seen by a perspective camera (SMPLify-X style).
//!
//! Levenberg–Marquardt on analytic Jacobians of the keypoints (skeleton joints, vertex joints, landmarks —
//! pose correctives included) with respect to pose, shape, expression, hand PCA and translation; the
//! Geman–McClure robust data term by iteratively reweighted least squares; L2 priors on pose, shape, expression
//! and hands plus SMPLify's elbow/knee bend prior. Stages: rigid alignment → body → hands and face.

use glam::{DMat3, DVec2, DVec3, Vec2, Vec3};
use nalgebra::{DMatrix, DVector};

use crate::error::{check_finite, value_error};
use crate::joints::{
    NUM_JOINTS, OPENPOSE_BODY25, OPENPOSE_BODY25_IGNORED, OPENPOSE_FACE_FIRST, OPENPOSE_LEFT_HAND,
    OPENPOSE_RIGHT_HAND,
};
use crate::model::{Model, CONTOUR_POINTS};
use crate::rotation::{axis_angle, rodrigues_with_jacobian, similarity};
use crate::{Error, Params, Result};

mod silhouette;
pub use silhouette::{Silhouette, SilhouetteFit, SilhouetteOptions};

/// A 3-D keypoint target: output keypoint index (see [`crate::joints::keypoint_name`]), position, weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target3 {
    /// Output keypoint index.
    pub keypoint: usize,
    /// Target position (metres).
    pub position: Vec3,
    /// Weight (0 ignores the target).
    pub weight: f32,
}

/// A 2-D keypoint target in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target2 {
    /// Output keypoint index; from [`Model::num_keypoints`] on, mesh vertex `keypoint − num_keypoints()`.
    pub keypoint: usize,
    /// Target pixel (x right, y down).
    pub pixel: Vec2,
    /// Weight, e.g. the detector's confidence (0 ignores the target).
    pub weight: f32,
}

/// A pinhole camera looking down +Z of its frame with the image y axis pointing down: a model point `p` is seen
/// at `focal · (x, −y) / z' + principal` where `(x, y, z') = (p + translation) · (1, 1, −1)`, i.e. the camera sits
/// on the +Z side of the body looking back at it (the body faces the camera).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Focal length in pixels.
    pub focal: f32,
    /// Principal point in pixels.
    pub principal: Vec2,
}

impl Camera {
    /// A camera for a `width × height` image: principal point at the centre, focal length `focal`.
    pub fn for_image(width: u32, height: u32, focal: f32) -> Self {
        Self {
            focal,
            principal: Vec2::new(width as f32 / 2.0, height as f32 / 2.0),
        }
    }

    /// The pixel of a model-space point, with the body translated by `translation` (camera frame).
    pub fn project(&self, p: Vec3, translation: Vec3) -> Vec2 {
        let q = (p + translation).as_dvec3();
        let (px, _) = self.project_d(q);
        px.as_vec2()
    }

    /// Pixel and its Jacobian with respect to the translated point.
    fn project_d(&self, q: DVec3) -> (DVec2, [DVec3; 2]) {
        let f = f64::from(self.focal);
        let depth = -q.z;
        let (x, y) = (q.x / depth, -q.y / depth);
        let px = DVec2::new(f * x, f * y) + self.principal.as_dvec2();
        // d(f·x/(−z))/dq = f·(1/d, 0, x/d); d(f·(−y)/d)/dq = f·(0, −1/d, y/d).
        let jx = DVec3::new(f / depth, 0.0, f * x / depth);
        let jy = DVec3::new(0.0, -f / depth, f * y / depth);
        (px, [jx, jy])
    }
}

/// Prior weights (squared-residual scale) of the fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Priors {
    /// L2 on the body pose (axis-angle).
    pub pose: f64,
    /// L2 on the betas.
    pub shape: f64,
    /// L2 on the expression coefficients.
    pub expression: f64,
    /// L2 on the hand pose parameters.
    pub hands: f64,
    /// L2 on the jaw rotation.
    pub jaw: f64,
    /// SMPLify's `exp(±θ)²` on bending elbows and knees the wrong way.
    pub bend: f64,
}

/// A weight for detected face keypoints in their own last stage of a 2-D fit ([`FitOptions::face_weight`]).
pub const FACE_WEIGHT_2D: f32 = 0.1;

/// Keypoints from this index on are the face's (the 51 landmarks, then the contour).
const FIRST_FACE_KEYPOINT: usize = NUM_JOINTS + 21;

/// `targets` with the face keypoints' weights scaled by `scale` (the body's and hands' kept).
fn face_scaled(targets: &[Target2], scale: f32, model: &Model) -> Vec<Target2> {
    targets
        .iter()
        .map(|t| Target2 {
            weight: if is_face_keypoint(t.keypoint, model) {
                t.weight * scale
            } else {
                t.weight
            },
            ..*t
        })
        .collect()
}

/// Whether output keypoint `keypoint` of `model` is a face landmark (static or contour).
pub fn is_face_keypoint(keypoint: usize, model: &Model) -> bool {
    (FIRST_FACE_KEYPOINT..model.num_keypoints()).contains(&keypoint)
}

/// Settings of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct FitOptions {
    /// Levenberg–Marquardt iterations per stage.
    pub iterations: usize,
    /// Fit the betas.
    pub shape: bool,
    /// Fit the expression.
    pub expression: bool,
    /// Fit the hand poses.
    pub hands: bool,
    /// Geman–McClure scale ρ of the data term (metres for 3-D, pixels for 2-D); `None`: plain least squares.
    pub robust: Option<f64>,
    /// Prior weights of the body stage; the last stage uses them scaled by `final_prior_scale`.
    pub priors: Priors,
    /// Scale of the priors in the last stage (small values trust the data more).
    pub final_prior_scale: f64,
    /// `Some(w)`: face keypoints (landmarks and contour) only in a last stage of their own, their weights
    /// scaled by `w`, moving expression, jaw and pose but not the shape or the distance (SMPLify-X fits the face
    /// last: dozens of face points in a small part of a photo otherwise outweigh the body and inflate the
    /// shape); `None`: in every stage as given.
    pub face_weight: Option<f32>,
    /// A starting pose for a 2-D fit (global orientation, body and hand pose; e.g. from a 3-D fit to a
    /// detector's world landmarks) instead of the mean pose facing or turned away from the camera.
    pub init: Option<Params>,
}

impl FitOptions {
    /// Defaults for 3-D targets (metres): weak priors, no robust term.
    pub fn for_3d() -> Self {
        Self {
            iterations: 30,
            shape: true,
            expression: true,
            hands: true,
            robust: None,
            priors: Priors {
                pose: 1e-4,
                shape: 1e-4,
                expression: 1e-4,
                hands: 1e-4,
                jaw: 1e-4,
                bend: 1e-4,
            },
            final_prior_scale: 1e-3,
            face_weight: None,
            init: None,
        }
    }

    /// Defaults for 2-D targets (pixels): Geman–McClure with ρ = 100 px, SMPLify-like prior weights, the face
    /// in every stage (right for keypoints that match the model's landmarks; set `face_weight` for detected
    /// faces, [`FACE_WEIGHT_2D`] say).
    pub fn for_2d() -> Self {
        Self {
            iterations: 50,
            shape: true,
            expression: true,
            hands: true,
            robust: Some(100.0),
            priors: Priors {
                pose: 10.0,
                shape: 10.0,
                expression: 10.0,
                hands: 10.0,
                jaw: 100.0,
                bend: 10.0,
            },
            final_prior_scale: 0.1,
            face_weight: None,
            init: None,
        }
    }
}

/// What one stage did.
#[derive(Clone, Debug, PartialEq)]
pub struct Stage {
    /// Stage name.
    pub name: &'static str,
    /// Iterations run.
    pub iterations: usize,
    /// Final cost (robust data term plus priors).
    pub cost: f64,
}

/// The result of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyFit {
    /// The fitted parameters (for a 2-D fit, `transl` is the body's translation in the camera frame).
    pub params: Params,
    /// Mean distance to the targets with positive weight (metres for 3-D, pixels for 2-D).
    pub mean_error: f64,
    /// Largest such distance.
    pub max_error: f64,
    /// Stages in order.
    pub stages: Vec<Stage>,
}

/// Which parameters a stage moves.
#[derive(Clone, Copy)]
struct Free {
    global: bool,
    body: bool,
    hands: bool,
    face: bool,
    shape: bool,
    transl: bool,
}

/// The optimisation vector: global orient 3 | body 3·nb | jaw 3 | left hand h | right hand h | betas | expression |
/// translation 3 (eyes stay at zero).
struct Layout {
    body: usize,
    jaw: usize,
    hands: usize,
    hand_len: usize,
    betas: usize,
    expr: usize,
    transl: usize,
    len: usize,
}

impl Layout {
    fn new(model: &Model) -> Self {
        let kind = model.kind();
        let body = 3;
        let jaw = body + 3 * kind.num_body_joints();
        let hands = jaw + if kind.has_face() { 3 } else { 0 };
        let hand_len = if kind.has_hands() {
            model.hand_pose_len()
        } else {
            0
        };
        let betas = hands + 2 * hand_len;
        let expr = betas + model.num_betas();
        let transl = expr + model.num_expression();
        Self {
            body,
            jaw,
            hands,
            hand_len,
            betas,
            expr,
            transl,
            len: transl + 3,
        }
    }

    fn free_mask(&self, free: Free) -> Vec<bool> {
        (0..self.len)
            .map(|i| {
                if i < self.body {
                    free.global
                } else if i < self.jaw {
                    free.body
                } else if i < self.hands {
                    free.face
                } else if i < self.betas {
                    free.hands
                } else if i < self.expr {
                    free.shape
                } else if i < self.transl {
                    free.face
                } else {
                    free.transl
                }
            })
            .collect()
    }
}

/// Keypoints and their Jacobian (3 rows per keypoint, one column per optimisation parameter).
struct Evaluated {
    points: Vec<DVec3>,
    jac: Vec<Vec<[f64; 3]>>,
}

/// Evaluates the keypoints `needed` at parameters `x`, with Jacobians when `with_jac`.
fn evaluate(model: &Model, lay: &Layout, x: &[f64], needed: &[usize], with_jac: bool) -> Evaluated {
    let nj = model.num_joints();
    let kind = model.kind();
    let k = model.num_coeffs();
    // Full axis-angle pose and d(full pose)/d(x) for the hand PCA.
    let mut pose = vec![0.0f64; 3 * nj];
    pose[..lay.jaw].copy_from_slice(&x[..lay.jaw]);
    let mut off = lay.jaw;
    if kind.has_face() {
        pose[off..off + 3].copy_from_slice(&x[lay.jaw..lay.jaw + 3]);
        off += 9;
    }
    let hands = model.hands.as_ref();
    if let Some(h) = hands {
        for side in 0..2 {
            let coeffs = &x[lay.hands + side * lay.hand_len..lay.hands + (side + 1) * lay.hand_len];
            for i in 0..45 {
                let mut v = f64::from(h.mean[side][i]);
                if model.options.use_pca {
                    for (c, &coef) in coeffs.iter().enumerate() {
                        v += coef * f64::from(h.components[side][45 * c + i]);
                    }
                } else {
                    v += coeffs[i];
                }
                pose[off + 45 * side + i] = v;
            }
        }
    }
    let coeffs64 = &x[lay.betas..lay.transl];
    let transl = DVec3::new(x[lay.transl], x[lay.transl + 1], x[lay.transl + 2]);
    let rd: Vec<(DMat3, [DMat3; 3])> = pose
        .chunks_exact(3)
        .map(|r| rodrigues_with_jacobian([r[0], r[1], r[2]]))
        .collect();
    let rots: Vec<DMat3> = rd.iter().map(|r| r.0).collect();
    // Rest joints in f64 straight from the coefficients (not through f32).
    let rest: Vec<DVec3> = (0..nj)
        .map(|j| {
            DVec3::from(std::array::from_fn::<f64, 3, _>(|c| {
                let dirs = &model.joint_shape_dirs[(3 * j + c) * k..(3 * j + c + 1) * k];
                model.joint_template[3 * j + c]
                    + dirs.iter().zip(coeffs64).map(|(d, x)| d * x).sum::<f64>()
            }))
        })
        .collect();
    let world = model.kinematics(&rots, &rest);
    let parents = &model.parents;
    // ω_ka: world angular velocity of joint k's rotation parameter a.
    let omega: Vec<[DVec3; 3]> = (0..nj)
        .map(|kk| {
            let wp = parents[kk].map_or(DMat3::IDENTITY, |p| world[p].0);
            std::array::from_fn(|a| {
                let m = wp * rd[kk].1[a] * rd[kk].0.transpose() * wp.transpose();
                DVec3::new(m.col(1).z, m.col(2).x, m.col(0).y)
            })
        })
        .collect();
    // d p_j / d c_l (shape chain) and d J_j / d c_l.
    let dj = |j: usize, l: usize| {
        DVec3::new(
            model.joint_shape_dirs[(3 * j) * k + l],
            model.joint_shape_dirs[(3 * j + 1) * k + l],
            model.joint_shape_dirs[(3 * j + 2) * k + l],
        )
    };
    let mut dp = vec![vec![DVec3::ZERO; k]; nj];
    if with_jac {
        for j in 0..nj {
            for l in 0..k {
                dp[j][l] = match parents[j] {
                    None => dj(j, l),
                    Some(p) => dp[p][l] + world[p].0 * (dj(j, l) - dj(p, l)),
                };
            }
        }
    }
    // is_ancestor[a * nj + j]: joint a's rotation moves joint j (a joint moves itself).
    let mut is_ancestor = vec![false; nj * nj];
    for j in 0..nj {
        let mut at = Some(j);
        while let Some(a) = at {
            is_ancestor[a * nj + j] = true;
            at = parents[a];
        }
    }
    let ancestor = |a: usize, j: usize| is_ancestor[a * nj + j];
    // Chain from the full axis-angle pose to the optimisation vector's rotation columns.
    let pose_col = |i: usize| -> Vec<(usize, f64)> {
        // Full-pose entry i → list of (x index, coefficient).
        if i < lay.jaw {
            return vec![(i, 1.0)];
        }
        let mut off = lay.jaw;
        if kind.has_face() {
            if i < off + 3 {
                return vec![(lay.jaw + i - off, 1.0)];
            }
            if i < off + 9 {
                return vec![];
            }
            off += 9;
        }
        let Some(h) = hands else { return vec![] };
        let side = (i - off) / 45;
        let e = (i - off) % 45;
        let base = lay.hands + side * lay.hand_len;
        if model.options.use_pca {
            (0..lay.hand_len)
                .map(|c| (base + c, f64::from(h.components[side][45 * c + e])))
                .collect()
        } else {
            vec![(base + e, 1.0)]
        }
    };
    let pose_cols: Vec<Vec<(usize, f64)>> = if with_jac {
        (0..3 * nj).map(pose_col).collect()
    } else {
        Vec::new()
    };

    let mut vertex_cache: std::collections::HashMap<u32, (DVec3, Vec<[f64; 3]>)> =
        Default::default();
    let mut vertex = |v: u32| -> (DVec3, Vec<[f64; 3]>) {
        if let Some(c) = vertex_cache.get(&v) {
            return c.clone();
        }
        let vi = v as usize;
        // The joints whose pose correctives move this vertex (none with the correctives off).
        let corrective_joints: &[u8] = if model.pose_correctives {
            model.pose_support.of_vertex(vi)
        } else {
            &[]
        };
        let mut xv = DVec3::ZERO;
        for c in 0..3 {
            let row = 3 * vi + c;
            let mut s = f64::from(model.v_template[row]);
            for (l, &cl) in coeffs64.iter().enumerate() {
                s += f64::from(model.shape_dir(row, l)) * cl;
            }
            let pd = |i: usize| model.pose_dir(row, i);
            for jj in corrective_joints.iter().map(|&j| usize::from(j)) {
                let d = rots[jj] - DMat3::IDENTITY;
                for r in 0..3 {
                    for cc in 0..3 {
                        s += f64::from(pd(9 * (jj - 1) + 3 * r + cc)) * d.col(cc)[r];
                    }
                }
            }
            xv[c] = s;
        }
        let w: Vec<(usize, f64)> = model
            .weights
            .row(vi)
            .map(|(j, w)| (j, f64::from(w)))
            .collect();
        let ys: Vec<DVec3> = w
            .iter()
            .map(|&(j, _)| world[j].0 * (xv - rest[j]) + world[j].1)
            .collect();
        let p: DVec3 = w
            .iter()
            .zip(&ys)
            .map(|(&(_, wj), y)| *y * wj)
            .sum::<DVec3>()
            + transl;
        let mut jac = vec![[0.0; 3]; lay.len];
        if with_jac {
            let blend: DMat3 = w
                .iter()
                .fold(DMat3::ZERO, |m, &(j, wj)| m + world[j].0 * wj);
            let mut add = |col: usize, d: DVec3| {
                for c in 0..3 {
                    jac[col][c] += d[c];
                }
            };
            // Bit j: joint j's pose correctives move this vertex (at most 55 joints).
            let corrected: u64 = corrective_joints.iter().fold(0, |m, &j| m | 1 << j);
            for kk in 0..nj {
                // Rotation of joint kk: rigid part over the joints it moves, plus the pose-corrective part.
                let moved: DVec3 = w
                    .iter()
                    .zip(&ys)
                    .filter(|((j, _), _)| ancestor(kk, *j))
                    .map(|(&(_, wj), y)| (*y - world[kk].1) * wj)
                    .sum();
                // The joint's pose-corrective directions at this vertex (per coordinate, its 3 × 3 block), read
                // once for the three angles; a vertex far from the joint usually has none.
                let mut corrective = [[0.0f64; 9]; 3];
                let has_corrective = corrected >> kk & 1 == 1;
                if has_corrective {
                    for (c, block) in corrective.iter_mut().enumerate() {
                        for (e, v) in block.iter_mut().enumerate() {
                            *v = f64::from(model.pose_dir(3 * vi + c, 9 * (kk - 1) + e));
                        }
                    }
                }
                if moved == DVec3::ZERO && !has_corrective {
                    continue;
                }
                for a in 0..3 {
                    let mut d = omega[kk][a].cross(moved);
                    if has_corrective {
                        let dr = rd[kk].1[a];
                        let dx = DVec3::from(corrective.map(|block| {
                            let mut s = 0.0;
                            for r in 0..3 {
                                for cc in 0..3 {
                                    s += block[3 * r + cc] * dr.col(cc)[r];
                                }
                            }
                            s
                        }));
                        d += blend * dx;
                    }
                    if d != DVec3::ZERO {
                        for &(col, coef) in &pose_cols[3 * kk + a] {
                            add(col, d * coef);
                        }
                    }
                }
            }
            for l in 0..k {
                let dir = DVec3::new(
                    f64::from(model.shape_dir(3 * vi, l)),
                    f64::from(model.shape_dir(3 * vi + 1, l)),
                    f64::from(model.shape_dir(3 * vi + 2, l)),
                );
                let d: DVec3 = w
                    .iter()
                    .map(|&(j, wj)| (world[j].0 * (dir - dj(j, l)) + dp[j][l]) * wj)
                    .sum();
                add(lay.betas + l, d);
            }
            for c in 0..3 {
                jac[lay.transl + c][c] = 1.0;
            }
        }
        vertex_cache.insert(v, (p, jac.clone()));
        (p, jac)
    };

    let contour_row = model
        .landmarks
        .as_ref()
        .and_then(|l| l.contour.as_ref())
        .map(|_| crate::forward::contour_row(&rots));
    let n_vj = model.vertex_joint_ids.len();
    let mut points = Vec::with_capacity(needed.len());
    let mut jac = Vec::with_capacity(if with_jac { needed.len() } else { 0 });
    let nk = model.num_keypoints();
    for &kp in needed {
        if kp >= nk {
            // Past the keypoints: a mesh vertex ([`vertex_target`]).
            let (p, j) = vertex((kp - nk) as u32);
            points.push(p);
            if with_jac {
                jac.push(j);
            }
        } else if kp < nj {
            points.push(world[kp].1 + transl);
            if with_jac {
                let mut jcol = vec![[0.0; 3]; lay.len];
                for kk in 0..nj {
                    if kk != kp && ancestor(kk, kp) {
                        let arm = world[kp].1 - world[kk].1;
                        for a in 0..3 {
                            let d = omega[kk][a].cross(arm);
                            for &(col, coef) in &pose_cols[3 * kk + a] {
                                for c in 0..3 {
                                    jcol[col][c] += d[c] * coef;
                                }
                            }
                        }
                    }
                }
                for l in 0..k {
                    jcol[lay.betas + l] = dp[kp][l].to_array();
                }
                for c in 0..3 {
                    jcol[lay.transl + c][c] = 1.0;
                }
                jac.push(jcol);
            }
        } else if kp < nj + n_vj {
            let (p, j) = vertex(model.vertex_joint_ids[kp - nj]);
            points.push(p);
            if with_jac {
                jac.push(j);
            }
        } else {
            let lmk = model
                .landmarks
                .as_ref()
                .expect("landmark keypoints exist only with landmarks");
            let i = kp - nj - n_vj;
            let (face, bary) = if i < lmk.faces.len() {
                (lmk.faces[i], lmk.bary[i])
            } else {
                let (faces, bary) = lmk
                    .contour
                    .as_ref()
                    .expect("contour keypoints need the contour");
                let at = contour_row.expect("contour") * CONTOUR_POINTS + i - lmk.faces.len();
                (faces[at], bary[at])
            };
            let tri = model.faces[face as usize];
            let mut p = DVec3::ZERO;
            let mut jcol = vec![[0.0; 3]; if with_jac { lay.len } else { 0 }];
            for c in 0..3 {
                let (q, jq) = vertex(tri[c]);
                let b = f64::from(bary[c]);
                p += q * b;
                for (acc, d) in jcol.iter_mut().zip(&jq) {
                    for e in 0..3 {
                        acc[e] += b * d[e];
                    }
                }
            }
            // Barycentrics need not sum to 1 in the wild: translation enters once per corner, as in the reference.
            points.push(p);
            if with_jac {
                jac.push(jcol);
            }
        }
    }
    Evaluated { points, jac }
}

/// The data term of one fit: 3-D points or 2-D pixels.
enum Data<'a> {
    Points(&'a [Target3]),
    Pixels(&'a [Target2], Camera),
}

/// Targets owned, for a stage that reweights them.
enum Targets {
    Points(Vec<Target3>),
    Pixels(Vec<Target2>, Camera),
}

impl Targets {
    fn data(&self) -> Data<'_> {
        match self {
            Targets::Points(t) => Data::Points(t),
            Targets::Pixels(t, c) => Data::Pixels(t, *c),
        }
    }
}

impl Data<'_> {
    /// The targets with the face keypoints' weights scaled by `scale`.
    fn face_scaled(&self, scale: f32, num_keypoints: usize) -> Targets {
        let w = |keypoint: usize, weight: f32| {
            if (FIRST_FACE_KEYPOINT..num_keypoints).contains(&keypoint) {
                weight * scale
            } else {
                weight
            }
        };
        match self {
            Data::Points(t) => Targets::Points(
                t.iter()
                    .map(|t| Target3 {
                        weight: w(t.keypoint, t.weight),
                        ..*t
                    })
                    .collect(),
            ),
            Data::Pixels(t, c) => Targets::Pixels(
                t.iter()
                    .map(|t| Target2 {
                        weight: w(t.keypoint, t.weight),
                        ..*t
                    })
                    .collect(),
                *c,
            ),
        }
    }

    fn keypoints(&self) -> Vec<usize> {
        match self {
            Data::Points(t) => t.iter().map(|t| t.keypoint).collect(),
            Data::Pixels(t, _) => t.iter().map(|t| t.keypoint).collect(),
        }
    }

    /// Per target: residual components (3 or 2) and their rows of the Jacobian.
    fn residuals(&self, ev: &Evaluated, with_jac: bool) -> Vec<(f64, Vec<f64>, Vec<Vec<f64>>)> {
        match self {
            Data::Points(t) => t
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    let w = f64::from(t.weight);
                    let r = (ev.points[i] - t.position.as_dvec3()) * w;
                    let rows = if with_jac {
                        (0..3)
                            .map(|c| ev.jac[i].iter().map(|d| d[c] * w).collect())
                            .collect()
                    } else {
                        Vec::new()
                    };
                    (w, r.to_array().to_vec(), rows)
                })
                .collect(),
            Data::Pixels(t, cam) => t
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    let w = f64::from(t.weight);
                    let (px, jp) = cam.project_d(ev.points[i]);
                    let r = (px - t.pixel.as_dvec2()) * w;
                    let rows = if with_jac {
                        (0..2)
                            .map(|c| {
                                ev.jac[i]
                                    .iter()
                                    .map(|d| DVec3::from(*d).dot(jp[c]) * w)
                                    .collect()
                            })
                            .collect()
                    } else {
                        Vec::new()
                    };
                    (w, r.to_array().to_vec(), rows)
                })
                .collect(),
        }
    }
}

/// Prior residuals (value, Jacobian row as sparse (column, derivative)).
fn priors(
    lay: &Layout,
    model: &Model,
    x: &[f64],
    p: &Priors,
    scale: f64,
) -> Vec<(f64, Vec<(usize, f64)>)> {
    let mut out = Vec::new();
    let mut l2 = |range: std::ops::Range<usize>, weight: f64| {
        let s = (weight * scale).sqrt();
        for i in range {
            out.push((s * x[i], vec![(i, s)]));
        }
    };
    l2(lay.jaw..lay.hands, p.jaw);
    l2(lay.hands..lay.betas, p.hands);
    l2(lay.betas..lay.expr, p.shape);
    l2(lay.expr..lay.transl, p.expression);
    // Body pose: a Gaussian per axis around the middle of the plausible range, σ = half the range.
    let sp = (p.pose * scale).sqrt();
    for i in lay.body..lay.jaw {
        let (mean, sigma) = pose_prior(i - lay.body);
        out.push((sp * (x[i] - mean) / sigma, vec![(i, sp / sigma)]));
    }
    if model.kind().num_body_joints() == 21 {
        // Full-pose entries 55, 58 (elbows, y) and 12, 15 (knees, x), body_pose index = entry − 3.
        let s = (p.bend * scale).sqrt();
        for (entry, sign) in [(55usize, 1.0f64), (58, -1.0), (12, -1.0), (15, -1.0)] {
            let e = (sign * x[entry]).exp();
            out.push((s * e, vec![(entry, s * sign * e)]));
        }
    }
    out
}

/// Mean and σ of body-pose entry `i` (`joints::BODY_POSE_RANGES`; N(0, 1) past its 21 joints).
fn pose_prior(i: usize) -> (f64, f64) {
    match crate::joints::BODY_POSE_RANGES.get(i / 3) {
        Some(r) => {
            let (lo, hi) = r[i % 3];
            (0.5 * (lo + hi), 0.5 * (hi - lo))
        }
        None => (0.0, 1.0),
    }
}

/// The start of the body stages: every body joint at its prior mean.
fn mean_pose(lay: &Layout, x: &mut [f64]) {
    for i in lay.body..lay.jaw {
        x[i] = pose_prior(i - lay.body).0;
    }
}

/// Geman–McClure cost ρ²e²/(e² + ρ²) of a squared residual norm, and its IRLS weight d cost / d e².
fn gmof(e2: f64, rho: Option<f64>) -> (f64, f64) {
    match rho {
        None => (e2, 1.0),
        Some(r) => {
            let r2 = r * r;
            (r2 * e2 / (e2 + r2), r2 * r2 / ((e2 + r2) * (e2 + r2)))
        }
    }
}

/// One Levenberg–Marquardt stage on the free parameters; returns iterations and final cost.
fn stage(
    model: &Model,
    lay: &Layout,
    x: &mut [f64],
    data: &Data,
    free: &[bool],
    opts: &FitOptions,
    prior_scale: f64,
) -> (usize, f64) {
    let needed = data.keypoints();
    let cols: Vec<usize> = (0..lay.len).filter(|&i| free[i]).collect();
    let n = cols.len();
    let cost_of = |x: &[f64]| -> f64 {
        let ev = evaluate(model, lay, x, &needed, false);
        let data_cost: f64 = data
            .residuals(&ev, false)
            .iter()
            .map(|(_, r, _)| gmof(r.iter().map(|v| v * v).sum(), opts.robust).0)
            .sum();
        data_cost
            + priors(lay, model, x, &opts.priors, prior_scale)
                .iter()
                .map(|(r, _)| r * r)
                .sum::<f64>()
    };
    let mut cost = cost_of(x);
    let mut mu = 1e-3;
    let mut iterations = 0;
    for _ in 0..opts.iterations {
        iterations += 1;
        let ev = evaluate(model, lay, x, &needed, true);
        let mut h = DMatrix::<f64>::zeros(n, n);
        let mut g = DVector::<f64>::zeros(n);
        for (_, r, rows) in data.residuals(&ev, true) {
            let e2: f64 = r.iter().map(|v| v * v).sum();
            let w = gmof(e2, opts.robust).1;
            for (ri, row) in r.iter().zip(&rows) {
                let jr: Vec<f64> = cols.iter().map(|&c| row[c]).collect();
                for a in 0..n {
                    if jr[a] == 0.0 {
                        continue;
                    }
                    g[a] += w * jr[a] * ri;
                    for b in a..n {
                        h[(a, b)] += w * jr[a] * jr[b];
                    }
                }
            }
        }
        let index: std::collections::HashMap<usize, usize> =
            cols.iter().enumerate().map(|(i, &c)| (c, i)).collect();
        for (r, row) in priors(lay, model, x, &opts.priors, prior_scale) {
            let sparse: Vec<(usize, f64)> = row
                .iter()
                .filter_map(|&(c, d)| index.get(&c).map(|&i| (i, d)))
                .collect();
            for &(a, da) in &sparse {
                g[a] += da * r;
                for &(b, db) in &sparse {
                    if b >= a {
                        h[(a, b)] += da * db;
                    }
                }
            }
        }
        for a in 0..n {
            for b in 0..a {
                h[(a, b)] = h[(b, a)];
            }
        }
        // Try steps with growing damping until the cost drops.
        let mut improved = false;
        for _ in 0..10 {
            let mut damped = h.clone();
            for a in 0..n {
                damped[(a, a)] += mu * (h[(a, a)] + 1e-9);
            }
            let Some(chol) = damped.cholesky() else {
                mu *= 10.0;
                continue;
            };
            let step = chol.solve(&(-&g));
            let mut trial = x.to_vec();
            for (i, &c) in cols.iter().enumerate() {
                trial[c] += step[i];
            }
            let c = cost_of(&trial);
            if c.is_finite() && c < cost {
                let rel = (cost - c) / cost.max(1e-300);
                x.copy_from_slice(&trial);
                cost = c;
                mu = (mu * 0.3).max(1e-9);
                improved = true;
                if rel < 1e-10 {
                    return (iterations, cost);
                }
                break;
            }
            mu *= 10.0;
        }
        if !improved {
            break;
        }
    }
    (iterations, cost)
}

fn params_of(model: &Model, lay: &Layout, x: &[f64]) -> Params {
    // Rotations past π are reported as their equivalent below π (the optimiser may wander past it).
    let mut x = x.to_vec();
    for i in (0..lay.hands).step_by(3) {
        if DVec3::new(x[i], x[i + 1], x[i + 2]).length() > std::f64::consts::PI {
            let r = axis_angle(crate::rotation::rodrigues([x[i], x[i + 1], x[i + 2]]));
            x[i..i + 3].copy_from_slice(&r);
        }
    }
    let x = &x;
    let f = |r: std::ops::Range<usize>| x[r].iter().map(|&v| v as f32).collect::<Vec<f32>>();
    let three = |i: usize| [x[i] as f32, x[i + 1] as f32, x[i + 2] as f32];
    let kind = model.kind();
    Params {
        betas: f(lay.betas..lay.expr),
        expression: f(lay.expr..lay.transl),
        global_orient: three(0),
        body_pose: f(lay.body..lay.jaw),
        jaw_pose: if kind.has_face() {
            three(lay.jaw)
        } else {
            [0.0; 3]
        },
        left_hand_pose: f(lay.hands..lay.hands + lay.hand_len),
        right_hand_pose: f(lay.hands + lay.hand_len..lay.betas),
        transl: three(lay.transl),
        ..Default::default()
    }
}

fn errors(model: &Model, lay: &Layout, x: &[f64], data: &Data) -> (f64, f64) {
    let ev = evaluate(model, lay, x, &data.keypoints(), false);
    let d: Vec<(f64, f64)> = match data {
        Data::Points(t) => t
            .iter()
            .zip(&ev.points)
            .map(|(t, p)| (f64::from(t.weight), p.distance(t.position.as_dvec3())))
            .collect(),
        Data::Pixels(t, cam) => t
            .iter()
            .zip(&ev.points)
            .map(|(t, p)| {
                (
                    f64::from(t.weight),
                    cam.project_d(*p).0.distance(t.pixel.as_dvec2()),
                )
            })
            .collect(),
    };
    let used: Vec<f64> = d
        .iter()
        .filter(|(w, _)| *w > 0.0)
        .map(|(_, e)| *e)
        .collect();
    let mean = used.iter().sum::<f64>() / used.len().max(1) as f64;
    (mean, used.iter().copied().fold(0.0, f64::max))
}

fn check_targets(
    model: &Model,
    keypoints: impl Iterator<Item = (usize, f32, [f32; 3])>,
) -> Result<()> {
    let nk = model.num_keypoints() + model.num_vertices();
    let mut any = false;
    for (i, (kp, w, v)) in keypoints.enumerate() {
        if kp >= nk {
            return Err(value_error(
                "targets",
                format!(
                    "target {i}: keypoint {kp} is past the model's {nk} keypoints and vertices"
                ),
            ));
        }
        check_finite("targets", v.into_iter().chain([w]))?;
        if w < 0.0 {
            return Err(value_error(
                "targets",
                format!("target {i}: negative weight {w}"),
            ));
        }
        any |= w > 0.0;
    }
    if !any {
        return Err(Error::Empty("no target has a positive weight".into()));
    }
    Ok(())
}

/// Torso keypoints used for the rigid first stage: pelvis, hips, spine, shoulders, neck.
const TORSO: [usize; 8] = [0, 1, 2, 3, 6, 9, 16, 17];

/// Keypoints that move (nearly) rigidly with the trunk and head: the torso joints, the head's vertex joints
/// (nose, eyes, ears) and the face landmarks.
fn is_rigid_keypoint(model: &Model, k: usize) -> bool {
    let nj = model.num_joints();
    TORSO.contains(&k)
        || (nj..nj + 5).contains(&k) && model.kind().has_face()
        || k >= nj + model.vertex_joint_ids().len()
}

/// Mean distance between corresponding points after the best similarity transform of `fitted` onto `truth`
/// (PA-MPJPE): the error left once global position, orientation and scale — what a single view cannot tell —
/// are factored out.
pub fn aligned_error(fitted: &[Vec3], truth: &[Vec3]) -> f64 {
    let a: Vec<DVec3> = fitted.iter().map(|p| p.as_dvec3()).collect();
    let b: Vec<DVec3> = truth.iter().map(|p| p.as_dvec3()).collect();
    let (r, s, t) = similarity(&a, &b, true);
    a.iter()
        .zip(&b)
        .map(|(p, q)| (r * *p * s + t).distance(*q))
        .sum::<f64>()
        / a.len().max(1) as f64
}

impl Model {
    /// Fits pose, shape, expression, hands and translation to 3-D keypoints (metres).
    ///
    /// # Errors
    /// [`Error::Value`] when a target names a keypoint past [`Model::num_keypoints`], has a NaN or infinite
    /// position or weight, or a negative weight; [`Error::Empty`] when no target has a positive weight.
    ///
    /// ```
    /// use manikin_smplx::{builtin, fit::{FitOptions, Target3}, Params};
    /// let model = builtin::model(&Default::default())?;
    /// let truth = model.forward(&Params { body_pose: vec![0.2; 63], ..Default::default() })?;
    /// let targets: Vec<Target3> = truth.joints.iter().enumerate()
    ///     .map(|(k, &p)| Target3 { keypoint: k, position: p, weight: 1.0 })
    ///     .collect();
    /// let fit = model.fit_3d(&targets, &FitOptions::for_3d())?;
    /// assert!(fit.mean_error < 1e-3);
    /// # Ok::<(), manikin_smplx::Error>(())
    /// ```
    pub fn fit_3d(&self, targets: &[Target3], options: &FitOptions) -> Result<BodyFit> {
        check_targets(
            self,
            targets
                .iter()
                .map(|t| (t.keypoint, t.weight, t.position.to_array())),
        )?;
        let lay = Layout::new(self);
        let mut x = vec![0.0; lay.len];
        // Rigid start: Kabsch on the torso joints that have targets.
        let rest = self.rest_joints(&vec![0.0; self.num_coeffs()]);
        let pairs: Vec<(DVec3, DVec3)> = targets
            .iter()
            .filter(|t| t.weight > 0.0 && TORSO.contains(&t.keypoint))
            .map(|t| (rest[t.keypoint], t.position.as_dvec3()))
            .collect();
        if pairs.len() >= 3 {
            let src: Vec<DVec3> = pairs.iter().map(|p| p.0).collect();
            let dst: Vec<DVec3> = pairs.iter().map(|p| p.1).collect();
            let (r, _, t) = similarity(&src, &dst, false);
            x[..3].copy_from_slice(&axis_angle(r));
            // The root rotates about the pelvis: transl = t + R·J0 − J0.
            let tr = t + r * rest[0] - rest[0];
            x[lay.transl..lay.transl + 3].copy_from_slice(&tr.to_array());
        }
        self.run_stages(&lay, &mut x, &Data::Points(targets), options)
    }

    /// Fits a body to 2-D keypoints seen by `camera`; the body's translation in the camera frame is estimated
    /// (returned as `params.transl`), along with global orientation, pose, shape, expression and hands.
    ///
    /// # Errors
    /// As [`Model::fit_3d`] for the targets; [`Error::Value`] also when the camera has a NaN or infinite value or
    /// a focal length that is not positive.
    pub fn fit_2d(
        &self,
        targets: &[Target2],
        camera: &Camera,
        options: &FitOptions,
    ) -> Result<BodyFit> {
        check_targets(
            self,
            targets
                .iter()
                .map(|t| (t.keypoint, t.weight, [t.pixel.x, t.pixel.y, 0.0])),
        )?;
        check_finite(
            "camera",
            [camera.focal, camera.principal.x, camera.principal.y],
        )?;
        if camera.focal <= 0.0 {
            return Err(value_error("camera", "focal length must be positive"));
        }
        let lay = Layout::new(self);
        let mut x = vec![0.0; lay.len];
        // Depth from the ratio of 3-D to 2-D torso size (SMPLify's initialisation), x/y from the centroid.
        let rest = self.rest_joints(&vec![0.0; self.num_coeffs()]);
        let used: Vec<&Target2> = targets
            .iter()
            .filter(|t| t.weight > 0.0 && TORSO.contains(&t.keypoint))
            .collect();
        let used: Vec<&Target2> = if used.len() >= 2 {
            used
        } else {
            targets.iter().filter(|t| t.weight > 0.0).collect()
        };
        let c2: DVec2 = used.iter().map(|t| t.pixel.as_dvec2()).sum::<DVec2>() / used.len() as f64;
        let c3: DVec3 = used
            .iter()
            .map(|t| rest.get(t.keypoint).copied().unwrap_or(rest[0]))
            .sum::<DVec3>()
            / used.len() as f64;
        let spread2: f64 = used
            .iter()
            .map(|t| t.pixel.as_dvec2().distance(c2))
            .sum::<f64>();
        let spread3: f64 = used
            .iter()
            .map(|t| {
                rest.get(t.keypoint)
                    .copied()
                    .unwrap_or(rest[0])
                    .truncate()
                    .distance(c3.truncate())
            })
            .sum::<f64>();
        let f = f64::from(camera.focal);
        let depth = if spread2 > 1e-9 && spread3 > 1e-9 {
            f * spread3 / spread2
        } else {
            3.0
        };
        let off = (c2 - camera.principal.as_dvec2()) * (depth / f);
        let t = DVec3::new(off.x, -off.y, -depth) - c3;
        x[lay.transl..lay.transl + 3].copy_from_slice(&t.to_array());
        let data = Data::Pixels(targets, *camera);
        // Rigid stage on the torso and the head's keypoints: the face tells front from back, which the torso
        // alone cannot. The body may face away: try the start turned by 180° about y too, keep the better.
        let rigid_targets: Vec<Target2> = targets
            .iter()
            .copied()
            .filter(|t| is_rigid_keypoint(self, t.keypoint))
            .collect();
        let rigid_data = if rigid_targets.len() >= 3 {
            Data::Pixels(&rigid_targets, *camera)
        } else {
            Data::Pixels(targets, *camera)
        };
        let rigid = Free {
            global: true,
            body: false,
            hands: false,
            face: false,
            shape: false,
            transl: true,
        };
        let mut best: Option<(f64, Vec<f64>, usize)> = None;
        let starts: Vec<Vec<f64>> = match &options.init {
            // The given pose (its orientation included) is the one start.
            Some(init) => {
                let mut start = silhouette::x_of(&lay, init);
                start[lay.betas..lay.transl].fill(0.0);
                start[lay.transl..].copy_from_slice(&x[lay.transl..]);
                vec![start]
            }
            None => [0.0, std::f64::consts::PI]
                .map(|turn| {
                    let mut trial = x.clone();
                    trial[1] = turn;
                    trial
                })
                .to_vec(),
        };
        for mut trial in starts {
            let (it, cost) = stage(
                self,
                &lay,
                &mut trial,
                &rigid_data,
                &lay.free_mask(rigid),
                options,
                1.0,
            );
            if best.as_ref().is_none_or(|b| cost < b.0) {
                best = Some((cost, trial, it));
            }
        }
        let (cost, start, it) = best.expect("two starts");
        x = start;
        let mut fit = self.run_stages(&lay, &mut x, &data, options)?;
        fit.stages.insert(
            0,
            Stage {
                name: "camera",
                iterations: it,
                cost,
            },
        );
        Ok(fit)
    }

    fn run_stages(
        &self,
        lay: &Layout,
        x: &mut [f64],
        data: &Data,
        options: &FitOptions,
    ) -> Result<BodyFit> {
        let body = Free {
            global: true,
            body: true,
            hands: false,
            face: false,
            shape: options.shape,
            transl: true,
        };
        let all = Free {
            hands: options.hands && self.kind().has_hands(),
            face: options.expression && self.kind().has_face(),
            ..body
        };
        let mut stages = Vec::new();
        if options.init.is_none() {
            mean_pose(lay, x);
        }
        // With `face_weight`, the face waits for a stage of its own after the body and hands are fitted: it
        // moves the expression, jaw and head pose only, so its points cannot pull the shape or the distance.
        let face_last = options.face_weight.is_some() && all.face;
        let without_face =
            data.face_scaled(if face_last { 0.0 } else { 1.0 }, self.num_keypoints());
        let body_data = without_face.data();
        let (it, cost) = stage(self, lay, x, &body_data, &lay.free_mask(body), options, 1.0);
        stages.push(Stage {
            name: "body",
            iterations: it,
            cost,
        });
        let all = Free {
            face: all.face && !face_last,
            ..all
        };
        let (it, cost) = stage(
            self,
            lay,
            x,
            &body_data,
            &lay.free_mask(all),
            options,
            options.final_prior_scale,
        );
        stages.push(Stage {
            name: if face_last { "hands" } else { "hands and face" },
            iterations: it,
            cost,
        });
        if let (true, Some(w)) = (face_last, options.face_weight) {
            let with_face = data.face_scaled(w, self.num_keypoints());
            let face = Free {
                global: false,
                body: true,
                hands: false,
                face: true,
                shape: false,
                transl: false,
            };
            let (it, cost) = stage(
                self,
                lay,
                x,
                &with_face.data(),
                &lay.free_mask(face),
                options,
                options.final_prior_scale,
            );
            stages.push(Stage {
                name: "face",
                iterations: it,
                cost,
            });
        }
        let (mean_error, max_error) = errors(self, lay, x, data);
        Ok(BodyFit {
            params: params_of(self, lay, x),
            mean_error,
            max_error,
            stages,
        })
    }
}

/// Which parts of an OpenPose detection become targets (the body always does).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeypointParts {
    /// The 2 × 21 hand points.
    pub hands: bool,
    /// The 51 static face points.
    pub face: bool,
}

impl KeypointParts {
    /// Body, hands and face.
    pub const ALL: Self = Self {
        hands: true,
        face: true,
    };
    /// The body only.
    pub const BODY: Self = Self {
        hands: false,
        face: false,
    };
}

/// OpenPose BODY_25 + hands + face keypoints of one person as 2-D targets (confidence as weight), the parts
/// `parts` names. Left out: undetected points (confidence 0) and the body points SMPLify-X ignores (OpenPose's
/// neck and hips sit elsewhere than SMPL-X's joints). Face points 17..68 map to the 51 static landmarks.
pub fn openpose_targets(
    person: &manikin_io::openpose::Person,
    parts: KeypointParts,
) -> Vec<Target2> {
    let KeypointParts { hands, face } = parts;
    let mut out = Vec::new();
    let mut push = |kp: u8, p: &[f32; 3], w: f32| {
        if p[2] > 0.0 && w > 0.0 {
            out.push(Target2 {
                keypoint: kp as usize,
                pixel: Vec2::new(p[0], p[1]),
                weight: p[2] * w,
            });
        }
    };
    for (i, p) in person.body.iter().enumerate().take(25) {
        push(
            OPENPOSE_BODY25[i],
            p,
            if OPENPOSE_BODY25_IGNORED.contains(&i) {
                0.0
            } else {
                1.0
            },
        );
    }
    if hands {
        for (map, pts) in [
            (&OPENPOSE_LEFT_HAND, &person.left_hand),
            (&OPENPOSE_RIGHT_HAND, &person.right_hand),
        ] {
            for (i, p) in pts.iter().enumerate().take(21) {
                push(map[i], p, 1.0);
            }
        }
    }
    if face {
        for (i, p) in person
            .face
            .iter()
            .enumerate()
            .skip(OPENPOSE_FACE_FIRST)
            .take(51)
        {
            push((76 + i - OPENPOSE_FACE_FIRST) as u8, p, 1.0);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{builtin, LoadOptions};

    /// The analytic Jacobian of every kind of keypoint (skeleton, vertex joint, landmark, contour) matches
    /// central differences, pose correctives and hand PCA included.
    #[test]
    fn jacobian_matches_central_differences() {
        for use_pca in [true, false] {
            let model = builtin::model(&LoadOptions {
                use_pca,
                use_face_contour: true,
                ..Default::default()
            })
            .unwrap();
            let lay = Layout::new(&model);
            let mut x: Vec<f64> = (0..lay.len)
                .map(|i| 0.3 * ((i as f64 * 1.7).sin()))
                .collect();
            x[lay.transl + 2] = -3.0;
            let needed = [0, 4, 20, 37, 54, 55, 60, 70, 80, 120, 130, 143];
            let ev = evaluate(&model, &lay, &x, &needed, true);
            let mut worst = 0.0f64;
            for col in 0..lay.len {
                let h = 1e-6;
                let (mut a, mut b) = (x.clone(), x.clone());
                a[col] += h;
                b[col] -= h;
                let (pa, pb) = (
                    evaluate(&model, &lay, &a, &needed, false),
                    evaluate(&model, &lay, &b, &needed, false),
                );
                for i in 0..needed.len() {
                    let fd = (pa.points[i] - pb.points[i]) / (2.0 * h);
                    worst = worst.max((fd - DVec3::from(ev.jac[i][col])).length());
                }
            }
            // Coordinates are f32 inside the model arrays: differences of 1e-6 resolve to ~1e-6 relative.
            assert!(
                worst < 2e-4,
                "use_pca {use_pca}: largest Jacobian error {worst:e}"
            );
        }
    }
}
