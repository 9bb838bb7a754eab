"""Side-by-side timing of the photo front end: manikin-vision's networks against onnxruntime, one core, one run.

onnxruntime runs the ONNX conversions of the four networks (`scripts/vision/reference.py WORK_DIR` writes them
to WORK_DIR/onnx) with one intra-op thread, median of `--runs` calls after warm-up. Ours is criterion's
estimate from `cargo bench --bench vision` with RAYON_NUM_THREADS=1, for two stages whose network calls are
known:
  detect/astronaut.jpg                      one detector window (512² photo)
  one_person_1024x768/body_and_mask         three detector windows, two pose passes, the refined mask
Ours includes the crops, decoding and mask refinement around the networks; onnxruntime's figure is the networks
alone, so the ratio is an upper bound of the networks' own ratio. The two sides take turns `--rounds` times.

Usage: python3 scripts/compare/vision_vs_onnxruntime.py WORK_DIR [--runs 50] [--rounds 2]
(needs numpy, onnxruntime, cargo)
"""
import argparse
import os
import pathlib
import re
import statistics
import subprocess
import time

import numpy as np
import onnxruntime as ort

ROOT = pathlib.Path(__file__).resolve().parents[2]
NETS = {"pose_detection": 224, "pose_landmark_full": 256, "hand_landmark_full": 224, "face_landmark": 192}
STAGES = {
    "detect/astronaut.jpg": {"pose_detection": 1},
    "one_person_1024x768/body_and_mask": {"pose_detection": 3, "pose_landmark_full": 2},
}


def time_onnxruntime(work, runs):
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    options.inter_op_num_threads = 1
    out = {}
    rng = np.random.default_rng(0)
    for name, side in NETS.items():
        session = ort.InferenceSession(str(work / "onnx" / f"{name}.onnx"), options)
        feed = {session.get_inputs()[0].name: rng.random((1, side, side, 3), dtype=np.float32)}
        for _ in range(5):
            session.run(None, feed)
        times = []
        for _ in range(runs):
            t = time.perf_counter()
            session.run(None, feed)
            times.append(time.perf_counter() - t)
        out[name] = statistics.median(times) * 1e3
    return out


def time_ours():
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    filt = "|".join(re.escape(s) for s in STAGES)
    run = subprocess.run(
        ["cargo", "bench", "--bench", "vision", "--", "--warm-up-time", "1", "--measurement-time", "3", filt],
        cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    out, current = {}, None
    for line in run.stdout.splitlines():
        m = re.match(r"vision/(\S+)", line)
        if m:
            current = m.group(1)
        m = re.search(r"time:\s+\[\S+ \S+ (\S+) (\S+)", line)
        if m and current:
            value, unit = float(m.group(1)), m.group(2)
            out[current] = value * {"ms": 1.0, "µs": 1e-3, "s": 1e3}[unit]
            current = None
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    for r in range(args.rounds):
        onnx = time_onnxruntime(args.work, args.runs)
        ours = time_ours()
        print(f"round {r + 1}: onnxruntime {ort.__version__}, 1 thread: "
              + ", ".join(f"{n} {t:.2f} ms" for n, t in onnx.items()))
        for stage, calls in STAGES.items():
            theirs = sum(onnx[n] * k for n, k in calls.items())
            print(f"  {stage}: ours {ours[stage]:.2f} ms, onnxruntime's networks {theirs:.2f} ms: "
                  f"{ours[stage] / theirs:.2f}×")


if __name__ == "__main__":
    main()
