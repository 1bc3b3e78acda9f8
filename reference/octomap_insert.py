#!/usr/bin/env python3
"""Insert a point cloud into OctoMap itself (PyPI pyoctomap) and write the tree as .ot.

semcell's tests run this next to their own insertion of the same cloud and compare
the two trees node for node (structure and f32 log-odds), so "OctoMap semantics" is
checked against OctoMap's code, not a re-implementation.

Usage:
  octomap_insert.py CLOUD OUT.ot --resolution R --origin X Y Z
                    [--max-range M] [--discretize] [--scans K] [--bt OUT.bt]

CLOUD is raw little-endian float64, N rows of x y z (metres, map frame). With
--scans K the same cloud is inserted K times (to reach clamping). With --bt the tree
is also written with OctoMap's writeBinary (maximum likelihood). Prints one JSON
line: {"size": nodes, "leaves": leaf count}.
"""
import argparse
import json
import sys

import numpy as np
import pyoctomap


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cloud")
    ap.add_argument("out")
    ap.add_argument("--resolution", type=float, required=True)
    ap.add_argument("--origin", type=float, nargs=3, required=True)
    ap.add_argument("--max-range", type=float, default=-1.0)
    ap.add_argument("--discretize", action="store_true")
    ap.add_argument("--scans", type=int, default=1)
    ap.add_argument("--bt")
    a = ap.parse_args()

    points = np.fromfile(a.cloud, dtype="<f8").reshape(-1, 3)
    tree = pyoctomap.OcTree(a.resolution)
    origin = np.array(a.origin, dtype=np.float64)
    for _ in range(a.scans):
        # OctoMap's own batch insertion: float point3d, KeySet of free and occupied
        # cells, non-lazy updates with pruning; pyoctomap then refreshes inner nodes.
        tree.insertPointCloud(points, origin, max_range=a.max_range, discretize=a.discretize)
    if not tree.write(a.out):
        print(f"error: could not write {a.out}", file=sys.stderr)
        return 1
    summary = {"size": tree.size(), "leaves": tree.getNumLeafNodes()}
    # writeBinary converts the tree to maximum likelihood, so it comes last.
    if a.bt and not tree.writeBinary(a.bt):
        print(f"error: could not write {a.bt}", file=sys.stderr)
        return 1
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
