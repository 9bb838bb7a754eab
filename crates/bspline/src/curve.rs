//! B-spline curves of any degree in any dimension, open or closed.

use crate::knots::BASIS_LEN;
use crate::point::{add, axpy, dist, dot, is_positive_finite, lerp, norm, normalize, sub};
use crate::{Error, Knots, Result};

/// A non-rational B-spline curve `C(u) = Σ N_{i,p}(u) P_i` with points in `D` dimensions.
///
/// Closed curves use [periodic knots](Knots::periodic): they are C^{p−1} everywhere, the seam included, and
/// every parameter maps onto the curve (wrapping around the period).
///
/// ```
/// use manikin_bspline::{Curve, Knots};
/// let curve = Curve::new(Knots::clamped_uniform(4, 3)?, vec![[0., 0.], [1., 2.], [3., 2.], [4., 0.]])?;
/// assert_eq!(curve.point(0.0), [0., 0.]);
/// assert_eq!(curve.point(1.0), [4., 0.]);
/// let half = curve.point(0.5);
/// assert!((half[0] - 2.0).abs() < 1e-12 && (half[1] - 1.5).abs() < 1e-12);
/// # Ok::<(), manikin_bspline::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Curve<const D: usize> {
    knots: Knots,
    /// One control point per basis function (periodic curves repeat their first `p` points at the end).
    ctrl: Vec<[f64; D]>,
}

/// The foot point of a [closest-point projection](Curve::closest_point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection<const D: usize> {
    /// The curve parameter of the foot point.
    pub parameter: f64,
    /// The foot point on the curve.
    pub point: [f64; D],
    /// Distance from the query point to the foot point.
    pub distance: f64,
}

/// A polyline approximating a curve, from [`Curve::tessellate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline<const D: usize> {
    /// Curve parameters of the vertices, increasing.
    pub parameters: Vec<f64>,
    /// The vertices (on the curve). A closed curve's polyline does not repeat its first vertex.
    pub points: Vec<[f64; D]>,
}

impl<const D: usize> Curve<D> {
    /// A curve from knots and control points: `knots.num_control_points()` of them (for periodic knots, the
    /// distinct points only).
    ///
    /// # Errors
    /// [`Error::ControlPointCount`] when `ctrl.len()` is not `knots.num_control_points()`; [`Error::NonFinite`] on
    /// a NaN or infinite control point.
    pub fn new(knots: Knots, ctrl: Vec<[f64; D]>) -> Result<Self> {
        let expected = knots.num_control_points();
        if ctrl.len() != expected {
            return Err(Error::ControlPointCount {
                expected,
                got: ctrl.len(),
            });
        }
        crate::error::check_finite("control points", &ctrl)?;
        let mut ctrl = ctrl;
        if knots.is_periodic() {
            let p = knots.degree();
            ctrl.extend_from_within(..p);
        }
        Ok(Self { knots, ctrl })
    }

    /// The knot vector.
    pub fn knots(&self) -> &Knots {
        &self.knots
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.knots.degree()
    }

    /// Whether the curve is closed (periodic).
    pub fn is_closed(&self) -> bool {
        self.knots.is_periodic()
    }

    /// The distinct control points.
    pub fn control_points(&self) -> &[[f64; D]] {
        &self.ctrl[..self.knots.num_control_points()]
    }

    /// Number of distinct control points.
    pub fn num_control_points(&self) -> usize {
        self.knots.num_control_points()
    }

    /// The parameter domain (one period for closed curves).
    pub fn domain(&self) -> (f64, f64) {
        self.knots.domain()
    }

    /// The point at `u` (clamped to the domain, or wrapped for closed curves).
    #[inline]
    pub fn point(&self, u: f64) -> [f64; D] {
        let u = self.knots.wrap(u);
        self.point_on_span(self.knots.span(u), u)
    }

