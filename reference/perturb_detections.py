#!/usr/bin/env python3
"""Seeded, realistic detections made by perturbing COCO ground truth.

Stands in for detector outputs (and adds deliberately awkward cases) so COCO evaluation
can be checked against pycocotools. Each "model" is a perturbation profile:

  good, medium, poor   box jitter proportional to object size, misses, duplicate
                       detections, false positives, class confusions, score noise that
                       correlates with localisation quality, scores rounded like
                       detectors print them
  ties                 scores quantised to 0.1: many exact ties (stable-sort order)
  crowd                extra detections on crowd regions and tiny/huge boxes
  dense                on every fourth image 130 extra false positives, mostly of one
                       class: more than 100 per image and category (maxDets)
  exact                integer boxes whose IoU with the truth lands exactly on 0.5,
                       0.75, ... (threshold comparisons)

With --masks the detections carry compressed-RLE masks: the ground-truth mask shifted,
dilated or eroded, and the result file has no boxes (pycocotools derives them).

Usage:
  python3 reference/perturb_detections.py --gt GT.json --profile medium --seed 3 \
      [--masks] --out results.json
"""
import argparse
import json

import numpy as np
from pycocotools import mask as mask_utils
from pycocotools.coco import COCO

PROFILES = {
    #           jitter  miss  dup   fp/img  confuse  score_sd
    "good":    (0.03,   0.05, 0.03, 0.5,    0.02,    0.05),
    "medium":  (0.08,   0.15, 0.08, 2.0,    0.06,    0.12),
    "poor":    (0.20,   0.35, 0.15, 5.0,    0.15,    0.25),
    "ties":    (0.08,   0.15, 0.10, 2.0,    0.05,    0.15),
    "crowd":   (0.06,   0.10, 0.05, 1.0,    0.03,    0.10),
    "dense":   (0.10,   0.10, 0.05, 5.0,    0.05,    0.20),
    "exact":   (0.0,    0.10, 0.0,  0.5,    0.0,     0.10),
}


def jitter_box(rng, b, s, w_img, h_img):
    x, y, w, h = b
    dx, dy = rng.normal(0, s * max(w, 1)), rng.normal(0, s * max(h, 1))
    sw, sh = np.exp(rng.normal(0, s)), np.exp(rng.normal(0, s))
    nw, nh = max(w * sw, 1.0), max(h * sh, 1.0)
    nx = float(np.clip(x + dx + (w - nw) / 2, 0, w_img - 1))
    ny = float(np.clip(y + dy + (h - nh) / 2, 0, h_img - 1))
    return [nx, ny, float(min(nw, w_img - nx)), float(min(nh, h_img - ny))]


def box_iou(a, b):
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    i = ix * iy
    u = a[2] * a[3] + b[2] * b[3] - i
    return i / u if u > 0 else 0.0


