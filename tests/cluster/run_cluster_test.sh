#!/usr/bin/env bash
# The Slurm job array on a real Slurm (docs/cluster.md): a one-node cluster on this machine
# (loopback only, its own munged, slurmctld and slurmd, all in a temporary folder), the
# experiment `behaviours --trials 2` submitted with tools/slurm/submit.sh as 4 shards after a
# training job and before the aggregation job, its tables compared byte for byte (cmp) with a
# single-process run; then one shard is cancelled mid-run (scancel), the aggregation must list
# its missing trials (exit 4), the shard is resubmitted alone and the tables aggregated again must
# be the same bytes. The daemons are stopped at the end, whatever happens.
#
# usage: tests/cluster/run_cluster_test.sh [BUILD_DIR]    (make test-cluster)
#   CLUSTER_TEST_DURATION   simulated seconds per trial (default 20, to keep the test short; ""
#                           for the experiment's own durations, about 4 times longer)
# Installs Debian's slurm-wlm and munge if they are missing (apt-get, through sudo if not root).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
sarnwalk=$build/sarnwalk
duration=${CLUSTER_TEST_DURATION-20}
start_time=$(date +%s)
say() { echo "cluster test [$(($(date +%s) - start_time)) s]: $*"; }
fail() { say "FAIL: $*"; exit 1; }

[ -x "$sarnwalk" ] || fail "no sarnwalk at $sarnwalk (build it first)"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
   ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  say "installing slurm-wlm and munge"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    slurm-wlm munge >/dev/null
fi

