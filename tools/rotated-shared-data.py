#!/usr/bin/env python3
"""Writes rotated copies of the clean polygons of ../shared/data.

usage: tools/rotated-shared-data.py OUTDIR [ANGLES]

ANGLES is a comma-separated list of degrees (default 7.3,30,45). Every
polygon of ../shared/data/INDEX.csv whose category is clean or clean-pslg
and that is a CG:SHOP 2025 instance (its region boundary alone, as
--boundary-only reads it) or an earcut ring fixture is rotated about the
centre of its bounding box and written to OUTDIR as an earcut-style rings
file, <stem>_rot<angle>.json (coordinates as Python's shortest repr of the
rotated doubles). Rotated, the rectilinear ortho_* instances have edges in
two slanted directions and right angles rounded either way: input for the
general engine that real data does not give at these angles. Mesh them
with, e.g.:

  for f in OUTDIR/*.json; do build/nicemesh "$f" -o OUT/ -q || echo "$f"; done
"""
import csv
import json
import math
import os
import sys


def rings_of(row, path):
    if row["collection"].startswith("cgshop2025/") and row["file"].endswith(".instance.json"):
        with open(path) as f:
            d = json.load(f)
        return [[[d["points_x"][i], d["points_y"][i]] for i in d["region_boundary"]]]
    if row["collection"] == "earcut":
        with open(path) as f:
            d = json.load(f)
        if isinstance(d, list) and d and isinstance(d[0], list) and d[0] and isinstance(d[0][0], list):
            return d
    return None


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    angles = [float(a) for a in (sys.argv[2] if len(sys.argv) == 3 else "7.3,30,45").split(",")]
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data")
    os.makedirs(out_dir, exist_ok=True)
    written = 0
    with open(os.path.join(data, "INDEX.csv")) as f:
        for row in csv.DictReader(f):
            if row["category"] not in ("clean", "clean-pslg"):
                continue
            rings = rings_of(row, os.path.join(data, row["collection"], row["file"]))
            if rings is None:
                continue
            xs = [p[0] for ring in rings for p in ring]
            ys = [p[1] for ring in rings for p in ring]
            cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
            stem = os.path.splitext(row["file"])[0].replace(".instance", "")
            for a in angles:
                c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
                rotated = [[[cx + c * (p[0] - cx) - s * (p[1] - cy), cy + s * (p[0] - cx) + c * (p[1] - cy)]
                            for p in ring] for ring in rings]
                with open(os.path.join(out_dir, "%s_rot%g.json" % (stem, a)), "w") as g:
                    json.dump(rotated, g)
                written += 1
    print("%d files in %s" % (written, out_dir))


if __name__ == "__main__":
    main()
