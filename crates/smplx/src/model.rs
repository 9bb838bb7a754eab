//! A body model loaded from the official `.npz` layout (SMPL-X, SMPL+H, SMPL), validated and stored in the
//! layout the forward pass streams.

use std::path::Path;

use manikin_io::npz::{Array, Npz};

use crate::error::{check_finite, shape_error, value_error};
use crate::joints::{SMPLH_VERTEX_JOINT_IDS, SMPLX_VERTEX_JOINT_IDS};
use crate::linalg::{Panels, Simd};
use crate::sparse::{Chunked, Csr};
use crate::{Error, Result};

/// Shape directions in the official v1.1 SMPL-X layout before the expression block.
pub const SHAPE_SPACE_DIM: usize = 300;
/// Expression directions in the v1.1 layout.
pub const EXPRESSION_SPACE_DIM: usize = 100;
/// Rows of the contour look-up table (neck yaw from −39° to 39°).
pub const CONTOUR_ROWS: usize = 79;
/// Landmarks per contour row.
pub const CONTOUR_POINTS: usize = 17;

/// Which model family a file holds, told by its joint count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// SMPL: 24 joints, 23 body joints, no hands or face.
    Smpl,
    /// SMPL+H: 52 joints, 21 body joints and 2 × 15 hand joints.
    SmplH,
    /// SMPL-X: 55 joints, 21 body joints, jaw and eyes, 2 × 15 hand joints, face landmarks, expressions.
    SmplX,
}

impl ModelKind {
    fn from_joints(j: usize) -> Option<Self> {
        match j {
            24 => Some(Self::Smpl),
            52 => Some(Self::SmplH),
            55 => Some(Self::SmplX),
            _ => None,
        }
    }

    /// Skeleton joints, root included.
    pub fn num_joints(self) -> usize {
        match self {
            Self::Smpl => 24,
            Self::SmplH => 52,
            Self::SmplX => 55,
        }
    }

    /// Joints driven by `body_pose`.
    pub fn num_body_joints(self) -> usize {
        match self {
            Self::Smpl => 23,
            Self::SmplH | Self::SmplX => 21,
        }
    }

    /// Whether the model has hands (`left_hand_pose`, `right_hand_pose`).
    pub fn has_hands(self) -> bool {
        self != Self::Smpl
    }

    /// Whether the model has jaw, eyes, expressions and face landmarks.
    pub fn has_face(self) -> bool {
        self == Self::SmplX
    }
}

/// Options applied when a model is loaded, with the reference package's defaults (`smplx.create`).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadOptions {
    /// Shape coefficients used (default 10; at most 300, or what the file has).
    pub num_betas: usize,
    /// Expression coefficients used (default 10; at most 100, or 10 with the v1.0 layout).
    pub num_expression: usize,
    /// Hand poses given as PCA coefficients (default `true`, as the reference).
    pub use_pca: bool,
    /// PCA coefficients per hand when `use_pca` (default 6; at most 45).
    pub num_pca_comps: usize,
    /// `false` (default): the file's mean hand pose is added to the hand pose, so zero is a relaxed hand.
    pub flat_hand_mean: bool,
    /// Append the 17 face-contour landmarks to the output keypoints (needs `dynamic_lmk_*` in the file).
    pub use_face_contour: bool,
    /// Vertices the 21 extra keypoints are picked from; `None` uses the official ids (SMPL-X, or SMPL/SMPL+H).
    pub vertex_joint_ids: Option<Vec<u32>>,
    /// The instruction set of the blends and skinning (default [`Simd::Auto`], the widest the CPU runs); a path
    /// the CPU cannot run is an error at load time.
    pub simd: Simd,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            num_betas: 10,
            num_expression: 10,
            use_pca: true,
            num_pca_comps: 6,
            flat_hand_mean: false,
            use_face_contour: false,
            vertex_joint_ids: None,
            simd: Simd::Auto,
        }
    }
}

impl LoadOptions {
    /// Defaults with 45 axis-angle values per hand instead of PCA coefficients.
    pub fn axis_angle_hands() -> Self {
        Self {
            use_pca: false,
            ..Self::default()
        }
    }
}

