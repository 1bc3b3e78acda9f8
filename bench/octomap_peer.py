#!/usr/bin/env python3
"""Peer benchmark: OctoMap's own insertPointCloud (PyPI pyoctomap) on the exact cloud
that `semcell bench octree --export DIR` measured, and the ratios ours / OctoMap.

Usage:
  semcell bench octree --export DIR --json > DIR/ours.json
  python3 bench/octomap_peer.py DIR [--repeats N]

DIR holds cloud.f64 (raw little-endian x y z doubles, world frame), meta.json
(origin, resolutions) and, optionally, ours.json (semcell's results; without it only
OctoMap's times are printed). Each case builds a fresh OcTree: one warm-up run, then N
timed runs; the median is reported, as on our side.

pyoctomap's insertPointCloud first copies the numpy rows into an octomap::Pointcloud
in a Python-level loop and refreshes the inner nodes afterwards. The "convert" row
times the copy alone (an insertion whose rays are all cut to zero length by max_range
1e-9, so OctoMap does no ray casting and no update); "OctoMap C++" subtracts it, an
estimate of the library's own time.
"""
import argparse
import json
import pathlib
import statistics
import sys
import time

import numpy as np
import pyoctomap


def timed(fn, repeats):
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--repeats", type=int, default=None)
    a = ap.parse_args()
    d = pathlib.Path(a.dir)
    meta = json.loads((d / "meta.json").read_text())
    points = np.fromfile(d / "cloud.f64", dtype="<f8").reshape(-1, 3)
    origin = np.array(meta["origin"], dtype=np.float64)
    repeats = a.repeats or meta["repeats"]
    ours = {}
    if (d / "ours.json").exists():
        for r in json.loads((d / "ours.json").read_text())["results"]:
            ours[(r["case"], r["resolution_m"])] = r["median_ms"]

    print(f"OctoMap (pyoctomap {pyoctomap.__version__}) insertPointCloud, {len(points)} points, {repeats} repeats")
    convert = timed(lambda: pyoctomap.OcTree(0.01).insertPointCloud(points, origin, max_range=1e-9), repeats)
    print(f"{'case':<18} {'res m':>6} {'OctoMap ms':>11} {'C++ ms':>8} {'ours ms':>8} {'ours/OctoMap':>13} {'ours/C++':>9}")
    print(f"{'convert (python)':<18} {'':>6} {convert:>11.1f}")
    rows = []
    for res in meta["resolutions"]:
        for case, disc in (("rays", False), ("rays+discretize", True)):
            def run():
                t = pyoctomap.OcTree(res)
                t.insertPointCloud(points, origin, discretize=disc)
            ms = timed(run, repeats)
            cpp = max(ms - convert, 1e-9)
            o = ours.get((case, res))
            ratio = f"{o / ms:13.3f}" if o else f"{'-':>13}"
            ratio_cpp = f"{o / cpp:9.3f}" if o else f"{'-':>9}"
            ostr = f"{o:8.1f}" if o else f"{'-':>8}"
            print(f"{case:<18} {res:>6} {ms:>11.1f} {cpp:>8.1f} {ostr} {ratio} {ratio_cpp}")
            rows.append({"case": case, "resolution_m": res, "octomap_ms": ms, "octomap_cpp_ms": cpp,
                         "ours_ms": o, "ratio": (o / ms) if o else None})
    (d / "peer.json").write_text(json.dumps({"convert_ms": convert, "rows": rows}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
