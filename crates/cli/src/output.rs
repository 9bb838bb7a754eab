//! Writing results: folders created, files written atomically, JSON pretty-printed.

use std::path::Path;

use anyhow::{Context, Result};

/// Creates `dir` and its parents.
pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))
}

/// Creates the folder `path` goes into.
pub fn create_parent(path: &Path) -> Result<()> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => create_dir(dir),
        None => Ok(()),
    }
}

/// Writes `value` as pretty JSON to `path` atomically.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<()> {
    create_parent(path)?;
    let text = serde_json::to_string_pretty(value).context("serialising JSON")?;
    manikin::io::write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// Writes a PNG to `path` atomically.
pub fn write_png(path: &Path, img: &manikin::io::RgbaImage) -> Result<()> {
    create_parent(path)?;
    manikin::io::image::write_png(path, img)?;
    Ok(())
}

/// A progress bar of `len` steps in the house style.
pub fn bar(len: u64) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:30} {pos}/{len} {msg} [{elapsed}, eta {eta}]",
        )
        .expect("template"),
    );
    bar
}

/// `result` of reading `path`, its error naming the file once (readers name it for I/O errors, not always for
/// what is wrong inside).
pub fn reading<T, E: std::fmt::Display>(path: &Path, result: Result<T, E>) -> Result<T> {
    result.map_err(|e| {
        let (message, name) = (e.to_string(), path.display().to_string());
        if message.contains(&name) {
            anyhow::anyhow!(message)
        } else {
            anyhow::anyhow!("{name}: {message}")
        }
    })
}