/// Per-hand PCA basis and mean (MANO), left then right.
#[derive(Clone, Debug, PartialEq)]
pub struct Hands {
    /// `num_pca_comps × 45` basis rows per hand (all 45 rows when PCA is off, for conversions).
    pub components: [Vec<f32>; 2],
    /// Mean hand pose (axis-angle, 45 values) per hand; zeros with `flat_hand_mean`.
    pub mean: [Vec<f32>; 2],
}

/// Face landmarks as barycentric points on mesh triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmarks {
    /// Triangle of each static landmark.
    pub faces: Vec<u32>,
    /// Barycentric coordinates of each static landmark.
    pub bary: Vec<[f32; 3]>,
    /// Contour look-up table (`CONTOUR_ROWS × CONTOUR_POINTS` triangles and barycentrics), if loaded.
    pub contour: Option<(Vec<u32>, Vec<[f32; 3]>)>,
}

/// UV layout: texture coordinates per face corner (`vt`, `ft` of the file).
#[derive(Clone, Debug, PartialEq)]
pub struct UvLayout {
    /// Texture coordinates.
    pub vt: Vec<[f32; 2]>,
    /// For each mesh triangle, the index into `vt` of each corner.
    pub ft: Vec<[u32; 3]>,
}

/// Skinning weights truncated to the `k` largest per vertex and renormalised (what glTF's JOINTS_0/WEIGHTS_0 hold).
#[derive(Clone, Debug, PartialEq)]
pub struct TopWeights {
    /// Entries per vertex.
    pub k: usize,
    /// `V × k` joint indices, largest weight first (unused slots: joint 0 with weight 0).
    pub joints: Vec<u32>,
    /// `V × k` weights, each vertex's summing to 1.
    pub weights: Vec<f32>,
}

/// A loaded body model. Parameters are passed per call (explicit batching, nothing batch-sized inside).
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) kind: ModelKind,
    pub(crate) options: LoadOptions,
    pub(crate) v_template: Vec<f32>,
    pub(crate) faces: Vec<[u32; 3]>,
    /// Every direction, `(3V, num_betas + num_expression + 9(J−1))` (rows in the file's `(V, 3)` order):
    /// betas, expressions, then pose correctives, side by side so that one pass blends them all.
    pub(crate) dirs: Panels,
    pub(crate) j_regressor: Csr,
    pub(crate) weights: Csr,
    /// The same weights chunked for the skinning loop.
    pub(crate) skin_weights: Chunked,
    pub(crate) parents: Vec<Option<usize>>,
    /// Rest joints of the template and their shape/expression directions, `J_regressor` applied (f64).
    pub(crate) joint_template: Vec<f64>,
    pub(crate) joint_shape_dirs: Vec<f64>,
    pub(crate) hands: Option<Hands>,
    pub(crate) landmarks: Option<Landmarks>,
    pub(crate) vertex_joint_ids: Vec<u32>,
    pub(crate) uv: Option<UvLayout>,
    pub(crate) pose_correctives: bool,
    pub(crate) pose_support: PoseSupport,
}

/// Per vertex, the joints whose pose-corrective directions move it: the fitter blends single vertices and
/// skips the rest (most joints' blocks are zero far from the joint; a dense model lists every joint).
#[derive(Clone, Debug)]
pub(crate) struct PoseSupport {
    /// Vertex `v`'s joints are `joints[offsets[v]..offsets[v + 1]]`.
    offsets: Vec<u32>,
    /// Joint indices, 1…J−1 (the root has no pose correctives).
    joints: Vec<u8>,
}

impl PoseSupport {
    /// The support of `posedirs` (`(V, 3, 9(J−1))` row-major) for `nv` vertices and `nj` joints.
    fn of(posedirs: &[f32], nv: usize, nj: usize) -> Self {
        let np = 9 * (nj - 1);
        let mut offsets = Vec::with_capacity(nv + 1);
        let mut joints = Vec::new();
        offsets.push(0);
        for vertex in posedirs.chunks_exact(3 * np.max(1)).take(nv) {
            for jj in 1..nj {
                let block = 9 * (jj - 1)..9 * jj;
                if (0..3).any(|c| vertex[c * np..][block.clone()].iter().any(|&x| x != 0.0)) {
                    // At most 55 joints (ModelKind).
                    joints.push(jj as u8);
                }
            }
            offsets.push(joints.len() as u32);
        }
        Self { offsets, joints }
    }

