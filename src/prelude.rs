//! The handful of types most programs need: `use manikin::prelude::*;`.

pub use crate::{Error, Result};
pub use manikin_animate::{Clip, Retarget, Skeleton};
pub use manikin_avatar::{
    replace_hands, Avatar, AvatarBuilder, BodyMesh, HandOptions, HandSource, Motion,
};
pub use manikin_bspline::{fit_tolerance, stitch, Curve, ToleranceFit};
pub use manikin_smplx::{builtin, LoadOptions, Model, Params};
