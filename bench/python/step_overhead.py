#!/usr/bin/env python3
"""Overhead of one Controller.step() call from Python beyond the C++ step itself.

For each controller: the median over batches of the mean Python call time (the loop included),
minus the median C++ step() time on the same inputs measured inside the module
(Controller.time_step, no Python in its loop). docs/performance.md "Python" quotes it.

    PYTHONPATH=build/py/python python3 bench/python/step_overhead.py [--batches 200] [--calls 2000]
"""
import argparse
import pathlib
import statistics
import time

import numpy as np

import afmpc

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_call_s(controller, x, preview, batches, calls):
    step = controller.step
    means = []
    for _ in range(batches):
        start = time.perf_counter()
        for _ in range(calls):
            step(x, preview)
        means.append((time.perf_counter() - start) / calls)
    return statistics.median(means)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=ROOT / "scenarios" / "e3_disturbance.yaml")
    parser.add_argument("--controllers", nargs="*", default=["pid", "do-afmpc"])
    parser.add_argument("--batches", type=int, default=200)
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    scenario = afmpc.load_scenario(args.scenario)
    x = np.array([0.05, 0.0, -0.02, 0.0, 0.01, 0.0])
    print(f"{'controller':<10} {'python call [us]':>17} {'C++ step [us]':>14} {'overhead [us]':>14}")
    for label in args.controllers:
        controller = afmpc.Controller(scenario, label)
        preview = scenario.reference_preview(0.0, controller.preview_length)
        python_call_s(controller, x, preview, 5, args.calls)  # warm-up
        call = python_call_s(controller, x, preview, args.batches, args.calls)
        cpp = controller.time_step(x, preview, args.batches * args.calls // 10)
        print(f"{label:<10} {call * 1e6:>17.3f} {cpp * 1e6:>14.3f} {(call - cpp) * 1e6:>14.3f}")


if __name__ == "__main__":
    main()
