//! Knot vectors, span search and the B-spline basis (The NURBS Book, A2.1–A2.3).

use crate::{Error, Result, MAX_DEGREE};

/// Room for the `p + 1` non-zero basis values of any supported degree.
pub(crate) const BASIS_LEN: usize = MAX_DEGREE + 1;

/// A validated knot vector with its degree.
///
/// Two layouts exist:
/// * **open** (clamped, uniform or user-given): `n + p + 1` knots for `n` control points; the curve lives on
///   `[t_p, t_n]`;
/// * **periodic** (closed curves): one period of break points `τ_0 < … < τ_n` (`τ_n = τ_0 + T`) extended by
///   `p` knots on each side so that `t_{i+n} = t_i + T`; `n` distinct control points, of which the first `p` are
///   repeated internally. Parameters outside the period wrap around.
#[derive(Clone, Debug, PartialEq)]
pub struct Knots {
    values: Vec<f64>,
    degree: usize,
    periodic: bool,
}

impl Knots {
    /// Validates a user-given open knot vector of `n + degree + 1` values.
    ///
    /// Knots must be finite and non-decreasing, no interior knot may repeat more than `degree` times (end knots
    /// up to `degree + 1`), and the domain `[t_p, t_n]` must not be empty.
    ///
    /// # Errors
    /// [`Error::Degree`] on a degree of 0 or above [`MAX_DEGREE`]; [`Error::NonFinite`] on a NaN or infinite knot;
    /// [`Error::Knots`] when the vector is too short, decreasing, repeats a knot too often or has an empty domain.
    ///
    /// ```
    /// use manikin_bspline::Knots;
    /// let k = Knots::new(vec![0., 0., 0., 0.5, 1., 1., 1.], 2)?;
    /// assert_eq!(k.num_control_points(), 4);
    /// assert_eq!(k.domain(), (0.0, 1.0));
    /// # Ok::<(), manikin_bspline::Error>(())
    /// ```
    pub fn new(values: Vec<f64>, degree: usize) -> Result<Self> {
        check_degree(degree)?;
        let k = Self {
            values,
            degree,
            periodic: false,
        };
        k.validate()?;
        Ok(k)
    }

    /// Clamped (open uniform) knots for `n_ctrl` control points: `p + 1` zeros, uniform interior knots, `p + 1`
    /// ones. The curve starts at its first control point and ends at its last.
    ///
    /// # Errors
    /// [`Error::Degree`] on a degree of 0 or above [`MAX_DEGREE`]; [`Error::ControlPointCount`] when `n_ctrl` is
    /// below `degree + 1`.
    pub fn clamped_uniform(n_ctrl: usize, degree: usize) -> Result<Self> {
        check_degree(degree)?;
        check_count(n_ctrl, degree + 1)?;
        let spans = n_ctrl - degree;
        let values = (0..n_ctrl + degree + 1)
            .map(|i| (i.saturating_sub(degree).min(spans)) as f64 / spans as f64)
            .collect();
        Self::new(values, degree)
    }

    /// Clamped knots with the given interior knots (strictly inside `(0, 1)`, non-decreasing), on the domain
    /// `[0, 1]`.
    ///
    /// # Errors
    /// As [`Knots::new`]: [`Error::Degree`], [`Error::NonFinite`], or [`Error::Knots`] when the interior knots
    /// decrease, leave `(0, 1)` or repeat more than `degree` times.
    pub fn clamped_with_interior(interior: &[f64], degree: usize) -> Result<Self> {
        check_degree(degree)?;
        let mut values = vec![0.0; degree + 1];
        values.extend_from_slice(interior);
        values.extend(std::iter::repeat_n(1.0, degree + 1));
        Self::new(values, degree)
    }

    /// Unclamped uniform knots `t_i = (i - p) / (n - p)` with the domain `[0, 1]`.
    ///
    /// # Errors
    /// [`Error::Degree`] on a degree of 0 or above [`MAX_DEGREE`]; [`Error::ControlPointCount`] when `n_ctrl` is
    /// below `degree + 1`.
    pub fn uniform(n_ctrl: usize, degree: usize) -> Result<Self> {
        check_degree(degree)?;
        check_count(n_ctrl, degree + 1)?;
        let spans = (n_ctrl - degree) as f64;
        let values = (0..n_ctrl + degree + 1)
            .map(|i| (i as f64 - degree as f64) / spans)
            .collect();
        Self::new(values, degree)
    }

