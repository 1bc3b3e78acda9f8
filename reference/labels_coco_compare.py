#!/usr/bin/env python3
"""Compares two COCO instances files as pycocotools reads them (for `semcell dataset
convert --to coco` against labelme's own labelme2coco export).

Images are matched by file name, categories by name, annotations within an image in
order. For each pair: IoU of the masks pycocotools decodes (annToMask) and whether area
and bbox are equal. Prints a JSON summary: instances, unmatched, min_iou,
bbox_differ, max_area_difference.

    python3 reference/labels_coco_compare.py EXPECTED.json GOT.json
"""
import json
import sys

import numpy as np
from pycocotools.coco import COCO


def by_image(coco):
    cats = {c["id"]: c["name"] for c in coco.dataset["categories"]}
    out = {}
    for img in coco.dataset["images"]:
        anns = coco.loadAnns(coco.getAnnIds(imgIds=[img["id"]]))
        out[img["file_name"]] = [(cats[a["category_id"]], a) for a in anns]
    return out


def main():
    expected, got = COCO(sys.argv[1]), COCO(sys.argv[2])
    want, have = by_image(expected), by_image(got)
    instances = unmatched = bbox_differ = 0
    max_area_difference = 0.0
    min_iou = 1.0
    for name, anns in want.items():
        mine = have.get(name, [])
        unmatched += abs(len(anns) - len(mine))
        for (cat_a, a), (cat_b, b) in zip(anns, mine):
            instances += 1
            if cat_a != cat_b:
                unmatched += 1
                continue
            ma, mb = expected.annToMask(a).astype(bool), got.annToMask(b).astype(bool)
            union = np.logical_or(ma, mb).sum()
            iou = np.logical_and(ma, mb).sum() / union if union else 1.0
            min_iou = min(min_iou, float(iou))
            max_area_difference = max(max_area_difference, abs(a["area"] - b["area"]))
            if a["bbox"] != b["bbox"]:
                bbox_differ += 1
    unmatched += sum(len(v) for k, v in have.items() if k not in want)
    print(json.dumps({"instances": instances, "unmatched": unmatched, "min_iou": min_iou,
                      "bbox_differ": bbox_differ, "max_area_difference": max_area_difference}))


if __name__ == "__main__":
    main()
