//! Fitting SMPL-X to keypoints: a random plausible body of the built-in model (synthetic ground truth) is
//! posed, its 127 keypoints are fitted in 3-D, and their projections in a 1000 × 1000 image in 2-D.
//!
//! ```text
//! cargo run --release --example fit_keypoints
//! ```
//! The `manikin fit` command (`crates/cli`) fits OpenPose files and runs the full experiment with noise levels.

use manikin::smplx::fit::{aligned_error, Camera, FitOptions, Target2, Target3};
use manikin::smplx::{builtin, LoadOptions};

fn main() -> Result<(), manikin::smplx::Error> {
    let model = builtin::model(&LoadOptions::default())?;
    let truth = model.forward(&builtin::sample_params(&model, 3))?;

    // 3-D: every keypoint a target of weight 1.
    let targets: Vec<Target3> = (0..truth.joints.len())
        .map(|k| Target3 {
            keypoint: k,
            position: truth.joints[k],
            weight: 1.0,
        })
        .collect();
    let fit = model.fit_3d(&targets, &FitOptions::for_3d())?;
    println!(
        "3-D fit: {:.3} mm mean keypoint error",
        1e3 * fit.mean_error
    );

    // 2-D: the keypoints seen by a camera 3.2 m away; depth and scale are what one view cannot tell, so the
    // 3-D error is measured after the best similarity transform (PA-MPJPE).
    let camera = Camera::for_image(1000, 1000, 1500.0);
    let at = glam::Vec3::new(0.0, 0.3, -3.2);
    let targets: Vec<Target2> = (0..truth.joints.len())
        .map(|k| Target2 {
            keypoint: k,
            pixel: camera.project(truth.joints[k], at),
            weight: 1.0,
        })
        .collect();
    let fit = model.fit_2d(&targets, &camera, &FitOptions::for_2d())?;
    let got = model.forward(&manikin::smplx::Params {
        transl: [0.0; 3],
        ..fit.params
    })?;
    println!(
        "2-D fit: {:.2} px mean reprojection error, {:.1} mm PA-MPJPE",
        fit.mean_error,
        1e3 * aligned_error(&got.joints, &truth.joints)
    );
    Ok(())
}
