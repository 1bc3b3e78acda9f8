#!/usr/bin/env python3
"""A real ROS 2 node on the default middleware, PyPI `ros-rclpy[fastrtps]` (Kilted rclpy on
rmw_fastrtps_cpp, Fast DDS 3), to test `semcell ros --transport dds` against a DDS stack
nobody on the team wrote.

    FASTDDS_DEFAULT_PROFILES_FILE=reference/fastdds_loopback.xml RMW_IMPLEMENTATION=rmw_fastrtps_cpp \\
    ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST reference/ros_dds_peer.py --sample DIR --out RESULT.json [--frames N] [--cloud-out CLOUD.bin]

Refuses to start unless FASTDDS_DEFAULT_PROFILES_FILE names a profile (the loopback-only
one of reference/fastdds_loopback.xml: no multicast, 127.0.0.1 only), RMW_IMPLEMENTATION is
rmw_fastrtps_cpp and ROS_AUTOMATIC_DISCOVERY_RANGE is LOCALHOST (with the profile alone,
rmw_fastrtps_cpp 9.3 / Fast DDS 3.2 still announced itself to 239.255.0.1; with LOCALHOST it
announces to 127.0.0.1's well-known ports only, as strace shows). It waits until semcell's subscriptions of /rgb, /depth, /rgb/camera_info
and /pose and its publishers of /semcell/semantic_cloud and /semcell/markers are matched,
checks the graph (topic names and types as ROS 2 sees them), then streams N posed frames
at 2 Hz (the TUM frame in DIR: bgr8 colour, 16UC1 depth, CameraInfo, the groundtruth pose
as a PoseStamped in `map`), each with its own stamp, and checks the PointCloud2 and
MarkerArray semcell publishes for them (layout, frame, labelled and instanced points, the
keyboard's markers). Latency: from publishing a frame's last message to receiving the
cloud with its stamp. Checks, latencies and the graph go to RESULT.json; exit code 1
when a check failed.
"""
import argparse
import json
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np
from PIL import Image as PilImage

CHECKS = []


def check(name, ok, detail=""):
    CHECKS.append({"name": name, "ok": bool(ok), "detail": str(detail)[:2000]})
    print(f"peer: {'ok  ' if ok else 'FAIL'} {name}: {str(detail)[:300]}", flush=True)
    return ok


