//! The real UTKinect-Action3D skeleton files, for users who have them: `joints/joints_sXX_eYY.txt` (a frame
//! number, then 20 × (x, y, z) per line) and `actionLabel.txt` (per sequence, `action: start end` in **frame
//! numbers**, not row indices; `NaN` marks an invalid segment).

use std::path::Path;

use glam::DVec3;

use crate::classify::Sequence;
use crate::error::value_error;
use crate::library::Action;
use crate::Result;

/// A joints file: frame number and the 20 positions of each line.
type Frames = Vec<(u64, Vec<DVec3>)>;

/// Reads every labelled segment under `dir` (which holds `actionLabel.txt` and `joints/`). Positions are turned
/// from the sensor's frame (x to the sensor's left, person facing −Z) into this crate's (facing +Z, left +X):
/// a half turn about Y.
///
/// # Errors
/// [`Error::Io`](crate::Error::Io) when `actionLabel.txt` or a joints file cannot be read;
/// [`Error::Value`](crate::Error::Value) (naming file and line) on a malformed label line (an action before any
/// sequence, an unknown action, bad frame numbers, a sequence name that is not `sXX_eYY`) or a joints line that is
/// not a frame number and 60 finite coordinates.
pub fn load(dir: impl AsRef<Path>) -> Result<Vec<Sequence>> {
    let dir = dir.as_ref();
    let labels_path = dir.join("actionLabel.txt");
    let labels = std::fs::read_to_string(&labels_path).map_err(|e| manikin_io::Error::Io {
        path: labels_path.clone(),
        source: e,
    })?;
    let mut out = Vec::new();
    let mut current: Option<(String, Frames)> = None;
    for (n, line) in labels.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let bad = |m: &str| {
            value_error(
                format!("{}:{}", labels_path.display(), n + 1),
                m.to_string(),
            )
        };
        if let Some((name, rest)) = line.split_once(':') {
            let Some((seq, frames)) = current.as_ref() else {
                return Err(bad("an action before any sequence name"));
            };
            let action = Action::from_label(name.trim())
                .ok_or_else(|| bad(&format!("unknown action `{}`", name.trim())))?;
            let nums: Vec<&str> = rest.split_whitespace().collect();
            if nums.len() != 2 {
                return Err(bad("expected `action: start end`"));
            }
            if nums.iter().any(|s| s.eq_ignore_ascii_case("nan")) {
                continue;
            }
            let (start, end): (u64, u64) = (
                nums[0]
                    .parse()
                    .map_err(|_| bad("start is not a frame number"))?,
                nums[1]
                    .parse()
                    .map_err(|_| bad("end is not a frame number"))?,
            );
            let subject: u32 = seq
                .strip_prefix('s')
                .and_then(|s| s.split('_').next())
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| bad(&format!("sequence name `{seq}` is not sXX_eYY")))?;
            let picked: Vec<Vec<DVec3>> = frames
                .iter()
                .filter(|(f, _)| (start..=end).contains(f))
                .map(|(_, p)| p.clone())
                .collect();
            if picked.len() >= 2 {
                out.push(Sequence {
                    subject,
                    action,
                    frames: picked,
                });
            }
        } else {
            let path = dir.join("joints").join(format!("joints_{line}.txt"));
            current = Some((line.to_string(), read_joints(&path)?));
        }
    }
    Ok(out)
}

/// One joints file: `(frame number, 20 positions)` per line.
fn read_joints(path: &Path) -> Result<Frames> {
    let text = std::fs::read_to_string(path).map_err(|e| manikin_io::Error::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let mut frames = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|s| s.parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| value_error(format!("{}:{}", path.display(), n + 1), "not a number"))?;
        if v.is_empty() {
            continue;
        }
        if v.len() != 61 || v.iter().any(|x| !x.is_finite()) || v[0] < 0.0 {
            return Err(value_error(
                format!("{}:{}", path.display(), n + 1),
                format!(
                    "expected a frame number and 60 finite coordinates, got {} values",
                    v.len()
                ),
            ));
        }
        let p = v[1..]
            .chunks_exact(3)
            .map(|c| DVec3::new(-c[0], c[1], -c[2]))
            .collect();
        frames.push((v[0] as u64, p));
    }
    Ok(frames)
}
