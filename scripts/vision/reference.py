"""Fetch MediaPipe's models, convert them to ONNX and write the reference fixtures `manikin-vision` tests against.

    python -m venv venv && venv/bin/pip install tflite==2.18.0 onnx==1.23.2 numpy onnxruntime==1.32.0 \
        ai-edge-litert==2.4.1 scikit-image pillow
    venv/bin/python scripts/vision/reference.py WORK_DIR

1. Downloads the PyPI wheel `mediapipe==0.10.21` (the last release that ships its `.tflite` models; Apache-2.0),
   checks its SHA-256 and those of the models.
2. Converts each model with `tflite_to_onnx.py` into `WORK_DIR/onnx/` and compares onnxruntime against LiteRT
   (Google's reference interpreter) on the fixture inputs.
3. Writes `crates/vision/tests/fixtures/`: each model's input (a PNG crop of scikit-image's `astronaut`, a NASA
   photo in the public domain) and LiteRT's outputs on it (JSON; the mask logits subsampled on a 4-pixel grid,
   the detector's outputs for its 16 best anchors). CI compares the Rust port with these, no Python needed.

The ONNX files are then turned into burn code by `scripts/vision/generate.sh`.
"""

import hashlib
import io
import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import onnxruntime as ort
from ai_edge_litert.interpreter import Interpreter
from PIL import Image
from skimage import data

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "crates/vision/tests/fixtures"
WHEEL = "mediapipe-0.10.21-cp311-cp311-manylinux_2_28_x86_64.whl"
WHEEL_SHA = "05dc4a9e593655a79558d05d6227d31018c2537a4bd3362b51e230cf22aecfe3"
MODELS = {
    # name: (path in the wheel, sha256, input side, input range, astronaut crop (x0, y0, side))
    "pose_landmark_full": ("pose_landmark/pose_landmark_full.tflite",
                           "e9a5c5cb17f736fafd4c2ec1da3b3d331d6edbe8a0d32395855aeb2cdfd64b9f", 256, (0, 1), (0, 0, 512)),
    "pose_detection": ("pose_detection/pose_detection.tflite",
                       "9ba9dd3d42efaaba86b4ff0122b06f29c4122e756b329d89dca1e297fd8f866c", 224, (-1, 1), (0, 0, 512)),
    "hand_landmark_full": ("hand_landmark/hand_landmark_full.tflite",
                           "11c272b891e1a99ab034208e23937a8008388cf11ed2a9d776ed3d01d0ba00e3", 224, (0, 1), (100, 352, 160)),
    "face_landmark": ("face_landmark/face_landmark.tflite",
                      "1055cb9d4a9ca8b8c688902a3a5194311138ba256bcc94e336d8373a5f30c814", 192, (0, 1), (145, 30, 160)),
}


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def fetch_models(work: Path) -> dict:
    wheel = work / WHEEL
    if not wheel.exists():
        subprocess.run([sys.executable, "-m", "pip", "download", "--no-deps", "mediapipe==0.10.21",
                        "--python-version", "3.11", "--platform", "manylinux_2_28_x86_64",
                        "--only-binary=:all:", "-d", str(work)], check=True)
    blob = wheel.read_bytes()
    assert sha256(blob) == WHEEL_SHA, "unexpected mediapipe wheel"
    out = {}
    with zipfile.ZipFile(io.BytesIO(blob)) as z:
        for name, (inner, digest, *_rest) in MODELS.items():
            tfl = z.read(f"mediapipe/modules/{inner}")
            assert sha256(tfl) == digest, f"unexpected {inner}"
            path = work / f"{name}.tflite"
            path.write_bytes(tfl)
            out[name] = path
    (work / "LICENSE").write_bytes(zipfile.ZipFile(wheel).read("mediapipe-0.10.21.dist-info/LICENSE"))
    return out


def fixture_input(name):
    _, _, side, (lo, hi), (x0, y0, crop) = MODELS[name]
    img = Image.fromarray(data.astronaut()).crop((x0, y0, x0 + crop, y0 + crop))
    img = img.resize((side, side), Image.BILINEAR)
    img.save(FIXTURES / f"{name}_input.png")
    pixels = np.asarray(Image.open(FIXTURES / f"{name}_input.png").convert("RGB"), np.float32) / 255.0
    return (pixels * (hi - lo) + lo)[None]


def nchw(x):
    return x.transpose(0, 3, 1, 2) if x.ndim == 4 else x


def main():
    work = Path(sys.argv[1])
    (work / "onnx").mkdir(parents=True, exist_ok=True)
    FIXTURES.mkdir(parents=True, exist_ok=True)
    tflites = fetch_models(work)
    for name, tfl in tflites.items():
        onnx_path = work / "onnx" / f"{name}.onnx"
        subprocess.run([sys.executable, str(Path(__file__).with_name("tflite_to_onnx.py")), str(tfl), str(onnx_path)],
                       check=True)
        x = fixture_input(name)
        lite = Interpreter(model_path=str(tfl))
        lite.allocate_tensors()
        lite.set_tensor(lite.get_input_details()[0]["index"], x)
        lite.invoke()
        ref = {d["name"]: nchw(lite.get_tensor(d["index"])) for d in lite.get_output_details()}
        sess = ort.InferenceSession(str(onnx_path))
        got = dict(zip([o.name for o in sess.get_outputs()], sess.run(None, {sess.get_inputs()[0].name: x})))
        for key, r in ref.items():
            diff = float(np.abs(got[key] - r).max())
            print(f"{name} {key} {list(r.shape)}: onnxruntime vs LiteRT max |diff| {diff:.3g} (max |value| {np.abs(r).max():.4g})")
        fixture = {"model": name, "input": f"{name}_input.png", "range": MODELS[name][3],
                   "reference": "LiteRT (ai-edge-litert) on the original .tflite"}
        for key, r in ref.items():
            r = r[0]
            if name == "pose_detection":
                continue
            if r.ndim == 3 and r.shape[1] == 256:  # segmentation logits: every 4th pixel
                fixture[key] = {"shape": list(r.shape), "stride": 4, "values": r[:, 2::4, 2::4].ravel().tolist()}
            elif r.ndim == 3 and r.shape[1] > 1:  # heatmaps are not used
                continue
            else:
                fixture[key] = {"shape": list(r.shape), "values": r.ravel().tolist()}
        if name == "pose_detection":
            boxes, logits = ref["Identity"][0], ref["Identity_1"][0, :, 0]
            best = np.argsort(-logits)[:16]
            fixture["anchors"] = best.tolist()
            fixture["Identity"] = {"shape": [16, 12], "values": boxes[best].ravel().tolist()}
            fixture["Identity_1"] = {"shape": [16], "values": logits[best].tolist()}
        (FIXTURES / f"{name}.json").write_text(json.dumps(fixture, separators=(",", ":")) + "\n")
    print(f"fixtures written to {FIXTURES}")


if __name__ == "__main__":
    main()
