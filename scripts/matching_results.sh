#!/usr/bin/env bash
# Demand-matching figures: writes results/matching/*.json, results/matching/table.md and the
# figures section of docs/matching.md (between its matching:begin/end markers). Every figure
# of that section comes from here; edit neither by hand.
#
#   scripts/matching_results.sh           # about 6 minutes on 2 cores
#
# What is trained on what: "embedded" = assets/demands.json:seen (the default, written by the
# team); "DDN" = DDN's training split. DDN's validation split is a test set only; rules and
# options were chosen on DDN's *training* split used as a development test set (never trained
# on for the embedded figures). The navigation comparison runs the same unseen-unseen episodes
# twice, once per matcher.
set -euo pipefail
cd "$(dirname "$0")/.."
COGDDN=${COGDDN:-build/cli/cogddn}
DDN=${DDN:-../shared/data/ddn}
OUT=results/matching
WORK=results/work/matching
EPISODES=${EPISODES:-400}
[ -x "$COGDDN" ] || { echo "$0: no $COGDDN; build it first (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$OUT" "$WORK"
train="$DDN/instruction_train_check.json"
val="$DDN/instruction_val_check.json"
started=$(date +%s)

measure() {  # name, then match eval's arguments
  local name=$1; shift
  echo "== $name"
  "$COGDDN" match eval "$@" --json "$OUT/$name.json" | tail -n 3
}
measure embedded-on-ddn-val --test "$val" --baseline tfidf
measure embedded-on-own-unseen --test assets/demands.json:unseen --baseline tfidf
measure embedded-on-ddn-train --test "$train" --baseline tfidf \
  --misses "$WORK/embedded-on-ddn-train-misses.jsonl"
measure embedded-table-affordances-only-on-ddn-val --test "$val" --table-affordances-only
measure ddn-on-ddn-val --train "$train" --test "$val" --baseline tfidf
measure ddn-cv5 --train "$train" --cv 5

echo "== navigation: unseen scenes x DDN's val instructions, $EPISODES episodes, each matcher"
# each run starts from an empty knowledge base of its own (reflection writes into it)
rm -f "$WORK"/kb-*.sqlite*
for m in ddn embedded; do
  "$COGDDN" kb build --kb "$WORK/kb-$m.sqlite" --episodes 0 --no-frames > /dev/null
done
rm -rf "$WORK/ddn" "$WORK/embedded"
common=(--seen-instructions "$train" --unseen-instructions "$val" --cells unseen-unseen
        --episodes "$EPISODES" --seed 0 --jobs 2 --quiet)
"$COGDDN" eval "${common[@]}" --train-instructions "$train" --label "matcher trained on DDN train" \
  --episodes-out "$WORK/episodes.json" --out "$WORK/ddn" --kb "$WORK/kb-ddn.sqlite" | tail -n 2
"$COGDDN" eval "${common[@]}" --train-instructions assets/demands.json:seen \
  --label "matcher trained on the embedded demands" --episodes-file "$WORK/episodes.json" \
  --out "$WORK/embedded" --kb "$WORK/kb-embedded.sqlite" | tail -n 2
cp "$WORK/ddn/summary.json" "$OUT/navigation-ddn-matcher.json"
cp "$WORK/embedded/summary.json" "$OUT/navigation-embedded-matcher.json"

python3 scripts/matching_table.py --results "$OUT" --docs docs/matching.md \
  --dev-misses "$WORK/embedded-on-ddn-train-misses.jsonl" \
  --groups assets/demand_sources/groups.json \
  --wall-s $(( $(date +%s) - started ))
