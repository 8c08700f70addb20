#!/usr/bin/python3
"""Two real floor maps side by side as one map_server map (make bench's building-scale global
localization): the first where its YAML puts it, the second to its right, past a gap of unknown
cells, both at the first's resolution (the second resampled: a cell is occupied when any of its
source cells is, free when most are, else unknown). A log localised in the result has the first
map's coordinates, and the second map is a whole building of look-alike corridors beside it.

usage: side_by_side_map.py FIRST.yaml SECOND.yaml OUT.yaml [--gap M]
"""
import argparse
import os
import sys

import numpy as np
import yaml

OCCUPIED, UNKNOWN, FREE = 0, 1, 2
PIXEL = {OCCUPIED: 0, UNKNOWN: 128, FREE: 254}  # trinary, negate 0: (255 - v) / 255 is P(occupied)


def load(path):
    """A map_server map as cell classes (row 0 at the bottom), its resolution and origin."""
    with open(path) as f:
        meta = yaml.safe_load(f)
    for field in ("image", "resolution", "origin"):
        if field not in meta:
            sys.exit("side_by_side_map: %s has no %s" % (path, field))
    image = os.path.join(os.path.dirname(path), meta["image"])
    with open(image, "rb") as f:
        if f.readline().strip() != b"P5":
            sys.exit("side_by_side_map: %s is not a binary PGM (P5)" % image)
        header = []
        while len(header) < 3:
            line = f.readline()
            if not line:
                sys.exit("side_by_side_map: %s ends in its header" % image)
            if not line.startswith(b"#"):
                header += [int(v) for v in line.split()]
        width, height, maxval = header
        pixels = np.frombuffer(f.read(width * height), dtype=np.uint8)
    if maxval != 255 or pixels.size != width * height:
        sys.exit("side_by_side_map: %s: %d of %d pixels at maxval %d" % (image, pixels.size, width * height, maxval))
    p = (255.0 - pixels.reshape(height, width).astype(float)) / 255.0
    if meta.get("negate", 0):
        p = 1.0 - p
    cells = np.full(p.shape, UNKNOWN, dtype=np.uint8)
    cells[p > meta.get("occupied_thresh", 0.65)] = OCCUPIED
    cells[p < meta.get("free_thresh", 0.196)] = FREE
    return cells[::-1], float(meta["resolution"]), meta["origin"]


def resample(cells, res, to):
    """Cells of `res` as cells of `to` (coarser): occupied if any source cell is, free if most are."""
    height, width = int(np.ceil(cells.shape[0] * res / to)), int(np.ceil(cells.shape[1] * res / to))
    rows = np.minimum((np.arange(cells.shape[0]) + 0.5) * res / to, height - 1).astype(int)
    cols = np.minimum((np.arange(cells.shape[1]) + 0.5) * res / to, width - 1).astype(int)
    occupied = np.zeros((height, width), dtype=int)
    free = np.zeros((height, width), dtype=int)
    count = np.zeros((height, width), dtype=int)
    r, c = np.meshgrid(rows, cols, indexing="ij")
    np.add.at(occupied, (r, c), cells == OCCUPIED)
    np.add.at(free, (r, c), cells == FREE)
    np.add.at(count, (r, c), 1)
    out = np.full((height, width), UNKNOWN, dtype=np.uint8)
    out[2 * free > count] = FREE
    out[occupied > 0] = OCCUPIED
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("out")
    parser.add_argument("--gap", type=float, default=2.0, help="[m] of unknown cells between the two")
    args = parser.parse_args()
    a, res, origin = load(args.first)
    b, res_b, _ = load(args.second)
    if res_b < res:
        b = resample(b, res_b, res)
    elif res_b != res:
        sys.exit("side_by_side_map: %s is coarser (%g m) than %s (%g m)" % (args.second, res_b, args.first, res))
    gap = int(round(args.gap / res))
    height = max(a.shape[0], b.shape[0])
    cells = np.full((height, a.shape[1] + gap + b.shape[1]), UNKNOWN, dtype=np.uint8)
    cells[: a.shape[0], : a.shape[1]] = a
    cells[: b.shape[0], a.shape[1] + gap :] = b
    pixels = np.vectorize(PIXEL.get, otypes=[np.uint8])(cells[::-1])
    image = os.path.splitext(args.out)[0] + ".pgm"
    with open(image, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (pixels.shape[1], pixels.shape[0]))
        f.write(pixels.tobytes())
    with open(args.out, "w") as f:
        f.write("# %s beside %s (scripts/dev/side_by_side_map.py)\n" % (args.first, args.second))
        yaml.safe_dump({"image": os.path.basename(image), "mode": "trinary", "resolution": res, "origin": origin,
                        "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}, f, default_flow_style=None)
    print("side_by_side_map: %s: %.0f x %.0f m" % (args.out, cells.shape[1] * res, cells.shape[0] * res))


if __name__ == "__main__":
    main()