    #[inline]
    fn point_on_span(&self, span: usize, u: f64) -> [f64; D] {
        match self.degree() {
            1 => self.point_fixed::<1, 2>(span, u),
            2 => self.point_fixed::<2, 3>(span, u),
            3 => self.point_fixed::<3, 4>(span, u),
            _ => {
                let p = self.degree();
                let mut n = [0.0; BASIS_LEN];
                self.knots.basis(span, u, &mut n);
                let mut c = [0.0; D];
                for j in 0..=p {
                    axpy(&mut c, n[j], &self.ctrl[span - p + j]);
                }
                c
            }
        }
    }

    /// De Boor's basis with the degree known at compile time (`L = P + 1`), so the loops unroll.
    #[inline(always)]
    fn point_fixed<const P: usize, const L: usize>(&self, span: usize, u: f64) -> [f64; D] {
        let n = self.knots.basis_levels::<P, L, false>(span, u)[0];
        let base = &self.ctrl[span - P..=span];
        let mut c = [0.0; D];
        for j in 0..=P {
            axpy(&mut c, n[j], &base[j]);
        }
        c
    }

    /// Points at many parameters, in their order. Sorted parameters take an O(1) span walk instead of a search.
    pub fn points(&self, params: &[f64]) -> Vec<[f64; D]> {
        let mut out = vec![[0.0; D]; params.len()];
        self.points_into(params, &mut out);
        out
    }

    /// [`Curve::points`] into a caller's buffer of the same length.
    ///
    /// Large batches first convert every knot span to a polynomial (power basis), so a point then costs one
    /// span lookup and a Horner scheme instead of de Boor's divisions.
    ///
    /// # Panics
    /// If `out.len() != params.len()`.
    pub fn points_into(&self, params: &[f64], out: &mut [[f64; D]]) {
        assert_eq!(params.len(), out.len(), "one output point per parameter");
        let table = self.span_polynomials_for(params.len());
        self.points_with(params, out, table.as_ref());
    }

    /// The span polynomials when a batch of `count` points is large enough to repay building them.
    fn span_polynomials_for(&self, count: usize) -> Option<SpanPolynomials<D>> {
        let spans = self.knots.num_basis() - self.degree();
        (self.degree() <= 5 && count >= 8 * spans).then(|| self.span_polynomials())
    }

    fn points_with(
        &self,
        params: &[f64],
        out: &mut [[f64; D]],
        table: Option<&SpanPolynomials<D>>,
    ) {
        let mut span = self.degree();
        let Some(table) = table else {
            for (o, &u) in out.iter_mut().zip(params) {
                let u = self.knots.wrap(u);
                span = self.knots.span_from(u, span);
                *o = self.point_on_span(span, u);
            }
            return;
        };
        match table.order {
            2 => self.horner::<2>(table, params, out),
            3 => self.horner::<3>(table, params, out),
            4 => self.horner::<4>(table, params, out),
            5 => self.horner::<5>(table, params, out),
            _ => self.horner::<6>(table, params, out),
        }
    }

    #[inline(always)]
    fn horner<const L: usize>(
        &self,
        table: &SpanPolynomials<D>,
        params: &[f64],
        out: &mut [[f64; D]],
    ) {
        let p = self.degree();
        let t = self.knots.values();
        let mut span = p;
        for (o, &u) in out.iter_mut().zip(params) {
            let u = self.knots.wrap(u);
            span = self.knots.span_from(u, span);
            let i = span - p;
            let s = (u - t[span]) * table.inv_h[i];
            let c: &[[f64; D]; L] = table.coef[i * L..(i + 1) * L]
                .try_into()
                .expect("L coefficients a span");
            let mut acc = c[L - 1];
            for j in (0..L - 1).rev() {
                for k in 0..D {
                    acc[k] = acc[k] * s + c[j][k];
                }
            }
            *o = acc;
        }
    }

