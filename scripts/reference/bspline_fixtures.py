"""Reference values from scipy for manikin-bspline's tests (crates/bspline/tests/scipy_reference.rs).

Every case gives scipy the same knots and parameters our code builds (chord-length parameters, knot averaging,
NURBS Book eq. 9.68/9.69 least-squares knots), so results must agree to rounding.

    python3 -m pip install numpy scipy
    python3 scripts/reference/bspline_fixtures.py > crates/bspline/tests/fixtures/scipy_reference.json
"""
import json
import sys

import numpy as np
import scipy
from scipy.interpolate import BSpline, insert, make_interp_spline, make_lsq_spline

from bspline_common import averaging_knots, chord_params, grid_params, lsq_knots


def wavy(m, rng, noise=0.0):
    t = np.linspace(0, 1, m)
    pts = np.stack([t, 0.3 * np.sin(5 * t), 0.2 * np.cos(3 * t)], axis=1)
    return pts + rng.normal(scale=noise, size=pts.shape) if noise else pts


rng = np.random.default_rng(7)
out = {"scipy": scipy.__version__, "numpy": np.__version__, "cases": {}}
cases = out["cases"]

# 1. Evaluation and derivatives of a cubic on non-uniform clamped knots.
p = 3
interior = np.sort(rng.uniform(0.02, 0.98, 16))
t = np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
c = rng.normal(size=(len(t) - p - 1, 3))
x = np.sort(rng.uniform(0, 1, 60))
x[0], x[-1] = 0.0, 1.0
spl = BSpline(t, c, p)
cases["evaluate"] = {
    "degree": p, "knots": t.tolist(), "ctrl": c.tolist(), "params": x.tolist(),
    "points": spl(x).tolist(), "d1": spl(x, nu=1).tolist(), "d2": spl(x, nu=2).tolist(),
}

# 2. Global interpolation with knot averaging (cubic and quintic), chord-length parameters.
for p in (3, 5):
    pts = wavy(40, rng, noise=0.01)
    u = chord_params(pts)
    tk = averaging_knots(u, p)
    s = make_interp_spline(u, pts, k=p, t=tk)
    cases[f"interpolate_p{p}"] = {"degree": p, "points": pts.tolist(), "ctrl": s.c.tolist()}

# 3. Periodic (closed) cubic interpolation: scipy puts the knots at the parameters, as we do for odd degrees.
th = np.linspace(0, 2 * np.pi, 33)[:-1]
ring = np.stack([0.16 * np.cos(th) * (1 + 0.05 * np.cos(3 * th)), 0.11 * np.sin(th), 0.01 * np.sin(2 * th)], axis=1)
u = chord_params(ring, closed=True)
s = make_interp_spline(np.append(u, 1.0), np.vstack([ring, ring[:1]]), k=3, bc_type="periodic")
probe = np.linspace(0, 1, 101)[:-1]
cases["interpolate_closed"] = {"degree": 3, "points": ring.tolist(), "params": probe.tolist(), "values": s(probe).tolist()}

# 4. Least squares, 400 noisy points -> 25 control points, eq. 9.68 knots.
pts = wavy(400, rng, noise=1e-3)
u = chord_params(pts)
tk = lsq_knots(u, 25, 3)
s = make_lsq_spline(u, pts, tk, k=3)
cases["least_squares"] = {"degree": 3, "control_points": 25, "points": pts.tolist(), "ctrl": s.c.tolist()}

# 5. Knot insertion (Boehm) twice at one value.
spl = BSpline(t, c, 3)
tck = insert(0.437, (t, c.T.tolist(), 3), m=2)
cases["insert_knot"] = {
    "degree": 3, "knots": t.tolist(), "ctrl": c.tolist(), "at": 0.437, "times": 2,
    "new_knots": list(map(float, tck[0])), "new_ctrl": np.array(tck[1]).T[: len(tck[0]) - 4].tolist(),
}

# 6. Bicubic surface interpolation of a 20x15 grid, two passes with averaged chord-length parameters.
rows, cols = 20, 15
th = np.linspace(0, np.pi, rows)
v = np.linspace(0, 1, cols)
TH, V = np.meshgrid(th, v, indexing="ij")
R = 0.15 + 0.03 * np.sin(2 * np.pi * V) + 0.01 * np.cos(3 * TH)
grid = np.stack([R * np.cos(TH) * (1 + 0.3 * V), 0.7 * R * np.sin(TH), 0.6 * V + 0.02 * np.sin(4 * TH) * V], axis=-1)
us = grid_params(grid, 0)
vs = grid_params(grid, 1)
su = make_interp_spline(vs, grid, k=3, t=averaging_knots(vs, 3), axis=1)
pu = make_interp_spline(us, np.moveaxis(su.c, 0, 1), k=3, t=averaging_knots(us, 3), axis=0)
cases["surface_interpolate"] = {
    "rows": rows, "cols": cols, "points": grid.reshape(-1, 3).tolist(),
    "ctrl": pu.c.reshape(-1, 3).tolist(),
}

json.dump(out, sys.stdout, separators=(",", ":"))
