#!/usr/bin/env bash
# A sharded evaluation on a real single-node Slurm (Debian's slurm-wlm and munge), started
# here in a private folder on free ports and stopped at the end: scripts/slurm/submit_eval.sh
# runs a 2-task array and the dependent merge, and the merged results equal one process's.
# Where Slurm cannot start the test fails when CI is set, and is skipped (77) otherwise.
set -euo pipefail
exe=${COGDDN_EXE:?set COGDDN_EXE to the cogddn program}
root="$(cd "$(dirname "$0")/../.." && pwd)"
skip() {
  echo "slurm test: $*" >&2
  if [ -n "${CI:-}" ]; then exit 1; fi
  exit 77
}
for p in slurmctld slurmd sbatch sinfo munged mungekey; do
  command -v "$p" >/dev/null || skip "$p not installed (apt-get install slurm-wlm munge)"
done
d=$(mktemp -d /tmp/cogddn-slurm-XXXXXX)
cleanup() {
  for f in slurmd slurmctld munged; do
    [ -f "$d/$f.pid" ] && kill "$(cat "$d/$f.pid")" 2>/dev/null || true
  done
  sleep 0.5
  for f in slurmd slurmctld munged; do
    [ -f "$d/$f.pid" ] && kill -9 "$(cat "$d/$f.pid")" 2>/dev/null || true
  done
  rm -rf "$d"
}
trap cleanup EXIT
mkdir -p "$d/state" "$d/spool" "$d/log"
host=$(hostname -s)
port=$((20000 + $$ % 20000))
mungekey -c -k "$d/munge.key" >/dev/null
chmod 600 "$d/munge.key"
munged --key-file="$d/munge.key" --socket="$d/munge.socket" --pid-file="$d/munged.pid" \
  --log-file="$d/log/munged.log" --seed-file="$d/munge.seed" -f ||
  skip "munged did not start: $(cat "$d/log/munged.log" 2>/dev/null)"
cat > "$d/slurm.conf" <<CONF
ClusterName=cogddn-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$d/slurm.conf"
setsid slurmctld -D -f "$SLURM_CONF" >"$d/log/ctld.out" 2>&1 &
setsid slurmd -D -f "$SLURM_CONF" -N "$host" >"$d/log/d.out" 2>&1 &
for _ in $(seq 60); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  sleep 0.5
done
[ "$(sinfo -h -o %t 2>/dev/null)" = idle ] ||
  skip "the node did not come up: $(tail -5 "$d/log/slurmctld.log" "$d/log/slurmd.log" 2>&1)"
echo "slurm up on $host:$port"

args=(--cells unseen-unseen --episodes 4 --max-steps 10 --primitives --seed 3 --jobs 1)
LP_NUM_THREADS=1 "$exe" eval "${args[@]}" --quiet --out "$d/single" >/dev/null
"$root/scripts/slurm/submit_eval.sh" --shards 2 --out "$d/sharded" --cogddn "$exe" --wait \
  -- "${args[@]}"
python3 - "$d/single" "$d/sharded/merged" <<'PY'
import json, sys
single, merged = sys.argv[1], sys.argv[2]
a, b = (json.load(open(f"{d}/summary.json")) for d in (single, merged))
assert a["cells"] == b["cells"], ("cells differ", a["cells"], b["cells"])
assert b["episodes"] == 4 and b["complete"], b
lines = lambda d: sorted(open(f"{d}/results.jsonl").read().splitlines())
assert lines(single) == lines(merged), "results differ"
print("merged summary equals the single run:", json.dumps(b["cells"]["unseen-unseen"]["nsr"]))
PY
for i in 0 1; do grep -q . "$d/sharded/shard_$i/results.jsonl" || { echo "shard $i empty"; exit 1; }; done
echo "slurm test passed"
