#!/usr/bin/env python3
"""Sweep a controller setting and print the RMSE: the observer's pole of DO-AFMPC on E3.

Each value is one afmpc.load_scenario with an override, as `--set` would give it; the runs go in
parallel threads (afmpc.run releases the GIL while it simulates).

    PYTHONPATH=build/py/python python3 examples/python/sweep.py [--duration 20]
"""
import argparse
import concurrent.futures
import pathlib

import afmpc

ROOT = pathlib.Path(__file__).resolve().parents[2]


def rmse_phi(path, duration, pole):
    scenario = afmpc.load_scenario(path, overrides={
        "duration_s": duration, "controllers": ["do-afmpc"], "mpc.observer.lambda": [pole] * 3})
    return afmpc.run(scenario, controller="do-afmpc").metrics["rmse_rad"]["phi"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=ROOT / "scenarios" / "e3_disturbance.yaml")
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--poles", type=float, nargs="*", default=[0.1, 0.3, 0.5, 0.7, 0.9])
    args = parser.parse_args()
    with concurrent.futures.ThreadPoolExecutor() as pool:
        results = pool.map(lambda pole: rmse_phi(args.scenario, args.duration, pole), args.poles)
        for pole, rmse in zip(args.poles, results):
            print(f"observer lambda = {pole:.2f}: RMSE phi = {rmse:.5f} rad")


if __name__ == "__main__":
    main()
