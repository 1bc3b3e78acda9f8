#!/usr/bin/env python3
"""OpenCV as the reference for image decoding and bilinear resizing.

Used live by crates/perception/tests/detect_preprocess.rs (and by hand) to check that
semcell's preprocessing gives the same bytes as the Python references, which read
images with cv2.imread and resize them with cv2.resize(INTER_LINEAR).

  opencv_image.py decode IMAGE OUT.rgb [IMAGE OUT.rgb ...]   # "width height" per image
  opencv_image.py resize IN.rgb W H OUT_W OUT_H OUT.rgb

.rgb files are raw 8-bit RGB, row-major, no header.
"""
import sys

import cv2
import numpy as np


def main(argv):
    if len(argv) >= 3 and len(argv) % 2 == 1 and argv[0] == "decode":
        for src, dst in zip(argv[1::2], argv[2::2]):
            img = cv2.imread(src, cv2.IMREAD_COLOR)
            if img is None:
                sys.exit(f"cannot read {src}")
            rgb = np.ascontiguousarray(img[:, :, ::-1])
            rgb.tofile(dst)
            print(rgb.shape[1], rgb.shape[0])
    elif len(argv) == 7 and argv[0] == "resize":
        w, h, ow, oh = map(int, argv[2:6])
        rgb = np.fromfile(argv[1], dtype=np.uint8).reshape(h, w, 3)
        out = cv2.resize(rgb, (ow, oh), interpolation=cv2.INTER_LINEAR)
        np.ascontiguousarray(out).tofile(argv[6])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
