//! Fitting in one place: B-spline curves and surfaces to points ([`manikin_bspline`]) and SMPL-X bodies to 3-D
//! or 2-D keypoints ([`manikin_smplx::fit`]).
//!
//! ```
//! use manikin::fit::{fit_tolerance, ToleranceFit, FitOptions, Target3};
//! use manikin::smplx::{builtin, LoadOptions, Params};
//! // A curve: the fewest control points within 1 mm.
//! let pts: Vec<[f64; 3]> = (0..100).map(|i| { let t = i as f64 / 99.0; [t, t * t, 0.0] }).collect();
//! assert!(fit_tolerance(&pts, &ToleranceFit::new(1e-3))?.max_error <= 1e-3);
//! // A body: recover the joints of a posed built-in body from its own 55 joints.
//! let model = builtin::model(&LoadOptions::default())?;
//! let truth = model.forward(&builtin::sample_params(&model, 3))?;
//! let targets: Vec<Target3> = (0..55)
//!     .map(|j| Target3 { keypoint: j, position: truth.joints[j], weight: 1.0 })
//!     .collect();
//! let fit = model.fit_3d(&targets, &FitOptions::for_3d())?;
//! assert!(fit.mean_error < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub use manikin_bspline::{
    fit_tolerance, interpolate, interpolate_closed, least_squares, FitReport, LeastSquares,
    Parameterization, Surface, SurfaceFit, ToleranceFit,
};
pub use manikin_smplx::fit::{
    aligned_error, openpose_targets, Camera, Fit, FitOptions, Priors, Target2, Target3,
};
