#!/usr/bin/env bash
# Does the analytic process pay? (issue 21, docs/knowledge_base.md). From nothing:
#   1. DDN's train instructions split by sorted position: every fifth is the development
#      split (chosen on, never learned from), the rest are the training instructions;
#   2. the expert knowledge base from A* trajectories in the training houses gen:0-149;
#   3. the unseen-scenes x unseen-instructions episodes (gen:100000-100199, DDN's val), whose
#      SHA-256 (of the file's episodes list as canonical JSON, so the paths it names do not
#      matter) must equal results/reflection_study/episodes.sha256, committed before they
#      were first run; evaluated with the expert base: "before";
#   4. ROUNDS reflection rounds of fresh episodes in the training houses with the training
#      instructions, each starting from the base the last one left (the base grows by the
#      analytic process's entries), each followed by the same unseen episodes with the base
#      as it then is: the reflection curve; the last of them is "after";
#   5. the same unseen episodes without the knowledge base (--kb-use none): the fast-path
#      ablation;
#   6. paired comparisons (cogddn report compare): after against before, after against no
#      knowledge base;
#   7. the lesson ablations: the last base again with holder lessons, calibrated stopping or
#      calibrated reach off, each paired against after (reported, never chosen on); then
#      scripts/reflection_study.py writes results/reflection_study/ and the README's section.
#
#   scripts/reflection_study.sh             # from scratch (about 50 minutes on 2 cores)
#   scripts/reflection_study.sh --resume    # continue where it stopped
#   DEV=1 scripts/reflection_study.sh       # the development run: the same rounds, evaluated
#                                           # on gen:150-199 with the development split
#   DEV=1 DEV_SCENES=gen:100200-100249 scripts/reflection_study.sh
#                                           # ... on houses the detector never trained on
#                                           # (it trained on gen:0-199) and the study never
#                                           # reports: their approaches fail as the unseen ones'
#   TRAIN_SEED=121 scripts/reflection_study.sh
#                                           # another draw of the rounds' training episodes
#                                           # (SEED still draws the expert base and the test),
#                                           # listed under the main study in the README
#
# Needs a built cogddn and DDN's instruction files (DDN=..., by default ../shared/data/ddn).
set -euo pipefail
cd "$(dirname "$0")/.."

