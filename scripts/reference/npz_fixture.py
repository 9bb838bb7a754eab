"""A small .npz in the shape of the official SMPL-X files' quirks, for manikin-io's reader tests: a pickled dict
(like `joint2num`), a Fortran-ordered array, several dtypes, and a compressed member.

    python3 scripts/reference/npz_fixture.py crates/io/tests/fixtures
"""
import sys
from pathlib import Path

import numpy as np

out = Path(sys.argv[1])
grid = np.arange(24, dtype=np.float64).reshape(2, 3, 4)
np.savez(
    out / "quirks.npz",
    v_template=np.array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]], dtype=np.float32),
    f=np.array([[0, 1, 2]], dtype=np.uint32),
    kintree_table=np.array([[4294967295, 0], [0, 1]], dtype=np.int64),
    fortran=np.asfortranarray(grid),
    joint2num=np.array({"pelvis": 0, "spine": 1}, dtype=object),
    flag=np.array([True, False]),
)
np.savez_compressed(out / "compressed.npz", big=np.linspace(0, 1, 1000).reshape(10, 100))
print("wrote", out / "quirks.npz", out / "compressed.npz")
