#!/usr/bin/env bash
# The core in single precision on the host (docs/embedded.md "Float host build"): configures the
# core alone with AFMPC_SCALAR=float and AFMPC_CORE_NO_EXCEPTIONS=ON (compiled as the firmware:
# float, -fno-exceptions, -fno-rtti, the QP sized for DO-AFMPC's without the block split), builds
# it with the tests of tests/core and runs them.
# Usage: float_core_test.sh SOURCE_DIR BUILD_DIR [CXX_COMPILER [COMPILER_LAUNCHER]]
set -euo pipefail
src=${1:?usage: float_core_test.sh SOURCE_DIR BUILD_DIR [CXX_COMPILER [COMPILER_LAUNCHER]]}
build=${2:?usage: float_core_test.sh SOURCE_DIR BUILD_DIR [CXX_COMPILER [COMPILER_LAUNCHER]]}
args=(-DCMAKE_BUILD_TYPE=Release -DAFMPC_WERROR=ON -DAFMPC_CORE_ONLY=ON -DAFMPC_SCALAR=float
      -DAFMPC_CORE_NO_EXCEPTIONS=ON -DAFMPC_QP_MAX_VARIABLES=9 -DAFMPC_QP_MAX_CONSTRAINTS=9
      -DAFMPC_QP_BLOCK_SPLIT=OFF)
[[ -n "${3:-}" ]] && args+=("-DCMAKE_CXX_COMPILER=$3")
[[ -n "${4:-}" ]] && args+=("-DCMAKE_CXX_COMPILER_LAUNCHER=$4")
cmake -S "$src" -B "$build" -G Ninja "${args[@]}" >/dev/null
cmake --build "$build"
ctest --test-dir "$build" --output-on-failure
