"""Writes crates/texgan/prints/prints.png: the image prints of the synthetic garments, four 64² crops of
public-domain and CC0 photos that scikit-image ships (`skimage.data`; sources and licences in
crates/texgan/prints/README.md).

    python -m venv venv && venv/bin/pip install scikit-image==0.26.0 pillow
    venv/bin/python scripts/texgan/prints.py
"""
from pathlib import Path

import numpy as np
from PIL import Image
from skimage import data

ROOT = Path(__file__).resolve().parents[2]
# (image, crop (x0, y0, side)): the picture's subject, square.
CROPS = [
    (data.chelsea, (130, 20, 220)),       # Chelsea the cat, CC0 (Stefan van der Walt)
    (data.coffee, (180, 20, 300)),        # a coffee cup, CC0 (Rachel Michetti)
    (data.astronaut, (150, 20, 200)),     # Eileen Collins, NASA, public domain
    (data.hubble_deep_field, (300, 300, 300)),  # Hubble eXtreme Deep Field, NASA, public domain
]


def main():
    tiles = []
    for image, (x0, y0, side) in CROPS:
        crop = image()[y0:y0 + side, x0:x0 + side, :3]
        tiles.append(np.asarray(Image.fromarray(crop).resize((64, 64), Image.LANCZOS)))
    out = ROOT / "crates/texgan/prints/prints.png"
    Image.fromarray(np.concatenate(tiles, axis=1)).save(out, optimize=True)
    print(f"wrote {out}: {len(tiles)} prints of 64²")


if __name__ == "__main__":
    main()
