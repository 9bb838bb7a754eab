//! The **synthetic** front/back data set on the built-in body: random plausible bodies (shape, pose,
//! expression) facing the camera, in procedural outfits, rendered front and back. Pair `i` wears garment
//! `i / 2`, and the split is chosen by garment, so test garments are never seen in training.
//!
//! ```
//! use manikin::smplx::{builtin, LoadOptions};
//! use manikin::texture::synthetic_pair;
//! let model = builtin::model(&LoadOptions::default())?;
//! let p = synthetic_pair(&model, 42, 64)?;
//! assert_eq!(p.pair.front.dimensions(), (64, 64));
//! println!("{} belongs to the {:?} split", p.name, p.split);
//! # Ok::<(), manikin::Error>(())
//! ```

use manikin_smplx::{builtin, Model, Params};
use manikin_texgan::dataset::{render_pair, Outfit, Pair, Sample, Split};

use crate::Result;

/// One generated pair with its place in the data set.
pub struct SyntheticPair {
    /// Index of the pair (its seed).
    pub index: u32,
    /// File stem (`00042`).
    pub name: String,
    /// Which split its garment belongs to.
    pub split: Split,
    /// The two views, masks and frame.
    pub pair: Pair,
}

impl SyntheticPair {
    /// The pair as a training sample (front, back, front mask).
    pub fn sample(&self) -> Sample {
        Sample {
            name: self.name.clone(),
            front: self.pair.front.clone(),
            back: self.pair.back.clone(),
            mask: self.pair.mask.clone(),
        }
    }
}

/// Pair `index` of the synthetic data set, `size` × `size`, on `model` (the built-in body or any SMPL-X model
/// with the built-in body's vertex layout: the outfit is painted in its rest frame).
pub fn synthetic_pair(model: &Model, index: u32, size: u32) -> Result<SyntheticPair> {
    let p = builtin::sample_params(model, u64::from(index) + 1000);
    // Facing the camera: the data set is about texture, not orientation.
    let body = model.forward(&Params {
        global_orient: [0.0; 3],
        ..p
    })?;
    let garment = index / 2;
    let pair = render_pair(
        &body.vertices,
        &model.template(),
        model.faces(),
        &Outfit::new(garment, index),
        size,
    )?;
    Ok(SyntheticPair {
        index,
        name: format!("{index:05}"),
        split: Split::of_garment(garment),
        pair,
    })
}

/// The samples of `split` among the first `count` synthetic pairs.
pub fn synthetic_split(model: &Model, count: u32, size: u32, split: Split) -> Result<Vec<Sample>> {
    // The split depends on the garment only, so pairs of other splits are never rendered.
    (0..count)
        .filter(|i| Split::of_garment(i / 2) == split)
        .map(|i| synthetic_pair(model, i, size).map(|p| p.sample()))
        .collect()
}
