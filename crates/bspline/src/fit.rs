//! Fitting curves to ordered points: parameterisation, interpolation, least squares (open and closed, with end
//! constraints) and the error-bounded fit.

use crate::knots::check_degree;
use crate::point::{dist, dot, is_positive_finite, sub};
use crate::solve::Matrix;
use crate::{Curve, Error, Knots, Result};

/// How data points are assigned curve parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Parameterization {
    /// Equally spaced parameters, whatever the point spacing.
    Uniform,
    /// Parameters proportional to the cumulative chord length (the common default).
    #[default]
    ChordLength,
    /// Parameters proportional to the cumulative square root of chord lengths (Lee 1989): better on sharp
    /// turns.
    Centripetal,
}

/// Parameters in `[0, 1]` for ordered points (`closed`: in `[0, 1)`, the closing chord from the last point back
/// to the first included; the points must not repeat the first one at the end).
///
/// Fails on fewer than two points, NaN/Inf, or coinciding consecutive points under chord-based schemes.
///
/// # Errors
/// [`Error::TooFewPoints`] on fewer than two points; [`Error::NonFinite`] on a NaN or infinite coordinate;
/// [`Error::DuplicatePoints`] when consecutive points (for `closed`, also the last and the first) coincide under
/// chord-length or centripetal parameters.
pub fn parameters<const D: usize>(
    points: &[[f64; D]],
    method: Parameterization,
    closed: bool,
) -> Result<Vec<f64>> {
    let m = points.len();
    if m < 2 {
        return Err(Error::TooFewPoints {
            what: "parameterisation",
            need: 2,
            got: m,
        });
    }
    crate::error::check_finite("points", points)?;
    let segments = if closed { m } else { m - 1 };
    let mut lengths = Vec::with_capacity(segments);
    for i in 0..segments {
        let j = (i + 1) % m;
        let d = dist(&points[i], &points[j]);
        let l = match method {
            Parameterization::Uniform => 1.0,
            Parameterization::ChordLength => d,
            Parameterization::Centripetal => d.sqrt(),
        };
        if l <= 0.0 {
            return Err(Error::DuplicatePoints { index: i, next: j });
        }
        lengths.push(l);
    }
    let total: f64 = lengths.iter().sum();
    let mut u = Vec::with_capacity(m);
    let mut acc = 0.0;
    u.push(0.0);
    for l in &lengths[..m - 1] {
        acc += l;
        u.push(acc / total);
    }
    if !closed {
        u[m - 1] = 1.0;
    }
    Ok(u)
}

/// The curve of the given degree through all points (global interpolation, NURBS Book A9.1: knots by averaging
/// the parameters), solved as a banded system in O(n).
///
/// # Errors
/// [`Error::Degree`] on an unsupported degree; [`Error::TooFewPoints`] on fewer than `degree + 1` points; the
/// errors of [`parameters`]; [`Error::Singular`] when the collocation system cannot be solved.
///
/// ```
/// use manikin_bspline::{interpolate, Parameterization};
/// let pts = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 1.0], [3.0, 1.0, 1.0], [4.0, 0.0, 0.0]];
/// let curve = interpolate(&pts, 3, Parameterization::ChordLength)?;
/// assert_eq!(curve.num_control_points(), 5);
/// # Ok::<(), manikin_bspline::Error>(())
/// ```
pub fn interpolate<const D: usize>(
    points: &[[f64; D]],
    degree: usize,
    method: Parameterization,
) -> Result<Curve<D>> {
    interpolate_through(points, degree, method, false)
}

/// The closed curve through all points (periodic interpolation; the points must not repeat the first one). Odd
/// degrees place knots at the parameters, even degrees midway between them.
///
/// # Errors
/// As [`interpolate`].
pub fn interpolate_closed<const D: usize>(
    points: &[[f64; D]],
    degree: usize,
    method: Parameterization,
) -> Result<Curve<D>> {
    interpolate_through(points, degree, method, true)
}

fn interpolate_through<const D: usize>(
    points: &[[f64; D]],
    degree: usize,
    method: Parameterization,
    closed: bool,
) -> Result<Curve<D>> {
    check_degree(degree)?;
    let m = points.len();
    if m < degree + 1 {
        return Err(Error::TooFewPoints {
            what: "interpolation",
            need: degree + 1,
            got: m,
        });
    }
    let u = parameters(points, method, closed)?;
    interpolate_with(points, &u, interpolation_knots(&u, degree, closed)?)
}

/// Knots for interpolating at the parameters `u`: averages of `p` consecutive parameters (open, NURBS Book
/// eq. 9.8), or for closed curves breaks at the parameters (odd degree) or midway between them (even degree).
pub(crate) fn interpolation_knots(u: &[f64], p: usize, closed: bool) -> Result<Knots> {
    let m = u.len();
    if !closed {
        let interior: Vec<f64> = (1..m - p)
            .map(|j| u[j..j + p].iter().sum::<f64>() / p as f64)
            .collect();
        return Knots::clamped_with_interior(&interior, p);
    }
    let next = |i: usize| if i + 1 < m { u[i + 1] } else { 1.0 + u[0] };
    let mut breaks: Vec<f64> = if p % 2 == 1 {
        u.to_vec()
    } else {
        (0..m).map(|i| 0.5 * (u[i] + next(i))).collect()
    };
    breaks.push(breaks[0] + 1.0);
    Knots::periodic(&breaks, p)
}

/// Knots for a least-squares fit with `n` control points at the parameters `u`.
pub(crate) fn lsq_knots(u: &[f64], n: usize, p: usize, closed: bool) -> Result<Knots> {
    if closed {
        closed_lsq_knots(u, n, p)
    } else {
        open_lsq_knots(u, n, p)
    }
}

/// The curve on `knots` through `points[i]` at `params[i]` (one point per control point).
///
/// # Errors
/// [`Error::InvalidArgument`] when `points` and `params` differ in length or there is not one point per control
/// point of `knots`; [`Error::NonFinite`] on a NaN or infinite point or parameter; [`Error::Singular`] when the
/// collocation system is singular (the parameters do not suit the knots).
pub fn interpolate_with<const D: usize>(
    points: &[[f64; D]],
    params: &[f64],
    knots: Knots,
) -> Result<Curve<D>> {
    check_lengths(points.len(), params.len())?;
    crate::error::check_finite("points", points)?;
    crate::error::check_finite_values("parameters", params)?;
    let n = knots.num_control_points();
    if points.len() != n {
        return Err(Error::InvalidArgument(format!(
            "interpolation needs one point per control point: {} points, {n} control points",
            points.len()
        )));
    }
    let mut ctrl = points.to_vec();
    solve_interpolation(&knots, params, ctrl.as_flattened_mut(), D)?;
    Curve::new(knots, ctrl)
}

/// How the ends of an open least-squares fit are held (for stitching onto neighbouring geometry).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum EndCondition<const D: usize> {
    /// The end is free.
    #[default]
    Free,
    /// The curve passes exactly through the first (or last) data point.
    Point,
    /// It passes through the end data point with this derivative `C'` (not normalised: length matters).
    PointAndTangent([f64; D]),
}

