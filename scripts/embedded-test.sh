#!/usr/bin/env bash
# The controller core on a Cortex-M4F (docs/embedded.md): builds the firmware test program with
# firmware/cortex-m4f.cmake (float core, no exceptions or RTTI, newlib-nano, no malloc, the QP's
# capacity set to DO-AFMPC's QP: 9 variables and 9 rows for Nc = 3; MinSizeRel
# with the step's Eigen code -O2: firmware/CMakeLists.txt), runs it
# under QEMU's mps2-an386 board (semihosting output and exit status), which replays the host
# double build's recorded runs of DO-AFMPC and px4-cascade and fails on a command mismatch; then
# runs it again with QEMU's execution log to count the instructions of every step exactly, and
# compares the figures (instructions per step, core flash, static RAM, each controller's RAM) with
# firmware/baseline.txt: a figure more than 5 % above its baseline fails.
# Usage: scripts/embedded-test.sh [BUILD_DIR]   (default: build/firmware)
# Exit status: 0 pass, 1 failure, 77 skipped (no arm-none-eabi toolchain or no qemu-system-arm).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/firmware}

for tool in arm-none-eabi-g++ arm-none-eabi-nm qemu-system-arm; do
  if ! command -v "$tool" >/dev/null; then
    echo "embedded-test: SKIPPED: $tool not found (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi" \
      "libstdc++-arm-none-eabi-newlib qemu-system-arm; scripts/install-deps.sh test installs them)"
    exit 77
  fi
done

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$root/firmware/cortex-m4f.cmake" \
  -DCMAKE_BUILD_TYPE=MinSizeRel -DAFMPC_CORE_ONLY=ON -DAFMPC_SCALAR=float -DAFMPC_BUILD_TESTS=OFF \
  -DAFMPC_QP_MAX_VARIABLES=9 -DAFMPC_QP_MAX_CONSTRAINTS=9 -DAFMPC_WERROR=ON >/dev/null
cmake --build "$build"
elf="$build/firmware/afmpc_firmware.elf"

# No allocator but the firmware's own sealed arena: newlib's malloc is not in the program.
if arm-none-eabi-nm "$elf" | grep -Eq ' [Tt] _malloc_r$| [Tt] _sbrk$| [Tt] __cxa_throw$| [Tt] __cxa_allocate_exception$'; then
  echo "embedded-test: FAIL: newlib's malloc, _sbrk or exception support is linked" >&2
  exit 1
fi
arm-none-eabi-size "$elf"

qemu=(qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none
      -semihosting-config enable=on,target=native -kernel "$elf")
# The pass/fail run: the program's own comparison and exit status.
status=0
timeout 600 "${qemu[@]}" >"$build/firmware.out" 2>&1 || status=$?  # semihosting writes to stderr
cat "$build/firmware.out"
if [[ $status -ne 0 ]]; then
  echo "embedded-test: FAIL: the firmware exited with status $status" >&2
  exit 1
fi

# The counting run: the execution log, then the figures against the baseline.
log="$build/qemu-exec.log"
timeout 900 "${qemu[@]}" -d in_asm,exec,nochain -D "$log" >/dev/null 2>&1
runs=()
while read -r name steps; do runs+=("$name=$steps"); done < <(sed -n 's/^replay \([a-z0-9-]*\): steps \([0-9]*\),.*/\1 \2/p' "$build/firmware.out")
python3 "$root/scripts/firmware-figures.py" "$log" "$elf" "$build/firmware/afmpc_firmware.map" \
  "$build/CMakeFiles/afmpc_core.dir" "${runs[@]}" --program-output "$build/firmware.out" --baseline "$root/firmware/baseline.txt" --margin 0.05 \
  | tee "$build/figures.txt"
status=${PIPESTATUS[0]}
rm -f "$log"
[[ $status -eq 0 ]] || { echo "embedded-test: FAIL: a figure regressed (firmware/baseline.txt)" >&2; exit 1; }
echo "embedded-test: PASS"
