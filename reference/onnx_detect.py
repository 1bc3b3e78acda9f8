#!/usr/bin/env python3
"""Reference detections with onnxruntime + numpy + OpenCV, written from the model
READMEs (../shared/models/README.md) and the authors' demos, independently of semcell's
Rust code and of its model specs (every parameter is spelled out here).

Writes one golden JSON per model into crates/perception/tests/golden/detect/:

  python3 reference/onnx_detect.py [--models DIR] [--shared DIR] [MODEL ...]

Images: the 30 COCO val2017 images in ../shared/data/coco/val2017 and the 9 TUM
fr1/desk frames in ../shared/data/rgbd/tum_fr1_desk/rgb, read with cv2.imread (BGR).

Rules shared by every model (semcell follows the same ones):
- resize: cv2.resize(..., interpolation=cv2.INTER_LINEAR) on the 8-bit image;
- per anchor/cell keep the best class only; keep scores strictly above the threshold;
- class-aware greedy NMS in input pixels: order by score with a stable sort (ties keep
  the output order), drop a box whose IoU with a kept box of its class is > the NMS
  threshold; IoU of continuous boxes (no +1);
- boxes back to image pixels per axis, x = (x_in - left) * w / resized_w, then clipped
  to [0, w] x [0, h]; boxes left with zero area are dropped.
"""
import argparse
import glob
import json
import os
import sys

import cv2
import numpy as np
import onnxruntime as ort

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(ROOT, "crates/perception/tests/golden/detect")


def sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


# ---------------------------------------------------------------- preprocessing


def letterbox(img, size, pad, centre, round_nearest):
    """Ratio-keeping resize into a size x size canvas filled with `pad`."""
    h, w = img.shape[:2]
    r = min(size / h, size / w)
    if round_nearest:  # ultralytics LetterBox: round(); Python rounds half to even
        nw, nh = int(round(w * r)), int(round(h * r))
    else:  # YOLOX preproc: int()
        nw, nh = int(w * r), int(h * r)
    resized = cv2.resize(img, (nw, nh), interpolation=cv2.INTER_LINEAR)
    if centre:  # ultralytics: top = round(dh - 0.1) with dh = (size - nh) / 2
        left, top = int(round((size - nw) / 2 - 0.1)), int(round((size - nh) / 2 - 0.1))
    else:
        left, top = 0, 0
    canvas = np.full((size, size, 3), pad, dtype=np.uint8)
    canvas[top:top + nh, left:left + nw] = resized
    return canvas, (left, top, nw, nh)


def stretch(img, w, h):
    return cv2.resize(img, (w, h), interpolation=cv2.INTER_LINEAR), (0, 0, w, h)


def to_nchw(img):
    return np.ascontiguousarray(img.transpose(2, 0, 1)[None]).astype(np.float32)


# ---------------------------------------------------------------- decoders
# Each returns (boxes [N, 4] x0 y0 x1 y1 in input pixels, scores [N], classes [N]).


def best_class(scores):
    cls = np.argmax(scores, axis=1)
    return cls, scores[np.arange(len(scores)), cls]


def decode_ultralytics(out, thr):
    p = out[0][0].T  # [8400, 84]
    cls, score = best_class(p[:, 4:])
    keep = score > thr
    cx, cy, w, h = (p[keep, i] for i in range(4))
    boxes = np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1)
    return boxes, score[keep], cls[keep]


def decode_yolox(out, thr, size=416, strides=(8, 16, 32)):
    p = out[0][0]  # [3549, 85]
    grids, mult = [], []
    for s in strides:
        g = size // s
        yv, xv = np.meshgrid(np.arange(g), np.arange(g), indexing="ij")
        grids.append(np.stack([xv, yv], axis=2).reshape(-1, 2))
        mult.append(np.full((g * g, 1), s))
    grids = np.concatenate(grids).astype(np.float32)
    mult = np.concatenate(mult).astype(np.float32)
    xy = (p[:, :2] + grids) * mult
    wh = np.exp(p[:, 2:4]) * mult
    scores = p[:, 4:5] * p[:, 5:]
    cls, score = best_class(scores)
    keep = score > thr
    boxes = np.concatenate([xy - wh / 2, xy + wh / 2], axis=1)
    return boxes[keep], score[keep], cls[keep]


