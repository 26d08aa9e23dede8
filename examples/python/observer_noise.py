"""How much of the disturbance estimate is sensor noise (docs/flight-rates.md "Observer noise").

Runs a flight scenario once per controller, then replays the run's own trajectory through two
fresh copies of the controller: one fed the true states, one fed the noisy measurements, both
told the torques the allocation achieved. Their observers then differ only by the sensors' noise
and bias; the standard deviation of the difference of their estimates d̂ is the noise the
estimate carries, reported in N m and as a share of the torque bound of each axis. The scenario
must have no measurement latency (the replay pairs y_k with x_k).

    PYTHONPATH=build/dev/python python3 examples/python/observer_noise.py scenarios/flight/f1_steps.yaml
"""
import argparse

import numpy as np

import afmpc


def replay_estimates(scenario, label, states, applied):
    """d̂_k of a fresh controller `label` stepped on `states`, with `applied` fed back."""
    controller = afmpc.Controller(scenario, label)
    estimates = np.full((len(states), 3), np.nan)
    for k, x in enumerate(states):
        t = k * scenario.sample_time_s
        _, diagnostics = controller.step(x, scenario.reference_preview(t, controller.preview_length))
        controller.observe_applied(applied[k])
        if diagnostics.d_hat is not None:
            estimates[k] = diagnostics.d_hat
    return estimates


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="a flight scenario without latency, e.g. scenarios/flight/f1_steps.yaml")
    parser.add_argument("--controllers", nargs="+", default=["do-afmpc", "do-afmpc-flight"])
    parser.add_argument("--skip-s", type=float, default=0.2, help="initial seconds left out (observer start)")
    args = parser.parse_args()

    scenario = afmpc.load_scenario(args.scenario)
    if not scenario.flight:
        parser.error(f"{args.scenario}: not a flight scenario (it has no sensors to be noisy)")
    bound = np.asarray(scenario.input_bounds)
    first = int(round(args.skip_s / scenario.sample_time_s))
    print(f"{args.scenario}: std of d_hat(measured) - d_hat(true) over t >= {args.skip_s} s")
    print(f"{'controller':<20} {'axis':<4} {'noise [N m]':>12} {'of bound':>9}")
    for label in args.controllers:
        run = afmpc.run(scenario, controller=label)
        noisy = replay_estimates(scenario, label, run.measured, run.achieved)
        clean = replay_estimates(scenario, label, run.x, run.achieved)
        noise = np.std((noisy - clean)[first:], axis=0)
        for axis in range(3):
            print(f"{label:<20} u{axis + 1:<3} {noise[axis]:12.3e} {noise[axis] / bound[axis]:9.2%}")


if __name__ == "__main__":
    main()
