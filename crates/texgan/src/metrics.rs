//! Full-reference image metrics on 8-bit images (data range 255), matching scikit-image, piq and sewar.
//!
//! | metric | convention |
//! |---|---|
//! | [`mse`] | mean over all pixels and channels, 0–255 scale |
//! | [`psnr`] | `10·log10(255² / MSE)` with the joint MSE (not a mean of per-channel PSNRs); `inf` for equal images |
//! | [`ssim`] | Wang et al. 2004: 11×11 Gaussian (σ 1.5), K1 0.01, K2 0.03, population moments, the map averaged over the valid region, then over channels (= skimage with `gaussian_weights=True, use_sample_covariance=False`) |
//! | [`vifp`] | pixel-domain VIF (Sheikh & Bovik's `vifp_mscale`): 4 scales, σ_n² = 2, per channel then averaged (= `sewar.vifp`); [`vifp_luma`] on the 0.299/0.587/0.114 luma (= `piq.vif_p`) |

/// An image as planes of f64 samples (0–255), `channels × height × width`.
#[derive(Clone, Debug, PartialEq)]
pub struct Planes {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// One plane per channel, row-major.
    pub planes: Vec<Vec<f64>>,
}

impl Planes {
    /// The RGB channels of an RGBA image (alpha ignored).
    pub fn rgb(image: &manikin_io::RgbaImage) -> Self {
        let (w, h) = (image.width() as usize, image.height() as usize);
        let planes = (0..3)
            .map(|c| image.pixels().map(|p| f64::from(p.0[c])).collect())
            .collect();
        Self {
            width: w,
            height: h,
            planes,
        }
    }

    /// One channel: the float luma `0.299 R + 0.587 G + 0.114 B`.
    pub fn luma(&self) -> Self {
        if self.planes.len() == 1 {
            return self.clone();
        }
        let l = (0..self.width * self.height)
            .map(|i| {
                0.299 * self.planes[0][i] + 0.587 * self.planes[1][i] + 0.114 * self.planes[2][i]
            })
            .collect();
        Self {
            width: self.width,
            height: self.height,
            planes: vec![l],
        }
    }

    fn same_shape(&self, other: &Self) -> bool {
        self.width == other.width
            && self.height == other.height
            && self.planes.len() == other.planes.len()
    }
}

/// Mean squared error over all samples (0–255 scale). `None` when the shapes differ.
pub fn mse(a: &Planes, b: &Planes) -> Option<f64> {
    if !a.same_shape(b) {
        return None;
    }
    let n = (a.width * a.height * a.planes.len()) as f64;
    Some(
        a.planes
            .iter()
            .zip(&b.planes)
            .flat_map(|(p, q)| p.iter().zip(q).map(|(x, y)| (x - y) * (x - y)))
            .sum::<f64>()
            / n,
    )
}

/// Peak signal-to-noise ratio in dB (data range 255); `inf` for identical images.
pub fn psnr(a: &Planes, b: &Planes) -> Option<f64> {
    let m = mse(a, b)?;
    Some(if m == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0 * 255.0 / m).log10()
    })
}

/// A normalised 1-D Gaussian of `size` taps.
fn gaussian(size: usize, sigma: f64) -> Vec<f64> {
    let c = (size as f64 - 1.0) / 2.0;
    let w: Vec<f64> = (0..size)
        .map(|i| (-((i as f64 - c).powi(2)) / (2.0 * sigma * sigma)).exp())
        .collect();
    let s: f64 = w.iter().sum();
    w.into_iter().map(|x| x / s).collect()
}

/// Separable 'valid' filtering: output `(h − k + 1) × (w − k + 1)`.
fn filter_valid(x: &[f64], w: usize, h: usize, k: &[f64]) -> (Vec<f64>, usize, usize) {
    let n = k.len();
    if w < n || h < n {
        return (Vec::new(), 0, 0);
    }
    let (ow, oh) = (w - n + 1, h - n + 1);
    let mut tmp = vec![0.0; ow * h];
    for y in 0..h {
        let row = &x[y * w..(y + 1) * w];
        for xo in 0..ow {
            tmp[y * ow + xo] = row[xo..xo + n].iter().zip(k).map(|(a, b)| a * b).sum();
        }
    }
    let mut out = vec![0.0; ow * oh];
    for yo in 0..oh {
        for xo in 0..ow {
            out[yo * ow + xo] = (0..n).map(|i| k[i] * tmp[(yo + i) * ow + xo]).sum();
        }
    }
    (out, ow, oh)
}

