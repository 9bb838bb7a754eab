//! The forward pass: parameters → posed mesh, keypoints and joint transforms, exactly as the reference package
//! (`smplx.SMPLX.forward` → `lbs`), one body or a batch.

use std::mem::MaybeUninit;

use glam::{DMat3, DVec3, Mat4, Vec3};

use crate::error::{check_finite, shape_error};
use crate::model::{Model, CONTOUR_POINTS};
use crate::rotation::rodrigues;
use crate::Result;

/// Pose and shape of one body, named and laid out as the reference package's inputs (axis-angle, radians).
///
/// Every vector is either empty (all zeros) or exactly the model's size: `betas` [`Model::num_betas`],
/// `expression` [`Model::num_expression`], `body_pose` 3 × [`ModelKind::num_body_joints`](crate::ModelKind),
/// hand poses [`Model::hand_pose_len`] (PCA coefficients or 45 axis-angle values).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Params {
    /// Shape coefficients.
    pub betas: Vec<f32>,
    /// Expression coefficients (SMPL-X).
    pub expression: Vec<f32>,
    /// Rotation of the root (pelvis).
    pub global_orient: [f32; 3],
    /// Rotations of the body joints, 3 values each, in joint order.
    pub body_pose: Vec<f32>,
    /// Jaw rotation (SMPL-X).
    pub jaw_pose: [f32; 3],
    /// Left eye rotation (SMPL-X).
    pub leye_pose: [f32; 3],
    /// Right eye rotation (SMPL-X).
    pub reye_pose: [f32; 3],
    /// Left hand: PCA coefficients or 15 × 3 axis-angle values.
    pub left_hand_pose: Vec<f32>,
    /// Right hand: PCA coefficients or 15 × 3 axis-angle values.
    pub right_hand_pose: Vec<f32>,
    /// Translation added last to vertices and keypoints.
    pub transl: [f32; 3],
}

/// Pose as one rotation matrix per skeleton joint, like the reference `SMPLXLayer`: no PCA, no hand mean.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RotationParams {
    /// Shape coefficients (empty or [`Model::num_betas`]).
    pub betas: Vec<f32>,
    /// Expression coefficients (empty or [`Model::num_expression`]).
    pub expression: Vec<f32>,
    /// One rotation per skeleton joint in joint order (empty: all identity).
    pub rotations: Vec<glam::Mat3>,
    /// Translation added last.
    pub transl: [f32; 3],
}

/// The result of a forward pass.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// Posed mesh vertices (translation included).
    pub vertices: Vec<Vec3>,
    /// Keypoints: skeleton joints, vertex joints, face landmarks (127 or 144 for SMPL-X), translation included.
    pub joints: Vec<Vec3>,
    /// Axis-angle pose of every joint, the hand mean included (`3 × J` values).
    pub full_pose: Vec<f32>,
    /// Template plus shape blend shapes: no expression, no pose, no translation (as the reference).
    pub v_shaped: Vec<Vec3>,
    /// Rest-pose joint positions regressed from the shaped and expressed mesh.
    pub rest_joints: Vec<Vec3>,
    /// World transform of every skeleton joint (rotation and position, translation included): a point `p` in the
    /// joint's rest frame `p − rest_joint` maps to `transform · p`.
    pub transforms: Vec<Mat4>,
}

/// What a forward pass needs per body, once the parameters are checked.
pub(crate) struct Prepared {
    pub(crate) coeffs: Vec<f32>,
    pub(crate) rotations: Vec<DMat3>,
    pub(crate) full_pose: Vec<f32>,
    pub(crate) transl: [f32; 3],
}

fn sized(name: &str, v: &[f32], want: usize) -> Result<()> {
    if !v.is_empty() && v.len() != want {
        return Err(shape_error(
            name,
            format!("{want} values (or none)"),
            v.len().to_string(),
        ));
    }
    check_finite(name, v.iter().copied())
}