    /// Power-basis coefficients of every span `k`: `C(u) = Σ_j c_j s^j`, `s = (u − t_k) / (t_{k+1} − t_k)`,
    /// from the derivatives at the span's start (`c_j = C^{(j)}(t_k) h^j / j!`).
    fn span_polynomials(&self) -> SpanPolynomials<D> {
        let p = self.degree();
        let t = self.knots.values();
        let spans = self.knots.num_basis() - p;
        let mut coef = Vec::with_capacity(spans * (p + 1));
        let mut inv_h = Vec::with_capacity(spans);
        let mut ders = vec![[0.0; D]; p + 1];
        for span in p..p + spans {
            let h = t[span + 1] - t[span];
            if h > 0.0 {
                self.derivatives_on_span(span, t[span], &mut ders);
                let mut scale = 1.0;
                for (j, d) in ders.iter().enumerate() {
                    if j > 0 {
                        scale *= h / j as f64;
                    }
                    coef.push(crate::point::scale(d, scale));
                }
                inv_h.push(1.0 / h);
            } else {
                coef.extend(std::iter::repeat_n([0.0; D], p + 1));
                inv_h.push(0.0);
            }
        }
        SpanPolynomials {
            coef,
            inv_h,
            order: p + 1,
        }
    }

    /// [`Curve::points`] split over the rayon thread pool.
    #[cfg(feature = "rayon")]
    pub fn par_points(&self, params: &[f64]) -> Vec<[f64; D]> {
        let mut out = vec![[0.0; D]; params.len()];
        self.par_points_into(params, &mut out);
        out
    }

    /// [`Curve::points_into`] split over the rayon thread pool.
    ///
    /// # Panics
    /// If `out.len() != params.len()`.
    #[cfg(feature = "rayon")]
    pub fn par_points_into(&self, params: &[f64], out: &mut [[f64; D]]) {
        use rayon::prelude::*;
        assert_eq!(params.len(), out.len(), "one output point per parameter");
        const CHUNK: usize = 16 * 1024;
        let table = self.span_polynomials_for(params.len());
        out.par_chunks_mut(CHUNK)
            .zip(params.par_chunks(CHUNK))
            .for_each(|(o, u)| self.points_with(u, o, table.as_ref()));
    }

    /// `C(u), C'(u), …, C^{(order)}(u)` (A3.2).
    pub fn derivatives(&self, u: f64, order: usize) -> Vec<[f64; D]> {
        let u = self.knots.wrap(u);
        let span = self.knots.span(u);
        let mut out = vec![[0.0; D]; order + 1];
        self.derivatives_on_span(span, u, &mut out);
        out
    }

    pub(crate) fn derivatives_on_span(&self, span: usize, u: f64, out: &mut [[f64; D]]) {
        let p = self.degree();
        let nd = out.len() - 1;
        let mut ders = [[0.0; BASIS_LEN]; BASIS_LEN];
        let used = nd.min(p);
        self.knots
            .basis_derivatives(span, u, used, &mut ders[..=used]);
        for (k, o) in out.iter_mut().enumerate() {
            *o = [0.0; D];
            if k <= used {
                for j in 0..=p {
                    axpy(o, ders[k][j], &self.ctrl[span - p + j]);
                }
            }
        }
    }

    /// The unit tangent at `u` (zero where the derivative vanishes).
    pub fn tangent(&self, u: f64) -> [f64; D] {
        normalize(&self.derivatives(u, 1)[1])
    }

    /// The curvature `κ = sqrt(|C'|²|C''|² − (C'·C'')²) / |C'|³` at `u` (1/length units; 0 where `C' = 0`).
    pub fn curvature(&self, u: f64) -> f64 {
        let d = self.derivatives(u, 2);
        let (d1, d2) = (&d[1], &d[2]);
        let s = dot(d1, d1);
        if s <= 1e-300 {
            return 0.0;
        }
        let area2 = (s * dot(d2, d2) - dot(d1, d2).powi(2)).max(0.0);
        area2.sqrt() / (s * s.sqrt())
    }

    /// Inserts the knot `u` `times` times (Boehm, A5.1) without changing the curve's shape.
    ///
    /// Fails if `u` lies outside the domain or the multiplicity would exceed the degree.
    ///
    /// # Errors
    /// [`Error::NonFinite`] when `u` is NaN or infinite; [`Error::InvalidArgument`] when `u` is outside the domain
    /// or would repeat more than `degree` times.
    pub fn insert_knot(&self, u: f64, times: usize) -> Result<Self> {
        crate::error::check_finite_values("knot", &[u])?;
        let (a, b) = self.domain();
        if !(u > a && u < b || self.is_closed() && u == a) {
            return Err(Error::InvalidArgument(format!(
                "knot {u} is not inside the domain [{a}, {b}]"
            )));
        }
        let mut c = self.clone();
        for _ in 0..times {
            c = c.insert_once(u)?;
        }
        Ok(c)
    }

