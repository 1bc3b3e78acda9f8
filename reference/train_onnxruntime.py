#!/usr/bin/env python3
"""Runs an ONNX model exported by `semcell train detector` with Python onnxruntime (the
reference runtime, independent of semcell's Rust code and of tract/ort-the-crate), and
checks its graph with onnx's own checker.

  python3 reference/train_onnxruntime.py MODEL.onnx INPUT.f32 H W OUT.f32 [nchw|nhwc]

INPUT.f32 is the 1x3xHxW (nchw, the default; nhwc: 1xHxWx3, `semcell train segmenter`'s
DeepLabV3) float32 input tensor (little-endian, row-major) that semcell's
preprocessing made; OUT.f32 receives the model's first output, float32 little-endian,
and its shape is printed as JSON on stdout. crates/train/tests/train.rs compares it with
tract's and ONNX Runtime's (through the ort crate) output of the same file.
"""
import json
import sys

import numpy as np
import onnx
import onnxruntime as ort


def main() -> int:
    model, inp, h, w, out = sys.argv[1:6]
    layout = sys.argv[6] if len(sys.argv) > 6 else "nchw"
    onnx.checker.check_model(onnx.load(model), full_check=True)
    shape = (1, 3, int(h), int(w)) if layout == "nchw" else (1, int(h), int(w), 3)
    x = np.fromfile(inp, dtype="<f4").reshape(shape)
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    sess = ort.InferenceSession(model, opts, providers=["CPUExecutionProvider"])
    name = sess.get_inputs()[0].name
    y = sess.run(None, {name: x})[0].astype("<f4")
    y.tofile(out)
    print(json.dumps({"shape": list(y.shape), "output": sess.get_outputs()[0].name}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
