#!/usr/bin/env python3
"""Fails when a semcell crate depends on a crate above its layer (see ARCHITECTURE.md).

Two rules, checked over the full resolved graph of normal (non-dev) dependencies:
1. A workspace crate may depend only on the workspace crates listed for it below.
2. Low layers never pull in inference or HTTP stacks, even transitively
   (rerun checks that its SDK never pulls in GUI crates; we check the same for ONNX/HTTP).
"""
import json
import subprocess
import sys

ALLOWED = {
    "semcell-core": set(),
    "semcell-io": {"semcell-core", "semcell-msgs"},
    "semcell-msgs": set(),  # pure data: types, CDR, hashes; no transport
    "semcell-map": {"semcell-core", "semcell-io"},
    "semcell-ontology": {"semcell-core", "semcell-io"},
    "semcell-onnx": set(),  # writing ONNX graphs: prost only, no runtime
    "semcell-perception": {"semcell-core", "semcell-io", "semcell-onnx"},
    "semcell-synth": {"semcell-core", "semcell-io", "semcell-ontology"},
    "semcell-testkit": {"semcell-io"},  # dev-only: the tests' harness
    "semcell-recon": {"semcell-core", "semcell-io", "semcell-map", "semcell-ontology", "semcell-perception", "semcell-synth"},
    "semcell-live": {"semcell-core", "semcell-io", "semcell-map", "semcell-recon"},
    "semcell-metrics": {"semcell-core", "semcell-io"},
    "semcell-bench": {"semcell-core", "semcell-io", "semcell-live", "semcell-map", "semcell-metrics", "semcell-ontology", "semcell-perception", "semcell-recon", "semcell-synth"},
    "semcell-train": {"semcell-core", "semcell-io", "semcell-metrics", "semcell-onnx", "semcell-perception"},
    "semcell-server": {"semcell-core", "semcell-io", "semcell-live", "semcell-map", "semcell-ontology", "semcell-perception", "semcell-recon", "semcell-synth"},
    "semcell-ros": {"semcell-core", "semcell-io", "semcell-live", "semcell-map", "semcell-msgs", "semcell-recon"},  # the ROS 2 node over zenoh and (feature dds) RustDDS
    "semcell": None,  # the binary may depend on everything
}
INFERENCE_HTTP = {"tract-onnx", "tract-core", "tract-hir", "ort", "ort-sys", "axum", "hyper", "tokio", "reqwest"}
HEAVY = INFERENCE_HTTP | {"plotters"}
# The training stack: only semcell-train (and the binary above it) may pull it.
TRAINING = {"candle-core", "candle-nn"}
TRAINING_ALLOWED = {"semcell-train", "semcell"}
# Robot middleware stacks: only the ROS node crate may pull them.
TRANSPORTS = {"zenoh", "rustdds", "ros2-client", "tokio", "async-std"}
# What each low crate must never pull in, even transitively.
NO_HEAVY = {
    "semcell-core": HEAVY,
    "semcell-io": HEAVY | TRANSPORTS,
    "semcell-msgs": HEAVY | TRANSPORTS,
    "semcell-onnx": HEAVY | TRANSPORTS,
    "semcell-map": HEAVY,
    "semcell-ontology": HEAVY,
    "semcell-synth": HEAVY,
    "semcell-testkit": HEAVY,
    "semcell-metrics": INFERENCE_HTTP,  # plots are its job, inference is not
    "semcell-live": {"axum", "hyper", "tokio", "reqwest", "plotters"},  # inference comes through recon
    "semcell-ros": {"axum", "hyper", "reqwest", "plotters", "burn", "candle-core"},  # no HTTP server, no training
}
# Zenoh (and any other robot middleware) lives in semcell-ros alone: every other crate but
# the binary on top must not pull it, even transitively.
MIDDLEWARE = {"zenoh", "zenoh-ext", "rustdds", "ros2-client"}
for _crate in ALLOWED:
    if _crate not in ("semcell-ros", "semcell"):
        NO_HEAVY[_crate] = NO_HEAVY.get(_crate, set()) | MIDDLEWARE


def main() -> int:
    meta = json.loads(subprocess.check_output(["cargo", "metadata", "--format-version", "1", "--locked"]))
    names = {p["id"]: p["name"] for p in meta["packages"]}
    members = {pid for pid in meta["workspace_members"]}
    graph = {}
    for node in meta["resolve"]["nodes"]:
        deps = []
        for d in node["deps"]:
            if any(k["kind"] is None for k in d["dep_kinds"]):
                deps.append(d["pkg"])
        graph[node["id"]] = deps

    errors = []
    for pid in members:
        name = names[pid]
        if name not in ALLOWED:
            errors.append(f"{name}: not in .ci/check-deps.py; add it with its allowed dependencies")
            continue
        allowed = ALLOWED[name]
        direct_ws = {names[d] for d in graph[pid] if d in members}
        if allowed is not None and not direct_ws <= allowed:
            errors.append(f"{name} depends on {sorted(direct_ws - allowed)}, above its layer")
        seen, stack = set(), [pid]
        while stack:
            cur = stack.pop()
            for d in graph[cur]:
                if d not in seen:
                    seen.add(d)
                    stack.append(d)
        if name not in TRAINING_ALLOWED:
            training = sorted({names[d] for d in seen} & TRAINING)
            if training:
                errors.append(f"{name} pulls in {training} (the training stack belongs to semcell-train)")
        if name in NO_HEAVY:
            heavy = sorted({names[d] for d in seen} & NO_HEAVY[name])
            if heavy:
                errors.append(f"{name} pulls in {heavy} (inference/HTTP/plotting stacks belong higher up)")
    for e in errors:
        print(f"check-deps: {e}", file=sys.stderr)
    if not errors:
        print(f"check-deps: {len(members)} workspace crates, dependency direction holds")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
