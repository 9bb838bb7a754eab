//! Tensor-product B-spline surfaces `S(u, v) = Σ_i Σ_j N_i(u) M_j(v) P_ij` (the paper's Formula 7), open or
//! closed in either direction (limbs and torso are cylinders: closed in one direction, with no seam).

use crate::fit::{
    interpolation_knots, lsq_knots, solve_interpolation, solve_least_squares, to_points,
    Collocation,
};
use crate::knots::{check_degree, BASIS_LEN};
use crate::point::{axpy, cross, normalize};
use crate::{Error, Knots, Parameterization, Result};

/// A tensor-product B-spline surface with points in `D` dimensions.
///
/// Control points form a grid of `nu × nv` stored row by row along `u` (`P[i * nv + j]`).
///
/// ```
/// use manikin_bspline::{Knots, Surface};
/// // A bilinear patch.
/// let s = Surface::new(
///     Knots::clamped_uniform(2, 1)?,
///     Knots::clamped_uniform(2, 1)?,
///     vec![[0., 0., 0.], [0., 1., 0.], [1., 0., 0.], [1., 1., 1.]],
/// )?;
/// assert_eq!(s.point(0.5, 0.5), [0.5, 0.5, 0.25]);
/// # Ok::<(), manikin_bspline::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Surface<const D: usize> {
    ku: Knots,
    kv: Knots,
    /// One point per pair of basis functions (closed directions repeat their first `p` rows/columns).
    ctrl: Vec<[f64; D]>,
}

/// An indexed triangle mesh (positions and counter-clockwise triangles), from [`Surface::tessellate`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Triangles as indices into `positions`, oriented so their normal follows `S_u × S_v`.
    pub triangles: Vec<[u32; 3]>,
}

/// Options of [`Surface::fit_grid`].
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceFit {
    /// Degree in `u` (along the rows of the point grid).
    pub degree_u: usize,
    /// Degree in `v` (along the columns).
    pub degree_v: usize,
    /// Closed (periodic) in `u`: the rows form a loop; the last row must not repeat the first.
    pub closed_u: bool,
    /// Closed (periodic) in `v`.
    pub closed_v: bool,
    /// Parameterisation of the grid (averaged over rows and columns, NURBS Book A9.3).
    pub parameterization: Parameterization,
    /// `None` interpolates the grid; `Some((nu, nv))` fits that many control points by least squares.
    pub control_points: Option<(usize, usize)>,
}

impl Default for SurfaceFit {
    fn default() -> Self {
        Self {
            degree_u: 3,
            degree_v: 3,
            closed_u: false,
            closed_v: false,
            parameterization: Parameterization::ChordLength,
            control_points: None,
        }
    }
}

impl<const D: usize> Surface<D> {
    /// A surface from knots in `u` and `v` and the grid of distinct control points (`nu × nv`, row-major along
    /// `u`).
    ///
    /// # Errors
    /// [`Error::ControlPointCount`] when `ctrl.len()` is not `nu × nv`; [`Error::NonFinite`] on a NaN or infinite
    /// control point.
    pub fn new(ku: Knots, kv: Knots, ctrl: Vec<[f64; D]>) -> Result<Self> {
        let (nu, nv) = (ku.num_control_points(), kv.num_control_points());
        if ctrl.len() != nu * nv {
            return Err(Error::ControlPointCount {
                expected: nu * nv,
                got: ctrl.len(),
            });
        }
        crate::error::check_finite("control points", &ctrl)?;
        let (bu, bv) = (ku.num_basis(), kv.num_basis());
        let full = (0..bu).flat_map(|i| (0..bv).map(move |j| (i, j)));
        let ctrl = full
            .map(|(i, j)| ctrl[ku.ctrl_index(i) * nv + kv.ctrl_index(j)])
            .collect();
        Ok(Self { ku, kv, ctrl })
    }

    /// Knots in `u`.
    pub fn knots_u(&self) -> &Knots {
        &self.ku
    }

    /// Knots in `v`.
    pub fn knots_v(&self) -> &Knots {
        &self.kv
    }

    /// `(nu, nv)`: distinct control points per direction.
    pub fn grid_size(&self) -> (usize, usize) {
        (self.ku.num_control_points(), self.kv.num_control_points())
    }

