#!/usr/bin/env python3
"""Peer benchmark: semcell's perception pipeline written in Python (onnxruntime + numpy +
OpenCV), timed stage by stage on the frame, boxes and settings that
`semcell bench perception --export DIR` measured, with the ratios ours / Python.

Usage:
  semcell bench perception --export DIR --json > DIR/ours.json
  python3 bench/python_pipeline.py DIR [--repeats N]

DIR holds frame.png (semcell's decoding of the frame), meta.json (detector, segmenter,
threads, warm-up, repeats, crop margin, the two-stage boxes) and ours.json (semcell's
numbers; without it only Python's are printed). The detector's preprocessing, decoding
and NMS are those of reference/onnx_detect.py, the segmentation those of
reference/onnx_segment.py (both written from the model READMEs). Both sides run the same
ONNX files with the same thread count; each case has warm-up runs, then N timed runs,
and medians are compared.
"""
import argparse
import json
import os
import pathlib
import statistics
import sys
import time

import cv2
import numpy as np
import onnxruntime as ort

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "reference"))
import onnx_detect  # noqa: E402
import onnx_segment  # noqa: E402

# semcell's spec of the segmenter (models/deeplabv3.toml) runs the opset-11 copy.
SEGMENTER_FILE = "deeplabv3-mnv2-voc/deeplab_v3_1_default_1.opset11.onnx"
SIZE = onnx_segment.SIZE


def session(path, threads):
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def find_model(rel, shared):
    for d in (ROOT / "models", pathlib.Path(shared) / "models"):
        if (d / rel).is_file():
            return d / rel
    raise SystemExit(f"model {rel} not found in models/ or {shared}/models")


class Clock:
    """Splits one run into stages: `lap(name)` closes the stage that just ran."""

    def __init__(self):
        self.t = time.perf_counter()
        self.laps = {}

    def lap(self, name):
        now = time.perf_counter()
        self.laps[name] = self.laps.get(name, 0.0) + (now - self.t) * 1e3
        self.t = now


def detect_stages(sess, name, bgr):
    _, prep, decode, thr, iou_thr = onnx_detect.MODELS[name]
    c = Clock()
    x, (left, top, rw, rh) = prep(bgr)
    x = x.astype(np.float32)
    c.lap("preprocess")
    out = sess.run(None, {sess.get_inputs()[0].name: x})
    c.lap("inference")
    boxes, scores, classes = decode(out, thr)
    c.lap("decode")
    h, w = bgr.shape[:2]
    kept = []
    for i in onnx_detect.nms(boxes, scores, classes, iou_thr):
        x0, y0, x1, y1 = (float(v) for v in boxes[i])
        x0, x1 = [min(max((v - left) * w / rw, 0.0), w) for v in (x0, x1)]
        y0, y1 = [min(max((v - top) * h / rh, 0.0), h) for v in (y0, y1)]
        if x1 > x0 and y1 > y0:
            kept.append((x0, y0, x1, y1))
    c.lap("nms")
    return c.laps


def normalise(rgb):
    x = cv2.resize(rgb, (SIZE, SIZE), interpolation=cv2.INTER_LINEAR)
    return (x.astype(np.float32) / np.float32(127.5) - np.float32(1.0))[None]


def two_stage_stages(sess, rgb, boxes):
    h, w = rgb.shape[:2]
    name = sess.get_inputs()[0].name
    c = Clock()
    for b in boxes:
        box = b["bbox"]
        wx, wy, ww, wh = onnx_segment.window(box, w, h)
        x = normalise(rgb[wy:wy + wh, wx:wx + ww])
        c.lap("crop_resize")
        logits = sess.run(None, {name: x})[0][0]
        c.lap("inference")
        back = cv2.resize(logits, (ww, wh), interpolation=cv2.INTER_LINEAR)
        crop_mask = np.argmax(back, axis=-1) == b["segmenter_class"]
        full = np.zeros((h, w), bool)
        full[wy:wy + wh, wx:wx + ww] = crop_mask
        xs, ys = np.arange(w) + 0.5, np.arange(h) + 0.5
        inside = ((ys >= box[1]) & (ys < box[3]))[:, None] & ((xs >= box[0]) & (xs < box[2]))[None]
        full &= inside
        c.lap("remap")
    return c.laps


