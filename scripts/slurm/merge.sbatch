#!/usr/bin/env bash
# The merge of an afmpc campaign's K shards, run after the array job (docs/scaling.md):
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT K [merge options...]
# merges OUT/partial-0-of-K.json .. OUT/partial-(K-1)-of-K.json into OUT/merged (afmpc merge
# refuses a missing, repeated or foreign shard). AFMPC names the afmpc binary.
#SBATCH --job-name=afmpc-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "merge.sbatch: usage: sbatch merge.sbatch OUT K [merge options...]" >&2
  exit 2
fi
out=$1 shards=$2
shift 2
partials=()
for ((i = 0; i < shards; i++)); do partials+=("$out/partial-$i-of-$shards.json"); done
exec "${AFMPC:-afmpc}" merge "${partials[@]}" --out "$out/merged" "$@"
