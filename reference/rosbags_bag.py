#!/usr/bin/env python3
"""rosbag2 MCAP files made and read by writers nobody on our team wrote, for the
semcell-io bag tests.

    rosbags_bag.py write-tum DATASET OUT.mcap --writer rosbags|mcap-ros2
        A TUM RGB-D folder (rgb.txt, depth.txt, groundtruth.txt; the listed files that
        exist) as a bag, the way a ROS 2 camera driver and a motion-capture system would
        have recorded it: colour on /camera/color/image_raw, depth (16UC1, TUM's raw units,
        5000 per metre) on /camera/depth/image_raw, CameraInfo (TUM's recommended
        525 525 319.5 239.5) on /camera/color/camera_info, and every groundtruth row as a
        /tf transform world -> openni_rgb_optical_frame at its own stamp (stamps are the
        listings' decimal strings, exactly). `rosbags` (its rosbag2 Writer, version 9)
        writes colour as bgr8 Image; `mcap-ros2` (mcap_ros2.writer, uncompressed chunks)
        writes colour as CompressedImage PNG (the file's own bytes) and adds a /tf_static;
        `mcap-ros2-zstd` is the same with mcap's default zstd-compressed chunks.
    rosbags_bag.py dump BAG OUT.json
        Every message of BAG read with rosbags' Reader, decoded with types parsed from the
        bag's own schemas (an empty typestore: the schema text must be right), and
        serialised again: topic, type, log time, sha256 of the payload, whether it
        re-serialised to the same bytes, the message as JSON without its large arrays,
        and the durability of the topic's first offered QoS profile as rosbags parsed it
        from the channel metadata (`transient_local` for latched topics). A PointCloud2
        also gets `uint32_fields`: per UINT32 field, how many points hold each value
        (read with numpy from the field's offset, the message's point_step and
        endianness).
"""
import hashlib
import json
import sys
from pathlib import Path

import cv2
import numpy as np
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

COLOR, DEPTH, INFO, TF, TF_STATIC = (
    "/camera/color/image_raw", "/camera/depth/image_raw", "/camera/color/camera_info", "/tf", "/tf_static",
)
CAMERA, WORLD = "openni_rgb_optical_frame", "world"


def stamp(text):
    sec, _, frac = text.partition(".")
    return int(sec), int((frac + "000000000")[:9])


def listing(root, name):
    out = []
    for line in (root / name).read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        t, f = line.split()[:2]
        if (root / f).exists():
            out.append((t, root / f))
    return out


def groundtruth(root):
    for line in (root / "groundtruth.txt").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        v = line.split()
        yield v[0], [float(x) for x in v[1:8]]


def messages(root, store, compressed):
    """(topic, type, log_time_ns, message) of the whole sequence, in time order."""
    T = store.types
    Time, Header = T["builtin_interfaces/msg/Time"], T["std_msgs/msg/Header"]

    def header(text, frame):
        s, ns = stamp(text)
        return Header(stamp=Time(sec=s, nanosec=ns), frame_id=frame), s * 10**9 + ns

    out = []
    for t, f in listing(root, "rgb.txt"):
        h, ns = header(t, CAMERA)
        if compressed:
            data = np.frombuffer(f.read_bytes(), dtype=np.uint8)
            out.append((COLOR, "sensor_msgs/msg/CompressedImage", ns, T["sensor_msgs/msg/CompressedImage"](header=h, format="png", data=data)))
        else:
            bgr = cv2.imread(str(f), cv2.IMREAD_COLOR)
            hh, ww = bgr.shape[:2]
            out.append((COLOR, "sensor_msgs/msg/Image", ns, T["sensor_msgs/msg/Image"](
                header=h, height=hh, width=ww, encoding="bgr8", is_bigendian=0, step=ww * 3, data=bgr.reshape(-1))))
        info = T["sensor_msgs/msg/CameraInfo"](
            header=h, height=480, width=640, distortion_model="plumb_bob", d=np.zeros(5),
            k=np.array([525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1]), r=np.eye(3).reshape(-1),
            p=np.array([525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0]), binning_x=0, binning_y=0,
            roi=T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))
        out.append((INFO, "sensor_msgs/msg/CameraInfo", ns, info))
    for t, f in listing(root, "depth.txt"):
        h, ns = header(t, CAMERA)
        d = cv2.imread(str(f), cv2.IMREAD_UNCHANGED)
        assert d.dtype == np.uint16, f
        hh, ww = d.shape
        out.append((DEPTH, "sensor_msgs/msg/Image", ns, T["sensor_msgs/msg/Image"](
            header=h, height=hh, width=ww, encoding="16UC1", is_bigendian=0, step=ww * 2,
            data=d.astype("<u2").view(np.uint8).reshape(-1))))
    Vector3, Quaternion = T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Quaternion"]
    TransformStamped, Transform = T["geometry_msgs/msg/TransformStamped"], T["geometry_msgs/msg/Transform"]
    for t, (tx, ty, tz, qx, qy, qz, qw) in groundtruth(root):
        h, ns = header(t, WORLD)
        tr = TransformStamped(header=h, child_frame_id=CAMERA, transform=Transform(
            translation=Vector3(x=tx, y=ty, z=tz), rotation=Quaternion(x=qx, y=qy, z=qz, w=qw)))
        out.append((TF, "tf2_msgs/msg/TFMessage", ns, T["tf2_msgs/msg/TFMessage"](transforms=[tr])))
    out.sort(key=lambda m: m[2])
    return out


