#!/usr/bin/env python3
"""DeepLabV3 (MobileNetV2, VOC) at other input sizes, for `semcell eval sweep`.

The shared ONNX file (TF Hub lite-model/deeplabv3/1/default/1 via tf2onnx, opset-11
copy) is fixed at 257x257: its input is declared 1x257x257x3 and the graph bakes that
size in (the image-pooling branch is an AveragePool with a 33x33 kernel, the stride-8
feature map of a 257 input, upsampled by a factor 33; the logits are resized by 257/33).
Overriding the input shape alone therefore fails in every runtime. This script writes,
for each size N, a copy with those four numbers recomputed for N (feature map
f = (N - 1) // 8 + 1; pool kernel and stride f; upsampling factors f and N / f) and the
input and output declared NxN. The weights are untouched. At N = 257 the copy is
checked to give the original's output exactly (onnxruntime); at every N it is checked
to run and to return 1xNxNx21.

The convolutions keep the graph's fixed pads (1 on each side for the stride-2 3x3
convolutions). For N = 8k + 1 (65, 129, 257, 513: DeepLab's own crop sizes) those equal
TensorFlow's SAME padding, so the copy computes what DeepLab itself computes at N; for
even N, SAME would pad (0, 1) instead, shifting the stride-2 sampling by one pixel.

Beside each model it writes a spec `deeplabv3-N.toml` (the repo's models/deeplabv3.toml
with the new file and size) and copies voc21.txt, so `--models OUT` finds them:
`semcell eval sweep` uses a spec named `<segmenter>-<N>` natively at size N.

Usage:
  pip install onnx onnxruntime
  python3 bench/deeplab_at_size.py --out deeplab-sizes 64 128 256 512
  semcell eval sweep --models deeplab-sizes
"""
import argparse
import pathlib
import re
import shutil
import sys

import numpy as np
import onnx
import onnxruntime as ort
from onnx import numpy_helper

ROOT = pathlib.Path(__file__).resolve().parent.parent
SPEC = ROOT / "models" / "deeplabv3.toml"
LABELS = ROOT / "models" / "voc21.txt"
NATIVE = 257


def source_model():
    text = SPEC.read_text()
    rel = re.search(r'^file = "(.*)"', text, re.M).group(1)
    for base in (ROOT / "models", ROOT.parent / "shared" / "models"):
        if (base / rel).is_file():
            return base / rel
    sys.exit(f"{rel} not found under models/ or ../shared/models/")


def at_size(src, n):
    m = onnx.load(str(src))
    f = (n - 1) // 8 + 1
    for value in (m.graph.input[0], m.graph.output[0]):
        dims = value.type.tensor_type.shape.dim
        dims[1].dim_value, dims[2].dim_value = n, n
    del m.graph.value_info[:]
    pools = [x for x in m.graph.node if x.op_type == "AveragePool"]
    resizes = [x for x in m.graph.node if x.op_type == "Resize"]
    if len(pools) != 1 or len(resizes) != 2:
        sys.exit(f"{src}: unexpected graph ({len(pools)} pools, {len(resizes)} resizes)")
    for a in pools[0].attribute:
        if a.name in ("kernel_shape", "strides"):
            a.ints[:] = [f, f]
    inits = {i.name: i for i in m.graph.initializer}
    for node in resizes:
        scales = inits[node.input[2]]
        v = numpy_helper.to_array(scales).astype(np.float32).copy()
        # The pooled 1x1 map is upsampled by 33 (the feature size at 257); the logits
        # by 257 / 33. Which is which is told by the original factor.
        v[2:] = f if abs(v[2] - 33.0) < 1e-6 else np.float32(n / f)
        scales.CopyFrom(numpy_helper.from_array(v, scales.name))
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sizes", type=int, nargs="+")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    args = ap.parse_args()
    src = source_model()
    args.out.mkdir(parents=True, exist_ok=True)
    shutil.copy(LABELS, args.out / LABELS.name)
    original = ort.InferenceSession(str(src), providers=["CPUExecutionProvider"])
    spec = SPEC.read_text()
    for n in sorted(set(args.sizes + [NATIVE])):
        model = at_size(src, n)
        path = (args.out / f"deeplab_v3_{n}.onnx").resolve()
        onnx.save(model, str(path))
        s = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
        x = np.random.RandomState(n).uniform(-1, 1, (1, n, n, 3)).astype(np.float32)
        y = s.run(None, {"sub_7": x})[0]
        assert y.shape == (1, n, n, 21), y.shape
        if n == NATIVE:
            diff = np.abs(y - original.run(None, {"sub_7": x})[0]).max()
            assert diff == 0.0, f"the 257 copy differs from the original by {diff}"
            path.unlink()  # identical to the original: the sweep uses the original
            print(f"257: the rewrite reproduces the original exactly")
            continue
        text = re.sub(r'^file = ".*"', f'file = "{path}"', spec, flags=re.M)
        text = re.sub(r"^width = \d+", f"width = {n}", text, flags=re.M)
        text = re.sub(r"^height = \d+", f"height = {n}", text, flags=re.M)
        text = re.sub(r'^description = ".*"',
                      f'description = "DeepLabV3 MobileNetV2, VOC-21, rewritten for {n}x{n} '
                      f'NHWC (bench/deeplab_at_size.py)"', text, flags=re.M)
        (args.out / f"deeplabv3-{n}.toml").write_text(text)
        print(f"{n}: {path} (feature map {(n - 1) // 8 + 1}x{(n - 1) // 8 + 1})")


if __name__ == "__main__":
    main()
