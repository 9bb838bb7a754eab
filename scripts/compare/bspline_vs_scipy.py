"""Side-by-side comparison of manikin-bspline with scipy on identical inputs, in one run on one machine.

Writes the inputs, runs the Rust example `compare_scipy` on them, times scipy on the same operations (one BLAS
thread), checks that both give the same result, and prints the speed ratios (scipy time / Rust time).

    python3 -m pip install numpy scipy
    python3 scripts/compare/bspline_vs_scipy.py [--json out/bspline_vs_scipy.json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.interpolate import BSpline, make_interp_spline, make_lsq_spline  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "reference"))
from bspline_common import averaging_knots, chord_params, grid_params, lsq_knots  # noqa: E402


def timed(runs, f):
    times, out = [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def bezier(m, sigma, seed):
    t = np.linspace(0, 1, m)[:, None]
    P = np.array([[0, 0, 0], [0.25, 0.75, 0.25], [0.75, -0.25, 0.5], [1, 0.5, 0]], float)
    B = (1 - t) ** 3 * P[0] + 3 * t * (1 - t) ** 2 * P[1] + 3 * t**2 * (1 - t) * P[2] + t**3 * P[3]
    return B + np.random.default_rng(seed).normal(scale=sigma, size=B.shape) if sigma else B


def torso(rows, cols):
    th = np.linspace(0, np.pi, rows)[:, None]
    v = np.linspace(0, 1, cols)[None, :]
    r = 0.15 + 0.03 * np.sin(2 * np.pi * v) + 0.01 * np.cos(3 * th)
    return np.stack([r * np.cos(th) * (1 + 0.3 * v), 0.7 * r * np.sin(th), 0.6 * v + 0.02 * np.sin(4 * th) * v], -1)


def clamped(n, p):
    return np.concatenate([np.zeros(p), np.linspace(0, 1, n - p + 1), np.ones(p)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", help="also write the table as JSON")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bspline_vs_scipy_"))
    save = lambda name, a: np.ascontiguousarray(a, "<f8").tofile(work / f"{name}.bin")  # noqa: E731
    load = lambda name: np.fromfile(work / f"{name}.out.bin", "<f8").reshape(-1, 3)  # noqa: E731

    rng = np.random.default_rng(1)
    eval_ctrl = np.cumsum(rng.normal(scale=0.01, size=(1000, 3)), axis=0)
    eval_params = np.linspace(0, 1, 1_000_000)
    lsq_points = bezier(10_000, 1e-3, 0)
    interp_points = bezier(10_000, 0.0, 0) + 0.02 * np.stack(
        [np.sin(40 * np.linspace(0, 1, 10_000)), np.cos(40 * np.linspace(0, 1, 10_000)), np.sin(23 * np.linspace(0, 1, 10_000))], 1)
    surf_ctrl = torso(50, 50) + np.random.default_rng(5).normal(scale=1e-3, size=(50, 50, 3))
    surf_axis = np.linspace(0, 1, 1000)
    slsq = torso(200, 200)
    sint = torso(100, 100)
    bez_truth = bezier(1000, 0.0, 0)
    bez_noisy = bez_truth + np.random.default_rng(12345).normal(scale=1e-4, size=(1000, 3))
    for name, a in [("bez_truth", bez_truth), ("bez_clean", bez_truth), ("bez_noisy", bez_noisy), ("eval_ctrl", eval_ctrl), ("eval_params", eval_params), ("lsq_points", lsq_points),
                    ("interp_points", interp_points), ("surf_ctrl", surf_ctrl), ("surf_axis", surf_axis),
                    ("slsq_points", slsq), ("sint_points", sint), ("lsq_u", chord_params(lsq_points)),
                    ("lsq_knots", lsq_knots(chord_params(lsq_points), 100, 3)),
                    ("slsq_us", grid_params(slsq, 0)), ("slsq_vs", grid_params(slsq, 1))]:
        save(name, a)

    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "manikin-bspline", "--example", "compare_scipy", "--",
                    str(work)], check=True, cwd=ROOT)
    rust = json.loads((work / "rust_timings.json").read_text())

    rows = []

    def row(name, scipy_s, rust_key, diff, note=""):
        rows.append({"operation": name, "scipy_ms": 1e3 * scipy_s, "rust_ms": 1e3 * rust[rust_key],
                     "ratio": scipy_s / rust[rust_key], "max_abs_diff": diff, "note": note})

    # (a) curve evaluation.
    spl = BSpline(clamped(1000, 3), eval_ctrl, 3)
    t, ref = timed(7, lambda: spl(eval_params))
    d = float(np.abs(load("eval") - ref).max())
    row("curve eval, 1000 ctrl, 10^6 sorted params", t, "curve_eval_1e6", d)
    row("  same, rayon (2 threads) vs scipy", t, "curve_eval_1e6_rayon", d)

    # (b) least squares, both solvers of scipy.
    # scipy gets its parameters and knots precomputed (our timings include computing them): a conservative ratio.
    u = chord_params(lsq_points)
    tk = lsq_knots(u, 100, 3)
    t_ne, ref = timed(21, lambda: make_lsq_spline(u, lsq_points, tk, k=3, method="norm-eq"))
    t_qr, _ = timed(7, lambda: make_lsq_spline(u, lsq_points, tk, k=3))
    d = float(np.abs(load("lsq") - ref.c).max())
    row("least squares 10k -> 100 ctrl (scipy norm-eq)", t_ne, "least_squares_10k_100", d)
    row("  same vs scipy QR (its default)", t_qr, "least_squares_10k_100", d)
    row("  same, both given parameters and knots", t_ne, "least_squares_10k_100_given",
        float(np.abs(load("lsq_given") - ref.c).max()))

    # (c) interpolation with the same (averaging) knots.
    u = chord_params(interp_points)
    tk = averaging_knots(u, 3)
    t, ref = timed(21, lambda: make_interp_spline(u, interp_points, k=3, t=tk))
    d = float(np.abs(load("interp") - ref.c).max())
    row("interpolate 10k points", t, "interpolate_10k", d)
    t_nak, _ = timed(21, lambda: make_interp_spline(u, interp_points, k=3))
    row("  same vs scipy not-a-knot (its default knots)", t_nak, "interpolate_10k", float("nan"), "other knots")

    # (d) surface on a grid: scipy's fastest path, sparse design matrices and a tensor contraction.
    tk50 = clamped(50, 3)

    def surf_eval_sparse():
        B = BSpline.design_matrix(surf_axis, tk50, 3)
        tmp = (B @ surf_ctrl.reshape(50, -1)).reshape(1000, 50, 3)
        return np.stack([(B @ tmp[:, :, k].T).T for k in range(3)], -1)

    t1, ref = timed(7, surf_eval_sparse)
    d = float(np.abs(load("surf").reshape(1000, 1000, 3) - ref).max())
    row("surface eval 50x50 ctrl on 1000x1000 grid", t1, "surface_eval_1000x1000", d, "scipy: sparse design matrices")
    row("  same, rayon (2 threads) vs scipy", t1, "surface_eval_1000x1000_rayon", d)

    # (e) surface least squares, two passes with the same knots; (f) surface interpolation.
    def surf_fit(grid, n=None):
        us, vs = grid_params(grid, 0), grid_params(grid, 1)
        if n is None:
            ku, kv = averaging_knots(us, 3), averaging_knots(vs, 3)
            fit = lambda: make_interp_spline(us, np.moveaxis(make_interp_spline(vs, grid, k=3, t=kv, axis=1).c, 0, 1),  # noqa: E731
                                             k=3, t=ku, axis=0).c
        else:
            ku, kv = lsq_knots(us, n, 3), lsq_knots(vs, n, 3)
            fit = lambda: make_lsq_spline(us, np.moveaxis(make_lsq_spline(vs, grid, kv, k=3, axis=1, method="norm-eq").c, 0, 1),  # noqa: E731
                                          ku, k=3, axis=0, method="norm-eq").c
        return fit

    t, ref = timed(21, surf_fit(slsq, 30))
    d = float(np.abs(load("slsq") - ref.reshape(-1, 3)).max())
    row("surface least squares 200x200 -> 30x30", t, "surface_lsq_200x200_30x30", d, "two passes, norm-eq")
    row("  same, both given the parameters", t, "surface_lsq_200x200_30x30_given",
        float(np.abs(load("slsq_given") - ref.reshape(-1, 3)).max()))
    t, ref = timed(21, surf_fit(sint))
    d = float(np.abs(load("sint") - ref.reshape(-1, 3)).max())
    row("surface interpolation 100x100", t, "surface_interp_100x100", d, "two passes")

    # (g) BEZ3-1000 at 1 mm: scipy's smallest make_lsq_spline (chord length, eq. 9.69 knots) meeting the
    # tolerance, found by increasing n_ctrl; errors are distances from the noise-free samples to a dense
    # polyline of the fit (200,001 vertices).
    from scipy.spatial import cKDTree

    def e_geo(spl):
        poly = spl(np.linspace(0, 1, 200_001))
        d, i = cKDTree(poly).query(bez_truth)
        return d

    rust_bez = json.loads((work / "rust_bez3.json").read_text())
    bez_rows = []
    for variant, pts in [("clean", bez_truth), ("noisy", bez_noisy)]:
        t0 = time.perf_counter()
        u = chord_params(pts)
        for n in range(4, 1000):
            spl = make_lsq_spline(u, pts, lsq_knots(u, n, 3), k=3, method="norm-eq")
            d = e_geo(spl)
            if d.max() <= 1e-3:
                break
        search = time.perf_counter() - t0
        t_fit, _ = timed(21, lambda: make_lsq_spline(u, pts, lsq_knots(u, n, 3), k=3, method="norm-eq"))
        r = rust_bez[f"bez3_{variant}"]
        bez_rows.append({"variant": variant, "scipy_n_ctrl": n, "scipy_mean": float(d.mean()), "scipy_max": float(d.max()),
                         "scipy_fit_ms": 1e3 * t_fit, "scipy_search_s": search, "rust_n_ctrl": r["n_ctrl"],
                         "rust_mean": r["mean"], "rust_max": r["max"], "rust_ms_with_search": 1e3 * r["seconds"]})

    print(f"scipy {scipy.__version__}, numpy {np.__version__}, one BLAS thread; medians; ratio = scipy / Rust")
    print("Rust timings include parameterisation and knots; scipy gets them precomputed.")
    print(f"{'operation':<48} {'scipy ms':>9} {'Rust ms':>9} {'ratio':>7} {'max |diff|':>11}")
    for r in rows:
        print(f"{r['operation']:<48} {r['scipy_ms']:>9.3f} {r['rust_ms']:>9.3f} {r['ratio']:>6.2f}x {r['max_abs_diff']:>11.1e}")
    print()
    print("BEZ3-1000, max error <= 1e-3: scipy smallest make_lsq_spline vs manikin fit_tolerance")
    print(f"{'data':<6} {'scipy n':>7} {'mean':>9} {'max':>9} {'fit ms':>7} {'search s':>8} | {'ours n':>6} {'mean':>9} {'max':>9} {'ms (search incl.)':>17}")
    for b in bez_rows:
        print(f"{b['variant']:<6} {b['scipy_n_ctrl']:>7} {b['scipy_mean']:>9.2e} {b['scipy_max']:>9.2e} {b['scipy_fit_ms']:>7.3f} "
              f"{b['scipy_search_s']:>8.3f} | {b['rust_n_ctrl']:>6} {b['rust_mean']:>9.2e} {b['rust_max']:>9.2e} {b['rust_ms_with_search']:>17.3f}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps({"scipy": scipy.__version__, "rows": rows, "bez3": bez_rows}, indent=2))


if __name__ == "__main__":
    main()