def decode_fastestdet(out, thr, size=352):
    fm = out[0][0].transpose(1, 2, 0)  # [22, 22, 85]
    gh, gw = fm.shape[:2]
    boxes, scores, classes = [], [], []
    for gy in range(gh):
        for gx in range(gw):
            d = fm[gy, gx]
            obj, cls_score = d[0], d[5:].max()
            score = (obj ** 0.6) * (cls_score ** 0.4)
            if score > thr:
                cx = (gx + np.tanh(d[1])) / gw
                cy = (gy + np.tanh(d[2])) / gh
                bw, bh = sigmoid(d[3]), sigmoid(d[4])
                boxes.append([(cx - bw / 2) * size, (cy - bh / 2) * size,
                              (cx + bw / 2) * size, (cy + bh / 2) * size])
                scores.append(score)
                classes.append(int(np.argmax(d[5:])))
    return np.array(boxes, np.float32).reshape(-1, 4), np.array(scores, np.float32), np.array(classes, int)


YF_ANCHORS = [(12, 18), (37, 49), (52, 132), (115, 73), (119, 199), (242, 238)]


def decode_darknet(out, thr, size=320, masks=((3, 4, 5), (0, 1, 2))):
    boxes, scores, classes = [], [], []
    for head, mask in zip(out, masks):
        _, c, gh, gw = head.shape
        p = head[0].reshape(len(mask), c // len(mask), gh, gw)
        yv, xv = np.meshgrid(np.arange(gh), np.arange(gw), indexing="ij")
        for a, m in enumerate(mask):
            t = p[a]
            obj = sigmoid(t[4])
            cls_p = sigmoid(t[5:])
            cls = np.argmax(t[5:], axis=0)
            score = obj * np.take_along_axis(cls_p, cls[None], 0)[0]
            x = (sigmoid(t[0]) + xv) / gw * size
            y = (sigmoid(t[1]) + yv) / gh * size
            w = np.exp(t[2]) * YF_ANCHORS[m][0]
            h = np.exp(t[3]) * YF_ANCHORS[m][1]
            keep = score > thr
            boxes.append(np.stack([x - w / 2, y - h / 2, x + w / 2, y + h / 2], -1)[keep])
            scores.append(score[keep])
            classes.append(cls[keep])
    return np.concatenate(boxes), np.concatenate(scores), np.concatenate(classes)


V2_ANCHORS = [[(12.64, 19.39), (37.88, 51.48), (55.71, 138.31)],
              [(126.91, 78.23), (131.57, 214.55), (279.92, 258.87)]]


def decode_yolo_fastestv2(out, thr, size=352, strides=(16, 32)):
    p = out[0].reshape(-1, out[0].shape[-1])  # [605, 95]
    boxes, scores, classes = [], [], []
    row = 0
    for s, anchors in zip(strides, V2_ANCHORS):
        g = size // s
        for gy in range(g):
            for gx in range(g):
                r = p[row]
                row += 1
                cls = int(np.argmax(r[15:]))
                for a, (aw, ah) in enumerate(anchors):
                    score = r[12 + a] * r[15 + cls]
                    if score > thr:
                        bx, by, bw, bh = r[4 * a:4 * a + 4]
                        cx, cy = (bx * 2 - 0.5 + gx) * s, (by * 2 - 0.5 + gy) * s
                        w, h = (bw * 2) ** 2 * aw, (bh * 2) ** 2 * ah
                        boxes.append([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2])
                        scores.append(score)
                        classes.append(cls)
    return np.array(boxes, np.float32).reshape(-1, 4), np.array(scores, np.float32), np.array(classes, int)


def decode_gfl(out, thr, size, strides, reg_max=7):
    # Pair outputs by shape: for each stride, the [cells, 32] tensor is the box branch,
    # the other [cells, C] one the class branch (the 320 NanoDet's names are shuffled).
    arrays = [o.reshape(-1, o.shape[-1]) for o in out]
    bins = reg_max + 1
    boxes, scores, classes = [], [], []
    for s in strides:
        g = int(np.ceil(size / s))
        cells = g * g
        reg = next(a for a in arrays if a.shape == (cells, 4 * bins))
        cls_t = next(a for a in arrays if a.shape[0] == cells and a.shape[1] != 4 * bins)
        cls, score = best_class(cls_t)
        keep = score > thr
        d = reg[keep].reshape(-1, 4, bins)
        d = np.exp(d - d.max(axis=2, keepdims=True))
        d = (d / d.sum(axis=2, keepdims=True) * np.arange(bins)).sum(axis=2) * s
        idx = np.nonzero(keep)[0]
        cx, cy = (idx % g + 0.5) * s, (idx // g + 0.5) * s
        boxes.append(np.stack([cx - d[:, 0], cy - d[:, 1], cx + d[:, 2], cy + d[:, 3]], axis=1))
        scores.append(score[keep])
        classes.append(cls[keep])
    return np.concatenate(boxes), np.concatenate(scores), np.concatenate(classes)


# ---------------------------------------------------------------- models

IMAGENET_BGR_MEAN = np.array([103.53, 116.28, 123.675], np.float32)
IMAGENET_BGR_STD = np.array([57.375, 57.12, 58.395], np.float32)


def prep_yolov12n(bgr):
    img, geo = letterbox(bgr, 640, 114, centre=True, round_nearest=True)
    return to_nchw(img[:, :, ::-1]) / np.float32(255.0), geo


def prep_yolox(bgr):
    img, geo = letterbox(bgr, 416, 114, centre=False, round_nearest=False)
    return to_nchw(img), geo


def prep_stretch_bgr_255(size):
    def prep(bgr):
        img, geo = stretch(bgr, size, size)
        return to_nchw(img) / np.float32(255.0), geo
    return prep


def prep_stretch_rgb_255(size):
    def prep(bgr):
        img, geo = stretch(bgr, size, size)
        return to_nchw(img[:, :, ::-1]) / np.float32(255.0), geo
    return prep


def prep_nanodet(size):
    def prep(bgr):
        img, geo = letterbox(bgr, size, 0, centre=True, round_nearest=True)
        x = (img.astype(np.float32) - IMAGENET_BGR_MEAN) / IMAGENET_BGR_STD
        return np.ascontiguousarray(x.transpose(2, 0, 1)[None]), geo
    return prep


def prep_picodet(bgr):
    img, geo = stretch(bgr, 320, 320)
    rgb = img[:, :, ::-1].astype(np.float32)
    x = (rgb - IMAGENET_BGR_MEAN[::-1]) / IMAGENET_BGR_STD[::-1]
    return np.ascontiguousarray(x.transpose(2, 0, 1)[None]), geo


# name: (file, preprocess, decode, score threshold, NMS IoU)
MODELS = {
    "yolov12n": ("yolov12n/yolov12n.onnx", prep_yolov12n, decode_ultralytics, 0.25, 0.7),
    "yolox-nano": ("yolox-nano/yolox_nano.onnx", prep_yolox, decode_yolox, 0.3, 0.45),
    "fastestdet": ("fastestdet/FastestDet.onnx", prep_stretch_bgr_255(352), decode_fastestdet, 0.65, 0.45),
    "yolo-fastest-1.1": ("yolo-fastest/yolo-fastest-1.1.onnx", prep_stretch_rgb_255(320), decode_darknet, 0.25, 0.45),
    "yolo-fastest-1.1-xl": ("yolo-fastest/yolo-fastest-1.1-xl.onnx", prep_stretch_rgb_255(320), decode_darknet, 0.25, 0.45),
    "yolo-fastestv2": ("yolo-fastestv2/model.onnx", prep_stretch_bgr_255(352), decode_yolo_fastestv2, 0.3, 0.4),
    "nanodet-m": ("nanodet-m/nanodet_m.onnx", prep_nanodet(416),
                  lambda o, t: decode_gfl(o, t, 416, (8, 16, 32)), 0.35, 0.6),
    "nanodet-m-320": ("nanodet-m/nanodet.onnx", prep_nanodet(320),
                      lambda o, t: decode_gfl(o, t, 320, (8, 16, 32)), 0.35, 0.6),
    "picodet-s": ("picodet-s/picodet_s_320_coco.onnx", prep_picodet,
                  lambda o, t: decode_gfl(o, t, 320, (8, 16, 32, 64)), 0.5, 0.6),
}


def iou_one_to_many(b, boxes):
    x0 = np.maximum(b[0], boxes[:, 0])
    y0 = np.maximum(b[1], boxes[:, 1])
    x1 = np.minimum(b[2], boxes[:, 2])
    y1 = np.minimum(b[3], boxes[:, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    area = lambda q: np.clip(q[..., 2] - q[..., 0], 0, None) * np.clip(q[..., 3] - q[..., 1], 0, None)
    union = area(b) + area(boxes) - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1), 0)


def nms(boxes, scores, classes, iou_thr, max_det=300):
    order = np.argsort(-scores, kind="stable")
    kept = []
    for i in order:
        if len(kept) >= max_det:
            break
        same = [k for k in kept if classes[k] == classes[i]]
        if same and (iou_one_to_many(boxes[i], boxes[same]) > iou_thr).any():
            continue
        kept.append(i)
    return kept


def detect(session, name, bgr):
    _, prep, decode, thr, iou_thr = MODELS[name]
    x, (left, top, rw, rh) = prep(bgr)
    out = session.run(None, {session.get_inputs()[0].name: x.astype(np.float32)})
    boxes, scores, classes = decode(out, thr)
    h, w = bgr.shape[:2]
    dets = []
    for i in nms(boxes, scores, classes, iou_thr):
        x0, y0, x1, y1 = (float(v) for v in boxes[i])
        x0, x1 = [min(max((v - left) * w / rw, 0.0), w) for v in (x0, x1)]
        y0, y1 = [min(max((v - top) * h / rh, 0.0), h) for v in (y0, y1)]
        if x1 > x0 and y1 > y0:
            dets.append({"class_index": int(classes[i]), "score": round(float(scores[i]), 6),
                         "bbox": [round(v, 3) for v in (x0, y0, x1, y1)]})
    return dets


def images(shared):
    coco = sorted(glob.glob(os.path.join(shared, "data/coco/val2017/*.jpg")))
    tum = sorted(glob.glob(os.path.join(shared, "data/rgbd/tum_fr1_desk/rgb/*.png")))
    return [(p, os.path.relpath(p, shared)) for p in coco + tum]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("models", nargs="*", default=list(MODELS))
    ap.add_argument("--shared", default=os.path.join(ROOT, "../shared"))
    ap.add_argument("--models-dir", action="append", default=None,
                    help="where model files are looked for (default: models/ then SHARED/models)")
    ap.add_argument("--out", default=OUT_DIR)
    args = ap.parse_args()
    dirs = args.models_dir or [os.path.join(ROOT, "models"), os.path.join(args.shared, "models")]
    ort.set_default_logger_severity(3)
    os.makedirs(args.out, exist_ok=True)
    for name in args.models:
        rel = MODELS[name][0]
        path = next((os.path.join(d, rel) for d in dirs if os.path.isfile(os.path.join(d, rel))), None)
        if path is None:
            print(f"skip {name}: {rel} not found in {dirs}", file=sys.stderr)
            continue
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = 1
        session = ort.InferenceSession(path, opts, providers=["CPUExecutionProvider"])
        results = []
        for img_path, rel_img in images(args.shared):
            bgr = cv2.imread(img_path, cv2.IMREAD_COLOR)
            results.append({"file": rel_img, "width": bgr.shape[1], "height": bgr.shape[0],
                            "detections": detect(session, name, bgr)})
        thr, iou = MODELS[name][3], MODELS[name][4]
        doc = {"model": name, "file": rel, "score_threshold": thr, "nms_iou": iou,
               "generator": "reference/onnx_detect.py", "onnxruntime": ort.__version__,
               "opencv": cv2.__version__, "images": results}
        out = os.path.join(args.out, f"{name}.json")
        with open(out, "w") as f:
            json.dump(doc, f, separators=(",", ":"))
            f.write("\n")
        n = sum(len(r["detections"]) for r in results)
        print(f"{name}: {n} detections on {len(results)} images -> {os.path.relpath(out, ROOT)}")


if __name__ == "__main__":
    main()