/// Bodies per block of a batch: one matrix product per block (parallel inside), which bounds the scratch.
const BLOCK: usize = 64;

impl Model {
    /// Poses one body.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when `betas`, `expression`, `body_pose` or a hand pose is neither
    /// empty nor of the model's length; [`Error::Value`](crate::Error::Value) on a NaN or infinite parameter.
    ///
    /// ```
    /// use manikin_smplx::{builtin, Params};
    /// let model = builtin::model(&Default::default())?;
    /// let mut params = Params::default();
    /// params.body_pose = vec![0.0; 63];
    /// params.body_pose[3 * 17 + 2] = 1.0; // left elbow (joint 18) bends about z
    /// let out = model.forward(&params)?;
    /// assert_eq!(out.joints.len(), 127);
    /// # Ok::<(), manikin_smplx::Error>(())
    /// ```
    pub fn forward(&self, params: &Params) -> Result<Output> {
        let p = self.prepare(params)?;
        Ok(self
            .run(std::slice::from_ref(&p))
            .pop()
            .expect("one body in, one out"))
    }

    /// Poses a batch of bodies (in parallel with the `rayon` feature).
    ///
    /// # Errors
    /// As [`Model::forward`], for the first body that fails.
    pub fn forward_batch(&self, params: &[Params]) -> Result<Vec<Output>> {
        let prepared = params
            .iter()
            .map(|p| self.prepare(p))
            .collect::<Result<Vec<_>>>()?;
        Ok(self.run_blocks(&prepared))
    }

    /// Poses one body from rotation matrices (the reference `SMPLXLayer`).
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when `betas` or `expression` is neither empty nor of the model's
    /// length, or `rotations` is neither empty nor one matrix per joint; [`Error::Value`](crate::Error::Value) on
    /// a NaN or infinite value.
    pub fn forward_rotations(&self, params: &RotationParams) -> Result<Output> {
        let p = self.prepare_rotations(params)?;
        Ok(self
            .run(std::slice::from_ref(&p))
            .pop()
            .expect("one body in, one out"))
    }

    /// Poses a batch of bodies given as rotation matrices.
    ///
    /// # Errors
    /// As [`Model::forward_rotations`], for the first body that fails.
    pub fn forward_rotations_batch(&self, params: &[RotationParams]) -> Result<Vec<Output>> {
        let prepared = params
            .iter()
            .map(|p| self.prepare_rotations(p))
            .collect::<Result<Vec<_>>>()?;
        Ok(self.run_blocks(&prepared))
    }

    /// Area-weighted unit normals of posed vertices (e.g. [`Output::vertices`]).
    pub fn vertex_normals(&self, vertices: &[Vec3]) -> Vec<Vec3> {
        manikin_io::vertex_normals(vertices, &self.faces)
    }

    fn run_blocks(&self, prepared: &[Prepared]) -> Vec<Output> {
        prepared.chunks(BLOCK).flat_map(|c| self.run(c)).collect()
    }

    pub(crate) fn coefficients(&self, betas: &[f32], expression: &[f32]) -> Result<Vec<f32>> {
        let (nb, ne) = (self.num_betas(), self.num_expression());
        sized("betas", betas, nb)?;
        sized("expression", expression, ne)?;
        let mut coeffs = vec![0.0; nb + ne];
        coeffs[..betas.len()].copy_from_slice(betas);
        coeffs[nb..nb + expression.len()].copy_from_slice(expression);
        Ok(coeffs)
    }

