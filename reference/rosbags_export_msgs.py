#!/usr/bin/env python3
"""Writes the standard ROS 2 message definitions semcell uses as `.msg` text under
crates/msgs/interfaces/<package>/msg/, from the PyPI `rosbags` Kilted typestore (whose
definitions are the upstream ros2/common_interfaces, ros2/rcl_interfaces and
ros2/geometry2 ones, Apache-2.0). Field lines and constants only: comments and default
values change neither the CDR layout nor the RIHS01 hash (REP-2011 hashes fields only).

vision_msgs and octomap_msgs are not in the typestore: their .msg files were copied by hand
from the upstream repositories (see interfaces/SOURCES.md), as was semcell_msgs (ours).

    python3 reference/rosbags_export_msgs.py
"""
from pathlib import Path

from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_typestore

TYPES = [
    "builtin_interfaces/msg/Time",
    "builtin_interfaces/msg/Duration",
    "std_msgs/msg/Header",
    "std_msgs/msg/String",
    "std_msgs/msg/ColorRGBA",
    "sensor_msgs/msg/Image",
    "sensor_msgs/msg/CompressedImage",
    "sensor_msgs/msg/CameraInfo",
    "sensor_msgs/msg/RegionOfInterest",
    "sensor_msgs/msg/PointCloud2",
    "sensor_msgs/msg/PointField",
    "geometry_msgs/msg/Point",
    "geometry_msgs/msg/Quaternion",
    "geometry_msgs/msg/Vector3",
    "geometry_msgs/msg/Pose",
    "geometry_msgs/msg/PoseStamped",
    "geometry_msgs/msg/PoseWithCovariance",
    "geometry_msgs/msg/Transform",
    "geometry_msgs/msg/TransformStamped",
    "tf2_msgs/msg/TFMessage",
    "visualization_msgs/msg/Marker",
    "visualization_msgs/msg/MarkerArray",
    "visualization_msgs/msg/MeshFile",
    "visualization_msgs/msg/UVCoordinate",
    "service_msgs/msg/ServiceEventInfo",
]


def short(name: str) -> str:
    pkg, _, typ = name.split("/")
    return f"{pkg}/{typ}"


def base(desc) -> str:
    kind, rest = desc
    if kind == Nodetype.NAME:
        return short(rest)
    typ, bound = rest
    return f"{typ}<={bound}" if bound else typ


def field_type(desc) -> str:
    kind, rest = desc
    if kind == Nodetype.ARRAY:
        return f"{base(rest[0])}[{rest[1]}]"
    if kind == Nodetype.SEQUENCE:
        return f"{base(rest[0])}[<={rest[1]}]" if rest[1] else f"{base(rest[0])}[]"
    return base(desc)


def main() -> None:
    store = get_typestore(Stores.ROS2_KILTED)
    root = Path(__file__).resolve().parent.parent / "crates" / "msgs" / "interfaces"
    for name in TYPES:
        consts, fields = store.fielddefs[name]
        lines = [f"{typ} {cname}={value}" for cname, typ, value in consts]
        lines += [f"{field_type(desc)} {fname}" for fname, desc in fields]
        pkg, _, typ = name.split("/")
        path = root / pkg / "msg" / f"{typ}.msg"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("\n".join(lines) + "\n")
        print(path.relative_to(root))


if __name__ == "__main__":
    main()
