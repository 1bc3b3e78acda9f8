#!/usr/bin/env python3
"""Reference for semcell's segmentation: DeepLabV3 MobileNetV2 (VOC) with onnxruntime,
numpy and OpenCV, written from the model's README, not from the Rust code.

Two-stage: for each COCO ground-truth box of a class VOC knows (so the test isolates
segmentation from detection), crop the box grown by a margin (clamped, whole pixels),
cv2.resize to 257x257 (INTER_LINEAR), x / 127.5 - 1, run, cv2.resize the 21 logits back
to the crop size (INTER_LINEAR), argmax == the class, keep pixels whose centre lies in the
box, paste into the full image. Also the probability rule: the class's softmax per cell,
cv2.resize to the crop, >= MIN_PROBABILITY. Raw: the whole image resized to 257x257, logits resized
back to the image, argmax per pixel.

It runs the original opset-9 file (onnxruntime accepts its Upsample); semcell runs the
opset-11 copy with the same weights.

JPEG decoders differ by a few levels (libjpeg-turbo in OpenCV, zune-jpeg in semcell),
enough to move about 1 % of a mask's border pixels. The test is about segmentation, so
with --decoded DIR the images are read from PNGs of semcell's own decoding (DIR/<path
with "/" replaced by "__">.png); the golden records a checksum of each image's RGB
bytes (see pixel_checksum) so the Rust test can check it starts from the same pixels.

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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shared", default=os.path.join(os.path.dirname(__file__), "../../shared"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--decoded", help="folder of PNGs of semcell's decoding of the images")
    ap.add_argument("--max-images", type=int, default=30)
    args = ap.parse_args()
    images_in = Images(args.shared, args.decoded)

    voc = open(os.path.join(args.shared, "models/deeplabv3-mnv2-voc/voc_labels.txt")).read().split()
    net = DeepLab(os.path.join(args.shared, MODEL))
    coco = json.load(open(os.path.join(args.shared, COCO)))
    names = {c["id"]: c["name"] for c in coco["categories"]}
    by_image = {}
    for a in coco["annotations"]:
        name = names[a["category_id"]]
        voc_name = COCO_TO_VOC.get(name, name.replace(" ", ""))
        x, y, bw, bh = a["bbox"]
        if voc_name in voc and not a["iscrowd"] and bw >= MIN_SIDE and bh >= MIN_SIDE:
            by_image.setdefault(a["image_id"], []).append((a, name, voc.index(voc_name)))

    objects = []
    images = sorted(coco["images"], key=lambda i: i["id"])[: args.max_images]
    for info in images:
        anns = sorted(by_image.get(info["id"], []), key=lambda t: (-t[0]["area"], t[0]["id"]))
        if not anns:
            continue
        rel = os.path.join("data/coco/val2017", info["file_name"])
        rgb = images_in.read(rel)
        for a, name, cls in anns[:PER_IMAGE]:
            x, y, bw, bh = a["bbox"]
            box = [round(x, 2), round(y, 2), round(x + bw, 2), round(y + bh, 2)]
            mask, win = two_stage(net, rgb, box, cls)
            mask_p, _ = two_stage(net, rgb, box, cls, MIN_PROBABILITY)
            objects.append({
                "image": rel,
                "annotation_id": a["id"],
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
        "margin_frac": MARGIN,
        "min_probability": MIN_PROBABILITY,
        "objects": objects,
        "raw": raws,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")
    print(f"{len(objects)} objects, {len(raws)} raw images -> {args.out}")


if __name__ == "__main__":
    main()
