#!/usr/bin/env bash
# One shard of an afmpc campaign, as one task of a Slurm array job (docs/scaling.md).
#   sbatch --array=0-$((K-1)) --export=ALL,AFMPC_SHARDS=K scripts/slurm/campaign.sbatch \
#     COMMAND SCENARIO OUT [afmpc options...]
# COMMAND is montecarlo or sweep; task I runs `afmpc COMMAND SCENARIO --shard I/K --out OUT ...`
# and writes OUT/partial-I-of-K.json. AFMPC names the afmpc binary (default: afmpc on PATH);
# AFMPC_SHARDS is K (default: the array's task count, for an array 0..K-1). submit.sh does all this.
#SBATCH --job-name=afmpc-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
if [[ $# -lt 3 || -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "campaign.sbatch: submit as an array job: sbatch --array=0-(K-1) campaign.sbatch COMMAND SCENARIO OUT [options]" >&2
  exit 2
fi
command=$1 scenario=$2 out=$3
shift 3
shards=${AFMPC_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?AFMPC_SHARDS is not set}}
exec "${AFMPC:-afmpc}" "$command" "$scenario" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out" "$@"
