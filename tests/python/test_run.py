"""afmpc.run against the CLI's files, and a closed loop written in Python against afmpc.run."""
import csv
import json

import numpy as np
import pytest

import afmpc
from conftest import scenario_path


def read_csv(path):
    """The CLI's trajectory CSV as {column: float array} ('' -> NaN), qp_status as str."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = {}
    for i, name in enumerate(header):
        values = [row[i] for row in body]
        out[name] = np.array(values) if name == "qp_status" else np.array([float(v) if v else np.nan for v in values])
    return out


def columns(run):
    """The Python run's arrays under the CSV's column names (docs/results-format.md)."""
    c = {"t_s": run.t, "Np": run.horizon, "Nc": run.control_horizon, "qp_status": run.qp_status,
         "qp_iterations": run.qp_iterations, "flags": run.flags, "tracking_error": run.tracking_error}
    for i, name in enumerate(["phi", "p", "theta", "q", "psi", "r"]):
        c[name] = run.x[:, i]
        if "measured" in run:
            c["y_" + name] = run.measured[:, i]
    for i in range(3):
        c[f"r_{['phi', 'theta', 'psi'][i]}"] = run.reference[:, i]
        c[f"u{i + 1}_cmd"], c[f"u{i + 1}"] = run.command[:, i], run.applied[:, i]
        c[f"d{i + 1}"], c[f"d_hat{i + 1}"] = run.disturbance[:, i], run.d_hat[:, i]
        c[f"u_c{i + 1}"] = run.optimiser_command[:, i]
    for i in range(run.memberships.shape[1]):
        c[f"mu_{i + 1}"] = run.memberships[:, i]
    if "measured" in run:
        c["thrust_n"], c["rotor_saturated"] = run.thrust_n, run.rotor_saturated
        for i in range(4):
            c[f"omega_cmd{i + 1}"], c[f"omega{i + 1}"] = run.rotor_command[:, i], run.rotor_speed[:, i]
        for i in range(3):
            c[f"u_rotor{i + 1}"] = run.rotor_torque[:, i]
    return c


def assert_bitwise_equal(name, ours, theirs):
    if ours.dtype.kind == "U":
        assert np.array_equal(ours, theirs), name
        return
    ours = np.asarray(ours, dtype=np.float64)
    assert ours.shape == theirs.shape, name
    assert np.array_equal(np.isnan(ours), np.isnan(theirs)), name
    ok = ~np.isnan(ours)
    assert np.array_equal(ours[ok].view(np.uint64), theirs[ok].view(np.uint64)), name  # -0.0 too


@pytest.mark.parametrize("file,label,sets", [
    ("e2_tracking.yaml", "do-afmpc", {"duration_s": 6}),
    ("e2_tracking.yaml", "pid", {"duration_s": 6}),
    ("flight/f1_steps.yaml", None, {"duration_s": 1}),
])
def test_run_equals_the_cli_csv_bit_for_bit(cli, file, label, sets):
    scenario = afmpc.load_scenario(scenario_path(file), overrides=sets)
    label = label or scenario.controllers[0]
    args = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    cli("run", scenario_path(file), "--controller", label, "--out", "out", "--no-plot", *args)
    theirs = read_csv(cli.folder / "out" / f"{label}.csv")
    ours = columns(afmpc.run(scenario, controller=label))
    assert set(ours) == set(theirs)  # every column of the CSV, no more
    for name in theirs:
        assert_bitwise_equal(name, ours[name], theirs[name])


def test_run_metrics_are_the_cli_metrics_json(cli):
    path = scenario_path("e2_tracking.yaml")
    cli("run", path, "--out", "out", "--no-plot", "--set", "duration_s=6")
    theirs = {r["label"]: r for r in json.loads((cli.folder / "out" / "metrics.json").read_text())["runs"]}
    ours = afmpc.run(afmpc.load_scenario(path, overrides={"duration_s": 6}))
    assert list(ours) == list(theirs)
    for label, run in ours.items():
        metrics = dict(run.metrics)
        assert set(metrics.pop("step_time_us")) == {"mean", "median", "p99", "max"}
        assert metrics == theirs[label]


@pytest.mark.parametrize("label", ["do-afmpc", "pid"])
def test_a_python_closed_loop_with_the_plant_reproduces_run(label):
    scenario = afmpc.load_scenario(scenario_path("e3_disturbance.yaml"), overrides={"duration_s": 8})
    reference = afmpc.run(scenario, controller=label)
    controller, plant = afmpc.Controller(scenario, label), afmpc.Plant(scenario)
    controller.reset()
    ts, n, x = scenario.sample_time_s, scenario.sample_count, scenario.initial_state
    xs, us, horizons = [], [], []
    for k in range(n + 1):
        t = k * ts
        u, diagnostics = controller.step(x, scenario.reference_preview(t, controller.preview_length))
        xs.append(x), us.append(u), horizons.append(diagnostics.horizon)
        if k < n:
            x = plant.advance(x, plant.applied(u), t, ts)
    assert np.array_equal(np.array(xs), reference.x)
    assert np.array_equal(np.array(us), reference.command)
    assert np.array_equal(np.array(horizons), reference.horizon)
    assert np.any(reference.disturbance != 0.0)  # the plant's disturbance acted


def test_a_controller_object_runs_like_its_label():
    scenario = afmpc.load_scenario(scenario_path("e2_tracking.yaml"), overrides={"duration_s": 4})
    by_label = afmpc.run(scenario, controller="afmpc")
    controller = afmpc.make_controller(scenario, "afmpc")
    controller.step(scenario.initial_state + 0.1, scenario.reference_preview(0.0, 3))  # run() resets it
    by_object = afmpc.run(scenario, controller=controller)
    assert np.array_equal(by_object.x, by_label.x) and np.array_equal(by_object.command, by_label.command)


def test_a_config_dict_builds_the_same_controller_as_the_file_entry():
    path = scenario_path("e2_tracking.yaml")
    scenario = afmpc.load_scenario(path, overrides={"duration_s": 4, "controllers[1].mpc.horizon.initial": 7})
    entry = afmpc.make_controller(scenario, {"type": "mpc", "label": "m7", "mpc": {"horizon": {"initial": 7}}})
    assert (entry.label, entry.type) == ("m7", "mpc")
    assert np.array_equal(afmpc.run(scenario, controller=entry).command,
                          afmpc.run(scenario, controller=scenario.controllers[1]).command)
