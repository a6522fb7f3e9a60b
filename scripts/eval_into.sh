# Sourced by the study scripts (paper_table.sh, reflection_study.sh):
#   eval_into OUT ARGS...   runs "$COGDDN eval ARGS --out OUT", unless OUT already holds a
#                           finished evaluation; a partial one is continued with --resume
#                           when the calling script was started with --resume (its
#                           `resume` array is non-empty).
eval_into() {
  local out=$1; shift
  if [ -f "$out/summary.json" ] && grep -q '"complete": true' "$out/summary.json"; then
    echo "$out: done"
    return
  fi
  local again=()
  [ ${#resume[@]} -gt 0 ] && [ -f "$out/eval.json" ] && again=(--resume)
  "$COGDDN" eval "$@" "${again[@]}" --out "$out"
}
