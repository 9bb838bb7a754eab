//! The synthetic test models of `client_models`, shared with the GLB benchmark (`benches/io.rs`).

use glam::{Quat, Vec3};
use manikin_io::gltf::{
    top4_weights, Animation, Channel, Document, Interpolation, Joint, MorphTarget, Property,
};
use manikin_io::{Mesh, RgbaImage};

/// A chain of joints along +y with one bending channel per joint.
fn chain(n: usize, step: f32) -> Vec<Joint> {
    (0..n)
        .map(|i| Joint {
            name: format!("j{i}"),
            parent: i.checked_sub(1),
            translation: if i == 0 {
                Vec3::ZERO
            } else {
                Vec3::new(0.0, step, 0.0)
            },
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        })
        .collect()
}

/// A bar of `rings` square rings, skinned to `skeleton` by height.
fn tube(rings: usize, height: f32, joints: usize) -> (Mesh, Vec<f32>) {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for k in 0..rings {
        for (i, (x, z)) in [
            (-0.05f32, -0.05f32),
            (0.05, -0.05),
            (0.05, 0.05),
            (-0.05, 0.05),
        ]
        .into_iter()
        .enumerate()
        {
            positions.push([x, height * k as f32 / (rings - 1) as f32, z]);
            uvs.push([i as f32 / 4.0, k as f32 / (rings - 1) as f32]);
        }
    }
    let mut triangles = Vec::new();
    for k in 0..rings as u32 - 1 {
        for i in 0..4u32 {
            let (a, b, c, d) = (
                4 * k + i,
                4 * k + (i + 1) % 4,
                4 * (k + 1) + (i + 1) % 4,
                4 * (k + 1) + i,
            );
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    let mut dense = vec![0.0f32; positions.len() * joints];
    for (v, p) in positions.iter().enumerate() {
        let y = p[1] / height * (joints - 1) as f32;
        let j = (y.floor() as usize).min(joints - 2);
        let f = (y - j as f32).clamp(0.0, 1.0);
        dense[v * joints + j] = 1.0 - f;
        dense[v * joints + j + 1] = f;
    }
    let mesh = Mesh {
        positions,
        normals: None,
        uvs: Some(uvs),
        triangles,
    };
    let mesh = Mesh {
        normals: Some(mesh.vertex_normals()),
        ..mesh
    };
    (mesh, dense)
}

pub fn bar() -> Document {
    let skeleton = vec![
        Joint {
            name: "root".into(),
            parent: None,
            translation: Vec3::ZERO,
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        },
        Joint {
            name: "mid".into(),
            parent: Some(0),
            translation: Vec3::new(0.0, 0.6, 0.0),
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        },
        Joint {
            name: "tip".into(),
            parent: Some(1),
            translation: Vec3::new(0.0, 0.6, 0.0),
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        },
    ];
    let (mesh, dense) = tube(7, 1.2, 3);
    let bulge = MorphTarget {
        name: "bulge".into(),
        positions: mesh
            .positions
            .iter()
            .map(|p| [p[0] * 0.5, 0.0, p[2] * 0.5])
            .collect(),
    };
    let q = |a: f32| Quat::from_rotation_z(a).to_array();
    let clip = Animation {
        name: "bend".into(),
        channels: vec![
            Channel {
                property: Property::Rotation(1),
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0, 2.0],
                values: [q(0.0), q(0.6), q(0.0)].concat(),
            },
            Channel {
                property: Property::Translation(0),
                interpolation: Interpolation::Step,
                times: vec![0.0, 1.0],
                values: vec![0.0, 0.0, 0.0, 0.1, 0.0, 0.0],
            },
            Channel {
                property: Property::Rotation(2),
                interpolation: Interpolation::CubicSpline,
                times: vec![0.0, 2.0],
                values: [
                    [0.0; 4],
                    q(0.0),
                    [0.0, 0.0, 0.2, 0.0],
                    [0.0; 4],
                    q(0.4),
                    [0.0; 4],
                ]
                .concat(),
            },
            Channel {
                property: Property::MorphWeights,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0, 2.0],
                values: vec![0.0, 1.0, 0.0],
            },
        ],
    };
    let texture = RgbaImage::from_fn(4, 4, |x, y| image_rgba(x as u8 * 60, y as u8 * 60, 128));
    Document {
        name: "bar".into(),
        mesh,
        skin: Some(top4_weights(&dense, 3).expect("valid weights")),
        skeleton,
        morphs: vec![bulge],
        texture: Some(texture),
        animations: vec![clip],
    }
}

fn image_rgba(r: u8, g: u8, b: u8) -> manikin_io::Rgba<u8> {
    manikin_io::Rgba([r, g, b, 255])
}

/// 55 joints, 10,475 vertices, 20 morph targets, 1,000 frames at 30 fps: the size of an SMPL-X export.
pub fn stress() -> Document {
    let joints = 55;
    let skeleton = chain(joints, 0.03);
    let (mesh, dense) = tube(2619, 1.62, joints);
    let n = mesh.positions.len();
    let morphs = (0..20)
        .map(|m| MorphTarget {
            name: format!("expression_{m:02}"),
            positions: (0..n)
                .map(|v| {
                    [
                        0.001 * ((v + m) % 7) as f32,
                        0.0,
                        -0.001 * ((v * 3 + m) % 5) as f32,
                    ]
                })
                .collect(),
        })
        .collect();
    let frames = 1000;
    let times: Vec<f32> = (0..frames).map(|f| f as f32 / 30.0).collect();
    let mut channels: Vec<Channel> = (0..joints)
        .map(|j| Channel {
            property: Property::Rotation(j),
            interpolation: Interpolation::Linear,
            times: times.clone(),
            values: times
                .iter()
                .flat_map(|t| {
                    Quat::from_rotation_z(0.05 * (t * 2.0 + j as f32 * 0.3).sin()).to_array()
                })
                .collect(),
        })
        .collect();
    channels.push(Channel {
        property: Property::Translation(0),
        interpolation: Interpolation::Linear,
        times: times.clone(),
        values: times
            .iter()
            .flat_map(|t| [0.5 * t, 0.02 * (t * 6.0).sin(), 0.0])
            .collect(),
    });
    channels.push(Channel {
        property: Property::MorphWeights,
        interpolation: Interpolation::Linear,
        times: times.clone(),
        values: times
            .iter()
            .flat_map(|t| (0..20).map(move |m| 0.5 + 0.5 * (t + m as f32).sin()))
            .collect(),
    });
    Document {
        name: "stress".into(),
        mesh,
        skin: Some(top4_weights(&dense, joints).expect("valid weights")),
        skeleton,
        morphs,
        texture: None,
        animations: vec![Animation {
            name: "wave".into(),
            channels,
        }],
    }
}
