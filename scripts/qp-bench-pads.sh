#!/usr/bin/env bash
# Median solve time of a QP dump file with ASLR off, averaged over five stack positions.
# Usage: scripts/qp-bench-pads.sh FILE [cold|warm] [BINARY]
#   (default mode cold, default binary build/test/bin/afmpc, the test command's build).
# Why: the time of one process depends on where its stack and heap land (4K aliasing; see
# docs/qp-solver.md, "What was tried"), so single runs of two binaries are not comparable. With
# `setarch -R` the placement is fixed, and environment pads of 0-64 bytes move the stack.
set -euo pipefail
file=${1:?usage: qp-bench-pads.sh FILE [cold|warm] [BINARY]}
mode=${2:-cold}
bin=${3:-build/test/bin/afmpc}
[[ "$mode" == cold || "$mode" == warm ]] || { echo "qp-bench-pads.sh: mode must be cold or warm" >&2; exit 2; }
total=0
values=""
for pad in 0 16 32 48 64; do
  v=$(PADVAR=$(head -c "$pad" /dev/zero | tr '\0' x) setarch -R "$bin" qp bench "$file" --"$mode" --reps 10 |
    sed -n 's/.*median \([0-9.]*\).*/\1/p')
  values="$values $v"
  total=$(awk -v a="$total" -v b="$v" 'BEGIN { print a + b }')
done
awk -v t="$total" -v f="$file" -v m="$mode" -v vs="$values" \
  'BEGIN { printf "%s %s: mean of medians %.3f us (pads 0-64 B:%s)\n", f, m, t / 5, vs }'
