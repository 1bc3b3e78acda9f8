#!/usr/bin/env python3
"""Reference for semcell's segmentation: DeepLabV3 MobileNetV2 (VOC) with onnxruntime,
numpy and OpenCV, written from the model's README, not from the Rust code.

Two-stage, on boxes from two kinds of source (each object records its "source"):
- "gt": the COCO ground-truth boxes of classes VOC knows (so segmentation is tested apart
  from detection), largest first;
- "yolov12n", "yolox-nano" (DETECTORS): the boxes of the committed detector goldens
  (crates/perception/tests/golden/detect/<model>.json, written by reference/onnx_detect.py
  with onnxruntime, not by semcell), on the 30 COCO images and the 9 TUM fr1/desk frames
  they cover: detections of classes VOC knows with score >= MIN_DETECTION_SCORE, highest
  score first. A detection's class index names the COCO category of that rank by id in the
  COCO annotation file (COCO's own 80-class order).
Both: sides >= MIN_SIDE pixels, at most PER_IMAGE boxes per image and source, COCO names
mapped to VOC by COCO_TO_VOC.

Per box: crop the box grown by a margin (clamped, whole pixels), cv2.resize to 257x257
(INTER_LINEAR), x / 127.5 - 1, run, cv2.resize the 21 logits back to the crop size
(INTER_LINEAR), argmax == the class, keep pixels whose centre lies in the box, paste into
the full image. Also the probability rule: the class's softmax per cell, cv2.resize to the
crop, >= MIN_PROBABILITY. Raw: the whole image resized to 257x257, logits resized back to
the image, argmax per pixel.

It runs the original opset-9 file (onnxruntime accepts its Upsample); semcell runs the
opset-11 copy with the same weights.

JPEG decoders differ by a few levels (libjpeg-turbo in OpenCV, zune-jpeg in semcell),
enough to move about 1 % of a mask's border pixels. The test is about segmentation, so
with --decoded DIR the images are read from PNGs of semcell's own decoding (DIR/<path
with "/" replaced by "__">.png; the TUM frames are PNGs already, read the same way); the
golden records a checksum of the RGB bytes of every image it read (see pixel_checksum)
so the Rust test can check it starts from the same pixels.

--max-images N keeps the first N COCO images (by id) for every source and --max-frames M
the first M TUM frames (by time) for the detector sources (the live test runs a subset).

Usage (the Rust test writes the PNGs and runs this; see
crates/perception/tests/segment_deeplab.rs, `regenerate_golden`):
  python3 reference/onnx_segment.py --shared ../shared --decoded /tmp/decoded \
      --out crates/perception/tests/golden/segment/deeplab.json
"""
import argparse
import json
import math
import os

import cv2
import numpy as np
import onnxruntime as ort
from pycocotools import mask as mask_utils

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DETECT_GOLDENS = os.path.join(ROOT, "crates/perception/tests/golden/detect")
# Detectors whose reference boxes are segmented: the default detector and YOLOX-nano.
DETECTORS = ["yolov12n", "yolox-nano"]
# YOLOX-nano's default score threshold (yolov12n's is 0.25): boxes both models report
# with their default settings.
MIN_DETECTION_SCORE = 0.3
MODEL = "models/deeplabv3-mnv2-voc/deeplab_v3_1_default_1.onnx"
COCO = "data/coco/instances_val2017_indoor_a.json"
RAW_IMAGES = [
    "data/images/000000000139.jpg",
    "data/images/000000001503.jpg",
    "data/images/000000002431.jpg",
    "data/rgbd/tum_fr1_desk/rgb/1305031453.359684.png",
]
# COCO names whose VOC name differs; the rest are spelled alike (ignoring spaces).
COCO_TO_VOC = {
    "airplane": "aeroplane",
    "couch": "sofa",
    "dining table": "diningtable",
    "motorcycle": "motorbike",
    "potted plant": "pottedplant",
    "tv": "tv",
}
SIZE = 257
MARGIN = 0.1
# Threshold of the probability rule, also written into the golden.
MIN_PROBABILITY = 0.7
MIN_SIDE = 40.0
PER_IMAGE = 4


def rle_json(mask):
    rle = mask_utils.encode(np.asfortranarray(mask.astype(np.uint8)))
    return {"size": [int(v) for v in rle["size"]], "counts": rle["counts"].decode("ascii")}


