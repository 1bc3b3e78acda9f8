#!/usr/bin/env python3
"""Reference PA / mPA / mIoU / fwIoU (Long et al., FCN's score.py conventions) in numpy,
and label-image fixtures made from real COCO masks.

Definitions (n_ij: pixels of ground-truth class i predicted as j, over all images;
t_i = sum_j n_ij; classes = labels occurring in the ground truth or the prediction):
  PA = sum n_ii / sum t_i;  mPA = nanmean(n_ii / t_i);
  mIoU = nanmean(n_ii / (t_i + sum_j n_ji - n_ii));  fwIoU = sum (t_i / sum t) * IoU_i
Ground-truth pixels with an ignore label are skipped; a prediction of an ignore label
counts in t_i and for no predicted class.

Usage:
  mask_metrics.py fixtures --coco GT.json --seed 1 --images 8 --out DIR   # DIR/gt, DIR/pred
  mask_metrics.py folders --gt DIR/gt --pred DIR/pred [--ignore 255] --out metrics.json
  mask_metrics.py coco --coco GT.json --dt results.json [--score 0.5] --out metrics.json
"""
import argparse
import json
import os

import numpy as np
from PIL import Image
from pycocotools import mask as mask_utils
from pycocotools.coco import COCO


def voc_palette():
    pal = np.zeros((256, 3), np.uint8)
    for i in range(256):
        c, r, g, b = i, 0, 0, 0
        for j in range(8):
            r |= ((c >> 0) & 1) << (7 - j)
            g |= ((c >> 1) & 1) << (7 - j)
            b |= ((c >> 2) & 1) << (7 - j)
            c >>= 3
        pal[i] = (r, g, b)
    return pal.flatten().tolist()


def read_labels(path):
    im = Image.open(path)
    if im.mode not in ("P", "L", "I;16", "I;16B", "I"):
        raise SystemExit(f"{path}: mode {im.mode} is not a label image")
    return np.array(im).astype(np.int64)  # palette images give their indices


