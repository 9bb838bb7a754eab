//! B-spline curves and surfaces for geometry processing: evaluation, fitting with a guaranteed maximum error,
//! closed (periodic) curves and surfaces as first-class citizens, and seam-free stitching of triangle meshes.
//!
//! Everything works in `f64` on points of any dimension `D` (`[f64; D]`: 2-D, 3-D, or N-D coefficient
//! vectors such as joint-angle tracks). The crate knows nothing about bodies or files.
//!
//! | task | entry points |
//! |---|---|
//! | knot vectors and the basis | [`Knots`] (clamped, uniform, periodic, user-given; span search; A2.2/A2.3) |
//! | curves | [`Curve`]: points, batches, derivatives, curvature, knot insertion, arc length, closest point, tessellation |
//! | fitting | [`parameters`], [`interpolate`], [`interpolate_closed`], [`least_squares`] (end constraints, closed), [`fit_tolerance`] (fewest control points under an L∞ bound) |
//! | surfaces | [`Surface`]: tensor product, closed in u and/or v, grid evaluation, grid interpolation and approximation, triangle meshes |
//! | stitching | [`boundary_loops`], [`stitch`] of two [`OpenPart`]s: bridge two open boundaries with a smooth B-spline blend |
//!
//! # Example: the fewest control points for 1 mm
//! ```
//! use manikin_bspline::{fit_tolerance, ToleranceFit};
//! let pts: Vec<[f64; 3]> = (0..500)
//!     .map(|i| { let t = i as f64 / 499.0; [t, (4.0 * t).sin() * 0.2, t * t * 0.1] })
//!     .collect();
//! let fit = fit_tolerance(&pts, &ToleranceFit::new(1e-3))?;
//! assert!(fit.max_error <= 1e-3);
//! println!("{} control points, mean error {:.2e}", fit.control_points, fit.mean_error);
//! # Ok::<(), manikin_bspline::Error>(())
//! ```
//!
//! # Conventions
//! * Parameters of fitted curves run over `[0, 1]` (closed curves: one period `[0, 1)`, wrapping).
//! * Errors are distances in the units of the input points; "geometric" errors are closest-point distances.
//! * Closed curves never repeat their first point: pass a loop as its distinct points in order.
//!
//! # Features
//! * `rayon` (default): parallel batch evaluation ([`Curve::par_points`], [`Surface::par_grid`]).

#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc)]
// The numeric kernels index several arrays in step, as the textbook algorithms they follow do.
#![allow(clippy::needless_range_loop)]

mod curve;
mod error;
mod fit;
mod knots;
mod point;
mod solve;
mod stitch;
mod surface;

pub use curve::{Curve, Polyline, Projection};
pub use error::{Error, Result};
pub use fit::{
    fit_tolerance, interpolate, interpolate_closed, interpolate_with, least_squares,
    least_squares_with, parameters, EndCondition, FitReport, LeastSquares, Parameterization,
    ToleranceFit,
};
pub use knots::Knots;
pub use stitch::{boundary_loops, max_dihedral, stitch, OpenPart, StitchOptions, Stitched};
pub use surface::{Surface, SurfaceFit, TriMesh};

/// The highest supported degree.
pub const MAX_DEGREE: usize = 15;
