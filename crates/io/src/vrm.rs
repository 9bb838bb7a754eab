//! VRM 1.0 (`VRMC_vrm`): a glTF 2.0 avatar with its humanoid bones, expressions and licence named, as VRoid,
//! VSeeFace, UniVRM and three-vrm read it. The file is the GLB of a [`Document`] whose JSON carries the
//! extension; what the bones and morph targets mean comes from the caller.

use crate::gltf::{glb_bytes_with, Document};
use crate::{Error, Result};

/// The avatar's meta block: who made it and what others may do with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Meta {
    /// The avatar's name.
    pub name: String,
    /// Its version.
    pub version: String,
    /// Authors (at least one).
    pub authors: Vec<String>,
    /// Free text shown with the avatar (say what is synthetic here).
    pub copyright: String,
    /// Who may act as the avatar: `onlyAuthor`, `onlySeparatelyLicensedPerson` or `everyone`.
    pub avatar_permission: String,
    /// `personalNonProfit`, `personalProfit` or `corporation`.
    pub commercial_usage: String,
    /// `prohibited`, `allowModification` or `allowModificationRedistribution`.
    pub modification: String,
    /// May the file be passed on.
    pub allow_redistribution: bool,
    /// `required` or `unnecessary`.
    pub credit_notation: String,
}

impl Default for Meta {
    fn default() -> Self {
        Self {
            name: "avatar".into(),
            version: "1".into(),
            authors: vec!["manikin".into()],
            copyright: String::new(),
            avatar_permission: "everyone".into(),
            commercial_usage: "corporation".into(),
            modification: "allowModificationRedistribution".into(),
            allow_redistribution: true,
            credit_notation: "unnecessary".into(),
        }
    }
}

/// An expression: morph targets of the mesh, each with a weight, driven together.
#[derive(Clone, Debug, PartialEq)]
pub struct Expression {
    /// A VRM preset (`happy`, `aa`, `blink`, …) or a custom name.
    pub name: String,
    /// Whether `name` is one of VRM's presets ([`PRESETS`]).
    pub preset: bool,
    /// `(morph target index, weight 0–1)`.
    pub binds: Vec<(usize, f32)>,
}

/// VRM 1.0's expression presets.
pub const PRESETS: [&str; 18] = [
    "happy",
    "angry",
    "sad",
    "relaxed",
    "surprised",
    "aa",
    "ih",
    "ou",
    "ee",
    "oh",
    "blink",
    "blinkLeft",
    "blinkRight",
    "lookUp",
    "lookDown",
    "lookLeft",
    "lookRight",
    "neutral",
];

/// Humanoid bones VRM 1.0 requires.
pub const REQUIRED_BONES: [&str; 15] = [
    "hips",
    "spine",
    "head",
    "leftUpperArm",
    "leftLowerArm",
    "leftHand",
    "rightUpperArm",
    "rightLowerArm",
    "rightHand",
    "leftUpperLeg",
    "leftLowerLeg",
    "leftFoot",
    "rightUpperLeg",
    "rightLowerLeg",
    "rightFoot",
];

/// What makes a glTF document a VRM avatar.
#[derive(Clone, Debug, PartialEq)]
pub struct Vrm {
    /// The meta block.
    pub meta: Meta,
    /// `(VRM humanoid bone name, joint index in the document's skeleton)`.
    pub bones: Vec<(String, usize)>,
    /// Expressions over the document's morph targets.
    pub expressions: Vec<Expression>,
}

