//! A profile (skyline) LU factorisation without pivoting, for the sparse systems of B-spline fitting.
//!
//! B-spline collocation matrices are banded and totally positive, and least-squares normal matrices are banded
//! and symmetric positive definite; both factor stably without pivoting (de Boor, *A Practical Guide to Splines*,
//! ch. XIII). Periodic systems are banded with filled corners; the profile layout keeps their fill inside the
//! envelope (dense last rows and columns), so one solver serves open and closed curves in O(n·band).

use crate::{Error, Result};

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
    /// An all-zero matrix whose envelope covers every `(i, j)` in `pattern`; the diagonal is always included.
    pub(crate) fn with_pattern(n: usize, pattern: impl Iterator<Item = (usize, usize)>) -> Self {
        let mut row_start: Vec<usize> = (0..n).collect();
        let mut col_start: Vec<usize> = (0..n).collect();
        for (i, j) in pattern {
            if j < i {
                row_start[i] = row_start[i].min(j);
            } else {
                col_start[j] = col_start[j].min(i);
            }
        }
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
        Self { n, row_start, col_start, l_off, u_off, l: vec![0.0; lo], u: vec![0.0; uo] }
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
        let scale = self.u.iter().chain(&self.l).fold(0.0f64, |m, v| m.max(v.abs()));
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
            if !(d.abs() > tiny) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_cyclic_tridiagonal_system() {
        let n = 7;
        let entries: Vec<(usize, usize, f64)> = (0..n)
            .flat_map(|i| [(i, (i + n - 1) % n, 1.0), (i, i, 4.0), (i, (i + 1) % n, 1.0)])
            .collect();
        let mut m = Profile::with_pattern(n, entries.iter().map(|&(i, j, _)| (i, j)));
        for &(i, j, v) in &entries {
            m.add(i, j, v);
        }
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| entries.iter().filter(|e| e.0 == i).map(|e| e.2 * x_true[e.1]).sum())
            .collect();
        m.factor().unwrap();
        m.solve(&mut b, 1);
        for i in 0..n {
            assert!((b[i] - x_true[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn reports_a_singular_system() {
        let mut m = Profile::with_pattern(2, [(0, 1), (1, 0)].into_iter());
        m.add(0, 0, 1.0);
        m.add(0, 1, 2.0);
        m.add(1, 0, 2.0);
        m.add(1, 1, 4.0);
        assert_eq!(m.factor(), Err(Error::Singular(1)));
    }
}
