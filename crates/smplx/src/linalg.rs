//! The two dense products of the forward pass: blend shapes and pose correctives.

/// `out[b][r] += Σ_k dirs[r·ld + c0 + k] · coeffs[b·ldc + k]` for `k < kc`, every row `r < rows` of `dirs` and
/// every body `b` (`out` holds `bodies × rows` values).
///
/// One body is a matrix–vector product that streams `dirs` once (memory-bound for posedirs; AVX2/FMA when the
/// CPU has it, checked at run time); several bodies are one matrix–matrix product (`matrixmultiply`'s blocked
/// SGEMM, which picks its own SIMD kernel), so `dirs` is read once per block.
#[allow(clippy::too_many_arguments)]
pub(crate) fn add_products(
    dirs: &[f32],
    ld: usize,
    c0: usize,
    kc: usize,
    coeffs: &[f32],
    ldc: usize,
    out: &mut [f32],
    rows: usize,
) {
    let bodies = out.len() / rows.max(1);
    if kc == 0 || bodies == 0 {
        return;
    }
    assert!(c0 + kc <= ld && dirs.len() >= rows * ld, "dirs too small");
    assert!(
        kc <= ldc && coeffs.len() >= (bodies - 1) * ldc + kc,
        "coefficients too small"
    );
    assert_eq!(out.len(), bodies * rows);
    #[cfg(target_arch = "x86_64")]
    {
        if bodies == 1
            && std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU supports the features the function is compiled for (checked just above).
            unsafe { gemv_avx2(dirs, ld, c0, &coeffs[..kc], out) };
            return;
        }
    }
    portable(dirs, ld, c0, kc, coeffs, ldc, out, rows);
}

/// [`add_products`] without our intrinsics: row dot products for one body, `matrixmultiply`'s SGEMM for more.
#[allow(clippy::too_many_arguments)]
fn portable(
    dirs: &[f32],
    ld: usize,
    c0: usize,
    kc: usize,
    coeffs: &[f32],
    ldc: usize,
    out: &mut [f32],
    rows: usize,
) {
    let bodies = out.len() / rows;
    if bodies == 1 {
        for (o, row) in out.iter_mut().zip(dirs.chunks_exact(ld)) {
            *o += dot(&row[c0..c0 + kc], &coeffs[..kc]);
        }
        return;
    }
    // C (bodies × rows) += A (bodies × kc) · B (kc × rows), B[k][r] = dirs[r·ld + c0 + k].
    // SAFETY: add_products' asserts bound every index the strides reach: A rows `b·ldc + k` with b < bodies,
    // k < kc; B elements `r·ld + c0 + k` with r < rows, c0 + k < ld; C elements `b·rows + r`.
    unsafe {
        matrixmultiply::sgemm(
            bodies,
            kc,
            rows,
            1.0,
            coeffs.as_ptr(),
            ldc as isize,
            1,
            dirs.as_ptr().add(c0),
            1,
            ld as isize,
            1.0,
            out.as_mut_ptr(),
            rows as isize,
            1,
        );
    }
}