    /// The joints whose pose correctives move vertex `v`.
    #[inline]
    pub(crate) fn of_vertex(&self, v: usize) -> &[u8] {
        &self.joints[self.offsets[v] as usize..self.offsets[v + 1] as usize]
    }
}

fn get<'a>(npz: &'a Npz, key: &'static str) -> Result<&'a Array> {
    npz.get(key).ok_or(Error::Missing { key })
}

fn expect_shape(key: &str, a: &Array, want: &[usize]) -> Result<()> {
    if a.shape != want {
        return Err(shape_error(
            key,
            format!("{want:?}"),
            format!("{:?}", a.shape),
        ));
    }
    Ok(())
}

fn floats(key: &str, a: &Array) -> Result<Vec<f32>> {
    let v = a.to_f32();
    check_finite(key, v.iter().copied())?;
    Ok(v)
}

/// Integer indices, each `< bound`.
fn indices(key: &str, a: &Array, bound: usize) -> Result<Vec<u32>> {
    let v = a.to_i64().map_err(|e| value_error(key, e.to_string()))?;
    v.iter()
        .enumerate()
        .map(|(i, &x)| {
            if x < 0 || x as u64 >= bound as u64 {
                Err(value_error(
                    key,
                    format!("element {i} = {x} is outside 0..{bound}"),
                ))
            } else {
                Ok(x as u32)
            }
        })
        .collect()
}

impl Model {
    /// Reads a model file (`SMPLX_*.npz`, `SMPLH_*.npz`, `SMPL_*.npz`) with the given options.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read as an `.npz`; otherwise as [`Model::from_npz`].
    ///
    /// ```no_run
    /// use manikin_smplx::{LoadOptions, Model};
    /// let model = Model::read("models/smplx/SMPLX_NEUTRAL.npz", &LoadOptions::default())?;
    /// println!("{} vertices, {} joints", model.num_vertices(), model.num_joints());
    /// # Ok::<(), manikin_smplx::Error>(())
    /// ```
    pub fn read(path: impl AsRef<Path>, options: &LoadOptions) -> Result<Self> {
        Self::from_npz(&Npz::read(path)?, options)
    }