/// Options of a least-squares fit with a given number of control points.
#[derive(Clone, Debug, PartialEq)]
pub struct LeastSquares<const D: usize> {
    /// Number of (distinct) control points.
    pub control_points: usize,
    /// Degree (3 = cubic).
    pub degree: usize,
    /// Parameterisation of the data points.
    pub parameterization: Parameterization,
    /// Fit a closed (periodic) curve; the points must not repeat the first one.
    pub closed: bool,
    /// Condition at the first point (open curves only).
    pub start: EndCondition<D>,
    /// Condition at the last point (open curves only).
    pub end: EndCondition<D>,
}

impl<const D: usize> LeastSquares<D> {
    /// A free cubic fit with chord-length parameters and `control_points` control points.
    pub fn new(control_points: usize) -> Self {
        Self {
            control_points,
            degree: 3,
            parameterization: Parameterization::ChordLength,
            closed: false,
            start: EndCondition::Free,
            end: EndCondition::Free,
        }
    }

    /// Sets the degree.
    pub fn degree(mut self, degree: usize) -> Self {
        self.degree = degree;
        self
    }

    /// Sets the parameterisation.
    pub fn parameterization(mut self, method: Parameterization) -> Self {
        self.parameterization = method;
        self
    }

    /// Fits a closed curve.
    pub fn closed(mut self, closed: bool) -> Self {
        self.closed = closed;
        self
    }

    /// Sets both end conditions.
    pub fn ends(mut self, start: EndCondition<D>, end: EndCondition<D>) -> Self {
        self.start = start;
        self.end = end;
        self
    }
}

/// The least-squares curve with `opts.control_points` control points (knots placed so that every span holds
/// data: NURBS Book eq. 9.68–9.69, or equal-count quantiles for closed curves), solved through banded normal
/// equations.
///
/// # Errors
/// [`Error::Degree`] on an unsupported degree; [`Error::ControlPointCount`] when `opts.control_points` is below
/// `degree + 1`; [`Error::TooFewPoints`] on fewer points than control points; the errors of [`parameters`] and of
/// [`least_squares_with`].
///
/// ```
/// use manikin_bspline::{least_squares, LeastSquares};
/// let pts: Vec<[f64; 2]> = (0..100).map(|i| { let x = i as f64 / 99.0; [x, (6.0 * x).sin()] }).collect();
/// let curve = least_squares(&pts, &LeastSquares::new(12))?;
/// assert_eq!(curve.num_control_points(), 12);
/// # Ok::<(), manikin_bspline::Error>(())
/// ```
pub fn least_squares<const D: usize>(
    points: &[[f64; D]],
    opts: &LeastSquares<D>,
) -> Result<Curve<D>> {
    check_degree(opts.degree)?;
    let (n, p, m) = (opts.control_points, opts.degree, points.len());
    if n < p + 1 {
        return Err(Error::ControlPointCount {
            expected: p + 1,
            got: n,
        });
    }
    if m < n {
        return Err(Error::TooFewPoints {
            what: "least squares",
            need: n,
            got: m,
        });
    }
    let u = parameters(points, opts.parameterization, opts.closed)?;
    let knots = lsq_knots(&u, n, p, opts.closed)?;
    least_squares_with(points, &u, knots, opts.start, opts.end)
}

/// Least squares on the given knots and parameters, with end conditions (ignored for closed knots).
///
/// # Errors
/// [`Error::InvalidArgument`] when `points` and `params` differ in length or the end conditions hold more control
/// points than there are; [`Error::NonFinite`] on a NaN or infinite point or parameter; [`Error::Singular`] when
/// the normal equations are singular (a knot span holds no parameter).
pub fn least_squares_with<const D: usize>(
    points: &[[f64; D]],
    params: &[f64],
    knots: Knots,
    start: EndCondition<D>,
    end: EndCondition<D>,
) -> Result<Curve<D>> {
    check_lengths(points.len(), params.len())?;
    if points.is_empty() {
        return Err(Error::TooFewPoints {
            what: "least squares",
            need: 1,
            got: 0,
        });
    }
    crate::error::check_finite("points", points)?;
    crate::error::check_finite_values("parameters", params)?;
    let n = knots.num_control_points();
    let mut fixed: Vec<(usize, [f64; D])> = Vec::new();
    if !knots.is_periodic() {
        let t = knots.values();
        let p = knots.degree();
        let first = points[0];
        let last = points[points.len() - 1];
        let wants = |c: &EndCondition<D>| match c {
            EndCondition::Free => 0,
            EndCondition::Point => 1,
            EndCondition::PointAndTangent(_) => 2,
        };
        if wants(&start) + wants(&end) > n {
            return Err(Error::InvalidArgument(format!(
                "end conditions fix more than the {n} control points"
            )));
        }
        // On clamped knots C(a) = P_0 and C'(a) = p (P_1 − P_0) / (t_{p+1} − t_1); likewise at the end.
        if start != EndCondition::Free {
            fixed.push((0, first));
        }
        if let EndCondition::PointAndTangent(d) = start {
            let h = (t[p + 1] - t[1]) / p as f64;
            fixed.push((1, std::array::from_fn(|k| first[k] + h * d[k])));
        }
        if end != EndCondition::Free {
            fixed.push((n - 1, last));
        }
        if let EndCondition::PointAndTangent(d) = end {
            let h = (t[n + p - 1] - t[n - 1]) / p as f64;
            fixed.push((n - 2, std::array::from_fn(|k| last[k] - h * d[k])));
        }
    }
    let fixed_flat: Vec<(usize, Vec<f64>)> = fixed.iter().map(|(i, v)| (*i, v.to_vec())).collect();
    let coef = solve_least_squares(&knots, params, points.as_flattened(), D, &fixed_flat)?;
    Curve::new(knots, to_points(&coef))
}

/// NURBS Book eq. 9.68–9.69: interior knots that put a similar number of parameters in every span.
pub(crate) fn open_lsq_knots(u: &[f64], n: usize, p: usize) -> Result<Knots> {
    let m = u.len();
    let d = m as f64 / (n - p) as f64;
    let interior: Vec<f64> = (1..n - p)
        .map(|j| {
            let x = j as f64 * d;
            let i = (x.floor() as usize).clamp(1, m - 1);
            let alpha = x - i as f64;
            (1.0 - alpha) * u[i - 1] + alpha * u[i]
        })
        .collect();
    Knots::clamped_with_interior(&interior, p)
}

/// Periodic breaks at equal-count quantiles of the (cyclic) parameters, starting at `u[0]`.
pub(crate) fn closed_lsq_knots(u: &[f64], n: usize, p: usize) -> Result<Knots> {
    let m = u.len();
    let at = |i: usize| if i < m { u[i] } else { u[i - m] + 1.0 };
    let mut breaks: Vec<f64> = (0..n)
        .map(|j| {
            let x = j as f64 * m as f64 / n as f64;
            let i = x.floor() as usize;
            let alpha = x - i as f64;
            (1.0 - alpha) * at(i) + alpha * at(i + 1)
        })
        .collect();
    breaks.push(breaks[0] + 1.0);
    Knots::periodic(&breaks, p)
}

fn check_lengths(points: usize, params: usize) -> Result<()> {
    if points != params {
        return Err(Error::InvalidArgument(format!(
            "{points} points but {params} parameters"
        )));
    }
    Ok(())
}

