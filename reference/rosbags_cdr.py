#!/usr/bin/env python3
"""CDR bytes and RIHS01 hashes from PyPI `rosbags` (Kilted typestore), the reference the
semcell-msgs tests compare against.

    reference/rosbags_cdr.py make OUT.json [--per-type N] [--seed S]
        For every message type under crates/msgs/interfaces/ (the standard ones from the
        Kilted typestore; vision_msgs, octomap_msgs and semcell_msgs registered from our
        .msg/.srv text), N seeded random non-trivial instances: their CDR bytes
        (`serialize_cdr`, hex) and their values as JSON (as decoded back by rosbags), plus
        `hash_rihs01` of every type.
    reference/rosbags_cdr.py check IN.json OUT.json
        IN is a list of {"type", "cdr"} (hex) written by semcell: each is decoded by
        rosbags, serialised again, and reported with its value as JSON and whether the
        bytes came back equal.
"""
import json
import random
import sys
from pathlib import Path

import numpy as np
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

ROOT = Path(__file__).resolve().parent.parent / "crates" / "msgs" / "interfaces"
DTYPES = {
    "bool": np.bool_, "byte": np.uint8, "char": np.uint8, "int8": np.int8, "uint8": np.uint8,
    "int16": np.int16, "uint16": np.uint16, "int32": np.int32, "uint32": np.uint32,
    "int64": np.int64, "uint64": np.uint64, "float32": np.float32, "float64": np.float64,
}
WORDS = ["", "map", "camera_color_optical_frame", "screwdriver", "Schraubendreher über", "rgb8", "16UC1"]


def load_store():
    """The Kilted typestore with every interface under ROOT registered, and their names."""
    store = get_typestore(Stores.ROS2_KILTED)
    names, extra = [], {}
    for path in sorted(ROOT.glob("*/*/*")):
        pkg, kind, stem = path.parts[-3], path.parts[-2], path.stem
        text = path.read_text()
        if kind == "msg":
            name = f"{pkg}/msg/{stem}"
            if name not in store.fielddefs:
                extra.update(get_types_from_msg(text, name))
            names.append(name)
        elif kind == "srv":
            request, response = text.split("\n---\n")
            for suffix, part in (("_Request", request), ("_Response", response)):
                name = f"{pkg}/srv/{stem}{suffix}"
                # rosbags files a `pkg/srv/X` name under `pkg/srv/msg/X`: register it as named.
                (fields,) = get_types_from_msg(part, name).values()
                extra[name] = fields
                names.append(name)
    store.register(extra)
    return store, names


def random_base(rng, typ, bound=0):
    if typ == "bool":
        return rng.random() < 0.5
    if typ == "string":
        s = rng.choice(WORDS)
        return s[:bound] if bound else s
    if typ in ("float32", "float64"):
        v = rng.choice([0.0, -1.5, 1e-3, 123456.789, rng.uniform(-1e3, 1e3)])
        return float(np.float32(v)) if typ == "float32" else v
    info = np.iinfo(DTYPES[typ])
    return int(rng.choice([info.min, info.max, 0, rng.randint(int(info.min), int(info.max))]))


def random_value(store, rng, desc, depth):
    kind, rest = desc
    if kind == Nodetype.NAME:
        return random_message(store, rng, rest, depth + 1)
    if kind == Nodetype.BASE:
        return random_base(rng, *rest)
    (elem_kind, elem), count = rest
    if kind == Nodetype.SEQUENCE:
        count = rng.randint(0, count or (40 if depth < 2 else 3))
    if elem_kind == Nodetype.BASE and elem[0] in DTYPES:
        return np.array([random_base(rng, elem[0]) for _ in range(count)], dtype=DTYPES[elem[0]])
    return [random_value(store, rng, (elem_kind, elem), depth) for _ in range(count)]


def random_message(store, rng, name, depth=0):
    _, fields = store.fielddefs[name]
    return store.types[name](**{f: random_value(store, rng, d, depth) for f, d in fields})


def to_json(store, value):
    if hasattr(value, "__msgtype__"):
        _, fields = store.fielddefs[value.__msgtype__]
        return {f: to_json(store, getattr(value, f)) for f, _ in fields}
    if isinstance(value, np.ndarray):
        return [to_json(store, x) for x in value.tolist()]
    if isinstance(value, list):
        return [to_json(store, x) for x in value]
    if isinstance(value, (np.generic,)):
        return value.item()
    return value


def make(out, per_type, seed):
    store, names = load_store()
    rng = random.Random(seed)
    instances, hashes = [], {}
    for name in names:
        hashes[name] = store.hash_rihs01(name)
        for _ in range(per_type):
            msg = random_message(store, rng, name)
            raw = bytes(store.serialize_cdr(msg, name))
            back = store.deserialize_cdr(raw, name)
            instances.append({"type": name, "cdr": raw.hex(), "value": to_json(store, back)})
    Path(out).write_text(json.dumps({"hashes": hashes, "instances": instances}))


def check(inp, out):
    store, _ = load_store()
    results = []
    for item in json.loads(Path(inp).read_text()):
        raw = bytes.fromhex(item["cdr"])
        msg = store.deserialize_cdr(raw, item["type"])
        again = bytes(store.serialize_cdr(msg, item["type"]))
        results.append({"type": item["type"], "equal": again == raw, "value": to_json(store, msg)})
    Path(out).write_text(json.dumps(results))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["make"]:
        per = int(args[args.index("--per-type") + 1]) if "--per-type" in args else 4
        seed = int(args[args.index("--seed") + 1]) if "--seed" in args else 13
        make(args[1], per, seed)
    elif args[:1] == ["check"]:
        check(args[1], args[2])
    else:
        sys.exit(__doc__)
