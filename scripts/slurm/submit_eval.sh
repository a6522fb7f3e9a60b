#!/usr/bin/env bash
# A `cogddn eval` spread over a Slurm cluster: a job array of N shard tasks (`--shard i/N`,
# each in OUT/shard_i) and a merge job that runs when every shard succeeded
# (`cogddn report merge` into OUT/merged: the summary one process would have written).
#
#   scripts/slurm/submit_eval.sh --shards 16 --out /scratch/eval -- \
#       --episodes 200 --seen-instructions ... --unseen-instructions ...
#
# Options: --cogddn PATH (default: cogddn on PATH), --sbatch "ARGS" (passed to both sbatch
# calls: partition, time, cpus), --wait (return when the merge job ended, with its status).
# Prints the array's and the merge's job ids. Reflection rounds cannot be sharded (cogddn
# eval refuses): run them unsharded, one job.
set -euo pipefail
shards="" out="" cogddn="cogddn" sbatch_args="" wait=0
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --cogddn) cogddn=$2; shift 2 ;;
    --sbatch) sbatch_args=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    *) echo "$0: unknown option $1 (options before --, cogddn eval's after)" >&2; exit 2 ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --shards N (a positive number) is required" >&2; exit 2; }
[ -n "$out" ] || { echo "$0: --out DIR is required" >&2; exit 2; }
for a in "$@"; do
  case "$a" in --out|--shard|--resume) echo "$0: $a is set by this script" >&2; exit 2 ;; esac
done
command -v sbatch >/dev/null || { echo "$0: sbatch not found: is this a Slurm login node?" >&2; exit 1; }
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
eval_args=$(printf ' %q' "$@")
task="$(printf '%q' "$cogddn") eval --shard \$SLURM_ARRAY_TASK_ID/$shards$eval_args --quiet --out $(printf '%q' "$out")/shard_\$SLURM_ARRAY_TASK_ID"
# shellcheck disable=SC2086
array=$(sbatch --parsable $sbatch_args --job-name=cogddn-eval --array=0-$((shards - 1)) \
  --output="$out/logs/shard_%a.log" --wrap "$task")
array=${array%%;*}
merge="$(printf '%q' "$cogddn") report merge $(printf '%q' "$out")/shard_*/results.jsonl -o $(printf '%q' "$out")/merged"
wait_flag=()
[ "$wait" = 1 ] && wait_flag=(--wait)
# shellcheck disable=SC2086
merged=$(sbatch --parsable $sbatch_args "${wait_flag[@]}" --job-name=cogddn-merge \
  --dependency=afterok:"$array" --kill-on-invalid-dep=yes --output="$out/logs/merge.log" \
  --wrap "$merge")
echo "shards: job $array (array 0-$((shards - 1))), merge: job ${merged%%;*}; summary in $out/merged/summary.json"
