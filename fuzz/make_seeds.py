#!/usr/bin/env python3
"""Writes the fuzz targets' seed inputs into fuzz/seeds/<target>/ (not committed):
small files in every form each reader takes, hand-made here or cut from the real
data under $SEMCELL_SHARED (default ../shared). `.ci/fuzz` grows a corpus from them;
`-merge=1` minimises it into fuzz/corpus/<target>/, which is what is committed.

    python3 fuzz/make_seeds.py && FUZZ_SEEDS=1 FUZZ_MERGE=1 .ci/fuzz
"""
import json
import os
import struct
import sys
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "seeds"
SHARED = Path(os.environ.get("SEMCELL_SHARED", HERE.parent.parent / "shared"))
REPO = HERE.parent


def put(target, name, data):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    (d / name).write_bytes(data)


def head(path, max_bytes=4000, lines=None):
    """The first lines (or bytes) of a shared file, or None when it is absent."""
    p = SHARED / path
    if not p.is_file():
        print(f"skipped (absent): {p}", file=sys.stderr)
        return None
    text = p.read_bytes()
    if lines is not None:
        text = b"".join(text.splitlines(keepends=True)[:lines])
    return text[:max_bytes]


# --- PLY -------------------------------------------------------------------------
pts = [(0.5, -0.25, 2.0, 255, 128, 0, 7), (1.0, 2.0, 3.0, 1, 2, 3, 65535)]
hdr = "ply\nformat {fmt} 1.0\ncomment semcell\nelement vertex {n}\nproperty float x\n" \
      "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n" \
      "property uchar blue\nproperty int label\nend_header\n"
put("ply", "ascii.ply", hdr.format(fmt="ascii", n=2) +
    "".join(f"{x} {y} {z} {r} {g} {b} {l}\n" for x, y, z, r, g, b, l in pts))
body = b"".join(struct.pack("<fffBBBi", *p) for p in pts)
put("ply", "binary_le.ply", hdr.format(fmt="binary_little_endian", n=2).encode() + body)
body = b"".join(struct.pack(">fffBBBi", *p) for p in pts)
put("ply", "binary_be.ply", hdr.format(fmt="binary_big_endian", n=2).encode() + body)
put("ply", "double_face.ply",
    b"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
    b"property double y\nproperty double z\nproperty float red\nproperty float green\n"
    b"property float blue\nelement face 1\nproperty list uchar int vertex_indices\n"
    b"end_header\n" + struct.pack("<dddfff", 1, 2, 3, 0.5, 0.25, 1.0) +
    struct.pack("<Biii", 3, 0, 0, 0))
put("ply", "rgb_short.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty short x\n"
    "property short y\nproperty short z\nproperty uchar r\nproperty uchar g\n"
    "property uchar b\nend_header\n1 2 3 4 5 6\n")

# --- PCD -------------------------------------------------------------------------
def pack_rgb(r, g, b):
    return struct.unpack("<f", struct.pack("<I", r << 16 | g << 8 | b))[0]


