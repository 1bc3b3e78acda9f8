#!/usr/bin/env bash
# The taught synthetic cell, in full (issue 11, "End to end on the synthetic cell"):
# a detector taught only on rendered views of seeds 1-20 (1-18 train, 19-20 valid),
# then the online stage on seeds 21-30 with that detector and depth-based box
# segmentation (no oracle), against the truth; the oracle and the shipped COCO
# detector on the same cells for reference. The training set holds each view and the
# crops the online stage hands its detector (--region-crops: the regions of the
# statics tools belong on, letterboxed to 416x416, so tools are larger than in a full
# view); the taught spec's score threshold is the validation seeds' best F1, and the
# operating score of the measurement is chosen on seeds 19-20 (below). The detector's
# misses are listed with their reasons (--misses). The small version is
# crates/cli/tests/taught_cli.rs.
#
#   OUT=taught-synth FRAMES=12 EVAL_FRAMES=6 EPOCHS=8 COPIES=2 bench/taught_synth.sh
set -euo pipefail
semcell=${SEMCELL:-semcell}
out=${OUT:-taught-synth}
mkdir -p "$out"
# TRAIN: more training flags (the default recipe trains stems, branches and head);
# VIEWS: an existing views folder to teach from instead of rendering one; MODEL: an
# existing model folder to measure instead of training one.
views=${VIEWS:-$out/views}
model=${MODEL:-$out/model}
if [ -z "${VIEWS:-}" ]; then
    "$semcell" dataset synth "$views" --train-seeds 1..=18 --valid-seeds 19..=20 \
        --frames "${FRAMES:-12}" --region-crops
fi
"$semcell" dataset stats --format ultralytics "$views"
if [ -z "${MODEL:-}" ]; then
    # shellcheck disable=SC2086
    /usr/bin/time -f "training: %e s wall, %M KiB peak RSS" \
        nice -n 10 "$semcell" train detector --data "$views" --out "$model" \
        ${TRAIN:-} --epochs "${EPOCHS:-8}" --copies "${COPIES:-2}"
fi
# The operating score for `eval synthetic`, chosen on the validation seeds 19-20 only
# (never on 21-30): the most tools found, then the fewest false instances.
best=""
for score in 0.05 0.1 0.15 0.2 0.25 0.3 0.35; do
    row=$("$semcell" eval synthetic --model detector --models "$model" --seeds 19..=20 \
        --frames "${FRAMES:-12}" --score "$score" | awk '$1 == "all" {print $3, $NF}')
    echo "valid seeds 19-20, score $score: found, false = $row"
    best=$(printf '%s\n%s %s\n' "$best" "$row" "$score" | awk 'NF == 3' \
        | sort -k1,1nr -k2,2n | head -1)
done
score=$(echo "$best" | awk '{print $3}')
echo "chosen score $score"
# REFERENCES=0 leaves out the rows that do not depend on the taught model (the oracle
# and the COCO detector).
refs=("--oracle" "--model yolox-nano")
[ "${REFERENCES:-1}" = 0 ] && refs=()
for who in "--model detector --models $model --score $score --misses" \
    "--model detector --models $model --misses" "${refs[@]}"; do
    echo "== eval synthetic $who (seeds 21-30)"
    # shellcheck disable=SC2086
    "$semcell" eval synthetic $who --seeds 21..=30 --frames "${EVAL_FRAMES:-6}"
done
