#!/usr/bin/env bash
# E1-E4 stay bit for bit what they were before the flight-realistic simulation was added: runs
# `afmpc run` on the four paper scenarios and compares every trajectory CSV and metrics.json
# (its "version" line removed) with the SHA-256 digests in tests/data/paper_world/digests.sha256.
# A change that is meant to alter the paper world regenerates that file (see its README) and
# says why in its commit.
set -euo pipefail
afmpc=${1:?usage: paper_world_digest_test.sh PATH/TO/afmpc SOURCE_DIR}
source_dir=${2:?usage: paper_world_digest_test.sh PATH/TO/afmpc SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scenario in e1_horizon e2_tracking e3_disturbance e4_uncertainty; do
  "$afmpc" run "$source_dir/scenarios/$scenario.yaml" --out "$work/$scenario" --no-plot >/dev/null
  grep -v '"version"' "$work/$scenario/metrics.json" >"$work/$scenario/metrics.noversion.json"
done
cd "$work"
if ! sha256sum --quiet -c "$source_dir/tests/data/paper_world/digests.sha256"; then
  echo "FAIL: an E1-E4 result differs from the recorded paper world (lines above)" >&2
  exit 1
fi