/// Four rows at a time, so each load of `x` feeds four fused multiply-adds into independent accumulators.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gemv_avx2(dirs: &[f32], ld: usize, c0: usize, x: &[f32], out: &mut [f32]) {
    use std::arch::x86_64::*;
    let k = x.len();
    let k8 = k / 8 * 8;
    let rows = out.len();
    assert!(rows == 0 || (rows - 1) * ld + c0 + k <= dirs.len());
    // Horizontal sum of eight lanes.
    unsafe fn hsum(v: __m256) -> f32 {
        let s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
        let s = _mm_add_ps(s, _mm_movehl_ps(s, s));
        let s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
        _mm_cvtss_f32(s)
    }
    let xp = x.as_ptr();
    let mut r = 0;
    while r + 4 <= rows {
        // SAFETY: rows r..r+4 each hold `ld ≥ c0 + k` values inside `dirs` (asserted above); x has k values.
        unsafe {
            let base = dirs.as_ptr().add(r * ld + c0);
            let (p0, p1, p2, p3) = (base, base.add(ld), base.add(2 * ld), base.add(3 * ld));
            // Two accumulators per row (even and odd 8-lane chunks): eight independent FMA chains.
            let mut acc = [_mm256_setzero_ps(); 8];
            let k16 = k / 16 * 16;
            let mut i = 0;
            while i < k16 {
                _mm_prefetch::<_MM_HINT_T0>(p0.add(i + 4 * ld) as *const i8);
                let (xa, xb) = (_mm256_loadu_ps(xp.add(i)), _mm256_loadu_ps(xp.add(i + 8)));
                acc[0] = _mm256_fmadd_ps(_mm256_loadu_ps(p0.add(i)), xa, acc[0]);
                acc[1] = _mm256_fmadd_ps(_mm256_loadu_ps(p0.add(i + 8)), xb, acc[1]);
                acc[2] = _mm256_fmadd_ps(_mm256_loadu_ps(p1.add(i)), xa, acc[2]);
                acc[3] = _mm256_fmadd_ps(_mm256_loadu_ps(p1.add(i + 8)), xb, acc[3]);
                acc[4] = _mm256_fmadd_ps(_mm256_loadu_ps(p2.add(i)), xa, acc[4]);
                acc[5] = _mm256_fmadd_ps(_mm256_loadu_ps(p2.add(i + 8)), xb, acc[5]);
                acc[6] = _mm256_fmadd_ps(_mm256_loadu_ps(p3.add(i)), xa, acc[6]);
                acc[7] = _mm256_fmadd_ps(_mm256_loadu_ps(p3.add(i + 8)), xb, acc[7]);
                i += 16;
            }
            let (mut a0, mut a1, mut a2, mut a3) = (
                _mm256_add_ps(acc[0], acc[1]),
                _mm256_add_ps(acc[2], acc[3]),
                _mm256_add_ps(acc[4], acc[5]),
                _mm256_add_ps(acc[6], acc[7]),
            );
            while i < k8 {
                let xv = _mm256_loadu_ps(xp.add(i));
                a0 = _mm256_fmadd_ps(_mm256_loadu_ps(p0.add(i)), xv, a0);
                a1 = _mm256_fmadd_ps(_mm256_loadu_ps(p1.add(i)), xv, a1);
                a2 = _mm256_fmadd_ps(_mm256_loadu_ps(p2.add(i)), xv, a2);
                a3 = _mm256_fmadd_ps(_mm256_loadu_ps(p3.add(i)), xv, a3);
                i += 8;
            }
            let mut t = [hsum(a0), hsum(a1), hsum(a2), hsum(a3)];
            for i in k8..k {
                let xi = *xp.add(i);
                t[0] += *p0.add(i) * xi;
                t[1] += *p1.add(i) * xi;
                t[2] += *p2.add(i) * xi;
                t[3] += *p3.add(i) * xi;
            }
            for (o, v) in out[r..r + 4].iter_mut().zip(t) {
                *o += v;
            }
        }
        r += 4;
    }
    for rr in r..rows {
        out[rr] += dot(&dirs[rr * ld + c0..rr * ld + c0 + k], x);
    }
}

/// Dot product with eight independent partial sums (vectorises; order-insensitive enough for f32 blend shapes).
pub(crate) fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f32 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for i in 0..8 {
            acc[i] += x[i] * y[i];
        }
    }
    acc.iter().sum::<f32>() + tail
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_and_many_bodies_agree() {
        // 37 rows and 3 bodies exercise the 4 × 2 blocks and both remainders; 13 columns the 8-lane tail.
        let (rows, ld) = (37, 19);
        let dirs: Vec<f32> = (0..rows * ld)
            .map(|i| ((i * 7919) % 13) as f32 - 6.0)
            .collect();
        let coeffs: Vec<f32> = (0..3 * 15 + 1).map(|i| (i as f32 * 0.37).sin()).collect();
        let mut many = vec![1.0f32; 3 * rows];
        add_products(&dirs, ld, 2, 13, &coeffs[1..], 15, &mut many, rows);
        for b in 0..3 {
            let mut one = vec![1.0f32; rows];
            add_products(&dirs, ld, 2, 13, &coeffs[1 + 15 * b..], 15, &mut one, rows);
            for r in 0..rows {
                let want: f32 = 1.0
                    + (0..13)
                        .map(|k| dirs[r * ld + 2 + k] * coeffs[1 + 15 * b + k])
                        .sum::<f32>();
                assert!((one[r] - want).abs() < 1e-4 && (many[b * rows + r] - want).abs() < 1e-4);
                let (mut p1, mut pm) = (vec![1.0f32; rows], vec![1.0f32; 3 * rows]);
                portable(&dirs, ld, 2, 13, &coeffs[1 + 15 * b..], 15, &mut p1, rows);
                portable(&dirs, ld, 2, 13, &coeffs[1..], 15, &mut pm, rows);
                assert!((p1[r] - want).abs() < 1e-4 && (pm[b * rows + r] - want).abs() < 1e-4);
            }
        }
    }
}
