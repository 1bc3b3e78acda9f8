#!/usr/bin/env python3
"""Golden masks for semcell_io::labels::raster: random polygons, rectangles and circles
drawn by Pillow 9.5's ImageDraw exactly as labelme's shape_to_mask draws them
(polygon(xy, outline=1, fill=1), rectangle(xy, outline=1, fill=1), and for a circle
from centre c to point p, ellipse([cx - d, cy - d, cx + d, cy + d], outline=1, fill=1)
with d = sqrt((cx - px) ** 2 + (cy - py) ** 2)).

labelme's shipped VOC exports (shared/data/labelling/labelme) equal Pillow 9.5's output
and differ from Pillow 13's by a pixel, so the golden file is made with 9.5:

    pip install --no-deps --target /tmp/pil95 pillow==9.5.0
    PYTHONPATH=/tmp/pil95 python3 reference/pillow_polygons.py > crates/io/tests/data/pillow_polygons.json

Each case: width, height, shape ("polygon" | "rectangle" | "circle"), points, and the mask as
rows of '0'/'1'.
"""
import json
import math
import random

import PIL
from PIL import Image, ImageDraw

assert PIL.__version__ == "9.5.0", f"needs Pillow 9.5.0, got {PIL.__version__}"

rng = random.Random(20261217)
cases = []
for i in range(400):
    w, h = rng.randint(3, 40), rng.randint(3, 40)
    kind = "circle" if i >= 300 else "rectangle" if i % 5 == 4 else "polygon"
    if kind == "circle":
        c = [rng.uniform(-2, w + 2), rng.uniform(-2, h + 2)]
        if i % 2:
            c = [float(round(c[0])), float(round(c[1]))]
        r = rng.uniform(0, max(w, h) / 2)
        t = rng.uniform(0, 2 * math.pi)
        points = [c, [c[0] + r * math.cos(t), c[1] + r * math.sin(t)]]
    elif kind == "rectangle":
        x = sorted(rng.uniform(-3, w + 3) for _ in range(2))
        y = sorted(rng.uniform(-3, h + 3) for _ in range(2))
        points = [[x[0], y[0]], [x[1], y[1]]]
    else:
        n = rng.randint(3, 12)
        # Some on whole pixels (corners, horizontal edges), some anywhere, some outside.
        if i % 3 == 0:
            points = [[float(rng.randint(-2, w + 2)), float(rng.randint(-2, h + 2))] for _ in range(n)]
        else:
            points = [[rng.uniform(-2, w + 2), rng.uniform(-2, h + 2)] for _ in range(n)]
    im = Image.new("L", (w, h))
    draw = ImageDraw.Draw(im)
    xy = [tuple(p) for p in points]
    if kind == "circle":
        (cx, cy), (px, py) = xy
        d = math.sqrt((cx - px) ** 2 + (cy - py) ** 2)
        draw.ellipse([cx - d, cy - d, cx + d, cy + d], outline=1, fill=1)
    elif kind == "rectangle":
        draw.rectangle(xy, outline=1, fill=1)
    else:
        draw.polygon(xy, outline=1, fill=1)
    px = im.load()
    rows = ["".join("1" if px[x, y] else "0" for x in range(w)) for y in range(h)]
    cases.append({"width": w, "height": h, "shape": kind, "points": points, "mask": rows})
print(json.dumps({"pillow": PIL.__version__, "cases": cases}))
