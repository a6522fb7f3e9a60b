#!/usr/bin/env bash
# Every table in the README, from nothing: the expert knowledge base (seen houses), the main
# rows (Random, the oracle ceiling, CogDDN) on DDN's instruction splits, CogDDN with exact
# detections on the same episodes, the ablations, the reflection rounds and the cell of real
# ProcTHOR houses; then scripts/paper_table.py writes results/ (summary.json, table.md,
# reflection.png, provenance.json) and the README's results section from them.
#
#   scripts/paper_table.sh            # from scratch (about 20 minutes on 2 cores)
#   scripts/paper_table.sh --resume   # continue every evaluation where it stopped
#   nohup scripts/paper_table.sh > results/paper_table.log 2>&1 &   # in the background
#
# Needs a built cogddn (scripts/build.sh) and DDN's instruction files (DDN=..., by default
# ../shared/data/ddn); the real-house cell needs ProcTHOR's houses (PROCTHOR=...).
set -euo pipefail
cd "$(dirname "$0")/.."

COGDDN=${COGDDN:-build/cli/cogddn}
DDN=${DDN:-../shared/data/ddn}
PROCTHOR=${PROCTHOR:-../shared/data/procthor}
RESULTS=${RESULTS:-results}
README=${README:-README.md}
WORK=${WORK:-$RESULTS/work}  # the evaluation folders (not committed: results/.gitignore)
JOBS=${JOBS:-2}
EPISODES=${EPISODES:-200}             # per cell, main rows
ABLATION_EPISODES=${ABLATION_EPISODES:-100}
REFLECTION_EPISODES=${REFLECTION_EPISODES:-50}
REFLECTION_ROUNDS=${REFLECTION_ROUNDS:-4}
REAL_EPISODES=${REAL_EPISODES:-50}
KB_EPISODES=${KB_EPISODES:-300}
SEED=${SEED:-0}

resume=()
case "${1:-}" in
  --resume) resume=(--resume) ;;
  "") ;;
  *) echo "usage: $0 [--resume]" >&2; exit 2 ;;
esac
[ -x "$COGDDN" ] || { echo "$0: no $COGDDN; build it first (scripts/build.sh)" >&2; exit 1; }
for f in "$DDN/instruction_train_check.json" "$DDN/instruction_val_check.json"; do
  [ -f "$f" ] || { echo "$0: missing $f (set DDN=folder of DDN's instruction splits)" >&2; exit 1; }
done
mkdir -p "$WORK"
started=$(date +%s)
instructions=(--seen-instructions "$DDN/instruction_train_check.json"
              --unseen-instructions "$DDN/instruction_val_check.json")
common=(--seed "$SEED" --jobs "$JOBS" --quiet "${instructions[@]}")
kb="$WORK/expert_kb.sqlite"

step() { printf '\n== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

# A folder that holds a finished evaluation needs nothing; one that holds a partial one is
# continued with --resume; otherwise it is run afresh.
source scripts/eval_into.sh

step "how close DDN's val instructions are to train"
python3 scripts/instruction_overlap.py --ddn "$DDN" --out "$RESULTS/instruction_overlap.json" >/dev/null
echo "$RESULTS/instruction_overlap.json"

step "expert knowledge base: $KB_EPISODES A* trajectories in the seen houses gen:0-199"
if [ ! -f "$kb" ]; then
  "$COGDDN" kb build --kb "$kb.tmp" --episodes "$KB_EPISODES" --seed "$SEED" --scenes 0-199 \
    --instructions "$DDN/instruction_train_check.json" --no-frames
  mv "$kb.tmp" "$kb"
else
  echo "$kb: done"
fi

step "main rows: Random, oracle, CogDDN; $EPISODES episodes per cell"
if [ -f "$WORK/main/table.json" ] && [ ${#resume[@]} -eq 0 ]; then echo "$WORK/main: done"; else
  "$COGDDN" eval --table --rows random,oracle,cogddn --episodes "$EPISODES" --kb "$kb" \
    "${common[@]}" "${resume[@]}" --out "$WORK/main"
fi

step "CogDDN with exact detections, on the main rows' episodes"
eval_into "$WORK/exact" --perception oracle --episodes-file "$WORK/main/episodes.json" \
  --kb "$kb" --label "CogDDN (builtin), exact detections" "${common[@]}"

# Learned perception (the detector trained on this simulator's frames, docs/perception.md): its
# own expert knowledge base, since retrieval uses only entries perceived as the run perceives.
for modality in rgb rgbd; do
  step "CogDDN with learned perception ($modality), on the main rows' episodes"
  lkb="$WORK/expert_kb_learned_$modality.sqlite"
  if [ ! -f "$lkb" ]; then
    "$COGDDN" kb build --kb "$lkb.tmp" --episodes "$KB_EPISODES" --seed "$SEED" --scenes 0-199 \
      --instructions "$DDN/instruction_train_check.json" --no-frames \
      --perception learned --modality "$modality"
    mv "$lkb.tmp" "$lkb"
  fi
  eval_into "$WORK/learned-$modality" --perception learned --modality "$modality" \
    --episodes-file "$WORK/main/episodes.json" --kb "$lkb" \
    --label "CogDDN (builtin), learned detector ($modality)" "${common[@]}"
done

step "ablations: $ABLATION_EPISODES episodes per cell"
if [ -f "$WORK/ablations/table.json" ] && [ ${#resume[@]} -eq 0 ]; then echo "$WORK/ablations: done"; else
  "$COGDDN" eval --table --rows cogddn,no-kb,exploit-sequences,no-reflection,memory-map,oracle-matcher \
    --episodes "$ABLATION_EPISODES" --kb "$kb" "${common[@]}" "${resume[@]}" --out "$WORK/ablations"
fi

step "reflection: $REFLECTION_ROUNDS rounds of $REFLECTION_EPISODES episodes per cell"
eval_into "$WORK/reflection" --reflection-rounds "$REFLECTION_ROUNDS" \
  --episodes "$REFLECTION_EPISODES" --kb "$kb" "${common[@]}"

step "real ProcTHOR houses: $REAL_EPISODES episodes, unseen instructions"
eval_into "$WORK/procthor" --cells unseen-unseen \
  --unseen-scenes "$PROCTHOR/houses/zhiyuan-gao_procthor/houses_20" \
  --asset-db "$PROCTHOR/databases/asset-database.json" --episodes "$REAL_EPISODES" --kb "$kb" \
  "${common[@]}"

step "results/ and the README"
python3 scripts/paper_table.py --work "$WORK" --results "$RESULTS" --readme "$README" \
  --wall-s $(( $(date +%s) - started ))
