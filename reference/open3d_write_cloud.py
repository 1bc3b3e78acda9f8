#!/usr/bin/env python3
"""Writes a point cloud with Open3D in the formats Open3D (and PCL) users produce, so
that crates/io/tests/cloud_files.rs can check that our readers take them.

    python3 reference/open3d_write_cloud.py IN.ply OUT_DIR

Reads IN.ply (legacy reader: points and colours), and writes into OUT_DIR:
  compressed.pcd  PCD DATA binary_compressed (LZF, field-major), Open3D's default
  binary.pcd      PCD DATA binary
  ascii.pcd       PCD DATA ascii
  binary.ply      PLY binary_little_endian (double x y z, uchar colours)
  ascii.ply       PLY ascii
"""
import sys
from pathlib import Path

import open3d as o3d


def main() -> int:
    src, out = sys.argv[1], Path(sys.argv[2])
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    pcd = o3d.io.read_point_cloud(src)
    out.mkdir(parents=True, exist_ok=True)
    cases = {
        "compressed.pcd": dict(write_ascii=False, compressed=True),
        "binary.pcd": dict(write_ascii=False, compressed=False),
        "ascii.pcd": dict(write_ascii=True),
        "binary.ply": dict(write_ascii=False),
        "ascii.ply": dict(write_ascii=True),
    }
    for name, kw in cases.items():
        if not o3d.io.write_point_cloud(str(out / name), pcd, **kw):
            print(f"Open3D could not write {name}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