pub(crate) fn to_points<const D: usize>(flat: &[f64]) -> Vec<[f64; D]> {
    flat.chunks_exact(D)
        .map(|c| std::array::from_fn(|k| c[k]))
        .collect()
}

/// The collocation matrix `N_j(u_i)` by rows: each row's first non-zero basis index and its `p + 1` values.
pub(crate) struct Collocation {
    pub(crate) order: usize,
    pub(crate) first: Vec<usize>,
    pub(crate) values: Vec<f64>,
}

impl Collocation {
    pub(crate) fn new(knots: &Knots, params: &[f64]) -> Self {
        let p = knots.degree();
        let mut span = p;
        let mut first = Vec::with_capacity(params.len());
        let mut values = vec![0.0; params.len() * (p + 1)];
        for (&u, row) in params.iter().zip(values.chunks_exact_mut(p + 1)) {
            let u = knots.wrap(u);
            span = knots.span_from(u, span);
            knots.basis(span, u, row);
            first.push(span - p);
        }
        Self {
            order: p + 1,
            first,
            values,
        }
    }

    /// `(first basis index, basis values)` of every row.
    fn rows(&self) -> impl Iterator<Item = (usize, &[f64])> {
        self.first
            .iter()
            .copied()
            .zip(self.values.chunks_exact(self.order))
    }

    /// The distinct first basis indices: rows that share one have the same sparsity pattern.
    fn distinct_firsts(&self) -> Vec<usize> {
        let mut f = self.first.clone();
        f.sort_unstable();
        f.dedup();
        f
    }
}

/// Solves the square collocation system `N X = B` in place: `x` holds `B` (one row of `w` values per parameter)
/// and receives `X` (one row per control point).
pub(crate) fn solve_interpolation(
    knots: &Knots,
    params: &[f64],
    x: &mut [f64],
    w: usize,
) -> Result<()> {
    let n = knots.num_control_points();
    let p = knots.degree();
    let rows = Collocation::new(knots, params);
    // A periodic collocation matrix is cyclically banded but its largest entries sit off the diagonal; rotating
    // the unknowns puts each row's largest entry on the diagonal so the unpivoted LU is stable.
    let periodic = knots.is_periodic();
    let shift = if periodic {
        let (first, vals) = rows.rows().next().expect("one row per control point");
        let jmax = (0..=p)
            .max_by(|&a, &b| vals[a].total_cmp(&vals[b]))
            .unwrap_or(0);
        knots.ctrl_index(first + jmax)
    } else {
        0
    };
    let col = |i: usize| if periodic { (i % n + n - shift) % n } else { i };
    let mut row_start: Vec<usize> = (0..n).collect();
    let mut col_start = row_start.clone();
    for (r, (first, _)) in rows.rows().enumerate() {
        for j in 0..=p {
            crate::solve::widen(&mut row_start, &mut col_start, r, col(first + j));
        }
    }
    let mut a = Matrix::with_bounds(row_start, col_start);
    for (r, (first, vals)) in rows.rows().enumerate() {
        for (j, &v) in vals.iter().enumerate() {
            if v != 0.0 {
                a.add(r, col(first + j), v);
            }
        }
    }
    a.factor()?;
    // Open collocation matrices are totally positive, so LU without pivoting is stable for them (de Boor); the
    // rotated periodic ones are not, and random zig-zags of high degree lose a few digits: one step of iterative
    // refinement wins them back.
    if !periodic {
        a.solve(x, w);
    } else {
        let b = x.to_vec();
        a.solve(x, w);
        let mut r = b;
        for (row, (first, vals)) in rows.rows().enumerate() {
            for (j, &v) in vals.iter().enumerate() {
                let c = col(first + j);
                for k in 0..w {
                    r[row * w + k] -= v * x[c * w + k];
                }
            }
        }
        a.solve(&mut r, w);
        for (xi, ri) in x.iter_mut().zip(&r) {
            *xi += ri;
        }
    }
    // Undo the rotation: unknown c holds control point (c + shift) mod n.
    x.rotate_right(shift * w);
    Ok(())
}

/// `NᵀN` as dense `(p+1)²` blocks, one per run of rows with the same first basis index, and `Nᵀ data` in basis
/// order. `L > 0` and `W > 0` fix the block order and the data width at compile time (0: read them at run time).
#[inline(always)]
fn normal_blocks<const L: usize, const W: usize>(
    rows: &Collocation,
    data: &[f64],
    num_basis: usize,
    w: usize,
) -> (Vec<(usize, Vec<f64>)>, Vec<f64>) {
    let bs = if L > 0 { L } else { rows.order };
    let w = if W > 0 { W } else { w };
    let mut blocks: Vec<(usize, Vec<f64>)> = Vec::new();
    let mut ntd = vec![0.0; num_basis * w];
    for ((first, vals), row) in rows.rows().zip(data.chunks_exact(w)) {
        if blocks.last().is_none_or(|b| b.0 != first) {
            blocks.push((first, vec![0.0; bs * bs]));
        }
        let block = &mut blocks.last_mut().expect("just pushed").1[..bs * bs];
        let vals = &vals[..bs];
        for a in 0..bs {
            for b in 0..bs {
                block[a * bs + b] += vals[a] * vals[b];
            }
        }
        let dst = &mut ntd[first * w..(first + bs) * w];
        for (a, chunk) in dst.chunks_exact_mut(w).enumerate() {
            for (x, &d) in chunk.iter_mut().zip(row) {
                *x += vals[a] * d;
            }
        }
    }
    (blocks, ntd)
}

