"""Writes the noise of the noisy BEZ3-1000 variant (numpy default_rng(12345), sigma 1e-4, shape (1000, 3)) as
little-endian f64, so the Rust example adds exactly the noise the scipy baseline used.

    python3 scripts/reference/bez3_noise.py crates/bspline/tests/fixtures/bez3_noise_f64le.bin
"""
import sys

import numpy as np

noise = np.random.default_rng(12345).normal(scale=1e-4, size=(1000, 3))
noise.astype("<f8").tofile(sys.argv[1])
print(f"wrote {noise.shape} noise, std {noise.std():.3e}, to {sys.argv[1]}")
