"""afmpc.qp: the project's dense dual active-set QP solver (docs/qp-solver.md).

    sol = afmpc.qp.solve(H, f, lb, ub, A, lbA, ubA)
    sol.status, sol.x, sol.multipliers_variable, sol.multipliers_constraint, sol.kkt
"""
from ._afmpc import qp as _qp

Solution = _qp.Solution
solve = _qp.solve

__all__ = ["Solution", "solve"]
