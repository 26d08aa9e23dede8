"""Type stubs of the afmpc package (docs/python.md)."""
from os import PathLike
from typing import Any, Iterable, overload

import numpy as np
import numpy.typing as npt

from . import qp as qp

__version__: str
_Array = npt.NDArray[np.float64]
_ArrayLike = npt.ArrayLike

class ConfigError(ValueError):
    """Bad user input; the CLI's message '<file>:<line>:<column>: <key>: <problem>'."""

class ParameterError(ValueError):
    """A value outside its range; the CLI's message '<field>: <problem> (allowed: <range>)'."""

class Scenario:
    """A validated scenario, from load_scenario; read-only."""
    name: str
    description: str
    sample_time_s: float
    duration_s: float
    integration_step_s: float
    seed: int
    paper_experiment: str
    @property
    def controllers(self) -> list[str]: ...
    @property
    def sample_count(self) -> int: ...
    @property
    def initial_state(self) -> _Array: ...
    @property
    def nominal(self) -> dict[str, float]: ...
    @property
    def plant(self) -> dict[str, float]: ...
    @property
    def flight(self) -> bool: ...
    @property
    def input_bounds(self) -> _Array: ...
    def reference(self, t: float) -> _Array: ...
    def disturbance(self, t: float) -> _Array: ...
    def reference_preview(self, t: float, length: int) -> _Array: ...
    def to_yaml(self) -> str: ...

def load_scenario(path: str | PathLike[str], overrides: dict[str, Any] | None = None) -> Scenario:
    """Reads, overrides (the CLI's --set KEY=VALUE) and validates a scenario file."""

class StepDiagnostics:
    """What happened inside one controller step."""
    horizon: int
    control_horizon: int
    qp_status: str
    qp_iterations: int
    flags: int
    d_hat: _Array | None
    optimiser_command: _Array
    memberships: _Array
    tracking_error: float

class Controller:
    """A scenario's controller, stepped from Python."""
    def __init__(self, scenario: Scenario, entry: str | dict[str, Any]) -> None: ...
    def step(self, x: _ArrayLike, reference_preview: _ArrayLike) -> tuple[_Array, StepDiagnostics]: ...
    def observe_applied(self, torque: _ArrayLike) -> None: ...
    def reset(self) -> None: ...
    def step_timed(self, x: _ArrayLike, reference_preview: _ArrayLike) -> tuple[_Array, StepDiagnostics, float]: ...
    def time_step(self, x: _ArrayLike, reference_preview: _ArrayLike, repeats: int) -> float: ...
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def label(self) -> str: ...
    @property
    def preview_length(self) -> int: ...

def make_controller(scenario: Scenario, entry: str | dict[str, Any]) -> Controller: ...

class Plant:
    """The scenario's true quadrotor (RK4, zero-order hold, paper world)."""
    def __init__(self, scenario: Scenario) -> None: ...
    @property
    def input_bounds(self) -> _Array: ...
    def applied(self, u: _ArrayLike) -> _Array: ...
    def disturbance(self, t: float) -> _Array: ...
    def advance(self, x: _ArrayLike, u: _ArrayLike, t0: float, duration: float) -> _Array: ...

class Run(dict[str, Any]):
    """One run: named arrays (t, x, reference, command, applied, disturbance, horizon, qp_status,
    d_hat, ...; flight runs add measured, achieved, rotor_*) and metrics."""
    t: _Array
    x: _Array
    reference: _Array
    command: _Array
    applied: _Array
    disturbance: _Array
    step_wall_time_s: _Array
    horizon: npt.NDArray[np.int32]
    control_horizon: npt.NDArray[np.int32]
    qp_status: npt.NDArray[np.str_]
    qp_iterations: npt.NDArray[np.int32]
    flags: npt.NDArray[np.uint32]
    d_hat: _Array
    optimiser_command: _Array
    tracking_error: _Array
    memberships: _Array
    metrics: dict[str, Any]
    label: str
    controller: str
    def __getattr__(self, key: str) -> Any: ...

@overload
def run(scenario: Scenario, controller: str | Controller) -> Run: ...
@overload
def run(scenario: Scenario, controller: Iterable[str] | None = None) -> dict[str, Run]: ...
def montecarlo(scenario: Scenario, draws: int = 0, seed: int | None = None, jobs: int = 0,
               controllers: list[str] = ...) -> dict[str, Any]: ...
def certify(scenario: Scenario, controller: str, q_weight: float = 1.0,
            disturbance_rate: float | None = None) -> dict[str, Any]: ...
