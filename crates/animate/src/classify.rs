//! Skeleton action classification without learning: bone directions in a body-centred frame, compared by
//! dynamic time warping (1-NN) or by log-Euclidean covariance descriptors (1-NN); leave-one-subject-out protocol.

use glam::DVec3;

use crate::error::{shape_error, value_error};
use crate::library::{Action, KINECT_PARENTS};
use crate::Result;

/// A labelled sequence of 20 Kinect joint positions per frame.
#[derive(Clone, Debug)]
pub struct Sequence {
    /// Who performed it (the protocol leaves one subject out at a time).
    pub subject: u32,
    /// What it shows.
    pub action: Action,
    /// Joint positions, 20 per frame (Kinect v1 order), metres, Y up.
    pub frames: Vec<Vec<DVec3>>,
}

/// Frames per sequence after resampling (DTW cost grows with its square).
const LENGTH: usize = 32;

impl Sequence {
    /// Checks the sequence: at least one frame, 20 finite joint positions in each.
    ///
    /// # Errors
    /// [`Error::Value`](crate::Error::Value) when there are no frames or a position is not finite;
    /// [`Error::Shape`](crate::Error::Shape) when a frame does not hold 20 joints.
    pub fn check(&self) -> Result<()> {
        if self.frames.is_empty() {
            return Err(value_error("sequence", "no frames"));
        }
        for (f, p) in self.frames.iter().enumerate() {
            if p.len() != KINECT_PARENTS.len() {
                return Err(shape_error(
                    format!("sequence frame {f}"),
                    format!("{} joints", KINECT_PARENTS.len()),
                    p.len().to_string(),
                ));
            }
            if !p.iter().all(|v| v.is_finite()) {
                return Err(value_error(format!("sequence frame {f}"), "not finite"));
            }
        }
        Ok(())
    }
}

fn check_fps(fps: f64) -> Result<()> {
    if fps.is_finite() && fps > 0.0 {
        Ok(())
    } else {
        Err(value_error("fps", format!("{fps} is not a positive rate")))
    }
}

/// Per-frame features: the 19 bone directions in a body-centred frame (pelvis origin, hips defining the
/// heading, yaw removed), the pelvis height over the lowest foot relative to the leg length, and the pelvis's
/// horizontal speed in body lengths per second (zero for the first frame).
///
/// # Errors
/// As [`Sequence::check`]; [`Error::Value`](crate::Error::Value) when `fps` is not positive and finite.
pub fn features(seq: &Sequence, fps: f64) -> Result<Vec<Vec<f64>>> {
    seq.check()?;
    check_fps(fps)?;
    let n = seq.frames.len();
    // Resample to LENGTH frames (linear in time) so clips of any rate and length compare.
    let at = |t: f64| -> Vec<DVec3> {
        let x = t * (n - 1) as f64;
        let (i, w) = (x.floor() as usize, x - x.floor());
        let j = (i + 1).min(n - 1);
        seq.frames[i]
            .iter()
            .zip(&seq.frames[j])
            .map(|(a, b)| a.lerp(*b, w))
            .collect()
    };
    let frames: Vec<Vec<DVec3>> = (0..LENGTH)
        .map(|k| at(k as f64 / (LENGTH - 1) as f64))
        .collect();
    let dt = (n - 1) as f64 / fps / (LENGTH - 1) as f64;
    let leg = |p: &[DVec3]| (p[12] - p[13]).length() + (p[13] - p[14]).length();
    let leg0 = leg(&frames[0]).max(1e-6);
    let mut out = Vec::with_capacity(LENGTH);
    for (k, p) in frames.iter().enumerate() {
        let across = p[12] - p[16];
        let x = DVec3::new(across.x, 0.0, across.z).normalize_or(DVec3::X);
        let (y, z) = (DVec3::Y, x.cross(DVec3::Y));
        let to_body = |v: DVec3| DVec3::new(v.dot(x), v.dot(y), v.dot(z));
        let mut f = Vec::with_capacity(19 * 3 + 2);
        for (j, parent) in KINECT_PARENTS.iter().enumerate().skip(1) {
            let d = to_body(p[j] - p[parent.expect("non-root")]).normalize_or_zero();
            f.extend(d.to_array());
        }
        let foot = p[15].y.min(p[19].y);
        f.push((p[0].y - foot) / leg0);
        let speed = if k == 0 {
            0.0
        } else {
            let d = p[0] - frames[k - 1][0];
            DVec3::new(d.x, 0.0, d.z).length() / dt / leg0
        };
        f.push(0.5 * speed);
        out.push(f);
    }
    Ok(out)
}

