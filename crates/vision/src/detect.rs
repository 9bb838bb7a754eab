//! The BlazePose person detector's post-processing: SSD anchors, box decoding, weighted non-maximum suppression.

use crate::roi::Roi;

/// The detector's input side, pixels.
pub const DETECTOR_SIDE: usize = 224;
/// Anchors of the detector: 28² · 2 + 14² · 2 + 7² · 6.
pub const ANCHORS: usize = 2254;
/// Detections scoring below this are dropped by default (MediaPipe's pose detector setting).
pub const MIN_SCORE: f32 = 0.5;
/// Detections overlapping a better one by more than this IoU are merged into it.
const NMS_IOU: f32 = 0.3;

/// A person found by the detector, in photo pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Detection {
    /// Box `[x0, y0, x1, y1]` (the face-and-torso box BlazePose predicts, not the whole body).
    pub bbox: [f32; 4],
    /// Probability that this is a person.
    pub score: f32,
    /// BlazePose's four alignment points: mid-hip, full-body size and rotation, mid-shoulder, upper-body size.
    pub keypoints: [[f32; 2]; 4],
}

impl Detection {
    /// The square the landmark network looks at: centred on the hips, twice the hip-to-size-point distance,
    /// scaled 1.25, turned so that the body is upright.
    pub fn roi(&self) -> Roi {
        let [hip, size, ..] = self.keypoints;
        let side = 2.0 * distance(hip, size) * 1.25;
        Roi::aligned(hip, side, hip, size, std::f32::consts::FRAC_PI_2)
    }

    /// How tall the body is in the photo, pixels (the size of its landmark square), for ordering people.
    pub fn body_size(&self) -> f32 {
        self.roi().side
    }
}

/// Anchor centres in `[0, 1]²` of the letterboxed detector input, in the network's output order.
pub fn anchors() -> Vec<[f32; 2]> {
    let mut out = Vec::with_capacity(ANCHORS);
    // Strides 8, 16, 32, 32, 32: the three stride-32 layers share one 7×7 grid (2 anchors each).
    for (stride, per_cell) in [(8, 2), (16, 2), (32, 6)] {
        let cells = DETECTOR_SIDE / stride;
        for y in 0..cells {
            for x in 0..cells {
                let centre = [
                    (x as f32 + 0.5) / cells as f32,
                    (y as f32 + 0.5) / cells as f32,
                ];
                out.extend(std::iter::repeat_n(centre, per_cell));
            }
        }
    }
    out
}

/// Decodes the detector's raw outputs (`regressors`: 12 values per anchor, `logits`: one per anchor) into
/// detections in letterbox coordinates `[0, 1]²` scoring at least `min_score`, best first, after weighted
/// non-maximum suppression.
pub fn decode(
    regressors: &[f32],
    logits: &[f32],
    anchors: &[[f32; 2]],
    min_score: f32,
) -> Vec<Detection> {
    let scale = DETECTOR_SIDE as f32;
    let mut found: Vec<Detection> = anchors
        .iter()
        .zip(logits)
        .enumerate()
        .filter_map(|(i, (anchor, &logit))| {
            let score = sigmoid(logit.clamp(-100.0, 100.0));
            if score.is_nan() || score < min_score {
                return None;
            }
            let r = &regressors[12 * i..12 * i + 12];
            let (cx, cy) = (anchor[0] + r[0] / scale, anchor[1] + r[1] / scale);
            let (w, h) = (r[2] / scale, r[3] / scale);
            let keypoints = std::array::from_fn(|k| {
                [
                    anchor[0] + r[4 + 2 * k] / scale,
                    anchor[1] + r[5 + 2 * k] / scale,
                ]
            });
            Some(Detection {
                bbox: [cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0],
                score,
                keypoints,
            })
        })
        .collect();
    found.sort_by(|a, b| b.score.total_cmp(&a.score));
    weighted_nms(found)
}

/// The squares the detector looks at: the whole photo letterboxed (centred in a square of its longer side),
/// and for a photo wider or taller than 3 : 2 also squares of its shorter side stepping half a side along
/// the longer one, so that people in a group photo are not too small for the detector. A 4 : 3 photo gets the
/// letterbox alone, as in MediaPipe: its squares would show people only a third larger, for three times the
/// detector's work.
pub fn windows(width: u32, height: u32) -> Vec<Roi> {
    let (w, h) = (width as f32, height as f32);
    let (long, short) = (w.max(h), w.min(h));
    let mut out = vec![Roi {
        center: [w / 2.0, h / 2.0],
        side: long,
        rotation: 0.0,
    }];
    if long > 1.5 * short {
        let steps = ((long - short) / (short / 2.0)).ceil() as usize;
        for i in 0..=steps {
            let c = short / 2.0 + (long - short) * i as f32 / steps as f32;
            let center = if w >= h { [c, h / 2.0] } else { [w / 2.0, c] };
            out.push(Roi {
                center,
                side: short,
                rotation: 0.0,
            });
        }
    }
    out
}

