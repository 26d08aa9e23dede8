#!/usr/bin/env bash
# Submits an afmpc campaign to Slurm: an array job of K shards, then a merge job that starts only
# when every shard has succeeded (--dependency=afterok). Prints the two job ids.
#   scripts/slurm/submit.sh [-k K] [-t TIME] [-p PARTITION] COMMAND SCENARIO OUT [afmpc options...]
#     K          shards (array tasks), default 16
#     TIME       wall-time limit per shard (sbatch --time), default 01:00:00
#     COMMAND    montecarlo or sweep; the options go to every shard (e.g. --draws 100000)
# The results are in OUT/merged; each job's log is OUT/slurm-<job>_<task>.out. AFMPC names the
# afmpc binary for the jobs (default: afmpc on PATH; an absolute path when nodes share the file
# system). OUT must be on a file system every node sees.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=16 time=01:00:00 partition=()
while getopts "k:t:p:" flag; do
  case "$flag" in
    k) shards=$OPTARG ;;
    t) time=$OPTARG ;;
    p) partition=(--partition "$OPTARG") ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [[ $# -lt 3 || ! "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: usage: submit.sh [-k K] [-t TIME] [-p PARTITION] COMMAND SCENARIO OUT [afmpc options...]" >&2
  exit 2
fi
command=$1 scenario=$2 out=$3
shift 3
mkdir -p "$out"
export AFMPC=${AFMPC:-afmpc} AFMPC_SHARDS=$shards
array=$(sbatch --parsable "${partition[@]}" --time "$time" --array "0-$((shards - 1))" \
  --output "$out/slurm-%A_%a.out" --export ALL "$here/campaign.sbatch" "$command" "$scenario" "$out" "$@")
array=${array%%;*}  # "id;cluster" on a multi-cluster site
merge=$(sbatch --parsable "${partition[@]}" --time "$time" --dependency "afterok:$array" \
  --output "$out/slurm-%j.out" --export ALL "$here/merge.sbatch" "$out" "$shards")
echo "array job $array ($shards shards), merge job ${merge%%;*} (after all succeed)"
