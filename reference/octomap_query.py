#!/usr/bin/env python3
"""Ask OctoMap itself (PyPI pyoctomap) about a .bt or .ot file at given points.

semcell's tests write a map with semcell, then compare these answers with their own
at every point.

Usage:
  octomap_query.py TREE POINTS

TREE is a .bt (read with OcTree.readBinary) or a .ot (ColorOcTree.read when the
header says ColorOcTree, else OcTree.read). POINTS is raw little-endian float64,
N rows of x y z. Prints JSON:
  {"type": tree type, "resolution": r, "size": nodes, "leaves": n,
   "log_odds": [f32 value or null per point], "occupied": [true/false/null],
   "color": [[r, g, b] or null per point] (ColorOcTree only)}
"""
import json
import sys

import numpy as np
import pyoctomap


def load(path: str):
    if path.endswith(".bt"):
        tree = pyoctomap.OcTree(0.1)
        if not tree.readBinary(path):
            raise SystemExit(f"error: OctoMap could not read {path}")
        return tree, "OcTree"
    with open(path, "rb") as f:
        head = f.read(400).decode("latin-1")
    kind = "ColorOcTree" if "id ColorOcTree" in head else "OcTree"
    cls = pyoctomap.ColorOcTree if kind == "ColorOcTree" else pyoctomap.OcTree
    tree = cls(0.1).read(path)
    if tree is None:
        raise SystemExit(f"error: OctoMap could not read {path}")
    return tree, kind


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tree, kind = load(sys.argv[1])
    points = np.fromfile(sys.argv[2], dtype="<f8").reshape(-1, 3)
    log_odds, occupied, colors = [], [], []
    for p in points:
        node = tree.search(p)
        if node is None:
            log_odds.append(None)
            occupied.append(None)
            colors.append(None)
            continue
        log_odds.append(float(node.getLogOdds()))
        occupied.append(bool(tree.isNodeOccupied(node)))
        if kind == "ColorOcTree":
            c = node.getColor()
            colors.append([int(c[0]), int(c[1]), int(c[2])])
    out = {
        "type": kind,
        "resolution": tree.getResolution(),
        "size": tree.size(),
        "leaves": tree.getNumLeafNodes(),
        "log_odds": log_odds,
        "occupied": occupied,
    }
    if kind == "ColorOcTree":
        out["color"] = colors
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
