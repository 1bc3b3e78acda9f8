#!/usr/bin/env python3
"""Open3D side by side with `semcell bench cloud` on the same RGB-D frame.

Runs `semcell bench cloud --json` (extra arguments after `--` are passed on), reads the
exact input it used (files, depth scale, truncation, intrinsics, voxel size), times
Open3D 0.20 on it with the same warm-up and repeat counts, and prints both with the
ratio ours / Open3D (below 1 means semcell is faster):

    python3 bench/open3d_peer.py
    python3 bench/open3d_peer.py -- --dataset ../shared/data/rgbd/apc_shelf --max-depth 0.8
    python3 bench/open3d_peer.py --ours ours.json      # a saved `semcell bench cloud --json`

Cases, each the same work on both sides:
  read_frame         decode the colour and depth files: Open3D io.read_image twice
                     (semcell decodes the two on two threads)
  rgbd_to_cloud      raw 16-bit depth + 8-bit colour in memory -> coloured point cloud:
                     Open3D RGBDImage.create_from_color_and_depth (depth to float,
                     truncation) + PointCloud.create_from_rgbd_image
  voxel_down_sample  that cloud -> one point per voxel: Open3D voxel_down_sample
The last two run on one thread on both sides.
"""
import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import open3d as o3d


def measure(fn, warmup: int, repeats: int) -> list:
    for _ in range(warmup):
        fn()
    ms = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ms.append((time.perf_counter() - t) * 1e3)
    return sorted(ms)


def rank(ms: list, q: float) -> float:
    """Nearest-rank percentile of sorted samples (as semcell reports it)."""
    import math

    return ms[min(len(ms), max(1, math.ceil(q * len(ms)))) - 1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = Path(__file__).resolve().parent.parent
    ap.add_argument("--semcell", default=str(root / "target/release/semcell"), help="the semcell binary")
    ap.add_argument("--ours", type=Path, help="use this saved `semcell bench cloud --json` instead of running it")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    ap.add_argument("rest", nargs="*", help="arguments for `semcell bench cloud` (after --)")
    args = ap.parse_args()
    if args.ours:
        ours = json.loads(args.ours.read_text())
    else:
        out = subprocess.run([args.semcell, "bench", "cloud", "--json", *args.rest], capture_output=True, text=True)
        if out.returncode != 0:
            sys.stderr.write(out.stderr)
            return out.returncode
        ours = json.loads(out.stdout)
    inp = ours["input"]
    if not inp.get("color") or not inp.get("depth"):
        sys.exit("the semcell report names no colour/depth files")

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    color = o3d.io.read_image(inp["color"])
    depth = o3d.io.read_image(inp["depth"])
    intrinsic = o3d.camera.PinholeCameraIntrinsic(
        inp["width"], inp["height"], inp["fx"], inp["fy"], inp["cx"], inp["cy"]
    )

    def to_cloud():
        rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
            color, depth, depth_scale=inp["depth_scale"], depth_trunc=inp["max_depth_m"], convert_rgb_to_intensity=False
        )
        return o3d.geometry.PointCloud.create_from_rgbd_image(rgbd, intrinsic)

    pcd = to_cloud()
    voxel = ours["voxel_size_m"]
    vox = pcd.voxel_down_sample(voxel)
    if len(pcd.points) != ours["points"] or len(vox.points) != ours["voxels"]:
        sys.exit(
            f"inputs differ: Open3D {len(pcd.points)} points / {len(vox.points)} voxels, "
            f"semcell {ours['points']} / {ours['voxels']}"
        )
    w, r = ours["warmup"], ours["repeats"]
    theirs = {
        "read_frame": measure(lambda: (o3d.io.read_image(inp["color"]), o3d.io.read_image(inp["depth"])), w, r),
        "rgbd_to_cloud": measure(to_cloud, w, r),
        "voxel_down_sample": measure(lambda: pcd.voxel_down_sample(voxel), w, r),
    }
    rows = []
    for t in ours["results"]:
        ms = theirs[t["case"]]
        o = {"median_ms": statistics.median(ms), "p90_ms": rank(ms, 0.9), "min_ms": ms[0]}
        rows.append(
            {
                "case": t["case"],
                "semcell": {k: t[k] for k in ("median_ms", "p90_ms", "min_ms")},
                "open3d": o,
                "ratio_median": t["median_ms"] / o["median_ms"],
                "ratio_p90": t["p90_ms"] / o["p90_ms"],
            }
        )
    if args.json:
        json.dump({"input": inp, "points": ours["points"], "voxels": ours["voxels"], "open3d": o3d.__version__, "warmup": w, "repeats": r, "results": rows}, sys.stdout, indent=2)
        print()
        return 0
    print(f"input: {inp['description']} (frame {inp['frame']})")
    print(f"{ours['points']} points, {ours['voxels']} voxels of {voxel} m; Open3D {o3d.__version__}; {w} warm-up + {r} timed runs each")
    print(f"{'case':<20} {'semcell median':>14} {'Open3D median':>14} {'ratio':>7} {'semcell p90':>12} {'Open3D p90':>11} {'ratio':>7}")
    for row in rows:
        s, o = row["semcell"], row["open3d"]
        print(
            f"{row['case']:<20} {s['median_ms']:>11.3f} ms {o['median_ms']:>11.3f} ms {row['ratio_median']:>7.3f}"
            f" {s['p90_ms']:>9.3f} ms {o['p90_ms']:>8.3f} ms {row['ratio_p90']:>7.3f}"
        )
    print("ratio = semcell / Open3D (below 1: semcell is faster)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
