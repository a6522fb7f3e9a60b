#!/usr/bin/env python3
"""Checks a retraining against the shipped detector's learning curve, epoch by epoch.

  scripts/compare_train_logs.py data/detector/model/train_log.jsonl \
      results/perception_train/train_log.jsonl > results/perception_train/reproduction.json

For every epoch both logs hold: whether the line is identical (losses, val figures, images
seen; not the wall time) and the val mean AP50 of each. The card's promise is the last
epoch's AP within 0.02; identical lines say more: the same computation.
"""
import json
import sys


def lines(path):
    out = {}
    for line in open(path):
        if line.strip():
            r = json.loads(line)
            out[r["epoch"]] = r
    return out


def main():
    retrain, shipped = (lines(p) for p in sys.argv[1:3])
    epochs = []
    for e in sorted(set(retrain) & set(shipped)):
        a = {k: v for k, v in retrain[e].items() if k != "wall_s"}
        b = {k: v for k, v in shipped[e].items() if k != "wall_s"}
        epochs.append({"epoch": e, "identical": a == b,
                       "val_mean_ap50": {"retrain": a.get("val_mean_ap50"),
                                         "shipped": b.get("val_mean_ap50")}})
    last = max(shipped) if shipped else 0
    out = {"format": "cogddn-train-reproduction", "retrain_log": sys.argv[1],
           "shipped_log": sys.argv[2], "shipped_epochs": last,
           "compared_epochs": len(epochs), "all_identical": all(e["identical"] for e in epochs),
           "complete": last in retrain, "epochs": epochs}
    if out["complete"]:
        d = retrain[last]["val_mean_ap50"] - shipped[last]["val_mean_ap50"]
        out["final_ap50_difference"] = d
        out["within_0_02"] = abs(d) <= 0.02
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
