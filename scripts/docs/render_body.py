"""Renders docs/images/builtin_body.png: the built-in body (synthetic) at rest, four random plausible bodies,
the face and the left hand. Flat-shaded painter's-algorithm drawing with matplotlib.

Usage: python3 scripts/docs/render_body.py   (needs numpy, matplotlib and cargo)
"""
import pathlib
import subprocess
import tempfile

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def draw(ax, v, f, rot, title, xlim=None, ylim=None, color=(0.92, 0.78, 0.68)):
    p = v @ rot.T
    tri = p[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True) + 1e-12
    order = np.argsort(tri[:, :, 2].mean(1))
    order = order[n[order, 2] > 0]
    shade = np.clip(0.25 + 0.75 * n[order] @ np.array([0.3, 0.4, 0.87]), 0, 1)[:, None]
    ax.add_collection(PolyCollection(tri[order][:, :, :2], facecolors=shade * np.array(color), edgecolors="none"))
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=11)
    ax.set_xlim(*(xlim or (p[:, 0].min() - 0.03, p[:, 0].max() + 0.03)))
    ax.set_ylim(*(ylim or (p[:, 1].min() - 0.03, p[:, 1].max() + 0.03)))
    ax.axis("off")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        run = ["cargo", "run", "--quiet", "--release", "-p", "manikin-cli", "--"]
        subprocess.run(run + ["make-body", "--out", str(tmp / "SMPLX_NEUTRAL.npz")], cwd=ROOT, check=True)
        model = np.load(tmp / "SMPLX_NEUTRAL.npz")
        rng = np.random.default_rng(3)
        b = 4
        body = np.zeros((b, 63), np.float32)
        body[:, 3 * 15 + 2] = rng.uniform(-1.2, -0.6, b)   # left shoulder down
        body[:, 3 * 16 + 2] = rng.uniform(0.6, 1.2, b)     # right shoulder down
        body[:, 3 * 17 + 1] = rng.uniform(-1.2, -0.3, b)   # left elbow
        body[:, 3 * 18 + 1] = rng.uniform(0.3, 1.2, b)     # right elbow
        body[:, 3 * 0 + 0] = rng.uniform(-0.6, 0.0, b)     # left hip forward
        body[:, 3 * 3 + 0] = rng.uniform(0.0, 0.8, b)      # left knee
        params = {
            "betas": (rng.normal(0, 1.2, (b, 10))).astype(np.float32),
            "expression": rng.normal(0, 1.5, (b, 10)).astype(np.float32),
            "body_pose": body,
            "global_orient": np.stack([np.zeros(b), rng.uniform(-0.5, 0.5, b), np.zeros(b)], 1).astype(np.float32),
        }
        np.savez(tmp / "p.npz", **params)
        subprocess.run(run + ["smplx", "--model", str(tmp / "SMPLX_NEUTRAL.npz"), "--params",
                              str(tmp / "p.npz"), "--out", str(tmp / "o.npz")], cwd=ROOT, check=True)
        posed = np.load(tmp / "o.npz")["vertices"]
    v, f = model["v_template"], model["f"].astype(np.int64)
    eye = np.eye(3)
    top = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    fig, axs = plt.subplots(1, 7, figsize=(28, 6), gridspec_kw={"width_ratios": [2.2, 1, 1, 1, 1, 1.3, 1.3]})
    draw(axs[0], v, f, eye, f"built-in body (synthetic): {len(v)} vertices", None, (-1.4, 0.65))
    for i in range(b):
        draw(axs[1 + i], posed[i], f, eye, f"random shape, pose, expression {i + 1}", (-0.55, 0.55), (-1.4, 0.65))
    draw(axs[5], v, f, eye, "face", (-0.12, 0.12), (0.22, 0.5))
    draw(axs[6], v, f, top, "left hand, from above", (0.62, 0.92), (-0.13, 0.1))
    out = ROOT / "docs/images/builtin_body.png"
    plt.savefig(out, dpi=55, bbox_inches="tight")
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
