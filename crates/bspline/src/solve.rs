//! A profile (skyline) LU factorisation without pivoting, for the sparse systems of B-spline fitting.
//!
//! B-spline collocation matrices are banded and totally positive, and least-squares normal matrices are banded
//! and symmetric positive definite; both factor stably without pivoting (de Boor, *A Practical Guide to Splines*,
//! ch. XIII). Periodic systems are banded with filled corners; the profile layout keeps their fill inside the
//! envelope (dense last rows and columns). Open curves give plain band matrices, which get a tighter layout
//! ([`Banded`]); [`Matrix`] picks the layout from the envelope.

use crate::{Error, Result};

/// A sparse square matrix in the cheaper of the two layouts for its envelope.
pub(crate) enum Matrix {
    Banded(Banded),
    Profile(Profile),
}

impl Matrix {
    /// An all-zero matrix whose envelope covers every `(i, j)` in `pattern`; the diagonal is always included.
    pub(crate) fn with_pattern(n: usize, pattern: impl Iterator<Item = (usize, usize)>) -> Self {
        let mut row_start: Vec<usize> = (0..n).collect();
        let mut col_start: Vec<usize> = (0..n).collect();
        for (i, j) in pattern {
            widen(&mut row_start, &mut col_start, i, j);
        }
        Self::with_bounds(row_start, col_start)
    }

    /// An all-zero matrix with the envelope bounds of [`Profile::with_bounds`]; a band layout when the envelope's
    /// widest row and column fit a band no larger than the profile.
    pub(crate) fn with_bounds(row_start: Vec<usize>, col_start: Vec<usize>) -> Self {
        let kl = row_start
            .iter()
            .enumerate()
            .map(|(i, &r)| i - r)
            .max()
            .unwrap_or(0);
        let ku = col_start
            .iter()
            .enumerate()
            .map(|(j, &c)| j - c)
            .max()
            .unwrap_or(0);
        let n = row_start.len();
        let profile_len: usize = (0..n)
            .map(|i| 2 * i + 1 - row_start[i] - col_start[i])
            .sum();
        if n * (kl + ku + 1) <= 2 * profile_len {
            Self::Banded(Banded::new(n, kl, ku))
        } else {
            Self::Profile(Profile::with_bounds(row_start, col_start))
        }
    }

    /// `A[i][j] += v` inside the envelope.
    #[inline]
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        match self {
            Self::Banded(m) => m.add(i, j, v),
            Self::Profile(m) => m.add(i, j, v),
        }
    }

    /// LU factorisation in place, without pivoting.
    pub(crate) fn factor(&mut self) -> Result<()> {
        match self {
            Self::Banded(m) => m.factor(),
            Self::Profile(m) => m.factor(),
        }
    }

    /// Solves `A X = B` in place after [`Matrix::factor`] (`b`: `n` rows of `w` values).
    pub(crate) fn solve(&self, b: &mut [f64], w: usize) {
        match self {
            Self::Banded(m) => m.solve(b, w),
            Self::Profile(m) => m.solve(b, w),
        }
    }
}

/// A band matrix with `kl` sub- and `ku` super-diagonals, stored row by row (`kl + ku + 1` values a row).
pub(crate) struct Banded {
    n: usize,
    kl: usize,
    ku: usize,
    a: Vec<f64>,
}

impl Banded {
    fn new(n: usize, kl: usize, ku: usize) -> Self {
        Self {
            n,
            kl,
            ku,
            a: vec![0.0; n * (kl + ku + 1)],
        }
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        i * (self.kl + self.ku + 1) + j + self.kl - i
    }

    #[inline]
    fn add(&mut self, i: usize, j: usize, v: f64) {
        let k = self.idx(i, j);
        self.a[k] += v;
    }

    fn factor(&mut self) -> Result<()> {
        // Fitting matrices have their largest entries on the diagonal (or near it): its scale sets the threshold.
        let scale = (0..self.n).fold(0.0f64, |m, i| m.max(self.a[self.idx(i, i)].abs()));
        let tiny = scale * 1e-13;
        let width = self.kl + self.ku + 1;
        for k in 0..self.n {
            let pivot = self.a[self.idx(k, k)];
            // Also catches a NaN pivot.
            if pivot.abs().partial_cmp(&tiny) != Some(std::cmp::Ordering::Greater) {
                return Err(Error::Singular(k));
            }
            let jend = (k + self.ku).min(self.n - 1);
            for i in k + 1..=(k + self.kl).min(self.n - 1) {
                let ik = self.idx(i, k);
                let l = self.a[ik] / pivot;
                self.a[ik] = l;
                if l != 0.0 {
                    // Row k's entries k+1..=jend sit contiguously, and so do row i's at the same columns.
                    let (s0, s1) = (self.idx(k, k + 1), self.idx(k, jend));
                    let dst_start = (k + 1) + self.kl - i;
                    let (top, bottom) = self.a.split_at_mut(i * width);
                    let src = &top[s0..=s1];
                    let dst = &mut bottom[dst_start..dst_start + src.len()];
                    for (d, &s) in dst.iter_mut().zip(src) {
                        *d -= l * s;
                    }
                }
            }
        }
        Ok(())
    }