    /// Builds a model from the arrays of a model file, validating every shape, index and value.
    ///
    /// # Errors
    /// [`Error::Missing`] when a required array is absent; [`Error::Shape`] when an array's shape does not fit the
    /// others (or `shapedirs` has fewer than 20 directions for SMPL-X); [`Error::Value`] on a NaN or infinite
    /// value, an index out of range, a parent after its child, a joint count other than 24, 52 or 55, or
    /// `vertex_joint_ids` past the mesh.
    pub fn from_npz(npz: &Npz, options: &LoadOptions) -> Result<Self> {
        let kernel = options.simd.kernel().ok_or_else(|| {
            let available: Vec<&str> = Simd::available().iter().map(|s| s.name()).collect();
            value_error(
                "simd",
                format!(
                    "this CPU does not run {}; it runs {}",
                    options.simd,
                    available.join(", ")
                ),
            )
        })?;
        let vt = get(npz, "v_template")?;
        if vt.shape.len() != 2 || vt.shape[1] != 3 || vt.shape[0] == 0 {
            return Err(shape_error(
                "v_template",
                "(V, 3)",
                format!("{:?}", vt.shape),
            ));
        }
        let nv = vt.shape[0];
        let v_template = floats("v_template", vt)?;

        let kin = get(npz, "kintree_table")?;
        if kin.shape.len() != 2 || kin.shape[0] != 2 {
            return Err(shape_error(
                "kintree_table",
                "(2, J)",
                format!("{:?}", kin.shape),
            ));
        }
        let nj = kin.shape[1];
        let kind = ModelKind::from_joints(nj).ok_or_else(|| {
            value_error(
                "kintree_table",
                format!("{nj} joints: expected 24 (SMPL), 52 (SMPL+H) or 55 (SMPL-X)"),
            )
        })?;
        // Row 0 holds the parents; entry 0 is whatever the file has (−1, 4294967295, …): the root.
        let kin_values = kin.to_f64();
        let mut parents = vec![None; nj];
        for (i, parent) in parents.iter_mut().enumerate().skip(1) {
            let p = kin_values[i];
            if p.fract() != 0.0 || p < 0.0 || p >= i as f64 {
                return Err(value_error(
                    "kintree_table",
                    format!("parent of joint {i} is {p}: parents must come before their children"),
                ));
            }
            *parent = Some(p as usize);
        }

        let f = get(npz, "f")?;
        if f.shape.len() != 2 || f.shape[1] != 3 {
            return Err(shape_error("f", "(F, 3)", format!("{:?}", f.shape)));
        }
        let faces: Vec<[u32; 3]> = indices("f", f, nv)?
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();

        // Shape and expression directions, with the reference package's clamps.
        let sd = get(npz, "shapedirs")?;
        let total_dirs = match sd.shape.as_slice() {
            [v, 3] if *v == nv => 1,
            [v, 3, s] if *v == nv && *s > 0 => *s,
            _ => {
                return Err(shape_error(
                    "shapedirs",
                    format!("({nv}, 3, S)"),
                    format!("{:?}", sd.shape),
                ))
            }
        };
        let (num_betas, expr_start, num_expression) = if kind.has_face() {
            if total_dirs >= SHAPE_SPACE_DIM + EXPRESSION_SPACE_DIM {
                let ne = options.num_expression.min(EXPRESSION_SPACE_DIM);
                (options.num_betas.min(SHAPE_SPACE_DIM), SHAPE_SPACE_DIM, ne)
            } else if total_dirs >= 20 {
                // v1.0 layout: 10 shape and 10 expression directions.
                (
                    options.num_betas.min(10),
                    10,
                    options.num_expression.min(10),
                )
            } else {
                return Err(shape_error(
                    "shapedirs",
                    "at least 20 directions (10 shape + 10 expression) for SMPL-X",
                    total_dirs.to_string(),
                ));
            }
        } else {
            (options.num_betas.min(total_dirs.min(SHAPE_SPACE_DIM)), 0, 0)
        };
        let sd_all = floats("shapedirs", sd)?;
        let k = num_betas + num_expression;
        let mut shape_dirs = Vec::with_capacity(3 * nv * k);
        for row in sd_all.chunks_exact(total_dirs) {
            shape_dirs.extend_from_slice(&row[..num_betas]);
            shape_dirs.extend_from_slice(&row[expr_start..expr_start + num_expression]);
        }
        drop(sd_all);

        let np = 9 * (nj - 1);
        let pd = get(npz, "posedirs")?;
        expect_shape("posedirs", pd, &[nv, 3, np])?;
        let posedirs = floats("posedirs", pd)?;
        let pose_support = PoseSupport::of(&posedirs, nv, nj);
        let dirs = Panels::side_by_side(3 * nv, &[(&shape_dirs, k), (&posedirs, np)], kernel);
        drop((shape_dirs, posedirs));

        let jr = get(npz, "J_regressor")?;
        expect_shape("J_regressor", jr, &[nj, nv])?;
        let j_regressor = Csr::from_dense(&floats("J_regressor", jr)?, nj, nv);

        let w = get(npz, "weights")?;
        expect_shape("weights", w, &[nv, nj])?;
        let weights = Csr::from_dense(&floats("weights", w)?, nv, nj);

        let hands = if kind.has_hands() {
            let mut components = [Vec::new(), Vec::new()];
            let mut mean = [Vec::new(), Vec::new()];
            let comps = if options.use_pca {
                options.num_pca_comps.min(45)
            } else {
                45
            };
            for (side, (ck, mk)) in [
                ("hands_componentsl", "hands_meanl"),
                ("hands_componentsr", "hands_meanr"),
            ]
            .into_iter()
            .enumerate()
            {
                let c = get(npz, ck)?;
                expect_shape(ck, c, &[45, 45])?;
                components[side] = floats(ck, c)?[..comps * 45].to_vec();
                let m = get(npz, mk)?;
                expect_shape(mk, m, &[45])?;
                mean[side] = if options.flat_hand_mean {
                    vec![0.0; 45]
                } else {
                    floats(mk, m)?
                };
            }
            Some(Hands { components, mean })
        } else {
            None
        };

        let landmarks = if kind.has_face() {
            let lf = get(npz, "lmk_faces_idx")?;
            if lf.shape.len() != 1 {
                return Err(shape_error(
                    "lmk_faces_idx",
                    "(L,)",
                    format!("{:?}", lf.shape),
                ));
            }
            let lb = get(npz, "lmk_bary_coords")?;
            expect_shape("lmk_bary_coords", lb, &[lf.shape[0], 3])?;
            let contour = if options.use_face_contour {
                let df = get(npz, "dynamic_lmk_faces_idx")?;
                expect_shape("dynamic_lmk_faces_idx", df, &[CONTOUR_ROWS, CONTOUR_POINTS])?;
                let db = get(npz, "dynamic_lmk_bary_coords")?;
                expect_shape(
                    "dynamic_lmk_bary_coords",
                    db,
                    &[CONTOUR_ROWS, CONTOUR_POINTS, 3],
                )?;
                Some((
                    indices("dynamic_lmk_faces_idx", df, faces.len())?,
                    triples(&floats("dynamic_lmk_bary_coords", db)?),
                ))
            } else {
                None
            };
            Some(Landmarks {
                faces: indices("lmk_faces_idx", lf, faces.len())?,
                bary: triples(&floats("lmk_bary_coords", lb)?),
                contour,
            })
        } else {
            None
        };

        let vertex_joint_ids = match (&options.vertex_joint_ids, kind) {
            (Some(ids), _) => ids.clone(),
            (None, ModelKind::SmplX) => SMPLX_VERTEX_JOINT_IDS.to_vec(),
            (None, _) => SMPLH_VERTEX_JOINT_IDS.to_vec(),
        };
        if let Some(&id) = vertex_joint_ids.iter().find(|&&id| id as usize >= nv) {
            return Err(value_error(
                "vertex_joint_ids",
                format!("vertex {id} is past the mesh's {nv} vertices (pass ids for this mesh in LoadOptions)"),
            ));
        }

        let uv = match (npz.get("vt"), npz.get("ft")) {
            (Some(vt), Some(ft))
                if vt.shape.len() == 2 && vt.shape[1] == 2 && ft.shape == [faces.len(), 3] =>
            {
                let coords: Vec<[f32; 2]> = floats("vt", vt)?
                    .chunks_exact(2)
                    .map(|c| [c[0], c[1]])
                    .collect();
                let ft = indices("ft", ft, coords.len())?
                    .chunks_exact(3)
                    .map(|c| [c[0], c[1], c[2]])
                    .collect();
                Some(UvLayout { vt: coords, ft })
            }
            _ => None,
        };

        let mut model = Self {
            kind,
            options: LoadOptions {
                num_betas,
                num_expression,
                num_pca_comps: if options.use_pca {
                    options.num_pca_comps.min(45)
                } else {
                    45
                },
                simd: kernel.simd(),
                ..options.clone()
            },
            v_template,
            faces,
            dirs,
            j_regressor,
            skin_weights: Chunked::new(&weights),
            weights,
            parents,
            joint_template: Vec::new(),
            joint_shape_dirs: Vec::new(),
            hands,
            landmarks,
            vertex_joint_ids,
            uv,
            pose_correctives: true,
            pose_support,
        };
        model.precompute_joints();
        Ok(model)
    }