def metrics(pairs, ignore):
    ignore = np.array(sorted(ignore), np.int64)
    gts, preds = [], []
    for g, p in pairs:
        assert g.shape == p.shape, (g.shape, p.shape)
        keep = ~np.isin(g, ignore)
        gts.append(g[keep])
        preds.append(p[keep])
    g, p = np.concatenate(gts), np.concatenate(preds)
    pred_valid = ~np.isin(p, ignore)
    classes = np.union1d(np.unique(g), np.unique(p[pred_valid]))
    t = np.array([np.count_nonzero(g == c) for c in classes], np.float64)
    pr = np.array([np.count_nonzero((p == c) & pred_valid) for c in classes], np.float64)
    nii = np.array([np.count_nonzero((g == c) & (p == c)) for c in classes], np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        acc = nii / t
        iu = nii / (t + pr - nii)
    freq = t / t.sum()
    return {
        "pa": float(nii.sum() / t.sum()),
        "mpa": float(np.nanmean(acc)),
        "miou": float(np.nanmean(iu)),
        "fwiou": float((freq[freq > 0] * iu[freq > 0]).sum()),
        "pixels": int(t.sum()),
        "images": len(pairs),
        "per_class": [{"label": int(c), "gt_pixels": int(t[i]), "pred_pixels": int(pr[i]),
                       "correct_pixels": int(nii[i]),
                       "pixel_accuracy": None if np.isnan(acc[i]) else float(acc[i]),
                       "iou": None if np.isnan(iu[i]) else float(iu[i])}
                      for i, c in enumerate(classes)],
    }


def gt_labels(coco, img, crowd_label):
    lab = np.zeros((img["height"], img["width"]), np.int64)
    anns = coco.loadAnns(coco.getAnnIds(imgIds=[img["id"]]))
    for a in [a for a in anns if not a["iscrowd"]] + [a for a in anns if a["iscrowd"]]:
        lab[coco.annToMask(a) > 0] = crowd_label if a["iscrowd"] else a["category_id"]
    return lab


def fixtures(a):
    rng = np.random.default_rng(a.seed)
    coco = COCO(a.coco)
    present = sorted({x["category_id"] for x in coco.dataset["annotations"]})
    os.makedirs(os.path.join(a.out, "gt"), exist_ok=True)
    os.makedirs(os.path.join(a.out, "pred"), exist_ok=True)
    ids = sorted(coco.getImgIds())
    for n, img_id in enumerate(rng.choice(ids, a.images, replace=False)):
        img = coco.imgs[int(img_id)]
        gt = gt_labels(coco, img, 255)
        pred = np.zeros_like(gt)
        for ann in coco.loadAnns(coco.getAnnIds(imgIds=[img["id"]])):
            if rng.random() < 0.15:
                continue  # missed object
            m = coco.annToMask(ann)
            dy, dx = rng.integers(-6, 7, 2)
            m = np.roll(np.roll(m, dy, 0), dx, 1)
            cat = ann["category_id"] if rng.random() > 0.1 else int(rng.choice(present))
            pred[m > 0] = cat
        h, w = gt.shape
        y0, x0 = rng.integers(0, h - 40), rng.integers(0, w - 40)
        pred[y0:y0 + 30, x0:x0 + 40] = 300 if n % 3 == 0 else 91  # classes absent from GT
        pred[rng.random(gt.shape) < 0.002] = 255  # predicted "ignore": misses
        name = f"{n:02d}_{img['id']}.png"
        g = Image.fromarray(gt.astype(np.uint8), mode="P")
        g.putpalette(voc_palette())
        g.save(os.path.join(a.out, "gt", name))
        if n % 3 == 0:  # 16-bit greyscale (labels above 255)
            Image.fromarray(pred.astype(np.uint16)).save(os.path.join(a.out, "pred", name))
        elif n % 3 == 1:  # 8-bit greyscale
            Image.fromarray(pred.astype(np.uint8), mode="L").save(os.path.join(a.out, "pred", name))
        else:  # palette
            p = Image.fromarray(pred.astype(np.uint8), mode="P")
            p.putpalette(voc_palette())
            p.save(os.path.join(a.out, "pred", name))


def coco_pairs(a):
    coco = COCO(a.coco)
    results = json.load(open(a.dt))
    imgs = {i: coco.imgs[i] for i in sorted(coco.getImgIds())}
    preds = {i: np.zeros((im["height"], im["width"]), np.int64) for i, im in imgs.items()}
    keep = sorted((n for n, r in enumerate(results) if r["score"] >= a.score),
                  key=lambda n: results[n]["score"])
    for n in keep:
        r = results[n]
        im = imgs[r["image_id"]]
        seg = r["segmentation"]
        rle = mask_utils.merge(mask_utils.frPyObjects(seg, im["height"], im["width"])) \
            if isinstance(seg, list) else seg
        preds[r["image_id"]][mask_utils.decode(rle) > 0] = r["category_id"]
    crowd = a.ignore[0] if a.ignore else 0
    return [(gt_labels(coco, im, crowd), preds[i]) for i, im in imgs.items()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["fixtures", "folders", "coco"])
    ap.add_argument("--coco")
    ap.add_argument("--dt")
    ap.add_argument("--gt")
    ap.add_argument("--pred")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--images", type=int, default=8)
    ap.add_argument("--score", type=float, default=0.5)
    ap.add_argument("--ignore", type=int, nargs="*", default=[255])
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.mode == "fixtures":
        fixtures(a)
        return
    if a.mode == "folders":
        names = sorted(f for f in os.listdir(a.gt) if f.lower().endswith(".png"))
        pairs = [(read_labels(os.path.join(a.gt, f)), read_labels(os.path.join(a.pred, f)))
                 for f in names]
    else:
        pairs = coco_pairs(a)
    out = metrics(pairs, a.ignore)
    out["ignore"] = a.ignore
    with open(a.out, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
