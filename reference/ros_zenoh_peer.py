#!/usr/bin/env python3
"""A ROS 2 node as rmw_zenoh writes one, on PyPI `eclipse-zenoh` + `rosbags`, to test
`semcell ros` against a peer nobody on the team wrote the transport of.

    reference/ros_zenoh_peer.py --port P --sample DIR --out RESULT.json [--node semcell]
        [--pose-via pose|tf] [--cloud-out CLOUD.bin] [--flood N] [--latency-frames N]

Opens a Zenoh session in peer mode listening on tcp/127.0.0.1:P only, multicast and
gossip scouting off, connecting nowhere (semcell connects to it). Everything it builds
follows ros2/rmw_zenoh's docs/design.md independently of semcell's code: data keys
`<domain>/<topic>/<pkg>::msg::dds_::<Name>_/<RIHS01>` with the hash from rosbags'
`hash_rihs01`; liveliness tokens `@ros2_lv/<domain>/<zid>/<nid>/<eid>/<kind>/%/%/<node>/...`;
the 33-byte attachment (int64 LE sequence number, int64 LE timestamp ns, 0x10, 16-byte
GID = XXH3-128 of the token key, low half first); CDR by rosbags' serialiser (Kilted
typestore, vision_msgs/octomap_msgs/semcell_msgs registered from crates/msgs/interfaces).

It waits for semcell's node token, checks semcell's tokens (node, publishers,
subscriptions, services: keys, types, hashes, QoS strings), sends bad samples (malformed
CDR, a wrong encoding, a size unlike the CameraInfo's, a stamp without a pose, a flood),
then a posed RGB-D sequence (the TUM frame in DIR, bgr8 colour, 16UC1 depth, and the
groundtruth pose as a PoseStamped, or with `--pose-via tf` as tf2 would carry it: a
`map -> odom` transform on /tf_static, published latched (an advanced publisher with a
1-sample cache, as rmw_zenoh's transient-local publishers) before semcell has joined, and
`odom -> camera_color_optical_frame` on /tf, so that their composition is the
groundtruth), calls Survey until it succeeds, FindTool for the keyboard (and a
second FindTool at once, which must be refused as busy), decodes the PointCloud2,
Detection3DArray, Detection2DArray and MarkerArray it receives, joins the latched
LabelInfo and Octomap late through zenoh-ext's advanced subscriber, and calls
GetOctomap. Each check goes into RESULT.json as {name, ok, detail}, with every payload it
received on semcell's topics (`received`: topic -> list of sha256 of the CDR bytes, in
arrival order); the last PointCloud2's point data goes to CLOUD.bin; exit code 1 when a
check failed. With `--latency-frames N` (semcell run with `--cloud-every-frame`), it
ends by streaming N more posed frames at 2 Hz and reports, for each cloud that came back,
the time from sending the frame's last message to receiving its cloud (`latency`).
"""
import argparse
import hashlib
import json
import sys
import time
from pathlib import Path

import numpy as np
import xxhash
import zenoh
import zenoh.ext
from PIL import Image as PilImage

sys.path.insert(0, str(Path(__file__).resolve().parent))
from rosbags_cdr import load_store  # noqa: E402  (the typestore with our interfaces)

STORE, _ = load_store()
T = STORE.types
DOMAIN = 0
CHECKS = []


def check(name, ok, detail=""):
    CHECKS.append({"name": name, "ok": bool(ok), "detail": str(detail)[:2000]})
    print(f"peer: {'ok  ' if ok else 'FAIL'} {name}: {str(detail)[:300]}", flush=True)
    return ok


def dds(ros_type):
    pkg, kind, name = ros_type.split("/")
    return f"{pkg}::{kind}::dds_::{name}_"


def mangle(name):
    return name.replace("/", "%")


def key(topic, ros_type, type_hash=None):
    return f"{DOMAIN}/{topic.strip('/')}/{dds(ros_type)}/{type_hash or STORE.hash_rihs01(ros_type)}"


