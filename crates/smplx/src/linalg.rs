//! The two dense products of the forward pass: blend shapes and pose correctives.

/// `out[b][r] += Σ_k dirs[r·ld + c0 + k] · coeffs[b·ldc + k]` for `k < kc`, every row `r < rows` of `dirs` and
/// every body `b` (`out` holds `bodies × rows` values).
///
/// One body is a matrix–vector product that streams `dirs` once (memory-bound for posedirs); several bodies
/// are one matrix–matrix product (`matrixmultiply`'s blocked SGEMM), so `dirs` is read once per block.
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
    if bodies == 1 {
        let c = &coeffs[..kc];
        for (o, row) in out.iter_mut().zip(dirs.chunks_exact(ld)) {
            *o += dot(&row[c0..c0 + kc], c);
        }
        return;
    }
    // C (bodies × rows) += A (bodies × kc) · B (kc × rows), B[k][r] = dirs[r·ld + c0 + k].
    // SAFETY: the asserts above bound every index the strides reach: A rows `b·ldc + k` with b < bodies, k < kc;
    // B elements `r·ld + c0 + k` with r < rows, c0 + k < ld; C elements `b·rows + r`.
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
        let (rows, ld) = (37, 11);
        let dirs: Vec<f32> = (0..rows * ld)
            .map(|i| ((i * 7919) % 13) as f32 - 6.0)
            .collect();
        let coeffs: Vec<f32> = (0..3 * 9).map(|i| (i as f32 * 0.37).sin()).collect();
        let mut many = vec![1.0f32; 3 * rows];
        add_products(&dirs, ld, 2, 5, &coeffs[1..], 9, &mut many, rows);
        for b in 0..3 {
            let mut one = vec![1.0f32; rows];
            add_products(&dirs, ld, 2, 5, &coeffs[1 + 9 * b..], 9, &mut one, rows);
            for r in 0..rows {
                let want: f32 = 1.0
                    + (0..5)
                        .map(|k| dirs[r * ld + 2 + k] * coeffs[1 + 9 * b + k])
                        .sum::<f32>();
                assert!((one[r] - want).abs() < 1e-5 && (many[b * rows + r] - want).abs() < 1e-5);
            }
        }
    }
}