    /// Inserts every knot of `knots` once (refinement).
    ///
    /// # Errors
    /// As [`Curve::insert_knot`], at the first knot that fails.
    pub fn refine(&self, knots: &[f64]) -> Result<Self> {
        knots
            .iter()
            .try_fold(self.clone(), |c, &u| c.insert_knot(u, 1))
    }

    fn insert_once(&self, u: f64) -> Result<Self> {
        let p = self.degree();
        if self.knots.multiplicity(u) >= p {
            return Err(Error::InvalidArgument(format!(
                "knot {u} already has multiplicity {p}"
            )));
        }
        let t = self.knots.values();
        let k = self.knots.span(u);
        if !self.is_closed() {
            let mut ctrl = Vec::with_capacity(self.ctrl.len() + 1);
            ctrl.extend_from_slice(&self.ctrl[..=k - p]);
            for i in k - p + 1..=k {
                let alpha = (u - t[i]) / (t[i + p] - t[i]);
                ctrl.push(lerp(&self.ctrl[i - 1], &self.ctrl[i], alpha));
            }
            ctrl.extend_from_slice(&self.ctrl[k..]);
            let mut values = t.to_vec();
            values.insert(k + 1, u);
            return Self::new(Knots::new(values, p)?, ctrl);
        }
        // Closed curve: Boehm's formula on the cyclic index range, so both copies of the new knot
        // (u and u ± T in the extended vector) are accounted for and the result stays periodic.
        let n = self.num_control_points();
        let mut breaks = self.knots.breaks().to_vec();
        let pos = breaks.partition_point(|&x| x <= u);
        breaks.insert(pos, u);
        let knots = Knots::periodic(&breaks, p)?;
        let in_range = |i: usize| i + p > k && i <= k;
        let new_ctrl = (0..=n)
            .map(|j| {
                let i = if in_range(j) {
                    Some(j)
                } else if in_range(j + n + 1) {
                    Some(j + n + 1)
                } else {
                    None
                };
                match i {
                    Some(i) => {
                        let alpha = (u - t[i]) / (t[i + p] - t[i]);
                        lerp(&self.ctrl[(i - 1) % n], &self.ctrl[i % n], alpha)
                    }
                    None if j <= k - p => self.ctrl[j],
                    None => self.ctrl[(j - 1) % n],
                }
            })
            .collect();
        Self::new(knots, new_ctrl)
    }

    /// The curve's length over its whole domain.
    pub fn arc_length(&self) -> f64 {
        let (a, b) = self.domain();
        self.arc_length_between(a, b)
    }

    /// The length of the piece between parameters `a < b` (within the domain), by 8-point Gauss–Legendre
    /// quadrature on each knot span, accurate to ~1e-12 relative for smooth spans.
    pub fn arc_length_between(&self, a: f64, b: f64) -> f64 {
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        let mut cuts = vec![a];
        cuts.extend(
            self.knots
                .breaks()
                .iter()
                .copied()
                .filter(|&t| t > a && t < b),
        );
        cuts.push(b);
        let mut total = 0.0;
        let mut buf = [[0.0; D]; 2];
        for w in cuts.windows(2) {
            // Two halves per span keep high-curvature spans accurate.
            for h in 0..2 {
                let lo = w[0] + (w[1] - w[0]) * h as f64 / 2.0;
                let hi = w[0] + (w[1] - w[0]) * (h + 1) as f64 / 2.0;
                let (mid, half) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
                for (x, wt) in GAUSS8 {
                    let u = mid + half * x;
                    self.derivatives_on_span(self.knots.span(u), u, &mut buf);
                    total += wt * half * norm(&buf[1]);
                }
            }
        }
        total
    }