    fn solve(&self, b: &mut [f64], w: usize) {
        match w {
            1 => self.solve_fixed::<1>(b, 1),
            2 => self.solve_fixed::<2>(b, 2),
            3 => self.solve_fixed::<3>(b, 3),
            _ => self.solve_fixed::<0>(b, w),
        }
    }

    /// Forward and back substitution; `W > 0` fixes the row width at compile time (0: use `w`).
    #[inline(always)]
    fn solve_fixed<const W: usize>(&self, b: &mut [f64], w: usize) {
        let w = if W > 0 { W } else { w };
        let n = self.n;
        let width = self.kl + self.ku + 1;
        for i in 0..n {
            let (done, rest) = b.split_at_mut(i * w);
            let bi = &mut rest[..w];
            let k0 = i.saturating_sub(self.kl);
            let lrow = &self.a[i * width + k0 + self.kl - i..i * width + self.kl];
            for (k, &lik) in (k0..i).zip(lrow) {
                for (y, &x) in bi.iter_mut().zip(&done[k * w..(k + 1) * w]) {
                    *y -= lik * x;
                }
            }
        }
        for i in (0..n).rev() {
            let (head, tail) = b.split_at_mut((i + 1) * w);
            let bi = &mut head[i * w..];
            let jend = (i + self.ku + 1).min(n);
            let urow = &self.a[i * width + self.kl + 1..i * width + self.kl + 1 + (jend - i - 1)];
            for (j, &uij) in urow.iter().enumerate() {
                for (y, &x) in bi.iter_mut().zip(&tail[j * w..(j + 1) * w]) {
                    *y -= uij * x;
                }
            }
            let inv = 1.0 / self.a[i * width + self.kl];
            for y in bi.iter_mut() {
                *y *= inv;
            }
        }
    }
}

/// An `n × n` matrix stored inside its envelope: row `i` of the strict lower part from column `row_start[i]`,
/// column `j` of the upper part (with the diagonal) from row `col_start[j]`.
pub(crate) struct Profile {
    n: usize,
    row_start: Vec<usize>,
    col_start: Vec<usize>,
    l_off: Vec<usize>,
    u_off: Vec<usize>,
    l: Vec<f64>,
    u: Vec<f64>,
}

impl Profile {
    /// An all-zero matrix with row `i`'s lower part starting at column `row_start[i]` and column `j`'s upper part
    /// at row `col_start[j]` (each at most its own index).
    pub(crate) fn with_bounds(row_start: Vec<usize>, col_start: Vec<usize>) -> Self {
        let n = row_start.len();
        let mut l_off = Vec::with_capacity(n + 1);
        let mut u_off = Vec::with_capacity(n + 1);
        let (mut lo, mut uo) = (0, 0);
        for i in 0..n {
            l_off.push(lo);
            lo += i - row_start[i];
            u_off.push(uo);
            uo += i - col_start[i] + 1;
        }
        l_off.push(lo);
        u_off.push(uo);
        Self {
            n,
            row_start,
            col_start,
            l_off,
            u_off,
            l: vec![0.0; lo],
            u: vec![0.0; uo],
        }
    }

    /// `A[i][j] += v`; `(i, j)` must lie in the envelope.
    #[inline]
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        if j < i {
            self.l[self.l_off[i] + j - self.row_start[i]] += v;
        } else {
            self.u[self.u_off[j] + i - self.col_start[j]] += v;
        }
    }

    /// Doolittle LU in place (unit lower `L`). Fails on a pivot that is zero relative to the matrix scale.
    pub(crate) fn factor(&mut self) -> Result<()> {
        let scale = self
            .u
            .iter()
            .chain(&self.l)
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let tiny = scale * 1e-13;
        for j in 0..self.n {
            // Row j of L: L[j][i] = (A[j][i] − Σ_k L[j][k] U[k][i]) / U[i][i].
            let rj = self.row_start[j];
            for i in rj..j {
                let ci = self.col_start[i];
                let k0 = rj.max(ci);
                let lrow = &self.l[self.l_off[j] + k0 - rj..self.l_off[j] + i - rj];
                let ucol = &self.u[self.u_off[i] + k0 - ci..self.u_off[i + 1]];
                let s: f64 = lrow.iter().zip(ucol).map(|(a, b)| a * b).sum();
                let diag = ucol[i - k0];
                let idx = self.l_off[j] + i - rj;
                self.l[idx] = (self.l[idx] - s) / diag;
            }
            // Column j of U: U[i][j] = A[i][j] − Σ_k L[i][k] U[k][j].
            let cj = self.col_start[j];
            for i in cj..=j {
                let ri = self.row_start[i];
                let k0 = ri.max(cj);
                let lrow = &self.l[self.l_off[i] + k0 - ri..self.l_off[i + 1]];
                let ucol = &self.u[self.u_off[j] + k0 - cj..self.u_off[j] + i - cj];
                let s: f64 = lrow.iter().zip(ucol).map(|(a, b)| a * b).sum();
                self.u[self.u_off[j] + i - cj] -= s;
            }
            let d = self.u[self.u_off[j] + j - cj];
            if d.abs().partial_cmp(&tiny) != Some(std::cmp::Ordering::Greater) {
                return Err(Error::Singular(j));
            }
        }
        Ok(())
    }

    /// Solves `A X = B` after [`Profile::factor`]; `b` holds `n` rows of `w` values and is overwritten by `X`.
    pub(crate) fn solve(&self, b: &mut [f64], w: usize) {
        debug_assert_eq!(b.len(), self.n * w);
        for i in 0..self.n {
            let ri = self.row_start[i];
            let (done, rest) = b.split_at_mut(i * w);
            let bi = &mut rest[..w];
            for (k, &lik) in (ri..i).zip(&self.l[self.l_off[i]..self.l_off[i + 1]]) {
                for (y, &x) in bi.iter_mut().zip(&done[k * w..(k + 1) * w]) {
                    *y -= lik * x;
                }
            }
        }
        for j in (0..self.n).rev() {
            let cj = self.col_start[j];
            let ucol = &self.u[self.u_off[j]..self.u_off[j + 1]];
            let inv = 1.0 / ucol[j - cj];
            let (head, tail) = b.split_at_mut(j * w);
            let xj = &mut tail[..w];
            for x in xj.iter_mut() {
                *x *= inv;
            }
            for i in cj..j {
                let uij = ucol[i - cj];
                for (y, &x) in head[i * w..(i + 1) * w].iter_mut().zip(xj.iter()) {
                    *y -= uij * x;
                }
            }
        }
    }
}