class DeepLab:
    def __init__(self, path):
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = 1
        self.sess = ort.InferenceSession(path, opts, providers=["CPUExecutionProvider"])
        self.input = self.sess.get_inputs()[0].name

    def logits(self, rgb):
        """Logits (SIZE, SIZE, 21) of an RGB uint8 image of any size."""
        x = cv2.resize(rgb, (SIZE, SIZE), interpolation=cv2.INTER_LINEAR)
        x = x.astype(np.float32) / np.float32(127.5) - np.float32(1.0)
        return self.sess.run(None, {self.input: x[None]})[0][0]


def window(box, width, height):
    """Whole-pixel crop of the box grown by MARGIN of its size, clamped."""
    x0, y0, x1, y1 = box
    mx, my = (x1 - x0) * MARGIN, (y1 - y0) * MARGIN
    gx0, gy0 = min(max(x0 - mx, 0.0), width), min(max(y0 - my, 0.0), height)
    gx1, gy1 = min(max(x1 + mx, 0.0), width), min(max(y1 + my, 0.0), height)
    wx0, wy0 = int(math.floor(gx0)), int(math.floor(gy0))
    wx1, wy1 = min(int(math.ceil(gx1)), width), min(int(math.ceil(gy1)), height)
    return wx0, wy0, wx1 - wx0, wy1 - wy0


def two_stage(net, rgb, box, voc_class, min_probability=None):
    """The box's mask by argmax == class, or (min_probability given) by the class's
    per-cell softmax probability, resized to the crop, >= min_probability."""
    h, w = rgb.shape[:2]
    wx, wy, ww, wh = window(box, w, h)
    logits = net.logits(rgb[wy:wy + wh, wx:wx + ww])
    if min_probability is None:
        back = cv2.resize(logits, (ww, wh), interpolation=cv2.INTER_LINEAR)
        crop_mask = np.argmax(back, axis=-1) == voc_class
    else:
        e = np.exp(logits - logits.max(axis=-1, keepdims=True))
        p = np.ascontiguousarray(e[..., voc_class] / e.sum(axis=-1))
        crop_mask = cv2.resize(p, (ww, wh), interpolation=cv2.INTER_LINEAR) >= min_probability
    full = np.zeros((h, w), bool)
    full[wy:wy + wh, wx:wx + ww] = crop_mask
    # Pixel centres inside the box (the margin is context only).
    xs = np.arange(w) + 0.5
    ys = np.arange(h) + 0.5
    inside = ((ys >= box[1]) & (ys < box[3]))[:, None] & ((xs >= box[0]) & (xs < box[2]))[None]
    return full & inside, (wx, wy, ww, wh)


def raw(net, rgb):
    h, w = rgb.shape[:2]
    back = cv2.resize(net.logits(rgb), (w, h), interpolation=cv2.INTER_LINEAR)
    return np.argmax(back, axis=-1)


def read_rgb(path):
    bgr = cv2.imread(path, cv2.IMREAD_COLOR)
    if bgr is None:
        raise SystemExit(f"cannot read {path}")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def pixel_checksum(rgb):
    """sum over i of (i + 1) * byte_i, mod 2^64, over the row-major RGB bytes: cheap, and
    any change of a pixel changes it (the Rust test computes the same)."""
    b = np.ascontiguousarray(rgb).reshape(-1).astype(np.uint64)
    return f"{int(np.sum(np.arange(1, b.size + 1, dtype=np.uint64) * b, dtype=np.uint64)):016x}"


class Images:
    """Reads shared images, from semcell's decoded PNGs when a folder is given."""

    def __init__(self, shared, decoded):
        self.shared, self.decoded, self.hashes = shared, decoded, {}

    def read(self, rel):
        if self.decoded:
            rgb = read_rgb(os.path.join(self.decoded, rel.replace("/", "__") + ".png"))
        else:
            rgb = read_rgb(os.path.join(self.shared, rel))
        self.hashes[rel] = pixel_checksum(rgb)
        return rgb


def voc_class(name, voc):
    """The VOC index of a COCO class name, or None when VOC does not know it."""
    voc_name = COCO_TO_VOC.get(name, name.replace(" ", ""))
    return voc.index(voc_name) if voc_name in voc else None


def large_enough(width, height):
    return width >= MIN_SIDE and height >= MIN_SIDE


def gt_boxes(coco, voc, images):
    """(image, [(box, label, voc class, extra fields)]) of the COCO ground truth."""
    names = {c["id"]: c["name"] for c in coco["categories"]}
    by_image = {}
    for a in coco["annotations"]:
        name = names[a["category_id"]]
        cls = voc_class(name, voc)
        x, y, bw, bh = a["bbox"]
        box = [round(x, 2), round(y, 2), round(x + bw, 2), round(y + bh, 2)]
        if cls is not None and not a["iscrowd"] and large_enough(bw, bh):
            by_image.setdefault(a["image_id"], []).append((a, box, name, cls))
    for info in images:
        anns = sorted(by_image.get(info["id"], []), key=lambda t: (-t[0]["area"], t[0]["id"]))
        rel = "data/coco/val2017/" + info["file_name"]
        yield rel, [(box, name, cls, {"annotation_id": a["id"]}) for a, box, name, cls in anns]


