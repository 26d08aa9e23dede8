#!/usr/bin/env python3
"""A plant written in Python, hit by a gust, controlled by afmpc's controllers.

The plant is the rigid-body attitude model (Euler angles, body rates; paper §1) written in numpy,
integrated with RK4 at 1 ms under a zero-order hold of the command, with a (1 - cos) roll gust
torque between 2 s and 3 s that the controllers do not know of. Each sample the controller gets
x(t_k) and the reference preview and returns the torque; DO-AFMPC's observer estimates the gust.

    PYTHONPATH=build/py/python python3 examples/python/python_plant_gust.py [--duration 8]
"""
import argparse
import pathlib

import numpy as np

import afmpc

ROOT = pathlib.Path(__file__).resolve().parents[2]


def gust(t, start=2.0, length=1.0, peak=0.08):
    """Roll torque [N m] of a (1 - cos) gust."""
    if not start <= t < start + length:
        return np.zeros(3)
    return np.array([0.5 * peak * (1 - np.cos(2 * np.pi * (t - start) / length)), 0.0, 0.0])


def attitude_rates(params, x, u):
    """x' of x = [phi, p, theta, q, psi, r] for the body torque u [N m]."""
    phi, p, theta, q, _, r = x
    jx, jy, jz = params["inertia_xx"], params["inertia_yy"], params["inertia_zz"]
    b = q * np.sin(phi) + r * np.cos(phi)
    return np.array([
        p + b * np.tan(theta), (jy - jz) / jx * q * r + u[0] / jx,
        q * np.cos(phi) - r * np.sin(phi), (jz - jx) / jy * p * r + u[1] / jy,
        b / np.cos(theta), (jx - jy) / jz * p * q + u[2] / jz,
    ])


def hold(params, x, u, t0, ts, h=1e-3):
    """RK4 over [t0, t0 + ts) with u held and the gust added at every stage time."""
    for i in range(round(ts / h)):
        t = t0 + i * h
        f = lambda tt, xx: attitude_rates(params, xx, u + gust(tt))  # noqa: E731
        k1 = f(t, x)
        k2 = f(t + h / 2, x + h / 2 * k1)
        k3 = f(t + h / 2, x + h / 2 * k2)
        k4 = f(t + h, x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def fly(scenario, label):
    controller = afmpc.Controller(scenario, label)
    bounds = scenario.input_bounds
    ts, x = scenario.sample_time_s, scenario.initial_state
    worst, d_hat_peak = 0.0, 0.0
    for k in range(scenario.sample_count + 1):
        t = k * ts
        u, diagnostics = controller.step(x, scenario.reference_preview(t, controller.preview_length))
        worst = max(worst, abs(x[0] - scenario.reference(t)[0]))
        if diagnostics.d_hat is not None:
            d_hat_peak = max(d_hat_peak, diagnostics.d_hat[0])
        x = hold(scenario.plant, x, np.clip(u, -bounds, bounds), t, ts)
    return worst, d_hat_peak


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=ROOT / "scenarios" / "e3_disturbance.yaml")
    parser.add_argument("--duration", type=float, default=8.0)
    args = parser.parse_args()
    # hover at rest; the only disturbance is the Python plant's gust
    scenario = afmpc.load_scenario(args.scenario, overrides={
        "duration_s": args.duration, "disturbance": {}, "controllers": ["pid", "do-afmpc"]})
    for label in scenario.controllers:
        worst, d_hat_peak = fly(scenario, label)
        print(f"{label:<10} worst |phi - r_phi| = {worst:.4f} rad"
              + (f", peak observer estimate d_hat1 = {d_hat_peak:.4f} N m (gust peak 0.08)" if d_hat_peak else ""))


if __name__ == "__main__":
    main()
