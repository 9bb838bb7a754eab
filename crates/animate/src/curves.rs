//! B-spline motion curves: every joint's rotation as a cubic B-spline in the tangent space of a reference, the
//! root translation as a Euclidean one. Smoothing, resampling, time warps, blends, seamless loops, compression
//! to the fewest knots within a tolerance, and C² keyframe motion.
//!
//! A joint's rotation is `R(t) = exp(ψ(t)·a) · B · exp(s(t))` ([`RotationCurve`]): `s` a rotation vector in the
//! tangent space at the reference `exp(ψ(t)·a)·B`. For most joints `ψ ≡ 0` and `B` is the joint's mean rotation
//! (a fixed reference the motion stays near, far from the exponential map's singular shell). A joint that turns
//! by more than half a turn overall (a pivoting or spinning root) gets a *sliding* reference: the heading `ψ(t)`
//! about its net turning axis `a`, unwrapped over any number of turns, and `B` the mean of what remains. All
//! four coordinates `(s, ψ)` are one cubic B-spline, so the motion is C² everywhere. Each curve passes within
//! its tolerance of the frames in the rotation group (errors are true angles between rotations, not vector
//! differences).

use glam::{DQuat, DVec3};
use manikin_bspline::{least_squares_with, Curve, EndCondition, Knots};

use crate::clip::Clip;
use crate::error::{shape_error, value_error};
use crate::Result;

/// The rotation vector (axis × angle, angle in `[0, 2π)`) of a unit quaternion, the sign of `q` kept.
fn log(q: DQuat) -> DVec3 {
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-15 {
        return v * 2.0;
    }
    v * (2.0 * s.atan2(q.w) / s)
}

fn exp(r: DVec3) -> DQuat {
    let angle = r.length();
    if angle < 1e-15 {
        return DQuat::from_xyzw(r.x * 0.5, r.y * 0.5, r.z * 0.5, 1.0).normalize();
    }
    DQuat::from_axis_angle(r / angle, angle)
}

/// Angle between two rotations (radians, in `[0, π]`).
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    // atan2 of the relative rotation's parts: accurate for tiny angles, where acos of the dot product is not.
    let d = a.inverse() * b;
    2.0 * DVec3::new(d.x, d.y, d.z).length().atan2(d.w.abs())
}

/// Normalised sum of sign-aligned quaternions: the chordal mean rotation (the first rotation if they cancel).
fn mean_rotation(rotations: &[DQuat]) -> DQuat {
    let first = rotations.first().copied().unwrap_or(DQuat::IDENTITY);
    let sum = rotations.iter().fold(glam::DVec4::ZERO, |acc, &q| {
        let q = if q.dot(first) < 0.0 { -q } else { q };
        acc + glam::DVec4::from(q)
    });
    if sum.length() < 1e-9 {
        first
    } else {
        DQuat::from_vec4(sum.normalize())
    }
}

/// A joint's rotations in the tangent space of its reference: `R = exp(ψ·axis) · base · exp(s)`.
struct Track {
    base: DQuat,
    axis: DVec3,
    /// `[s_x, s_y, s_z, ψ]` per frame.
    points: Vec<[f64; 4]>,
}

/// The reference and tangent coordinates of one joint's rotations (see the module notes).
fn track(rotations: &[DQuat]) -> Track {
    // Net turning, summed from frame-to-frame steps in the parent's frame (each under half a turn).
    let net = rotations.windows(2).fold(DVec3::ZERO, |acc, w| {
        let d = w[1] * w[0].inverse();
        acc + log(if d.w < 0.0 { -d } else { d })
    });
    let turning = net.length() > std::f64::consts::PI;
    let axis = if turning { net.normalize() } else { DVec3::Y };
    // Heading: the twist about `axis`, unwrapped to the nearest turn of the previous frame's.
    let mut prev = 0.0;
    let psi: Vec<f64> = rotations
        .iter()
        .enumerate()
        .map(|(f, q)| {
            if !turning {
                return 0.0;
            }
            let twist = 2.0 * DVec3::new(q.x, q.y, q.z).dot(axis).atan2(q.w);
            let tau = std::f64::consts::TAU;
            let psi = if f == 0 {
                twist
            } else {
                twist + tau * ((prev - twist) / tau).round()
            };
            prev = psi;
            psi
        })
        .collect();
    let rest: Vec<DQuat> = rotations
        .iter()
        .zip(&psi)
        .map(|(&q, &p)| DQuat::from_axis_angle(axis, -p) * q)
        .collect();
    let base = mean_rotation(&rest);
    let inv = base.inverse();
    let mut prev: Option<DQuat> = None;
    let points = rest
        .iter()
        .zip(&psi)
        .map(|(&q, &p)| {
            let d = inv * q;
            // Quaternion signs made continuous, so the rotation vector does not jump at half turns.
            let d = match prev {
                Some(x) if x.dot(d) < 0.0 => -d,
                _ => d,
            };
            prev = Some(d);
            let v = log(d);
            [v.x, v.y, v.z, p]
        })
        .collect();
    Track { base, axis, points }
}

