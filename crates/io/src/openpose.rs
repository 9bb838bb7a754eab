//! OpenPose JSON keypoints (`--write_json` output): per person, BODY_25 (or COCO) body, 21 + 21 hand and 70 face
//! keypoints as `x, y, confidence` triples in pixels.

use serde::Deserialize;

use crate::error::format_error;
use crate::{Error, Result};

/// One detected person. Missing parts are empty.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Person {
    /// Body keypoints `[x, y, confidence]` (25 for BODY_25).
    pub body: Vec<[f32; 3]>,
    /// Left-hand keypoints (21).
    pub left_hand: Vec<[f32; 3]>,
    /// Right-hand keypoints (21).
    pub right_hand: Vec<[f32; 3]>,
    /// Face keypoints (70).
    pub face: Vec<[f32; 3]>,
}

/// The people of one OpenPose frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Keypoints {
    /// Everyone detected, in OpenPose's order.
    pub people: Vec<Person>,
}

#[derive(Deserialize)]
struct RawFrame {
    #[serde(default)]
    people: Vec<RawPerson>,
}

#[derive(Deserialize)]
struct RawPerson {
    #[serde(default)]
    pose_keypoints_2d: Vec<f32>,
    #[serde(default)]
    hand_left_keypoints_2d: Vec<f32>,
    #[serde(default)]
    hand_right_keypoints_2d: Vec<f32>,
    #[serde(default)]
    face_keypoints_2d: Vec<f32>,
}

impl Keypoints {
    /// Parses OpenPose JSON. Fails on malformed JSON, arrays whose length is not a multiple of 3, and
    /// non-finite or negative-confidence values.
    ///
    /// # Errors
    /// [`Error::Format`] on malformed JSON; [`Error::Shape`] on a keypoint array whose length is not a multiple of
    /// 3; [`Error::Value`] on a non-finite value or a negative confidence.
    ///
    /// ```
    /// let k = manikin_io::openpose::Keypoints::parse(r#"{"version":1.3,"people":[{"pose_keypoints_2d":[10,20,0.9]}]}"#)?;
    /// assert_eq!(k.people[0].body[0], [10.0, 20.0, 0.9]);
    /// # Ok::<(), manikin_io::Error>(())
    /// ```
    pub fn parse(json: &str) -> Result<Self> {
        let raw: RawFrame =
            serde_json::from_str(json).map_err(|e| format_error("OpenPose JSON", e.to_string()))?;
        let people = raw
            .people
            .into_iter()
            .enumerate()
            .map(|(i, p)| {
                Ok(Person {
                    body: triples(&p.pose_keypoints_2d, i, "pose_keypoints_2d")?,
                    left_hand: triples(&p.hand_left_keypoints_2d, i, "hand_left_keypoints_2d")?,
                    right_hand: triples(&p.hand_right_keypoints_2d, i, "hand_right_keypoints_2d")?,
                    face: triples(&p.face_keypoints_2d, i, "face_keypoints_2d")?,
                })
            })
            .collect::<Result<_>>()?;
        Ok(Self { people })
    }

    /// The keypoints as OpenPose JSON (`version` 1.3, flat `x, y, confidence` arrays per part), which
    /// [`Keypoints::parse`] reads back.
    ///
    /// ```
    /// use manikin_io::openpose::{Keypoints, Person};
    /// let k = Keypoints { people: vec![Person { body: vec![[10.0, 20.0, 0.9]], ..Default::default() }] };
    /// assert_eq!(Keypoints::parse(&k.to_json())?, k);
    /// # Ok::<(), manikin_io::Error>(())
    /// ```
    pub fn to_json(&self) -> String {
        let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
        let people: Vec<serde_json::Value> = self
            .people
            .iter()
            .map(|p| {
                serde_json::json!({
                    "person_id": [-1],
                    "pose_keypoints_2d": flat(&p.body),
                    "face_keypoints_2d": flat(&p.face),
                    "hand_left_keypoints_2d": flat(&p.left_hand),
                    "hand_right_keypoints_2d": flat(&p.right_hand),
                })
            })
            .collect();
        serde_json::json!({ "version": 1.3, "people": people }).to_string()
    }

    /// Reads an OpenPose `.json` file.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read (or is not UTF-8); otherwise as [`Keypoints::parse`].
    pub fn read(path: impl AsRef<std::path::Path>) -> Result<Self> {
        use crate::error::IoContext;
        let path = path.as_ref();
        Self::parse(&std::fs::read_to_string(path).at(path)?)
    }
}

fn triples(v: &[f32], person: usize, key: &str) -> Result<Vec<[f32; 3]>> {
    let what = || format!("person {person} {key}");
    if !v.len().is_multiple_of(3) {
        return Err(Error::Shape {
            what: what(),
            expected: "a multiple of 3 values".into(),
            got: v.len().to_string(),
        });
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(Error::Value {
            what: what(),
            message: format!("value {i} is not finite"),
        });
    }
    let out: Vec<[f32; 3]> = v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    if let Some(i) = out.iter().position(|p| p[2] < 0.0) {
        return Err(Error::Value {
            what: what(),
            message: format!("keypoint {i} has a negative confidence"),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_all_parts_and_rejects_bad_arrays() {
        let json = r#"{"version":1.3,"people":[{"person_id":[-1],"pose_keypoints_2d":[1,2,0.5,3,4,0],
            "hand_left_keypoints_2d":[5,6,1],"hand_right_keypoints_2d":[],"face_keypoints_2d":[7,8,0.25]}]}"#;
        let k = Keypoints::parse(json).unwrap();
        assert_eq!(k.people.len(), 1);
        assert_eq!(k.people[0].body, vec![[1.0, 2.0, 0.5], [3.0, 4.0, 0.0]]);
        assert_eq!(k.people[0].left_hand.len(), 1);
        assert!(k.people[0].right_hand.is_empty());
        assert!(Keypoints::parse(r#"{"people":[]}"#)
            .unwrap()
            .people
            .is_empty());
        assert!(matches!(
            Keypoints::parse(r#"{"people":[{"pose_keypoints_2d":[1,2]}]}"#),
            Err(Error::Shape { .. })
        ));
        assert!(matches!(
            Keypoints::parse(r#"{"people":[{"pose_keypoints_2d":[1,2,-1]}]}"#),
            Err(Error::Value { .. })
        ));
        assert!(matches!(
            Keypoints::parse("{not json"),
            Err(Error::Format { .. })
        ));
    }
}
