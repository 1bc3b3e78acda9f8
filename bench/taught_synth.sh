#!/usr/bin/env bash
# The taught synthetic cell, in full (issue 11, "End to end on the synthetic cell"):
# a detector taught only on rendered views of seeds 1-20 (1-18 train, 19-20 valid),
# then the online stage on seeds 21-30 with that detector and depth-based box
# segmentation (no oracle), against the truth; the oracle and the shipped COCO
# detector on the same cells for reference. The training set holds each view and the
# crops the online stage hands its detector (--region-crops: the regions of the
# statics tools belong on, letterboxed to 416x416, so tools are larger than in a full
# view); the taught spec's score threshold is the validation seeds' best F1. The
# detector's misses are listed with their reasons (--misses). The small version is
# crates/cli/tests/taught_cli.rs.
#
#   OUT=taught-synth FRAMES=12 EVAL_FRAMES=6 EPOCHS=16 COPIES=2 bench/taught_synth.sh
set -euo pipefail
semcell=${SEMCELL:-semcell}
out=${OUT:-taught-synth}
mkdir -p "$out"
"$semcell" dataset synth "$out/views" --train-seeds 1..=18 --valid-seeds 19..=20 \
    --frames "${FRAMES:-12}" --region-crops
"$semcell" dataset stats --format ultralytics "$out/views"
/usr/bin/time -f "training: %e s wall, %M KiB peak RSS" \
    nice -n 10 "$semcell" train detector --data "$out/views" --out "$out/model" --train-convs \
    --epochs "${EPOCHS:-16}" --copies "${COPIES:-2}"
for who in "--model detector --models $out/model --misses" "--oracle" "--model yolox-nano"; do
    echo "== eval synthetic $who (seeds 21-30)"
    # shellcheck disable=SC2086
    "$semcell" eval synthetic $who --seeds 21..=30 --frames "${EVAL_FRAMES:-6}"
done