/// One joint's rotation over the clip: `R(u) = exp(ψ(u)·axis) · base · exp(s(u))` with `(s, ψ)` one cubic
/// B-spline.
#[derive(Clone, Debug)]
pub struct RotationCurve {
    /// The fixed part of the reference (the mean rotation once the heading is taken out).
    pub base: DQuat,
    /// The axis of the sliding heading `ψ` (its value is irrelevant where `ψ ≡ 0`).
    pub axis: DVec3,
    /// `[s_x, s_y, s_z, ψ]` over the parameter.
    pub curve: Curve<4>,
    /// For a loop: the heading's change per period (removed before fitting, added back per period).
    pub turn: f64,
}

impl RotationCurve {
    fn new(track: &Track, curve: Curve<4>, turn: f64) -> Self {
        Self {
            base: track.base,
            axis: track.axis,
            curve,
            turn,
        }
    }

    /// The rotation at parameter `u`, `periods` whole loop periods on.
    pub fn rotation(&self, u: f64, periods: f64) -> DQuat {
        let [x, y, z, psi] = self.curve.point(u);
        let psi = psi + self.turn * (u + periods);
        (DQuat::from_axis_angle(self.axis, psi) * self.base * exp(DVec3::new(x, y, z))).normalize()
    }
}

/// How [`MotionCurves::fit`] chooses the number of control points of each curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CurveFit {
    /// Through every frame (one control point per frame).
    Interpolate,
    /// This many control points per curve (at least 4).
    ControlPoints(usize),
    /// Smoothing capture noise of σ degrees per rotation axis: the fewest control points whose RMS angular
    /// residual is at most the noise's expected RMS angle, σ·√3 (the discrepancy principle); the root curve gets
    /// the pelvis's count.
    Smooth {
        /// Noise standard deviation per axis (degrees).
        noise_deg: f64,
    },
    /// Compression: the fewest control points that keep every frame of every joint within `max_deg` degrees, and
    /// the root within `root_m` metres.
    Tolerance {
        /// Largest rotation error (degrees).
        max_deg: f64,
        /// Largest root position error (metres).
        root_m: f64,
    },
}

/// A clip as curves: parameter `t / duration` (or one period of a loop).
#[derive(Clone, Debug)]
pub struct MotionCurves {
    /// Length in seconds (a loop: one period, the last frame flowing into the first).
    pub duration: f64,
    /// One rotation curve per joint.
    pub joints: Vec<RotationCurve>,
    /// Root position.
    pub root: Curve<3>,
    /// A periodic (looping) motion.
    pub looped: bool,
    /// For a loop: the root's displacement per period (removed before fitting, added back per period).
    pub drift: DVec3,
}

/// Compression result: the curves plus the key counts before and after (the paper's compression rate).
#[derive(Clone, Debug)]
pub struct Compressed {
    /// The compressed motion.
    pub curves: MotionCurves,
    /// Keys before: frames × curves.
    pub keys_before: usize,
    /// Keys after: control points summed over curves.
    pub keys_after: usize,
    /// Largest rotation error over all frames and joints (degrees).
    pub max_error_deg: f64,
    /// Largest root error (metres).
    pub max_root_error_m: f64,
}

impl Compressed {
    /// `1 − keys_after / keys_before`.
    pub fn compression_rate(&self) -> f64 {
        1.0 - self.keys_after as f64 / self.keys_before as f64
    }
}

