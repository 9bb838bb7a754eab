"""MediaPipe's own pose pipeline on the keypoint survey's **synthetic** photos: how well Google's runtime reads them.

    python -m venv venv && venv/bin/pip install mediapipe==0.10.21 pillow numpy
    SURVEY_PHOTOS=/tmp/survey cargo test --release --features pipeline --test photo -- --ignored synthetic_bodies_survey
    venv/bin/python scripts/vision/survey_reference.py /tmp/survey

The survey in `tests/photo.rs` (`synthetic_bodies_survey`) draws eight bodies of the built-in model, clean
(`clean0.png` … `clean7.png`) and photo-like (`photo0.png` … `photo7.png`), and with `SURVEY_PHOTOS` set it
writes them to that folder. This runs `mediapipe.solutions.pose.Pose` ("full" model) on each, as a still image
(`landmarks`) and as the second frame of a video of it held still (`tracked`), and writes their 33 landmarks
(MediaPipe's pixels: pixel i's centre at i) to `tests/fixtures/survey_mediapipe.json`, with each photo's mean
red, green and blue so that the survey can tell when its photos are no longer the ones read here.
"""

import json
import sys
from pathlib import Path

import mediapipe as mp
import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests/fixtures/survey_mediapipe.json"
NAMES = [f"{kind}{body}.png" for kind in ("clean", "photo") for body in range(8)]


def main():
    assert mp.__version__ == "0.10.21", f"mediapipe {mp.__version__}: the weights are those of 0.10.21"
    folder = Path(sys.argv[1])
    out = {"reference": f"mediapipe {mp.__version__}, solutions.pose.Pose(model_complexity=1), still "
                        "(static_image_mode=True) and the second frame of a still video (unsmoothed)",
           "photos": {}}
    for name in NAMES:
        rgb = np.ascontiguousarray(np.asarray(Image.open(folder / name).convert("RGB")))
        h, w = rgb.shape[:2]
        with mp.solutions.pose.Pose(static_image_mode=True, model_complexity=1,
                                    enable_segmentation=False) as pose:
            still = pose.process(rgb).pose_landmarks
        with mp.solutions.pose.Pose(static_image_mode=False, model_complexity=1, smooth_landmarks=False,
                                    enable_segmentation=False) as pose:
            pose.process(rgb)
            tracked = pose.process(rgb).pose_landmarks
        points = lambda found: None if found is None else [
            [round(p.x * w, 3), round(p.y * h, 3), round(p.visibility, 4)] for p in found.landmark]
        out["photos"][name] = {"width": w, "height": h,
                              "mean_rgb": [round(float(m), 3) for m in rgb.reshape(-1, 3).mean(axis=0)],
                              "landmarks": points(still), "tracked": points(tracked)}
        print(f"{name}: {'found' if still else 'nobody'} (still), {'found' if tracked else 'nobody'} (tracked)")
    FIXTURE.parent.mkdir(exist_ok=True)
    # One photo a line: small diffs when the survey's photos change.
    lines = [f" {json.dumps(name)}: {json.dumps(entry)}" for name, entry in out["photos"].items()]
    FIXTURE.write_text(f'{{"reference": {json.dumps(out["reference"])}, "photos": {{\n' + ",\n".join(lines) + "\n}}\n")
    print(f"written {FIXTURE.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