fn frame_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// DTW distance with a Sakoe–Chiba band of `band` frames, normalised by the path's frame count.
pub fn dtw(a: &[Vec<f64>], b: &[Vec<f64>], band: usize) -> f64 {
    let (n, m) = (a.len(), b.len());
    let mut cost = vec![f64::INFINITY; (n + 1) * (m + 1)];
    let mut steps = vec![0u32; (n + 1) * (m + 1)];
    cost[0] = 0.0;
    let w = band.max(n.abs_diff(m));
    for i in 1..=n {
        let lo = i.saturating_sub(w).max(1);
        let hi = (i + w).min(m);
        for j in lo..=hi {
            let d = frame_distance(&a[i - 1], &b[j - 1]);
            let candidates = [
                (i - 1) * (m + 1) + j,
                i * (m + 1) + j - 1,
                (i - 1) * (m + 1) + j - 1,
            ];
            let best = candidates
                .into_iter()
                .min_by(|&x, &y| cost[x].total_cmp(&cost[y]))
                .expect("three");
            cost[i * (m + 1) + j] = cost[best] + d;
            steps[i * (m + 1) + j] = steps[best] + 1;
        }
    }
    cost[n * (m + 1) + m] / f64::from(steps[n * (m + 1) + m].max(1))
}

/// Covariance descriptor: the log of the (regularised) covariance of the features over the whole sequence and
/// over its halves (a two-level temporal pyramid), upper triangles concatenated; compare with Euclidean
/// distance (the log-Euclidean metric). Empty for no frames.
pub fn covariance_descriptor(features: &[Vec<f64>]) -> Vec<f64> {
    let n = features.len();
    let mut out = Vec::new();
    if n == 0 {
        return out;
    }
    for (a, b) in [(0, n), (0, n / 2), (n / 2, n)] {
        let part = &features[a..b.max(a + 1).min(n)];
        let d = part[0].len();
        let mean: Vec<f64> = (0..d)
            .map(|k| part.iter().map(|f| f[k]).sum::<f64>() / part.len() as f64)
            .collect();
        let mut c = nalgebra::DMatrix::<f64>::identity(d, d) * 1e-3;
        for f in part {
            for i in 0..d {
                for j in 0..d {
                    c[(i, j)] += (f[i] - mean[i]) * (f[j] - mean[j]) / part.len() as f64;
                }
            }
        }
        let eig = nalgebra::SymmetricEigen::new(c);
        let log = &eig.eigenvectors
            * nalgebra::DMatrix::from_diagonal(&eig.eigenvalues.map(|l| l.max(1e-12).ln()))
            * eig.eigenvectors.transpose();
        for i in 0..d {
            for j in i..d {
                out.push(if i == j {
                    log[(i, j)]
                } else {
                    log[(i, j)] * std::f64::consts::SQRT_2
                });
            }
        }
        out.extend(mean.iter().map(|m| 2.0 * m));
    }
    out
}

/// Which classifier [`evaluate`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Bone-direction features, DTW, 1-NN.
    Dtw,
    /// Covariance descriptors, log-Euclidean distance, 1-NN.
    Covariance,
}

/// The outcome of a protocol run.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Fraction of queries whose nearest gallery sequence has their action.
    pub accuracy: f64,
    /// `confusion[true][predicted]` counts, actions in [`Action::ALL`] order.
    pub confusion: [[u32; 10]; 10],
    /// Accuracy per left-out subject.
    pub per_subject: Vec<(u32, f64)>,
}