    /// The full axis-angle pose (`3 × J`, hand mean included) of `params`, checked.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) when `body_pose` or a hand pose is neither empty nor of the model's
    /// length; [`Error::Value`](crate::Error::Value) on a NaN or infinite pose or translation value.
    pub fn full_pose(&self, params: &Params) -> Result<Vec<f64>> {
        let kind = self.kind;
        let nbody = 3 * kind.num_body_joints();
        sized("body_pose", &params.body_pose, nbody)?;
        for (name, v) in [
            ("global_orient", &params.global_orient),
            ("jaw_pose", &params.jaw_pose),
            ("leye_pose", &params.leye_pose),
            ("reye_pose", &params.reye_pose),
            ("transl", &params.transl),
        ] {
            check_finite(name, v.iter().copied())?;
        }
        let mut pose = Vec::with_capacity(3 * self.num_joints());
        pose.extend(params.global_orient.iter().map(|&x| f64::from(x)));
        if params.body_pose.is_empty() {
            pose.resize(3 + nbody, 0.0);
        } else {
            pose.extend(params.body_pose.iter().map(|&x| f64::from(x)));
        }
        if kind.has_face() {
            for v in [&params.jaw_pose, &params.leye_pose, &params.reye_pose] {
                pose.extend(v.iter().map(|&x| f64::from(x)));
            }
        }
        if let Some(hands) = &self.hands {
            let n = self.hand_pose_len();
            for (side, (name, hp)) in [
                ("left_hand_pose", &params.left_hand_pose),
                ("right_hand_pose", &params.right_hand_pose),
            ]
            .into_iter()
            .enumerate()
            {
                sized(name, hp, n)?;
                let mut aa = [0.0f64; 45];
                if self.options.use_pca {
                    for (c, &coef) in hp.iter().enumerate() {
                        let row = &hands.components[side][45 * c..45 * (c + 1)];
                        for (a, &b) in aa.iter_mut().zip(row) {
                            *a += f64::from(coef) * f64::from(b);
                        }
                    }
                } else {
                    for (a, &b) in aa.iter_mut().zip(hp.iter()) {
                        *a = f64::from(b);
                    }
                }
                for (a, &m) in aa.iter_mut().zip(&hands.mean[side]) {
                    *a += f64::from(m);
                }
                pose.extend_from_slice(&aa);
            }
        }
        debug_assert_eq!(pose.len(), 3 * self.num_joints());
        Ok(pose)
    }

    pub(crate) fn prepare(&self, params: &Params) -> Result<Prepared> {
        let coeffs = self.coefficients(&params.betas, &params.expression)?;
        let pose = self.full_pose(params)?;
        let rotations = pose
            .chunks_exact(3)
            .map(|r| rodrigues([r[0], r[1], r[2]]))
            .collect();
        Ok(Prepared {
            coeffs,
            rotations,
            full_pose: pose.iter().map(|&x| x as f32).collect(),
            transl: params.transl,
        })
    }

    fn prepare_rotations(&self, params: &RotationParams) -> Result<Prepared> {
        let coeffs = self.coefficients(&params.betas, &params.expression)?;
        check_finite("transl", params.transl.iter().copied())?;
        let nj = self.num_joints();
        if !params.rotations.is_empty() && params.rotations.len() != nj {
            return Err(shape_error(
                "rotations",
                format!("{nj} matrices (or none)"),
                params.rotations.len().to_string(),
            ));
        }
        check_finite(
            "rotations",
            params.rotations.iter().flat_map(|m| m.to_cols_array()),
        )?;
        let rotations: Vec<DMat3> = if params.rotations.is_empty() {
            vec![DMat3::IDENTITY; nj]
        } else {
            params.rotations.iter().map(|m| m.as_dmat3()).collect()
        };
        let full_pose = rotations
            .iter()
            .flat_map(|&m| crate::rotation::axis_angle(m).map(|x| x as f32))
            .collect();
        Ok(Prepared {
            coeffs,
            rotations,
            full_pose,
            transl: params.transl,
        })
    }

