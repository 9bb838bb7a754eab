//! The **synthetic** front/back data set: procedural outfits painted on a body mesh (given as plain data, posed
//! positions plus the same vertices in the SMPL-X rest frame), rendered front and back with a mask; and the
//! folder layout `DATASET/{train,val,test}/{front,back,mask}/NAME.png` that users with their own renders
//! provide, read back with checks.

use std::path::{Path, PathBuf};

use glam::Vec3;
use manikin_io::RgbaImage;
use manikin_rng::SplitMix64;

use crate::render::{render, Frame, Shading, View};
use crate::{Error, Result};

/// A surface pattern of a garment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pattern {
    /// One colour.
    Plain,
    /// Horizontal stripes of this period (metres) in a second colour.
    Stripes(f32, Vec3),
    /// Checks of this size in a second colour.
    Checks(f32, Vec3),
    /// Dots on this grid in a second colour.
    Dots(f32, Vec3),
    /// Tartan: crossed bands of this period in a second colour, thin lines of a third where they meet.
    Plaid(f32, Vec3, Vec3),
    /// Denim: a diagonal twill of this pitch (metres) in lighter and darker threads of the base colour, with
    /// worn streaks.
    Denim(f32),
    /// A knit: vertical ribs of this pitch (metres), shaded, with rows of stitches in a second colour.
    Knit(f32, Vec3),
}

/// The image prints garments may carry ([`Outfit::image_print`]): 64² crops of public-domain and CC0 photos
/// shipped in scikit-image (`prints/README.md`), side by side in one PNG.
static PRINTS_PNG: &[u8] = include_bytes!("../prints/prints.png");

/// How many image prints there are.
pub const IMAGE_PRINTS: u32 = 4;

/// Print `which`'s colour at `(u, v)` in 0–1 (nearest texel).
fn print_colour(which: u32, u: f32, v: f32) -> Vec3 {
    static PRINTS: std::sync::OnceLock<image::RgbImage> = std::sync::OnceLock::new();
    let prints = PRINTS.get_or_init(|| {
        image::load_from_memory(PRINTS_PNG)
            .expect("the shipped prints decode")
            .to_rgb8()
    });
    let side = prints.height();
    let x = (which % IMAGE_PRINTS) * side + ((u * side as f32) as u32).min(side - 1);
    let y = ((v * side as f32) as u32).min(side - 1);
    let p = prints.get_pixel(x, y).0;
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) / 255.0
}

