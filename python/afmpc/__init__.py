"""afmpc: quadrotor attitude control (DO-AFMPC, PID, MPC, AFMPC, px4-cascade) from Python.

The C++ library does the work; this package converts to and from numpy (SI units, radians,
state x = [phi, p, theta, q, psi, r]). See docs/python.md.

    import afmpc
    s = afmpc.load_scenario("scenarios/e2_tracking.yaml", overrides={"duration_s": 4})
    r = afmpc.run(s, controller="do-afmpc")
    r.t, r.x, r.reference, r.command, r.metrics["rmse_rad"]
"""
from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from . import qp
from ._afmpc import (
    ConfigError,
    Controller,
    ParameterError,
    Plant,
    Scenario,
    StepDiagnostics,
    __version__,
    _run_controller,
    _run_labels,
    certify,
    controller_types,
    horizon_rules,
    load_scenario,
    montecarlo,
    observer_laws,
)

for _cls in (ConfigError, ParameterError):
    _cls.__module__ = "afmpc"  # shown as afmpc.ConfigError in tracebacks

__all__ = [
    "ConfigError", "Controller", "ParameterError", "Plant", "Run", "Scenario", "StepDiagnostics",
    "__version__", "certify", "controller_types", "horizon_rules", "load_scenario", "make_controller",
    "montecarlo", "observer_laws", "qp", "run",
]


class Run(dict):
    """One closed-loop run: a dict of named numpy arrays, also readable as attributes.

    Keys (one row per sample k = 0 .. N): t (N+1,), x (N+1, 6), reference (N+1, 3),
    command (N+1, 3) the controller's torque, applied (N+1, 3) the torque applied (sat(u), or in
    a flight run the torque the allocation achieves), disturbance (N+1, 3), step_wall_time_s;
    diagnostics horizon (Np), control_horizon, qp_status (str), qp_iterations, flags,
    d_hat (N+1, 3; NaN without an observer), optimiser_command, tracking_error,
    memberships (N+1, R); a flight run adds measured, achieved, thrust_n, rotor_command,
    rotor_speed, rotor_torque, rotor_saturated. metrics: the run's metrics.json entry plus
    step_time_us; label and controller name the entry.
    """

    def __getattr__(self, key: str) -> Any:
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None


def _as_run(d: dict) -> Run:
    d["qp_status"] = np.array(d["qp_status"], dtype=str)
    return Run(d)


def make_controller(scenario: Scenario, entry: str | dict) -> Controller:
    """The controller `entry` of `scenario`: a label, or a dict written as one entry of a
    scenario's `controllers:` list (docs/scenario-format.md)."""
    return Controller(scenario, entry)


def run(scenario: Scenario, controller: str | Controller | Iterable[str] | None = None):
    """Runs the scenario in closed loop, exactly as `afmpc run` does.

    controller: a label -> one Run; a Controller object -> one Run of it on this scenario's loop;
    a list of labels, or None for all -> {label: Run} in the scenario's order. Raises
    afmpc.ParameterError for an unknown label (the CLI's message).
    """
    if isinstance(controller, Controller):
        return _as_run(_run_controller(scenario, controller))
    if isinstance(controller, str):
        return _as_run(_run_labels(scenario, [controller])[0])
    labels = [] if controller is None else list(controller)
    return {d["label"]: _as_run(d) for d in _run_labels(scenario, labels)}