/// Widens envelope bounds so that they cover the entry `(i, j)`.
#[inline]
pub(crate) fn widen(row_start: &mut [usize], col_start: &mut [usize], i: usize, j: usize) {
    if j < i {
        row_start[i] = row_start[i].min(j);
    } else {
        col_start[j] = col_start[j].min(i);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn banded_and_profile_layouts_agree() {
        let n: usize = 40;
        let entries: Vec<(usize, usize, f64)> = (0..n)
            .flat_map(|i| {
                (i.saturating_sub(2)..(i + 4).min(n)).map(move |j| {
                    (
                        i,
                        j,
                        if i == j {
                            6.0
                        } else {
                            1.0 / (1 + i + j) as f64
                        },
                    )
                })
            })
            .collect();
        let mut banded = Matrix::with_pattern(n, entries.iter().map(|&(i, j, _)| (i, j)));
        assert!(matches!(banded, Matrix::Banded(_)));
        let mut rs: Vec<usize> = (0..n).collect();
        let mut cs = rs.clone();
        for &(i, j, _) in &entries {
            widen(&mut rs, &mut cs, i, j);
        }
        let mut profile = Matrix::Profile(Profile::with_bounds(rs, cs));
        for m in [&mut banded, &mut profile] {
            for &(i, j, v) in &entries {
                m.add(i, j, v);
            }
            m.factor().unwrap();
        }
        let rhs: Vec<f64> = (0..2 * n).map(|k| (k as f64).cos()).collect();
        let (mut x1, mut x2) = (rhs.clone(), rhs.clone());
        banded.solve(&mut x1, 2);
        profile.solve(&mut x2, 2);
        for (a, b) in x1.iter().zip(&x2) {
            assert!((a - b).abs() < 1e-14);
        }
        // And x solves the system.
        for i in 0..n {
            for c in 0..2 {
                let ax: f64 = entries
                    .iter()
                    .filter(|e| e.0 == i)
                    .map(|e| e.2 * x1[e.1 * 2 + c])
                    .sum();
                assert!((ax - rhs[i * 2 + c]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn solves_a_cyclic_tridiagonal_system() {
        let n = 7;
        let entries: Vec<(usize, usize, f64)> = (0..n)
            .flat_map(|i| {
                [
                    (i, (i + n - 1) % n, 1.0),
                    (i, i, 4.0),
                    (i, (i + 1) % n, 1.0),
                ]
            })
            .collect();
        let mut m = Matrix::with_pattern(n, entries.iter().map(|&(i, j, _)| (i, j)));
        assert!(
            matches!(m, Matrix::Profile(_)),
            "a cyclic matrix takes the profile layout"
        );
        for &(i, j, v) in &entries {
            m.add(i, j, v);
        }
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| {
                entries
                    .iter()
                    .filter(|e| e.0 == i)
                    .map(|e| e.2 * x_true[e.1])
                    .sum()
            })
            .collect();
        m.factor().unwrap();
        m.solve(&mut b, 1);
        for i in 0..n {
            assert!((b[i] - x_true[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn reports_a_singular_system() {
        let mut m = Matrix::with_pattern(2, [(0, 1), (1, 0)].into_iter());
        m.add(0, 0, 1.0);
        m.add(0, 1, 2.0);
        m.add(1, 0, 2.0);
        m.add(1, 1, 4.0);
        assert_eq!(m.factor(), Err(Error::Singular(1)));
    }
}