def gid(token_key):
    return xxhash.xxh3_128_intdigest(token_key.encode()).to_bytes(16, "little")


def attachment(seq, g):
    return seq.to_bytes(8, "little", signed=True) + time.time_ns().to_bytes(8, "little", signed=True) + bytes([16]) + g


def parse_attachment(raw):
    b = bytes(raw.to_bytes()) if raw is not None else b""
    if len(b) != 33 or b[16] != 16:
        return None
    return int.from_bytes(b[:8], "little", signed=True), int.from_bytes(b[8:16], "little", signed=True), b[17:]


def stamp(t):
    return T["builtin_interfaces/msg/Time"](sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


def header(t, frame="camera_color_optical_frame"):
    return T["std_msgs/msg/Header"](stamp=stamp(t), frame_id=frame)


class Peer:
    """The peer's own node: its tokens, publishers (with attachments) and client."""

    def __init__(self, session, name):
        self.s = session
        self.zid = str(session.info.zid())
        self.name = name
        self.eid = 0
        self.tokens = [self.token("NN", None)]
        self.pubs = {}
        self.seq = {}
        self.clients = {}

    def token(self, kind, topic):
        eid = self.eid
        self.eid += 1
        k = f"@ros2_lv/{DOMAIN}/{self.zid}/0/{eid}/{kind}/%/%/{self.name}"
        if topic:
            t, ros_type, h, qos = topic
            k += f"/{mangle(t)}/{dds(ros_type)}/{h}/{qos}"
        # Kept: a dropped token is undeclared.
        self.keep = getattr(self, "keep", []) + [self.s.liveliness().declare_token(k)]
        return k

    def publisher(self, topic, ros_type, latched=False):
        """A publisher; `latched`: transient local, depth 1 (tf2_ros's StaticBroadcasterQoS),
        as rmw_zenoh declares one: an advanced publisher with a cache, publisher detection
        and sporadic heartbeats (rmw_publisher_data.cpp)."""
        qos = ":1:,1:,:,:,," if latched else "::,10:,:,:,,"
        tok = self.token("MP", (topic, ros_type, STORE.hash_rihs01(ros_type), qos))
        if latched:
            pub = zenoh.ext.declare_advanced_publisher(
                self.s, key(topic, ros_type), cache=zenoh.ext.CacheConfig(max_samples=1),
                sample_miss_detection=zenoh.ext.MissDetectionConfig(sporadic_heartbeat=0.5),
                publisher_detection=True)
        else:
            pub = self.s.declare_publisher(key(topic, ros_type))
        self.pubs[topic] = (pub, gid(tok), ros_type)
        self.seq[topic] = 1

    def put(self, topic, msg=None, raw=None):
        pub, g, ros_type = self.pubs[topic]
        payload = raw if raw is not None else bytes(STORE.serialize_cdr(msg, ros_type))
        pub.put(payload, attachment=attachment(self.seq[topic], g))
        self.seq[topic] += 1


def image(t, w, h, encoding, data, step):
    return T["sensor_msgs/msg/Image"](header=header(t), height=h, width=w, encoding=encoding,
                                      is_bigendian=0, step=step, data=np.frombuffer(data, np.uint8))


def tum_frame(sample):
    """Colour (H, W, 3) uint8, raw depth (H, W) uint16, stamp, pose (t, q) of DIR's first frame."""
    rgb = [l.split() for l in (sample / "rgb.txt").read_text().splitlines() if l and l[0] != "#"]
    dep = [l.split() for l in (sample / "depth.txt").read_text().splitlines() if l and l[0] != "#"]
    gt = [list(map(float, l.split())) for l in (sample / "groundtruth.txt").read_text().splitlines() if l and l[0] != "#"]
    t = float(rgb[0][0])
    color = np.asarray(PilImage.open(sample / rgb[0][1]).convert("RGB"))
    depth = np.asarray(PilImage.open(sample / dep[0][1])).astype(np.uint16)
    row = min(gt, key=lambda r: abs(r[0] - t))
    return color, depth, t, row[1:4], row[4:8]


def map_services(call, answer, folder, served):
    """SaveMap to a file, LoadMap of a corrupt file (refused, one line naming it) and of the
    saved one, then GetOctomap: the same bytes as before the round trip."""
    saved, bad = folder / "saved.bt", folder / "corrupt.bt"
    def srv(name, ros_type, path, seq):
        replies, _ = call(name, ros_type, T[ros_type + "_Request"](path=str(path)), seq)
        return answer(replies, ros_type)[0]
    sv = srv("/semcell/save_map", "semcell_msgs/srv/SaveMap", saved, 20)
    data = saved.read_bytes() if saved.is_file() else b""
    body = data[data.find(b"\ndata\n") + 6:] if b"\ndata\n" in data else b""
    check("SaveMap writes the current map as a .bt file whose node stream is the served one",
          sv is not None and sv.success and body == served, sv and (sv.message, len(body), len(served)))
    bad.write_bytes(b"# Octomap OcTree binary file\nid OcTree\nsize 9\nres 0.05\ndata\n\x03")
    lb = srv("/semcell/load_map", "semcell_msgs/srv/LoadMap", bad, 21)
    check("LoadMap of a corrupt file: success false, one line naming the file",
          lb is not None and not lb.success and str(bad) in lb.message and "\n" not in lb.message, lb and lb.message)
    lg = srv("/semcell/load_map", "semcell_msgs/srv/LoadMap", saved, 22)
    check("LoadMap of the saved file succeeds", lg is not None and lg.success, lg and lg.message)
    replies, _ = call("/semcell/octomap_binary", "octomap_msgs/srv/GetOctomap",
                      T["octomap_msgs/srv/GetOctomap_Request"](structure_needs_at_least_one_member=0), 23)
    resp, _ = answer(replies, "octomap_msgs/srv/GetOctomap")
    check("GetOctomap after SaveMap + LoadMap returns the same bytes", resp is not None and bytes(resp.map.data) == served,
          resp and len(resp.map.data))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--sample", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--node", default="semcell")
    ap.add_argument("--timeout", type=float, default=90.0)
    ap.add_argument("--flood", type=int, default=0, help="colour images to flood with at the end")
    ap.add_argument("--pose-via", choices=["pose", "tf"], default="pose")
    ap.add_argument("--cloud-out", type=Path)
    ap.add_argument("--latency-frames", type=int, default=0)
    ap.add_argument("--map-dir", type=Path, help="check SaveMap/LoadMap with files in this folder")
    a = ap.parse_args()

    conf = zenoh.Config()
    for k, v in [("mode", '"peer"'), ("listen/endpoints", f'["tcp/127.0.0.1:{a.port}"]'),
                 ("connect/endpoints", "[]"), ("scouting/multicast/enabled", "false"),
                 ("scouting/gossip/enabled", "false"), ("timestamping/enabled", "true")]:
        conf.insert_json5(k, v)
    print(f"peer: zenoh config mode={conf.get_json('mode')} listen={conf.get_json('listen/endpoints')} "
          f"connect={conf.get_json('connect/endpoints')} multicast={conf.get_json('scouting/multicast/enabled')}", flush=True)
    s = zenoh.open(conf)
    print(f"peer: ready on tcp/127.0.0.1:{a.port}", flush=True)
    deadline = time.time() + a.timeout
    received, latency = {}, {}
    try:
        run(s, a, deadline, received, latency)
    finally:
        a.out.write_text(json.dumps({"checks": CHECKS, "received": received, "latency": latency}, indent=1))
        s.close()
    sys.exit(0 if CHECKS and all(c["ok"] for c in CHECKS) else 1)


