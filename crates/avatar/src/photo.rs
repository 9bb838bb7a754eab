//! The photo stage: a photo of any size and aspect in; a square front view around one person, with the
//! person's mask and OpenPose keypoints, out. What the user gives (mask, keypoints) is kept; what is missing
//! comes from the photo front end ([`manikin_vision`]).

use image::{imageops, Rgba, RgbaImage};
use manikin_io::openpose::Person;
use manikin_vision::Vision;

use crate::Result;

/// The largest front view the pipeline works on (pixels); larger crops are scaled down.
pub const MAX_FRONT_SIDE: u32 = 1024;
/// Margin around the person in the square crop, as a fraction of the person's larger extent.
const MARGIN: f32 = 0.08;

/// The front view the pipeline uses, made from the user's photo.
#[derive(Clone, Debug)]
pub struct PreparedPhoto {
    /// Square front image around the person.
    pub image: RgbaImage,
    /// The person's mask on it (white = person).
    pub mask: RgbaImage,
    /// The person's keypoints on it (OpenPose layout, pixels of `image`).
    pub keypoints: Person,
    /// How `image` was cut from the photo.
    pub crop: Crop,
    /// What the photo front end found, when it ran.
    pub detected: Option<Detected>,
}

/// What the photo front end found in the user's photo.
#[derive(Clone, Debug)]
pub struct Detected {
    /// People found in the photo.
    pub people: usize,
    /// Which of them was used (0: the largest).
    pub index: usize,
    /// BlazePose read the person from behind, and left and right were swapped to face the camera.
    pub turned: bool,
    /// BlazePose landmarks of that person outside the photo or predicted absent (a cut-off body).
    pub missing: Vec<&'static str>,
    /// The photo with the mask, landmarks, hands and face of that person drawn over it.
    pub overlay: RgbaImage,
    /// How the front view was cut from the photo.
    pub crop: Crop,
}

/// How the square front view sits in the photo: front pixel = (photo pixel − origin) · scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crop {
    /// The square's top-left corner in the photo, pixels (may be outside it: the square is padded).
    pub origin: [i64; 2],
    /// The square's side in photo pixels.
    pub side: u32,
    /// The front view's side in pixels (`side`, or less when scaled down).
    pub out: u32,
}

impl Crop {
    /// Front-view pixels per photo pixel.
    pub fn scale(&self) -> f32 {
        self.out as f32 / self.side as f32
    }

    /// A front-view point in photo pixels (inverse of [`Crop::apply`]).
    pub fn unapply(&self, p: [f32; 2]) -> [f32; 2] {
        let s = self.scale();
        [
            p[0] / s + self.origin[0] as f32,
            p[1] / s + self.origin[1] as f32,
        ]
    }

    /// A photo point in front-view pixels.
    pub fn apply(&self, p: [f32; 2]) -> [f32; 2] {
        let s = self.scale();
        [
            (p[0] - self.origin[0] as f32) * s,
            (p[1] - self.origin[1] as f32) * s,
        ]
    }
}

/// Whether the photo can be used as it is: square, with a mask (given or an alpha channel) and keypoints.
pub fn is_ready(photo: &RgbaImage, mask: Option<&RgbaImage>, keypoints: Option<&Person>) -> bool {
    photo.width() == photo.height() && (mask.is_some() || has_alpha(photo)) && keypoints.is_some()
}

/// How clearly a reading must face away to be turned around ([`manikin_vision::Person::facing`]): bodies read
/// from the front or from behind give about ±0.2, from the side near 0.
const MIN_FACING: f32 = 0.05;