/// The `.vrm` bytes of `doc` with `vrm`'s extension. The document should stand as VRM asks: T-pose rest, feet
/// on y = 0, facing +Z.
///
/// # Errors
/// [`Error::Value`] when a required humanoid bone is missing, a bone names a joint past the skeleton or is
/// given twice, an expression binds a morph target the mesh lacks or a weight outside 0–1, a preset name is not
/// a preset, or the meta block has no author; the errors of [`crate::gltf::glb_bytes`].
pub fn vrm_bytes(doc: &Document, vrm: &Vrm) -> Result<Vec<u8>> {
    let bad = |message: String| Error::Value {
        what: "VRM".into(),
        message,
    };
    if let Some(b) = REQUIRED_BONES
        .iter()
        .find(|b| !vrm.bones.iter().any(|(n, _)| n == *b))
    {
        return Err(bad(format!("the required humanoid bone {b} is not mapped")));
    }
    for (i, (name, j)) in vrm.bones.iter().enumerate() {
        if *j >= doc.skeleton.len() {
            return Err(bad(format!(
                "bone {name} is joint {j}, the skeleton has {}",
                doc.skeleton.len()
            )));
        }
        if vrm.bones[..i].iter().any(|(n, k)| n == name || k == j) {
            return Err(bad(format!("bone {name} (joint {j}) is mapped twice")));
        }
    }
    for e in &vrm.expressions {
        if e.preset && !PRESETS.contains(&e.name.as_str()) {
            return Err(bad(format!("{} is not a VRM expression preset", e.name)));
        }
        if let Some((m, w)) = e
            .binds
            .iter()
            .find(|(m, w)| *m >= doc.morphs.len() || !(0.0..=1.0).contains(w))
        {
            return Err(bad(format!(
                "expression {} binds morph target {m} with weight {w} ({} targets, weights 0–1)",
                e.name,
                doc.morphs.len()
            )));
        }
    }
    if vrm.meta.authors.iter().all(|a| a.trim().is_empty()) {
        return Err(bad("the meta block needs an author".into()));
    }
    glb_bytes_with(doc, |root| {
        // Joint j is the skin's j-th joint node; the morph targets belong to the mesh's node.
        let joints: Vec<u64> = root["skins"][0]["joints"]
            .as_array()
            .map(|a| a.iter().filter_map(|v| v.as_u64()).collect())
            .unwrap_or_default();
        let mesh_node = root["nodes"]
            .as_array()
            .and_then(|n| n.iter().position(|node| node.get("mesh").is_some()))
            .ok_or_else(|| bad("the document has no mesh node".into()))?;
        let mut human_bones = serde_json::Map::new();
        for (name, j) in &vrm.bones {
            let node = joints
                .get(*j)
                .ok_or_else(|| bad(format!("joint {j} is not in the skin")))?;
            human_bones.insert(name.clone(), serde_json::json!({ "node": node }));
        }
        let expression = |e: &Expression| {
            serde_json::json!({
                "morphTargetBinds": e.binds.iter().map(|&(m, w)| serde_json::json!({
                    "node": mesh_node, "index": m, "weight": w
                })).collect::<Vec<_>>(),
                "isBinary": false,
                "overrideBlink": "none",
                "overrideLookAt": "none",
                "overrideMouth": "none",
            })
        };
        let group = |preset: bool| -> serde_json::Map<String, serde_json::Value> {
            vrm.expressions
                .iter()
                .filter(|e| e.preset == preset)
                .map(|e| (e.name.clone(), expression(e)))
                .collect()
        };
        let m = &vrm.meta;
        let extension = serde_json::json!({
            "specVersion": "1.0",
            "meta": {
                "name": m.name,
                "version": m.version,
                "authors": m.authors,
                "copyrightInformation": m.copyright,
                "licenseUrl": "https://vrm.dev/licenses/1.0/",
                "avatarPermission": m.avatar_permission,
                "allowExcessivelyViolentUsage": false,
                "allowExcessivelySexualUsage": false,
                "commercialUsage": m.commercial_usage,
                "allowPoliticalOrReligiousUsage": false,
                "allowAntisocialOrHateUsage": false,
                "creditNotation": m.credit_notation,
                "allowRedistribution": m.allow_redistribution,
                "modification": m.modification,
            },
            "humanoid": { "humanBones": human_bones },
            "expressions": { "preset": group(true), "custom": group(false) },
        });
        let obj = root
            .as_object_mut()
            .ok_or_else(|| bad("the glTF root is not an object".into()))?;
        let used = obj
            .entry("extensionsUsed")
            .or_insert_with(|| serde_json::json!([]));
        if let Some(list) = used.as_array_mut() {
            list.push("VRMC_vrm".into());
        }
        let ext = obj
            .entry("extensions")
            .or_insert_with(|| serde_json::json!({}));
        ext["VRMC_vrm"] = extension;
        Ok(())
    })
}

/// Writes [`vrm_bytes`] to `path` atomically.
///
/// # Errors
/// As [`vrm_bytes`]; [`Error::Io`] when the file cannot be written.
pub fn write_vrm(path: impl AsRef<std::path::Path>, doc: &Document, vrm: &Vrm) -> Result<()> {
    crate::write_atomic(path, &vrm_bytes(doc, vrm)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incomplete_avatars_are_refused() {
        let doc = Document {
            skeleton: vec![crate::gltf::Joint {
                name: "root".into(),
                parent: None,
                translation: glam::Vec3::ZERO,
                rotation: glam::Quat::IDENTITY,
                scale: glam::Vec3::ONE,
            }],
            ..Default::default()
        };
        let vrm = Vrm {
            meta: Meta::default(),
            bones: vec![("hips".into(), 0)],
            expressions: vec![],
        };
        let err = vrm_bytes(&doc, &vrm).unwrap_err().to_string();
        assert!(err.contains("spine"), "{err}");
        let all: Vec<(String, usize)> = REQUIRED_BONES.iter().map(|b| (b.to_string(), 0)).collect();
        let twice = Vrm {
            bones: all,
            ..vrm.clone()
        };
        assert!(vrm_bytes(&doc, &twice)
            .unwrap_err()
            .to_string()
            .contains("twice"));
        let far: Vec<(String, usize)> = REQUIRED_BONES
            .iter()
            .enumerate()
            .map(|(i, b)| (b.to_string(), i))
            .collect();
        let past = Vrm { bones: far, ..vrm };
        assert!(vrm_bytes(&doc, &past)
            .unwrap_err()
            .to_string()
            .contains("skeleton has 1"));
    }
}
