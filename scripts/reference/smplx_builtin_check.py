"""Checks the built-in body against the reference package `smplx` and writes a small committed fixture.

1. Writes the built-in body with `manikin make-body` (an SMPL-X .npz).
2. Loads it with `smplx.create(..., model_type="smplx")` -- stock vertex ids, nothing patched -- and poses four
   random bodies (float64; 10 betas, 10 expressions, 45 axis-angle values per hand, face contour on).
3. Poses the same bodies with `manikin smplx` and prints the largest differences.
4. Writes crates/smplx/tests/fixtures/builtin_reference.npz: the inputs, the package's joints (144) and every
   16th vertex, so CI checks the built-in body without Python.

Usage: python3 scripts/reference/smplx_builtin_check.py   (needs numpy, torch, smplx and cargo)
"""
import pathlib
import subprocess
import tempfile

import numpy as np
import smplx
import torch

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "crates/smplx/tests/fixtures/builtin_reference.npz"
STRIDE = 16


def main():
    rng = np.random.default_rng(7)
    b = 4
    params = {
        "betas": rng.normal(0, 1, (b, 10)),
        "expression": rng.normal(0, 1, (b, 10)),
        "global_orient": rng.normal(0, 0.3, (b, 3)),
        "body_pose": rng.normal(0, 0.25, (b, 63)),
        "jaw_pose": np.abs(rng.normal(0, 0.15, (b, 3))),
        "leye_pose": rng.normal(0, 0.1, (b, 3)),
        "reye_pose": rng.normal(0, 0.1, (b, 3)),
        "left_hand_pose": rng.normal(0, 0.3, (b, 45)),
        "right_hand_pose": rng.normal(0, 0.3, (b, 45)),
        "transl": rng.normal(0, 0.3, (b, 3)),
    }
    params = {k: v.astype(np.float32) for k, v in params.items()}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        model = tmp / "SMPLX_NEUTRAL.npz"
        run = ["cargo", "run", "--quiet", "--release", "-p", "manikin-cli", "--"]
        subprocess.run(run + ["make-body", "--out", str(model)], cwd=ROOT, check=True)
        np.savez(tmp / "params.npz", **params)
        subprocess.run(run + ["smplx", "--model", str(model), "--params", str(tmp / "params.npz"),
                              "--out", str(tmp / "ours.npz"), "--no-pca", "--face-contour"], cwd=ROOT, check=True)
        ours = np.load(tmp / "ours.npz")
        body = smplx.create(str(model), model_type="smplx", batch_size=b, use_pca=False, use_face_contour=True,
                            dtype=torch.float64)
        with torch.no_grad():
            ref = body(**{k: torch.from_numpy(v.astype(np.float64)) for k, v in params.items()},
                       return_full_pose=True)
    ref_v, ref_j = ref.vertices.numpy(), ref.joints.numpy()
    print(f"built-in body: {ref_v.shape[1]} vertices, {ref_j.shape[1]} keypoints")
    print(f"max |ours - smplx|: vertices {np.abs(ours['vertices'] - ref_v).max():.2e} m, "
          f"joints {np.abs(ours['joints'] - ref_j).max():.2e} m, "
          f"v_shaped {np.abs(ours['v_shaped'] - ref.v_shaped.numpy()).max():.2e} m, "
          f"full_pose {np.abs(ours['full_pose'] - ref.full_pose.numpy()).max():.2e} rad")
    np.savez_compressed(
        FIXTURE,
        **{f"in_{k}": v for k, v in params.items()},
        out_joints=ref_j,
        out_vertices_every16=ref_v[:, ::STRIDE],
        out_full_pose=ref.full_pose.numpy(),
    )
    print(f"wrote {FIXTURE.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