impl Report {
    /// Row-normalised diagonal: per action, the fraction of its queries matched correctly.
    pub fn diagonal(&self) -> [f64; 10] {
        std::array::from_fn(|i| {
            let row: u32 = self.confusion[i].iter().sum();
            f64::from(self.confusion[i][i]) / f64::from(row.max(1))
        })
    }
}

/// Leave-one-subject-out: every query is matched (1-NN) against the gallery sequences of all *other*
/// subjects. `gallery_labels` (same order as `gallery`) may be shuffled for a chance-level control. Fails on a
/// bad sequence or rate, a label count that is not the gallery's, or a query whose subject is the only one in
/// the gallery (nothing to match against).
///
/// # Errors
/// [`Error::Shape`](crate::Error::Shape) when `gallery_labels` and `gallery` differ in length;
/// [`Error::Value`](crate::Error::Value) when a query's subject is the only one in the gallery; the errors of
/// [`features`] for a bad sequence or rate.
pub fn evaluate(
    queries: &[Sequence],
    gallery: &[Sequence],
    gallery_labels: &[Action],
    method: Method,
    fps: (f64, f64),
) -> Result<Report> {
    if gallery_labels.len() != gallery.len() {
        return Err(shape_error(
            "gallery labels",
            format!("{} (one per gallery sequence)", gallery.len()),
            gallery_labels.len().to_string(),
        ));
    }
    if let Some(q) = queries
        .iter()
        .find(|q| gallery.iter().all(|g| g.subject == q.subject))
    {
        return Err(value_error(
            "gallery",
            format!("no sequence of a subject other than {}", q.subject),
        ));
    }
    let q_feat = queries
        .iter()
        .map(|s| features(s, fps.0))
        .collect::<Result<Vec<_>>>()?;
    let g_feat = gallery
        .iter()
        .map(|s| features(s, fps.1))
        .collect::<Result<Vec<_>>>()?;
    let (q_desc, g_desc): (Vec<Vec<f64>>, Vec<Vec<f64>>) = match method {
        Method::Covariance => (
            q_feat.iter().map(|f| covariance_descriptor(f)).collect(),
            g_feat.iter().map(|f| covariance_descriptor(f)).collect(),
        ),
        Method::Dtw => (Vec::new(), Vec::new()),
    };
    let predict = |qi: usize| -> Action {
        let mut best = (f64::INFINITY, Action::Walk);
        for (gi, g) in gallery.iter().enumerate() {
            if g.subject == queries[qi].subject {
                continue;
            }
            let d = match method {
                Method::Dtw => dtw(&q_feat[qi], &g_feat[gi], LENGTH / 5),
                Method::Covariance => frame_distance(&q_desc[qi], &g_desc[gi]),
            };
            if d < best.0 {
                best = (d, gallery_labels[gi]);
            }
        }
        best.1
    };
    #[cfg(feature = "rayon")]
    let predictions: Vec<Action> = {
        use rayon::prelude::*;
        (0..queries.len()).into_par_iter().map(predict).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let predictions: Vec<Action> = (0..queries.len()).map(predict).collect();
    let mut confusion = [[0u32; 10]; 10];
    let mut subjects: Vec<u32> = queries.iter().map(|q| q.subject).collect();
    subjects.sort_unstable();
    subjects.dedup();
    let mut per_subject = Vec::new();
    for &s in &subjects {
        let (mut right, mut all) = (0, 0);
        for (q, p) in queries
            .iter()
            .zip(&predictions)
            .filter(|(q, _)| q.subject == s)
        {
            all += 1;
            right += u32::from(q.action == *p);
        }
        per_subject.push((s, f64::from(right) / f64::from(all.max(1))));
    }
    for (q, p) in queries.iter().zip(&predictions) {
        confusion[q.action as usize][*p as usize] += 1;
    }
    let correct: u32 = (0..10).map(|i| confusion[i][i]).sum();
    Ok(Report {
        accuracy: f64::from(correct) / queries.len().max(1) as f64,
        confusion,
        per_subject,
    })
}