/// Solves the normal equations `NᵀN X = Nᵀ data` with some control points held at given values.
pub(crate) fn solve_least_squares(
    knots: &Knots,
    params: &[f64],
    data: &[f64],
    w: usize,
    fixed: &[(usize, Vec<f64>)],
) -> Result<Vec<f64>> {
    let n = knots.num_control_points();
    let p = knots.degree();
    let rows = Collocation::new(knots, params);
    // Rows sharing their first basis index add into one dense (p+1)² block of NᵀN, and their data into Nᵀ data
    // in basis order; the sparse matrix then sees one update per block instead of one per data point.
    let bs = p + 1;
    let (blocks, ntd) = match (bs, w) {
        (4, 3) => normal_blocks::<4, 3>(&rows, data, knots.num_basis(), w),
        (4, _) => normal_blocks::<4, 0>(&rows, data, knots.num_basis(), w),
        _ => normal_blocks::<0, 0>(&rows, data, knots.num_basis(), w),
    };
    // Unknown index of each control point, or None when it is held.
    let mut unknown: Vec<Option<usize>> = vec![Some(0); n];
    for (i, _) in fixed {
        unknown[*i] = None;
    }
    let mut nfree = 0;
    for u in unknown.iter_mut().flatten() {
        *u = nfree;
        nfree += 1;
    }
    let mut held = vec![0.0; n * w];
    for (i, v) in fixed {
        held[i * w..(i + 1) * w].copy_from_slice(v);
    }
    let firsts: Vec<usize> = blocks.iter().map(|b| b.0).collect();
    let pattern = firsts.iter().flat_map(|&first| {
        let unknown = &unknown;
        (0..=p).flat_map(move |a| {
            (0..=p).filter_map(move |b| {
                Some((
                    unknown[knots.ctrl_index(first + a)]?,
                    unknown[knots.ctrl_index(first + b)]?,
                ))
            })
        })
    });
    let mut ata = Matrix::with_pattern(nfree, pattern);
    let mut rhs = vec![0.0; nfree * w];
    for (i, chunk) in ntd.chunks_exact(w).enumerate() {
        if let Some(iu) = unknown[knots.ctrl_index(i)] {
            for (x, &v) in rhs[iu * w..(iu + 1) * w].iter_mut().zip(chunk) {
                *x += v;
            }
        }
    }
    for (first, block) in &blocks {
        for a in 0..bs {
            let Some(ia) = unknown[knots.ctrl_index(first + a)] else {
                continue;
            };
            for b in 0..bs {
                let cb = knots.ctrl_index(first + b);
                let g = block[a * bs + b];
                match unknown[cb] {
                    Some(ib) => ata.add(ia, ib, g),
                    // A held control point moves its contribution to the right-hand side.
                    None => {
                        for (x, &h) in rhs[ia * w..(ia + 1) * w]
                            .iter_mut()
                            .zip(&held[cb * w..(cb + 1) * w])
                        {
                            *x -= g * h;
                        }
                    }
                }
            }
        }
    }
    if nfree > 0 {
        ata.factor()?;
        ata.solve(&mut rhs, w);
    }
    let mut out = held;
    for (c, u) in unknown.iter().enumerate() {
        if let Some(i) = *u {
            out[c * w..(c + 1) * w].copy_from_slice(&rhs[i * w..(i + 1) * w]);
        }
    }
    Ok(out)
}

/// Options of the error-bounded fit ([`fit_tolerance`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ToleranceFit {
    /// The largest allowed distance from any input point to the curve (same units as the points).
    pub tolerance: f64,
    /// Degree (3 = cubic).
    pub degree: usize,
    /// Initial parameterisation (later corrected towards the foot points).
    pub parameterization: Parameterization,
    /// Fit a closed (periodic) curve.
    pub closed: bool,
    /// Give up beyond this many control points (default: the number of points).
    pub max_control_points: Option<usize>,
    /// Parameter-correction passes allowed per knot vector.
    pub max_corrections: usize,
}

impl ToleranceFit {
    /// An open cubic fit to `tolerance` with chord-length start parameters.
    pub fn new(tolerance: f64) -> Self {
        Self {
            tolerance,
            degree: 3,
            parameterization: Parameterization::ChordLength,
            closed: false,
            max_control_points: None,
            max_corrections: 40,
        }
    }

    /// Sets the degree.
    pub fn degree(mut self, degree: usize) -> Self {
        self.degree = degree;
        self
    }

    /// Fits a closed curve.
    pub fn closed(mut self, closed: bool) -> Self {
        self.closed = closed;
        self
    }

    /// Sets the initial parameterisation.
    pub fn parameterization(mut self, method: Parameterization) -> Self {
        self.parameterization = method;
        self
    }

    /// Caps the number of control points.
    pub fn max_control_points(mut self, n: usize) -> Self {
        self.max_control_points = Some(n);
        self
    }
}

/// What [`fit_tolerance`] achieved.
#[derive(Clone, Debug, PartialEq)]
pub struct FitReport<const D: usize> {
    /// The fitted curve.
    pub curve: Curve<D>,
    /// The corrected parameter of every input point (its foot point on the curve).
    pub parameters: Vec<f64>,
    /// Largest distance from an input point to its foot point on the curve. This bounds the closest-point
    /// distance from above, so `max_error ≤ tolerance` guarantees the tolerance.
    pub max_error: f64,
    /// Mean of the same distances.
    pub mean_error: f64,
    /// Number of distinct control points.
    pub control_points: usize,
    /// Number of least-squares solves it took.
    pub solves: usize,
}

/// The error-bounded fit: a curve with few control points whose distance to every input point is at most
/// `opts.tolerance` (an L∞ bound on the geometric error, not an L2 budget).
///
/// An open curve starts at the first point and ends at the last one.
///
/// It starts from a single polynomial piece (`p + 1` control points). For each knot vector it alternates foot-point
/// projection (every parameter moves to its point's foot point, so the error measured is geometric) with
/// tangent-distance least squares, until a pass gains less than 5 %. While the tolerance is not met it inserts
/// one knot in the span whose largest error is worst, at the error-weighted median of that span's parameters.
/// Should that fail (parameters carried from one knot vector to the next can drift into clusters that no knot
/// vector serves), it starts over with each knot vector's fit starting from the initial parameters.
///
/// # Errors
/// [`Error::Degree`] on an unsupported degree; [`Error::InvalidArgument`] when the tolerance is not positive and
/// finite; [`Error::TooFewPoints`] on fewer than `degree + 1` points; the errors of [`parameters`];
/// [`Error::ToleranceNotReached`] when the control-point limit is reached first (the closer of the two searches);
/// [`Error::Singular`] when knots placed afresh by the initial parameters are still singular.
///
/// ```
/// use manikin_bspline::{fit_tolerance, ToleranceFit};
/// // Points on a quarter circle of radius 1: cubic pieces reach 1e-4 with a handful of control points.
/// let pts: Vec<[f64; 2]> = (0..200).map(|i| {
///     let a = std::f64::consts::FRAC_PI_2 * i as f64 / 199.0;
///     [a.cos(), a.sin()]
/// }).collect();
/// let fit = fit_tolerance(&pts, &ToleranceFit::new(1e-4))?;
/// assert!(fit.max_error <= 1e-4);
/// assert!(fit.control_points <= 6);
/// # Ok::<(), manikin_bspline::Error>(())
/// ```
pub fn fit_tolerance<const D: usize>(
    points: &[[f64; D]],
    opts: &ToleranceFit,
) -> Result<FitReport<D>> {
    match fit_tolerance_from(points, opts, true) {
        // Carried parameters can drift into clusters that no knot vector serves; parameters that start afresh
        // for every knot vector cannot. (A tolerance out of reach thus costs two searches.)
        Err(first @ (Error::ToleranceNotReached { .. } | Error::Singular(_))) => {
            match (fit_tolerance_from(points, opts, false), first) {
                (Ok(fit), _) => Ok(fit),
                // Of two misses, the closer one.
                (
                    Err(Error::ToleranceNotReached { achieved: b, .. }),
                    first @ Error::ToleranceNotReached { achieved: a, .. },
                ) if a <= b => Err(first),
                (Err(second), _) => Err(second),
            }
        }
        done => done,
    }
}