/// Most control points a least-squares fit with uniform knots gets; more means interpolation.
fn lsq_limit(frames: usize) -> usize {
    (frames * 3 / 4).max(4)
}

fn fit_track<const D: usize>(
    points: &[[f64; D]],
    params: &[f64],
    n: usize,
    closed: bool,
) -> Result<Curve<D>> {
    let m = points.len();
    if closed {
        let n = n.clamp(4, lsq_limit(m));
        return Ok(least_squares_with(
            points,
            params,
            Knots::periodic_uniform(n, 3)?,
            EndCondition::Free,
            EndCondition::Free,
        )?);
    }
    if n >= lsq_limit(m) {
        // Through every frame: averaging knots (NURBS Book 9.8) keep the system well posed.
        let interior: Vec<f64> = (1..m - 3)
            .map(|j| params[j..j + 3].iter().sum::<f64>() / 3.0)
            .collect();
        let knots = Knots::clamped_with_interior(&interior, 3)?;
        return Ok(least_squares_with(
            points,
            params,
            knots,
            EndCondition::Free,
            EndCondition::Free,
        )?);
    }
    let knots = Knots::clamped_uniform(n.max(4), 3)?;
    Ok(least_squares_with(
        points,
        params,
        knots,
        EndCondition::Free,
        EndCondition::Free,
    )?)
}

/// Largest and RMS angle (radians) between a rotation curve and the frames it was fitted to.
fn rotation_errors(curve: &RotationCurve, frames: &[DQuat], params: &[f64]) -> (f64, f64) {
    let (mut max, mut sum) = (0.0f64, 0.0f64);
    for (&q, &u) in frames.iter().zip(params) {
        let e = angle_between(curve.rotation(u, 0.0), q);
        max = max.max(e);
        sum += e * e;
    }
    (max, (sum / frames.len() as f64).sqrt())
}

fn position_error(curve: &Curve<3>, points: &[[f64; 3]], params: &[f64]) -> f64 {
    points
        .iter()
        .zip(params)
        .map(|(p, &u)| DVec3::from(curve.point(u)).distance(DVec3::from(*p)))
        .fold(0.0, f64::max)
}

/// The smallest `n` in `[lo, hi]` with `ok(n)`, assuming `ok` is (nearly) monotone; `hi` if none is found.
fn smallest(lo: usize, hi: usize, mut ok: impl FnMut(usize) -> Result<bool>) -> Result<usize> {
    let (mut a, mut b) = (lo, hi);
    if ok(a)? {
        return Ok(a);
    }
    while b - a > 1 {
        let m = (a + b) / 2;
        if ok(m)? {
            b = m;
        } else {
            a = m;
        }
    }
    Ok(b)
}

impl MotionCurves {
    /// Fits curves to a clip.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) on a clip of fewer than 4 frames;
    /// [`Error::Spline`](crate::Error::Spline) when a curve's B-spline fit fails.
    pub fn fit(clip: &Clip, how: CurveFit) -> Result<Self> {
        Self::fit_inner(clip, how, false).map(|(c, _, _)| c)
    }