    /// The point of the curve closest to `q`: dense sampling on every knot span brackets the candidates, then a
    /// safeguarded Newton iteration on `C'(u)·(C(u) − q) = 0` polishes the best ones. Closed curves search across
    /// the seam.
    pub fn closest_point(&self, q: &[f64; D]) -> Projection<D> {
        let samples = self.sample_parameters(2 * self.degree() + 2);
        let dists: Vec<f64> = samples.iter().map(|&u| dist(&self.point(u), q)).collect();
        let m = samples.len();
        let closed = self.is_closed();
        // Candidate brackets around local minima of the sampled distance; polish the best few.
        let mut cands: Vec<usize> = (0..m)
            .filter(|&i| {
                let prev = if i > 0 {
                    Some(dists[i - 1])
                } else if closed {
                    Some(dists[m - 1])
                } else {
                    None
                };
                let next = if i + 1 < m {
                    Some(dists[i + 1])
                } else if closed {
                    Some(dists[0])
                } else {
                    None
                };
                prev.is_none_or(|d| dists[i] <= d) && next.is_none_or(|d| dists[i] <= d)
            })
            .collect();
        cands.sort_by(|&a, &b| dists[a].total_cmp(&dists[b]));
        cands.truncate(3);
        let (a, b) = self.domain();
        let period = b - a;
        let mut best = Projection {
            parameter: samples[cands[0]],
            point: self.point(samples[cands[0]]),
            distance: dists[cands[0]],
        };
        for &i in &cands {
            let lo = if i > 0 {
                samples[i - 1]
            } else if closed {
                samples[m - 1] - period
            } else {
                samples[0]
            };
            let hi = if i + 1 < m {
                samples[i + 1]
            } else if closed {
                samples[0] + period
            } else {
                samples[m - 1]
            };
            let proj = self.project_in_bracket(q, samples[i], lo, hi);
            if proj.distance < best.distance {
                best = proj;
            }
        }
        best
    }

    /// Parameters of `per_span` evenly spaced samples on every non-empty knot span (open curves also get the end).
    fn sample_parameters(&self, per_span: usize) -> Vec<f64> {
        let breaks = self.knots.breaks();
        let mut out = Vec::new();
        for w in breaks.windows(2).filter(|w| w[1] > w[0]) {
            out.extend((0..per_span).map(|s| w[0] + (w[1] - w[0]) * s as f64 / per_span as f64));
        }
        if !self.is_closed() {
            out.push(*breaks.last().expect("validated knots have breaks"));
        }
        out
    }

    /// Safeguarded Newton for the foot point in `[lo, hi]` starting at `u0` (the bracket may cross a closed seam).
    pub(crate) fn project_in_bracket(
        &self,
        q: &[f64; D],
        u0: f64,
        lo: f64,
        hi: f64,
    ) -> Projection<D> {
        let mut u = u0;
        let (mut lo, mut hi) = (lo, hi);
        let mut d = [[0.0; D]; 3];
        let eval = |u: f64, d: &mut [[f64; D]; 3]| {
            let w = self.knots.wrap(u);
            self.derivatives_on_span(self.knots.span(w), w, d);
        };
        eval(u, &mut d);
        let mut best = (dist(&d[0], q), u, d[0]);
        for _ in 0..40 {
            let r = sub(&d[0], q);
            let g = dot(&d[1], &r);
            let gp = dot(&d[2], &r) + dot(&d[1], &d[1]);
            // Keep the sign change of g bracketed for the bisection fallback.
            if g > 0.0 {
                hi = u;
            } else {
                lo = u;
            }
            let newton = if gp > 0.0 { u - g / gp } else { f64::NAN };
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let step = (next - u).abs();
            u = next;
            eval(u, &mut d);
            let du = dist(&d[0], q);
            if du < best.0 {
                best = (du, u, d[0]);
            }
            if step <= 1e-15 * (1.0 + u.abs()) || hi - lo <= 1e-15 * (1.0 + u.abs()) {
                break;
            }
        }
        Projection {
            parameter: self.knots.wrap(best.1),
            point: best.2,
            distance: best.0,
        }
    }