/// Prepares a front view from `photo`: runs the photo front end for what is missing (`person`: which person,
/// 0 the largest), then cuts a square around that person (padded where it leaves the photo, scaled down to at
/// most [`MAX_FRONT_SIDE`]) and carries mask and keypoints into it.
///
/// # Errors
/// [`crate::Error::Vision`] when nobody is found or `person` is past the people found;
/// [`crate::Error::MaskSize`] for a mask of another size than the photo.
pub fn prepare(
    photo: &RgbaImage,
    mask: Option<&RgbaImage>,
    keypoints: Option<&Person>,
    person: usize,
) -> Result<PreparedPhoto> {
    let (w, h) = photo.dimensions();
    if let Some(m) = mask.filter(|m| m.dimensions() != (w, h)) {
        return Err(crate::Error::MaskSize {
            mask: m.dimensions(),
            front: (w, h),
        });
    }
    let user_mask = mask
        .cloned()
        .or_else(|| has_alpha(photo).then(|| alpha_mask(photo)));
    let (mask, keypoints, detected) = match (user_mask, keypoints) {
        (Some(m), Some(k)) => (m, k.clone(), None),
        (m, k) => {
            let vision = Vision::new()?;
            let people = vision.people(photo)?;
            let found = people.len();
            let chosen =
                people
                    .into_iter()
                    .nth(person)
                    .ok_or(manikin_vision::Error::PersonIndex {
                        index: person,
                        found,
                    })?;
            // The photo shows the person's front; BlazePose reads a body with its arms held out from behind
            // as readily as from the front. Side views (facing near 0) keep their reading.
            let turned = k.is_none() && chosen.facing() < -MIN_FACING;
            let chosen = if turned {
                chosen.turned_around()
            } else {
                chosen
            };
            let mask = m.unwrap_or_else(|| {
                let grey = chosen.mask.to_luma8();
                RgbaImage::from_fn(w, h, |x, y| {
                    let v = grey.get_pixel(x, y).0[0];
                    Rgba([v, v, v, 255])
                })
            });
            let keypoints = k.cloned().unwrap_or_else(|| chosen.to_openpose(w, h));
            let detected = Detected {
                people: found,
                index: person,
                turned,
                missing: chosen.missing(w, h),
                overlay: manikin_vision::draw::overlay(photo, std::slice::from_ref(&chosen)),
                crop: Crop {
                    origin: [0, 0],
                    side: 1,
                    out: 1,
                },
            };
            (mask, keypoints, Some(detected))
        }
    };
    let crop = square_around(&mask, &keypoints, w, h);
    let detected = detected.map(|d| Detected { crop, ..d });
    let image = cut(photo, &crop, Rgba([0, 0, 0, 0]));
    let mask = cut(&mask, &crop, Rgba([0, 0, 0, 255]));
    let keypoints = move_keypoints(&keypoints, &crop);
    Ok(PreparedPhoto {
        image,
        mask,
        keypoints,
        crop,
        detected,
    })
}

/// The square around the person: the bounding box of the mask and the confident body
/// keypoints, grown by the margin, scaled to at most [`MAX_FRONT_SIDE`].
fn square_around(mask: &RgbaImage, keypoints: &Person, w: u32, h: u32) -> Crop {
    let (mut lo, mut hi) = ([f32::MAX; 2], [f32::MIN; 2]);
    let mut grow = |x: f32, y: f32| {
        lo = [lo[0].min(x), lo[1].min(y)];
        hi = [hi[0].max(x + 1.0), hi[1].max(y + 1.0)];
    };
    for (x, y, p) in mask.enumerate_pixels() {
        if p.0[0] > 127 {
            grow(x as f32, y as f32);
        }
    }
    for p in keypoints.body.iter().filter(|p| p[2] > 0.0) {
        grow(p[0], p[1]);
    }
    if lo[0] > hi[0] {
        // Nothing marks the person: the whole photo.
        (lo, hi) = ([0.0, 0.0], [w as f32, h as f32]);
    }
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let side = (extent * (1.0 + 2.0 * MARGIN)).max(32.0).ceil() as u32;
    let centre = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
    let origin = [
        (centre[0] - side as f32 / 2.0).round() as i64,
        (centre[1] - side as f32 / 2.0).round() as i64,
    ];
    Crop {
        origin,
        side,
        out: side.min(MAX_FRONT_SIDE),
    }
}

/// The crop's square of `img`, padded with `fill` where it leaves the image, resampled to the front side.
fn cut(img: &RgbaImage, crop: &Crop, fill: Rgba<u8>) -> RgbaImage {
    let mut canvas = RgbaImage::from_pixel(crop.side, crop.side, fill);
    imageops::overlay(&mut canvas, img, -crop.origin[0], -crop.origin[1]);
    if crop.out == crop.side {
        canvas
    } else {
        imageops::resize(&canvas, crop.out, crop.out, imageops::FilterType::Triangle)
    }
}

fn move_keypoints(k: &Person, crop: &Crop) -> Person {
    let mv = |points: &Vec<[f32; 3]>| {
        points
            .iter()
            .map(|p| {
                let [x, y] = crop.apply([p[0], p[1]]);
                [x, y, p[2]]
            })
            .collect()
    };
    Person {
        body: mv(&k.body),
        left_hand: mv(&k.left_hand),
        right_hand: mv(&k.right_hand),
        face: mv(&k.face),
    }
}

fn has_alpha(img: &RgbaImage) -> bool {
    img.pixels().any(|p| p.0[3] < 255)
}

fn alpha_mask(img: &RgbaImage) -> RgbaImage {
    RgbaImage::from_fn(img.width(), img.height(), |x, y| {
        let a = img.get_pixel(x, y).0[3];
        Rgba([a, a, a, 255])
    })
}
