#!/usr/bin/env python3
"""Golden keys from OctoMap itself (PyPI pyoctomap): coordToKeyChecked, keyToCoord and
keyToCoord at coarser depths for coordinates at cell boundaries, just inside and
outside them, negative values and the edges of the tree's range.

Writes crates/map/tests/golden/octomap/keys.json (run from the repository root):
  python3 reference/octomap_keys.py
Coordinates are passed as float32 (pyoctomap converts to OctoMap's float point3d), so
the golden file holds them as the exact float32 values.
"""
import json
import pathlib

import numpy as np
import pyoctomap

OUT = pathlib.Path("crates/map/tests/golden/octomap/keys.json")
RESOLUTIONS = [0.01, 0.02, 0.05, 0.1, 0.3]
DEPTHS = [1, 8, 12, 15, 16]


def coords_for(res: float):
    base = [0.0, -0.0, res, -res, 0.5 * res, -0.5 * res, 3 * res, -3 * res, 1.234567, -1.234567,
            12.3456, -0.7, 0.7, 32767 * res, 32768 * res, -32768 * res, -32769 * res]
    out = []
    for c in base:
        f = np.float32(c)
        # the float just below and just above each value: cell boundaries are where
        # the float/double rounding of floor(c / res) matters
        out += [f, np.nextafter(f, np.float32(-np.inf)), np.nextafter(f, np.float32(np.inf))]
    return out


def main() -> None:
    rng = np.random.default_rng(7)
    cases = []
    for res in RESOLUTIONS:
        tree = pyoctomap.OcTree(res)
        cs = coords_for(res)
        rand = rng.uniform(-5.0, 5.0, size=(30, 3)).astype(np.float32)
        triples = [(c, np.float32(0.0), -c) for c in cs] + [tuple(r) for r in rand]
        for x, y, z in triples:
            p = np.array([x, y, z], dtype=np.float64)
            ok, key = tree.coordToKeyChecked(p)
            case = {"res": res, "point": [float(x), float(y), float(z)]}
            if ok:
                k = [int(key[0]), int(key[1]), int(key[2])]
                case["key"] = k
                case["center"] = [float(v) for v in tree.keyToCoord(key)]
                case["center_at_depth"] = {
                    str(d): [float(v) for v in tree.keyToCoord(key, d)] for d in DEPTHS
                }
            else:
                case["key"] = None
            cases.append(case)
    doc = {"source": "pyoctomap " + pyoctomap.__version__ + " (OctoMap 1.10)", "cases": cases}
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(doc, indent=None) + "\n")
    print(f"wrote {OUT} ({len(cases)} cases)")


if __name__ == "__main__":
    main()
