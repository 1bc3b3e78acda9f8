#!/usr/bin/env python3
"""Open3D's point clouds and voxel grids on real RGB-D frames: the reference that
semcell-map's `cloud_from_rgbd` and `VoxelGrid` are compared with.

For each case below it runs, with Open3D 0.20,

    rgbd = RGBDImage.create_from_color_and_depth(color, depth, depth_scale,
                                                 depth_trunc, convert_rgb_to_intensity=False)
    pcd = PointCloud.create_from_rgbd_image(rgbd, PinholeCameraIntrinsic(w, h, fx, fy, cx, cy))
    vox = pcd.voxel_down_sample(0.01)

and writes a compact golden file per case (point count, bounding box, every k-th point
with its index, the voxel count, every k-th voxel of the lexicographically sorted voxel
centroids; all of them when there are at most 4000), small enough to commit:

    python3 reference/open3d_clouds.py --out crates/map/tests/golden/open3d

With --full DIR it also writes every point and every voxel as raw little-endian float64
(`<case>.points.f64`: x y z r g b per point, colours in 0-1 as Open3D keeps them;
`<case>.voxels.f64`: the same per voxel, in Open3D's output order), which the live test
in crates/map/tests/cloud_open3d.rs compares with ours one by one.

The shared data folder is $SEMCELL_SHARED, else ../shared next to the repository.
"""
import argparse
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import open3d as o3d

VOXEL_SIZE_M = 0.01
# About this many points and voxels go into each golden file (every k-th); the voxel
# count keeps apc_shelf's whole 1 cm result (3585 voxels) and files near 0.5 MB.
POINT_SAMPLES = 1000
VOXEL_SAMPLES = 4000

CASES = [
    {
        # TUM fr1/desk, first frame; TUM's calibrated fr1 intrinsics (fx != fy, cx and
        # cy off-centre) and a truncation that cuts part of the desk (depth 0.74-2.03 m).
        "name": "tum_fr1_desk",
        "color": "data/rgbd/tum_fr1_desk/rgb/1305031453.359684.png",
        "depth": "data/rgbd/tum_fr1_desk/depth/1305031453.374112.png",
        "depth_scale": 5000.0,
        "depth_trunc_m": 1.5,
        "intrinsics": {"width": 640, "height": 480, "fx": 517.3, "fy": 516.5, "cx": 318.6, "cy": 255.3},
    },
    {
        # apc_shelf (tsdf-fusion sample), first frame; intrinsics.K.txt of the sample,
        # truncation at 0.8 m as tsdf-fusion's demo uses (depth 0.13-1.38 m).
        "name": "apc_shelf",
        "color": "data/rgbd/apc_shelf/old-version/data/sample/frame-000015.color.png",
        "depth": "data/rgbd/apc_shelf/old-version/data/sample/frame-000015.depth.png",
        "depth_scale": 1000.0,
        "depth_trunc_m": 0.8,
        "intrinsics": {
            "width": 640,
            "height": 480,
            "fx": 615.1951904296875,
            "fy": 615.19525146484375,
            "cx": 298.44268798828125,
            "cy": 247.51919555664062,
        },
    },
    {
        # Redwood living room (JPEG colour), first frame, Open3D's PrimeSense default
        # intrinsics. Only in --full (live) runs: JPEG decoders differ slightly, so its
        # colours are compared with a tolerance and it gets no golden file.
        "name": "open3d_redwood",
        "golden": False,
        "color": "data/rgbd/open3d_redwood/RGBD/color/00000.jpg",
        "depth": "data/rgbd/open3d_redwood/RGBD/depth/00000.png",
        "depth_scale": 1000.0,
        "depth_trunc_m": 3.0,
        "intrinsics": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5},
    },
]


def shared_dir() -> Path:
    env = os.environ.get("SEMCELL_SHARED")
    if env:
        return Path(env)
    return Path(__file__).resolve().parent.parent.parent / "shared"


def run_case(case: dict, shared: Path):
    color = o3d.io.read_image(str(shared / case["color"]))
    depth = o3d.io.read_image(str(shared / case["depth"]))
    rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
        color,
        depth,
        depth_scale=case["depth_scale"],
        depth_trunc=case["depth_trunc_m"],
        convert_rgb_to_intensity=False,
    )
    k = case["intrinsics"]
    intrinsic = o3d.camera.PinholeCameraIntrinsic(k["width"], k["height"], k["fx"], k["fy"], k["cx"], k["cy"])
    pcd = o3d.geometry.PointCloud.create_from_rgbd_image(rgbd, intrinsic)
    vox = pcd.voxel_down_sample(VOXEL_SIZE_M)
    points = np.hstack([np.asarray(pcd.points), np.asarray(pcd.colors)])
    voxels = np.hstack([np.asarray(vox.points), np.asarray(vox.colors)])
    return points, voxels


def golden(case: dict, points: np.ndarray, voxels: np.ndarray) -> dict:
    n, m = len(points), len(voxels)
    every = max(1, math.ceil(n / POINT_SAMPLES))
    idx = np.arange(0, n, every)
    # Colours are u8 / 255 in Open3D: store them back as exact integers.
    point_rows = [
        [int(i), *map(float, points[i, :3]), *[int(round(c * 255.0)) for c in points[i, 3:]]] for i in idx
    ]
    order = np.lexsort((voxels[:, 2], voxels[:, 1], voxels[:, 0]))
    vevery = max(1, math.ceil(m / VOXEL_SAMPLES))
    # Voxel colours are means of u8 / 255: store them scaled to 0-255, as doubles.
    voxel_rows = [[*map(float, voxels[i, :3]), *map(float, voxels[i, 3:] * 255.0)] for i in order[::vevery]]
    return {
        "generator": "reference/open3d_clouds.py",
        "open3d": o3d.__version__,
        "case": case,
        "points": {
            "count": n,
            "min": points[:, :3].min(axis=0).tolist(),
            "max": points[:, :3].max(axis=0).tolist(),
            "every": every,
            "sample": point_rows,
        },
        "voxels": {
            "voxel_size_m": VOXEL_SIZE_M,
            "count": m,
            "every": vevery,
            "sample": voxel_rows,
        },
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, help="directory for the compact golden JSON files")
    ap.add_argument("--full", type=Path, help="directory for every point and voxel (raw float64) plus the JSON")
    ap.add_argument("--shared", type=Path, default=None, help="shared data folder (default: $SEMCELL_SHARED or ../shared)")
    args = ap.parse_args()
    if not args.out and not args.full:
        ap.error("give --out and/or --full")
    shared = args.shared or shared_dir()
    for case in CASES:
        points, voxels = run_case(case, shared)
        g = golden(case, points, voxels)
        for d in [args.out if case.get("golden", True) else None, args.full]:
            if d:
                d.mkdir(parents=True, exist_ok=True)
                (d / f"{case['name']}.json").write_text(json.dumps(g, indent=None, separators=(",", ":")) + "\n")
        if args.full:
            points.astype("<f8").tofile(args.full / f"{case['name']}.points.f64")
            voxels.astype("<f8").tofile(args.full / f"{case['name']}.voxels.f64")
        print(f"{case['name']}: {len(points)} points, {len(voxels)} voxels of {VOXEL_SIZE_M} m", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
