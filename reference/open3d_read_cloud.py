#!/usr/bin/env python3
"""Reads PLY or PCD files with Open3D and prints what Open3D sees, as JSON on stdout.

Used by crates/io/tests/cloud_files.rs to check that Open3D (a reader nobody here
wrote) gets the same points, colours and labels from our files.

    python3 reference/open3d_read_cloud.py cloud.ply [more.pcd ...]

Output: a JSON list with, per file, {"open3d": version, "points": [[x, y, z], ...], "colors": [[r, g, b], ...]
(0-1 floats, legacy reader), "labels": [...] or null (tensor reader's `label`)}.
Floats are printed with repr, so they round-trip exactly.
"""
import json
import sys

import numpy as np
import open3d as o3d


def read(path: str) -> dict:
    legacy = o3d.io.read_point_cloud(path)
    tensor = o3d.t.io.read_point_cloud(path)
    labels = None
    if "label" in tensor.point:
        labels = tensor.point["label"].numpy().reshape(-1).astype(np.int64).tolist()
    return {
        "open3d": o3d.__version__,
        "points": np.asarray(legacy.points).tolist(),
        "colors": np.asarray(legacy.colors).tolist(),
        "labels": labels,
    }


def main() -> int:
    # Open3D logs to stdout; keep stdout for the JSON.
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    json.dump([read(p) for p in sys.argv[1:]], sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