    /// Fits periodic curves, so the clip loops without a seam (the root's net displacement per period is kept
    /// as [`MotionCurves::drift`]).
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) on a clip of fewer than 4 frames;
    /// [`Error::Spline`](crate::Error::Spline) when a curve's B-spline fit fails.
    pub fn fit_loop(clip: &Clip, how: CurveFit) -> Result<Self> {
        Self::fit_inner(clip, how, true).map(|(c, _, _)| c)
    }

    /// Compresses a clip: the fewest control points per curve within `max_deg` degrees and `root_m` metres.
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) on a clip of fewer than 4 frames;
    /// [`Error::Spline`](crate::Error::Spline) when a curve's B-spline fit fails.
    pub fn compress(clip: &Clip, max_deg: f64, root_m: f64) -> Result<Compressed> {
        let (curves, max_error, root_error) =
            Self::fit_inner(clip, CurveFit::Tolerance { max_deg, root_m }, false)?;
        let keys_after = curves
            .joints
            .iter()
            .map(|c| c.curve.num_control_points())
            .sum::<usize>()
            + curves.root.num_control_points();
        Ok(Compressed {
            keys_before: clip.frames() * (clip.joints + 1),
            keys_after,
            max_error_deg: max_error.to_degrees(),
            max_root_error_m: root_error,
            curves,
        })
    }

    fn fit_inner(clip: &Clip, how: CurveFit, closed: bool) -> Result<(Self, f64, f64)> {
        let nf = clip.frames();
        if nf < 4 {
            return Err(shape_error("clip", "at least 4 frames", nf.to_string()));
        }
        let params: Vec<f64> = if closed {
            (0..nf).map(|f| f as f64 / nf as f64).collect()
        } else {
            (0..nf).map(|f| f as f64 / (nf - 1) as f64).collect()
        };
        let frames: Vec<Vec<DQuat>> = (0..clip.joints)
            .map(|j| {
                (0..nf)
                    .map(|f| clip.rotations[f * clip.joints + j])
                    .collect()
            })
            .collect();
        let mut tracks: Vec<Track> = frames.iter().map(|r| track(r)).collect();
        // A loop's heading turns by the step from the last frame to where the first would come next.
        let turns: Vec<f64> = tracks
            .iter_mut()
            .map(|t| {
                if !closed {
                    return 0.0;
                }
                let turn = (t.points[nf - 1][3] - t.points[0][3]) * (nf as f64 / (nf - 1) as f64);
                for (p, &u) in t.points.iter_mut().zip(&params) {
                    p[3] -= turn * u;
                }
                turn
            })
            .collect();
        // A loop's root drifts by the step from the last frame to where the first would come next.
        let drift = if closed {
            (clip.root[nf - 1] - clip.root[0]) * (nf as f64 / (nf - 1) as f64)
        } else {
            DVec3::ZERO
        };
        let root: Vec<[f64; 3]> = clip
            .root
            .iter()
            .zip(&params)
            .map(|(p, &u)| (*p - drift * u).to_array())
            .collect();
        let max_n = if closed { lsq_limit(nf) } else { nf };
        let (mut worst, mut worst_root) = (0.0f64, 0.0f64);
        let mut pelvis_n = 4;
        let mut joints = Vec::with_capacity(clip.joints);
        for (j, (t, frames)) in tracks.iter().zip(&frames).enumerate() {
            let curve = |n: usize| -> Result<RotationCurve> {
                Ok(RotationCurve::new(
                    t,
                    fit_track(&t.points, &params, n, closed)?,
                    turns[j],
                ))
            };
            let errors = |n: usize| -> Result<(f64, f64)> {
                Ok(rotation_errors(&curve(n)?, frames, &params))
            };
            let n = match how {
                CurveFit::Interpolate => nf,
                CurveFit::ControlPoints(n) => n,
                CurveFit::Smooth { noise_deg } => {
                    let noise = noise_deg.to_radians() * 3f64.sqrt();
                    smallest(4, max_n, |n| Ok(errors(n)?.1 <= noise))?
                }
                CurveFit::Tolerance { max_deg, .. } => {
                    let tol = max_deg.to_radians();
                    let mut n = smallest(4, max_n, |n| Ok(errors(n)?.0 <= tol))?;
                    // Binary search assumes monotone errors: step up until the bound really holds.
                    while n < max_n && errors(n)?.0 > tol {
                        n += 1;
                    }
                    n
                }
            };
            if j == 0 {
                pelvis_n = n;
            }
            let c = curve(n)?;
            worst = worst.max(rotation_errors(&c, frames, &params).0);
            joints.push(c);
        }
        let root_n = match how {
            CurveFit::Tolerance { root_m, .. } => {
                let mut n = smallest(4, max_n, |n| {
                    Ok(
                        position_error(&fit_track(&root, &params, n, closed)?, &root, &params)
                            <= root_m,
                    )
                })?;
                while n < max_n
                    && position_error(&fit_track(&root, &params, n, closed)?, &root, &params)
                        > root_m
                {
                    n += 1;
                }
                n
            }
            CurveFit::Interpolate => nf,
            CurveFit::ControlPoints(n) => n,
            CurveFit::Smooth { .. } => pelvis_n,
        };
        let root_curve = fit_track(&root, &params, root_n, closed)?;
        worst_root = worst_root.max(position_error(&root_curve, &root, &params));
        let duration = if closed {
            nf as f64 / clip.fps
        } else {
            clip.duration()
        };
        Ok((
            Self {
                duration,
                joints,
                root: root_curve,
                looped: closed,
                drift,
            },
            worst,
            worst_root,
        ))
    }

    /// Local rotations and root position at time `t` seconds (clamped to the clip; a loop repeats, its root
    /// advancing by `drift` each period).
    pub fn sample(&self, t: f64) -> (Vec<DQuat>, DVec3) {
        let (u, periods) = if self.looped {
            let x = t / self.duration;
            (x - x.floor(), x.floor())
        } else {
            ((t / self.duration.max(1e-12)).clamp(0.0, 1.0), 0.0)
        };
        let rotations = self.joints.iter().map(|c| c.rotation(u, periods)).collect();
        let root = DVec3::from(self.root.point(u)) + self.drift * (u + periods);
        (rotations, root)
    }

    /// The motion sampled at `fps` over `[0, duration]` (`duration` seconds; defaults to the curves' own).
    ///
    /// # Errors
    /// [`Error::Value`](crate::Error::Value) when `fps` is not positive and finite, the duration is negative or
    /// not finite, or the result would have more than 10 million frames.
    pub fn resample(&self, fps: f64, duration: Option<f64>) -> Result<Clip> {
        self.warp(fps, duration.unwrap_or(self.duration), |t| t)
    }

    /// The motion sampled at `fps` for `duration` seconds through a time warp: output time `t` shows the
    /// motion at `warp(t)` (slow motion, ease-in/out, speed ramps).
    ///
    /// # Errors
    /// As [`MotionCurves::resample`], and [`Error::Value`](crate::Error::Value) when `warp` returns NaN.
    pub fn warp(&self, fps: f64, duration: f64, warp: impl Fn(f64) -> f64) -> Result<Clip> {
        if !(fps > 0.0 && fps.is_finite() && duration >= 0.0 && duration.is_finite()) {
            return Err(value_error(
                "resample",
                format!("fps {fps}, duration {duration}"),
            ));
        }
        let frames = ((duration * fps).round() as usize + 1).max(2);
        if frames > 10_000_000 {
            return Err(value_error(
                "resample",
                format!("{frames} frames is too many"),
            ));
        }
        let mut rotations = Vec::with_capacity(frames * self.joints.len());
        let mut root = Vec::with_capacity(frames);
        for f in 0..frames {
            let (r, p) = self.sample(warp(f as f64 / fps));
            rotations.extend(r);
            root.push(p);
        }
        Clip::new(fps, self.joints.len(), rotations, root)
    }

    /// C² motion through keyframes `(time, local rotations, root)` (at least two; times increasing).
    ///
    /// # Errors
    /// [`Error::Shape`](crate::Error::Shape) on fewer than 2 keys; [`Error::Value`](crate::Error::Value) when the
    /// keys' rotation counts differ or are 0, the times are not finite and increasing, or the first key is not at
    /// time 0; [`Error::Spline`](crate::Error::Spline) when a curve cannot be fitted through the keys (a NaN
    /// rotation or root).
    pub fn keyframes(keys: &[(f64, Vec<DQuat>, DVec3)]) -> Result<Self> {
        if keys.len() < 2 {
            return Err(shape_error(
                "keyframes",
                "at least 2",
                keys.len().to_string(),
            ));
        }
        let joints = keys[0].1.len();
        if keys.iter().any(|k| k.1.len() != joints) || joints == 0 {
            return Err(value_error(
                "keyframes",
                "every key needs the same, non-zero number of rotations",
            ));
        }
        if keys.iter().any(|k| !k.0.is_finite()) || keys.windows(2).any(|w| w[1].0 <= w[0].0) {
            return Err(value_error(
                "keyframes",
                "times must be finite and increasing",
            ));
        }
        if keys[0].0 != 0.0 {
            return Err(value_error("keyframes", "the first key must be at time 0"));
        }
        let (t0, t1) = (keys[0].0, keys[keys.len() - 1].0);
        let params: Vec<f64> = keys.iter().map(|k| (k.0 - t0) / (t1 - t0)).collect();
        let degree = 3.min(keys.len() - 1);
        // Averaging knots (NURBS Book 9.8) make interpolation at arbitrary times well posed.
        let n = keys.len();
        let interior: Vec<f64> = (1..n - degree)
            .map(|j| params[j..j + degree].iter().sum::<f64>() / degree as f64)
            .collect();
        let knots = Knots::clamped_with_interior(&interior, degree)?;
        fn through<const D: usize>(
            pts: &[[f64; D]],
            params: &[f64],
            knots: &Knots,
        ) -> Result<Curve<D>> {
            Ok(least_squares_with(
                pts,
                params,
                knots.clone(),
                EndCondition::Point,
                EndCondition::Point,
            )?)
        }
        let joint_curves = (0..joints)
            .map(|j| {
                let rotations: Vec<DQuat> = keys.iter().map(|k| k.1[j].normalize()).collect();
                let t = track(&rotations);
                Ok(RotationCurve::new(
                    &t,
                    through(&t.points, &params, &knots)?,
                    0.0,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        let root = through(
            &keys.iter().map(|k| k.2.to_array()).collect::<Vec<_>>(),
            &params,
            &knots,
        )?;
        Ok(Self {
            duration: t1 - t0,
            joints: joint_curves,
            root,
            looped: false,
            drift: DVec3::ZERO,
        })
    }
}

/// Smooths a noisy clip (noise σ in degrees per rotation axis) and returns it at the same frames.
///
/// # Errors
/// [`Error::Shape`](crate::Error::Shape) on a clip of fewer than 4 frames; [`Error::Spline`](crate::Error::Spline)
/// when a curve's B-spline fit fails.
pub fn smooth(clip: &Clip, noise_deg: f64) -> Result<Clip> {
    MotionCurves::fit(clip, CurveFit::Smooth { noise_deg })?
        .resample(clip.fps, Some(clip.duration()))
}

/// A blend of two clips on the same skeleton: `b` is stretched to `a`'s length, rotations slerped with weight
/// `w` (0 = `a`, 1 = `b`), roots interpolated.
///
/// # Errors
/// [`Error::Shape`](crate::Error::Shape) when `a` and `b` have different joint counts or `b` has fewer than 4
/// frames; [`Error::Spline`](crate::Error::Spline) when fitting `b` fails; [`Error::Value`](crate::Error::Value)
/// when `w` is not finite.
pub fn blend(a: &Clip, b: &Clip, w: f64) -> Result<Clip> {
    if a.joints != b.joints {
        return Err(shape_error(
            "blend",
            format!("{} joints", a.joints),
            b.joints.to_string(),
        ));
    }
    let cb = MotionCurves::fit(b, CurveFit::Interpolate)?;
    let mut rotations = Vec::with_capacity(a.rotations.len());
    let mut root = Vec::with_capacity(a.frames());
    for f in 0..a.frames() {
        let t = f as f64 / (a.frames() - 1).max(1) as f64 * cb.duration;
        let (rb, pb) = cb.sample(t);
        for (qa, qb) in a.frame(f).iter().zip(rb) {
            let qb = if qa.dot(qb) < 0.0 { -qb } else { qb };
            rotations.push(qa.slerp(qb, w).normalize());
        }
        root.push(a.root[f].lerp(pb, w));
    }
    Clip::new(a.fps, a.joints, rotations, root)
}

/// Largest angular jump (degrees) between consecutive frames over all joints, wrapping from the last frame to
/// the first when `wrap` (the seam a loop shows).
pub fn largest_step_deg(clip: &Clip, wrap: bool) -> f64 {
    let n = clip.frames();
    let pairs: Vec<(usize, usize)> = (1..n)
        .map(|f| (f - 1, f))
        .chain(wrap.then_some((n - 1, 0)))
        .collect();
    pairs
        .iter()
        .flat_map(|&(a, b)| (0..clip.joints).map(move |j| (a, b, j)))
        .map(|(a, b, j)| angle_between(clip.frame(a)[j], clip.frame(b)[j]).to_degrees())
        .fold(0.0, f64::max)
}