    /// `J_regressor` applied to the template and to every shape/expression direction, once per model.
    fn precompute_joints(&mut self) {
        let (nj, k) = (self.num_joints(), self.num_coeffs());
        let mut jt = vec![0.0f64; nj * 3];
        let mut jd = vec![0.0f64; nj * 3 * k];
        for j in 0..nj {
            for (v, w) in self.j_regressor.row(j) {
                let w = f64::from(w);
                for c in 0..3 {
                    jt[3 * j + c] += w * f64::from(self.v_template[3 * v + c]);
                    for (l, acc) in jd[(3 * j + c) * k..(3 * j + c + 1) * k]
                        .iter_mut()
                        .enumerate()
                    {
                        *acc += w * f64::from(self.shape_dir(3 * v + c, l));
                    }
                }
            }
        }
        self.joint_template = jt;
        self.joint_shape_dirs = jd;
    }

    /// Shape (or expression) direction `l` at coordinate row `row` (`3v + c`).
    #[inline]
    pub(crate) fn shape_dir(&self, row: usize, l: usize) -> f32 {
        self.dirs.get(row, l)
    }

    /// Pose-corrective direction `i` (of `9(J−1)`) at coordinate row `row`.
    #[inline]
    pub(crate) fn pose_dir(&self, row: usize, i: usize) -> f32 {
        self.dirs.get(row, self.num_coeffs() + i)
    }

