#!/usr/bin/env bash
# The Slurm job scripts (scripts/slurm/) on a real, throwaway single-node cluster: munged,
# slurmctld and slurmd on this machine, configured and kept in a temporary folder, stopped at exit.
# A Monte Carlo campaign and a sweep are each submitted as an array of shards plus a dependent
# merge job; the merged files must be byte-identical to the same campaign run locally in one go.
#   slurm_test.sh AFMPC_BINARY REPOSITORY_ROOT
# Exits 77 (skipped) only when the Slurm or munge programs are not installed
# (scripts/install-deps.sh test installs them), or when not run as root (slurmd needs it).
set -euo pipefail
afmpc=$(realpath "$1")
root=$(realpath "$2")
for program in munged mungekey slurmctld slurmd sbatch scontrol sinfo; do
  if ! command -v "$program" >/dev/null; then
    echo "slurm_test: SKIPPED: $program is not installed (Debian packages slurm-wlm and munge;" \
      "scripts/install-deps.sh test installs them)"
    exit 77
  fi
done

if [[ $(id -u) -ne 0 ]]; then
  echo "slurm_test: SKIPPED: slurmd launches jobs as root; run the test suite as root (CI does)"
  exit 77
fi

work=$(mktemp -d /tmp/afmpc-slurm.XXXXXX)
chmod 700 "$work"
stop_cluster() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [[ -s "$pidfile" ]] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 0.5
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [[ -s "$pidfile" ]] && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap stop_cluster EXIT
fail() {
  echo "slurm_test: FAILED: $*" >&2
  for log in "$work"/*.log "$work"/runs/*/slurm-*.out; do
    [[ -f "$log" ]] && { echo "---- $log" >&2; tail -n 20 "$log" >&2; }
  done
  exit 1
}

# A free TCP port on localhost (the ports of a real cluster may be taken, or another run's).
free_port() {
  local port
  for ((try = 0; try < 50; try++)); do
    port=$((20000 + RANDOM % 40000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
  fail "no free port found"
}

# ---- munge: its own key, socket, and files under $work
mkdir -m 700 "$work/munge"
mungekey --create --keyfile "$work/munge/munge.key" 2>/dev/null || fail "mungekey could not create a key"
munged --force --key-file "$work/munge/munge.key" --socket "$work/munge/munge.socket" \
  --pid-file "$work/munged.pid" --log-file "$work/munged.log" --seed-file "$work/munge/seed" ||
  fail "munged did not start"

# ---- slurm: one node, this host, 2 CPUs
host=$(hostname -s)
mkdir -p "$work/state" "$work/spool" "$work/runs"
cat >"$work/slurm.conf" <<CONF
ClusterName=afmpc-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for ((i = 0; i < 100; i++)); do
  state=$(sinfo -h -N -o %T 2>/dev/null || true)
  [[ "$state" == idle* ]] && break
  sleep 0.2
done
[[ "$state" == idle* ]] || fail "the node is not idle after 20 s (state '$state')"

# Waits for job $1 to end; fails unless it completed.
wait_job() {
  local state=""
  for ((i = 0; i < 600; i++)); do
    state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' ')
    case "$state" in
      "COMPLETED ") return 0 ;;
      *FAILED* | *CANCELLED* | *TIMEOUT* | *NODE_FAIL* | *OUT_OF_MEMORY*) fail "job $1 ended $state" ;;
    esac
    if scontrol show job "$1" 2>/dev/null | grep -q "Reason=DependencyNeverSatisfied"; then
      fail "job $1 will never start: a shard of its array failed"
    fi
    sleep 0.2
  done
  fail "job $1 did not end within 120 s (state $state)"
}

# Submits `$command $scenario` as $shards shards with scripts/slurm/submit.sh, waits, and compares
# the merged files with those of a local run of the whole campaign.
campaign() {
  local name=$1 shards=$2 command=$3 scenario=$4
  shift 4
  local out="$work/runs/$name"
  local ids
  ids=$(cd "$work" && AFMPC="$afmpc" "$root/scripts/slurm/submit.sh" -k "$shards" -t 5 -p test \
    "$command" "$scenario" "$out" "$@") || fail "submit.sh failed for $name"
  local array merge
  array=$(sed -n 's/^array job \([0-9]*\) .*/\1/p' <<<"$ids")
  merge=$(sed -n 's/.*merge job \([0-9]*\) .*/\1/p' <<<"$ids")
  wait_job "$array"
  wait_job "$merge"
  "$afmpc" "$command" "$scenario" --jobs 2 --out "$work/runs/$name-local" --no-plot "$@" >/dev/null
  local compared=0
  for file in montecarlo.json draws.csv sweep.csv sweep_summary.csv; do
    [[ -f "$work/runs/$name-local/$file" ]] || continue
    cmp "$work/runs/$name-local/$file" "$out/merged/$file" || fail "$name: $file differs from the local run"
    compared=$((compared + 1))
  done
  [[ $compared -eq 2 ]] || fail "$name: expected 2 result files, compared $compared"
  echo "slurm_test: $name: $shards shards on Slurm, merged = local run (byte-identical)"
}

e2="$root/scenarios/e2_tracking.yaml"
campaign montecarlo 4 montecarlo "$e2" --draws 8 --set 'monte_carlo={inertia_scale: {min: 0.8, max: 1.2}}'
campaign sweep 3 sweep "$e2" --draws 2 --controller mpc --controller do-afmpc \
  --set 'sweep={grid: [{key: mpc.horizon.initial, values: [5, 10, 15]}]}' \
  --set 'monte_carlo={mass_scale: {min: 0.9, max: 1.1}}'
echo "slurm_test: passed"
