#!/usr/bin/env python3
"""pycocotools' COCOeval timed on a scaled-up copy of the shared COCO subset, the peer
of `semcell eval detections` (run the two side by side on the same files).

  python3 bench/pycocotools_peer.py make --gt ../shared/data/coco/instances_val2017_indoor_a.json \
      --copies 100 --out /tmp/cocobig            # gt.json (3000 images), dt.json, dt_masks.json
  python3 bench/pycocotools_peer.py time --gt /tmp/cocobig/gt.json --dt /tmp/cocobig/dt.json \
      --iou-type bbox --repeat 3
  time semcell eval detections --gt /tmp/cocobig/gt.json --pred /tmp/cocobig/dt.json > /dev/null

`time` reports the median of --repeat runs of loadRes + evaluate + accumulate + summarize
(after one warm-up run). semcell's run also evaluates the design's 19 extra IoU
thresholds and the confidence table, which pycocotools' run does not.
"""
import argparse
import contextlib
import io
import json
import os
import statistics
import subprocess
import sys
import time

from pycocotools.coco import COCO
from pycocotools.cocoeval import COCOeval


def make(a):
    d = json.load(open(a.gt))
    out = {"images": [], "annotations": [], "categories": d["categories"]}
    for r in range(a.copies):
        out["images"] += [dict(im, id=im["id"] * 1000 + r) for im in d["images"]]
        out["annotations"] += [dict(x, id=x["id"] * 1000 + r, image_id=x["image_id"] * 1000 + r)
                               for x in d["annotations"]]
    os.makedirs(a.out, exist_ok=True)
    gt = os.path.join(a.out, "gt.json")
    json.dump(out, open(gt, "w"))
    perturb = os.path.join(os.path.dirname(__file__), "..", "reference", "perturb_detections.py")
    for name, extra in (("dt.json", []), ("dt_masks.json", ["--masks"])):
        subprocess.run([sys.executable, perturb, "--gt", gt, "--profile", "medium", "--seed", "5",
                        "--out", os.path.join(a.out, name)] + extra, check=True,
                       stdout=subprocess.DEVNULL)
    print(f"{len(out['images'])} images, {len(out['annotations'])} annotations in {a.out}")


def once(a):
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(io.StringIO()):
        gt = COCO(a.gt)
        ev = COCOeval(gt, gt.loadRes(a.dt), a.iou_type)
        ev.evaluate()
        ev.accumulate()
        ev.summarize()
    return time.perf_counter() - t0, ev.stats[0]


def timed(a):
    once(a)  # warm-up
    runs = [once(a) for _ in range(a.repeat)]
    t = statistics.median(r[0] for r in runs)
    print(f"pycocotools {a.iou_type}: median {t:.2f} s over {a.repeat} runs, AP {runs[0][1]:.6f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["make", "time"])
    ap.add_argument("--gt", required=True)
    ap.add_argument("--dt")
    ap.add_argument("--iou-type", default="bbox", choices=["bbox", "segm"])
    ap.add_argument("--copies", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out")
    a = ap.parse_args()
    make(a) if a.mode == "make" else timed(a)


if __name__ == "__main__":
    main()