/// A stable pseudo-random value in 0–1 for an integer lattice point (worn streaks, stitches).
fn lattice_noise(a: i64, b: i64) -> f32 {
    let mut h = (a as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (b as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    h ^= h >> 29;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 32;
    (h >> 40) as f32 / (1u64 << 24) as f32
}

/// A procedural outfit (synthetic). Colours are RGB in 0–1.
#[derive(Clone, Debug, PartialEq)]
pub struct Outfit {
    /// Which garment combination this is (splits keep garments apart).
    pub garment: u32,
    /// Skin colour.
    pub skin: Vec3,
    /// Shirt colour and pattern; sleeve length from 0 (sleeveless) to 1 (to the wrist).
    pub shirt: (Vec3, Pattern, f32),
    /// Trousers (or skirt/dress when `dress`) colour and pattern; leg length 0 (shorts) to 1 (to the ankle).
    pub trousers: (Vec3, Pattern, f32),
    /// A dress: the shirt colour continues to the knees.
    pub dress: bool,
    /// A print on the chest, front only: colour and radius (metres).
    pub print: Option<(Vec3, f32)>,
    /// An image print on the chest instead, front only: which of [`IMAGE_PRINTS`] and its half side (metres).
    pub image_print: Option<(u32, f32)>,
    /// Hair colour and length below the crown at the back (metres).
    pub hair: (Vec3, f32),
    /// Shoe colour.
    pub shoes: Vec3,
}

/// A random colour of moderate saturation.
fn colour(r: &mut SplitMix64) -> Vec3 {
    Vec3::new(r.next_f32(), r.next_f32(), r.next_f32()) * 0.85 + 0.05
}

impl Outfit {
    /// The outfit of garment number `garment` (deterministic), worn by skin tone `skin_seed`.
    pub fn new(garment: u32, skin_seed: u32) -> Self {
        let mut r = SplitMix64::new(0x6A12_0000 ^ u64::from(garment) << 8);
        let pattern = |r: &mut SplitMix64| {
            let (k, period, c) = (r.next_f32(), 0.03 + 0.08 * r.next_f32(), colour(r));
            match (k * 4.0) as u32 {
                0 => Pattern::Plain,
                1 => Pattern::Stripes(period, c),
                2 => Pattern::Checks(period, c),
                _ => Pattern::Dots(period, c),
            }
        };
        let shirt = (colour(&mut r), pattern(&mut r), r.next_f32());
        let trousers = (
            colour(&mut r) * 0.7,
            pattern(&mut r),
            0.3 + 0.7 * r.next_f32(),
        );
        let dress = r.next_f32() < 0.2;
        let print = (r.next_f32() < 0.6).then(|| (colour(&mut r), 0.03 + 0.05 * r.next_f32()));
        let hair = (
            Vec3::new(0.1, 0.07, 0.04).lerp(Vec3::new(0.75, 0.6, 0.3), r.next_f32()),
            0.05 + 0.25 * r.next_f32(),
        );
        let shoes = colour(&mut r) * 0.5;
        let mut s = SplitMix64::new(0x5C1E_0000 ^ u64::from(skin_seed));
        let skin = Vec3::new(0.96, 0.80, 0.69).lerp(Vec3::new(0.36, 0.23, 0.15), s.next_f32());
        Self {
            garment,
            skin,
            shirt,
            trousers,
            dress,
            print,
            image_print: None,
            hair,
            shoes,
        }
    }

    /// The same outfit in richer cloth (deterministic in `seed`): two draws in three turn the shirt and the
    /// trousers into plaid, denim or a knit, and one in two turns the chest print into an image print. The
    /// photo-like data set wears these.
    pub fn richer(self, seed: u64) -> Self {
        let mut r = SplitMix64::new(0x81C4_0000 ^ seed);
        // Denim mostly on trousers; a third of the garments keep their cloth.
        let cloth =
            |r: &mut SplitMix64, base: Vec3, p: Pattern, trousers: bool| -> (Vec3, Pattern) {
                let (k, period, c2, c3) = (
                    r.next_f32(),
                    0.04 + 0.08 * r.next_f32(),
                    colour(r),
                    colour(r),
                );
                let (tone, pitch) = (r.next_f32(), r.next_f32());
                let denim = if trousers { 0.35 } else { 0.1 };
                if k < denim {
                    let blue = Vec3::new(0.16, 0.25, 0.45).lerp(Vec3::new(0.45, 0.55, 0.7), tone);
                    let c = if tone < 0.7 { blue } else { base };
                    (c, Pattern::Denim(0.004 + 0.003 * pitch))
                } else if k < denim + 0.3 {
                    (base, Pattern::Plaid(period, c2, c3))
                } else if k < 2.0 / 3.0 {
                    (base, Pattern::Knit(0.008 + 0.006 * pitch, c2))
                } else {
                    (base, p)
                }
            };
        let (c, p) = cloth(&mut r, self.shirt.0, self.shirt.1, false);
        let shirt = (c, p, self.shirt.2);
        let (c, p) = cloth(&mut r, self.trousers.0, self.trousers.1, true);
        let trousers = (c, p, self.trousers.2);
        let image_print = match self.print {
            Some((_, radius)) if r.next_f32() < 0.5 => Some((
                (r.next_f32() * IMAGE_PRINTS as f32) as u32 % IMAGE_PRINTS,
                radius * 1.3,
            )),
            _ => None,
        };
        Self {
            shirt,
            trousers,
            print: if image_print.is_some() {
                None
            } else {
                self.print
            },
            image_print,
            ..self
        }
    }

    fn pattern(base: Vec3, p: Pattern, at: Vec3) -> Vec3 {
        match p {
            Pattern::Plain => base,
            Pattern::Stripes(period, c) => {
                if (at.y / period).rem_euclid(1.0) < 0.5 {
                    c
                } else {
                    base
                }
            }
            Pattern::Checks(period, c) => {
                let k = (at.x / period).floor() as i64
                    + (at.y / period).floor() as i64
                    + (at.z / period).floor() as i64;
                if k.rem_euclid(2) == 0 {
                    c
                } else {
                    base
                }
            }
            Pattern::Dots(period, c) => {
                let f = |v: f32| (v / period).rem_euclid(1.0) - 0.5;
                if f(at.x).hypot(f(at.y)).hypot(f(at.z)) < 0.3 {
                    c
                } else {
                    base
                }
            }
            Pattern::Plaid(period, c, line) => {
                let band = |v: f32| (v / period).rem_euclid(1.0);
                let (across, down) = (band(at.y), band(at.x + at.z));
                if (across - 0.5).abs() < 0.03 || (down - 0.5).abs() < 0.03 {
                    line
                } else {
                    let weight = 0.55 * (u8::from(across < 0.3) + u8::from(down < 0.3)) as f32;
                    base.lerp(c, weight.min(0.9))
                }
            }
            Pattern::Denim(pitch) => {
                let twill = ((at.x + at.z + at.y) / pitch).rem_euclid(1.0) < 0.5;
                let wear = lattice_noise((at.x / 0.02) as i64, (at.y / 0.12) as i64);
                base * if twill { 1.12 } else { 0.86 } * (0.9 + 0.25 * wear)
            }
            Pattern::Knit(pitch, c) => {
                let rib = ((at.x + at.z) / pitch).rem_euclid(1.0);
                let row = (at.y / (1.5 * pitch)).floor() as i64;
                let shade = 0.8 + 0.35 * (std::f32::consts::PI * rib).sin();
                if row.rem_euclid(9) == 0
                    && lattice_noise(((at.x + at.z) / pitch) as i64, row) < 0.6
                {
                    c * shade
                } else {
                    base * shade
                }
            }
        }
        .clamp(Vec3::ZERO, Vec3::ONE)
    }

    /// The albedo at a point given in the SMPL-X rest frame (T-pose, facing +Z, floor at y = −1.3).
    pub fn paint(&self, rest: Vec3) -> Vec3 {
        let (x, y, z) = (rest.x.abs(), rest.y, rest.z);
        // Head: hair on the crown and down the back, the face and ears in skin.
        if y > 0.22 && x < 0.12 {
            let crown = y > 0.40
                || (z < -0.01 && y > 0.40 - self.hair.1 && y > 0.2)
                || (y > 0.36 && z < 0.06);
            return if crown { self.hair.0 } else { self.skin };
        }
        if y < -1.21 {
            return self.shoes;
        }
        // Arms beyond the shoulders: sleeve, then skin; hands always skin.
        if x > 0.19 && y > -0.1 {
            let sleeve_end = 0.22 + 0.5 * self.shirt.2;
            return if x < sleeve_end && x < 0.68 {
                Self::pattern(self.shirt.0, self.shirt.1, rest)
            } else {
                self.skin
            };
        }
        if y > -0.38 {
            // Torso: the shirt; a print on the chest, front only.
            if let Some((c, radius)) = self.print {
                if z > 0.0 && Vec3::new(rest.x, y + 0.05, 0.0).length() < radius {
                    return c;
                }
            }
            // An image print sits higher than the disc, its middle 5 cm above the rest frame's origin.
            if let Some((which, half)) = self.image_print {
                let (u, v) = (
                    (rest.x + half) / (2.0 * half),
                    (0.05 - y + half) / (2.0 * half),
                );
                if z > 0.0 && (0.0..1.0).contains(&u) && (0.0..1.0).contains(&v) {
                    return print_colour(which, u, v);
                }
            }
            return if y > 0.17 {
                self.skin
            } else {
                Self::pattern(self.shirt.0, self.shirt.1, rest)
            };
        }
        // Legs: a dress to the knees, or trousers down to their length.
        if self.dress {
            return if y > -0.82 {
                Self::pattern(self.shirt.0, self.shirt.1, rest)
            } else {
                self.skin
            };
        }
        let hem = -0.45 - 0.75 * self.trousers.2;
        if y > hem {
            Self::pattern(self.trousers.0, self.trousers.1, rest)
        } else {
            self.skin
        }
    }
}

/// A rendered front/back pair with the front mask (the GAN's input) and the back mask.
#[derive(Clone, Debug)]
pub struct Pair {
    /// Front view.
    pub front: RgbaImage,
    /// Back view (as seen from behind).
    pub back: RgbaImage,
    /// Front silhouette (255 inside).
    pub mask: RgbaImage,
    /// Back silhouette.
    pub back_mask: RgbaImage,
    /// The orthographic frame of both views (for projecting them back onto the mesh).
    pub frame: Frame,
}

/// Renders one body (posed `positions`, the same vertices at rest in `rest`) in `outfit`, `size` × `size`.
///
/// # Errors
/// [`Error::MeshShape`] when `rest` and `positions` differ in length or a triangle indexes past them.
pub fn render_pair(
    positions: &[Vec3],
    rest: &[Vec3],
    triangles: &[[u32; 3]],
    outfit: &Outfit,
    size: u32,
) -> Result<Pair> {
    if positions.len() != rest.len()
        || triangles
            .iter()
            .flatten()
            .any(|&i| i as usize >= positions.len())
    {
        return Err(Error::MeshShape(
            "posed positions, rest positions and triangles",
        ));
    }
    let frame = Frame::fit(positions, size, 0.03);
    let colour = |t: u32, b: [f32; 3]| {
        let tri = triangles[t as usize];
        let at = (0..3).map(|k| rest[tri[k] as usize] * b[k]).sum::<Vec3>();
        outfit.paint(at)
    };
    let f = render(
        positions,
        triangles,
        &frame,
        View::Front,
        Shading::Lit,
        &colour,
    );
    let b = render(
        positions,
        triangles,
        &frame,
        View::Back,
        Shading::Lit,
        &colour,
    );
    Ok(Pair {
        front: f.image,
        back: b.image,
        mask: f.mask,
        back_mask: b.mask,
        frame,
    })
}

/// `img` mirrored left–right: the front view as a view from behind (in the same frame) sees it. The front's
/// mask mirrored is where the back view shows the body; the front mirrored is the simplest guess of the back.
pub fn mirrored(img: &RgbaImage) -> RgbaImage {
    let w = img.width();
    RgbaImage::from_fn(w, img.height(), |x, y| *img.get_pixel(w - 1 - x, y))
}

/// `img` kept inside `mask` (255 inside), the background transparent black: a prediction only paints the body.
pub fn masked(img: &RgbaImage, mask: &RgbaImage) -> RgbaImage {
    let mut out = img.clone();
    for (p, m) in out.pixels_mut().zip(mask.pixels()) {
        if m.0[0] == 0 {
            *p = manikin_io::Rgba([0, 0, 0, 0]);
        }
    }
    out
}

/// `back` with no pixel more colourful than the front: each pixel's chroma (its distance from grey, Y/Cb/Cr
/// of BT.601) is scaled down to at most the 95th percentile of the chroma inside `mask` on `front`. A back
/// predicted from a grey photo stays grey; one from a colourful photo keeps its colours. `back` unchanged when
/// the mask is empty.
///
/// ```
/// use manikin_io::{Rgba, RgbaImage};
/// use manikin_texgan::dataset::limit_chroma;
/// let grey = RgbaImage::from_pixel(8, 8, Rgba([90, 90, 90, 255]));
/// let mask = RgbaImage::from_pixel(8, 8, Rgba([255, 255, 255, 255]));
/// let noisy = RgbaImage::from_pixel(8, 8, Rgba([200, 40, 160, 255]));
/// let p = limit_chroma(&noisy, &grey, &mask).get_pixel(0, 0).0;
/// assert!(p[0].abs_diff(p[1]) <= 1 && p[1].abs_diff(p[2]) <= 1, "{p:?}");
/// // A front as colourful as the back leaves it as it is.
/// assert_eq!(limit_chroma(&noisy, &noisy, &mask), noisy);
/// ```
pub fn limit_chroma(back: &RgbaImage, front: &RgbaImage, mask: &RgbaImage) -> RgbaImage {
    let split = |p: [u8; 4]| {
        let [r, g, b] = [p[0], p[1], p[2]].map(f32::from);
        let y = 0.299 * r + 0.587 * g + 0.114 * b;
        (y, b - y, r - y)
    };
    let mut chroma: Vec<f32> = front
        .pixels()
        .zip(mask.pixels())
        .filter(|(_, m)| m.0[0] > 127)
        .map(|(p, _)| {
            let (_, cb, cr) = split(p.0);
            cb.hypot(cr)
        })
        .collect();
    if chroma.is_empty() {
        return back.clone();
    }
    chroma.sort_by(f32::total_cmp);
    let limit = chroma[(chroma.len() - 1) * 95 / 100];
    let mut out = back.clone();
    for p in out.pixels_mut() {
        let (y, cb, cr) = split(p.0);
        let m = cb.hypot(cr);
        if m > limit {
            let k = limit / m;
            let (cb, cr) = (cb * k, cr * k);
            let (r, b) = (y + cr, y + cb);
            let g = (y - 0.299 * r - 0.114 * b) / 0.587;
            let q = |v: f32| v.round().clamp(0.0, 255.0) as u8;
            p.0 = [q(r), q(g), q(b), p.0[3]];
        }
    }
    out
}

/// A data-set split.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// Training.
    Train,
    /// Validation.
    Val,
    /// Test: garments never seen in training.
    Test,
}

impl Split {
    /// The folder name.
    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Val => "val",
            Split::Test => "test",
        }
    }

    /// The split of a garment: 70 % train, 10 % val, 20 % test, by garment, so test garments are unseen.
    pub fn of_garment(garment: u32) -> Self {
        match garment % 10 {
            7 => Split::Val,
            8 | 9 => Split::Test,
            _ => Split::Train,
        }
    }
}

