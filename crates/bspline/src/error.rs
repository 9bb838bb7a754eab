//! The one error type of this crate.

/// Everything that can go wrong in `manikin-bspline`.
///
/// Every fallible function checks its input before it allocates or iterates, and reports what was wrong
/// instead of panicking.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The degree is 0 where a positive degree is needed, or above [`crate::MAX_DEGREE`].
    #[error("degree {degree} is not supported (1..={max})")]
    Degree {
        /// The degree asked for.
        degree: usize,
        /// The largest supported degree.
        max: usize,
    },
    /// A knot vector is malformed (too short, decreasing, a knot repeated too often, an empty domain).
    #[error("invalid knot vector: {0}")]
    Knots(String),
    /// The number of control points does not match the knot vector or the grid size.
    #[error("expected {expected} control points, got {got}")]
    ControlPointCount {
        /// The number the knot vector implies.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// Too few input points for the requested operation.
    #[error("{what}: need at least {need} points, got {got}")]
    TooFewPoints {
        /// The operation.
        what: &'static str,
        /// The minimum.
        need: usize,
        /// The number given.
        got: usize,
    },
    /// A coordinate, parameter or tolerance is NaN or infinite.
    #[error("{what} contains a non-finite value at index {index}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The first offending index.
        index: usize,
    },
    /// A parameter or setting is outside its allowed range.
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
    /// Two consecutive points coincide where the parameterisation needs distinct points.
    #[error("points {index} and {next} coincide; the chord-length parameterisation needs distinct points")]
    DuplicatePoints {
        /// Index of the first point.
        index: usize,
        /// Index of the following point.
        next: usize,
    },
    /// The linear system of a fit is singular (the data do not determine the control points, e.g. a knot span
    /// holds no data point).
    #[error("the fitting system is singular at unknown {0}; spread the knots or the data points")]
    Singular(usize),
    /// The error-bounded fit could not reach the tolerance within the control-point limit.
    #[error(
        "tolerance {tolerance:e} not reached: best max error {achieved:e} with {control_points} control points"
    )]
    ToleranceNotReached {
        /// The tolerance asked for.
        tolerance: f64,
        /// The best max error reached.
        achieved: f64,
        /// Control points used for it.
        control_points: usize,
    },
    /// A mesh is not fit for stitching (open or non-manifold boundary, bad indices).
    #[error("mesh: {0}")]
    Mesh(String),
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Fails with [`Error::NonFinite`] at the first NaN/Inf coordinate.
pub(crate) fn check_finite<const D: usize>(what: &'static str, points: &[[f64; D]]) -> Result<()> {
    match points.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// Fails with [`Error::NonFinite`] at the first NaN/Inf value.
pub(crate) fn check_finite_values(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().position(|c| !c.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}
