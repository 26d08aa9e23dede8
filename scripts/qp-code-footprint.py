#!/usr/bin/env python3
"""Executed code of the QP solver: distinct 64-byte instruction lines, per function.

With cold instruction caches a solve fetches every line of code it executes once more, so this
count (not the code size) is what the solver pays per solve when other code has run in between
(docs/qp-solver.md, "Cold caches").

Usage:
  valgrind --tool=callgrind --dump-instr=yes --callgrind-out-file=OUT \\
      build/dev/bin/afmpc qp bench FILE --cold --reps 1
  scripts/qp-code-footprint.py OUT [SUBSTRING]

Counts the instructions of the functions whose name contains SUBSTRING (default "afmpc::qp::")
that ran at least once, over the whole run: for a file whose QPs take the same path (a closed-loop
dump) that is the footprint of one solve. Names as callgrind writes them (demangled).
"""
import re
import signal
import sys
from collections import defaultdict

POSITION = re.compile(r"^(0x[0-9a-fA-F]+|[+-]\d+|\*)(\s|$)")
NAMED = re.compile(r"^c?fn=\((\d+)\)(?: (.*))?$")


def executed_lines(path, substring):
    """{function name: set of 64-byte line numbers it executed}."""
    names = {}
    lines = defaultdict(set)
    function = None
    address = 0
    with open(path, encoding="utf-8", errors="replace") as f:
        for raw in f:
            raw = raw.rstrip("\n")
            named = NAMED.match(raw)
            if named:
                if named.group(2):
                    names[named.group(1)] = named.group(2)
                if raw.startswith("fn="):
                    function = names.get(named.group(1))
                continue
            position = POSITION.match(raw)
            if not position or function is None:
                continue
            token = position.group(1)
            if token.startswith("0x"):
                address = int(token, 16)
            elif token[0] in "+-":
                address += int(token)
            if substring in function:
                lines[function].add(address >> 6)
    return lines


def main(argv):
    if len(argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    substring = argv[2] if len(argv) == 3 else "afmpc::qp::"
    try:
        lines = executed_lines(argv[1], substring)
    except OSError as e:
        sys.stderr.write(f"qp-code-footprint.py: {argv[1]}: {e.strerror}\n")
        return 2
    if not lines:
        sys.stderr.write(f"qp-code-footprint.py: {argv[1]}: no executed function contains '{substring}' "
                         "(was callgrind run with --dump-instr=yes?)\n")
        return 2
    every = set().union(*lines.values())
    print(f"{len(every)} lines ({len(every) * 64} bytes) of code executed in functions containing '{substring}'")
    for name, owned in sorted(lines.items(), key=lambda item: (-len(item[1]), item[0])):
        print(f"{len(owned):6d}  {name}")
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet when piped into head
    sys.exit(main(sys.argv))