    /// Periodic knots for `n_ctrl` distinct control points with uniform breaks on the period `[0, 1)`.
    ///
    /// # Errors
    /// [`Error::Degree`] on a degree of 0 or above [`MAX_DEGREE`]; [`Error::Knots`] when `n_ctrl` is below
    /// `degree + 1`.
    pub fn periodic_uniform(n_ctrl: usize, degree: usize) -> Result<Self> {
        let breaks: Vec<f64> = (0..=n_ctrl).map(|i| i as f64 / n_ctrl as f64).collect();
        Self::periodic(&breaks, degree)
    }

    /// Periodic knots from one period of break points `τ_0 ≤ … ≤ τ_n` (`n + 1` values, `τ_n > τ_0`): `n`
    /// distinct control points, period `T = τ_n − τ_0`. A break may repeat at most `degree` times.
    ///
    /// # Errors
    /// [`Error::Degree`] on a degree of 0 or above [`MAX_DEGREE`]; [`Error::NonFinite`] on a NaN or infinite
    /// break; [`Error::Knots`] on fewer than `degree + 2` breaks, a period that is not positive, decreasing breaks
    /// or a break repeated more than `degree` times.
    pub fn periodic(breaks: &[f64], degree: usize) -> Result<Self> {
        check_degree(degree)?;
        if breaks.len() < degree + 2 {
            return Err(Error::Knots(format!(
                "a periodic degree-{degree} curve needs at least {} breaks (got {})",
                degree + 2,
                breaks.len()
            )));
        }
        crate::error::check_finite_values("breaks", breaks)?;
        let n = breaks.len() - 1;
        let period = breaks[n] - breaks[0];
        if period.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::Knots("the period must be positive".into()));
        }
        let p = degree;
        let mut values = Vec::with_capacity(n + 2 * p + 1);
        values.extend((0..p).map(|i| breaks[n - p + i] - period));
        values.extend_from_slice(breaks);
        values.extend((1..=p).map(|j| breaks[j] + period));
        let k = Self {
            values,
            degree,
            periodic: true,
        };
        k.validate()?;
        Ok(k)
    }

    fn validate(&self) -> Result<()> {
        let p = self.degree;
        let t = &self.values;
        if t.len() < 2 * (p + 1) {
            return Err(Error::Knots(format!(
                "{} knots are too few for degree {p} (need at least {})",
                t.len(),
                2 * (p + 1)
            )));
        }
        crate::error::check_finite_values("knots", t)?;
        if let Some(i) = t.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::Knots(format!(
                "knot {} ({}) is below knot {i} ({})",
                i + 1,
                t[i + 1],
                t[i]
            )));
        }
        // Interior multiplicity above p would break the curve apart.
        let (lo, hi) = (p + 1, t.len() - p - 1);
        let mut i = 0;
        while i < t.len() {
            let mut j = i;
            while j + 1 < t.len() && t[j + 1] == t[i] {
                j += 1;
            }
            let mult = j - i + 1;
            let at_end = !self.periodic && (i < lo || j >= hi);
            let limit = if at_end { p + 1 } else { p };
            if mult > limit {
                return Err(Error::Knots(format!(
                    "knot {} repeats {mult} times (at most {limit})",
                    t[i]
                )));
            }
            i = j + 1;
        }
        let (a, b) = self.domain();
        if b <= a {
            return Err(Error::Knots(format!("the domain [{a}, {b}] is empty")));
        }
        Ok(())
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// Whether this is a periodic (closed) knot vector.
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }

    /// All knot values (for periodic knots, the extended vector).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Number of basis functions `len − p − 1` (for periodic knots, including the `p` wrapped ones).
    pub fn num_basis(&self) -> usize {
        self.values.len() - self.degree - 1
    }

    /// Number of distinct control points a curve on these knots takes.
    pub fn num_control_points(&self) -> usize {
        if self.periodic {
            self.num_basis() - self.degree
        } else {
            self.num_basis()
        }
    }

    /// The parameter domain `[t_p, t_n]` (for periodic knots, one period).
    pub fn domain(&self) -> (f64, f64) {
        (self.values[self.degree], self.values[self.num_basis()])
    }

    /// The period `T` of periodic knots, `None` for open ones.
    pub fn period(&self) -> Option<f64> {
        self.periodic.then(|| {
            let (a, b) = self.domain();
            b - a
        })
    }

    /// Maps `u` into the domain: wraps periodic parameters, clamps open ones.
    #[inline]
    pub fn wrap(&self, u: f64) -> f64 {
        let (a, b) = self.domain();
        if self.periodic {
            if (a..b).contains(&u) {
                u
            } else {
                let w = a + (u - a).rem_euclid(b - a);
                // rem_euclid can round up to the period itself.
                if w >= b {
                    a
                } else {
                    w
                }
            }
        } else {
            u.clamp(a, b)
        }
    }

    /// Index `k` of the knot span with `t_k ≤ u < t_{k+1}` (binary search, A2.1); `u` is wrapped or clamped into
    /// the domain first, and the domain's right end belongs to the last non-empty span.
    #[inline]
    pub fn span(&self, u: f64) -> usize {
        let u = self.wrap(u);
        let p = self.degree;
        let n = self.num_basis();
        let t = &self.values;
        if u >= t[n] {
            // Last non-empty span.
            let mut k = n - 1;
            while t[k] == t[k + 1] {
                k -= 1;
            }
            return k;
        }
        // First index in t[p+1..=n] with t > u, minus one.
        p + t[p + 1..=n].partition_point(|&x| x <= u)
    }

    /// Like [`Knots::span`], but first tries the span `hint` and its successors: O(1) for sorted parameters.
    #[inline]
    pub fn span_from(&self, u: f64, hint: usize) -> usize {
        let t = &self.values;
        let n = self.num_basis();
        if hint >= self.degree && hint < n {
            for k in hint..(hint + 4).min(n) {
                if u < t[k] {
                    break;
                }
                if u < t[k + 1] {
                    return k;
                }
            }
        }
        self.span(u)
    }

    /// The `p + 1` non-zero basis functions `N_{k−p..=k}(u)` on span `k` (A2.2), written to `out[..=p]`.
    #[inline]
    pub fn basis(&self, span: usize, u: f64, out: &mut [f64]) {
        let p = self.degree;
        match p {
            1 => out[..2].copy_from_slice(&self.basis_levels::<1, 2, false>(span, u)[0]),
            2 => out[..3].copy_from_slice(&self.basis_levels::<2, 3, false>(span, u)[0]),
            3 => out[..4].copy_from_slice(&self.basis_levels::<3, 4, false>(span, u)[0]),
            _ => out[..=p].copy_from_slice(
                &self.basis_levels::<MAX_DEGREE, BASIS_LEN, false>(span, u)[0][..=p],
            ),
        }
    }

    /// De Boor's triangle (A2.2) on span `k`: the non-zero basis functions of degree `p`, `p − 1` and `p − 2`
    /// (`[0]`, `[1]`, `[2]`; the lower degrees, kept only when `LOWER`, give a curve's derivatives). `P` is the
    /// degree known at compile time so the loops unroll, with `L = P + 1`; `P = MAX_DEGREE` reads the degree at
    /// run time.
    #[inline(always)]
    pub(crate) fn basis_levels<const P: usize, const L: usize, const LOWER: bool>(
        &self,
        span: usize,
        u: f64,
    ) -> [[f64; L]; 3] {
        let p = if P == MAX_DEGREE { self.degree } else { P };
        debug_assert_eq!(p, self.degree);
        let t = &self.values;
        let mut levels = [[0.0; L]; 3];
        let mut n = [0.0; L];
        let mut left = [0.0; L];
        let mut right = [0.0; L];
        n[0] = 1.0;
        for j in 1..=p {
            if LOWER && j + 1 == p {
                levels[2] = n;
            }
            if LOWER && j == p {
                levels[1] = n;
            }
            left[j] = u - t[span + 1 - j];
            right[j] = t[span + j] - u;
            let mut saved = 0.0;
            for r in 0..j {
                let temp = n[r] / (right[r + 1] + left[j - r]);
                n[r] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            n[j] = saved;
        }
        levels[0] = n;
        levels
    }

    /// Basis functions and their derivatives up to `nd` on span `k` (A2.3): `ders[d][j]` is the `d`-th derivative
    /// of `N_{k−p+j}` at `u`. Derivatives above the degree are zero.
    pub fn basis_derivatives(&self, span: usize, u: f64, nd: usize, ders: &mut [[f64; BASIS_LEN]]) {
        let p = self.degree;
        let t = &self.values;
        let mut ndu = [[0.0; BASIS_LEN]; BASIS_LEN];
        let mut left = [0.0; BASIS_LEN];
        let mut right = [0.0; BASIS_LEN];
        ndu[0][0] = 1.0;
        for j in 1..=p {
            left[j] = u - t[span + 1 - j];
            right[j] = t[span + j] - u;
            let mut saved = 0.0;
            for r in 0..j {
                ndu[j][r] = right[r + 1] + left[j - r];
                let temp = ndu[r][j - 1] / ndu[j][r];
                ndu[r][j] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            ndu[j][j] = saved;
        }
        for d in ders.iter_mut().take(nd + 1) {
            *d = [0.0; BASIS_LEN];
        }
        for j in 0..=p {
            ders[0][j] = ndu[j][p];
        }
        let mut a = [[0.0; BASIS_LEN]; 2];
        for r in 0..=p {
            let (mut s1, mut s2) = (0usize, 1usize);
            a[0][0] = 1.0;
            for k in 1..=nd.min(p) {
                let mut d = 0.0;
                let rk = r as isize - k as isize;
                let pk = p - k;
                if r >= k {
                    a[s2][0] = a[s1][0] / ndu[pk + 1][rk as usize];
                    d = a[s2][0] * ndu[rk as usize][pk];
                }
                let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
                let j2 = if (r as isize - 1) <= pk as isize {
                    k - 1
                } else {
                    p - r
                };
                for j in j1..=j2 {
                    let idx = (rk + j as isize) as usize;
                    a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][idx];
                    d += a[s2][j] * ndu[idx][pk];
                }
                if r <= pk {
                    a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                    d += a[s2][k] * ndu[r][pk];
                }
                ders[k][r] = d;
                std::mem::swap(&mut s1, &mut s2);
            }
        }
        let mut factor = p as f64;
        for k in 1..=nd.min(p) {
            for j in 0..=p {
                ders[k][j] *= factor;
            }
            factor *= (p - k) as f64;
        }
    }

    /// How often the value `u` appears in the knot vector.
    pub fn multiplicity(&self, u: f64) -> usize {
        self.values.iter().filter(|&&t| t == u).count()
    }

    /// The break points of one period (periodic knots) or the knots of the domain (open knots).
    pub fn breaks(&self) -> &[f64] {
        &self.values[self.degree..=self.num_basis()]
    }

    /// Index of the control point (within the distinct ones) that basis function `i` weighs.
    #[inline]
    pub(crate) fn ctrl_index(&self, i: usize) -> usize {
        if self.periodic {
            i % self.num_control_points()
        } else {
            i
        }
    }
}