    /// The model family.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// The effective load options (after the reference package's clamps, [`LoadOptions::simd`] resolved).
    pub fn options(&self) -> &LoadOptions {
        &self.options
    }

    /// The instruction set the blends and skinning run with ([`Simd::Auto`] resolved on this CPU).
    pub fn simd(&self) -> Simd {
        self.dirs.kernel().simd()
    }

    /// Number of mesh vertices.
    pub fn num_vertices(&self) -> usize {
        self.v_template.len() / 3
    }

    /// Number of skeleton joints (root included).
    pub fn num_joints(&self) -> usize {
        self.parents.len()
    }

    /// Shape coefficients a [`Params`](crate::Params) takes.
    pub fn num_betas(&self) -> usize {
        self.options.num_betas
    }

    /// Expression coefficients a [`Params`](crate::Params) takes.
    pub fn num_expression(&self) -> usize {
        self.options.num_expression
    }

    /// Values per hand pose: `num_pca_comps` with PCA, else 45.
    pub fn hand_pose_len(&self) -> usize {
        if self.options.use_pca {
            self.options.num_pca_comps
        } else {
            45
        }
    }

    pub(crate) fn num_coeffs(&self) -> usize {
        self.options.num_betas + self.options.num_expression
    }

    /// Number of output keypoints: skeleton joints, vertex joints, landmarks (127 or 144 for SMPL-X).
    pub fn num_keypoints(&self) -> usize {
        let lmk = self.landmarks.as_ref().map_or(0, |l| {
            l.faces.len() + l.contour.as_ref().map_or(0, |_| CONTOUR_POINTS)
        });
        self.num_joints() + self.vertex_joint_ids.len() + lmk
    }

    /// The rest-pose template mesh vertices.
    pub fn template(&self) -> Vec<glam::Vec3> {
        self.v_template
            .chunks_exact(3)
            .map(glam::Vec3::from_slice)
            .collect()
    }

    /// Mesh triangles.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// Parent of each joint (`None` for the root).
    pub fn parents(&self) -> &[Option<usize>] {
        &self.parents
    }

    /// Hand PCA bases and means (SMPL+H, SMPL-X).
    pub fn hands(&self) -> Option<&Hands> {
        self.hands.as_ref()
    }

    /// Face landmarks (SMPL-X).
    pub fn landmarks(&self) -> Option<&Landmarks> {
        self.landmarks.as_ref()
    }

    /// The vertices the extra keypoints are picked from.
    pub fn vertex_joint_ids(&self) -> &[u32] {
        &self.vertex_joint_ids
    }

    /// The UV layout, when the file has `vt` and `ft`.
    pub fn uv(&self) -> Option<&UvLayout> {
        self.uv.as_ref()
    }

    /// Skinning weights (`V × J`, sparse).
    pub fn skinning_weights(&self) -> &Csr {
        &self.weights
    }

    /// The joint regressor (`J × V`, sparse).
    pub fn joint_regressor(&self) -> &Csr {
        &self.j_regressor
    }

    /// Whether the forward pass adds pose-corrective blend shapes (default `true`).
    pub fn pose_correctives(&self) -> bool {
        self.pose_correctives
    }

