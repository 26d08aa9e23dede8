#!/usr/bin/env python3
"""Compare a scenario's controllers and plot roll tracking and roll torque (matplotlib, Agg).

    PYTHONPATH=build/py/python python3 examples/python/compare_controllers.py \
        [--scenario scenarios/e2_tracking.yaml] [--out compare.png] [--duration 20]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed: the figure goes to a PNG
import matplotlib.pyplot as plt  # noqa: E402

import afmpc  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=ROOT / "scenarios" / "e2_tracking.yaml")
    parser.add_argument("--controllers", nargs="*", default=["pid", "mpc", "afmpc", "do-afmpc"])
    parser.add_argument("--duration", type=float, help="override duration_s [s]")
    parser.add_argument("--out", default="compare.png")
    args = parser.parse_args()

    overrides = {} if args.duration is None else {"duration_s": args.duration}
    scenario = afmpc.load_scenario(args.scenario, overrides=overrides)
    runs = afmpc.run(scenario, controller=args.controllers)

    fig, (ax_phi, ax_u) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    first = next(iter(runs.values()))
    ax_phi.plot(first.t, first.reference[:, 0], "k--", label="reference")
    print(f"{'controller':<12} {'RMSE phi':>10} {'theta':>10} {'psi':>10}  [rad]")
    for label, run in runs.items():
        rmse = run.metrics["rmse_rad"]
        print(f"{label:<12} {rmse['phi']:>10.4f} {rmse['theta']:>10.4f} {rmse['psi']:>10.4f}")
        ax_phi.plot(run.t, run.x[:, 0], label=label)
        ax_u.step(run.t, run.applied[:, 0], where="post", label=label)
    ax_phi.set_ylabel("phi [rad]")
    ax_u.set_ylabel("u1 applied [N m]")
    ax_u.set_xlabel("t [s]")
    ax_phi.legend()
    ax_phi.set_title(scenario.name)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"figure: {args.out}")


if __name__ == "__main__":
    main()