/// [`fit_tolerance`], each knot vector's fit starting from the parameters the last one corrected (`carry`) or
/// from the initial ones.
fn fit_tolerance_from<const D: usize>(
    points: &[[f64; D]],
    opts: &ToleranceFit,
    carry: bool,
) -> Result<FitReport<D>> {
    check_degree(opts.degree)?;
    if !is_positive_finite(opts.tolerance) {
        return Err(Error::InvalidArgument(format!(
            "tolerance must be positive and finite, got {}",
            opts.tolerance
        )));
    }
    let p = opts.degree;
    let m = points.len();
    if m < p + 1 {
        return Err(Error::TooFewPoints {
            what: "error-bounded fit",
            need: p + 1,
            got: m,
        });
    }
    let limit = opts.max_control_points.unwrap_or(m).min(m);
    let mut u = parameters(points, opts.parameterization, opts.closed)?;
    let mut knots = if opts.closed {
        closed_lsq_knots(&u, (p + 1).min(m), p)?
    } else {
        Knots::clamped_uniform(p + 1, p)?
    };
    let initial = u.clone();
    let sagitta = chord_sagitta(points, opts.closed);
    let data = points.as_flattened();
    let mut solves = 0;
    let mut best: Option<(f64, usize)> = None;
    // The knots were just placed afresh after a singular refit.
    let mut fresh = false;
    loop {
        // Corrected parameters can leave a span without data; then restart this knot vector from the initial
        // parameterisation.
        let ends: Vec<(usize, Vec<f64>)> = if opts.closed {
            Vec::new()
        } else {
            vec![
                (0, points[0].to_vec()),
                (knots.num_control_points() - 1, points[m - 1].to_vec()),
            ]
        };
        let lsq = |u: &[f64]| -> Result<Curve<D>> {
            Curve::new(
                knots.clone(),
                to_points(&solve_least_squares(&knots, u, data, D, &ends)?),
            )
        };
        let (mut cur, mut cur_curve) = match lsq(&u) {
            Ok(curve) => (
                Footpoints::of(&curve, points, &u, opts.closed, &sagitta),
                curve,
            ),
            Err(Error::Singular(_)) => {
                let again = if u == initial {
                    Err(Error::Singular(0))
                } else {
                    u.clone_from(&initial);
                    lsq(&u)
                };
                match again {
                    Ok(curve) => (
                        Footpoints::of(&curve, points, &u, opts.closed, &sagitta),
                        curve,
                    ),
                    Err(Error::Singular(s)) => {
                        // Knots split for carried parameters can crowd closer than the data: place the same
                        // number afresh by the initial parameters, where every span holds data (once).
                        if fresh {
                            return Err(Error::Singular(s));
                        }
                        fresh = true;
                        knots = lsq_knots(&initial, knots.num_control_points(), p, opts.closed)?;
                        continue;
                    }
                    Err(e) => return Err(e),
                }
            }
            Err(e) => return Err(e),
        };
        fresh = false;
        solves += 1;
        if (cur.strays > opts.tolerance || cur.collapsed) && u != initial {
            // The carried parameters opened a gap the new knots cannot close, or slid a point onto a held end where
            // no knot can reach it: start again from the initial ones.
            // Knots placed for the carried parameters may leave a span without data under the initial ones; then
            // the carried fit stands.
            if let Ok(curve) = lsq(&initial) {
                u.clone_from(&initial);
                cur = Footpoints::of(&curve, points, &u, opts.closed, &sagitta);
                cur_curve = curve;
            }
            solves += 1;
        }
        // Once within the tolerance, one more pass tightens the fit cheaply (passes converge fast there).
        let mut polish = 1;
        for _ in 0..opts.max_corrections {
            if cur.worst <= opts.tolerance {
                if polish == 0 {
                    break;
                }
                polish -= 1;
            }
            let Ok(ctrl) = tangent_distance_fit(&knots, points, &cur, opts.closed) else {
                break;
            };
            let next = Curve::new(knots.clone(), ctrl)?;
            solves += 1;
            let foot = Footpoints::of(&next, points, &cur.params, opts.closed, &sagitta);
            let gain = cur.sse - foot.sse;
            // A step must lower the squared error without letting the curve stray further between the points.
            if gain <= 0.0 || foot.strays > cur.strays.max(opts.tolerance) || foot.collapsed {
                break;
            }
            (cur, cur_curve) = (foot, next);
            // Stop correcting once a pass gains less than 5 % of the squared error.
            if gain < 0.05 * cur.sse {
                break;
            }
        }
        if carry {
            u.clone_from(&cur.params);
        }
        let n = knots.num_control_points();
        if best.is_none_or(|(e, _)| cur.worst < e) {
            best = Some((cur.worst, n));
        }
        if cur.worst <= opts.tolerance {
            let mean = cur.errors.iter().sum::<f64>() / m as f64;
            return Ok(FitReport {
                curve: cur_curve,
                parameters: cur.params,
                max_error: cur.max,
                mean_error: mean,
                control_points: n,
                solves,
            });
        }
        let worst: Vec<f64> = cur
            .errors
            .iter()
            .zip(&cur.gaps)
            .map(|(e, g)| e.max(*g))
            .collect();
        let next_knots = if n < limit {
            split_worst_span(&knots, &u, &worst)?
        } else {
            None
        };
        match next_knots {
            Some(k) => knots = k,
            None => {
                let (achieved, control_points) = best.expect("at least one fit was made");
                return Err(Error::ToleranceNotReached {
                    tolerance: opts.tolerance,
                    achieved,
                    control_points,
                });
            }
        }
    }
}

/// Every point's foot point on a curve: its parameter, its distance and the unit tangent there; and how far the
/// curve strays between consecutive points.
struct Footpoints<const D: usize> {
    params: Vec<f64>,
    errors: Vec<f64>,
    tangents: Vec<[f64; D]>,
    /// How far the curve's midpoint between the foot points of `i` and `i + 1` lies from their chord, beyond the
    /// chord's own sagitta (0 when within).
    gaps: Vec<f64>,
    /// How much further the curve strays between two points than at them (largest over all pairs).
    strays: f64,
    /// Largest foot-point distance.
    max: f64,
    /// Largest of `max` and the gaps: what the tolerance bounds.
    worst: f64,
    /// An inner point of an open curve has its foot point on an end. Such a step is refused, also for data that
    /// truly doubles back at an end: the fit then needs a knot more there rather than a corrected parameter.
    collapsed: bool,
    sse: f64,
}

