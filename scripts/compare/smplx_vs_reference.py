"""Side-by-side timing of the SMPL-X forward pass: manikin-smplx vs the reference package `smplx` (PyTorch),
same model file, same inputs, one run.

The model is random data with the official sizes (V=10,475, F=20,908, 400 shape and 486 pose directions) and
sparsity (4 skinning weights per vertex, 20 regressor entries per joint): synthetic, for timing only. Inputs:
10 betas, 10 expressions, 45 axis-angle values per hand, batch 1 and 64.

Both sides: wall time per call of 20 calls after 3 warm-up calls (the previous call's result freed before the
clock starts), with 1 thread (torch.set_num_threads(1), RAYON_NUM_THREADS=1) and with 2. Ours is timed inside
`manikin smplx --repeat`. The two sides take turns, `--rounds` times each, so that bursts of other work
on a shared machine fall on both; printed: the median of the rounds' medians and the best call of all (the
figure least disturbed). Outputs are compared as a sanity check.

Usage: python3 scripts/compare/smplx_vs_reference.py [--runs 20] [--rounds 3] [--simd plain,avx2]
(needs numpy, torch, smplx, cargo; `--simd` names our instruction sets to time, a row each, default auto)
"""
import argparse
import os
import pathlib
import re
import subprocess
import tempfile
import time

import numpy as np
import smplx
import torch

ROOT = pathlib.Path(__file__).resolve().parents[2]
PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 15, 15, 15, 20, 25, 26,
           20, 28, 29, 20, 31, 32, 20, 34, 35, 20, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50, 21,
           52, 53]


def real_size_model(rng):
    v, f, j = 10475, 20908, 55
    weights = np.zeros((v, j), np.float32)
    for row in weights:
        row[rng.choice(j, 4, replace=False)] = rng.dirichlet(np.ones(4))
    jreg = np.zeros((j, v), np.float32)
    for row in jreg:
        row[rng.choice(v, 20, replace=False)] = 0.05
    comps = np.eye(45, dtype=np.float32)
    return {
        "v_template": rng.normal(0, 0.3, (v, 3)).astype(np.float32),
        "f": rng.integers(0, v, (f, 3)).astype(np.uint32),
        "shapedirs": rng.normal(0, 0.01, (v, 3, 400)).astype(np.float32),
        "posedirs": rng.normal(0, 0.01, (v, 3, 486)).astype(np.float32),
        "J_regressor": jreg,
        "weights": weights,
        "kintree_table": np.array([PARENTS, list(range(j))], dtype=np.int64),
        "hands_componentsl": comps, "hands_componentsr": comps,
        "hands_meanl": np.full(45, 0.1, np.float32), "hands_meanr": np.full(45, 0.1, np.float32),
        "lmk_faces_idx": np.arange(51, dtype=np.int64),
        "lmk_bary_coords": np.full((51, 3), 1 / 3, np.float32),
    }


def params(rng, b):
    return {
        "betas": rng.normal(0, 1, (b, 10)), "expression": rng.normal(0, 1, (b, 10)),
        "global_orient": rng.normal(0, 0.3, (b, 3)), "body_pose": rng.normal(0, 0.3, (b, 63)),
        "jaw_pose": rng.normal(0, 0.1, (b, 3)), "leye_pose": np.zeros((b, 3)), "reye_pose": np.zeros((b, 3)),
        "left_hand_pose": rng.normal(0, 0.3, (b, 45)), "right_hand_pose": rng.normal(0, 0.3, (b, 45)),
        "transl": rng.normal(0, 0.1, (b, 3)),
    }


def reference(model_path, p, runs, threads):
    torch.set_num_threads(threads)
    b = p["betas"].shape[0]
    body = smplx.create(str(model_path), model_type="smplx", batch_size=b, use_pca=False)
    x = {k: torch.from_numpy(v.astype(np.float32)) for k, v in p.items()}
    times = []
    out = None
    with torch.no_grad():
        for i in range(runs + 3):
            out = None  # the previous result is freed before the clock starts (so on our side too)
            t0 = time.perf_counter()
            out = body(**x)
            if i >= 3:
                times.append((time.perf_counter() - t0) * 1e3)
    return (float(np.median(times)), float(np.min(times))), out.vertices.numpy()


def ours(model_path, params_path, out_path, runs, threads, simd):
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    cmd = ["cargo", "run", "--quiet", "--release", "-p", "manikin-cli", "--", "smplx", "--model", str(model_path),
           "--params", str(params_path), "--out", str(out_path), "--no-pca", "--repeat", str(runs),
           "--simd", simd]
    text = subprocess.run(cmd, cwd=ROOT, env=env, check=True, capture_output=True, text=True).stdout
    m = re.search(r"in ([0-9.]+) ms \(median of \d+, best ([0-9.]+) ms", text)
    return (float(m.group(1)), float(m.group(2))), np.load(out_path)["vertices"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--simd", default="auto",
                    help="our instruction sets, comma-separated (auto, plain, avx2, avx512, neon): a row each")
    args = ap.parse_args()
    paths = args.simd.split(",")
    rng = np.random.default_rng(0)
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "manikin-cli"], cwd=ROOT, check=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        model = tmp / "SMPLX_NEUTRAL.npz"
        np.savez(model, **real_size_model(rng))
        print(f"median of {args.rounds} rounds' medians / best call, ms; ratio = smplx / ours")
        print(f"{'batch':>5} | {'ours':>6} | {'smplx 1 thread':>15} | {'ours 1 thread':>15} | {'ratio':>11} | "
              f"{'smplx 2 threads':>15} | {'ours 2 threads':>15} | {'ratio':>11} | max |Δv| (m)")
        for b in (1, 64):
            p = params(rng, b)
            np.savez(tmp / "p.npz", **{k: v.astype(np.float32) for k, v in p.items()})
            rounds = {(side, t): [] for side in ["ref"] + paths for t in (1, 2)}
            diff = {}
            for _ in range(args.rounds):
                for t in (1, 2):
                    r, ref_v = reference(model, p, args.runs, t)
                    rounds["ref", t].append(r)
                    for simd in paths:
                        o, our_v = ours(model, tmp / "p.npz", tmp / "o.npz", args.runs, t, simd)
                        rounds[simd, t].append(o)
                        diff[simd] = np.abs(ref_v - our_v).max()
            summary = lambda k: (float(np.median([m for m, _ in rounds[k]])), min(b for _, b in rounds[k]))
            pair = lambda t: f"{t[0]:>6.2f} / {t[1]:>6.2f}"
            ratio = lambda r, o: f"{r[0] / o[0]:>4.1f}× / {r[1] / o[1]:>3.1f}×"
            r1, r2 = summary(("ref", 1)), summary(("ref", 2))
            for simd in paths:
                o1, o2 = summary((simd, 1)), summary((simd, 2))
                print(f"{b:>5} | {simd:>6} | {pair(r1)} | {pair(o1)} | {ratio(r1, o1)} | {pair(r2)} | {pair(o2)} | "
                      f"{ratio(r2, o2)} | {diff[simd]:.1e}")


if __name__ == "__main__":
    main()