def detector_boxes(model, coco, voc, coco_files, max_frames):
    """(image, [(box, label, voc class, extra fields)]) of a detector golden: its COCO
    images in coco_files and its first max_frames TUM frames."""
    golden = json.load(open(os.path.join(DETECT_GOLDENS, model + ".json")))
    # Class index i is the i-th COCO category by id (the 80-class order).
    names = [c["name"] for c in sorted(coco["categories"], key=lambda c: c["id"])]
    frames = sorted(i["file"] for i in golden["images"] if i["file"].startswith("data/rgbd/"))
    keep = coco_files | set(frames[:max_frames])
    for image in golden["images"]:
        if image["file"] not in keep:
            continue
        found = []
        for i, d in enumerate(image["detections"]):
            name = names[d["class_index"]]
            cls = voc_class(name, voc)
            x0, y0, x1, y1 = d["bbox"]
            if cls is not None and d["score"] >= MIN_DETECTION_SCORE and large_enough(x1 - x0, y1 - y0):
                found.append((d["bbox"], name, cls, {"detection": i, "score": d["score"]}))
        # Highest score first, ties in the golden's order (sorted() is stable).
        yield image["file"], sorted(found, key=lambda t: -t[3]["score"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shared", default=os.path.join(ROOT, "../shared"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--decoded", help="folder of PNGs of semcell's decoding of the images")
    ap.add_argument("--max-images", type=int, default=30, help="COCO images per source")
    ap.add_argument("--max-frames", type=int, default=9, help="TUM frames per detector")
    args = ap.parse_args()
    images_in = Images(args.shared, args.decoded)

    voc = open(os.path.join(args.shared, "models/deeplabv3-mnv2-voc/voc_labels.txt")).read().split()
    net = DeepLab(os.path.join(args.shared, MODEL))
    coco = json.load(open(os.path.join(args.shared, COCO)))
    coco_images = sorted(coco["images"], key=lambda i: i["id"])[: args.max_images]
    coco_files = {"data/coco/val2017/" + i["file_name"] for i in coco_images}
    sources = [("gt", gt_boxes(coco, voc, coco_images))]
    sources += [(m, detector_boxes(m, coco, voc, coco_files, args.max_frames)) for m in DETECTORS]

    objects = []
    for source, per_image in sources:
        for rel, boxes in per_image:
            if not boxes:
                continue
            rgb = images_in.read(rel)
            for box, name, cls, extra in boxes[:PER_IMAGE]:
                mask, win = two_stage(net, rgb, box, cls)
                mask_p, _ = two_stage(net, rgb, box, cls, MIN_PROBABILITY)
                objects.append({
                    "source": source,
                    "image": rel,
                    **extra,
                    "label": name,
                    "voc_class": cls,
                    "bbox": box,
                    "window": list(win),
                    "area": int(mask.sum()),
                    "mask": rle_json(mask),
                    "mask_probability": rle_json(mask_p),
                })

    raws = []
    for rel in RAW_IMAGES:
        labels = raw(net, images_in.read(rel))
        classes = {}
        for c in np.unique(labels):
            if c != 0:
                classes[str(int(c))] = rle_json(labels == c)
        raws.append({"image": rel, "classes": classes})

    out = {
        "generator": "reference/onnx_segment.py",
        "model": MODEL,
        "onnxruntime": ort.__version__,
        "opencv": cv2.__version__,
        "decoded_by": "semcell" if args.decoded else "opencv",
        "image_checksums": images_in.hashes,
        "detectors": DETECTORS,
        "min_detection_score": MIN_DETECTION_SCORE,
        "min_side": MIN_SIDE,
        "per_image": PER_IMAGE,
        "margin_frac": MARGIN,
        "min_probability": MIN_PROBABILITY,
        "objects": objects,
        "raw": raws,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    # Written beside the target, then renamed: never a half-written golden.
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")
    os.replace(tmp, args.out)
    counts = {}
    for o in objects:
        counts[o["source"]] = counts.get(o["source"], 0) + 1
    print(f"objects per source {counts}, {len(raws)} raw images -> {args.out}")


if __name__ == "__main__":
    main()