    /// The distinct control points, row-major along `u`.
    pub fn control_points(&self) -> Vec<[f64; D]> {
        let (nu, nv) = self.grid_size();
        let bv = self.kv.num_basis();
        (0..nu)
            .flat_map(|i| (0..nv).map(move |j| self.ctrl[i * bv + j]))
            .collect()
    }

    #[inline]
    fn at(&self, i: usize, j: usize) -> &[f64; D] {
        &self.ctrl[i * self.kv.num_basis() + j]
    }

    /// The point at `(u, v)` (each clamped into, or wrapped around, its domain).
    pub fn point(&self, u: f64, v: f64) -> [f64; D] {
        self.derivatives(u, v)[0]
    }

    /// `[S, S_u, S_v]` at `(u, v)`.
    pub fn derivatives(&self, u: f64, v: f64) -> [[f64; D]; 3] {
        let (u, v) = (self.ku.wrap(u), self.kv.wrap(v));
        let (su, sv) = (self.ku.span(u), self.kv.span(v));
        let (p, q) = (self.ku.degree(), self.kv.degree());
        let mut bu = [[0.0; BASIS_LEN]; 2];
        let mut bv = [[0.0; BASIS_LEN]; 2];
        self.ku.basis_derivatives(su, u, 1, &mut bu);
        self.kv.basis_derivatives(sv, v, 1, &mut bv);
        let mut out = [[0.0; D]; 3];
        for a in 0..=p {
            for b in 0..=q {
                let c = self.at(su - p + a, sv - q + b);
                axpy(&mut out[0], bu[0][a] * bv[0][b], c);
                axpy(&mut out[1], bu[1][a] * bv[0][b], c);
                axpy(&mut out[2], bu[0][a] * bv[1][b], c);
            }
        }
        out
    }

    /// Points on the grid `us × vs`, row-major along `us` (`out[a * vs.len() + b] = S(us[a], vs[b])`).
    ///
    /// Evaluated as a tensor contraction: each `u` row combines `p + 1` control rows once, then every `v` takes
    /// `q + 1` of those, so a point costs `(q + 1)·D` multiply-adds instead of `(p + 1)(q + 1)·D`.
    pub fn grid(&self, us: &[f64], vs: &[f64]) -> Vec<[f64; D]> {
        let mut out = vec![[0.0; D]; us.len() * vs.len()];
        self.grid_into(us, vs, &mut out);
        out
    }

    /// [`Surface::grid`] into a caller's buffer of `us.len() * vs.len()` points (no allocation of the output).
    ///
    /// # Panics
    /// If `out` has the wrong length.
    pub fn grid_into(&self, us: &[f64], vs: &[f64], out: &mut [[f64; D]]) {
        assert_eq!(
            out.len(),
            us.len() * vs.len(),
            "one output point per grid node"
        );
        self.grid_rows(us, &VAxis::new(&self.kv, vs), out);
    }

    /// [`Surface::grid`] with `u` rows split over the rayon thread pool.
    #[cfg(feature = "rayon")]
    pub fn par_grid(&self, us: &[f64], vs: &[f64]) -> Vec<[f64; D]> {
        let mut out = vec![[0.0; D]; us.len() * vs.len()];
        self.par_grid_into(us, vs, &mut out);
        out
    }

    /// [`Surface::grid_into`] with `u` rows split over the rayon thread pool.
    ///
    /// # Panics
    /// If `out` has the wrong length.
    #[cfg(feature = "rayon")]
    pub fn par_grid_into(&self, us: &[f64], vs: &[f64], out: &mut [[f64; D]]) {
        use rayon::prelude::*;
        assert_eq!(
            out.len(),
            us.len() * vs.len(),
            "one output point per grid node"
        );
        if vs.is_empty() {
            return;
        }
        let vaxis = VAxis::new(&self.kv, vs);
        let rows = us.len().div_ceil(2 * rayon::current_num_threads()).max(1);
        out.par_chunks_mut(rows * vs.len())
            .zip(us.par_chunks(rows))
            .for_each(|(o, u)| self.grid_rows(u, &vaxis, o));
    }

