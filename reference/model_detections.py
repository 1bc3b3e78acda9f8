#!/usr/bin/env python3
"""Real detector outputs as COCO results: converts the onnxruntime reference detections
of crates/perception/tests/golden/detect/*.json (reference/onnx_detect.py, every model
in ../shared/models on the COCO subset) into COCO results files for the evaluation's
golden tests. Boxes [x0, y0, x1, y1] become [x, y, w, h]; class indices become the
ground truth's category ids through the model's label names (models/coco80.txt).

Usage:
  python3 reference/model_detections.py --gt GT.json --detections DETECT.json --out results.json
"""
import argparse
import json
import os
import re


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gt", required=True)
    ap.add_argument("--detections", required=True)
    ap.add_argument("--labels", default=os.path.join(os.path.dirname(__file__), "..", "models", "coco80.txt"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    gt = json.load(open(a.gt))
    by_name = {c["name"]: c["id"] for c in gt["categories"]}
    labels = [line.strip() for line in open(a.labels) if line.strip()]
    image_ids = {img["file_name"]: img["id"] for img in gt["images"]}
    det = json.load(open(a.detections))
    out = []
    for img in det["images"]:
        name = os.path.basename(img["file"])
        if name not in image_ids:
            continue  # not a COCO image (e.g. the TUM frames)
        for d in img["detections"]:
            x0, y0, x1, y1 = d["bbox"]
            out.append({"image_id": image_ids[name], "category_id": by_name[labels[d["class_index"]]],
                        "bbox": [x0, y0, x1 - x0, y1 - y0], "score": d["score"]})
    assert out, f"no COCO images in {a.detections}"
    with open(a.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
