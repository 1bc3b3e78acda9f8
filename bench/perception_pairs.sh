#!/usr/bin/env bash
# Ours vs bench/python_pipeline.py in pairs: PAIRS times (default 5) `semcell bench
# perception` then the Python pipeline on the frame and boxes it exported, each 20 runs
# after 3 warm-ups, both with THREADS threads (default 2) and ONNX Runtime; prints each
# case's per-pair ratios (ours / Python) and their median. Pairing keeps the ratio
# meaningful when the machine's speed drifts between runs.
#
#   THREADS=2 PAIRS=5 bench/perception_pairs.sh [DETECTOR:BOXES ...]   (default yolov12n:4 yolox-nano:3)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${SEMCELL:-target/release/semcell}
threads=${THREADS:-2}
pairs=${PAIRS:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
[ $# -gt 0 ] || set -- yolov12n:4 yolox-nano:3
for det in "$@"; do
  name=${det%%:*}; k=${det##*:}
  for p in $(seq "$pairs"); do
    d=$out/$name-$p; mkdir -p "$d"
    "$bin" bench perception --detector "$name" --backend ort --threads "$threads" --objects "$k" \
      --repeats 20 --warmup 3 --export "$d" --json > "$d/ours.json" 2> "$d/err" || { cat "$d/err"; exit 1; }
    python3 bench/python_pipeline.py "$d" --repeats 20 | grep -E " total " > "$d/table.txt"
  done
  python3 - "$out" "$name" "$threads" <<'PY'
import glob, statistics, sys
out, name, threads = sys.argv[1:4]
rows = {}
for f in sorted(glob.glob(f"{out}/{name}-*/table.txt")):
    for line in open(f):
        case, _, py, ours, ratio = line.split()[:5]
        rows.setdefault(case, []).append((float(py), float(ours), float(ratio)))
for case, v in rows.items():
    r = [x[2] for x in v]
    print(f"{name} {threads} thr {case:12s} ratios {' '.join(f'{x:.2f}' for x in r)}  median {statistics.median(r):.2f}"
          f"  (Python {statistics.median(x[0] for x in v):.2f} ms, ours {statistics.median(x[1] for x in v):.2f} ms)")
PY
done
