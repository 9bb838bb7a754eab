//! The built-in body model (synthetic).

use crate::{LoadOptions, Model, Result};

/// The built-in body loaded with `options`.
pub fn model(options: &LoadOptions) -> Result<Model> {
    let _ = options;
    todo!()
}