    /// A polyline whose chords stay within `tolerance` of the curve: each knot span is split recursively until the
    /// curve's midpoint and quarter points lie within `tolerance` of the chord.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when `tolerance` is not positive and finite.
    pub fn tessellate(&self, tolerance: f64) -> Result<Polyline<D>> {
        if !is_positive_finite(tolerance) {
            return Err(Error::InvalidArgument(format!(
                "tolerance must be positive and finite, got {tolerance}"
            )));
        }
        let breaks = self.knots.breaks();
        let mut params = vec![breaks[0]];
        for w in breaks.windows(2).filter(|w| w[1] > w[0]) {
            self.subdivide(w[0], w[1], tolerance, 0, &mut params);
        }
        if self.is_closed() {
            params.pop();
        }
        let points = self.points(&params);
        Ok(Polyline {
            parameters: params,
            points,
        })
    }

    fn subdivide(&self, a: f64, b: f64, tol: f64, depth: u32, out: &mut Vec<f64>) {
        let (pa, pb) = (self.point(a), self.point(b));
        let flat = [0.25, 0.5, 0.75].iter().all(|&s| {
            let u = a + (b - a) * s;
            distance_to_segment(&self.point(u), &pa, &pb) <= tol
        });
        if flat || depth >= 24 {
            out.push(b);
        } else {
            let m = 0.5 * (a + b);
            self.subdivide(a, m, tol, depth + 1, out);
            self.subdivide(m, b, tol, depth + 1, out);
        }
    }

    /// The same curve with control points mapped by `f` (e.g. a rigid transform).
    ///
    /// # Errors
    /// [`Error::NonFinite`] when `f` gives a NaN or infinite point.
    pub fn map_points(&self, f: impl Fn([f64; D]) -> [f64; D]) -> Result<Self> {
        Self::new(
            self.knots.clone(),
            self.control_points().iter().map(|&p| f(p)).collect(),
        )
    }
}