    /// Turns the pose-corrective blend shapes on or off (off: plain LBS, as most game engines skin).
    pub fn set_pose_correctives(&mut self, on: bool) {
        self.pose_correctives = on;
    }

    /// The `k` largest skinning weights of every vertex, renormalised to sum to 1 (for exporters).
    pub fn skinning_weights_top_k(&self, k: usize) -> TopWeights {
        let k = k.max(1);
        let nv = self.num_vertices();
        let mut joints = vec![0u32; nv * k];
        let mut weights = vec![0.0f32; nv * k];
        let mut row: Vec<(usize, f32)> = Vec::new();
        for v in 0..nv {
            row.clear();
            row.extend(self.weights.row(v));
            row.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
            row.truncate(k);
            let sum: f32 = row.iter().map(|e| e.1).sum();
            for (slot, &(j, w)) in row.iter().enumerate() {
                joints[v * k + slot] = j as u32;
                weights[v * k + slot] = if sum > 0.0 { w / sum } else { 0.0 };
            }
        }
        TopWeights { k, joints, weights }
    }

    /// Blend-shape direction `k` as per-vertex displacements: betas first (`k < num_betas`), then expressions
    /// (what glTF morph targets hold). `None` past the last.
    pub fn blend_direction(&self, k: usize) -> Option<Vec<glam::Vec3>> {
        let n = self.num_coeffs();
        (k < n).then(|| {
            (0..self.num_vertices())
                .map(|v| {
                    glam::Vec3::from_array(std::array::from_fn(|c| self.shape_dir(3 * v + c, k)))
                })
                .collect()
        })
    }

    /// Skinning weights as a dense, row-major `V × J` array (zero where a vertex does not follow a joint): the
    /// form mesh edits interpolate and exporters reduce to their top four.
    pub fn dense_skinning_weights(&self) -> Vec<f32> {
        let nj = self.num_joints();
        let mut dense = vec![0.0f32; self.num_vertices() * nj];
        for (v, row) in dense.chunks_exact_mut(nj).enumerate() {
            for (j, w) in self.weights.row(v) {
                row[j] = w;
            }
        }
        dense
    }

    /// The first `count` expression directions (fewer if the model has fewer), one offset per vertex each.
    pub fn expression_directions(&self, count: usize) -> Vec<Vec<glam::Vec3>> {
        (self.num_betas()..self.num_betas() + count.min(self.num_expression()))
            .filter_map(|k| self.blend_direction(k))
            .collect()
    }

    /// Approximate resident size of the model's arrays in bytes.
    pub fn memory_bytes(&self) -> usize {
        let f = std::mem::size_of::<f32>();
        let csr = |c: &Csr| c.values.len() * 8 + c.offsets.len() * 4;
        (self.v_template.len() + self.dirs.len()) * f
            + self.faces.len() * 12
            + csr(&self.j_regressor)
            + csr(&self.weights)
            + self.skin_weights.memory_bytes()
            + (self.joint_template.len() + self.joint_shape_dirs.len()) * 8
            + self
                .uv
                .as_ref()
                .map_or(0, |u| u.vt.len() * 8 + u.ft.len() * 12)
    }
}

fn triples(v: &[f32]) -> Vec<[f32; 3]> {
    v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}

#[cfg(test)]
mod tests {
    use super::PoseSupport;

    #[test]
    fn pose_support_lists_exactly_the_joints_with_nonzero_blocks() {
        // Three joints (two with correctives), two vertices: vertex 0 moved by joint 2 in its z row only,
        // vertex 1 by both joints.
        let (nv, nj) = (2, 3);
        let np = 9 * (nj - 1);
        let mut pd = vec![0.0f32; nv * 3 * np];
        pd[2 * np + 9 + 4] = 0.5;
        pd[3 * np] = -1.0;
        pd[5 * np + 17] = 1e-9;
        let support = PoseSupport::of(&pd, nv, nj);
        assert_eq!(support.of_vertex(0), &[2]);
        assert_eq!(support.of_vertex(1), &[1, 2]);
    }
}
