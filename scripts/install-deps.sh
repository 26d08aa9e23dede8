#!/usr/bin/env bash
# Installs the Debian bookworm packages afmpc needs, only those that are missing.
# Usage: scripts/install-deps.sh [main|test]
#   main  what building the CLI and running `afmpc reproduce` needs: build tools, the libraries
#         the library and CLI link, gnuplot for the plots (scripts/reproduce.sh);
#   test  main plus what the test suite needs: GoogleTest, Google Benchmark, rapidcheck, clang
#         with its sanitizer runtime, clang-format and clang-tidy, the Python module's pybind11,
#         numpy, pytest and matplotlib (docs/python.md), Slurm and munge, the arm-none-eabi
#         toolchain and QEMU for the firmware test (docs/embedded.md) (scripts/test.sh). Default.
# Idempotent; prints nothing when everything is already installed.
set -euo pipefail

profile=${1:-test}
main_packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libtbb-dev
  libsdpa-dev libmumps-seq-dev liblapack-dev libblas-dev
  gnuplot-nox
)
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  clang-14 libclang-rt-14-dev clang-format clang-tidy
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  slurm-wlm munge  # tests/scripts/slurm_test.sh: a single-node Slurm cluster for scripts/slurm/
  # scripts/embedded-test.sh: the Cortex-M4F firmware, built and run under QEMU (docs/embedded.md)
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
)
case "$profile" in
  main) packages=("${main_packages[@]}") ;;
  test) packages=("${main_packages[@]}" "${test_packages[@]}") ;;
  *) echo "install-deps: unknown profile '$profile' (expected main or test)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