impl<const D: usize> Footpoints<D> {
    /// Moves every parameter from `start` to its point's foot point on `curve` (a few Newton steps; open curves
    /// keep their end parameters at the ends).
    fn of(
        curve: &Curve<D>,
        points: &[[f64; D]],
        start: &[f64],
        closed: bool,
        sagitta: &[f64],
    ) -> Self {
        let h = curve.hodograph();
        let knots = curve.knots();
        let (a, b) = knots.domain();
        let m = points.len();
        let mut out = Self {
            params: Vec::with_capacity(m),
            errors: Vec::with_capacity(m),
            tangents: Vec::with_capacity(m),
            gaps: vec![0.0; m],
            strays: 0.0,
            max: 0.0,
            worst: 0.0,
            collapsed: false,
            sse: 0.0,
        };
        let mut span = knots.degree();
        for (i, q) in points.iter().enumerate() {
            let pinned = !closed && (i == 0 || i == m - 1);
            let mut t = start[i];
            span = knots.span_from(t, span);
            let mut e = curve.eval2(&h, span, t);
            for _ in 0..if pinned { 0 } else { 3 } {
                let r = sub(&e[0], q);
                let g = dot(&e[1], &r);
                let gp = dot(&e[2], &r) + dot(&e[1], &e[1]);
                if gp <= 0.0 {
                    break;
                }
                let step = g / gp;
                let next = if closed {
                    knots.wrap(t - step)
                } else {
                    (t - step).clamp(a, b)
                };
                span = knots.span_from(next, span);
                let e_next = curve.eval2(&h, span, next);
                // Newton may overshoot on a strongly curved piece: accept only steps that bring the point closer.
                if dist(&e_next[0], q) > dist(&e[0], q) {
                    break;
                }
                (t, e) = (next, e_next);
                if step.abs() < 1e-13 {
                    break;
                }
            }
            out.params.push(t);
            out.errors.push(dist(&e[0], q));
            out.tangents.push(crate::point::normalize(&e[1]));
        }
        // The points are ordered along the curve, so their parameters must be too: a point whose foot point
        // jumped past its neighbours' would tie the curve into a loop. Restore the order (isotonic regression),
        // then measure the distances at the final parameters.
        let before = out.params.clone();
        make_monotone(&mut out.params, closed.then_some((a, b - a)));
        let mut span = knots.degree();
        for (i, q) in points.iter().enumerate() {
            let t = out.params[i];
            if t != before[i] {
                span = knots.span_from(t, span);
                let e = curve.eval2(&h, span, t);
                out.tangents[i] = crate::point::normalize(&e[1]);
                out.errors[i] = dist(&e[0], q);
            }
            let d = out.errors[i];
            out.max = out.max.max(d);
            out.sse += d * d;
        }
        // Between consecutive points the curve must follow their chord: without this, corrected parameters can
        // open a gap in which the curve swings away from the data.
        let pairs = if closed { m } else { m - 1 };
        let mean_step = (b - a) / pairs as f64;
        for i in 0..pairs {
            let j = (i + 1) % m;
            let (ui, mut uj) = (out.params[i], out.params[j]);
            if uj < ui {
                uj += b - a;
            }
            // Wide gaps get more probes: that is where a curve can swing out (a single midpoint missed a swing next
            // to a pinned end in a gap twice the mean).
            let wide = (uj - ui) / mean_step;
            let probes = if wide <= 1.25 {
                1
            } else {
                ((2.0 * wide).ceil() as usize).min(8)
            };
            let mut dev = 0.0f64;
            for k in 1..=probes {
                let t = knots.wrap(ui + (uj - ui) * k as f64 / (probes + 1) as f64);
                span = knots.span_from(t, span);
                let c = curve.eval2(&h, span, t)[0];
                dev = dev.max(crate::curve::distance_to_segment(
                    &c, &points[i], &points[j],
                ));
            }
            out.gaps[i] = (dev - sagitta[i]).max(0.0);
            out.strays = out
                .strays
                .max(out.gaps[i] - out.errors[i].max(out.errors[j]));
        }
        out.worst = out.gaps.iter().fold(out.max, |w, &g| w.max(g));
        out.collapsed = !closed && m > 2 && (out.params[1] <= a || out.params[m - 2] >= b);
        out
    }
}

/// For each pair of consecutive points, twice the sagitta of a circle through them with the curvature the
/// data show there (Menger curvature of neighbouring triples): how far a smooth curve through both may
/// honestly bulge from their chord.
fn chord_sagitta<const D: usize>(points: &[[f64; D]], closed: bool) -> Vec<f64> {
    let m = points.len();
    let menger = |a: &[f64; D], b: &[f64; D], c: &[f64; D]| {
        let (ab, bc, ca) = (dist(a, b), dist(b, c), dist(c, a));
        let (u, v) = (sub(b, a), sub(c, a));
        let area2 = (dot(&u, &u) * dot(&v, &v) - dot(&u, &v).powi(2))
            .max(0.0)
            .sqrt();
        if ab * bc * ca > 0.0 {
            2.0 * area2 / (ab * bc * ca)
        } else {
            0.0
        }
    };
    let curvature: Vec<f64> = (0..m)
        .map(|i| match (i, closed) {
            (0, false) | (_, false) if i == 0 || i == m - 1 => 0.0,
            _ => menger(&points[(i + m - 1) % m], &points[i], &points[(i + 1) % m]),
        })
        .collect();
    (0..m)
        .map(|i| {
            let j = (i + 1) % m;
            let k = curvature[i].max(curvature[j]);
            let c = dist(&points[i], &points[j]);
            2.0 * c * c * k / 8.0
        })
        .collect()
}

/// Makes `u` non-decreasing with the least squared change (pool adjacent violators). Closed curves
/// (`Some((start, period))`) are unwrapped into one increasing run first and wrapped back after.
fn make_monotone(u: &mut [f64], closed: Option<(f64, f64)>) {
    if let Some((_, period)) = closed {
        for i in 1..u.len() {
            while u[i] < u[i - 1] - 0.5 * period {
                u[i] += period;
            }
            while u[i] > u[i - 1] + 0.5 * period {
                u[i] -= period;
            }
        }
    }
    // (sum, count) of each pooled block.
    let mut blocks: Vec<(f64, usize)> = Vec::with_capacity(u.len());
    for &x in u.iter() {
        blocks.push((x, 1));
        while blocks.len() >= 2 {
            let (s1, c1) = blocks[blocks.len() - 1];
            let (s0, c0) = blocks[blocks.len() - 2];
            if s0 / c0 as f64 <= s1 / c1 as f64 {
                break;
            }
            blocks.pop();
            *blocks.last_mut().expect("two blocks") = (s0 + s1, c0 + c1);
        }
    }
    let mut i = 0;
    for (s, c) in blocks {
        let mean = s / c as f64;
        u[i..i + c].fill(mean);
        i += c;
    }
    if let Some((start, period)) = closed {
        for x in u.iter_mut() {
            *x = start + (*x - start).rem_euclid(period);
        }
    }
}