def graph(s):
    return sorted(str(r.ok.key_expr) for r in s.liveliness().get(f"@ros2_lv/{DOMAIN}/**", timeout=2.0) if r.ok)


def qmul(a, b):
    """Hamilton product of quaternions (x, y, z, w)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def qrot(q, v):
    """v rotated by the unit quaternion q."""
    qc = np.array([-q[0], -q[1], -q[2], q[3]])
    return qmul(qmul(q, np.array([v[0], v[1], v[2], 0.0])), qc)[:3]


# map_from_odom of the tf run: 30 degrees about z and an offset (any rigid motion will do).
MAP_FROM_ODOM = (np.array([0.5, -0.2, 0.1]), np.array([0.0, 0.0, np.sin(np.pi / 12), np.cos(np.pi / 12)]))


def transform(parent, child, t, v, q):
    TS, TR = T["geometry_msgs/msg/TransformStamped"], T["geometry_msgs/msg/Transform"]
    V, Q = T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Quaternion"]
    return TS(header=header(t, parent), child_frame_id=child, transform=TR(
        translation=V(x=v[0], y=v[1], z=v[2]), rotation=Q(x=q[0], y=q[1], z=q[2], w=q[3])))


def run(s, a, deadline, received, latency):
    me = Peer(s, "camera_peer")
    if a.pose_via == "tf":
        # Latched before semcell joins: it must fetch this from the publisher's cache.
        me.publisher("/tf_static", "tf2_msgs/msg/TFMessage", latched=True)
        me.put("/tf_static", T["tf2_msgs/msg/TFMessage"](transforms=[transform("map", "odom", 0.0, *MAP_FROM_ODOM)]))
    tokens = []
    while time.time() < deadline:
        tokens = [t for t in graph(s) if t.split("/")[8:9] == [a.node]]
        if any(t.split("/")[5] == "NN" for t in tokens) and any(t.split("/")[5] == "SS" for t in tokens):
            break
        time.sleep(0.2)
    if not check("semcell's node token", any(t.split("/")[5] == "NN" for t in tokens), tokens):
        return
    time.sleep(1.0)
    tokens = [t for t in graph(s) if t.split("/")[8:9] == [a.node]]
    by = {}
    for t in tokens:
        p = t.split("/")
        if p[5] != "NN":
            by[(p[5], p[9].replace("%", "/"))] = p
    outs = {"/semcell/semantic_cloud": ("sensor_msgs/msg/PointCloud2", "::,5:,:,:,,"),
            "/semcell/markers": ("visualization_msgs/msg/MarkerArray", "::,5:,:,:,,"),
            "/semcell/detections_3d": ("vision_msgs/msg/Detection3DArray", "::,5:,:,:,,"),
            "/semcell/detections_2d": ("vision_msgs/msg/Detection2DArray", "::,5:,:,:,,"),
            "/semcell/label_info": ("vision_msgs/msg/LabelInfo", ":1:,1:,:,:,,"),
            "/semcell/octomap_binary": ("octomap_msgs/msg/Octomap", ":1:,1:,:,:,,")}
    ins = {"/rgb": "sensor_msgs/msg/Image", "/depth": "sensor_msgs/msg/Image",
           "/rgb/camera_info": "sensor_msgs/msg/CameraInfo"}
    in_qos = {t: "::,10:,:,:,," for t in ins}
    if a.pose_via == "tf":  # tf2_ros's listener QoS: Dynamic (depth 100), Static (transient local, 100)
        ins.update({"/tf": "tf2_msgs/msg/TFMessage", "/tf_static": "tf2_msgs/msg/TFMessage"})
        in_qos.update({"/tf": "::,100:,:,:,,", "/tf_static": ":1:,100:,:,:,,"})
    else:
        ins["/pose"] = "geometry_msgs/msg/PoseStamped"
        in_qos["/pose"] = "::,10:,:,:,,"
    srvs = {"/semcell/find_tool": "semcell_msgs/srv/FindTool", "/semcell/survey": "semcell_msgs/srv/Survey",
            "/semcell/reconstruct": "semcell_msgs/srv/Reconstruct", "/semcell/octomap_binary": "octomap_msgs/srv/GetOctomap",
            "/semcell/save_map": "semcell_msgs/srv/SaveMap", "/semcell/load_map": "semcell_msgs/srv/LoadMap"}
    node_tok = [t for t in tokens if t.split("/")[5] == "NN"][0].split("/")
    check("node token layout", node_tok[0] == "@ros2_lv" and node_tok[1] == str(DOMAIN) and node_tok[3] == node_tok[4] == "0"
          and node_tok[6:] == ["%", "%", a.node], "/".join(node_tok))
    for topic, (ros_type, qos) in outs.items():
        p = by.get(("MP", topic))
        check(f"publisher token {topic}", p and p[10] == dds(ros_type) and p[11] == STORE.hash_rihs01(ros_type) and p[12] == qos, p)
    for topic, ros_type in ins.items():
        p = by.get(("MS", topic))
        check(f"subscription token {topic}", p and p[10] == dds(ros_type) and p[11] == STORE.hash_rihs01(ros_type) and p[12] == in_qos[topic], p)
    srv_hash = {}
    for name, ros_type in srvs.items():
        p = by.get(("SS", name))
        ok = p and p[10] == dds(ros_type) and p[11].startswith("RIHS01_") and len(p[11]) == 71 and p[12] == "::,:,:,:,,"
        check(f"service token {name}", ok, p)
        if p:
            srv_hash[name] = p[11]
    mp_token = {topic: "/".join(by[("MP", topic)]) for topic in outs if ("MP", topic) in by}

    for topic, ros_type in ins.items():
        if topic not in me.pubs:
            me.publisher(topic, ros_type)
    got = {t: [] for t in outs}
    got_at = {t: [] for t in outs}

    def on_sample(smp, t):
        got_at[t].append(time.time())
        got[t].append(smp)
        received.setdefault(t, []).append(hashlib.sha256(bytes(smp.payload.to_bytes())).hexdigest())

    # Every output live (the latched ones too, to count what semcell published), and the
    # latched ones again later through late advanced subscribers.
    subs = [s.declare_subscriber(key(t, outs[t][0]), lambda smp, t=t: on_sample(smp, t)) for t in outs]
    time.sleep(1.0)  # let the declarations propagate

    color, depth, t0, pos, quat = tum_frame(a.sample)
    h, w = depth.shape
    info = T["sensor_msgs/msg/CameraInfo"](
        header=header(t0), height=h, width=w, distortion_model="plumb_bob", d=np.zeros(5),
        k=np.array([525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1]), r=np.eye(3).ravel(),
        p=np.array([525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0]), binning_x=0, binning_y=0,
        roi=T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))
    bgr = np.ascontiguousarray(color[:, :, ::-1]).tobytes()

    def pose_msgs(t):
        """The camera pose at t as (topic, message) pairs of the chosen transport."""
        if a.pose_via == "tf":
            v_mo, q_mo = MAP_FROM_ODOM
            q_om = np.array([-q_mo[0], -q_mo[1], -q_mo[2], q_mo[3]])
            v = qrot(q_om, np.asarray(pos) - v_mo)
            q = qmul(q_om, np.asarray(quat))
            return [("/tf", T["tf2_msgs/msg/TFMessage"](transforms=[
                transform("odom", "camera_color_optical_frame", t, v, q)]))]
        return [("/pose", pose(t))]

    def pose(t):
        P, Q = T["geometry_msgs/msg/Point"], T["geometry_msgs/msg/Quaternion"]
        return T["geometry_msgs/msg/PoseStamped"](header=header(t, "map"), pose=T["geometry_msgs/msg/Pose"](
            position=P(x=pos[0], y=pos[1], z=pos[2]), orientation=Q(x=quat[0], y=quat[1], z=quat[2], w=quat[3])))

    # Bad samples first: each must be dropped with a log line, and semcell keep serving.
    me.put("/rgb/camera_info", info)
    me.put("/rgb", raw=b"\x00\x01\x00\x00\xff\xff\xff\x7f")  # malformed CDR (a 2 GB string length)
    me.put("/rgb", image(t0 - 5, w, h, "yuv422", bgr, w * 3))  # wrong encoding
    me.put("/depth", image(t0 - 4, w // 2, h // 2, "16UC1", depth[::2, ::2].tobytes(), w))  # size unlike the CameraInfo
    me.put("/rgb", image(t0 - 4, w // 2, h // 2, "bgr8", np.ascontiguousarray(color[::2, ::2, ::-1]).tobytes(), w // 2 * 3))
    me.put("/rgb", image(t0 - 3, w, h, "bgr8", bgr, w * 3))  # colour and depth with no pose at their stamp
    me.put("/depth", image(t0 - 3, w, h, "16UC1", depth.tobytes(), w * 2))
    for i in range(200):  # a flood at 100 Hz: colour without partners
        me.put("/rgb", image(t0 - 2 + i * 0.005, w, h, "bgr8", bgr, w * 3))
        time.sleep(0.01)

    def call(name, ros_type, req, seq, timeout=60.0):
        if name not in me.clients:  # one client (token, GID) per service
            me.clients[name] = gid(me.token("SC", (name, ros_type, srv_hash.get(name, ""), "::,:,:,:,,")))
        g = me.clients[name]
        replies = s.get(key(name, ros_type, srv_hash.get(name)), payload=bytes(STORE.serialize_cdr(req, ros_type + "_Request")),
                        attachment=attachment(seq, g), target=zenoh.QueryTarget.ALL_COMPLETE, timeout=timeout)
        return replies, g

    def answer(replies, ros_type):
        for r in replies:
            if r.ok:
                return STORE.deserialize_cdr(bytes(r.ok.payload.to_bytes()), ros_type + "_Response"), parse_attachment(r.ok.attachment)
        return None, None

    # The sequence: 3 posed frames 0.1 s apart (same images), then Survey until it succeeds.
    for k in range(3):
        t = t0 + 0.1 * k
        for topic, msg in pose_msgs(t):
            me.put(topic, msg)
        me.put("/depth", image(t, w, h, "16UC1", depth.tobytes(), w * 2))
        me.put("/rgb", image(t, w, h, "bgr8", bgr, w * 3))
        time.sleep(0.05)
    survey = None
    seq = 1
    while time.time() < deadline:
        replies, g = call("/semcell/survey", "semcell_msgs/srv/Survey", T["semcell_msgs/srv/Survey_Request"](source="", store=""), seq)
        survey, att = answer(replies, "semcell_msgs/srv/Survey")
        if survey is not None and survey.success:
            break
        seq += 1
        time.sleep(0.5)
    check("Survey succeeds on the streamed frame", survey is not None and survey.success and survey.objects > 0,
          survey and (survey.message, survey.objects))
    check("Survey reply attachment echoes sequence number and client GID", att is not None and att[0] == seq and att[2] == g, att)

    req = T["semcell_msgs/srv/FindTool_Request"](tool_name="keyboard", task="", reconstruct_first=True)
    t_call = time.time()
    # Two requests back to back: the first takes the job slot, the second (read within
    # one polling round, ~60 ms) must be refused at once. Either may be the one refused.
    r1, g1 = call("/semcell/find_tool", "semcell_msgs/srv/FindTool", req, 100)
    r2, _ = call("/semcell/find_tool", "semcell_msgs/srv/FindTool", req, 101)
    a1, a2 = answer(r1, "semcell_msgs/srv/FindTool"), answer(r2, "semcell_msgs/srv/FindTool")
    t_found = time.time() - t_call
    pair = [a for a in (a1, a2) if a[0] is not None]
    busy = next((m for m, _ in pair if m.message.startswith("busy")), None)
    found, att = next(((m, t) for m, t in pair if m.success), (None, None))
    check("FindTool answered twice", len(pair) == 2, [m.message[:80] for m, _ in pair])
    check("a second FindTool while one runs is refused as busy", busy is not None and not busy.success and busy.message.startswith("busy"),
          busy and busy.message)
    check("FindTool finds the keyboard on a surface for typing", found is not None and found.success
          and found.static_object.startswith("surface") and found.tool_task == "typing"
          and len(found.detections_3d.detections) > 0 and len(found.detections_2d.detections) > 0,
          found and (found.message, found.static_object, found.tool_task, len(found.detections_3d.detections)))
    check("FindTool reply attachment echoes its request's sequence number and the client GID",
          att is not None and att[0] in (100, 101) and att[2] == g1, att)
    if found is not None and found.detections_3d.detections:
        d = found.detections_3d.detections[0]
        c = d.results[0].pose.pose.position
        check("FindTool's 3D detection is in the map frame, a keyboard, on the desk",
              d.header.frame_id == "map" and d.results[0].hypothesis.class_id == "keyboard" and 0.3 < c.z < 1.2,
              (d.header.frame_id, d.results[0].hypothesis.class_id, c.x, c.y, c.z))

    time.sleep(1.0)
    # Late joiners of the latched topics, through zenoh-ext's advanced subscriber.
    latched = {}
    for topic in ("/semcell/label_info", "/semcell/octomap_binary"):
        latched[topic] = []
        hist = zenoh.ext.HistoryConfig(detect_late_publishers=True, max_samples=1)
        subs.append(zenoh.ext.declare_advanced_subscriber(
            s, key(topic, outs[topic][0]), lambda smp, t=topic: latched[t].append(smp), history=hist))
    end = time.time() + 10
    while time.time() < end and not all(latched.values()):
        time.sleep(0.1)

    for topic, (ros_type, _) in outs.items():
        samples = latched[topic] if topic in latched else got.get(topic, [])
        if not check(f"received {topic}", samples, len(samples)):
            continue
        smp = samples[-1]
        att = parse_attachment(smp.attachment)
        check(f"{topic} attachment: seq, timestamp, GID of its token", att is not None and att[0] >= 1
              and abs(att[1] - time.time_ns()) < 120e9 and att[2] == gid(mp_token.get(topic, "")), att)
        msg = STORE.deserialize_cdr(bytes(smp.payload.to_bytes()), ros_type)
        if topic == "/semcell/semantic_cloud":
            names = [(f.name, f.offset, f.datatype) for f in msg.fields]
            if a.cloud_out:
                a.cloud_out.write_bytes(bytes(msg.data))
            pts = np.frombuffer(bytes(msg.data), dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<u4"), ("label", "<u4"), ("instance", "<u4")])
            labels = latched.get("/semcell/label_info") or []
            kb = None
            if labels:
                li = STORE.deserialize_cdr(bytes(labels[-1].payload.to_bytes()), "vision_msgs/msg/LabelInfo")
                kb = next((c.class_id for c in li.class_map if c.class_name == "keyboard"), None)
            check("PointCloud2 layout x y z rgb label instance", names == [("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("rgb", 12, 7),
                  ("label", 16, 6), ("instance", 20, 6)] and msg.point_step == 24 and msg.width == len(pts) > 1000, (names, msg.width))
            kb_pts = pts[pts["label"] == kb] if kb is not None else pts[:0]
            check("PointCloud2 has keyboard points with an instance id, in the map frame",
                  msg.header.frame_id == "map" and len(kb_pts) > 100 and (kb_pts["instance"] > 0).mean() > 0.5,
                  (msg.header.frame_id, kb, len(kb_pts), float((kb_pts["instance"] > 0).mean()) if len(kb_pts) else 0))
        if topic == "/semcell/markers":
            types = [m.type for m in msg.markers]
            check("MarkerArray: DELETEALL then cube and text per object", msg.markers[0].action == 3 and 1 in types and 9 in types
                  and any(m.text.startswith("keyboard") for m in msg.markers), types)
        if topic == "/semcell/octomap_binary":
            check("Octomap: binary OcTree with data", msg.binary and msg.id == "OcTree" and msg.resolution > 0 and len(msg.data) > 100,
                  (msg.binary, msg.id, msg.resolution, len(msg.data)))
            replies, _ = call("/semcell/octomap_binary", "octomap_msgs/srv/GetOctomap",
                              T["octomap_msgs/srv/GetOctomap_Request"](structure_needs_at_least_one_member=0), 7)
            resp, _ = answer(replies, "octomap_msgs/srv/GetOctomap")
            check("GetOctomap returns the latched map", resp is not None and bytes(resp.map.data) == bytes(msg.data),
                  resp and len(resp.map.data))
            if a.map_dir:
                map_services(call, answer, a.map_dir, bytes(msg.data))
    check("find_tool round trip under the timeout", t_found < 60, f"{t_found:.2f} s")
    print(f"peer: find_tool took {t_found:.3f} s", flush=True)
    if a.flood:
        # A flood of full-size colour images at up to 1 kHz, none with a partner: semcell
        # must drop them, one log line per period, with bounded memory (the Rust test
        # reads its RSS at these two lines).
        print("peer: flood start", flush=True)
        t1 = time.time()
        for i in range(a.flood):
            me.put("/rgb", image(t0 + 100 + i * 0.001, w, h, "bgr8", bgr, w * 3))
            time.sleep(0.001)
        time.sleep(1.0)
        replies, _ = call("/semcell/octomap_binary", "octomap_msgs/srv/GetOctomap",
                          T["octomap_msgs/srv/GetOctomap_Request"](structure_needs_at_least_one_member=0), 8)
        resp, _ = answer(replies, "octomap_msgs/srv/GetOctomap")
        print(f"peer: flood done {a.flood} messages in {time.time() - t1:.1f} s", flush=True)
        check(f"semcell serves after a flood of {a.flood} images", resp is not None and len(resp.map.data) > 100,
              resp and len(resp.map.data))

    if a.latency_frames:
        cloud = "/semcell/semantic_cloud"
        n0, sent = len(got[cloud]), {}
        print(f"peer: latency frames {a.latency_frames} at 2 Hz", flush=True)
        for k in range(a.latency_frames):
            t = t0 + 200 + 0.5 * k
            for topic, msg in pose_msgs(t):
                me.put(topic, msg)
            me.put("/depth", image(t, w, h, "16UC1", depth.tobytes(), w * 2))
            me.put("/rgb", image(t, w, h, "bgr8", bgr, w * 3))
            sent[stamp(t).sec, stamp(t).nanosec] = time.time()
            time.sleep(0.5)
        end = time.time() + 5
        while time.time() < end and len(got[cloud]) - n0 < a.latency_frames:
            time.sleep(0.1)
        ms = []
        for smp, at in zip(got[cloud][n0:], got_at[cloud][n0:]):
            h = STORE.deserialize_cdr(bytes(smp.payload.to_bytes()), "sensor_msgs/msg/PointCloud2").header.stamp
            if (h.sec, h.nanosec) in sent:
                ms.append((at - sent[h.sec, h.nanosec]) * 1e3)
        latency.update({"frames_sent": a.latency_frames, "clouds": len(ms), "ms": ms})
        if ms:
            print(f"peer: latency {len(ms)} clouds for {a.latency_frames} frames: median {np.median(ms):.1f} ms, "
                  f"p90 {np.percentile(ms, 90):.1f} ms (frame sent to cloud received)", flush=True)
        check("per-frame clouds come back for the streamed frames", ms and len(ms) == len(got[cloud]) - n0,
              (len(ms), len(got[cloud]) - n0, a.latency_frames))


if __name__ == "__main__":
    main()
