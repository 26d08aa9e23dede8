#!/usr/bin/env bash
# Test suite: install what is missing, build (Release, warnings as errors, the Python module on),
# run every test (the Python ones too: ctest label python), then install the package, import the
# installed Python package and build the downstream consumer example against it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build/test"
"$root/scripts/install-deps.sh" test

# No tracked file may refer outside the repository (users get the repository alone).
"$root/scripts/check-standalone.sh"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DAFMPC_WERROR=ON -DAFMPC_PYTHON=ON \
  -DCMAKE_INSTALL_PREFIX="$build/install" >/dev/null
cmake --build "$build"

# The exported CMake package works for a separate project (built against the installed tree).
rm -rf "$build/install" "$build/consumer" "$build/consumer-core"
cmake --install "$build" >/dev/null
# The installed afmpc finds its installed scenarios from any folder (`reproduce --help` says where).
found=$(cd /tmp && "$build/install/bin/afmpc" reproduce --help | sed -n 's/^found: //p')
if [[ "$found" != */install/share/afmpc/scenarios || ! -f "$found/e1_horizon.yaml" ]]; then
  echo "test.sh: the installed afmpc reproduce finds '$found', not its installed scenarios" >&2
  exit 1
fi
# The installed Python package imports from its install folder (docs/python.md).
python_dir=("$build"/install/lib/python3*/dist-packages)
if ! PYTHONPATH="${python_dir[0]}" /usr/bin/python3 -c \
  "import afmpc, sys; sys.exit(not afmpc.__file__.startswith('${python_dir[0]}'))"; then
  echo "test.sh: the installed afmpc Python package does not import from ${python_dir[0]}" >&2
  exit 1
fi
cmake -S "$root/examples/consumer" -B "$build/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$build/install" >/dev/null
cmake --build "$build/consumer"
"$build/consumer/afmpc_consumer"
# The core component alone: Eigen is the only package found, nothing else on the link line.
bash "$root/tests/scripts/core_consumer_test.sh" "$build/install" "$build/consumer-core"

# Sanitizer build + tests, fuzzing, clang-tidy (docs/reliability.md); AFMPC_SKIP_EXTRA=1 skips it.
if [[ "${AFMPC_SKIP_EXTRA:-0}" != 1 ]]; then
  bash "$root/scripts/ci-extra.sh"
fi

# Every test; ctest's summary is the last thing printed.
ctest --test-dir "$build" --output-on-failure -j2
