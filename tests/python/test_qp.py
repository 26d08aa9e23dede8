"""afmpc.qp.solve against problems with known solutions, and the KKT conditions checked here."""
import numpy as np
import pytest

import afmpc


def kkt(H, f, lb, ub, A, lbA, ubA, s):
    """Stationarity, feasibility and complementarity computed from the data alone."""
    x, lv, lc = s.x, s.multipliers_variable, s.multipliers_constraint
    stationarity = np.max(np.abs(H @ x + f + lv + A.T @ lc))
    ax = A @ x
    violation = max(np.max(lb - x), np.max(x - ub), np.max(lbA - ax, initial=0.0), np.max(ax - ubA, initial=0.0))
    # lambda > 0 only on an active upper side, < 0 only on an active lower side
    slack_v = np.where(lv > 0, ub - x, np.where(lv < 0, x - lb, 0.0))
    slack_c = np.where(lc > 0, ubA - ax, np.where(lc < 0, ax - lbA, 0.0))
    complementarity = max(np.max(np.abs(lv) * slack_v), np.max(np.abs(lc) * slack_c, initial=0.0))
    return stationarity, violation, complementarity


def test_projection_onto_a_box_and_a_halfspace():
    # min 1/2 ||x - c||^2, x2 <= 1.5, x1 + x3 <= 2: x2 clips at 1.5 (multiplier c2 - 1.5 = 0.5) and
    # (x1, x3) is (1, 3) projected onto x1 + x3 = 2, i.e. (0, 2) with multiplier (1 + 3 - 2) / 2 = 1.
    c = np.array([1.0, 2.0, 3.0])
    H, f = np.eye(3), -c
    lb, ub = np.full(3, -np.inf), np.array([np.inf, 1.5, np.inf])
    A, lbA, ubA = np.array([[1.0, 0.0, 1.0]]), np.array([-np.inf]), np.array([2.0])
    s = afmpc.qp.solve(H, f, lb, ub, A, lbA, ubA)
    assert s.status == "optimal" and s.primal_feasible
    np.testing.assert_allclose(s.x, [0.0, 1.5, 2.0], atol=1e-12)
    np.testing.assert_allclose(s.multipliers_variable, [0.0, 0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(s.multipliers_constraint, [1.0], atol=1e-12)
    assert max(kkt(H, f, lb, ub, A, lbA, ubA, s)) < 1e-12
    assert max(s.kkt.values()) < 1e-12


def test_random_problems_satisfy_kkt():
    rng = np.random.default_rng(7)
    for _ in range(20):
        n, m = rng.integers(2, 10), rng.integers(0, 8)
        M = rng.standard_normal((n, n))
        H, f = M @ M.T + n * np.eye(n), rng.standard_normal(n) * 10
        lb, ub = -rng.uniform(0.1, 1, n), rng.uniform(0.1, 1, n)
        A = rng.standard_normal((m, n))
        lbA, ubA = -rng.uniform(0.1, 1, m), rng.uniform(0.1, 1, m)  # x = 0 is feasible
        s = afmpc.qp.solve(H, f, lb, ub, A, lbA, ubA)
        assert s.status == "optimal"
        stationarity, violation, complementarity = kkt(H, f, lb, ub, A, lbA, ubA, s)
        assert stationarity < 1e-9 * (1 + np.max(np.abs(f))) and violation < 1e-9 and complementarity < 1e-9


def test_unconstrained_and_infeasible():
    H, f = np.array([[2.0, 0.5], [0.5, 1.0]]), np.array([1.0, -1.0])
    s = afmpc.qp.solve(H, f)
    np.testing.assert_allclose(s.x, np.linalg.solve(H, -f), rtol=1e-14)
    assert afmpc.qp.solve(H, f, lb=np.array([1.0, 0.0]), ub=np.array([0.0, 1.0])).status == "primal_infeasible"
    assert afmpc.qp.solve(-H, f).status == "not_positive_definite"
    with pytest.raises(ValueError, match="H: expected a 2 x 2 array"):
        afmpc.qp.solve(np.eye(3), f)
