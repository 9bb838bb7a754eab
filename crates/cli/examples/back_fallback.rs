//! Does the mirrored front help where the back-texture generator is unsure? The experiment behind the
//! "mirrored-front fallback" rows of BENCHMARKS.md, on the validation split of the synthetic data set (clean
//! and photo-like): the shipped generator alone, its flip average, its average over inputs shifted by a
//! pixel, global blends with the mirrored front, and per-pixel blends weighted by how much its predictions for
//! the front and the mirrored front disagree.
//!
//! `RAYON_NUM_THREADS=1 cargo run --release -p manikin-cli --example back_fallback` (≈ 4 min on one core).

use manikin::avatar::demo::{photo_like_split, synthetic_split};
use manikin::io::RgbaImage;
use manikin::smplx::{builtin, LoadOptions};
use manikin::texgan::burn::tensor::Device;
use manikin::texgan::dataset::{limit_chroma, masked, mirrored, Sample, Split};
use manikin::texgan::gan::{predict_back, shipped};
use manikin::texgan::metrics::{psnr, ssim, Planes};

/// One validation pair with what every variant is made of.
struct Case {
    sample: Sample,
    /// The generator's back.
    gan: RgbaImage,
    /// Its back for the mirrored front, mirrored.
    flipped: RgbaImage,
    /// The mirrored front in the back's silhouette.
    mirror: RgbaImage,
    /// Its backs for the front and mask shifted by (dx, dy) in −2..=2 (row-major, dy outer), shifted back.
    shifted: Vec<RgbaImage>,
    /// Per pixel, the 5 × 5 mean of |gan − flipped| (mean over RGB, 0–255).
    unsure: Vec<f32>,
}

fn main() -> anyhow::Result<()> {
    let model = builtin::model(&LoadOptions::default())?;
    let g = shipped(&Device::flex())?;
    for photo_like in [false, true] {
        let samples = if photo_like {
            photo_like_split(&model, 3000, 128, Split::Val)?
        } else {
            synthetic_split(&model, 3000, 128, Split::Val)?
        };
        let cases = samples
            .into_iter()
            .map(|sample| {
                let gan = predict_back(&g, &sample.front, &sample.mask)?;
                let flipped = mirrored(&predict_back(
                    &g,
                    &mirrored(&sample.front),
                    &mirrored(&sample.mask),
                )?);
                let mirror = masked(&mirrored(&sample.front), &mirrored(&sample.mask));
                let mut shifted = Vec::new();
                for dy in -2..=2 {
                    for dx in -2..=2 {
                        let back = predict_back(
                            &g,
                            &shift(&sample.front, dx, dy),
                            &shift(&sample.mask, dx, dy),
                        )?;
                        // The back view is mirrored left to right: the front moved by (dx, dy) moves the
                        // back by (−dx, dy), undone by (dx, −dy).
                        shifted.push(shift(&back, dx, -dy));
                    }
                }
                let unsure = box_mean(&difference(&gan, &flipped), gan.width() as usize, 2);
                Ok(Case {
                    sample,
                    gan,
                    flipped,
                    mirror,
                    shifted,
                    unsure,
                })
            })
            .collect::<anyhow::Result<Vec<_>>>()?;
        println!(
            "== {} validation pairs, {}: correlation of the disagreement with the error {:.3}",
            cases.len(),
            if photo_like { "photo-like" } else { "clean" },
            correlation(&cases)
        );
        println!(
            "| variant | PSNR | PSNR, front's colours | SSIM, front's colours |\n|---|---|---|---|"
        );
        let row = |name: &str, make: &dyn Fn(&Case) -> RgbaImage| {
            let mut sums = [0.0; 3];
            for c in &cases {
                let out = make(c);
                let limited = limit_chroma(&out, &c.sample.front, &c.sample.mask);
                let truth = Planes::rgb(&c.sample.back);
                sums[0] += psnr(&truth, &Planes::rgb(&out)).unwrap_or(f64::NAN);
                sums[1] += psnr(&truth, &Planes::rgb(&limited)).unwrap_or(f64::NAN);
                sums[2] += ssim(&truth, &Planes::rgb(&limited)).unwrap_or(f64::NAN);
            }
            let n = cases.len() as f64;
            println!(
                "| {name} | {:.2} | {:.2} | {:.3} |",
                sums[0] / n,
                sums[1] / n,
                sums[2] / n
            );
        };
        row("generator", &|c| c.gan.clone());
        row("flip average", &|c| blend(&c.gan, &c.flipped, |_| 0.5));
        let at = |c: &Case, dx: i64, dy: i64| c.shifted[((dy + 2) * 5 + dx + 2) as usize].clone();
        let sets: [(&str, Vec<(i64, i64)>); 4] = [
            (
                "one pixel each way, 5",
                vec![(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)],
            ),
            (
                "the 3 × 3 square, 9",
                (-1..=1)
                    .flat_map(|y| (-1..=1).map(move |x| (x, y)))
                    .collect(),
            ),
            (
                "two pixels each way along the axes, 9",
                vec![
                    (0, 0),
                    (1, 0),
                    (-1, 0),
                    (0, 1),
                    (0, -1),
                    (2, 0),
                    (-2, 0),
                    (0, 2),
                    (0, -2),
                ],
            ),
            (
                "the 5 × 5 square, 25",
                (-2..=2)
                    .flat_map(|y| (-2..=2).map(move |x| (x, y)))
                    .collect(),
            ),
        ];
        for (name, set) in &sets {
            row(&format!("shift average: {name}"), &|c| {
                let images: Vec<RgbaImage> = set.iter().map(|&(x, y)| at(c, x, y)).collect();
                mean_inside(&images, &c.gan)
            });
        }
        for a in [0.1f32, 0.2, 0.3] {
            row(&format!("{a} of the mirrored front everywhere"), &|c| {
                blend(&c.gan, &c.mirror, |_| a)
            });
        }
        for from in [5.0f32, 10.0, 20.0, 30.0] {
            for span in [10.0f32, 30.0] {
                for most in [0.5f32, 1.0] {
                    row(
                        &format!(
                            "mirrored front where unsure: from {from}, over {span}, up to {most}"
                        ),
                        &|c| {
                            blend(&c.gan, &c.mirror, |i| {
                                ((c.unsure[i] - from) / span).clamp(0.0, 1.0) * most
                            })
                        },
                    );
                }
            }
        }
    }
    Ok(())
}

