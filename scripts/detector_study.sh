#!/usr/bin/env bash
# What limits the learned detector (docs/perception.md, "What limits it"): the same recipe
# at one budget of about 100K training images, varying the train frames (a data-scaling
# curve) and the net's width (two architecture variants), each scored on the unseen houses
# of results/perception_eval/. Writes results/perception_study/study.{json,md}.
#
#   scripts/detector_study.sh        # about 90 minutes on 2 cores; finished runs are kept
#   UNTIL=$(date -d "+40 min" +%s) scripts/detector_study.sh   # start no run after then
#
# Needs a built cogddn and cogddn-perception-train, and the shipping recipe's dataset
# (scripts/ship_detector.sh makes it in data/detector/dataset).
set -euo pipefail
cd "$(dirname "$0")/.."

COGDDN=${COGDDN:-build/cli/cogddn}
DATASET=${DATASET:-data/detector/dataset}
WORK=${WORK:-data/detector-study}
OUT=results/perception_study
UNSEEN=(--scenes gen:100000-100019 --frames 400)
[ -f "$DATASET/dataset.json" ] || { echo "$0: no dataset in $DATASET (scripts/ship_detector.sh)" >&2; exit 1; }

# name, train frames (0 = the whole train split, 16,860), epochs, width: frames x epochs ~ 100K.
RUNS=(
  "frames2000 2000 50 12"
  "frames6000 6000 17 12"
  "frames16860 0 6 12"
  "width8 0 6 8"
  "width16 0 6 16"
)
mkdir -p "$WORK" "$OUT"
for run in "${RUNS[@]}"; do
  read -r name frames epochs width <<<"$run"
  dir=$WORK/$name
  if [ ! -f "$dir/model_card.json" ]; then
    resume=()
    [ -f "$dir/train_state.json" ] && resume=(--resume)
    "$COGDDN" perception train --dataset "$DATASET" -o "$dir" --max-frames "$frames" \
      --epochs "$epochs" --width "$width" --val-frames 300 --seed 0 "${resume[@]}"
  fi
  [ -f "$dir/eval/perception_eval.json" ] ||
    "$COGDDN" perception eval --modes learned --detector "$dir" "${UNSEEN[@]}" --out "$dir/eval"
  [ -n "${UNTIL:-}" ] && [ "$(date +%s)" -ge "$UNTIL" ] && { echo "$0: out of time after $name" >&2; break; }
done

/usr/bin/env python3 - "$WORK" "$OUT" "${RUNS[@]}" <<'PY'
import json, os, sys
work, out, *runs = sys.argv[1:]
rows, missing = [], []
for run in runs:
    name, frames, epochs, width = run.split()
    if not os.path.exists(os.path.join(work, name, "eval", "perception_eval.json")):
        missing.append(name)  # stopped before it finished: run the script again
        continue
    card = json.load(open(os.path.join(work, name, "model_card.json")))
    log = [json.loads(l) for l in open(os.path.join(work, name, "train_log.jsonl"))]
    figures = json.load(open(os.path.join(work, name, "eval", "perception_eval.json")))
    learned = figures["modes"]["learned"]
    rows.append({
        "run": name, "width": int(width), "epochs": int(epochs),
        "train_frames": log[0]["images_seen"], "images_seen": log[-1]["images_seen"],
        "train_wall_s": round(log[-1]["wall_s"]),
        "val_mean_ap50_by_epoch": [round(e["val_mean_ap50"], 4) for e in log],
        "train_loss_heatmap_last": round(log[-1]["loss_heatmap"], 4),
        "score_threshold": card["decode"]["score_threshold"],
        "unseen_mean_ap50": figures["mean_ap50"],
        "unseen_recall_by_pixels": learned["recall_by_pixels"],
        "unseen_false_positives_per_frame": learned["false_positives_per_frame"],
    })
json.dump({"unseen": "gen:100000-100019, 400 frames, 192 px", "runs": rows, "not_finished": missing},
          open(os.path.join(out, "study.json"), "w"), indent=1)
with open(os.path.join(out, "study.md"), "w") as md:
    md.write("| run | width | train frames | epochs | images | train min | final train heatmap loss "
             "| val AP50 (last) | unseen AP50 | recall 50-200 / 200-1000 / 1000+ px | FP/frame |\n")
    md.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        recall = " / ".join(f"{100 * b['recall']:.0f} %" for b in r["unseen_recall_by_pixels"])
        md.write(f"| {r['run']} | {r['width']} | {r['train_frames']} | {r['epochs']} | "
                 f"{r['images_seen']} | {r['train_wall_s'] / 60:.0f} | {r['train_loss_heatmap_last']:.3f} | "
                 f"{r['val_mean_ap50_by_epoch'][-1]:.3f} | {r['unseen_mean_ap50']:.3f} | {recall} | "
                 f"{r['unseen_false_positives_per_frame']:.2f} |\n")
    if missing:
        md.write("\nNot finished yet (run the script again to continue): " + ", ".join(missing) + "\n")
print(open(os.path.join(out, "study.md")).read())
PY