def pcd_header(n, data, fields="x y z rgb label", size="4 4 4 4 4", type_="F F F F U"):
    return (f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {fields}\n"
            f"SIZE {size}\nTYPE {type_}\nCOUNT {' '.join('1' for _ in fields.split())}\n"
            f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n")


put("pcd", "ascii.pcd", pcd_header(2, "ascii") + "".join(
    f"{x} {y} {z} {pack_rgb(r, g, b):e} {l}\n" for x, y, z, r, g, b, l in pts))
rec = [struct.pack("<ffffI", x, y, z, pack_rgb(r, g, b), l) for x, y, z, r, g, b, l in pts]
put("pcd", "binary.pcd", pcd_header(2, "binary").encode() + b"".join(rec))
# binary_compressed: field-major, then LZF (here as literal runs only, which is valid LZF).
vals = [[x, y, z, pack_rgb(r, g, b), l] for x, y, z, r, g, b, l in pts]
raw = b"".join(struct.pack("<" + "ffffI"[k], v[k]) for k in range(5) for v in vals)
lzf = b"".join(bytes([len(raw[i:i + 32]) - 1]) + raw[i:i + 32] for i in range(0, len(raw), 32))
put("pcd", "compressed.pcd", pcd_header(2, "binary_compressed").encode() +
    struct.pack("<II", len(lzf), len(raw)) + lzf)
put("pcd", "organised_rgba.pcd",
    "VERSION .7\nFIELDS x y z rgba\nSIZE 8 8 8 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
    "WIDTH 2\nHEIGHT 1\nDATA ascii\nnan nan nan 0\n1 2 3 4278190335\n")

# --- OctoMap ---------------------------------------------------------------------
def octomap_header(magic, tree, size, res=0.1):
    return (f"{magic}\n# (feel free to add / change comments, but leave the first line "
            f"as it is!)\n#\nid {tree}\nsize {size}\nres {res}\ndata\n").encode()


BT = "# Octomap OcTree binary file"
OT = "# Octomap OcTree file"
# Root inner; child 0 inner with an occupied child 0 and a free child 7; child 3 free.
bt_nodes = bytes([0b11, 0b01 << 6]) + bytes([0b10, 0b01 << 6])
put("octomap_bt", "small.bt", octomap_header(BT, "OcTree", 5) + bt_nodes)
put("octomap_bt", "empty.bt", octomap_header(BT, "OcTree", 0, 0.05))
def ot_node(log_odds, bits, color=None):
    rec = struct.pack("<f", log_odds) + (bytes(color) if color is not None else b"")
    return rec + bytes([bits])


put("octomap_ot", "occupancy.ot", octomap_header(OT, "OcTree", 3) +
    ot_node(0.85, 0b101) + ot_node(0.85, 0) + ot_node(-0.4, 0))
put("octomap_ot", "color.ot", octomap_header(OT, "ColorOcTree", 3) +
    ot_node(0.85, 0b10000001, (10, 20, 30)) + ot_node(0.85, 0, (242, 96, 61)) +
    ot_node(-0.4, 0, (255, 255, 255)))
sidecar = json.dumps({"format": "semcell-octree-labels", "version": 1, "tree": "map.ot",
                      "labels": [{"id": 1, "name": "table", "color": [242, 96, 61]},
                                 {"id": 3, "name": None, "color": [10, 20, 30]}]})
put("octomap_labels", "labels.ot", sidecar.encode() + b"\0" +
    (OUT / "octomap_ot" / "color.ot").read_bytes())
put("octomap_labels", "no_sidecar.ot", b"\0" + (OUT / "octomap_ot" / "color.ot").read_bytes())

# --- ontology ----------------------------------------------------------------------
put("ontology", "design.json", json.dumps({"ontologies": [
    {"dynamic": "screwdriver", "static": "dining table", "task": "screwing"},
    {"dynamic": "cup", "static": "shelf", "task": "drinking"}]}, indent=1))
put("ontology", "empty.json", '{"ontologies": []}')
put("ontology", "mistakes.json", '{"ontologies": [{"dynamic": "", "static": 3}, '
    '{"dynamic": "cup", "static": "t", "task": "x", "extra": 1}, '
    '{"dynamic": "cup", "static": "t", "task": "y"}], "other": true}')

# --- COCO ---------------------------------------------------------------------------
coco = {"info": {"year": 2017}, "images": [{"id": 7, "width": 6, "height": 5,
        "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "cup"}],
        "annotations": [
            {"id": 1, "image_id": 7, "category_id": 1, "bbox": [1, 2, 3, 1], "area": 3,
             "iscrowd": 0, "segmentation": [[0, 0, 4, 0, 4, 3]]},
            {"id": 2.0, "image_id": 7, "category_id": 1, "iscrowd": 1,
             "segmentation": {"size": [5, 6], "counts": [5, 1, 4, 2, 3, 3, 12]}},
            {"id": 3, "image_id": 7, "category_id": 1,
             "segmentation": {"size": [5, 6], "counts": "5141O19"}}]}
put("coco_instances", "small.json", json.dumps(coco))
real = head("data/labelling/labelme/instance_segmentation/data_dataset_coco/annotations.json",
            max_bytes=10**6)
if real is not None:
    put("coco_instances", "labelme.json", real)
put("coco_results", "mixed.json", json.dumps([
    {"image_id": 7, "category_id": 1, "score": 0.5, "bbox": []},
    {"image_id": 7.0, "category_id": 1, "score": 0.25, "bbox": [0, 0, 2, 2],
     "segmentation": {"size": [5, 6], "counts": "5141O19"}},
    {"image_id": 7, "category_id": 1, "score": 0.9, "bbox": [1, 1, 2, 2],
     "segmentation": [[1, 1, 3, 1, 3, 3, 1, 3]]}]))
golden = REPO / "crates/perception/tests/golden/detect/yolox-nano.json"
if golden.is_file():
    put("coco_results", "empty.json", "[]")

# --- model specs -----------------------------------------------------------------------
for spec in sorted((REPO / "models").glob("*.toml")):
    put("model_spec", spec.name, spec.read_bytes())

# --- intrinsics and poses --------------------------------------------------------------
put("intrinsics", "open3d.json", json.dumps({"width": 640, "height": 480,
    "intrinsic_matrix": [525.0, 0, 0, 0, 525.0, 0, 319.5, 239.5, 1]}))
put("intrinsics", "plain.json", '{"fx": 481.2, "fy": -480.0, "cx": 319.5, "cy": 239.5, '
    '"w": 640, "h": 480}')
put("intrinsics", "matrix.txt", " 5.70342205e+02\t 0.0\t 3.2e+02\n0 570.342205 240\n0 0 1\n")
for p in ["data/rgbd/nvblox_3dmatch_replica/3dmatch/camera-intrinsics.txt",
          "data/rgbd/open3d_redwood/camera_primesense.json"]:
    t = head(p)
    if t is not None:
        put("intrinsics", Path(p).name, t)
put("pose", "identity.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
t = head("data/rgbd/nvblox_3dmatch_replica/3dmatch/seq-01/frame-000000.pose.txt")
if t is not None:
    put("pose", "3dmatch.txt", t)


# --- images -------------------------------------------------------------------------------
def png(width, height, bit_depth, color_type, rows):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


put("depth_image", "depth16.png", png(3, 2, 16, 0, [struct.pack(">HHH", 0, 1000, 65535)] * 2))
put("depth_image", "grey8.png", png(3, 2, 8, 0, [bytes([1, 2, 3])] * 2))
put("depth_image", "rgb8.png", png(2, 2, 8, 2, [bytes(range(6))] * 2))
put("depth_image", "depth.pgm", b"P5\n# depth\n3 2\n4095\n" + struct.pack(">HHHHHH", 1, 2, 3, 4, 5, 4095))
put("depth_image", "ascii.pgm", b"P2\n2 1\n65535\n1 2\n")

# --- dataset listings (files joined by NUL, in the order the target's docs give) ----------
put("dataset_tum", "listing.txt", b"# rgb\n1.0 rgb/1.png\n\0# depth\n1.01 depth/1.png\n\0"
    b"# timestamp tx ty tz qx qy qz qw\n0.99 0 0 0 0 0 0 1\n1.02 0.1 0 0 0 0 0 1\n")
tum = [head(f"data/rgbd/tum_fr1_desk/{n}", lines=8) for n in ("rgb.txt", "depth.txt", "groundtruth.txt")]
if None not in tum:
    put("dataset_tum", "fr1_desk.txt", b"\0".join(tum))
put("dataset_3dmatch", "pose_and_k.txt", b"1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\0"
    b"500 0 2\n0 500 1.5\n0 0 1\n")
put("dataset_3dmatch", "pose_only.txt", b"1 0 0 0.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
log = head("data/rgbd/open3d_redwood/RGBD/trajectory.log", lines=5)
put("dataset_redwood", "match_and_log.txt", b"depth/00000.png color/00000.png\n\0" +
    (log or b"0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"))
put("dataset_redwood", "sorted.txt", b"")
sb = head("data/rgbd/slambook2/ch5/rgbd/pose.txt", lines=1)
put("dataset_slambook", "pose.txt", sb or b"0 0 0 0 0 0 1\n")

# --- server bodies (first byte: 0 JSON, 1 no type, 2 multipart, 3 type then NUL; +4 object) --
put("server_body", "json_current.bin", b"\x04" + json.dumps({"frame": {"kind": "current"}, "object": "cup"}).encode())
put("server_body", "json_files.bin", b"\x00" + json.dumps({"frame": {"kind": "files", "color": "rgb.png",
    "depth": "depth.png", "intrinsics": "k.json", "depth_scale": 1000}}).encode())
put("server_body", "json_dataset.bin", b"\x00" + json.dumps({"frame": {"kind": "dataset", "path": ".", "index": 0}}).encode())
put("server_body", "empty.bin", b"\x01  ")
color = png(4, 3, 8, 2, [bytes(12)] * 3)
depth = png(4, 3, 16, 0, [bytes(8)] * 3)
def part(name, data, filename=None):
    disp = f'form-data; name="{name}"' + (f'; filename="{filename}"' if filename else "")
    return (f"--semcellfuzz\r\nContent-Disposition: {disp}\r\n\r\n").encode() + data + b"\r\n"


form = (part("color", color, "frame.png") + part("depth", depth, "depth.png") +
        part("intrinsics", json.dumps({"fx": 500, "fy": 500, "cx": 2, "cy": 1.5, "width": 4,
                                       "height": 3}).encode()) +
        part("depth_scale", b"1000") + part("object", b"cup") + b"--semcellfuzz--\r\n")
put("server_body", "multipart.bin", b"\x06" + form)
put("server_body", "typed.bin", b"\x03application/json; charset=utf-8\0{\"frame\": {\"kind\": \"current\"}}")

# --- ROS 2 CDR and rosbag2 MCAP (need PyPI rosbags; skipped without it) ------------------
try:
    sys.path.insert(0, str(REPO / "reference"))
    import random as _random

    import rosbags_cdr
    from rosbags.rosbag2 import StoragePlugin, Writer
except ImportError as e:
    print(f"skipped ros_cdr / rosbag_mcap seeds: {e}", file=sys.stderr)
else:
    store, names = rosbags_cdr.load_store()
    # The fuzz target's selector byte indexes every Rust message type sorted by name.
    rust = sorted(n for n in names if n != "service_msgs/msg/ServiceEventInfo")
    rng = _random.Random(9)
    for name in ["std_msgs/msg/String", "sensor_msgs/msg/Image", "sensor_msgs/msg/CameraInfo",
                 "tf2_msgs/msg/TFMessage", "vision_msgs/msg/Detection3DArray", "octomap_msgs/msg/Octomap",
                 "semcell_msgs/srv/FindTool_Response", "visualization_msgs/msg/MarkerArray"]:
        raw = bytes(store.serialize_cdr(rosbags_cdr.random_message(store, rng, name, depth=2), name))
        put("ros_cdr", name.replace("/", "_") + ".bin", bytes([rust.index(name)]) + raw)
    import tempfile
    import numpy as np
    T = store.types
    with tempfile.TemporaryDirectory() as tmp:
        bag = Path(tmp) / "tiny"
        with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as w:
            h = T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=0), frame_id="cam")
            img = lambda enc, step, data: T["sensor_msgs/msg/Image"](header=h, height=3, width=4, encoding=enc,
                                                                     is_bigendian=0, step=step, data=np.array(data, dtype=np.uint8))
            k = np.array([50.0, 0, 1.5, 0, 50.0, 1.0, 0, 0, 1])
            info = T["sensor_msgs/msg/CameraInfo"](header=h, height=3, width=4, distortion_model="plumb_bob", d=np.zeros(5),
                k=k, r=np.eye(3).reshape(-1), p=np.zeros(12), binning_x=0, binning_y=0,
                roi=T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))
            tr = T["geometry_msgs/msg/TransformStamped"](header=T["std_msgs/msg/Header"](stamp=h.stamp, frame_id="map"),
                child_frame_id="cam", transform=T["geometry_msgs/msg/Transform"](
                    translation=T["geometry_msgs/msg/Vector3"](x=1.0, y=0.0, z=0.0),
                    rotation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)))
            for topic, typ, msg in [("/c", "sensor_msgs/msg/Image", img("rgb8", 12, [7] * 36)),
                                    ("/d", "sensor_msgs/msg/Image", img("16UC1", 8, [232, 3] * 12)),
                                    ("/i", "sensor_msgs/msg/CameraInfo", info),
                                    ("/tf", "tf2_msgs/msg/TFMessage", T["tf2_msgs/msg/TFMessage"](transforms=[tr]))]:
                c = w.add_connection(topic, typ, typestore=store)
                w.write(c, 10**9, store.serialize_cdr(msg, typ))
        put("rosbag_mcap", "tiny.mcap", (bag / "tiny.mcap").read_bytes())

print(f"seeds written to {OUT}")
