#!/usr/bin/env python3
"""OpenCV's Darknet reader as the reference for semcell's Darknet import
(crates/perception/tests/darknet_import.rs runs this script live).

  python3 reference/darknet_opencv.py forward NET.cfg NET.weights INPUT.f32 OUT_DIR
      Reads a [1, C, H, W] float32 little-endian input (C, H, W from the cfg's [net]),
      runs cv2.dnn.readNetFromDarknet(cfg, weights) on it and writes, for the i-th
      [yolo] section of the cfg, the raw tensor feeding it (the output of the layer
      just before it) as OUT_DIR/yolo{i}.f32, with OUT_DIR/shapes.json.

  python3 reference/darknet_opencv.py weights NET.cfg OUT.weights SEED
      Writes a Darknet weights file of seeded random values for NET.cfg (header
      0.2.0, seen = 0 as uint64, then per [convolutional] layer: biases, then with
      batch_normalize scales, rolling means, rolling variances, then the kernel, as
      Darknet's parser.c load_convolutional_weights reads them). Scaled so activations
      stay bounded: kernel ~ N(0, gain / fan_in) with gain = 1 / E[act(z)^2] for
      z ~ N(0, 1) (so a unit second moment stays one through conv + activation),
      BN variance in [0.5, 1.5] with scale = sqrt(variance) * U(0.9, 1.1) (the folded
      gain is then about 1), mean ~ N(0, 0.05^2), bias ~ N(0, 0.05^2). Only the
      shortcuts' sums grow the scale (linearly in their number).

OpenCV 5 dropped the Darknet reader, so this script imports OpenCV 4.14 from its own
folder (`$SEMCELL_OPENCV4_DIR`, default ~/.cache/semcell/opencv4; .ci/setup installs
opencv-python-headless==4.14.0.94 there with `pip install --target`), leaving the
OpenCV 5 of the other references alone. `probe` exits 0 when that reader is there.

The cfg is read here with its own small parser (channels only), written from
Darknet's cfg format, not from semcell's Rust code.
"""
import json
import os
import sys

import numpy as np

OPENCV4 = os.environ.get("SEMCELL_OPENCV4_DIR", os.path.expanduser("~/.cache/semcell/opencv4"))


def opencv4():
    sys.path.insert(0, OPENCV4)
    import cv2

    if not hasattr(cv2.dnn, "readNetFromDarknet"):
        sys.exit(f"OpenCV {cv2.__version__} from {cv2.__file__} has no Darknet reader (install 4.x in {OPENCV4})")
    return cv2


def sections(path):
    out = []
    for raw in open(path):
        line = "".join(raw.split())
        if not line or line[0] in "#;":
            continue
        if line.startswith("["):
            out.append((line[1:-1], {}))
        else:
            k, v = line.split("=", 1)
            out[-1][1][k] = v
    return out


def layer_index(v, i):
    v = int(v)
    return i + v if v < 0 else v


def second_moment(act):
    """E[act(z)^2] for z ~ N(0, 1), by quadrature on a fine grid."""
    z = np.linspace(-12, 12, 200001)
    pdf = np.exp(-z * z / 2) / np.sqrt(2 * np.pi)
    f = {
        "linear": z,
        "logistic": 1 / (1 + np.exp(-z)),
        "leaky": np.where(z > 0, z, 0.1 * z),
        "relu": np.maximum(z, 0),
        "mish": z * np.tanh(np.log1p(np.exp(z))),
        "swish": z / (1 + np.exp(-z)),
    }[act]
    return float(np.sum(f * f * pdf) * (z[1] - z[0]))


def write_weights(cfg, out, seed):
    rng = np.random.default_rng(seed)
    secs = sections(cfg)
    net, layers = secs[0][1], secs[1:]
    chans = []
    c = int(net.get("channels", 3))
    blobs = []
    for i, (kind, o) in enumerate(layers):
        prev = chans[i - 1] if i > 0 else c
        if kind == "convolutional":
            f = int(o.get("filters", 1))
            size = int(o.get("size", 1))
            groups = int(o.get("groups", 1))
            bn = int(o.get("batch_normalize", 0))
            act = o.get("activation", "linear")
            fan_in = prev // groups * size * size
            gain = 1.0 if act == "logistic" else 1.0 / second_moment(act)
            blobs.append(rng.normal(0, 0.05, f))
            if bn:
                var = rng.uniform(0.5, 1.5, f)
                blobs.append(np.sqrt(var) * rng.uniform(0.9, 1.1, f))
                blobs.append(rng.normal(0, 0.05, f))
                blobs.append(var)
            blobs.append(rng.normal(0, np.sqrt(gain / fan_in), f * fan_in))
            chans.append(f)
        elif kind == "route":
            groups = int(o.get("groups", 1))
            refs = [layer_index(v, i) for v in o["layers"].split(",")]
            chans.append(sum(chans[r] // groups for r in refs))
        else:  # maxpool, shortcut, upsample, dropout, yolo keep the channels
            chans.append(prev)
    with open(out, "wb") as fh:
        np.array([0, 2, 0], dtype="<i4").tofile(fh)
        np.array([0], dtype="<u8").tofile(fh)
        for b in blobs:
            np.asarray(b, dtype="<f4").tofile(fh)


def forward(cfg, weights, input_path, out_dir):
    cv2 = opencv4()
    secs = sections(cfg)
    net_opts = secs[0][1]
    c, h, w = (int(net_opts[k]) for k in ("channels", "height", "width"))
    blob = np.fromfile(input_path, dtype="<f4").reshape(1, c, h, w)
    net = cv2.dnn.readNetFromDarknet(cfg, weights)
    net.setPreferableBackend(cv2.dnn.DNN_BACKEND_OPENCV)
    net.setPreferableTarget(cv2.dnn.DNN_TARGET_CPU)
    names = list(net.getLayerNames())
    # OpenCV's importer adds each [yolo] layer k as `permute_k` + `yolo_k`, reading
    # the layer added just before them (conv_j, bn_j, or the activation, which it names
    # after the next layer index, e.g. logistic_k); getLayerNames lists layers in the
    # order they were added.
    yolo = [i for i, (kind, _) in enumerate(secs[1:]) if kind == "yolo"]
    feeds = []
    for k in yolo:
        if f"permute_{k}" not in names:
            sys.exit(f"no OpenCV layer permute_{k} for the [yolo] layer {k}")
        feeds.append(names[names.index(f"permute_{k}") - 1])
    net.setInput(blob)
    outs = net.forward(feeds)
    os.makedirs(out_dir, exist_ok=True)
    shapes = {}
    for i, (name, o) in enumerate(zip(feeds, outs)):
        np.ascontiguousarray(o, dtype="<f4").tofile(os.path.join(out_dir, f"yolo{i}.f32"))
        shapes[f"yolo{i}"] = {"opencv_layer": name, "shape": list(o.shape)}
    json.dump(shapes, open(os.path.join(out_dir, "shapes.json"), "w"), indent=1)


def main():
    if sys.argv[1:] == ["probe"]:
        opencv4()
    elif len(sys.argv) == 6 and sys.argv[1] == "forward":
        forward(*sys.argv[2:])
    elif len(sys.argv) == 5 and sys.argv[1] == "weights":
        write_weights(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