    fn grid_rows(&self, us: &[f64], vaxis: &VAxis, out: &mut [[f64; D]]) {
        let p = self.ku.degree();
        let bv = self.kv.num_basis();
        let mut row = vec![[0.0; D]; bv];
        let mut nu = [0.0; BASIS_LEN];
        let mut span = p;
        for (a, &u) in us.iter().enumerate() {
            let u = self.ku.wrap(u);
            span = self.ku.span_from(u, span);
            self.ku.basis(span, u, &mut nu);
            row.fill([0.0; D]);
            for (r, &w) in nu[..=p].iter().enumerate() {
                let src = &self.ctrl[(span - p + r) * bv..(span - p + r + 1) * bv];
                for (acc, c) in row.iter_mut().zip(src) {
                    axpy(acc, w, c);
                }
            }
            let dst = &mut out[a * vaxis.len()..(a + 1) * vaxis.len()];
            match vaxis {
                VAxis::Power(vp) => vp.eval::<D, 4>(&row, dst),
                VAxis::Basis(b) => match b.order {
                    2 => contract::<D, 2>(&row, b, dst),
                    3 => contract::<D, 3>(&row, b, dst),
                    4 => contract::<D, 4>(&row, b, dst),
                    _ => contract::<D, 0>(&row, b, dst),
                },
            }
        }
    }

    /// Fits a surface to a grid of `rows × cols` points (row-major: `points[k * cols + l]`, `u` along `k`):
    /// interpolation or least squares, in two passes of banded 1-D solves (one factorisation per direction).
    ///
    /// # Errors
    /// [`Error::Degree`] on an unsupported degree; [`Error::InvalidArgument`] when `points.len()` is not
    /// `rows × cols` or `opts.control_points` does not fit the grid; [`Error::TooFewPoints`] when a side has fewer
    /// points than its degree + 1; [`Error::NonFinite`] on a NaN or infinite point; [`Error::DuplicatePoints`]
    /// when the averaged parameters do not increase (coinciding grid rows or columns); [`Error::Singular`] when a
    /// solve fails.
    ///
    /// ```
    /// use manikin_bspline::{Surface, SurfaceFit};
    /// // A cylinder: closed around (u), open along its axis (v).
    /// let (rows, cols) = (24, 10);
    /// let pts: Vec<[f64; 3]> = (0..rows).flat_map(|k| (0..cols).map(move |l| {
    ///     let a = std::f64::consts::TAU * k as f64 / rows as f64;
    ///     [a.cos(), a.sin(), l as f64 / (cols - 1) as f64]
    /// })).collect();
    /// let s = Surface::fit_grid(&pts, rows, cols, &SurfaceFit { closed_u: true, ..Default::default() })?;
    /// let on = s.point(0.3, 0.5);
    /// assert!(((on[0] * on[0] + on[1] * on[1]).sqrt() - 1.0).abs() < 1e-3);
    /// # Ok::<(), manikin_bspline::Error>(())
    /// ```
    pub fn fit_grid(
        points: &[[f64; D]],
        rows: usize,
        cols: usize,
        opts: &SurfaceFit,
    ) -> Result<Self> {
        check_grid(points, rows, cols, opts)?;
        let us = grid_parameters(
            points,
            rows,
            cols,
            true,
            opts.closed_u,
            opts.parameterization,
        )?;
        let vs = grid_parameters(
            points,
            rows,
            cols,
            false,
            opts.closed_v,
            opts.parameterization,
        )?;
        Self::fit_grid_with(points, rows, cols, &us, &vs, opts)
    }

