//! BlazePose, MediaPipe Hands and Face Mesh points in OpenPose's BODY_25 + hands + face layout.

use manikin_io::openpose::Person as OpenPosePerson;

use crate::landmarks::Landmark;
use crate::Person;

/// BODY_25 index → BlazePose landmark (or the midpoint of two; `None`: BlazePose has no such point).
const BODY_25: [Source; 25] = {
    use Source::{Mid, None as No, One};
    [
        One(0),      // 0 nose
        Mid(11, 12), // 1 neck
        One(12),     // 2 right shoulder
        One(14),     // 3 right elbow
        One(16),     // 4 right wrist
        One(11),     // 5 left shoulder
        One(13),     // 6 left elbow
        One(15),     // 7 left wrist
        Mid(23, 24), // 8 mid hip
        One(24),     // 9 right hip
        One(26),     // 10 right knee
        One(28),     // 11 right ankle
        One(23),     // 12 left hip
        One(25),     // 13 left knee
        One(27),     // 14 left ankle
        One(5),      // 15 right eye
        One(2),      // 16 left eye
        One(8),      // 17 right ear
        One(7),      // 18 left ear
        One(31),     // 19 left big toe (BlazePose's foot index: the tip of the foot)
        No,          // 20 left small toe
        One(29),     // 21 left heel
        One(32),     // 22 right big toe
        No,          // 23 right small toe
        One(30),     // 24 right heel
    ]
};

#[derive(Clone, Copy)]
enum Source {
    One(usize),
    Mid(usize, usize),
    None,
}

/// iBUG-68 face point → Face Mesh vertices (averaged when two), the usual published 468 → 68 table.
const FACE_68: [&[usize]; 68] = [
    &[127],
    &[234],
    &[93],
    &[132, 58],
    &[58, 172],
    &[136],
    &[150],
    &[176],
    &[152],
    &[400],
    &[379],
    &[365],
    &[397, 288],
    &[361],
    &[323],
    &[454],
    &[356], // jaw line 0–16
    &[70],
    &[63],
    &[105],
    &[66],
    &[107],
    &[336],
    &[296],
    &[334],
    &[293],
    &[300], // brows 17–26
    &[168, 6],
    &[197, 195],
    &[5],
    &[4],
    &[75],
    &[97],
    &[2],
    &[326],
    &[305], // nose 27–35
    &[33],
    &[160],
    &[158],
    &[133],
    &[153],
    &[144],
    &[362],
    &[385],
    &[387],
    &[263],
    &[373],
    &[380], // eyes 36–47
    &[61],
    &[39],
    &[37],
    &[0],
    &[267],
    &[269],
    &[291],
    &[321],
    &[314],
    &[17],
    &[84],
    &[91], // outer lips 48–59
    &[78],
    &[82],
    &[13],
    &[312],
    &[308],
    &[317],
    &[14],
    &[87], // inner lips 60–67
];

/// A person's points in OpenPose's layout: BODY_25 (confidence = BlazePose visibility, 0 for the small toes
/// and for points outside the photo), 21 + 21 hand points (confidence = hand presence, empty when the hand
/// was not found), 70 face points (68 + two pupils at confidence 0; empty when the face was not found).
pub fn to_openpose(person: &Person, width: u32, height: u32) -> OpenPosePerson {
    let point = |l: &Landmark, confidence: f32| {
        if l.inside(width, height) && confidence.is_finite() {
            [l.x, l.y, confidence]
        } else {
            [
                l.x.clamp(0.0, width as f32),
                l.y.clamp(0.0, height as f32),
                0.0,
            ]
        }
    };
    let body = BODY_25
        .iter()
        .map(|source| match *source {
            Source::One(i) => point(&person.landmarks[i], person.landmarks[i].visibility),
            Source::Mid(a, b) => {
                let (a, b) = (&person.landmarks[a], &person.landmarks[b]);
                let mid = Landmark {
                    x: (a.x + b.x) / 2.0,
                    y: (a.y + b.y) / 2.0,
                    ..*a
                };
                point(&mid, a.visibility.min(b.visibility))
            }
            Source::None => [0.0, 0.0, 0.0],
        })
        .collect();
    let hand = |h: &Option<crate::Hand>| {
        h.as_ref().map_or_else(Vec::new, |h| {
            h.points.iter().map(|p| point(p, h.presence)).collect()
        })
    };
    let face = person.face.as_ref().map_or_else(Vec::new, |f| {
        let mut out: Vec<[f32; 3]> = FACE_68
            .iter()
            .map(|ids| {
                let n = ids.len() as f32;
                let x = ids.iter().map(|&i| f.points[i].x).sum::<f32>() / n;
                let y = ids.iter().map(|&i| f.points[i].y).sum::<f32>() / n;
                point(
                    &Landmark {
                        x,
                        y,
                        ..f.points[ids[0]]
                    },
                    f.presence,
                )
            })
            .collect();
        out.extend([[0.0; 3]; 2]);
        out
    });
    OpenPosePerson {
        body,
        left_hand: hand(&person.left_hand),
        right_hand: hand(&person.right_hand),
        face,
    }
}