/// Whether two detections are one person: their landmark squares overlap by more than half.
pub(crate) fn same_person(a: &Detection, b: &Detection) -> bool {
    let square = |d: &Detection| {
        let r = d.roi();
        let h = r.side / 2.0;
        [
            r.center[0] - h,
            r.center[1] - h,
            r.center[0] + h,
            r.center[1] + h,
        ]
    };
    iou(&square(a), &square(b)) > 0.5
}

/// Detections of several windows merged: the same person seen in two windows (their landmark squares
/// overlapping by more than half) is kept once, from the window where it scored best.
pub(crate) fn merge_windows(mut found: Vec<Detection>) -> Vec<Detection> {
    found.sort_by(|a, b| b.score.total_cmp(&a.score));
    let mut kept: Vec<Detection> = Vec::new();
    for d in found {
        if !kept.iter().any(|k| same_person(k, &d)) {
            kept.push(d);
        }
    }
    kept
}

/// MediaPipe's weighted NMS (detections sorted best first): each kept detection is the score-weighted mean of the ones it suppresses.
fn weighted_nms(mut sorted: Vec<Detection>) -> Vec<Detection> {
    let mut kept = Vec::new();
    while !sorted.is_empty() {
        let best = sorted[0].clone();
        let (cluster, rest): (Vec<_>, Vec<_>) = sorted
            .into_iter()
            .partition(|d| iou(&best.bbox, &d.bbox) > NMS_IOU);
        sorted = rest;
        let total: f32 = cluster.iter().map(|d| d.score).sum();
        let mean = |f: &dyn Fn(&Detection) -> f32| {
            cluster.iter().map(|d| f(d) * d.score).sum::<f32>() / total
        };
        kept.push(Detection {
            bbox: std::array::from_fn(|i| mean(&|d| d.bbox[i])),
            score: best.score,
            keypoints: std::array::from_fn(|k| {
                [mean(&|d| d.keypoints[k][0]), mean(&|d| d.keypoints[k][1])]
            }),
        });
    }
    kept
}

fn iou(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    let w = (a[2].min(b[2]) - a[0].max(b[0])).max(0.0);
    let h = (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let inter = w * h;
    let union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter;
    if union > 0.0 {
        inter / union
    } else {
        0.0
    }
}

pub(crate) fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + (-x).exp())
}

pub(crate) fn distance(a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_as_many_anchors_as_the_network_has_outputs() {
        let a = anchors();
        assert_eq!(a.len(), ANCHORS);
        assert_eq!(a[0], [0.5 / 28.0, 0.5 / 28.0]);
        assert_eq!(a[ANCHORS - 1], [6.5 / 7.0, 6.5 / 7.0]);
    }

    #[test]
    fn a_wide_photo_gets_square_windows_across_it() {
        assert_eq!(windows(500, 500).len(), 1);
        assert_eq!(windows(1024, 768).len(), 1);
        assert_eq!(windows(3024, 4032).len(), 1);
        let w = windows(1000, 400);
        assert_eq!(w.len(), 5);
        assert_eq!((w[1].center, w[1].side), ([200.0, 200.0], 400.0));
        assert_eq!(w[4].center, [800.0, 200.0]);
    }

    #[test]
    fn overlapping_detections_merge_and_separate_ones_stay() {
        let anchors = vec![[0.3, 0.5], [0.31, 0.5], [0.8, 0.5]];
        let mut regressors = vec![0.0; 36];
        for r in regressors.chunks_mut(12) {
            r[2] = 0.2 * 224.0;
            r[3] = 0.4 * 224.0;
        }
        let found = decode(&regressors, &[3.0, 2.0, 1.0], &anchors, MIN_SCORE);
        assert_eq!(found.len(), 2);
        assert!(found[0].score > found[1].score);
        let centre = (found[0].bbox[0] + found[0].bbox[2]) / 2.0;
        assert!(
            centre > 0.3 && centre < 0.31,
            "weighted mean of the two overlapping boxes: {centre}"
        );
        assert!(decode(&regressors, &[-3.0, -2.0, 0.1], &anchors, MIN_SCORE).len() == 1);
    }
}
