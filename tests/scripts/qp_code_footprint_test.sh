#!/usr/bin/env bash
# Tests scripts/qp-code-footprint.py on a hand-written callgrind --dump-instr=yes file: names
# defined by fn= and by cfn= are both resolved, absolute (0x..) and relative (+n, -n) positions
# are followed, two instructions of one 64-byte line count once, a call's cost line counts for
# the caller, functions without the substring are left out; a missing file or a file without
# such a function is an error naming the file.
set -euo pipefail
script=${1:?usage: qp_code_footprint_test.sh PATH/TO/qp-code-footprint.py}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat >"$work/callgrind.out" <<'OUT'
# callgrind format
version: 1
positions: instr
events: Ir
fl=(1) solver.cpp
fn=(1) afmpc::qp::Solver::solve()
0x1000 3
+8 1
+60 2
cfl=(1)
cfn=(2) afmpc::qp::detail::solve_block<9, 9>()
calls=1 0x2000
+4 40
-132 1
fn=(3) main
0x5000 1
+64 1
+64 1
fn=(2)
0x2000 5
+64 5
+64 5
+1 5
OUT
out=$(python3 "$script" "$work/callgrind.out")
# solve: 0x1000, 0x1008 (line 0x40), 0x1044 (0x41), the call at 0x1048 (0x41), 0xfc4 (0x3f)
grep -qx "     3  afmpc::qp::Solver::solve()" <<<"$out" || fail "Solver::solve: $out"
# solve_block, named by the cfn= line: 0x2000, 0x2040, 0x2080, 0x2081
grep -qx "     3  afmpc::qp::detail::solve_block<9, 9>()" <<<"$out" || fail "solve_block: $out"
head -1 <<<"$out" | grep -qx "6 lines (384 bytes) of code executed in functions containing 'afmpc::qp::'" ||
  fail "total: $out"
grep -q "main" <<<"$out" && fail "main is not a qp function: $out"
out=$(python3 "$script" "$work/callgrind.out" main)
grep -qx "     3  main" <<<"$out" || fail "the substring main: $out"

if err=$(python3 "$script" "$work/none.out" 2>&1); then fail "a missing file passed"; fi
[[ "$err" == "qp-code-footprint.py: $work/none.out: No such file or directory" ]] || fail "missing file: $err"
if err=$(python3 "$script" "$work/callgrind.out" nothing 2>&1); then fail "no matching function passed"; fi
grep -q "no executed function contains 'nothing'" <<<"$err" || fail "no match: $err"
echo "qp_code_footprint_test: ok"