def tum_frame(sample):
    """Colour (H, W, 3) uint8, raw depth (H, W) uint16, stamp, pose (t, q) of DIR's first frame."""
    rows = lambda f: [l.split() for l in (sample / f).read_text().splitlines() if l and l[0] != "#"]
    rgb, dep = rows("rgb.txt"), rows("depth.txt")
    gt = [list(map(float, r)) for r in rows("groundtruth.txt")]
    t = float(rgb[0][0])
    color = np.asarray(PilImage.open(sample / rgb[0][1]).convert("RGB"))
    depth = np.asarray(PilImage.open(sample / dep[0][1])).astype(np.uint16)
    row = min(gt, key=lambda r: abs(r[0] - t))
    return color, depth, row[1:4], row[4:8]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sample", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--cloud-out", type=Path)
    a = ap.parse_args()
    profile = os.environ.get("FASTDDS_DEFAULT_PROFILES_FILE", "")
    if (not Path(profile).is_file() or os.environ.get("RMW_IMPLEMENTATION") != "rmw_fastrtps_cpp"
            or os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST"):
        sys.exit("peer: refusing to start without FASTDDS_DEFAULT_PROFILES_FILE (loopback only), "
                 "RMW_IMPLEMENTATION=rmw_fastrtps_cpp and ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST")
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import CameraInfo, Image, PointCloud2
    from std_msgs.msg import Header
    from visualization_msgs.msg import MarkerArray

    rclpy.init()
    node = rclpy.create_node("semcell_dds_peer")
    print(f"peer: rclpy on {rclpy.get_rmw_implementation_identifier()}, profile {profile}", flush=True)
    pubs = {t: node.create_publisher(m, t, 10) for t, m in
            (("/rgb", Image), ("/depth", Image), ("/rgb/camera_info", CameraInfo), ("/pose", PoseStamped))}
    got = {"/semcell/semantic_cloud": [], "/semcell/markers": []}
    lock = threading.Lock()

    def on(topic):
        def cb(msg):
            with lock:
                got[topic].append((time.time(), msg))
        return cb
    node.create_subscription(PointCloud2, "/semcell/semantic_cloud", on("/semcell/semantic_cloud"), 5)
    node.create_subscription(MarkerArray, "/semcell/markers", on("/semcell/markers"), 5)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    threading.Thread(target=ex.spin, daemon=True).start()
    print("peer: ready", flush=True)

    deadline = time.time() + a.timeout
    matched = lambda: ({t: p.get_subscription_count() for t, p in pubs.items()},
                       {t: node.count_publishers(t) for t in got})
    while time.time() < deadline:
        subs, outs = matched()
        if all(subs.values()) and all(outs.values()):
            break
        time.sleep(0.2)
    subs, outs = matched()
    check("semcell's subscriptions match our publishers", all(subs.values()), subs)
    check("semcell's publishers match our subscriptions", all(outs.values()), outs)
    graph = dict(node.get_topic_names_and_types())
    for topic, ty in (("/semcell/semantic_cloud", "sensor_msgs/msg/PointCloud2"),
                      ("/semcell/markers", "visualization_msgs/msg/MarkerArray"),
                      ("/semcell/octomap_binary", "octomap_msgs/msg/Octomap")):
        check(f"the ROS graph lists {topic} as {ty}", ty in graph.get(topic, []), graph.get(topic))
    time.sleep(1.0)

    color, depth, pos, quat = tum_frame(a.sample)
    h, w = depth.shape
    bgr = np.ascontiguousarray(color[:, :, ::-1]).tobytes()
    t0 = 1_700_000_000.0

    def header(t, frame="camera_color_optical_frame"):
        return Header(stamp=Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9))), frame_id=frame)

    def image(t, enc, data, step):
        return Image(header=header(t), height=h, width=w, encoding=enc, is_bigendian=0, step=step, data=data)

    info = CameraInfo(height=h, width=w, distortion_model="plumb_bob", d=[0.0] * 5,
                      k=[525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1], r=[1.0, 0, 0, 0, 1, 0, 0, 0, 1],
                      p=[525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0])
    sent = {}
    print(f"peer: streaming {a.frames} frames at 2 Hz", flush=True)
    for k in range(a.frames):
        t = t0 + 0.5 * k
        info.header = header(t)
        pose = PoseStamped(header=header(t, "map"))
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = pos
        o = pose.pose.orientation
        o.x, o.y, o.z, o.w = quat
        pubs["/rgb/camera_info"].publish(info)
        pubs["/pose"].publish(pose)
        pubs["/depth"].publish(image(t, "16UC1", depth.tobytes(), w * 2))
        pubs["/rgb"].publish(image(t, "bgr8", bgr, w * 3))
        sent[(int(t), int(round((t - int(t)) * 1e9)))] = time.time()
        time.sleep(0.5)
    end = time.time() + 10
    while time.time() < end:
        with lock:
            n = len(got["/semcell/semantic_cloud"])
        if n >= a.frames:
            break
        time.sleep(0.1)
    time.sleep(0.5)
    with lock:
        clouds, markers = list(got["/semcell/semantic_cloud"]), list(got["/semcell/markers"])
    ms = [(at - sent[(m.header.stamp.sec, m.header.stamp.nanosec)]) * 1e3 for at, m in clouds
          if (m.header.stamp.sec, m.header.stamp.nanosec) in sent]
    check("a PointCloud2 comes back for streamed frames, each with a streamed frame's stamp",
          clouds and len(ms) == len(clouds), (len(ms), len(clouds), a.frames))
    if ms:
        print(f"peer: latency {len(ms)} clouds for {a.frames} frames: median {np.median(ms):.1f} ms, "
              f"p90 {np.percentile(ms, 90):.1f} ms (frame sent to cloud received)", flush=True)
    if clouds:
        msg = clouds[-1][1]
        names = [(f.name, f.offset, f.datatype) for f in msg.fields]
        data = bytes(msg.data)
        if a.cloud_out:
            a.cloud_out.write_bytes(data)
        pts = np.frombuffer(data, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<u4"),
                                         ("label", "<u4"), ("instance", "<u4")])
        check("PointCloud2 layout x y z rgb label instance", names == [("x", 0, 7), ("y", 4, 7), ("z", 8, 7),
              ("rgb", 12, 7), ("label", 16, 6), ("instance", 20, 6)] and msg.point_step == 24
              and msg.width == len(pts) > 1000, (names, msg.width))
        inst = pts[pts["instance"] > 0]
        check("PointCloud2 in the map frame with labelled, instanced points at the desk",
              msg.header.frame_id == "map" and len(inst) > 100 and (inst["label"] > 0).all()
              and 0.3 < float(np.median(inst["z"])) < 1.5,
              (msg.header.frame_id, len(inst), float(np.median(inst["z"])) if len(inst) else None))
    check("MarkerArray received", markers, len(markers))
    if markers:
        m = markers[-1][1].markers
        types = [x.type for x in m]
        check("MarkerArray: DELETEALL then cube and text per object, the keyboard's among them",
              m and m[0].action == 3 and 1 in types and 9 in types and any(x.text.startswith("keyboard") for x in m),
              types)
    a.out.write_text(json.dumps({"checks": CHECKS, "latency": {"frames_sent": a.frames, "clouds": len(ms), "ms": ms},
                                 "graph": {k: list(v) for k, v in graph.items()}}, indent=1))
    # os._exit: tearing rclpy down with the executor thread still spinning aborts in C++
    # ("terminate called without an active exception"), which would be the exit code.
    sys.stdout.flush()
    os._exit(0 if all(c["ok"] for c in CHECKS) else 1)


if __name__ == "__main__":
    main()