fn ssim_plane(a: &[f64], b: &[f64], w: usize, h: usize) -> f64 {
    let k = gaussian(11, 1.5);
    let (c1, c2) = ((0.01f64 * 255.0).powi(2), (0.03f64 * 255.0).powi(2));
    let prod = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(x, y)| x * y).collect::<Vec<f64>>();
    let (mu_a, ow, oh) = filter_valid(a, w, h, &k);
    let (mu_b, ..) = filter_valid(b, w, h, &k);
    let (aa, ..) = filter_valid(&prod(a, a), w, h, &k);
    let (bb, ..) = filter_valid(&prod(b, b), w, h, &k);
    let (ab, ..) = filter_valid(&prod(a, b), w, h, &k);
    let n = (ow * oh) as f64;
    (0..ow * oh)
        .map(|i| {
            let (ma, mb) = (mu_a[i], mu_b[i]);
            let (va, vb, cov) = (aa[i] - ma * ma, bb[i] - mb * mb, ab[i] - ma * mb);
            ((2.0 * ma * mb + c1) * (2.0 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2))
        })
        .sum::<f64>()
        / n
}

/// Structural similarity (Wang et al. 2004), averaged over channels. `None` when the shapes differ or the
/// image is smaller than the 11×11 window.
pub fn ssim(a: &Planes, b: &Planes) -> Option<f64> {
    if !a.same_shape(b) || a.width < 11 || a.height < 11 {
        return None;
    }
    let s: f64 = a
        .planes
        .iter()
        .zip(&b.planes)
        .map(|(p, q)| ssim_plane(p, q, a.width, a.height))
        .sum();
    Some(s / a.planes.len() as f64)
}

fn vifp_plane(reference: &[f64], distorted: &[f64], w: usize, h: usize) -> f64 {
    const SIGMA_NSQ: f64 = 2.0;
    const EPS: f64 = 1e-10;
    let (mut r, mut d) = (reference.to_vec(), distorted.to_vec());
    let (mut cw, mut ch) = (w, h);
    let (mut num, mut den) = (0.0, 0.0);
    for scale in 1..=4 {
        let n = (1usize << (4 - scale + 1)) + 1;
        let k = gaussian(n, n as f64 / 5.0);
        if scale > 1 {
            let (fr, fw, fh) = filter_valid(&r, cw, ch, &k);
            let (fd, ..) = filter_valid(&d, cw, ch, &k);
            let sub = |x: &[f64]| -> Vec<f64> {
                (0..fh)
                    .step_by(2)
                    .flat_map(|y| (0..fw).step_by(2).map(move |xx| (y, xx)))
                    .map(|(y, xx)| x[y * fw + xx])
                    .collect()
            };
            r = sub(&fr);
            d = sub(&fd);
            cw = fw.div_ceil(2);
            ch = fh.div_ceil(2);
        }
        let prod = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(x, y)| x * y).collect::<Vec<f64>>();
        let (mu1, ow, oh) = filter_valid(&r, cw, ch, &k);
        let (mu2, ..) = filter_valid(&d, cw, ch, &k);
        let (s11, ..) = filter_valid(&prod(&r, &r), cw, ch, &k);
        let (s22, ..) = filter_valid(&prod(&d, &d), cw, ch, &k);
        let (s12, ..) = filter_valid(&prod(&r, &d), cw, ch, &k);
        // sewar's clamps, in its order.
        for i in 0..ow * oh {
            let mut sigma1 = (s11[i] - mu1[i] * mu1[i]).max(0.0);
            let sigma2 = (s22[i] - mu2[i] * mu2[i]).max(0.0);
            let sigma12 = s12[i] - mu1[i] * mu2[i];
            let mut g = sigma12 / (sigma1 + EPS);
            let mut sv = sigma2 - g * sigma12;
            if sigma1 < EPS {
                g = 0.0;
                sv = sigma2;
                sigma1 = 0.0;
            }
            if sigma2 < EPS {
                g = 0.0;
                sv = 0.0;
            }
            if g < 0.0 {
                sv = sigma2;
                g = 0.0;
            }
            if sv <= EPS {
                sv = EPS;
            }
            num += (1.0 + g * g * sigma1 / (sv + SIGMA_NSQ)).log10();
            den += (1.0 + sigma1 / SIGMA_NSQ).log10();
        }
    }
    num / den
}

/// Pixel-domain visual information fidelity of `distorted` against `reference`, per channel then averaged
/// (`sewar.vifp(reference, distorted)`). Not symmetric. `None` for mismatched shapes or images under 41×41.
pub fn vifp(reference: &Planes, distorted: &Planes) -> Option<f64> {
    if !reference.same_shape(distorted) || reference.width < 41 || reference.height < 41 {
        return None;
    }
    let s: f64 = reference
        .planes
        .iter()
        .zip(&distorted.planes)
        .map(|(r, d)| vifp_plane(r, d, reference.width, reference.height))
        .sum();
    Some(s / reference.planes.len() as f64)
}

/// [`vifp`] on the float luma of both images (`piq.vif_p`'s colour convention).
pub fn vifp_luma(reference: &Planes, distorted: &Planes) -> Option<f64> {
    vifp(&reference.luma(), &distorted.luma())
}
