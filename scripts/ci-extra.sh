#!/usr/bin/env bash
# Reliability checks beyond the Release test suite (docs/reliability.md):
#  1. the whole test suite built with ASan + UBSan (clang-14, -O1 -gline-tables-only, assertions on) and run;
#  2. the libFuzzer targets of fuzz/ (same build tree), each for FUZZ_SECONDS from fuzz/corpus/;
#  3. clang-tidy (.clang-tidy) on the library sources.
# The build tree build/extra is kept between runs, so only the first run compiles everything.
# Env: FUZZ_SECONDS (default 20) per target (0: no fuzzing), JOBS (default 2), SKIP_TIDY=1 to skip step 3.
set -euo pipefail

# The body is one function, read completely before it runs: editing this file while CI runs it
# cannot change what the running copy does.
main() {
  root=$(cd "$(dirname "$0")/.." && pwd)
  build="$root/build/extra"
  jobs=${JOBS:-2}
  fuzz_seconds=${FUZZ_SECONDS:-20}
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  stamp() { echo "ci-extra: [$(date +%T)] $*"; }

  # ---- 1. sanitizer build of everything, and the test suite under it
  stamp "ASan+UBSan build (clang-14) in $build"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DAFMPC_SANITIZE=ON -DAFMPC_FUZZ=ON \
    -DAFMPC_BUILD_BENCHMARKS=OFF -DAFMPC_WERROR=ON >/dev/null
  cmake --build "$build" -j"$jobs"
  stamp "test suite under ASan+UBSan"
  if ! ctest --test-dir "$build" --output-on-failure -j"$jobs" >"$build/ctest.log" 2>&1; then
    cat "$build/ctest.log"
    echo "ci-extra: test suite FAILED under ASan+UBSan" >&2
    exit 1
  fi
  grep -E "tests passed|Total Test time" "$build/ctest.log" | sed 's/^/  /'

  # ---- 2. fuzzing: a scratch corpus seeded from fuzz/corpus/<target>; crashes fail the script
  for target in scenario qp_reader mpc_step; do
    [[ "$fuzz_seconds" -gt 0 ]] || break  # FUZZ_SECONDS=0 skips fuzzing
    work="$build/fuzz-work/$target"
    mkdir -p "$work/corpus" "$work/artifacts"
    stamp "fuzz $target for ${fuzz_seconds} s"
    "$build/fuzz/afmpc_fuzz_$target" "$work/corpus" "$root/fuzz/corpus/$target" -max_total_time="$fuzz_seconds" \
      -max_len=12000 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
      >"$work/log.txt" 2>&1 || {
      tail -n 40 "$work/log.txt"
      echo "ci-extra: fuzz $target FAILED; the input is in $work/artifacts/ - add it to fuzz/regressions/" >&2
      exit 1
    }
    grep -E "stat::number_of_executed_units|cov: " "$work/log.txt" | tail -n 2 | sed "s/^/  $target: /"
  done

  # ---- 3. clang-tidy on the library sources, with the sanitizer tree's compile commands. A file
  # found clean is stamped with the hash of its text, every project header and .clang-tidy, and
  # skipped until one of them changes (a full run is several minutes on a loaded 2-core machine).
  if [[ "${SKIP_TIDY:-0}" != 1 ]]; then
    stamps="$build/tidy-stamps"
    mkdir -p "$stamps"
    context=$(cd "$root" && cat .clang-tidy $(find include src -name '*.hpp' | sort) | sha1sum | cut -c1-40)
    todo=()
    total=0
    while IFS= read -r file; do
      total=$((total + 1))
      key="$(sha1sum <"$root/$file" | cut -c1-40)-$context"
      stamp_file="$stamps/${file//\//_}"
      [[ -f "$stamp_file" && "$(cat "$stamp_file")" == "$key" ]] || todo+=("$file")
    done < <(cd "$root" && find src -name '*.cpp' | sort)
    stamp "clang-tidy on ${#todo[@]} of $total library sources (the rest unchanged since clean)"
    if [[ ${#todo[@]} -gt 0 ]]; then
      export root build stamps context
      # shellcheck disable=SC2016
      (cd "$root" && printf '%s\n' "${todo[@]}" | xargs -P "$jobs" -I{} bash -c '
        if clang-tidy-14 -p "$build" --quiet "$1" >"$stamps/${1//\//_}.log" 2>/dev/null; then
          echo "$(sha1sum <"$root/$1" | cut -c1-40)-$context" >"$stamps/${1//\//_}"
        else
          cat "$stamps/${1//\//_}.log"; exit 1
        fi' _ {}) || {
        echo "ci-extra: clang-tidy FAILED" >&2
        exit 1
      }
    fi
    stamp "clang-tidy: $total files clean"
  fi
  stamp "done"
}

main "$@"