    /// The forward pass for a block of prepared bodies: every blend shape as one matrix product per block.
    pub(crate) fn run(&self, block: &[Prepared]) -> Vec<Output> {
        let nj = self.num_joints();
        let (nb, k) = (self.num_betas(), self.num_coeffs());
        let np = 9 * (nj - 1);
        let b = block.len();

        // One coefficient row per body: betas, expressions, then the pose feature (R − I of joints 1..J−1,
        // row-major) when pose correctives are on. One blend gives v_shaped (the betas' columns, an output) and
        // the shaped, expressed and pose-corrected mesh (skinned in place into the vertices).
        let kc = if self.pose_correctives { k + np } else { k };
        let mut coeff_block = vec![0.0f32; b * kc];
        for (row, p) in coeff_block.chunks_exact_mut(kc.max(1)).zip(block) {
            row[..k].copy_from_slice(&p.coeffs);
            if self.pose_correctives {
                for (j, r) in p.rotations.iter().enumerate().skip(1) {
                    let d = *r - DMat3::IDENTITY;
                    for rr in 0..3 {
                        for cc in 0..3 {
                            row[k + 9 * (j - 1) + 3 * rr + cc] = d.col(cc)[rr] as f32;
                        }
                    }
                }
            }
        }
        // Outputs left uninitialised (blend writes every value), which saves zeroing 2 × 126 KB per body.
        let nv = self.num_vertices();
        let empty = || -> Vec<Vec<Vec3>> { (0..b).map(|_| Vec::with_capacity(nv)).collect() };
        let (mut v_shaped, mut posed) = (empty(), empty());
        self.dirs.blend(
            &self.v_template,
            &coeff_block,
            kc,
            nb,
            kc,
            &mut spare_floats(&mut v_shaped, nv),
            &mut spare_floats(&mut posed, nv),
        );
        for mesh in v_shaped.iter_mut().chain(posed.iter_mut()) {
            // SAFETY: `blend` initialised all 3 · nv floats of every output (its contract), i.e. nv `Vec3`s.
            unsafe { mesh.set_len(nv) };
        }

        let work: Vec<_> = block.iter().zip(posed).zip(v_shaped).collect();
        let finish = |((p, posed), v_shaped): ((&Prepared, Vec<Vec3>), Vec<Vec3>)| {
            self.finish(p, posed, v_shaped)
        };
        #[cfg(feature = "rayon")]
        {
            use rayon::prelude::*;
            work.into_par_iter().map(finish).collect()
        }
        #[cfg(not(feature = "rayon"))]
        work.into_iter().map(finish).collect()
    }

    /// Rest joints of a coefficient vector (f64, `J_regressor` of the shaped and expressed mesh).
    pub(crate) fn rest_joints(&self, coeffs: &[f32]) -> Vec<DVec3> {
        let k = self.num_coeffs();
        (0..self.num_joints())
            .map(|j| {
                let mut p = [0.0f64; 3];
                for (c, pc) in p.iter_mut().enumerate() {
                    let dirs = &self.joint_shape_dirs[(3 * j + c) * k..(3 * j + c + 1) * k];
                    *pc = self.joint_template[3 * j + c]
                        + dirs
                            .iter()
                            .zip(coeffs)
                            .map(|(&d, &x)| d * f64::from(x))
                            .sum::<f64>();
                }
                DVec3::from(p)
            })
            .collect()
    }

    /// Forward kinematics: world rotation and position of every joint (translation not included).
    pub(crate) fn kinematics(&self, rotations: &[DMat3], rest: &[DVec3]) -> Vec<(DMat3, DVec3)> {
        let mut world: Vec<(DMat3, DVec3)> = Vec::with_capacity(rest.len());
        for (j, parent) in self.parents.iter().enumerate() {
            world.push(match *parent {
                None => (rotations[j], rest[j]),
                Some(p) => {
                    let (rp, tp) = world[p];
                    (rp * rotations[j], tp + rp * (rest[j] - rest[p]))
                }
            });
        }
        world
    }