def exact_iou_pair(rng, b):
    """(truth, detection): integer boxes whose IoU is exactly a threshold.

    Same height, the detection shifted right by d: IoU = (w - d) / (w + d), which is t
    for d = w (1 - t) / (1 + t) = w / den; w is made a multiple of den.
    """
    x, y, w, h = [int(round(v)) for v in b]
    h = max(h, 4)
    den = int(rng.choice([3, 7, 4, 9, 19]))  # IoU 0.5, 0.75, 0.6, 0.8, 0.9
    w = max(den, (max(w, 4) // den) * den)
    d = w // den
    truth = [float(x), float(y), float(w), float(h)]
    return truth, [float(x + d), float(y), float(w), float(h)]


def shifted_mask(rng, m, s):
    h, w = m.shape
    dy, dx = [int(round(v)) for v in rng.normal(0, s * 20, 2)]
    out = np.zeros_like(m)
    ys, xs = np.nonzero(m)
    ys, xs = ys + dy, xs + dx
    keep = (ys >= 0) & (ys < h) & (xs >= 0) & (xs < w)
    out[ys[keep], xs[keep]] = 1
    k = int(rng.integers(-2, 3))
    for _ in range(abs(k)):  # dilate (k > 0) or erode (k < 0) by one pixel, 4-neighbourhood
        p = np.pad(out, 1)
        nb = [p[1:-1, 1:-1], p[:-2, 1:-1], p[2:, 1:-1], p[1:-1, :-2], p[1:-1, 2:]]
        out = (np.maximum.reduce(nb) if k > 0 else np.minimum.reduce(nb)).astype(np.uint8)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gt", required=True)
    ap.add_argument("--profile", choices=sorted(PROFILES), required=True)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--masks", action="store_true")
    ap.add_argument("--out", required=True)
    ap.add_argument("--gt-out", help="profile exact: the ground truth with the integer boxes")
    a = ap.parse_args()
    if a.profile == "exact" and (a.masks or not a.gt_out):
        ap.error("profile exact needs --gt-out and works on boxes only")
    jit, miss, dup, fp_rate, confuse, score_sd = PROFILES[a.profile]
    rng = np.random.default_rng(a.seed)
    coco = COCO(a.gt)
    cat_ids = sorted(coco.getCatIds())
    present = sorted({ann["category_id"] for ann in coco.dataset["annotations"]})
    out = []
    exact_boxes = {}
    if a.profile == "exact":
        for ann in coco.dataset["annotations"]:
            if not ann["iscrowd"]:
                ann["bbox"], exact_boxes[ann["id"]] = exact_iou_pair(rng, ann["bbox"])
            ann.pop("segmentation", None)
        with open(a.gt_out, "w") as f:
            json.dump({k: v for k, v in coco.dataset.items() if k != "licenses"}, f,
                      separators=(",", ":"))

    def emit(img, cat, box, score, mask=None):
        if a.profile == "ties":
            score = round(score, 1)
        det = {"image_id": img["id"], "category_id": int(cat), "score": round(float(score), 4)}
        if mask is not None:
            rle = mask_utils.encode(np.asfortranarray(mask.astype(np.uint8)))
            det["segmentation"] = {"size": rle["size"], "counts": rle["counts"].decode("ascii")}
        else:
            det["bbox"] = [round(v, 2) for v in box]
        out.append(det)

    for n_img, img_id in enumerate(sorted(coco.getImgIds())):
        img = coco.imgs[img_id]
        W, H = img["width"], img["height"]
        for ann in coco.loadAnns(coco.getAnnIds(imgIds=[img_id])):
            crowd = ann["iscrowd"]
            if rng.random() < miss and not (crowd and a.profile == "crowd"):
                continue
            cat = ann["category_id"]
            if rng.random() < confuse:
                cat = int(rng.choice(present))
            for copy in range(1 + int(rng.random() < dup)):
                if ann["id"] in exact_boxes:
                    box = exact_boxes[ann["id"]]
                else:
                    box = jitter_box(rng, ann["bbox"], jit * (1 + copy), W, H)
                q = box_iou(box, ann["bbox"])
                score = float(np.clip(0.35 + 0.6 * q + rng.normal(0, score_sd), 0.01, 0.999))
                mask = None
                if a.masks:
                    mask = shifted_mask(rng, coco.annToMask(ann), jit * (1 + copy))
                emit(img, cat, box, score * (0.7 if copy else 1.0), mask)
        n_fp = rng.poisson(fp_rate)
        if a.profile == "crowd":
            n_fp += 2
        crowded = a.profile == "dense" and n_img % 4 == 0
        if crowded:
            n_fp += 130
        for _ in range(n_fp):
            w = float(np.exp(rng.uniform(np.log(4), np.log(W * 0.8))))
            h = float(np.exp(rng.uniform(np.log(4), np.log(H * 0.8))))
            if a.profile == "crowd" and rng.random() < 0.3:
                w, h = rng.choice([1.5, 2.0, 600.0]), rng.choice([1.5, 2.0, 450.0])
            box = [float(rng.uniform(0, W - min(w, W - 1))), float(rng.uniform(0, H - min(h, H - 1))), w, h]
            box = [box[0], box[1], min(box[2], W - box[0]), min(box[3], H - box[1])]
            cat = int(rng.choice(present if rng.random() < 0.7 else cat_ids))
            if crowded and rng.random() < 0.85:
                cat = present[0]
            mask = None
            if a.masks:
                mask = np.zeros((H, W), np.uint8)
                x0, y0 = int(box[0]), int(box[1])
                mask[y0:y0 + max(int(box[3]), 1), x0:x0 + max(int(box[2]), 1)] = 1
            emit(img, cat, box, float(np.clip(rng.beta(2, 5), 0.01, 0.99)), mask)
    order = rng.permutation(len(out))  # detectors write in no particular order
    out = [out[i] for i in order]
    with open(a.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