    /// [`Surface::fit_grid`] with given parameters: `us` (one per grid row, increasing, in `[0, 1]`, or `[0, 1)`
    /// when closed in `u`) and `vs` (one per column). `opts.parameterization` is not used.
    ///
    /// # Errors
    /// [`Error::Degree`] on an unsupported degree; [`Error::InvalidArgument`] when `points.len()` is not
    /// `rows × cols`, `us` or `vs` are not `rows` / `cols` increasing values in `[0, 1]` (`[0, 1)` when closed),
    /// or `opts.control_points` does not fit the grid; [`Error::TooFewPoints`] when a side has fewer points than
    /// its degree + 1; [`Error::NonFinite`] on a NaN or infinite point; [`Error::Singular`] when a solve fails.
    pub fn fit_grid_with(
        points: &[[f64; D]],
        rows: usize,
        cols: usize,
        us: &[f64],
        vs: &[f64],
        opts: &SurfaceFit,
    ) -> Result<Self> {
        check_grid(points, rows, cols, opts)?;
        for (what, t, n, closed) in [
            ("u", us, rows, opts.closed_u),
            ("v", vs, cols, opts.closed_v),
        ] {
            let ok = t.len() == n
                && t.iter()
                    .all(|x| x.is_finite() && *x >= 0.0 && (*x < 1.0 || !closed && *x <= 1.0))
                && t.windows(2).all(|w| w[1] > w[0]);
            if !ok {
                return Err(Error::InvalidArgument(format!(
                    "{what} parameters must be {n} increasing values in [0, 1{}",
                    if closed { ")" } else { "]" }
                )));
            }
        }
        let (p, q) = (opts.degree_u, opts.degree_v);
        let (ku, kv) = match opts.control_points {
            None => (
                interpolation_knots(us, p, opts.closed_u)?,
                interpolation_knots(vs, q, opts.closed_v)?,
            ),
            Some((nu, nv)) => {
                if nu < p + 1 || nv < q + 1 || nu > rows || nv > cols {
                    return Err(Error::InvalidArgument(format!(
                        "{nu}×{nv} control points do not fit a {rows}×{cols} grid with degrees {p}, {q}"
                    )));
                }
                (
                    lsq_knots(us, nu, p, opts.closed_u)?,
                    lsq_knots(vs, nv, q, opts.closed_v)?,
                )
            }
        };
        let solve = |k: &Knots, params: &[f64], mut data: Vec<f64>, w: usize| {
            if opts.control_points.is_some() {
                solve_least_squares(k, params, &data, w, &[])
            } else {
                solve_interpolation(k, params, &mut data, w).map(|()| data)
            }
        };
        let (nu, nv) = (ku.num_control_points(), kv.num_control_points());
        // Pass 1 along v: one right-hand side per grid row; data[l][k] = Q[k][l].
        let mut data = vec![0.0; cols * rows * D];
        for k in 0..rows {
            for l in 0..cols {
                data[(l * rows + k) * D..(l * rows + k + 1) * D]
                    .copy_from_slice(&points[k * cols + l]);
            }
        }
        let r = solve(&kv, vs, data, rows * D)?; // nv × rows × D: r[j][k]
                                                 // Pass 2 along u: data[k][j] = R[j][k].
        let mut data = vec![0.0; rows * nv * D];
        for j in 0..nv {
            for k in 0..rows {
                data[(k * nv + j) * D..(k * nv + j + 1) * D]
                    .copy_from_slice(&r[(j * rows + k) * D..(j * rows + k + 1) * D]);
            }
        }
        let ctrl = solve(&ku, us, data, nv * D)?; // nu × nv × D
        debug_assert_eq!(ctrl.len(), nu * nv * D);
        Self::new(ku, kv, to_points(&ctrl))
    }
}

impl Surface<3> {
    /// The unit normal `S_u × S_v / |S_u × S_v|` (zero where the surface is degenerate).
    pub fn normal(&self, u: f64, v: f64) -> [f64; 3] {
        let [_, su, sv] = self.derivatives(u, v);
        normalize(&cross(&su, &sv))
    }

