#!/usr/bin/env bash
# `mechsim sweep --slurm --wait` on a real one-node Slurm cluster on localhost: munged, slurmctld and
# slurmd (Debian's munge and slurm-wlm) are started with a configuration written into WORK, a 3-task
# array sweep is submitted, waited for and collected, and its cases table is compared with a local
# run of the same sweep (every column but the wall time). The daemons are stopped by their process
# ids at the end, also on failure or time-out. Skips (exit 77) only if the Slurm or munge binaries
# are absent. Usage: sweep_slurm_test.sh MECHSIM FIXTURE_PLUGIN_DIR WORK
set -euo pipefail
mechsim=$(realpath "$1") plugins=$(realpath "$2") work=$(realpath -m "$3")
for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
  if ! command -v "$tool" >/dev/null 2>&1 && [[ ! -x /usr/sbin/$tool ]]; then
    echo "SKIP: '$tool' is not installed (Debian: apt-get install slurm-wlm munge)"
    exit 77
  fi
done
export PATH=$PATH:/usr/sbin
rm -rf "$work" && mkdir -p "$work"/{state,spool,munge} && cd "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
# The whole test, daemons included, ends within 100 s (the watchdog's sleep ends with it, so that no
# process holds the test's output open).
(
  trap 'kill "$sleeper" 2>/dev/null; exit 0' TERM
  sleep 100 & sleeper=$!
  wait "$sleeper"
  echo "FAIL: time-out after 100 s" >&2
  kill -TERM $$
) & pids+=($!)

# munge with its own key and socket.
mungekey --create --keyfile="$work/munge/munge.key" --force
chmod 600 "$work/munge/munge.key"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" &
pids+=($!)

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cat > slurm.conf <<CONF
ClusterName=mechsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
touch cgroup.conf
export SLURM_CONF=$work/slurm.conf
for _ in $(seq 50); do [[ -S $work/munge/socket ]] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" > slurmctld.out 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > slurmd.out 2>&1 & pids+=($!)
up=0
for _ in $(seq 100); do
  if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then up=1; break; fi
  sleep 0.2
done
if ((up == 0)); then
  echo "FAIL: the node did not come up; sinfo: $(sinfo 2>&1 || true)"
  tail -n 20 slurmctld.log slurmd.log slurmctld.out slurmd.out 2>/dev/null || true
  exit 1
fi

# 6 cases over 3 array tasks, and the same sweep run locally in another folder.
cat > base.yaml <<'YAML'
experiment: {stop: 1, step: 0.25}
components:
  - {name: src, kind: fixture.source, parameters: {slope: 1, phase: 0.3}}
  - {name: g, kind: fixture.gain, parameters: {k: 1}}
connections: [src.out -> g.in]
YAML
cat > sweep.yaml <<'YAML'
scenario: base.yaml
vary:
  - {set: src.slope, values: [1, 2, 3]}
  - {set: g.k, uniform: [-1, 1]}
samples: 2
seed: 9
metrics:
  - {name: rms_out, rms: g.out}
  - {name: final_y1, final: g.y1}
output: slurm.h5
YAML
mkdir local && cp base.yaml sweep.yaml local/
if ! "$mechsim" sweep sweep.yaml --slurm --array-size 3 --wait --summary-csv slurm.csv --plugin-path "$plugins"; then
  echo "FAIL: the Slurm sweep failed"
  cat slurm.h5.cases/slurm-*.out 2>/dev/null || true
  tail -n 20 slurmctld.log slurmd.log 2>/dev/null || true
  exit 1
fi
tasks=$(ls slurm.h5.cases/slurm-*_*.out | wc -l)
(cd local && "$mechsim" sweep sweep.yaml --jobs 2 --summary-csv local.csv --plugin-path "$plugins" --quiet)
# Columns: case, src.slope, g.k, status, message, wall_time [s], rms_out, final_y1.
strip() { cut -d, -f1-5,7- "$1"; }
if [[ $tasks -ne 3 ]]; then echo "FAIL: $tasks array task logs, expected 3"; exit 1; fi
if [[ $(wc -l < slurm.csv) -ne 7 ]] || grep -qv ',ok,' <(tail -n +2 slurm.csv); then
  echo "FAIL: not 6 ok cases:"; cat slurm.csv; exit 1
fi
if ! diff <(strip slurm.csv) <(strip local/local.csv); then echo "FAIL: the Slurm and local results differ"; exit 1; fi
echo "PASS: 6 cases in 3 Slurm array tasks, identical to the local run"