/// Control points minimising `Σ r_iᵀ M_i r_i`, `r_i = C(u_i) − Q_i`, with `M_i = I − (1 − α) t_i t_iᵀ`: mostly
/// the squared distance to each foot point's tangent line (tangent-distance minimisation, Wang, Pottmann & Liu
/// 2006). Near the solution this is a Gauss–Newton step on the geometric error and converges in a few passes,
/// where plain point distances (α = 1) crawl.
fn tangent_distance_fit<const D: usize>(
    knots: &Knots,
    points: &[[f64; D]],
    foot: &Footpoints<D>,
    closed: bool,
) -> Result<Vec<[f64; D]>> {
    // Small enough to keep the fast convergence of pure tangent distances, large enough to keep the system
    // positive definite where a control point's tangential position is barely constrained.
    const ALPHA: f64 = 3e-3;
    let n = knots.num_control_points();
    let p = knots.degree();
    let rows = Collocation::new(knots, &foot.params);
    let m = points.len();
    let weight = |i: usize| -> [[f64; D]; D] {
        let t = &foot.tangents[i];
        let pinned = !closed && (i == 0 || i == m - 1);
        let s = if pinned { 0.0 } else { 1.0 - ALPHA };
        std::array::from_fn(|a| {
            std::array::from_fn(|b| f64::from(u8::from(a == b)) - s * t[a] * t[b])
        })
    };
    let firsts = rows.distinct_firsts();
    let pattern = firsts.iter().flat_map(|&first| {
        (0..=p).flat_map(move |a| {
            (0..=p).flat_map(move |b| {
                let (ia, ib) = (knots.ctrl_index(first + a), knots.ctrl_index(first + b));
                (0..D).flat_map(move |k| (0..D).map(move |l| (ia * D + k, ib * D + l)))
            })
        })
    });
    let mut ata = Matrix::with_pattern(n * D, pattern);
    let mut rhs = vec![0.0; n * D];
    // Rows that share their first basis index add into the same dense block; flush it when that index changes
    // so the sparse matrix sees one update per block instead of one per data point.
    let bs = (p + 1) * D;
    let mut block = vec![0.0; bs * bs];
    let mut block_first = None;
    // Open curves keep their end control points on the end data points; their columns move to the right-hand
    // side and their rows become identities.
    let held = |c: usize| -> Option<&[f64; D]> {
        match c {
            _ if closed => None,
            0 => Some(&points[0]),
            _ if c == n - 1 => Some(&points[m - 1]),
            _ => None,
        }
    };
    let flush = |ata: &mut Matrix, rhs: &mut [f64], block: &mut [f64], first: usize| {
        for a in 0..=p {
            let ia = knots.ctrl_index(first + a);
            if held(ia).is_some() {
                continue;
            }
            for b in 0..=p {
                let ib = knots.ctrl_index(first + b);
                for k in 0..D {
                    for l in 0..D {
                        let g = block[(a * D + k) * bs + b * D + l];
                        match held(ib) {
                            Some(v) => rhs[ia * D + k] -= g * v[l],
                            None => ata.add(ia * D + k, ib * D + l, g),
                        }
                    }
                }
            }
        }
        block.fill(0.0);
    };
    for (i, (first, vals)) in rows.rows().enumerate() {
        if block_first != Some(first) {
            if let Some(f) = block_first {
                flush(&mut ata, &mut rhs, &mut block, f);
            }
            block_first = Some(first);
        }
        let w = weight(i);
        let wq: [f64; D] = std::array::from_fn(|k| dot(&w[k], &points[i]));
        for a in 0..=p {
            for b in 0..=p {
                let nab = vals[a] * vals[b];
                for k in 0..D {
                    let row = &mut block[(a * D + k) * bs + b * D..(a * D + k) * bs + b * D + D];
                    for (x, &wkl) in row.iter_mut().zip(&w[k]) {
                        *x += nab * wkl;
                    }
                }
            }
            let ia = knots.ctrl_index(first + a);
            for k in 0..D {
                rhs[ia * D + k] += vals[a] * wq[k];
            }
        }
    }
    if let Some(f) = block_first {
        flush(&mut ata, &mut rhs, &mut block, f);
    }
    for c in [0, n - 1] {
        if let Some(v) = held(c) {
            for k in 0..D {
                ata.add(c * D + k, c * D + k, 1.0);
                rhs[c * D + k] = v[k];
            }
        }
    }
    ata.factor()?;
    ata.solve(&mut rhs, 1);
    Ok(to_points(&rhs))
}

