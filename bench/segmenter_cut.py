#!/usr/bin/env python3
"""Where a segmenter's graph can be cut in two (the spec's `[segmenter] split`).

Lists every tensor that is the only one crossing between the nodes before it and the
nodes after it (in the graph's topological order), then, for the cuts at block ends
(an `Add` or a convolution's output, not inside a Conv+Clip pair), cuts the model there
with onnx's own `onnx.utils.extract_model`, times both parts on one thread with
onnxruntime (medians of 15 runs after 3 warm-ups on a seeded random input) and checks
that the tail on the head's output gives the whole model's output.

The cut to pick: head share near 0.5, parts' sum near the whole's time, difference 0.

    python3 bench/segmenter_cut.py [MODEL.onnx] [--all]
"""

import argparse
import os
import sys
import tempfile
import time

import numpy as np
import onnx
import onnxruntime as ort
from onnx import utils

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.join(HERE, "..", "models", "deeplabv3-mnv2-voc",
                       "deeplab_v3_1_default_1.opset11.onnx")


def single_tensor_cuts(graph):
    """(index, tensor, producer op) for each position where one tensor crosses."""
    inits = {i.name for i in graph.initializer}
    consts = {o for n in graph.node if n.op_type == "Constant" for o in n.output}
    inputs = [i.name for i in graph.input if i.name not in inits]
    produced = {o: k for k, n in enumerate(graph.node) for o in n.output}
    last_use = {}
    for k, n in enumerate(graph.node):
        for i in n.input:
            last_use[i] = k
    for o in graph.output:
        last_use[o.name] = len(graph.node)
    cuts = []
    for k in range(1, len(graph.node)):
        live = [t for t, p in produced.items()
                if p < k and last_use.get(t, -1) >= k and t not in consts]
        if len(live) == 1 and not any(last_use.get(t, -1) >= k for t in inputs):
            cuts.append((k, live[0], graph.node[k - 1].op_type))
    return cuts


def session(path):
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    return ort.InferenceSession(path, opts, providers=["CPUExecutionProvider"])


def median_ms(run, repeats=15):
    for _ in range(3):
        run()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)) * 1e3


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model", nargs="?", default=DEFAULT)
    ap.add_argument("--all", action="store_true", help="time every cut, not only block ends")
    args = ap.parse_args()
    model = onnx.load(args.model)
    g = model.graph
    inits = {i.name for i in g.initializer}
    (inp,) = [i for i in g.input if i.name not in inits]
    out = g.output[0].name
    shape = [d.dim_value for d in inp.type.tensor_type.shape.dim]
    x = np.random.default_rng(0).uniform(-1, 1, shape).astype(np.float32)
    whole = session(args.model)
    reference = whole.run(None, {inp.name: x})[0]
    t_whole = median_ms(lambda: whole.run(None, {inp.name: x}))
    cuts = single_tensor_cuts(g)
    print(f"{args.model}: {len(g.node)} nodes, {len(cuts)} single-tensor cuts; "
          f"whole model {t_whole:.2f} ms on 1 thread (onnxruntime {ort.__version__})")
    print(f"{'tensor':60s} {'head ms':>8s} {'tail ms':>8s} {'share':>6s} {'sum/whole':>9s} {'max diff':>9s}")
    with tempfile.TemporaryDirectory() as tmp:
        head_path, tail_path = os.path.join(tmp, "head.onnx"), os.path.join(tmp, "tail.onnx")
        for _, cut, op in cuts:
            if not args.all and op not in ("Add", "Conv"):
                continue
            utils.extract_model(args.model, head_path, [inp.name], [cut])
            utils.extract_model(args.model, tail_path, [cut], [out])
            head, tail = session(head_path), session(tail_path)
            middle = head.run(None, {inp.name: x})[0]
            diff = float(np.abs(tail.run(None, {cut: middle})[0] - reference).max())
            t_head = median_ms(lambda: head.run(None, {inp.name: x}))
            t_tail = median_ms(lambda: tail.run(None, {cut: middle}))
            share = t_head / (t_head + t_tail)
            print(f"{cut:60s} {t_head:8.2f} {t_tail:8.2f} {share:6.2f} "
                  f"{(t_head + t_tail) / t_whole:9.3f} {diff:9.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
