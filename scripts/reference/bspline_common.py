"""The parameterisation and knot rules of manikin-bspline, in numpy, so scipy can be given identical inputs."""
import numpy as np


def chord_params(pts, closed=False):
    """Chord-length parameters in [0, 1] (closed: [0, 1), the closing chord included)."""
    seg = np.linalg.norm(np.diff(np.vstack([pts, pts[:1]]) if closed else pts, axis=0), axis=1)
    u = np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()
    if closed:
        return u[:-1]
    u[-1] = 1.0  # exactly, as the Rust side sets it
    return u


def grid_params(grid, axis):
    """Averaged chord-length parameters of a (rows, cols, 3) grid along rows (axis 0) or columns (axis 1)."""
    lines = [grid[:, l] for l in range(grid.shape[1])] if axis == 0 else [grid[k, :] for k in range(grid.shape[0])]
    return np.mean([chord_params(line) for line in lines], axis=0)


def averaging_knots(u, p):
    """Clamped knots by averaging p consecutive parameters (NURBS Book eq. 9.8), for interpolation."""
    m = len(u)
    interior = [u[j:j + p].sum() / p for j in range(1, m - p)]
    return np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])


def lsq_knots(u, n, p):
    """Clamped knots for a least-squares fit with n control points (NURBS Book eq. 9.68-9.69)."""
    m = len(u)
    d = m / (n - p)
    interior = []
    for j in range(1, n - p):
        x = j * d
        i = min(max(int(np.floor(x)), 1), m - 1)
        a = x - i
        interior.append((1 - a) * u[i - 1] + a * u[i])
    return np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
