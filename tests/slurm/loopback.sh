#!/usr/bin/env bash
# A real one-node Slurm cluster on 127.0.0.1: starts its own munged (own key and socket),
# slurmctld and slurmd with a slurm.conf for this host, submits tools/slurm/submit.sh (a 4-task
# shard array and the merge that depends on it), waits with a bounded timeout, checks the merged
# image against a single render of the same samples, and stops the daemons by their pids.
# Exit 77 (CTest: skipped, with the reason printed) where Slurm or munge is not installed.
#   tests/slurm/loopback.sh SPECTRACE_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
spectrace=$(realpath "$1") src=$(realpath "$2") work=$(realpath -m "$3")
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  if ! command -v "$tool" > /dev/null; then
    echo "SKIP: $tool not found: install slurm-wlm and munge (cmake/install-deps.sh does) to run the Slurm test"
    exit 77
  fi
done
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: the loopback cluster's daemons run as root here (CI runs as root)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"/{state,spool,run}
host=$(hostname -s)
port=$((20000 + $$ % 20000))  # two concurrent runs must not share ports
cat > "$work/slurm.conf" <<CONF
ClusterName=spectrace-loopback
SlurmctldHost=$host(127.0.0.1)
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=loopback Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
stop() {  # by their pids: TERM, up to 10 s to exit, then KILL
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [[ -f $pidfile ]] || continue
    local pid
    pid=$(cat "$pidfile")
    kill "$pid" 2> /dev/null || continue
    for ((i = 0; i < 20; ++i)); do kill -0 "$pid" 2> /dev/null || break; sleep 0.5; done
    kill -9 "$pid" 2> /dev/null || true
  done
}
trap stop EXIT
mungekey -c -k "$work/munge.key" -f
chmod 600 "$work/munge.key"
munged --force --key-file="$work/munge.key" --socket="$work/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge.seed"
slurmctld -f "$work/slurm.conf"
slurmd -f "$work/slurm.conf"
wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...
  local limit=$1 what=$2
  shift 2
  for ((i = 0; i < limit * 2; ++i)); do
    if "$@" > /dev/null 2>&1; then return 0; fi
    sleep 0.5
  done
  echo "FAIL: $what within $limit s" >&2
  tail -n 20 "$work"/*.log >&2 || true
  return 1
}
node_idle() { sinfo -h -o %t | grep -q idle; }
wait_for 60 "the node came up idle" node_idle
# The test render: small, with a sample count the shards split evenly.
scene=$src/scenes/phong-spheres.json
opts=(--width 48 --height 32 --spp 32 --kernel-cache "$work/kernels")
export SPECTRACE=$spectrace POCL_CACHE_DIR=$work/pocl
cd "$work"
"$src/tools/slurm/submit.sh" "$scene" 4 "$work/run" "$work/merged.exr" "${opts[@]}"
# Done when the queue is empty; a shard that failed leaves the merge pending for ever
# (DependencyNeverSatisfied): that ends the wait at once.
finished() {
  if squeue -h -o %r | grep -q DependencyNeverSatisfied; then scancel --user=root; return 0; fi
  [[ -z $(squeue -h) ]]
}
wait_for 240 "the shard array and the merge finished" finished
if [[ ! -f $work/merged.exr ]]; then
  echo "FAIL: no merged image; job output:" >&2
  cat "$work"/spectrace-*.out >&2 || true
  exit 1
fi
"$spectrace" render "$scene" "${opts[@]}" -o "$work/single.exr" --quiet > /dev/null
# The same samples: equal to float rounding (the single render's sums fold into double once at
# the end, the shards' each at their own end).
"$spectrace" compare "$work/merged.exr" "$work/single.exr" --json > "$work/compare.json"
python3 - "$work/compare.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
if not d["max_abs"] < 1e-5:
    sys.exit("FAIL: merged image differs from the single render by %g" % d["max_abs"])
print("PASS: 4 shards on Slurm, merged: max difference %g against one render" % d["max_abs"])
PY
