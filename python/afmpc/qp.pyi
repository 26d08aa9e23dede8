"""Type stubs of afmpc.qp."""
import numpy as np
import numpy.typing as npt

class Solution:
    status: str
    x: npt.NDArray[np.float64]
    multipliers_variable: npt.NDArray[np.float64]
    multipliers_constraint: npt.NDArray[np.float64]
    iterations: int
    primal_feasible: bool
    max_violation: float
    kkt: dict[str, float]

def solve(H: npt.ArrayLike, f: npt.ArrayLike, lb: npt.ArrayLike | None = None, ub: npt.ArrayLike | None = None,
          A: npt.ArrayLike | None = None, lbA: npt.ArrayLike | None = None, ubA: npt.ArrayLike | None = None,
          max_iterations: int = 0) -> Solution:
    """minimise 1/2 x'Hx + f'x  s.t.  lb <= x <= ub,  lbA <= A x <= ubA."""