pub(crate) fn check_degree(degree: usize) -> Result<()> {
    if degree == 0 || degree > MAX_DEGREE {
        return Err(Error::Degree {
            degree,
            max: MAX_DEGREE,
        });
    }
    Ok(())
}

fn check_count(n_ctrl: usize, need: usize) -> Result<()> {
    if n_ctrl < need {
        return Err(Error::ControlPointCount {
            expected: need,
            got: n_ctrl,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn rejects_bad_vectors() {
        assert!(matches!(
            Knots::new(vec![0., 0., 1., 0.5], 1),
            Err(Error::Knots(_))
        ));
        assert!(matches!(Knots::new(vec![0., 1.], 1), Err(Error::Knots(_))));
        assert!(matches!(
            Knots::new(vec![0., 0., 0.5, 0.5, 0.5, 1., 1.], 2),
            Err(Error::Knots(_))
        ));
        assert!(matches!(
            Knots::new(vec![0., 0., f64::NAN, 1., 1.], 1),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Knots::new(vec![0., 0., 0., 0.], 1),
            Err(Error::Knots(_))
        ));
        assert!(matches!(
            Knots::clamped_uniform(3, 0),
            Err(Error::Degree { .. })
        ));
        assert!(matches!(
            Knots::clamped_uniform(3, 3),
            Err(Error::ControlPointCount { .. })
        ));
    }

    #[test]
    fn spans_of_clamped_knots() {
        let k = Knots::new(vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.], 2).unwrap();
        assert_eq!(k.span(0.0), 2);
        assert_eq!(k.span(2.5), 4);
        assert_eq!(k.span(4.0), 7);
        assert_eq!(k.span(5.0), 7);
        assert_eq!(k.span_from(2.5, 3), 4);
        // NURBS Book Ex. 2.3: N_{2..4,2}(5/2) = 1/8, 6/8, 1/8.
        let mut n = [0.0; BASIS_LEN];
        k.basis(4, 2.5, &mut n);
        assert!(
            (n[0] - 0.125).abs() < 1e-15
                && (n[1] - 0.75).abs() < 1e-15
                && (n[2] - 0.125).abs() < 1e-15
        );
    }

    #[test]
    fn periodic_knots_wrap() {
        let k = Knots::periodic_uniform(5, 3).unwrap();
        assert_eq!(k.num_control_points(), 5);
        assert_eq!(k.num_basis(), 8);
        assert_eq!(k.domain(), (0.0, 1.0));
        assert!((k.wrap(1.25) - 0.25).abs() < 1e-15);
        assert!((k.wrap(-0.25) - 0.75).abs() < 1e-15);
        assert_eq!(k.ctrl_index(6), 1);
    }

    fn knots_strategy() -> impl Strategy<Value = Knots> {
        (1usize..6, proptest::collection::vec(0.01f64..1.0, 1..12)).prop_map(|(p, gaps)| {
            let mut interior = Vec::new();
            let mut acc = 0.0;
            let total: f64 = gaps.iter().sum::<f64>() + 0.5;
            for g in &gaps {
                acc += g;
                interior.push(acc / total);
            }
            Knots::clamped_with_interior(&interior, p).unwrap()
        })
    }

    proptest! {
        #[test]
        fn basis_is_a_partition_of_unity(k in knots_strategy(), u in 0.0f64..=1.0) {
            let span = k.span(u);
            let mut n = [0.0; BASIS_LEN];
            k.basis(span, u, &mut n);
            let p = k.degree();
            prop_assert!(n[..=p].iter().all(|&x| x >= -1e-15));
            prop_assert!((n[..=p].iter().sum::<f64>() - 1.0).abs() < 1e-12);
            // Derivatives of a partition of unity sum to zero, and A2.3's zeroth row equals A2.2.
            let mut d = [[0.0; BASIS_LEN]; 3];
            k.basis_derivatives(span, u, 2, &mut d);
            for j in 0..=p {
                prop_assert!((d[0][j] - n[j]).abs() < 1e-12);
            }
            prop_assert!(d[1][..=p].iter().sum::<f64>().abs() < 1e-8);
        }

        #[test]
        fn derivative_matches_difference_quotient(k in knots_strategy(), u in 0.05f64..0.95) {
            let p = k.degree();
            let span = k.span(u);
            let (t0, t1) = (k.values()[span], k.values()[span + 1]);
            let h = 1e-6 * (t1 - t0);
            prop_assume!(u - h > t0 && u + h < t1);
            let mut d = [[0.0; BASIS_LEN]; 2];
            k.basis_derivatives(span, u, 1, &mut d);
            let (mut a, mut b) = ([0.0; BASIS_LEN], [0.0; BASIS_LEN]);
            k.basis(span, u - h, &mut a);
            k.basis(span, u + h, &mut b);
            for j in 0..=p {
                let fd = (b[j] - a[j]) / (2.0 * h);
                prop_assert!((fd - d[1][j]).abs() < 1e-4 * (1.0 + d[1][j].abs()), "{} vs {}", fd, d[1][j]);
            }
        }
    }
}