/// `img` moved by (`dx`, `dy`) pixels, transparent black where nothing moves in.
fn shift(img: &RgbaImage, dx: i64, dy: i64) -> RgbaImage {
    let (w, h) = (i64::from(img.width()), i64::from(img.height()));
    RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        let (sx, sy) = (i64::from(x) - dx, i64::from(y) - dy);
        if sx < 0 || sy < 0 || sx >= w || sy >= h {
            manikin::io::Rgba([0, 0, 0, 0])
        } else {
            *img.get_pixel(sx as u32, sy as u32)
        }
    })
}

/// Per pixel, the mean of the `images` that paint it (alpha > 0); `base`'s own pixel where none does, and
/// `base`'s alpha throughout.
fn mean_inside(images: &[RgbaImage], base: &RgbaImage) -> RgbaImage {
    let mut out = base.clone();
    for (i, o) in out.pixels_mut().enumerate() {
        let (x, y) = ((i as u32) % base.width(), (i as u32) / base.width());
        let painted: Vec<_> = images
            .iter()
            .map(|im| im.get_pixel(x, y).0)
            .filter(|p| p[3] > 0)
            .collect();
        if o.0[3] > 0 && !painted.is_empty() {
            for c in 0..3 {
                let sum: f32 = painted.iter().map(|p| f32::from(p[c])).sum();
                o.0[c] = (sum / painted.len() as f32).round() as u8;
            }
        }
    }
    out
}

/// Per pixel, the mean absolute RGB difference.
fn difference(a: &RgbaImage, b: &RgbaImage) -> Vec<f32> {
    a.pixels()
        .zip(b.pixels())
        .map(|(p, q)| {
            (0..3)
                .map(|c| f32::from(p.0[c].abs_diff(q.0[c])))
                .sum::<f32>()
                / 3.0
        })
        .collect()
}

/// The mean over each pixel's (2r + 1)² neighbourhood inside the image.
fn box_mean(d: &[f32], w: usize, r: usize) -> Vec<f32> {
    let h = d.len() / w;
    (0..d.len())
        .map(|i| {
            let (x, y) = (i % w, i / w);
            let (xs, ys) = (
                x.saturating_sub(r)..(x + r + 1).min(w),
                y.saturating_sub(r)..(y + r + 1).min(h),
            );
            let n = (xs.len() * ys.len()) as f32;
            ys.flat_map(|y| xs.clone().map(move |x| d[y * w + x]))
                .sum::<f32>()
                / n
        })
        .collect()
}

/// `a` blended towards `b` by `weight(pixel index)`.
fn blend(a: &RgbaImage, b: &RgbaImage, weight: impl Fn(usize) -> f32) -> RgbaImage {
    let mut out = a.clone();
    for (i, (o, q)) in out.pixels_mut().zip(b.pixels()).enumerate() {
        let w = weight(i);
        for c in 0..3 {
            o.0[c] = ((1.0 - w) * f32::from(o.0[c]) + w * f32::from(q.0[c])).round() as u8;
        }
    }
    out
}

/// Pearson correlation, over the back's silhouette, of the disagreement with the generator's error.
fn correlation(cases: &[Case]) -> f64 {
    let mut s = [0.0f64; 6];
    for c in cases {
        let error = difference(&c.gan, &c.sample.back);
        for ((&d, e), m) in c
            .unsure
            .iter()
            .zip(error)
            .zip(mirrored(&c.sample.mask).pixels())
        {
            if m.0[0] > 0 {
                let (x, y) = (f64::from(d), f64::from(e));
                for (acc, v) in s.iter_mut().zip([x, y, x * y, x * x, y * y, 1.0]) {
                    *acc += v;
                }
            }
        }
    }
    let n = s[5];
    let (mx, my) = (s[0] / n, s[1] / n);
    (s[2] / n - mx * my) / ((s[3] / n - mx * mx).sqrt() * (s[4] / n - my * my).sqrt())
}