COGDDN=${COGDDN:-build/cli/cogddn}
DDN=${DDN:-../shared/data/ddn}
RESULTS=${RESULTS:-results/reflection_study}
WORK=${WORK:-results/work/reflection_study}
JOBS=${JOBS:-2}
ROUNDS=${ROUNDS:-5}
TRAIN_EPISODES=${TRAIN_EPISODES:-200}  # per reflection round
TEST_EPISODES=${TEST_EPISODES:-800}
KB_EPISODES=${KB_EPISODES:-300}
SEED=${SEED:-21}
TRAIN_SEED=${TRAIN_SEED:-$SEED}  # round r draws its training episodes with TRAIN_SEED + r
AGENT=(--perception learned --modality rgb ${AGENT_FLAGS:-})
TRAIN_SCENES=gen:0-149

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
if [ -n "${DEV:-}" ]; then
  DEV_SCENES=${DEV_SCENES:-gen:150-199}
  WORK=${WORK%/}-dev
  [ "$DEV_SCENES" = gen:150-199 ] || WORK=$WORK-${DEV_SCENES//[:]/-}
  TEST=(--cells seen-seen --seen-scenes "$DEV_SCENES" --seen-instructions "$WORK/instructions_dev.json")
else
  TEST=(--cells unseen-unseen --unseen-instructions "$DDN/instruction_val_check.json")
fi
# One demand matcher for every evaluation: trained on the training instructions.
MATCHER=(--train-instructions "$WORK/instructions_train.json")
mkdir -p "$WORK" "$RESULTS"
# The commit of this tree, whose agent $COGDDN should be; kept from the first run on resume.
[ -f "$WORK/agent_commit" ] ||
  echo "$(git rev-parse --short=7 HEAD)$(git diff --quiet HEAD -- core sim cli || echo ' (dirty)')" \
    > "$WORK/agent_commit"
started=$(date +%s)
step() { printf '\n== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

# A finished evaluation is kept, a partial one continued with --resume, else run afresh;
# every one with the study's agent and matcher.
source scripts/eval_into.sh
study_eval() {
  local out=$1; shift
  eval_into "$out" "$@" "${AGENT[@]}" "${MATCHER[@]}" --jobs "$JOBS" --quiet
}

step "instruction splits: every fifth of DDN's sorted train instructions is the development split"
python3 - "$DDN/instruction_train_check.json" "$WORK" <<'PY'
import json, sys
source, work = sys.argv[1:]
d = json.load(open(source))
keys = sorted(d)
for name, keep in (("dev", lambda i: i % 5 == 0), ("train", lambda i: i % 5 != 0)):
    part = {k: d[k] for i, k in enumerate(keys) if keep(i)}
    json.dump(part, open(f"{work}/instructions_{name}.json", "w"), indent=1)
    print(f"{work}/instructions_{name}.json: {len(part)} instructions")
PY

step "expert knowledge base: $KB_EPISODES A* trajectories in $TRAIN_SCENES"
if [ ! -f "$WORK/kb_0.sqlite" ]; then
  "$COGDDN" kb build --kb "$WORK/kb_0.tmp.sqlite" --episodes "$KB_EPISODES" --seed "$SEED" \
    --scenes 0-149 --instructions "$WORK/instructions_train.json" --no-frames "${AGENT[@]}"
  mv "$WORK/kb_0.tmp.sqlite" "$WORK/kb_0.sqlite"
else
  echo "$WORK/kb_0.sqlite: done"
fi

step "before: $TEST_EPISODES test episodes with the expert base"
study_eval "$WORK/test_0" "${TEST[@]}" --episodes "$TEST_EPISODES" --seed "$SEED" \
  --episodes-out "$WORK/test_episodes.json" --kb "$WORK/kb_0.sqlite" --label "before reflection"
if [ -z "${DEV:-}" ]; then
  # Report against the episodes committed before the work was measured, or not at all.
  got=$(python3 -c 'import hashlib, json, sys
episodes = json.load(open(sys.argv[1]))["episodes"]
print(hashlib.sha256(json.dumps(episodes, sort_keys=True, separators=(",", ":")).encode()).hexdigest())
' "$WORK/test_episodes.json")
  want=$(cut -d' ' -f1 "$RESULTS/episodes.sha256")
  [ "$got" = "$want" ] || {
    echo "$0: $WORK/test_episodes.json is $got, not the committed $want" >&2; exit 1; }
fi

for round in $(seq 1 "$ROUNDS"); do
  step "reflection round $round/$ROUNDS: $TRAIN_EPISODES episodes in $TRAIN_SCENES, then the test"
  study_eval "$WORK/train_$round" --cells seen-seen --seen-scenes "$TRAIN_SCENES" \
    --seen-instructions "$WORK/instructions_train.json" --episodes "$TRAIN_EPISODES" \
    --seed "$((TRAIN_SEED + round))" --kb "$WORK/kb_$((round - 1)).sqlite" --label "round $round"
  [ -f "$WORK/kb_$round.sqlite" ] || cp "$WORK/train_$round/kb.sqlite" "$WORK/kb_$round.sqlite"
  study_eval "$WORK/test_$round" "${TEST[@]}" --episodes-file "$WORK/test_episodes.json" \
    --kb "$WORK/kb_$round.sqlite" --label "after round $round"
done

step "the fast-path ablation: the test episodes without the knowledge base"
study_eval "$WORK/test_no_kb" "${TEST[@]}" --episodes-file "$WORK/test_episodes.json" \
  --kb-use none --label "no knowledge base"

step "paired comparisons"
"$COGDDN" report compare "$WORK/test_0" "$WORK/test_$ROUNDS" --before-label before \
  --after-label "after $ROUNDS rounds" -o "$WORK/compare_rounds" > /dev/null
"$COGDDN" report compare "$WORK/test_no_kb" "$WORK/test_$ROUNDS" \
  --before-label "no knowledge base" --after-label "after $ROUNDS rounds" \
  -o "$WORK/compare_no_kb" > /dev/null
[ -n "${DEV:-}" ] && { cat "$WORK/compare_rounds/compare.md"; exit 0; }

# Reported, never chosen on: what each lesson of the analytic process adds to the last base
# (the list is LESSONS in scripts/reflection_study.py, which also writes their rows).
step "lesson ablations: after $ROUNDS rounds, one lesson off at a time"
lessons=$(python3 scripts/reflection_study.py --lessons)
while read -r name switch off <&3; do
  study_eval "$WORK/test_${ROUNDS}_no_$name" "${TEST[@]}" --episodes-file "$WORK/test_episodes.json" \
    --kb "$WORK/kb_$ROUNDS.sqlite" "$switch" "$off" --label "after $ROUNDS rounds without $name"
  "$COGDDN" report compare "$WORK/test_${ROUNDS}_no_$name" "$WORK/test_$ROUNDS" \
    --before-label "without $name" --after-label "after $ROUNDS rounds" \
    -o "$WORK/compare_no_$name" > /dev/null
done 3<<< "$lessons"

step "results/ and the README"
replicate=()  # another draw of the training episodes is listed under the main study
[ "$TRAIN_SEED" = "$SEED" ] || replicate=(--replicate "train_seed_$TRAIN_SEED")
python3 scripts/reflection_study.py --work "$WORK" --results "$RESULTS" --rounds "$ROUNDS" \
  --minutes "$(( ($(date +%s) - started + 59) / 60 ))" --train-seed "$TRAIN_SEED" "${replicate[@]}"