/// Writes a pair as `dir/SPLIT/{front,back,mask}/NAME.png` (atomically).
///
/// # Errors
/// [`Error::Io`] when a folder cannot be created or an image cannot be encoded or written.
pub fn write_pair(dir: &Path, split: Split, name: &str, pair: &Pair) -> Result<()> {
    for (kind, img) in [
        ("front", &pair.front),
        ("back", &pair.back),
        ("mask", &pair.mask),
    ] {
        let d = dir.join(split.name()).join(kind);
        std::fs::create_dir_all(&d).map_err(|e| manikin_io::Error::Io {
            path: d.clone(),
            source: e,
        })?;
        manikin_io::image::write_png(d.join(format!("{name}.png")), img)?;
    }
    Ok(())
}

/// One sample read back: its name and the three images.
#[derive(Clone, Debug)]
pub struct Sample {
    /// File stem.
    pub name: String,
    /// Front view.
    pub front: RgbaImage,
    /// Back view.
    pub back: RgbaImage,
    /// Binary mask.
    pub mask: RgbaImage,
}

/// Reads every sample of `dir/SPLIT`, checking that each front has its back and mask, that sizes agree and that
/// masks are binary (0 or 255 in the red channel).
///
/// # Errors
/// [`Error::Io`] when a folder cannot be listed or an image cannot be read or decoded; [`Error::DataSet`] when a
/// front has no back or mask (or the other way round) or a mask is not binary; [`Error::ImageSize`] when a pair's
/// images differ in size.
pub fn read_split(dir: &Path, split: Split) -> Result<Vec<Sample>> {
    let base = dir.join(split.name());
    let list = |kind: &str| -> Result<Vec<String>> {
        let d = base.join(kind);
        let mut names: Vec<String> = std::fs::read_dir(&d)
            .map_err(|e| manikin_io::Error::Io {
                path: d.clone(),
                source: e,
            })?
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                e.file_name()
                    .to_str()
                    .and_then(|n| n.strip_suffix(".png"))
                    .map(str::to_string)
            })
            .collect();
        names.sort();
        Ok(names)
    };
    let fronts = list("front")?;
    let (backs, masks) = (list("back")?, list("mask")?);
    for (kind, others) in [("back", &backs), ("mask", &masks)] {
        if let Some(n) = fronts.iter().find(|n| !others.contains(n)) {
            return Err(Error::DataSet {
                path: base.join("front"),
                message: format!("{n}.png has no partner in {kind}/"),
            });
        }
        if let Some(n) = others.iter().find(|n| !fronts.contains(n)) {
            return Err(Error::DataSet {
                path: base.join(kind),
                message: format!("{n}.png has no front"),
            });
        }
    }
    let path = |kind: &str, n: &str| -> PathBuf { base.join(kind).join(format!("{n}.png")) };
    fronts
        .iter()
        .map(|n| {
            let front = manikin_io::image::read_rgba8(path("front", n))?;
            let back = manikin_io::image::read_rgba8(path("back", n))?;
            let mask = manikin_io::image::read_rgba8(path("mask", n))?;
            if back.dimensions() != front.dimensions() || mask.dimensions() != front.dimensions() {
                return Err(Error::ImageSize {
                    what: format!("pair {n}: back and mask"),
                    expected: format!("{:?} (the front's)", front.dimensions()),
                    got: format!("{:?} and {:?}", back.dimensions(), mask.dimensions()),
                });
            }
            if let Some(p) = mask.pixels().find(|p| p.0[0] != 0 && p.0[0] != 255) {
                return Err(Error::DataSet {
                    path: path("mask", n),
                    message: format!("the mask is not binary (value {})", p.0[0]),
                });
            }
            Ok(Sample {
                name: n.clone(),
                front,
                back,
                mask,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn richer_cloth_is_deterministic_varied_and_in_range() {
        let outfits: Vec<Outfit> = (0..60)
            .map(|g| Outfit::new(g, g).richer(u64::from(g)))
            .collect();
        assert_eq!(outfits[7], Outfit::new(7, 7).richer(7), "deterministic");
        let kinds = |f: fn(&Pattern) -> bool| {
            outfits
                .iter()
                .filter(|o| f(&o.shirt.1) || f(&o.trousers.1))
                .count()
        };
        let plaid = kinds(|p| matches!(p, Pattern::Plaid(..)));
        let denim = kinds(|p| matches!(p, Pattern::Denim(..)));
        let knit = kinds(|p| matches!(p, Pattern::Knit(..)));
        let prints = outfits.iter().filter(|o| o.image_print.is_some()).count();
        assert!(
            plaid > 5 && denim > 5 && knit > 5 && prints > 5,
            "{plaid} {denim} {knit} {prints}"
        );
        // Every cloth paints colours in range, and an image print shows on the chest's front only.
        for o in &outfits {
            for i in 0..400 {
                let at = Vec3::new(-0.2 + 0.001 * i as f32, 0.0 - 0.003 * i as f32, 0.1);
                let c = o.paint(at);
                assert!(c.min_element() >= 0.0 && c.max_element() <= 1.0, "{c}");
            }
        }
        let printed = outfits.iter().find(|o| o.image_print.is_some()).unwrap();
        let chest = Vec3::new(0.0, 0.05, 0.12);
        assert_eq!(
            printed.paint(Vec3::new(chest.x, chest.y, -chest.z)),
            Outfit {
                image_print: None,
                ..printed.clone()
            }
            .paint(Vec3::new(chest.x, chest.y, -chest.z)),
            "the back carries no print"
        );
        let (which, _) = printed.image_print.unwrap();
        let at_centre = print_colour(which, 0.5, 0.5);
        assert_eq!(
            printed.paint(chest),
            at_centre,
            "the print's middle on the chest"
        );
    }

    /// A closed box standing in for a body (rest = posed).
    fn cuboid() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let p: Vec<Vec3> = (0..8)
            .map(|i| {
                Vec3::new(
                    if i & 1 == 0 { -0.2 } else { 0.2 },
                    if i & 2 == 0 { -1.2 } else { 0.3 },
                    if i & 4 == 0 { -0.1 } else { 0.1 },
                )
            })
            .collect();
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let t = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        (p, t)
    }

    #[test]
    fn pairs_round_trip_through_the_folder_layout_with_checks() {
        let (p, t) = cuboid();
        let outfit = Outfit {
            shirt: (Vec3::new(0.1, 0.2, 0.8), Pattern::Plain, 1.0),
            print: Some((Vec3::new(1.0, 0.0, 0.0), 0.08)),
            ..Outfit::new(3, 1)
        };
        let pair = render_pair(&p, &p, &t, &outfit, 32).unwrap();
        // The red print is on the front only.
        let red = |img: &RgbaImage| {
            img.pixels()
                .filter(|x| x.0[0] > 150 && x.0[1] < 60 && x.0[2] < 60)
                .count()
        };
        assert!(
            red(&pair.front) > 0 && red(&pair.back) == 0,
            "{} {}",
            red(&pair.front),
            red(&pair.back)
        );
        let dir = std::env::temp_dir().join(format!("texgan_ds_{}", std::process::id()));
        write_pair(&dir, Split::Train, "a", &pair).unwrap();
        write_pair(&dir, Split::Train, "b", &pair).unwrap();
        assert_eq!(read_split(&dir, Split::Train).unwrap().len(), 2);
        std::fs::remove_file(dir.join("train/back/b.png")).unwrap();
        assert!(
            matches!(read_split(&dir, Split::Train), Err(Error::DataSet { message, .. }) if message.contains("no partner"))
        );
        let mut grey = pair.mask.clone();
        grey.put_pixel(0, 0, manikin_io::Rgba([128, 128, 128, 255]));
        manikin_io::image::write_png(dir.join("train/mask/a.png"), &grey).unwrap();
        manikin_io::image::write_png(dir.join("train/back/b.png"), &RgbaImage::new(8, 8)).unwrap();
        let err = read_split(&dir, Split::Train).unwrap_err().to_string();
        assert!(
            err.contains("not binary") || err.contains("sizes differ"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn test_garments_are_never_trained_on() {
        let test: Vec<u32> = (0..100)
            .filter(|&g| Split::of_garment(g) == Split::Test)
            .collect();
        assert_eq!(test.len(), 20);
        assert!(test.iter().all(|&g| Split::of_garment(g) != Split::Train));
    }
}
