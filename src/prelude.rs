//! The handful of types most programs need: `use manikin::prelude::*;`.

pub use crate::pipeline::{Avatar, AvatarBuilder, Motion};
pub use crate::stitch::{replace_hands, HandOptions, HandSource, PartMesh};
pub use crate::{Error, Result};
pub use manikin_animate::{Clip, Retarget, Skeleton};
pub use manikin_bspline::{fit_tolerance, stitch, Curve, ToleranceFit};
pub use manikin_smplx::{builtin, LoadOptions, Model, Params};
