//! Where the body sits in the photo: the weak-perspective frame that maps the fitted body onto its keypoints,
//! and the body moved so that frame draws it as the fit's perspective camera sees it.

use glam::Vec3;
use manikin_io::openpose::Person;
use manikin_smplx::fit::{openpose_targets, Camera, KeypointParts};
use manikin_smplx::Output;
use manikin_texgan::render::Frame;

use crate::{Error, Result};

/// The orthographic frame (scale and offset) that best maps the posed body's joints onto the person's body
/// keypoints in a `size` × `size` image, by least squares with one scale for both axes.
///
/// # Errors
/// [`Error::TooFewKeypoints`] with fewer than three body keypoints; [`Error::NotAFrontView`] when the best scale
/// is not positive (the keypoints are mirrored, upside down or collapsed to a point).
pub fn frame_from_keypoints(posed: &Output, person: &Person, size: u32) -> Result<Frame> {
    let targets = openpose_targets(person, KeypointParts::BODY);
    // x_img = s·(X − x0), y_img = s·(y0 − Y): linear in (s, a = −s·x0, b = s·y0).
    let (mut sxx, mut sx, mut n, mut sxu, mut su) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut syy, mut sy, mut syv, mut sv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for t in targets.iter().filter(|t| t.weight > 0.0) {
        let p = posed.joints[t.keypoint];
        let (x, y) = (f64::from(p.x), f64::from(p.y));
        let (u, v) = (f64::from(t.pixel.x), f64::from(t.pixel.y));
        sxx += x * x;
        sx += x;
        sxu += x * u;
        su += u;
        syy += y * y;
        sy += y;
        syv += y * v;
        sv += v;
        n += 1.0;
    }
    if n < 3.0 {
        return Err(Error::TooFewKeypoints {
            found: n as usize,
            needed: 3,
        });
    }
    // Joint normal equations for s shared by both axes: minimise Σ(s·x + a − u)² + (−s·y + b − v)².
    let num = (sxu - sx * su / n) - (syv - sy * sv / n);
    let den = (sxx - sx * sx / n) + (syy - sy * sy / n);
    if den <= 1e-12 {
        return Err(Error::NotAFrontView);
    }
    let s = num / den;
    if !(s.is_finite() && s > 0.0) {
        return Err(Error::NotAFrontView);
    }
    let a = (su - s * sx) / n;
    let b = (sv + s * sy) / n;
    let span = size as f64 / s;
    Ok(Frame {
        x0: (-a / s) as f32,
        y0: (b / s) as f32,
        span: span as f32,
        size,
    })
}

/// `vertices` moved so that the orthographic `frame` draws each where the perspective `camera` sees it (its
/// pixel in the same image), their depths kept: baking and redrawing through `frame` then follow the camera
/// the body was fitted with. A near camera magnifies what is nearer: a forearm before the chest lies pixels
/// off where one weak-perspective frame ([`frame_from_keypoints`]) puts it.
///
/// ```
/// use glam::Vec3;
/// use manikin_avatar::camera::as_seen_through;
/// use manikin_smplx::fit::Camera;
/// use manikin_texgan::render::{Frame, View};
/// let camera = Camera::for_image(512, 512, 600.0);
/// let frame = Frame { x0: -1.0, y0: 1.0, span: 2.0, size: 512 };
/// let (near, far) = (Vec3::new(0.2, 0.1, -2.0), Vec3::new(0.2, 0.1, -3.0));
/// let moved = as_seen_through(&camera, &[near, far], &frame);
/// for (p, q) in [near, far].iter().zip(&moved) {
///     assert!((frame.project(*q, View::Front) - camera.project(*p, Vec3::ZERO)).length() < 1e-3);
///     assert_eq!(p.z, q.z);
/// }
/// ```
pub fn as_seen_through(camera: &Camera, vertices: &[Vec3], frame: &Frame) -> Vec<Vec3> {
    let per_pixel = frame.span / frame.size as f32;
    vertices
        .iter()
        .map(|&p| {
            let q = camera.project(p, Vec3::ZERO);
            Vec3::new(frame.x0 + q.x * per_pixel, frame.y0 - q.y * per_pixel, p.z)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use manikin_smplx::joints::OPENPOSE_BODY25;
    use manikin_smplx::{builtin, LoadOptions};
    use manikin_texgan::render::View;

    #[test]
    fn the_keypoint_frame_recovers_an_orthographic_projection() {
        let model = builtin::model(&LoadOptions::default()).unwrap();
        let posed = model.forward(&builtin::sample_params(&model, 5)).unwrap();
        let truth = Frame {
            x0: -0.9,
            y0: 0.8,
            span: 2.1,
            size: 300,
        };
        let body = OPENPOSE_BODY25
            .iter()
            .map(|&k| {
                let p = truth.project(posed.joints[k as usize], View::Front);
                [p.x, p.y, 1.0]
            })
            .collect();
        let person = Person {
            body,
            ..Default::default()
        };
        let f = frame_from_keypoints(&posed, &person, 300).unwrap();
        for (got, want) in [(f.x0, truth.x0), (f.y0, truth.y0), (f.span, truth.span)] {
            assert!((got - want).abs() < 1e-4, "{f:?} vs {truth:?}");
        }
        assert!(matches!(
            frame_from_keypoints(&posed, &Person::default(), 300),
            Err(Error::TooFewKeypoints { found: 0, .. })
        ));
        // Upside down: the best scale is negative.
        let flipped = Person {
            body: person
                .body
                .iter()
                .map(|p| [p[0], 300.0 - p[1], p[2]])
                .collect(),
            ..Default::default()
        };
        assert!(matches!(
            frame_from_keypoints(&posed, &flipped, 300),
            Err(Error::NotAFrontView)
        ));
    }
}
