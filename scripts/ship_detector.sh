#!/usr/bin/env bash
# The shipped learned detector, from nothing (docs/perception.md): the training frames of the
# seen houses, the training run (about 75 minutes on 2 cores), the copy into
# assets/perception/detector/, the check-set figure its test holds it to (written into the
# model card), and results/perception_eval/ (learned, noisy and oracle on unseen houses).
#
#   scripts/ship_detector.sh             # from scratch
#   scripts/ship_detector.sh --resume    # continue the training where it stopped
#   nohup scripts/ship_detector.sh > data/detector.log 2>&1 &   # in the background
#   RECIPE=dev scripts/ship_detector.sh  # the development recipe (6000 frames, 6 epochs), into
#                                        # data/detector-dev/, nothing shipped
#
# Needs a built cogddn and cogddn-perception-train (scripts/build.sh with libtorch-dev).
set -euo pipefail
cd "$(dirname "$0")/.."

COGDDN=${COGDDN:-build/cli/cogddn}
RECIPE=${RECIPE:-ship}
WORK=${WORK:-data/detector}
DATASET=(--scenes gen:0-199 --frames 24000 --seed 1)
TRAIN=(--epochs 24 --seed 0)
if [ "$RECIPE" = dev ]; then
  WORK=${WORK%/}-dev
  TRAIN=(--epochs 6 --max-frames 6000 --val-frames 400 --seed 0)
fi
# The check set: 200 frames of ten unseen houses, rendered from the seed by the test itself.
CHECK=(--scenes gen:100000-100009 --frames 200 --seed 0)

resume=()
[ "${1:-}" = "--resume" ] && resume=(--resume)
[ -x "$COGDDN" ] || { echo "$0: no $COGDDN; build it first (scripts/build.sh)" >&2; exit 1; }

mkdir -p "$WORK"
[ -f "$WORK/dataset/dataset.json" ] ||
  "$COGDDN" perception dataset "${DATASET[@]}" -o "$WORK/dataset"
if [ ! -f "$WORK/model/model_card.json" ] || [ ${#resume[@]} -gt 0 ]; then
  "$COGDDN" perception train --dataset "$WORK/dataset" -o "$WORK/model" "${TRAIN[@]}" "${resume[@]}"
fi
[ "$RECIPE" = dev ] && { echo "development model in $WORK/model"; exit 0; }

shipped=assets/perception/detector
mkdir -p "$shipped"
cp "$WORK/model/model.cfg" "$WORK/model/model.weights" "$WORK/model/model_card.json" "$shipped/"
"$COGDDN" perception eval --modes learned "${CHECK[@]}" --out "$WORK/check"
/usr/bin/env python3 - "$shipped/model_card.json" "$WORK/check/perception_eval.json" "${DATASET[*]}" "${CHECK[@]}" <<'PY'
import json, sys
card_path, figures_path, dataset_args, *args = sys.argv[1:]
card = json.load(open(card_path))
figures = json.load(open(figures_path))
card["quality"]["check_set"] = {"args": args, "frames": figures["frames"],
                                "mean_ap50": figures["mean_ap50"]}
card["dataset_command"] = "cogddn perception dataset " + " ".join(dataset_args.split())
open(card_path, "w").write(json.dumps(card, indent=1) + "\n")
PY
"$COGDDN" perception eval --modes learned,noisy,oracle --scenes gen:100000-100019 --frames 400 \
  --out results/perception_eval
"$COGDDN" perception eval --modes learned,noisy,oracle --scenes gen:100000-100019 --frames 400 \
  --size 300 --out results/perception_eval_300
echo "shipped $shipped; figures in results/perception_eval{,_300}/"