def write_tum(dataset, out, writer):
    store = get_typestore(Stores.ROS2_KILTED)
    root, out = Path(dataset), Path(out)
    if writer == "rosbags":
        from rosbags.rosbag2 import StoragePlugin, Writer
        # rosbags writes a bag folder <dir>/<dir>.mcap; the test reads the .mcap inside.
        with Writer(out, version=9, storage_plugin=StoragePlugin.MCAP) as w:
            conns = {}
            for topic, typ, ns, msg in messages(root, store, compressed=False):
                if topic not in conns:
                    conns[topic] = w.add_connection(topic, typ, typestore=store)
                w.write(conns[topic], ns, store.serialize_cdr(msg, typ))
    elif writer in ("mcap-ros2", "mcap-ros2-zstd"):
        from mcap.writer import CompressionType
        from mcap_ros2.writer import Writer
        with out.open("wb") as f:
            w = Writer(f, compression=CompressionType.ZSTD if writer.endswith("zstd") else CompressionType.NONE)
            schemas = {}
            msgs = messages(root, store, compressed=True)
            first = msgs[0][2]
            Time, Header = store.types["builtin_interfaces/msg/Time"], store.types["std_msgs/msg/Header"]
            ident = store.types["geometry_msgs/msg/TransformStamped"](
                header=Header(stamp=Time(sec=first // 10**9, nanosec=first % 10**9), frame_id="map"),
                child_frame_id=WORLD, transform=store.types["geometry_msgs/msg/Transform"](
                    translation=store.types["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0),
                    rotation=store.types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)))
            msgs.insert(0, (TF_STATIC, "tf2_msgs/msg/TFMessage", first, store.types["tf2_msgs/msg/TFMessage"](transforms=[ident])))
            for topic, typ, ns, msg in msgs:
                if typ not in schemas:
                    schemas[typ] = w.register_msgdef(typ, store.generate_msgdef(typ, ros_version=2)[0])
                w.write_message(topic, schemas[typ], to_dict(store, msg), log_time=ns, publish_time=ns)
            w.finish()
    else:
        sys.exit(f"unknown writer {writer}")


def to_dict(store, value, small=False):
    if hasattr(value, "__msgtype__"):
        _, fields = store.fielddefs[value.__msgtype__]
        return {f: to_dict(store, getattr(value, f), small) for f, _ in fields}
    if isinstance(value, np.ndarray):
        if small and value.size > 64:
            return {"len": int(value.size), "sha256": hashlib.sha256(value.tobytes()).hexdigest()}
        return value.tolist() if not small else [to_dict(store, x, small) for x in value.tolist()]
    if isinstance(value, list):
        return [to_dict(store, x, small) for x in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def uint32_fields(cloud):
    """Per UINT32 (datatype 6) field of a PointCloud2: {value: points holding it}."""
    data = np.frombuffer(bytes(cloud.data), dtype=np.uint8)
    n = cloud.width * cloud.height
    rows = data[: n * cloud.point_step].reshape(n, cloud.point_step)
    order = ">u4" if cloud.is_bigendian else "<u4"
    out = {}
    for f in cloud.fields:
        if f.datatype == 6:
            values = rows[:, f.offset:f.offset + 4].copy().view(order).ravel()
            ids, counts = np.unique(values, return_counts=True)
            out[f.name] = {str(int(i)): int(c) for i, c in zip(ids, counts)}
    return out


def dump(bag, out):
    from rosbags.rosbag2 import Reader
    store = get_typestore(Stores.EMPTY)
    result = []
    with Reader(Path(bag)) as reader:
        types = {}
        for c in reader.connections:
            types.update(get_types_from_msg(c.msgdef.data, c.msgtype))
        store.register(types)
        def durability(conn):
            qos = getattr(conn.ext, "offered_qos_profiles", None) or []
            return qos[0].durability.name.lower() if qos else None

        for conn, log_time, raw in reader.messages():
            msg = store.deserialize_cdr(raw, conn.msgtype)
            again = bytes(store.serialize_cdr(msg, conn.msgtype))
            entry = {
                "topic": conn.topic, "type": conn.msgtype, "log_time": log_time,
                "sha256": hashlib.sha256(bytes(raw)).hexdigest(), "reserialized_equal": again == bytes(raw),
                "value": to_dict(store, msg, small=True), "durability": durability(conn),
            }
            if conn.msgtype == "sensor_msgs/msg/PointCloud2":
                entry["uint32_fields"] = uint32_fields(msg)
            result.append(entry)
    Path(out).write_text(json.dumps(result))


if __name__ == "__main__":
    a = sys.argv[1:]
    if a[:1] == ["write-tum"] and len(a) == 5 and a[3] == "--writer":
        write_tum(a[1], a[2], a[4])
    elif a[:1] == ["dump"] and len(a) == 3:
        dump(a[1], a[2])
    else:
        sys.exit(__doc__)
