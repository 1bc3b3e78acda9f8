#!/usr/bin/env python3
"""Peers of `semcell bench fusion` on the exact input it exported: OctoMap's own
insertPointCloud (PyPI pyoctomap) on the same points, origins and max range, and
Open3D's TSDF integration (ScalableTSDFVolume, CPU) on the same depth images and poses
at the same voxel size; the table puts them beside ours, ms per frame.

Usage:
  semcell bench fusion --export DIR --json > DIR/ours.json
  python3 bench/fusion_peer.py DIR [--repeats N] [--warmup N] [--resolutions M,M]
                                   [--threads N,N] [--only octomap|open3d] [--json]

DIR holds meta.json, frame_NNN.points.f64 (x y z doubles, world frame: the points our
fusion inserts), frame_NNN.depth.u16 / .color.u8 (the images they come from) and,
optionally, ours.json (without it only the peers' times are printed).

As on our side, each case integrates the whole sequence into an empty map, frame after
frame: `warmup` untimed passes, then `repeats` timed ones; a pass's figure is its total
time over its frames, and the median over the passes is reported.

- OctoMap: OcTree(res), insertPointCloud(points, origin, max_range) per frame.
  pyoctomap copies the numpy rows into an octomap::Pointcloud in Python first; the
  "convert" figure times that copy alone (every ray cut to 1e-9 m, so no ray casting and
  no update), and "C++" subtracts it: an estimate of the library's own time. OctoMap
  (this build) has no OpenMP: one thread whatever --threads says.
- Open3D: ScalableTSDFVolume(voxel_length=res, sdf_trunc=4 res, no colour),
  integrate(rgbd, intrinsic, camera_from_world) per frame, the RGBD images made before
  timing (depth_scale and depth_trunc as ours); threads by o3d.utility.set_max_threads.
  A TSDF is a different map (signed distances, not occupancy): it is here as the
  common dense-fusion reference of the issue.
"""
import argparse
import json
import pathlib
import statistics
import sys
import time

import numpy as np


def passes(run_pass, frames, warmup, repeats):
    """Median ms per frame over `repeats` timed passes after `warmup`."""
    for _ in range(warmup):
        run_pass()
    per_frame = []
    for _ in range(repeats):
        t = time.perf_counter()
        run_pass()
        per_frame.append((time.perf_counter() - t) * 1e3 / frames)
    return statistics.median(per_frame), min(per_frame)


def load(d):
    meta = json.loads((d / "meta.json").read_text())
    w, h = meta["width"], meta["height"]
    frames = []
    for i, f in enumerate(meta["frames"]):
        pts = np.fromfile(d / f"frame_{i:03d}.points.f64", dtype="<f8")
        if pts.size != 3 * f["points"]:
            sys.exit(f"{d}/frame_{i:03d}.points.f64: {pts.size // 3} points, meta.json says {f['points']}")
        depth = np.fromfile(d / f"frame_{i:03d}.depth.u16", dtype="<u2")
        color = np.fromfile(d / f"frame_{i:03d}.color.u8", dtype="u1")
        if depth.size != w * h or color.size != 3 * w * h:
            sys.exit(f"{d}/frame_{i:03d}: images are not {w}x{h}")
        frames.append({
            "points": pts.reshape(-1, 3),
            "origin": np.array(f["origin"], dtype=np.float64),
            "pose": np.array(f["world_from_camera"], dtype=np.float64),
            "depth": depth.reshape(h, w),
            "color": color.reshape(h, w, 3),
        })
    return meta, frames


def octomap_rows(meta, frames, resolutions, warmup, repeats):
    import pyoctomap

    max_range = meta["max_range_m"] if meta["max_range_m"] is not None else -1.0
    n = len(frames)

    def convert_pass():
        t = pyoctomap.OcTree(0.01)
        for f in frames:
            t.insertPointCloud(f["points"], f["origin"], max_range=1e-9)

    convert, _ = passes(convert_pass, n, warmup, repeats)
    rows = []
    for res in resolutions:
        last = {}

        def run_pass():
            t = pyoctomap.OcTree(res)
            for f in frames:
                t.insertPointCloud(f["points"], f["origin"], max_range=max_range)
            last["tree"] = t

        med, mn = passes(run_pass, n, warmup, repeats)
        rows.append({"peer": "octomap", "resolution_m": res, "threads": 1, "ms_per_frame": med,
                     "min_ms_per_frame": mn, "cpp_ms_per_frame": max(med - convert, 1e-9),
                     "convert_ms_per_frame": convert, "leaves": last["tree"].getNumLeafNodes(),
                     "version": pyoctomap.__version__})
    return rows