    /// Skins `vertices` (the shaped, expressed and pose-corrected mesh) in place and assembles the output.
    fn finish(&self, p: &Prepared, mut vertices: Vec<Vec3>, v_shaped: Vec<Vec3>) -> Output {
        let rest = self.rest_joints(&p.coeffs);
        let world = self.kinematics(&p.rotations, &rest);
        // Skinning matrices A_j = [R | t − R·J_j] as four columns of four f32 (the fourth lane unused).
        let skin: Vec<[f32; 16]> = world
            .iter()
            .zip(&rest)
            .map(|((r, t), j)| {
                let o = *t - *r * *j;
                let mut m = [0.0f32; 16];
                for (c, col) in [r.x_axis, r.y_axis, r.z_axis, o].iter().enumerate() {
                    m[4 * c..4 * c + 3].copy_from_slice(&col.as_vec3().to_array());
                }
                m
            })
            .collect();
        crate::linalg::skin(&mut vertices, &self.skin_weights, &skin, self.dirs.kernel());

        let transl = Vec3::from(p.transl);
        let mut joints: Vec<Vec3> = Vec::with_capacity(self.num_keypoints());
        joints.extend(world.iter().map(|(_, t)| t.as_vec3()));
        joints.extend(self.vertex_joint_ids.iter().map(|&v| vertices[v as usize]));
        if let Some(lmk) = &self.landmarks {
            let at = |f: u32, bary: &[f32; 3]| {
                let tri = self.faces[f as usize];
                (0..3)
                    .map(|c| vertices[tri[c] as usize] * bary[c])
                    .sum::<Vec3>()
            };
            joints.extend(lmk.faces.iter().zip(&lmk.bary).map(|(&f, b)| at(f, b)));
            if let Some((faces, bary)) = &lmk.contour {
                let row = contour_row(&p.rotations);
                let range = row * CONTOUR_POINTS..(row + 1) * CONTOUR_POINTS;
                joints.extend(
                    faces[range.clone()]
                        .iter()
                        .zip(&bary[range])
                        .map(|(&f, b)| at(f, b)),
                );
            }
        }
        for v in joints.iter_mut().chain(vertices.iter_mut()) {
            *v += transl;
        }
        let transforms = world
            .iter()
            .map(|(r, t)| {
                let m = Mat4::from_mat3(r.as_mat3());
                Mat4::from_cols(
                    m.x_axis,
                    m.y_axis,
                    m.z_axis,
                    (t.as_vec3() + transl).extend(1.0),
                )
            })
            .collect();
        Output {
            vertices,
            joints,
            full_pose: p.full_pose.clone(),
            v_shaped,
            rest_joints: rest.iter().map(|j| j.as_vec3()).collect(),
            transforms,
        }
    }
}

/// The first `n` unused vertices of each mesh's capacity as `3n` flat floats, for the products to fill.
fn spare_floats(meshes: &mut [Vec<Vec3>], n: usize) -> Vec<&mut [MaybeUninit<f32>]> {
    meshes
        .iter_mut()
        .map(|m| {
            const { assert!(size_of::<Vec3>() == 12 && align_of::<Vec3>() == 4) };
            let spare = &mut m.spare_capacity_mut()[..n];
            // SAFETY: `Vec3` is three f32 (`repr(C)`, size 12, align 4), so n of them are 3n f32 in place.
            unsafe { std::slice::from_raw_parts_mut(spare.as_mut_ptr().cast(), 3 * n) }
        })
        .collect()
}

/// The contour look-up row for the neck chain's yaw, as the reference: `round_half_even(min(−yaw°, 39))`, negative
/// angles folded to rows 40..78.
pub(crate) fn contour_row(rotations: &[DMat3]) -> usize {
    let mut rel = DMat3::IDENTITY;
    for j in [12, 9, 6, 3, 0] {
        rel = rotations[j] * rel;
    }
    let (m00, m10, m20) = (rel.col(0).x, rel.col(0).y, rel.col(0).z);
    let yaw = (-m20).atan2((m00 * m00 + m10 * m10).sqrt());
    let a = (-yaw.to_degrees()).min(39.0).round_ties_even() as i64;
    if a >= 0 {
        a as usize
    } else if a < -39 {
        78
    } else {
        (39 - a) as usize
    }
}