def raw_stages(sess, rgb):
    h, w = rgb.shape[:2]
    c = Clock()
    x = normalise(rgb)
    c.lap("crop_resize")
    logits = sess.run(None, {sess.get_inputs()[0].name: x})[0][0]
    c.lap("inference")
    np.argmax(cv2.resize(logits, (w, h), interpolation=cv2.INTER_LINEAR), axis=-1)
    c.lap("remap")
    return c.laps


def measure(fn, warmup, repeats):
    for _ in range(warmup):
        fn()
    runs = [fn() for _ in range(repeats)]
    out = {}
    for stage in runs[0]:
        v = [r[stage] for r in runs]
        out[stage] = (statistics.mean(v), statistics.stdev(v) if len(v) > 1 else 0.0, statistics.median(v))
    total = [sum(r.values()) for r in runs]
    out["total"] = (statistics.mean(total), statistics.stdev(total) if len(total) > 1 else 0.0,
                    statistics.median(total))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--shared", default=str(ROOT.parent / "shared"))
    ap.add_argument("--repeats", type=int)
    args = ap.parse_args()
    d = pathlib.Path(args.dir)
    meta = json.loads((d / "meta.json").read_text())
    repeats, warmup, threads = args.repeats or meta["repeats"], meta["warmup"], meta["threads"]
    if abs(meta["margin_frac"] - onnx_segment.MARGIN) > 1e-6:  # f32 rounding of 0.1
        raise SystemExit(f"margin {meta['margin_frac']} differs from the reference's {onnx_segment.MARGIN}")
    cv2.setNumThreads(threads)
    ort.set_default_logger_severity(3)
    bgr = cv2.imread(str(d / "frame.png"), cv2.IMREAD_COLOR)
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    det_name = meta["detector"]
    det = session(find_model(onnx_detect.MODELS[det_name][0], args.shared), threads)
    seg = session(find_model(SEGMENTER_FILE, args.shared), threads)

    python = {("detect", s): v for s, v in measure(lambda: detect_stages(det, det_name, bgr), warmup, repeats).items()}
    boxes = meta["boxes"]
    for k in range(1, len(boxes) + 1):
        case = f"two_stage_{k}"
        for s, v in measure(lambda: two_stage_stages(seg, rgb, boxes[:k]), warmup, repeats).items():
            python[(case, s)] = v
    for s, v in measure(lambda: raw_stages(seg, rgb), warmup, repeats).items():
        python[("raw", s)] = v

    ours = {}
    if (d / "ours.json").exists():
        for r in json.loads((d / "ours.json").read_text())["rows"]:
            ours[(r["backend"], r["case"], r["stage"])] = r["median_ms"]
    backends = sorted({b for b, _, _ in ours}, key=lambda b: ["tract", "ort"].index(b) if b in ("tract", "ort") else 9)

    print(f"{d / 'frame.png'} ({bgr.shape[1]}x{bgr.shape[0]}), detector {det_name}, segmenter DeepLabV3, "
          f"{threads} thread(s), {warmup} warm-up + {repeats} runs; medians in ms")
    print(f"Python: onnxruntime {ort.__version__}, OpenCV {cv2.__version__}, numpy {np.__version__}")
    head = f"{'case':<12} {'stage':<12} {'Python':>8}"
    for b in backends:
        head += f" {b:>8} {b + '/Py':>9}"
    print(head)
    for (case, stage), (mean, std, median) in python.items():
        line = f"{case:<12} {stage:<12} {median:>8.2f}"
        for b in backends:
            o = ours.get((b, case, stage))
            if o is None:
                line += f" {'-':>8} {'-':>9}"
            else:
                ratio = o / median if median > 0 else float("nan")
                line += f" {o:>8.2f} {ratio:>9.2f}"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
