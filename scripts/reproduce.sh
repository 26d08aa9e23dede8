#!/usr/bin/env bash
# Main job: install what is missing, build (Release) and reproduce the paper's experiments.
# Usage: scripts/reproduce.sh [OUT_DIR]   (default: results/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$root/results"}
"$root/scripts/install-deps.sh" main
cmake -S "$root" -B "$root/build/release" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DAFMPC_BUILD_TESTS=OFF -DAFMPC_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build/release" --target afmpc_cli
# --force: a rerun replaces the files the previous reproduction wrote there (only those).
"$root/build/release/bin/afmpc" reproduce --out "$out" --force