    /// A triangle mesh on a `res_u × res_v` grid of parameter cells. Closed directions share their seam vertices,
    /// so a surface closed in `u` gives a tube without a seam, and one closed in both a torus (watertight).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when `res_u` or `res_v` is 0 or `res_u × res_v` exceeds 2²⁶.
    pub fn tessellate(&self, res_u: usize, res_v: usize) -> Result<TriMesh> {
        if res_u == 0 || res_v == 0 || res_u.saturating_mul(res_v) > 1 << 26 {
            return Err(Error::InvalidArgument(format!(
                "tessellation resolution {res_u}×{res_v} is out of range"
            )));
        }
        let axis = |k: &Knots, res: usize| {
            let (a, b) = k.domain();
            let count = if k.is_periodic() { res } else { res + 1 };
            (0..count)
                .map(|i| a + (b - a) * i as f64 / res as f64)
                .collect::<Vec<_>>()
        };
        let (us, vs) = (axis(&self.ku, res_u), axis(&self.kv, res_v));
        let positions = self.grid(&us, &vs);
        let (nu, nv) = (us.len(), vs.len());
        let id = |i: usize, j: usize| ((i % nu) * nv + (j % nv)) as u32;
        let mut triangles = Vec::with_capacity(2 * res_u * res_v);
        for i in 0..res_u {
            for j in 0..res_v {
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
        Ok(TriMesh {
            positions,
            triangles,
        })
    }
}

/// `out[b] = Σ_s N_s(v_b) row[first_b + s]` over the `L` basis values of each `v` (`L = 0`: the order read at
/// run time). Consecutive parameters on one knot span share their `L` row points, which stay in registers.
#[inline(always)]
fn contract<const D: usize, const L: usize>(
    row: &[[f64; D]],
    vbasis: &Collocation,
    out: &mut [[f64; D]],
) {
    if L == 0 {
        let order = vbasis.order;
        for ((o, &first), w) in out
            .iter_mut()
            .zip(&vbasis.first)
            .zip(vbasis.values.chunks_exact(order))
        {
            let mut s = [0.0; D];
            for (b, &wb) in w.iter().enumerate() {
                axpy(&mut s, wb, &row[first + b]);
            }
            *o = s;
        }
        return;
    }
    let n = vbasis.first.len();
    let mut b0 = 0;
    while b0 < n {
        let first = vbasis.first[b0];
        let mut b1 = b0 + 1;
        while b1 < n && vbasis.first[b1] == first {
            b1 += 1;
        }
        let src: [[f64; D]; L] = row[first..first + L]
            .try_into()
            .expect("L row points per span");
        let weights = &vbasis.values[b0 * L..b1 * L];
        for (o, w) in out[b0..b1].iter_mut().zip(weights.chunks_exact(L)) {
            let mut s = [0.0; D];
            for b in 0..L {
                for k in 0..D {
                    s[k] += w[b] * src[b][k];
                }
            }
            *o = s;
        }
        b0 = b1;
    }
}

/// Checks the degrees, that `points` forms a `rows × cols` grid, that each side has enough points, and that
/// every coordinate is finite.
fn check_grid<const D: usize>(
    points: &[[f64; D]],
    rows: usize,
    cols: usize,
    opts: &SurfaceFit,
) -> Result<()> {
    check_degree(opts.degree_u)?;
    check_degree(opts.degree_v)?;
    if rows.checked_mul(cols) != Some(points.len()) {
        return Err(Error::InvalidArgument(format!(
            "{} points do not form a {rows}×{cols} grid",
            points.len()
        )));
    }
    let (p, q) = (opts.degree_u, opts.degree_v);
    if rows < p + 1 || cols < q + 1 {
        return Err(Error::TooFewPoints {
            what: "surface fit grid side",
            need: p.max(q) + 1,
            got: rows.min(cols),
        });
    }
    crate::error::check_finite("points", points)
}

/// How grid evaluation contracts along `v`: span power bases when they pay off (cubic, many parameters), else
/// the basis values of every parameter. Built once per grid, whichever it is.
enum VAxis {
    Power(SpanPower),
    Basis(Collocation),
}

impl VAxis {
    fn new(k: &Knots, params: &[f64]) -> Self {
        match SpanPower::new(k, params) {
            Some(p) => Self::Power(p),
            None => Self::Basis(Collocation::new(k, params)),
        }
    }

    /// Number of `v` parameters.
    fn len(&self) -> usize {
        match self {
            Self::Power(p) => p.local.len(),
            Self::Basis(b) => b.first.len(),
        }
    }
}

/// Grid evaluation along `v` through the power basis of each knot span (cubic `v` only): per span a 4×4 matrix
/// turns the span's four row points into polynomial coefficients once per `u` row, then each `v` costs a
/// Horner scheme in its local parameter instead of four basis weights.
struct SpanPower {
    /// `(first basis index, start, end, span number)` of each run of parameters on one span.
    runs: Vec<(usize, usize, usize, usize)>,
    /// Local parameter `(v − t_k) / (t_{k+1} − t_k)` of every `v`.
    local: Vec<f64>,
    /// Per span: `coef_j = Σ_b m[j][b] P_{first + b}`.
    mats: Vec<[[f64; 4]; 4]>,
}

impl SpanPower {
    /// `None` unless the degree is 3 and there are enough parameters per span to repay the conversion.
    fn new(k: &Knots, params: &[f64]) -> Option<Self> {
        let q = k.degree();
        let spans = k.num_basis() - q;
        if q != 3 || params.len() < 4 * spans {
            return None;
        }
        let t = k.values();
        let mut mats = Vec::with_capacity(spans);
        let mut ders = [[0.0; BASIS_LEN]; 4];
        for span in q..q + spans {
            let h = t[span + 1] - t[span];
            let mut m = [[0.0; 4]; 4];
            if h > 0.0 {
                k.basis_derivatives(span, t[span], 3, &mut ders);
                let mut scale = 1.0;
                for j in 0..4 {
                    if j > 0 {
                        scale *= h / j as f64;
                    }
                    for b in 0..4 {
                        m[j][b] = ders[j][b] * scale;
                    }
                }
            }
            mats.push(m);
        }
        let mut runs: Vec<(usize, usize, usize, usize)> = Vec::new();
        let mut local = Vec::with_capacity(params.len());
        let mut span = q;
        for (b, &v) in params.iter().enumerate() {
            let v = k.wrap(v);
            span = k.span_from(v, span);
            local.push((v - t[span]) / (t[span + 1] - t[span]));
            match runs.last_mut() {
                Some(r) if r.3 == span - q => r.2 = b + 1,
                _ => runs.push((span - q, b, b + 1, span - q)),
            }
        }
        Some(Self { runs, local, mats })
    }

    #[inline(always)]
    fn eval<const D: usize, const L: usize>(&self, row: &[[f64; D]], out: &mut [[f64; D]]) {
        for &(first, b0, b1, k) in &self.runs {
            let m = &self.mats[k];
            let src = &row[first..first + L];
            let c: [[f64; D]; L] = std::array::from_fn(|j| {
                let mut acc = [0.0; D];
                for b in 0..L {
                    axpy(&mut acc, m[j][b], &src[b]);
                }
                acc
            });
            for (o, &s) in out[b0..b1].iter_mut().zip(&self.local[b0..b1]) {
                let mut acc = c[L - 1];
                for j in (0..L - 1).rev() {
                    for d in 0..D {
                        acc[d] = acc[d] * s + c[j][d];
                    }
                }
                *o = acc;
            }
        }
    }
}

/// Averaged parameters of a point grid along rows (`along_u`) or columns (NURBS Book A9.3); lines of zero length
/// (e.g. collapsed at a pole) are skipped. Fails if two averaged parameters coincide.
fn grid_parameters<const D: usize>(
    points: &[[f64; D]],
    rows: usize,
    cols: usize,
    along_u: bool,
    closed: bool,
    method: Parameterization,
) -> Result<Vec<f64>> {
    let (len, lines) = if along_u { (rows, cols) } else { (cols, rows) };
    let at = |line: usize, i: usize| {
        if along_u {
            &points[i * cols + line]
        } else {
            &points[line * cols + i]
        }
    };
    let segments = if closed { len } else { len - 1 };
    let sq = |a: &[f64; D], b: &[f64; D]| {
        let d = crate::point::sub(a, b);
        crate::point::dot(&d, &d)
    };
    // seg[s * lines + line]: the squared chord of segment s on that line, in memory order; the roots follow in
    // one pass the compiler vectorises.
    let mut seg = vec![0.0; segments * lines];
    if along_u {
        for s in 0..segments {
            let next = (s + 1) % len;
            for line in 0..lines {
                seg[s * lines + line] = sq(at(line, s), at(line, next));
            }
        }
    } else {
        for line in 0..lines {
            for s in 0..segments {
                let next = if s + 1 == len { 0 } else { s + 1 };
                seg[s * lines + line] = sq(at(line, s), at(line, next));
            }
        }
    }
    match method {
        Parameterization::Uniform => seg.iter_mut().for_each(|x| *x = 1.0),
        Parameterization::ChordLength => seg.iter_mut().for_each(|x| *x = x.sqrt()),
        Parameterization::Centripetal => seg.iter_mut().for_each(|x| *x = x.sqrt().sqrt()),
    }
    let mut total = vec![0.0; lines];
    for row in seg.chunks_exact(lines) {
        for (t, &x) in total.iter_mut().zip(row) {
            *t += x;
        }
    }
    let used: Vec<usize> = (0..lines).filter(|&l| total[l] > 0.0).collect();
    let mut u = vec![0.0; len];
    if used.is_empty() {
        // Every line degenerate: uniform parameters.
        for (i, x) in u.iter_mut().enumerate() {
            *x = i as f64 / segments as f64;
        }
        return Ok(u);
    }
    // Skipped lines get weight 0; the others 1 / (line length · lines used).
    let weight: Vec<f64> = total
        .iter()
        .map(|&t| {
            if t > 0.0 {
                1.0 / (t * used.len() as f64)
            } else {
                0.0
            }
        })
        .collect();
    let mut acc = vec![0.0; lines];
    for i in 1..len {
        let row = &seg[(i - 1) * lines..i * lines];
        let mut sum = 0.0;
        for ((a, &x), &w) in acc.iter_mut().zip(row).zip(&weight) {
            *a += x;
            sum += *a * w;
        }
        u[i] = sum;
    }
    if !closed {
        u[len - 1] = 1.0;
    }
    if let Some(i) = u.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::DuplicatePoints {
            index: i,
            next: i + 1,
        });
    }
    Ok(u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::dist;

    fn torso(rows: usize, cols: usize) -> Vec<[f64; 3]> {
        (0..rows)
            .flat_map(|k| {
                (0..cols).map(move |l| {
                    let th = std::f64::consts::TAU * k as f64 / rows as f64;
                    let v = l as f64 / (cols - 1) as f64;
                    let r =
                        0.15 + 0.03 * (std::f64::consts::TAU * v).sin() + 0.01 * (3.0 * th).cos();
                    [
                        r * th.cos() * (1.0 + 0.3 * v),
                        0.7 * r * th.sin(),
                        0.6 * v + 0.02 * (4.0 * th).sin() * v,
                    ]
                })
            })
            .collect()
    }

    #[test]
    fn grid_interpolation_passes_through_the_points() {
        for closed_u in [false, true] {
            let (rows, cols) = (30, 20);
            let pts = torso(rows, cols);
            let opts = SurfaceFit {
                closed_u,
                ..Default::default()
            };
            let s = Surface::fit_grid(&pts, rows, cols, &opts).unwrap();
            let us = grid_parameters(
                &pts,
                rows,
                cols,
                true,
                closed_u,
                Parameterization::ChordLength,
            )
            .unwrap();
            let vs = grid_parameters(
                &pts,
                rows,
                cols,
                false,
                false,
                Parameterization::ChordLength,
            )
            .unwrap();
            let g = s.grid(&us, &vs);
            for (a, b) in g.iter().zip(&pts) {
                assert!(dist(a, b) < 1e-12, "closed_u={closed_u}: {}", dist(a, b));
            }
        }
    }

    #[test]
    fn closed_surface_has_no_seam() {
        let (rows, cols) = (40, 12);
        let s = Surface::fit_grid(
            &torso(rows, cols),
            rows,
            cols,
            &SurfaceFit {
                closed_u: true,
                ..Default::default()
            },
        )
        .unwrap();
        for v in [0.1, 0.5, 0.9] {
            let a = s.derivatives(1.0 - 1e-10, v);
            let b = s.derivatives(1e-10, v);
            for k in 0..3 {
                assert!(dist(&a[k], &b[k]) < 1e-6, "seam jump in derivative {k}");
            }
            let na = s.normal(1.0 - 1e-10, v);
            let nb = s.normal(1e-10, v);
            assert!(dist(&na, &nb) < 1e-6);
        }
        let mesh = s.tessellate(32, 8).unwrap();
        assert_eq!(mesh.positions.len(), 32 * 9);
        assert_eq!(mesh.triangles.len(), 2 * 32 * 8);
    }

    #[test]
    fn least_squares_surface_approximates_and_grid_equals_points() {
        let (rows, cols) = (60, 50);
        let pts = torso(rows, cols);
        let opts = SurfaceFit {
            closed_u: true,
            control_points: Some((20, 12)),
            ..Default::default()
        };
        let s = Surface::fit_grid(&pts, rows, cols, &opts).unwrap();
        assert_eq!(s.grid_size(), (20, 12));
        let us: Vec<f64> = (0..17).map(|i| i as f64 / 16.0).collect();
        let vs: Vec<f64> = (0..9).map(|i| i as f64 / 8.0).collect();
        let g = s.grid(&us, &vs);
        for (a, &u) in us.iter().enumerate() {
            for (b, &v) in vs.iter().enumerate() {
                assert!(dist(&g[a * vs.len() + b], &s.point(u, v)) < 1e-14);
            }
        }
        // Every grid point lies close to the fitted surface.
        let u =
            grid_parameters(&pts, rows, cols, true, true, Parameterization::ChordLength).unwrap();
        let v = grid_parameters(
            &pts,
            rows,
            cols,
            false,
            false,
            Parameterization::ChordLength,
        )
        .unwrap();
        let fit = s.grid(&u, &v);
        let max = fit
            .iter()
            .zip(&pts)
            .map(|(a, b)| dist(a, b))
            .fold(0.0, f64::max);
        assert!(max < 2e-3, "max deviation {max}");
    }

    #[test]
    fn a_torus_closed_both_ways_tessellates_watertight() {
        let (rows, cols) = (24, 16);
        let pts: Vec<[f64; 3]> = (0..rows)
            .flat_map(|k| {
                (0..cols).map(move |l| {
                    let (a, b) = (
                        std::f64::consts::TAU * k as f64 / rows as f64,
                        std::f64::consts::TAU * l as f64 / cols as f64,
                    );
                    [
                        (1.0 + 0.3 * b.cos()) * a.cos(),
                        (1.0 + 0.3 * b.cos()) * a.sin(),
                        0.3 * b.sin(),
                    ]
                })
            })
            .collect();
        let opts = SurfaceFit {
            closed_u: true,
            closed_v: true,
            ..Default::default()
        };
        let s = Surface::fit_grid(&pts, rows, cols, &opts).unwrap();
        let mesh = s.tessellate(40, 20).unwrap();
        assert!(crate::boundary_loops(&mesh.triangles, mesh.positions.len())
            .unwrap()
            .is_empty());
        // On the torus: distance from the core circle is the tube radius.
        for p in &mesh.positions {
            let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
            assert!((((r - 1.0).powi(2) + p[2] * p[2]).sqrt() - 0.3).abs() < 2e-3);
        }
    }

    #[test]
    fn large_grids_match_pointwise_evaluation() {
        // Enough v parameters per span for the power-basis path, open and closed in v.
        for closed_v in [false, true] {
            let (rows, cols) = (30, 24);
            let pts: Vec<[f64; 3]> = (0..rows)
                .flat_map(|k| {
                    (0..cols).map(move |l| {
                        let (a, b) = (
                            k as f64 / rows as f64,
                            std::f64::consts::TAU * l as f64 / cols as f64,
                        );
                        [a, b.cos() * (1.0 + a), b.sin() + 0.1 * (5.0 * a).sin()]
                    })
                })
                .collect();
            let opts = SurfaceFit {
                closed_v,
                control_points: Some((12, 10)),
                ..Default::default()
            };
            let s = Surface::fit_grid(&pts, rows, cols, &opts).unwrap();
            let us: Vec<f64> = (0..7).map(|i| i as f64 / 6.0).collect();
            let vs: Vec<f64> = (0..500).map(|i| -0.1 + 1.2 * i as f64 / 499.0).collect();
            let g = s.grid(&us, &vs);
            let par = s.par_grid(&us, &vs);
            for (a, &u) in us.iter().enumerate() {
                for (b, &v) in vs.iter().enumerate() {
                    let p = s.point(u, v);
                    assert!(
                        dist(&g[a * vs.len() + b], &p) < 1e-12,
                        "closed_v={closed_v} u={u} v={v}"
                    );
                    assert!(dist(&par[a * vs.len() + b], &p) < 1e-12);
                }
            }
        }
    }

    #[test]
    fn bad_grids_are_rejected() {
        let pts = torso(10, 10);
        assert!(Surface::fit_grid(&pts, 10, 9, &SurfaceFit::default()).is_err());
        let opts = SurfaceFit {
            control_points: Some((20, 4)),
            ..Default::default()
        };
        assert!(matches!(
            Surface::fit_grid(&pts, 10, 10, &opts),
            Err(Error::InvalidArgument(_))
        ));
        assert!(Surface::<3>::new(
            Knots::clamped_uniform(2, 1).unwrap(),
            Knots::clamped_uniform(2, 1).unwrap(),
            vec![]
        )
        .is_err());
    }
}