tmp=$(mktemp -d /tmp/sarnwalk-cluster.XXXXXX)
chmod 755 "$tmp"
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
stop_daemons() {
  local status=$?
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    if [ -s "$pidfile" ]; then
      local pid
      pid=$(cat "$pidfile")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
  done
  if [ "$status" -ne 0 ]; then
    for log in "$tmp"/log/*.log "$tmp"/out/logs/*.out; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$tmp"
}
trap stop_daemons EXIT

# munge: a key of its own and a socket in the temporary folder (the system's munged is left alone)
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --force --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" \
  --seed-file="$tmp/munge/munged.seed"

# one node, this machine, on loopback; no accounting; ports picked at random
port=$((20000 + RANDOM % 20000))
user=$(id -un)
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=sarnwalk-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool/%n
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
KillWait=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up: $(sinfo 2>&1)"
say "slurm $(sinfo -V | cut -d' ' -f2) up: one node, 2 CPUs, port $port"

# waits until the jobs $@ (ids) have left the queue; fails unless every one COMPLETED
wait_jobs() {
  for _ in $(seq 1800); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && break
    sleep 1
  done
  local states
  states=$(for id in "$@"; do scontrol -o show job "$id"; done |
    grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' ')
  echo "$states" | grep -qv 'JobState=COMPLETED' && fail "jobs $*:$states"
  return 0
}

args=(behaviours --trials 2 --no-plot)
[ -n "$duration" ] && args+=(--duration "$duration")
out=$tmp/out
cd "$tmp"  # the jobs' working folder: nothing of the source tree is written

say "submitting ${args[*]} as 4 shards (train -> array -> aggregate)"
ids=$(bash "$root/tools/slurm/submit.sh" --shards 4 --out "$out" --sarnwalk "$sarnwalk" \
  --kinds sarn -- "${args[@]}")
echo "$ids"
train=$(echo "$ids" | awk '/^train/ {print $2}')
array=$(echo "$ids" | awk '/^array/ {print $2}')
aggregate=$(echo "$ids" | awk '/^aggregate/ {print $2}')
wait_jobs "$train" "$array" "$aggregate"
say "array and aggregation done: $(ls "$out"/records/*.json | wc -l) records"

model=(--model "$out/models/sarn/forward_models.json")
say "single-process run"
"$sarnwalk" experiment "${args[@]}" --jobs 2 --out "$tmp/single" "${model[@]}" >/dev/null \
  2>"$tmp/log/single.log"
for table in trials.csv conditions.json; do
  cmp "$out/$table" "$tmp/single/$table" || fail "$table of the array differs from the single run"
done
say "trials.csv and conditions.json of the array = those of the single-process run (cmp)"

# shard 1 killed mid-run: its records deleted, the shard resubmitted alone, cancelled once it has
# written a record; the aggregation then lists the missing trials
before=$(ls "$out"/records/*.json | wc -l)
# shard 1's trials: trial i of the plan belongs to shard i mod 4, trials.csv lists the plan in order
awk -F, 'NR > 1 && (NR - 2) % 4 == 1 {print $1}' "$out/trials.csv" >"$tmp/shard1.ids"
mine=$(wc -l <"$tmp/shard1.ids")
[ "$mine" -gt 1 ] || fail "shard 1 of 4 has $mine trials"
say "deleting the $mine records of shard 1/4, resubmitting it alone and cancelling it mid-run"
while read -r id; do rm "$out/records/$id.json"; done <"$tmp/shard1.ids"
cp "$out/trials.csv" "$tmp/trials.csv.first"
cp "$out/conditions.json" "$tmp/conditions.json.first"
shard_args=("$sarnwalk" "$out" 4 "${args[@]}" "${model[@]}")
job=$(sbatch --parsable --array=1 --cpus-per-task=1 --output="$out/logs/again-%A_%a.out" \
  "$root/tools/slurm/shard.sbatch" "${shard_args[@]}")
cancelled=no
for _ in $(seq 600); do
  n=$(ls "$out"/records/*.json | wc -l)
  if [ "$n" -gt $((before - mine)) ]; then
    if [ -n "$(squeue -h -j "$job")" ]; then scancel "$job"; cancelled=yes; fi
    break
  fi
  sleep 0.1
done
for _ in $(seq 3000); do [ -z "$(squeue -h -j "$job")" ] && break; sleep 0.2; done
left=$(ls "$out"/records/*.json | wc -l)
say "shard 1 resubmitted (job $job), cancelled mid-run: $cancelled ($left of $before records)"
if [ "$cancelled" = yes ] && [ "$left" -lt "$before" ]; then
  status=0
  "$sarnwalk" experiment "${args[@]}" --out "$out" --aggregate "${model[@]}" >/dev/null \
    2>"$tmp/log/incomplete.log" || status=$?
  [ "$status" -eq 4 ] || fail "aggregating an incomplete folder exited $status, not 4"
  grep -q "trials have no record" "$tmp/log/incomplete.log" || fail "no list of missing trials"
  missing=$(grep -c '^  ' "$tmp/log/incomplete.log")
  [ "$missing" -eq $((before - left)) ] || fail "$missing trials listed, $((before - left)) missing"
  say "the aggregation of the incomplete folder exits 4 and lists the $missing missing trials"
  cmp -s "$out/trials.csv" "$tmp/trials.csv.first" || fail "an incomplete aggregation wrote tables"
fi
job=$(sbatch --parsable --array=1 --output="$out/logs/again2-%A_%a.out" \
  "$root/tools/slurm/shard.sbatch" "${shard_args[@]}")
agg=$(sbatch --parsable --dependency="afterok:$job" --output="$out/logs/aggregate2-%j.out" \
  "$root/tools/slurm/aggregate.sbatch" "$sarnwalk" "$out" "${args[@]}" "${model[@]}")
wait_jobs "$job" "$agg"
[ "$(ls "$out"/records/*.json | wc -l)" -eq "$before" ] || fail "the records are not complete"
ls "$out"/records | grep -q '\.tmp\.' && fail "temporary files left in the records folder"
for table in trials.csv conditions.json; do
  cmp "$out/$table" "$tmp/single/$table" || fail "$table after the resubmission differs"
done
say "resubmitted shard completed the set; the tables again = the single-process run (cmp)"
say "PASS in $(($(date +%s) - start_time)) s"
