#!/usr/bin/env python3
"""Overhead of one Controller.step() call from Python beyond the C++ step itself.

For each controller, on fixed inputs, batches of Python calls of Controller.step_timed (step()
plus the wall time of the C++ step inside the call): the overhead of a batch is its mean call
time minus the mean C++ time inside the calls (so the conversions, the call and the Python loop,
and two clock reads); its median and minimum over batches are printed, with the plain step() call time and
the C++ step's median in a tight C++ loop (Controller.time_step, warm caches).
docs/performance.md "Python" quotes it.

    PYTHONPATH=build/py/python python3 bench/python/step_overhead.py [--batches 200] [--calls 2000]
"""
import argparse
import pathlib
import statistics
import time

import numpy as np

import afmpc

ROOT = pathlib.Path(__file__).resolve().parents[2]


def per_call_s(function, x, preview, batches, calls):
    """Over batches of the mean time per call of function(x, preview) [s]: the median, and the
    median and the minimum (interference only adds time) of that minus the mean C++ time the
    function returns (its third element; 0 when it returns none)."""
    totals, inner = [], []
    for _ in range(batches):
        cpp = 0.0
        start = time.perf_counter()
        for _ in range(calls):
            out = function(x, preview)
            if len(out) == 3:
                cpp += out[2]
        totals.append((time.perf_counter() - start) / calls)
        inner.append(cpp / calls)
    beyond = np.subtract(totals, inner)
    return statistics.median(totals), statistics.median(beyond), min(beyond)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=ROOT / "scenarios" / "e3_disturbance.yaml")
    parser.add_argument("--controllers", nargs="*", default=["pid", "do-afmpc"])
    parser.add_argument("--batches", type=int, default=200)
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    scenario = afmpc.load_scenario(args.scenario)
    x = np.array([0.05, 0.0, -0.02, 0.0, 0.01, 0.0])
    print(f"{'controller':<10} {'step() call [us]':>16} {'overhead: median':>16} {'min [us]':>9}"
          f" {'C++ step, C++ loop [us]':>24}")
    for label in args.controllers:
        controller = afmpc.Controller(scenario, label)
        preview = scenario.reference_preview(0.0, controller.preview_length)
        per_call_s(controller.step_timed, x, preview, 5, args.calls)  # warm-up
        call, _, _ = per_call_s(controller.step, x, preview, args.batches, args.calls)
        _, overhead, fastest = per_call_s(controller.step_timed, x, preview, args.batches, args.calls)
        cpp = controller.time_step(x, preview, args.batches * args.calls // 10)
        print(f"{label:<10} {call * 1e6:>16.3f} {overhead * 1e6:>16.3f} {fastest * 1e6:>9.3f} {cpp * 1e6:>24.3f}")


if __name__ == "__main__":
    main()