/// Knots with one more knot, in the span holding the largest error, at the squared-error-weighted median of the
/// parameters in that span; `None` if no span can be split (each side must keep a data point).
fn split_worst_span(knots: &Knots, u: &[f64], errors: &[f64]) -> Result<Option<Knots>> {
    let breaks = knots.breaks().to_vec();
    let nspan = breaks.len() - 1;
    let span_of = |t: f64| breaks.partition_point(|&b| b <= t).clamp(1, nspan) - 1;
    let mut worst = vec![0.0f64; nspan];
    for (&t, &e) in u.iter().zip(errors) {
        let s = span_of(t);
        worst[s] = worst[s].max(e);
    }
    let mut order: Vec<usize> = (0..nspan).collect();
    order.sort_by(|&a, &b| worst[b].total_cmp(&worst[a]));
    for s in order {
        let (lo, hi) = (breaks[s], breaks[s + 1]);
        let mut inside: Vec<(f64, f64)> = u
            .iter()
            .zip(errors)
            // The span's points as `worst` counts them: one on an end of the domain (a pinned end, or a foot
            // point slid onto it) belongs to the end span, else its error would pick a span no knot can split.
            .filter(|(&t, _)| span_of(t) == s)
            .map(|(&t, &e)| (t, e * e))
            .collect();
        // Both new spans keep at least two data points: spans with fewer let the curve swing freely between
        // the data.
        const MIN_SIDE: usize = 2;
        if inside.len() < 2 * MIN_SIDE {
            continue;
        }
        inside.sort_by(|a, b| a.0.total_cmp(&b.0));
        let total: f64 = inside.iter().map(|x| x.1).sum();
        let mut acc = 0.0;
        let mut k = 0;
        while k + 1 < inside.len() && acc + inside[k].1 < 0.5 * total {
            acc += inside[k].1;
            k += 1;
        }
        let k = k.clamp(MIN_SIDE, inside.len() - MIN_SIDE);
        let knot = 0.5 * (inside[k - 1].0 + inside[k].0);
        if knot <= lo || knot >= hi {
            continue;
        }
        let mut new_breaks = breaks.clone();
        new_breaks.insert(s + 1, knot);
        return Ok(Some(if knots.is_periodic() {
            Knots::periodic(&new_breaks, knots.degree())?
        } else {
            Knots::clamped_with_interior(&new_breaks[1..new_breaks.len() - 1], knots.degree())?
        }));
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn wavy(m: usize) -> Vec<[f64; 3]> {
        (0..m)
            .map(|i| {
                let t = i as f64 / (m - 1) as f64;
                [t, (5.0 * t).sin() * 0.3, (3.0 * t).cos() * 0.2]
            })
            .collect()
    }

    fn ring(m: usize) -> Vec<[f64; 3]> {
        (0..m)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / m as f64;
                let r = 1.0 + 0.05 * (3.0 * a).cos();
                [
                    0.16 * r * a.cos(),
                    0.11 * r * a.sin(),
                    0.01 * (2.0 * a).sin(),
                ]
            })
            .collect()
    }

    #[test]
    fn hodograph_matches_a3_2() {
        for closed in [false, true] {
            for p in 1..=5 {
                let pts = if closed { ring(20) } else { wavy(20) };
                let c =
                    least_squares(&pts, &LeastSquares::new(12).degree(p).closed(closed)).unwrap();
                let h = c.hodograph();
                for i in 0..50 {
                    let u = i as f64 / 50.0;
                    let span = c.knots().span(u);
                    let fast = c.eval2(&h, span, u);
                    let slow = c.derivatives(u, 2);
                    for k in 0..3 {
                        assert!(
                            dist(&fast[k], &slow[k]) < 1e-9 * (1.0 + crate::point::norm(&slow[k])),
                            "p={p} k={k}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn end_conditions_hold() {
        let pts = wavy(50);
        let d0 = [1.0, 1.5, 0.0];
        let d1 = [1.0, -1.0, 0.5];
        let c = least_squares(
            &pts,
            &LeastSquares::new(8).ends(
                EndCondition::PointAndTangent(d0),
                EndCondition::PointAndTangent(d1),
            ),
        )
        .unwrap();
        assert!(dist(&c.point(0.0), &pts[0]) < 1e-14);
        assert!(dist(&c.point(1.0), &pts[49]) < 1e-14);
        assert!(dist(&c.derivatives(0.0, 1)[1], &d0) < 1e-12);
        assert!(dist(&c.derivatives(1.0, 1)[1], &d1) < 1e-12);
    }

    #[test]
    fn bad_input_is_reported() {
        assert!(matches!(
            interpolate(
                &[[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [2.0, 0.0]],
                3,
                Parameterization::ChordLength
            ),
            Err(Error::DuplicatePoints { index: 0, next: 1 })
        ));
        assert!(matches!(
            interpolate(&[[0.0], [1.0]], 3, Parameterization::Uniform),
            Err(Error::TooFewPoints { .. })
        ));
        assert!(matches!(
            fit_tolerance(&wavy(10), &ToleranceFit::new(f64::NAN)),
            Err(Error::InvalidArgument(_))
        ));
        let mut pts = wavy(10);
        pts[3][1] = f64::INFINITY;
        assert!(matches!(
            least_squares(&pts, &LeastSquares::new(5)),
            Err(Error::NonFinite { index: 3, .. })
        ));
        assert!(matches!(
            fit_tolerance(&wavy(30), &ToleranceFit::new(1e-9).max_control_points(6)),
            Err(Error::ToleranceNotReached { .. })
        ));
    }

    #[test]
    fn closed_least_squares_with_one_control_point_per_point_interpolates() {
        let pts = ring(40);
        let lsq = least_squares(&pts, &LeastSquares::new(40).closed(true)).unwrap();
        let interp = interpolate_closed(&pts, 3, Parameterization::ChordLength).unwrap();
        for (a, b) in lsq.control_points().iter().zip(interp.control_points()) {
            assert!(dist(a, b) < 1e-12);
        }
        // With fewer control points it is a least-squares minimum: nudging a control point raises the error.
        let fit = least_squares(&pts, &LeastSquares::new(12).closed(true)).unwrap();
        let u = parameters(&pts, Parameterization::ChordLength, true).unwrap();
        let sse = |c: &Curve<3>| {
            pts.iter()
                .zip(&u)
                .map(|(q, &t)| dist(&c.point(t), q).powi(2))
                .sum::<f64>()
        };
        let base = sse(&fit);
        for i in [0, 5, 11] {
            let mut ctrl = fit.control_points().to_vec();
            ctrl[i][1] += 1e-4;
            let moved = Curve::new(fit.knots().clone(), ctrl).unwrap();
            assert!(sse(&moved) > base);
        }
    }

    #[test]
    fn closed_fit_meets_its_tolerance() {
        let pts = ring(2000);
        let fit = fit_tolerance(&pts, &ToleranceFit::new(1e-4).closed(true)).unwrap();
        assert!(fit.curve.is_closed());
        assert!(fit.max_error <= 1e-4);
        assert!(
            fit.control_points < 40,
            "{} control points",
            fit.control_points
        );
        for q in pts.iter().step_by(37) {
            assert!(fit.curve.closest_point(q).distance <= 1e-4);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn interpolation_passes_through_the_points(
            pts in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 6..40),
            p in 1usize..6,
            closed in any::<bool>(),
        ) {
            prop_assume!(pts.windows(2).all(|w| dist(&w[0], &w[1]) > 1e-3) && dist(&pts[0], &pts[pts.len() - 1]) > 1e-3);
            let c = if closed {
                interpolate_closed(&pts, p, Parameterization::Centripetal)
            } else {
                interpolate(&pts, p, Parameterization::Centripetal)
            };
            // Random zig-zags can make a collocation system singular for high degrees; that must be an error,
            // never a wrong answer.
            if let Ok(c) = c {
                let u = parameters(&pts, Parameterization::Centripetal, closed).unwrap();
                for (q, &t) in pts.iter().zip(&u) {
                    prop_assert!(dist(&c.point(t), q) < 1e-8, "miss {}", dist(&c.point(t), q));
                }
            }
        }

        #[test]
        fn least_squares_with_as_many_control_points_as_points_interpolates(
            pts in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 5..30),
        ) {
            prop_assume!(pts.windows(2).all(|w| dist(&w[0], &w[1]) > 1e-2));
            let m = pts.len();
            let u = parameters(&pts, Parameterization::ChordLength, false).unwrap();
            let interior: Vec<f64> = (1..m - 3).map(|j| u[j..j + 3].iter().sum::<f64>() / 3.0).collect();
            let knots = Knots::clamped_with_interior(&interior, 3).unwrap();
            let interp = interpolate_with(&pts, &u, knots.clone()).unwrap();
            let lsq = least_squares_with(&pts, &u, knots, EndCondition::Free, EndCondition::Free).unwrap();
            for (a, b) in interp.control_points().iter().zip(lsq.control_points()) {
                prop_assert!(dist(a, b) < 1e-7 * (1.0 + crate::point::norm(a)));
            }
        }

        #[test]
        fn error_bounded_fit_honours_its_tolerance(
            freqs in proptest::array::uniform3(0.5f64..4.0),
            phases in proptest::array::uniform3(0.0f64..6.0),
            tol in 1e-4f64..1e-2,
        ) {
            let pts: Vec<[f64; 3]> = (0..300)
                .map(|i| {
                    let t = i as f64 / 299.0;
                    std::array::from_fn(|k| if k == 0 { t } else { 0.2 * (freqs[k] * t * 3.0 + phases[k]).sin() })
                })
                .collect();
            let fit = fit_tolerance(&pts, &ToleranceFit::new(tol)).unwrap();
            prop_assert!(fit.max_error <= tol);
            for q in pts.iter().step_by(7) {
                prop_assert!(fit.curve.closest_point(q).distance <= tol * (1.0 + 1e-9));
            }
            // Nor does the curve wander off between the points: all of it stays near the data polyline.
            for i in 0..=600 {
                let c = fit.curve.point(i as f64 / 600.0);
                let d = pts.windows(2).map(|w| crate::curve::distance_to_segment(&c, &w[0], &w[1])).fold(f64::MAX, f64::min);
                prop_assert!(d <= 2.0 * tol, "curve point {} is {:e} from the data", i, d);
            }
        }
    }

    /// Arc length and curvature of a closed fit: a dense periodic interpolation of the unit circle.
    #[test]
    fn a_closed_fit_of_a_circle_has_its_length_and_curvature() {
        let pts: Vec<[f64; 2]> = (0..200)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 200.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let c = interpolate_closed(&pts, 3, Parameterization::ChordLength).unwrap();
        assert!((c.arc_length() - std::f64::consts::TAU).abs() < 1e-7);
        assert!((c.curvature(0.3) - 1.0).abs() < 1e-4);
    }

    /// No points is an error, never an index out of range.
    #[test]
    fn least_squares_of_nothing_is_an_error() {
        let knots = Knots::clamped_uniform(4, 3).unwrap();
        let none: [[f64; 2]; 0] = [];
        let r = least_squares_with(&none, &[], knots, EndCondition::Point, EndCondition::Free);
        assert!(
            matches!(r, Err(Error::TooFewPoints { got: 0, .. })),
            "{r:?}"
        );
    }
}
