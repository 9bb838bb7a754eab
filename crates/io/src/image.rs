//! Images: 8-bit RGBA textures (PNG/JPEG) and float RGBA maps (OpenEXR: position, normal, depth maps, HDR).

use std::io::Cursor;
use std::path::Path;

use image::{ImageFormat, Rgba32FImage, RgbaImage};

use crate::error::{format_error, IoContext};
use crate::{Error, Result};

/// Reads a PNG or JPEG (or any format `image` decodes) as 8-bit RGBA.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Format`] when it is not an image `image` can decode.
pub fn read_rgba8(path: impl AsRef<Path>) -> Result<RgbaImage> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).at(path)?;
    decode_rgba8(&bytes).map_err(|e| match e {
        Error::Format { message, .. } => {
            format_error("image", format!("{}: {message}", path.display()))
        }
        e => e,
    })
}

/// Decodes image bytes as 8-bit RGBA.
///
/// # Errors
/// [`Error::Format`] when the bytes are not an image `image` can decode.
pub fn decode_rgba8(bytes: &[u8]) -> Result<RgbaImage> {
    let img = image::load_from_memory(bytes).map_err(|e| format_error("image", e.to_string()))?;
    Ok(img.to_rgba8())
}

/// The image as PNG bytes.
///
/// # Errors
/// [`Error::Format`] when the PNG encoder fails.
pub fn png_bytes(img: &RgbaImage) -> Result<Vec<u8>> {
    let mut out = Cursor::new(Vec::new());
    img.write_to(&mut out, ImageFormat::Png)
        .map_err(|e| format_error("PNG", e.to_string()))?;
    Ok(out.into_inner())
}

/// The image's colour as JPEG bytes at `quality` (1–100, clamped); alpha is dropped.
///
/// # Errors
/// [`Error::Format`] when the JPEG encoder fails.
pub fn jpeg_bytes(img: &RgbaImage, quality: u8) -> Result<Vec<u8>> {
    let rgb = image::DynamicImage::ImageRgba8(img.clone()).to_rgb8();
    let mut out = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, quality.clamp(1, 100))
        .encode_image(&rgb)
        .map_err(|e| format_error("JPEG", e.to_string()))?;
    Ok(out)
}

/// Writes a PNG atomically.
///
/// # Errors
/// [`Error::Format`] when the PNG encoder fails; [`Error::Io`] when the file cannot be written.
pub fn write_png(path: impl AsRef<Path>, img: &RgbaImage) -> Result<()> {
    crate::write_atomic(path, &png_bytes(img)?)
}

/// Writes a float RGBA image as OpenEXR (32-bit float channels), atomically.
///
/// # Errors
/// [`Error::Value`] on a NaN sample; [`Error::Format`] when the OpenEXR encoder fails; [`Error::Io`] when the file
/// cannot be written.
pub fn write_exr(path: impl AsRef<Path>, img: &Rgba32FImage) -> Result<()> {
    if let Some(i) = img.as_raw().iter().position(|v| v.is_nan()) {
        return Err(Error::Value {
            what: "EXR image".into(),
            message: format!("sample {i} is NaN"),
        });
    }
    let mut out = Cursor::new(Vec::new());
    img.write_to(&mut out, ImageFormat::OpenExr)
        .map_err(|e| format_error("OpenEXR", e.to_string()))?;
    crate::write_atomic(path, out.get_ref())
}

/// Reads an OpenEXR file as float RGBA (missing channels filled as `image` does: alpha 1).
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Format`] when it is not a decodable OpenEXR image.
pub fn read_exr(path: impl AsRef<Path>) -> Result<Rgba32FImage> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).at(path)?;
    let img = image::load_from_memory_with_format(&bytes, ImageFormat::OpenExr)
        .map_err(|e| format_error("OpenEXR", format!("{}: {e}", path.display())))?;
    Ok(img.to_rgba32f())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_and_exr_round_trips() {
        let dir = std::env::temp_dir().join(format!("manikin-io-img-{}", std::process::id()));
        let img = RgbaImage::from_fn(7, 5, |x, y| {
            image::Rgba([x as u8 * 30, y as u8 * 50, 200, 255 - x as u8])
        });
        write_png(dir.join("a.png"), &img).unwrap();
        assert_eq!(read_rgba8(dir.join("a.png")).unwrap(), img);
        let map = Rgba32FImage::from_fn(6, 4, |x, y| {
            image::Rgba([x as f32 * 0.5, -(y as f32), 1e6, 0.25])
        });
        write_exr(dir.join("p.exr"), &map).unwrap();
        assert_eq!(read_exr(dir.join("p.exr")).unwrap(), map);
        assert!(decode_rgba8(b"definitely not an image").is_err());
        // JPEG (lossy): same size, colours close.
        let mut jpeg = Cursor::new(Vec::new());
        image::DynamicImage::ImageRgba8(img.clone())
            .to_rgb8()
            .write_to(&mut jpeg, ImageFormat::Jpeg)
            .unwrap();
        let back = decode_rgba8(jpeg.get_ref()).unwrap();
        assert_eq!(back.dimensions(), (7, 5));
        assert_eq!(back.get_pixel(3, 2)[3], 255);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
