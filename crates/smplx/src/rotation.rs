//! Rotations as the reference package computes them, plus the derivatives the fitter needs.

use glam::{DMat3, DVec3};

/// Rodrigues' formula exactly as the reference `batch_rodrigues`: the angle is `‖r + 1e-8‖` (the constant is
/// added to every component before the norm), the axis `r / angle`. At `r = 0` this is the identity exactly.
pub fn rodrigues(r: [f64; 3]) -> DMat3 {
    let shifted = DVec3::new(r[0] + 1e-8, r[1] + 1e-8, r[2] + 1e-8);
    let angle = shifted.length();
    let k = DVec3::from(r) / angle;
    let kx = skew(k);
    DMat3::IDENTITY + kx * angle.sin() + kx * kx * (1.0 - angle.cos())
}

/// The cross-product matrix `[v]×` (`[v]× w = v × w`).
pub fn skew(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// The rotation vector (axis × angle, angle in `[0, π]`) of a rotation matrix.
pub fn axis_angle(m: DMat3) -> [f64; 3] {
    let q = glam::DQuat::from_mat3(&m).normalize();
    let q = if q.w < 0.0 { -q } else { q };
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    // atan2 keeps full precision for tiny angles, where acos(w) would not.
    let r = if s < 1e-300 {
        DVec3::ZERO
    } else {
        v * (2.0 * s.atan2(q.w) / s)
    };
    r.into()
}

/// `R(r)` (plain Rodrigues, no shift) and its three partial derivatives `∂R/∂r_i`
/// (Gallego & Yezzi 2015: `∂R/∂r_i = (r_i [r]× + [r × (I − R) e_i]×) R / ‖r‖²`, `[e_i]×` at `r = 0`).
pub fn rodrigues_with_jacobian(r: [f64; 3]) -> (DMat3, [DMat3; 3]) {
    let v = DVec3::from(r);
    let theta2 = v.length_squared();
    let e = [DVec3::X, DVec3::Y, DVec3::Z];
    if theta2 < 1e-24 {
        return (DMat3::IDENTITY, [skew(e[0]), skew(e[1]), skew(e[2])]);
    }
    let theta = theta2.sqrt();
    let kx = skew(v / theta);
    let rot = DMat3::IDENTITY + kx * theta.sin() + kx * kx * (1.0 - theta.cos());
    let vx = skew(v);
    let i_minus_r = DMat3::IDENTITY - rot;
    let d = e.map(|ei| (vx * v.dot(ei) + skew(v.cross(i_minus_r * ei))) * rot / theta2);
    (rot, d)
}

/// The rotation `R` minimising `Σ w‖R·a − b‖²` over weighted pairs `(a, b, w)` (Kabsch, no centring), or
/// `None` when the pairs do not fix a rotation (all `a` parallel). Also returns the singular values' sum
/// with the reflection sign applied (the trace of `R·H`, for the Umeyama scale).
pub fn best_rotation(pairs: impl IntoIterator<Item = (DVec3, DVec3, f64)>) -> Option<(DMat3, f64)> {
    let mut h = nalgebra::Matrix3::<f64>::zeros();
    for (a, b, w) in pairs {
        h += nalgebra::Vector3::new(a.x, a.y, a.z)
            * nalgebra::Vector3::new(b.x, b.y, b.z).transpose()
            * w;
    }
    let svd = h.svd(true, true);
    let sv = svd.singular_values;
    if sv[1] <= 1e-12 * sv[0].max(1e-300) {
        return None;
    }
    let (u, vt) = (svd.u?, svd.v_t?);
    let mut d = nalgebra::Matrix3::identity();
    if (vt.transpose() * u.transpose()).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = vt.transpose() * d * u.transpose();
    let m = DMat3::from_cols_array(&std::array::from_fn(|i| r[(i % 3, i / 3)]));
    Some((m, sv[0] + sv[1] + d[(2, 2)] * sv[2]))
}

/// Rotation, scale and translation that best map points `src` onto `dst` (Kabsch–Umeyama; `with_scale =
/// false` keeps the scale at 1): `dst ≈ s·R·src + t`. Identity when the points do not fix a rotation.
pub fn similarity(src: &[DVec3], dst: &[DVec3], with_scale: bool) -> (DMat3, f64, DVec3) {
    let n = src.len().max(1) as f64;
    let (cs, cd) = (src.iter().sum::<DVec3>() / n, dst.iter().sum::<DVec3>() / n);
    let var: f64 = src.iter().map(|s| (*s - cs).length_squared()).sum();
    let (r, trace) = best_rotation(src.iter().zip(dst).map(|(s, d)| (*s - cs, *d - cd, 1.0)))
        .unwrap_or((DMat3::IDENTITY, var));
    let scale = if with_scale && var > 0.0 {
        trace / var
    } else {
        1.0
    };
    (r, scale, cd - r * cs * scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn similarity_recovers_a_rigid_motion_with_scale() {
        let r = rodrigues([0.3, -1.1, 0.4]);
        let src: Vec<DVec3> = (0..7)
            .map(|i| DVec3::new(i as f64, (i * i) as f64 * 0.1, (i as f64).sin()))
            .collect();
        let dst: Vec<DVec3> = src
            .iter()
            .map(|p| r * *p * 1.7 + DVec3::new(1.0, 2.0, 3.0))
            .collect();
        let (rr, s, t) = similarity(&src, &dst, true);
        // nalgebra's SVD converges to about 1e-9 here.
        assert!(
            (s - 1.7).abs() < 1e-7 && (t - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-7,
            "{s} {t}"
        );
        assert!((rr - r).to_cols_array().iter().all(|x| x.abs() < 1e-7));
        assert!(
            best_rotation([(DVec3::X, DVec3::Y, 1.0), (DVec3::X * 2.0, DVec3::Y, 1.0)]).is_none()
        );
    }

    #[test]
    fn zero_is_identity_exactly() {
        assert_eq!(rodrigues([0.0; 3]), DMat3::IDENTITY);
    }

    #[test]
    fn axis_angle_round_trips() {
        for r in [
            [0.3, -0.2, 0.9],
            [2.0, 1.0, -0.5],
            [0.0, 3.0, 0.0],
            [1e-9, 0.0, 0.0],
        ] {
            let back = axis_angle(rodrigues_with_jacobian(r).0);
            for i in 0..3 {
                assert!((back[i] - r[i]).abs() < 1e-9, "{r:?} -> {back:?}");
            }
        }
    }

    #[test]
    fn jacobian_matches_central_differences() {
        for r in [[0.3, -0.2, 0.9], [0.0, 0.0, 0.0], [1.5, 0.1, -2.0]] {
            let (_, d) = rodrigues_with_jacobian(r);
            for i in 0..3 {
                let h = 1e-6;
                let (mut a, mut b) = (r, r);
                a[i] += h;
                b[i] -= h;
                let fd = (rodrigues_with_jacobian(a).0 - rodrigues_with_jacobian(b).0) * (0.5 / h);
                let diff = (fd - d[i])
                    .to_cols_array()
                    .iter()
                    .fold(0.0f64, |m, x| m.max(x.abs()));
                assert!(diff < 1e-8, "r {r:?} axis {i}: {diff}");
            }
        }
    }

    #[test]
    fn shifted_formula_agrees_with_plain_rodrigues() {
        let r = [0.4, -0.7, 0.2];
        let diff = (rodrigues(r) - rodrigues_with_jacobian(r).0)
            .to_cols_array()
            .iter()
            .fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(diff < 1e-7, "{diff}");
    }
}
