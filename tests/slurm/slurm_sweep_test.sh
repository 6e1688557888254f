#!/usr/bin/env bash
# A sweep on a real Slurm: a single-node cluster from Debian's slurm-wlm and munge (slurmctld
# and slurmd on loopback, configured in a temporary directory), a job array over a small
# manifest through deploy/slurm/lucent-sweep.sbatch. Checks that every line but the one made to
# fail was written once, that the tasks' reports name every line once with its status, and
# that the second run of the sweep bakes nothing (the tasks share the bake cache).
#   tests/slurm/slurm_sweep_test.sh LUCENT_BINARY ASSETS_DIR
set -euo pipefail
lucent=$(realpath "$1") assets=$(realpath "$2")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/lucent-slurm.XXXXXX)
daemons=()
cleanup() {
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
# The process id a daemon wrote to its pid file, once it has.
daemon() {
  for _ in $(seq 100); do [[ -s $1 ]] && break; sleep 0.1; done
  daemons+=("$(cat "$1")")
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; cat "$work"/log/* "$work"/sweep/*.log 2>/dev/null | tail -40 >&2; exit 1; }

mkdir -p "$work"/{state,spool,log,munge,sweep}
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
/usr/sbin/munged -f --key-file="$work/munge/munge.key" --socket="$work/munge/socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed"
daemon "$work/munge/munged.pid"

# Ports from the process id, so that two runs on one machine do not meet.
port=$((20000 + ($$ % 20000) * 2))
cpus=$(nproc)
cat >"$work/slurm.conf" <<CONF
ClusterName=lucent-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=4000 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF"
daemon "$work/slurmctld.pid"
/usr/sbin/slurmd -f "$SLURM_CONF"
daemon "$work/slurmd.pid"
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t | grep -q idle || fail "the node did not come up"

# Five lines, the fourth made to fail; every line bakes a thickness map.
manifest=$work/sweep/sweep.jsonl
for i in 0 1 2 3 4; do
  model=$assets/Box/Box.glb
  [[ $i == 3 ]] && model=$work/nowhere.glb
  echo "{\"output\": \"o$i.png\", \"scene\": {\"model\": {\"uri\": \"$model\"}, \"camera\": {\"frame\": {\"azimuth\": $((i * 40))}},
    \"materials\": [{\"match\": \"*\", \"translucency\": {\"thickness\": {\"bake\": {\"samples\": 8, \"resolution\": 64}}}}],
    \"output\": {\"width\": 48, \"height\": 48}}}" | tr -d '\n'
  echo
done >"$manifest"

# LUCENT through a wrapper, as "apptainer exec lucent.sif lucent" runs it (deploy/container/lucent.def).
sweep() {  # $1: the output directory; the tasks' logs are sweep/<dir>-<task>.log
  LUCENT="env LUCENT_WRAPPED=1 $lucent" LUCENT_CACHE_DIR=$work/cache sbatch --wait --array=0-2 --cpus-per-task=1 --chdir="$work/sweep" --export=ALL \
    --output="$work/sweep/$1-%a.log" "$root/deploy/slurm/lucent-sweep.sbatch" "$manifest" "$work/sweep/$1" -v >/dev/null || true
}
sweep first
for i in 0 1 2 4; do [[ -s $work/sweep/first/o$i.png ]] || fail "o$i.png was not written"; done
[[ ! -e $work/sweep/first/o3.png ]] || fail "o3.png was written"
reports=$(cat "$work"/sweep/first/lucent-report-{0,1,2}-of-3.jsonl)
[[ $(grep -c '"status":"written"' <<<"$reports") == 4 ]] || fail "reports: $reports"
[[ $(grep -c '"status":"invalid"' <<<"$reports") == 1 ]] || fail "reports: $reports"
grep -q 'sweep.jsonl:4: .*nowhere.glb: no such file' <<<"$reports" || fail "the failed line's error: $reports"
for line in 1 2 3 4 5; do [[ $(grep -c "sweep.jsonl:$line\"" <<<"$reports") == 1 ]] || fail "line $line is not in one report"; done
grep -q "shard 1/3: " "$work"/sweep/first-1.log || fail "no summary line"

sweep second
cmp -s "$work/sweep/first/o2.png" "$work/sweep/second/o2.png" || fail "the second run's image differs"
if grep -h "materials needed a bake" "$work"/sweep/second-*.log | grep -q " baked"; then fail "the second run baked"; fi
# Each task reads the cache once; a second line of the same model in one task reuses its bake.
[[ $(grep -h "from the cache" "$work"/sweep/second-*.log | wc -l) == 3 ]] || fail "each of the second run's tasks did not read the cache"
echo "PASS: a 3-task job array on a real Slurm rendered 4 of 5 lines, reported all 5, and its second run baked nothing"