def open3d_rows(meta, frames, resolutions, threads, warmup, repeats):
    import open3d as o3d

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    k = o3d.camera.PinholeCameraIntrinsic(meta["width"], meta["height"], meta["fx"], meta["fy"],
                                          meta["cx"], meta["cy"])
    rgbds = [
        o3d.geometry.RGBDImage.create_from_color_and_depth(
            o3d.geometry.Image(np.ascontiguousarray(f["color"])),
            o3d.geometry.Image(np.ascontiguousarray(f["depth"])),
            depth_scale=meta["depth_scale"], depth_trunc=meta["max_depth_m"],
            convert_rgb_to_intensity=False)
        for f in frames
    ]
    extrinsics = [np.linalg.inv(f["pose"]) for f in frames]
    rows = []
    for t in threads:
        o3d.utility.set_max_threads(t)
        for res in resolutions:
            def run_pass():
                v = o3d.pipelines.integration.ScalableTSDFVolume(
                    voxel_length=res, sdf_trunc=4 * res,
                    color_type=o3d.pipelines.integration.TSDFVolumeColorType.NoColor)
                for rgbd, e in zip(rgbds, extrinsics):
                    v.integrate(rgbd, k, e)

            med, mn = passes(run_pass, len(frames), warmup, repeats)
            rows.append({"peer": "open3d_tsdf", "resolution_m": res, "threads": t, "ms_per_frame": med,
                         "min_ms_per_frame": mn, "version": o3d.__version__})
    return rows


def ours_index(d):
    p = d / "ours.json"
    if not p.exists():
        return None, {}
    ours = json.loads(p.read_text())
    idx = {(r["case"], r["resolution_m"], r["threads"]): r for r in ours["results"]}
    return ours, idx


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", type=pathlib.Path)
    ap.add_argument("--repeats", type=int)
    ap.add_argument("--warmup", type=int)
    ap.add_argument("--resolutions", type=lambda s: [float(x) for x in s.split(",")])
    ap.add_argument("--threads", type=lambda s: [int(x) for x in s.split(",")])
    ap.add_argument("--only", choices=["octomap", "open3d"])
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    meta, frames = load(a.dir)
    resolutions = a.resolutions or meta["resolutions"]
    threads = a.threads or meta["threads"]
    warmup = meta["warmup"] if a.warmup is None else a.warmup
    repeats = a.repeats or meta["repeats"]
    ours, idx = ours_index(a.dir)
    if ours is not None:
        pts = sum(f["points"].shape[0] for f in frames) / len(frames)
        for r in ours["results"]:
            if r["case"] == "fusion" and abs(r["points_per_frame"] - pts) > 1e-6:
                sys.exit(f"ours.json inserted {r['points_per_frame']} points per frame, the export holds {pts}")

    rows = []
    if a.only in (None, "octomap"):
        rows += octomap_rows(meta, frames, resolutions, warmup, repeats)
    if a.only in (None, "open3d"):
        rows += open3d_rows(meta, frames, resolutions, threads, warmup, repeats)
    for r in rows:
        for case in ("fusion", "occupancy", "live"):
            t = r["threads"] if r["peer"] == "open3d_tsdf" else 1
            o = idx.get((case, r["resolution_m"], t))
            r[f"ours_{case}_ms_per_frame"] = o["ms_per_frame"]["median_ms"] if o else None
    if a.json:
        json.dump({"input": meta["input"], "frames": len(frames), "warmup": warmup, "repeats": repeats,
                   "rows": rows}, sys.stdout, indent=2)
        print()
        return 0
    npts = sum(f["points"].shape[0] for f in frames) / len(frames)
    print(f"{meta['input']}: {len(frames)} frames, {npts:.0f} points per frame, max range {meta['max_range_m']} m;"
          f" {warmup} warm-up + {repeats} timed passes; ms per frame (median over passes)")
    print(f"{'peer':<12} {'res m':>6} {'thr':>4} {'peer ms':>9} {'peer C++':>9} {'ours fusion':>12}"
          f" {'ours occ.':>10} {'peer/fusion':>12} {'C++/fusion':>11}")
    for r in rows:
        f, o = r["ours_fusion_ms_per_frame"], r["ours_occupancy_ms_per_frame"]
        cpp = r.get("cpp_ms_per_frame")
        fmt = lambda v, w: f"{v:>{w}.1f}" if v is not None else f"{'-':>{w}}"
        ratio = lambda num: f"{num / f:>11.2f}x" if (f and num) else f"{'-':>12}"
        print(f"{r['peer']:<12} {r['resolution_m']:>6} {r['threads']:>4} {r['ms_per_frame']:>9.1f} {fmt(cpp, 9)}"
              f" {fmt(f, 12)} {fmt(o, 10)} {ratio(r['ms_per_frame'])} {ratio(cpp)[1:] if cpp else '-':>11}")
    print("peer/fusion: how many times faster our fusion (occupancy + per-leaf classes) is than the peer;"
          " C++/fusion: the same against OctoMap's time without pyoctomap's Python copy")
    return 0


if __name__ == "__main__":
    sys.exit(main())
