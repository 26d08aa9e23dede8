#!/usr/bin/env bash
# The installed package's core component stands alone: examples/consumer configured with
# AFMPC_CONSUMER_CORE_ONLY=ON (find_package(afmpc COMPONENTS core)) against an installed tree
# looks for Eigen and no other package, links afmpc::core with no yaml-cpp, fmt, TBB, SDPA,
# nlohmann_json or libafmpc.a on its link line, and its program runs DO-AFMPC steps.
# Usage: core_consumer_test.sh INSTALL_PREFIX BUILD_DIR
set -euo pipefail
prefix=${1:?usage: core_consumer_test.sh INSTALL_PREFIX BUILD_DIR}
build=${2:?usage: core_consumer_test.sh INSTALL_PREFIX BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
fail() { echo "core_consumer_test: $*" >&2; exit 1; }

rm -rf "$build"
cmake -S "$root/examples/consumer" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DAFMPC_CONSUMER_CORE_ONLY=ON -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
# The packages the configure looked for are in the cache (<Name>_DIR): Eigen3 and afmpc only.
found=$(sed -n 's/^\([A-Za-z0-9_-]*\)_DIR:PATH=.*/\1/p' "$build/CMakeCache.txt" | sort | tr '\n' ' ')
[[ "$found" == "Eigen3 afmpc " ]] || fail "the core component looked for: $found (expected: Eigen3 afmpc)"
cmake --build "$build" >/dev/null
link=$(ninja -C "$build" -t commands afmpc_consumer_core | tail -n 1)
[[ "$link" == *libafmpc_core.a* ]] || fail "the link line does not name libafmpc_core.a: $link"
if grep -Eiq 'yaml|fmt|tbb|sdpa|mumps|nlohmann|libafmpc\.a' <<<"$link"; then
  fail "the core consumer's link line names a non-core library: $link"
fi
"$build/afmpc_consumer_core"
