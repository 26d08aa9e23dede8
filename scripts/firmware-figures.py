#!/usr/bin/env python3
"""The firmware's figures (docs/embedded.md), from one QEMU run and the link map:

- instructions per controller step, exact: QEMU's `-d in_asm,exec,nochain` log has every
  translated block with its instructions (in_asm) and, unchained, one line per execution of a
  block (exec); the instructions of the blocks executed between an entry of afmpc_count_begin and
  the next entry of afmpc_count_end are one step (step() and its call, a few instructions more);
- flash and static RAM of the controller core as linked: the input sections that came from
  libafmpc_core.a in the link map (text and constants; .data and .bss);
- the largest stack frame of the core's functions (-fstack-usage, the .su files);
- with --program-output (the test program's report): each controller's RAM, the core's static
  RAM + its construction memory (the arena's bytes live after building it) + the stack its
  replay reached.

Usage: firmware-figures.py LOG ELF MAP SU_DIR STEPS_PER_RUN... [--program-output FILE]
       [--baseline FILE --margin F]
STEPS_PER_RUN: name=count for each replay in order (e.g. do-afmpc=101 px4-cascade=501).
Prints `name value` lines; with --baseline, exits 1 when a figure exceeds its baseline by more
than the margin (a regression), and says which.
"""
import argparse
import pathlib
import re
import statistics
import subprocess
import sys


def marker_addresses(elf):
    out = subprocess.run(["arm-none-eabi-nm", elf], check=True, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[2] in ("afmpc_count_begin", "afmpc_count_end"):
            found[parts[2]] = int(parts[0], 16) & ~1
    if len(found) != 2:
        sys.exit(f"firmware-figures: marker functions not found in {elf}: {found}")
    return found["afmpc_count_begin"], found["afmpc_count_end"]


def step_counts(log, begin, end):
    block_size = {}
    counts = []
    current = None
    pending_pc = None
    pending_n = 0
    trace = re.compile(r"^Trace \d+: \S+ \[[0-9a-f]+/([0-9a-f]+)/")
    insn = re.compile(r"^0x([0-9a-f]+):")
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("IN:"):
                pending_pc, pending_n = None, 0
                continue
            m = insn.match(line)
            if m:
                if pending_pc is None:
                    pending_pc = int(m.group(1), 16)
                pending_n += 1
                block_size[pending_pc] = pending_n
                continue
            m = trace.match(line)
            if not m:
                continue
            pc = int(m.group(1), 16)
            if pc == begin:
                current = 0
            elif pc == end:
                if current is not None:
                    counts.append(current)
                current = None
            elif current is not None:
                if pc not in block_size:
                    sys.exit(f"firmware-figures: block at {pc:#x} executed before its translation was logged")
                current += block_size[pc]
    return counts


def core_sections(map_file):
    """Bytes of flash (text, rodata) and RAM (data, bss) linked from libafmpc_core.a."""
    flash = ram = 0
    section = None
    lines = pathlib.Path(map_file).read_text(errors="replace").splitlines()
    in_memory_map = False
    pending = None
    for line in lines:
        if line.startswith("Linker script and memory map"):
            in_memory_map = True
            continue
        if not in_memory_map:
            continue
        m = re.match(r"^ (\.[A-Za-z_.$0-9]+)\s*$", line)  # a long input section name, values on the next line
        if m:
            pending = m.group(1)
            continue
        m = re.match(r"^ (\.[A-Za-z_.$0-9]+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", line)
        if not m:
            pending = None
            continue
        name = m.group(1) or pending
        pending = None
        if name is None or "libafmpc_core.a(" not in m.group(4):
            continue
        size = int(m.group(3), 16)
        if name.startswith((".text", ".rodata")):
            flash += size
        elif name.startswith((".data", ".bss")):
            ram += size
            if name.startswith(".data"):
                flash += size  # its initial values
    return flash, ram


def largest_frame(su_dir):
    best = (0, "")
    for su in pathlib.Path(su_dir).rglob("*.su"):
        for line in su.read_text().splitlines():
            parts = line.rsplit("\t", 2)
            if len(parts) == 3 and parts[1].isdigit() and int(parts[1]) > best[0]:
                best = (int(parts[1]), parts[0].split(":")[-1] + " (" + su.name + ", " + parts[2] + ")")
    return best


def controller_memory(report):
    """{name: (arena bytes, stack bytes)} from the test program's report (firmware/main.cpp)."""
    text = pathlib.Path(report).read_text()
    heap = re.search(r"^heap after construction: (.*)$", text, re.M)
    if not heap:
        sys.exit(f"firmware-figures: {report}: no 'heap after construction' line")
    arena = {m[1]: int(m[2]) for m in re.finditer(r"([a-z0-9-]+) (\d+) B \(object", heap[1])}
    stack = {m[1]: int(m[2]) for m in re.finditer(r"^replay ([a-z0-9-]+):.*, stack (\d+) B", text, re.M)}
    if not arena or set(arena) != set(stack):
        sys.exit(f"firmware-figures: {report}: controllers with heap {sorted(arena)}, with stack {sorted(stack)}")
    return {name: (arena[name], stack[name]) for name in arena}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("log")
    p.add_argument("elf")
    p.add_argument("map")
    p.add_argument("su_dir")
    p.add_argument("runs", nargs="+")
    p.add_argument("--program-output")
    p.add_argument("--baseline")
    p.add_argument("--margin", type=float, default=0.05)
    a = p.parse_args()

    begin, end = marker_addresses(a.elf)
    counts = step_counts(a.log, begin, end)
    figures = {}
    offset = 0
    for run in a.runs:
        name, n = run.split("=")
        n = int(n)
        mine = counts[offset:offset + n]
        offset += n
        if len(mine) != n:
            sys.exit(f"firmware-figures: {name}: {len(mine)} counted steps, expected {n}")
        figures[f"{name}.instructions_median"] = int(statistics.median(mine))
        figures[f"{name}.instructions_max"] = max(mine)
        figures[f"{name}.instructions_min"] = min(mine)
    if offset != len(counts):
        sys.exit(f"firmware-figures: {len(counts)} counted steps, expected {offset}")
    flash, ram = core_sections(a.map)
    figures["core.flash_bytes"] = flash
    figures["core.static_ram_bytes"] = ram
    if a.program_output:
        for name, (arena, stack) in controller_memory(a.program_output).items():
            figures[f"{name}.ram_bytes"] = ram + arena + stack
    frame, where = largest_frame(a.su_dir)
    figures["core.largest_stack_frame_bytes"] = frame
    for key, value in figures.items():
        print(f"{key} {value}")
    print(f"# largest frame: {where}")

    if a.baseline:
        failed = False
        for line in pathlib.Path(a.baseline).read_text().splitlines():
            line = line.split("#")[0].strip()
            if not line:
                continue
            key, value = line.split()
            if key not in figures:
                print(f"firmware-figures: baseline key {key} not measured", file=sys.stderr)
                failed = True
            elif figures[key] > int(value) * (1 + a.margin):
                print(f"firmware-figures: REGRESSION {key} = {figures[key]} > baseline {value} + {a.margin:.0%}",
                      file=sys.stderr)
                failed = True
        sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