/// Distance from `q` to the segment `[a, b]`.
pub(crate) fn distance_to_segment<const D: usize>(q: &[f64; D], a: &[f64; D], b: &[f64; D]) -> f64 {
    let ab = sub(b, a);
    let len2 = dot(&ab, &ab);
    let t = if len2 > 0.0 {
        (dot(&sub(q, a), &ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(q, &add(a, &crate::point::scale(&ab, t)))
}

/// Gauss–Legendre nodes and weights on [−1, 1], 8 points.
const GAUSS8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// Every knot span of a curve as a polynomial in the span's local parameter (see [`Curve::points_into`]).
struct SpanPolynomials<const D: usize> {
    /// `order` coefficients per span, lowest power first.
    coef: Vec<[f64; D]>,
    /// `1 / (t_{k+1} − t_k)` per span (0 for empty spans, which are never evaluated).
    inv_h: Vec<f64>,
    order: usize,
}

/// Control points of `C'` and `C''` on the same knot spans, so that one pass of de Boor's triangle gives the
/// point and both derivatives (used where thousands of foot points are polished per fit).
pub(crate) struct Hodograph<const D: usize> {
    d1: Vec<[f64; D]>,
    d2: Vec<[f64; D]>,
}

impl<const D: usize> Curve<D> {
    pub(crate) fn hodograph(&self) -> Hodograph<D> {
        let p = self.degree();
        let t = self.knots.values();
        let diff = |pts: &[[f64; D]], q: usize, shift: usize| -> Vec<[f64; D]> {
            pts.windows(2)
                .enumerate()
                .map(|(i, w)| {
                    let h = t[i + q + shift] - t[i + shift];
                    if h > 0.0 {
                        crate::point::scale(&sub(&w[1], &w[0]), q as f64 / h)
                    } else {
                        [0.0; D]
                    }
                })
                .collect()
        };
        let d1 = diff(&self.ctrl, p, 1);
        let d2 = if p >= 2 {
            diff(&d1, p - 1, 2)
        } else {
            Vec::new()
        };
        Hodograph { d1, d2 }
    }

    /// `[C(u), C'(u), C''(u)]` on span `span` using precomputed derivative control points.
    #[inline]
    pub(crate) fn eval2(&self, h: &Hodograph<D>, span: usize, u: f64) -> [[f64; D]; 3] {
        match self.degree() {
            1 => self.eval2_fixed::<1, 2>(h, span, u),
            2 => self.eval2_fixed::<2, 3>(h, span, u),
            3 => self.eval2_fixed::<3, 4>(h, span, u),
            4 => self.eval2_fixed::<4, 5>(h, span, u),
            5 => self.eval2_fixed::<5, 6>(h, span, u),
            _ => self.eval2_fixed::<{ crate::MAX_DEGREE }, BASIS_LEN>(h, span, u),
        }
    }

    /// [`Curve::eval2`] for degree `P` known at compile time (the loops unroll, arrays have `L = P + 1`
    /// entries); `P = MAX_DEGREE` stands for any degree above 5 and reads the actual degree at run time.
    #[inline(always)]
    fn eval2_fixed<const P: usize, const L: usize>(
        &self,
        h: &Hodograph<D>,
        span: usize,
        u: f64,
    ) -> [[f64; D]; 3] {
        let p = if P == crate::MAX_DEGREE {
            self.degree()
        } else {
            P
        };
        // C' is a degree p−1 spline on the derivative control points, C'' one of degree p−2.
        let [n, n1, n2] = self.knots.basis_levels::<P, L, true>(span, u);
        let mut out = [[0.0; D]; 3];
        for j in 0..=p {
            axpy(&mut out[0], n[j], &self.ctrl[span - p + j]);
        }
        for r in 0..p {
            axpy(&mut out[1], n1[r], &h.d1[span - p + r]);
        }
        if p >= 2 {
            for r in 0..p - 1 {
                axpy(&mut out[2], n2[r], &h.d2[span - p + r]);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn circle_like(n: usize) -> Curve<3> {
        let ctrl = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [a.cos(), a.sin(), 0.1 * (3.0 * a).sin()]
            })
            .collect();
        Curve::new(Knots::periodic_uniform(n, 3).unwrap(), ctrl).unwrap()
    }

    #[test]
    fn rejects_wrong_control_point_count() {
        let k = Knots::clamped_uniform(5, 3).unwrap();
        assert!(matches!(
            Curve::<2>::new(k.clone(), vec![[0.0; 2]; 4]),
            Err(Error::ControlPointCount { .. })
        ));
        assert!(matches!(
            Curve::<2>::new(k, vec![[f64::NAN; 2]; 5]),
            Err(Error::NonFinite { .. })
        ));
    }

    #[test]
    fn closed_curve_is_c2_across_the_seam() {
        let c = circle_like(9);
        let (a, b) = c.domain();
        let e = 1e-9;
        let left = c.derivatives(b - e, 2);
        let right = c.derivatives(a + e, 2);
        for k in 0..3 {
            assert!(
                dist(&left[k], &right[k]) < 1e-5 * (1.0 + norm(&left[k])),
                "derivative {k} jumps at the seam"
            );
        }
        assert!(dist(&c.point(a), &c.point(b)) < 1e-14);
    }

    #[test]
    fn arc_length_of_a_line() {
        let line = Curve::new(
            Knots::clamped_uniform(4, 3).unwrap(),
            vec![[0., 0.], [1., 0.], [2., 0.], [3., 0.]],
        )
        .unwrap();
        assert!((line.arc_length() - 3.0).abs() < 1e-12);
    }

    #[test]
    fn closest_point_on_a_closed_curve_near_the_seam() {
        let c = circle_like(12);
        let target = c.point(0.999);
        let q = [target[0] * 1.05, target[1] * 1.05, target[2]];
        let proj = c.closest_point(&q);
        let brute = (0..200_000)
            .map(|i| dist(&c.point(i as f64 / 200_000.0), &q))
            .fold(f64::MAX, f64::min);
        assert!(proj.distance <= brute + 1e-12);
    }

    #[test]
    fn tessellation_respects_the_chordal_tolerance() {
        let c = circle_like(10);
        let poly = c.tessellate(1e-4).unwrap();
        let n = poly.points.len();
        for i in 0..n {
            let (ua, ub) = (
                poly.parameters[i],
                if i + 1 < n {
                    poly.parameters[i + 1]
                } else {
                    1.0
                },
            );
            for s in 1..10 {
                let q = c.point(ua + (ub - ua) * s as f64 / 10.0);
                let d = distance_to_segment(&q, &poly.points[i], &poly.points[(i + 1) % n]);
                assert!(d <= 1.5e-4, "chord deviation {d}");
            }
        }
        assert!(c.tessellate(0.0).is_err());
    }

    fn open_curve() -> impl Strategy<Value = Curve<3>> {
        (1usize..5, 0usize..6).prop_flat_map(|(p, extra)| {
            let n = p + 1 + extra;
            proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), n).prop_map(
                move |ctrl| Curve::new(Knots::clamped_uniform(n, p).unwrap(), ctrl).unwrap(),
            )
        })
    }

    fn closed_curve() -> impl Strategy<Value = Curve<3>> {
        (1usize..5, 0usize..6).prop_flat_map(|(p, extra)| {
            let n = p + 1 + extra;
            proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), n).prop_map(
                move |ctrl| Curve::new(Knots::periodic_uniform(n, p).unwrap(), ctrl).unwrap(),
            )
        })
    }

    proptest! {
        #[test]
        fn knot_insertion_keeps_the_curve(c in open_curve(), u in 0.01f64..0.99, probe in 0.0f64..=1.0) {
            prop_assume!(c.knots().multiplicity(u) == 0);
            let r = c.insert_knot(u, 1).unwrap();
            prop_assert_eq!(r.num_control_points(), c.num_control_points() + 1);
            prop_assert!(dist(&r.point(probe), &c.point(probe)) < 1e-12);
        }

        #[test]
        fn knot_insertion_keeps_a_closed_curve(c in closed_curve(), u in 0.0f64..1.0, probe in -0.5f64..1.5) {
            prop_assume!(c.knots().multiplicity(u) == 0);
            let r = c.insert_knot(u, 1).unwrap();
            prop_assert!(r.is_closed());
            prop_assert!(dist(&r.point(probe), &c.point(probe)) < 1e-12);
        }

        #[test]
        fn closed_curves_are_smooth_across_the_seam(c in closed_curve()) {
            let (a, b) = c.domain();
            let e = 1e-7;
            let p = c.degree();
            // C^{p−1}: all derivatives below the degree agree on both sides of the seam (up to O(e) drift).
            let left = c.derivatives(b - e, p - 1);
            let right = c.derivatives(a + e, p - 1);
            for k in 0..p {
                prop_assert!(dist(&left[k], &right[k]) < 1e-3 * (1.0 + norm(&left[k])), "derivative {} jumps", k);
            }
            prop_assert!(dist(&c.point(a), &c.point(b)) < 1e-13);
        }

        #[test]
        fn batch_evaluation_equals_single(
            c in prop_oneof![open_curve(), closed_curve()],
            us in proptest::collection::vec(-0.2f64..=1.2, 1..300),
        ) {
            // Small batches run de Boor per point, large ones the span polynomials (Horner): both must agree
            // with single-point evaluation up to rounding, in any parameter order.
            let batch = c.points(&us);
            let mut sorted = us.clone();
            sorted.sort_by(f64::total_cmp);
            let batch_sorted = c.points(&sorted);
            for (p, &u) in batch.iter().zip(&us).chain(batch_sorted.iter().zip(&sorted)) {
                prop_assert!(dist(p, &c.point(u)) < 1e-13);
            }
        }

        #[test]
        fn derivative_matches_difference_quotient(c in open_curve(), u in 0.05f64..0.95) {
            let h = 1e-6;
            // A degree-1 curve has a kink at every knot, where the central difference averages two slopes;
            // higher degrees are C¹ there and need no exclusion.
            prop_assume!(c.degree() > 1 || c.knots().values().iter().all(|&k| (k - u).abs() > 2.0 * h));
            let d = c.derivatives(u, 1);
            let fd = crate::point::scale(&sub(&c.point(u + h), &c.point(u - h)), 0.5 / h);
            // Knots may sit inside [u-h, u+h] where C'' jumps; the tolerance allows for that.
            prop_assert!(dist(&fd, &d[1]) < 1e-3 * (1.0 + norm(&d[1])));
        }
    }
}
