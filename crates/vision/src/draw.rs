//! Pictures of what was found: the mask tinted over the photo, the skeleton, hands and face drawn on top.

use image::{Rgba, RgbaImage};

use crate::{Landmark, Person};

/// BlazePose bones drawn as lines (landmark index pairs).
const BONES: [(usize, usize); 20] = [
    (11, 12),
    (11, 13),
    (13, 15),
    (12, 14),
    (14, 16),
    (11, 23),
    (12, 24),
    (23, 24),
    (23, 25),
    (25, 27),
    (24, 26),
    (26, 28),
    (27, 29),
    (29, 31),
    (27, 31),
    (28, 30),
    (30, 32),
    (28, 32),
    (0, 2),
    (0, 5),
];
/// Hand bones (OpenPose hand order): five fingers from the wrist.
const HAND_BONES: [(usize, usize); 20] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 4),
    (0, 5),
    (5, 6),
    (6, 7),
    (7, 8),
    (0, 9),
    (9, 10),
    (10, 11),
    (11, 12),
    (0, 13),
    (13, 14),
    (14, 15),
    (15, 16),
    (0, 17),
    (17, 18),
    (18, 19),
    (19, 20),
];
const LEFT: Rgba<u8> = Rgba([255, 160, 0, 255]);
const RIGHT: Rgba<u8> = Rgba([0, 200, 255, 255]);
const CENTRE: Rgba<u8> = Rgba([255, 255, 255, 255]);
const FACE: Rgba<u8> = Rgba([120, 255, 120, 255]);

/// The photo with every person's mask tinted and their landmarks, hands and face drawn (left side orange,
/// right side blue, as seen by the person).
pub fn overlay(photo: &RgbaImage, people: &[Person]) -> RgbaImage {
    let mut out = photo.clone();
    let tint = [80.0, 255.0, 120.0];
    for person in people {
        for (x, y, p) in out.enumerate_pixels_mut() {
            let m = 0.45 * person.mask.at(x, y);
            for c in 0..3 {
                p[c] = (p[c] as f32 * (1.0 - m) + tint[c] * m).round() as u8;
            }
        }
    }
    let thick = ((photo.width().max(photo.height()) as f32) / 300.0)
        .ceil()
        .max(1.0);
    for person in people {
        let l = &person.landmarks;
        for &(a, b) in &BONES {
            let colour = side_colour(a.min(b), b.max(a));
            line(&mut out, &l[a], &l[b], thick, colour);
        }
        for (i, p) in l.iter().enumerate() {
            dot(&mut out, p.x, p.y, thick * 1.6, side_colour(i, i));
        }
        for (hand, colour) in [(&person.left_hand, LEFT), (&person.right_hand, RIGHT)] {
            if let Some(h) = hand {
                for &(a, b) in &HAND_BONES {
                    line(
                        &mut out,
                        &h.points[a],
                        &h.points[b],
                        (thick * 0.6).max(1.0),
                        colour,
                    );
                }
            }
        }
        if let Some(face) = &person.face {
            for p in &face.points {
                dot(&mut out, p.x, p.y, (thick * 0.4).max(0.7), FACE);
            }
        }
    }
    out
}

/// Odd BlazePose indices from 1 are the person's left, even ones the right (0, the nose, is neither).
fn side_colour(a: usize, b: usize) -> Rgba<u8> {
    match (a, b) {
        (0, _) | (11, 12) | (23, 24) => CENTRE,
        (a, _) if a % 2 == 1 => LEFT,
        _ => RIGHT,
    }
}

fn dot(img: &mut RgbaImage, x: f32, y: f32, radius: f32, colour: Rgba<u8>) {
    let r = radius.ceil() as i64;
    for dy in -r..=r {
        for dx in -r..=r {
            if ((dx * dx + dy * dy) as f32) <= radius * radius {
                put(img, x as i64 + dx, y as i64 + dy, colour);
            }
        }
    }
}

fn line(img: &mut RgbaImage, a: &Landmark, b: &Landmark, thick: f32, colour: Rgba<u8>) {
    let steps = (a.x - b.x).hypot(a.y - b.y).ceil().clamp(1.0, 8192.0) as usize;
    for i in 0..=steps {
        let t = i as f32 / steps as f32;
        dot(
            img,
            a.x + (b.x - a.x) * t,
            a.y + (b.y - a.y) * t,
            thick / 2.0,
            colour,
        );
    }
}

fn put(img: &mut RgbaImage, x: i64, y: i64, colour: Rgba<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, colour);
    }
}
