#pragma once
// The end of one block solve: its answers written into the whole problem's Result (the block's
// variables, rows and active set at their indices in the whole problem), the primal feasibility
// of the returned x, and the final active set kept for the next warm start.
#include <cmath>
#include <cstddef>

#include "active_set.hpp"
#include "constraints.hpp"

namespace afmpc::qp::detail {

template <int N, int M>
struct BlockOutput {
  Result& res;
  WarmStartMemory& warm;
  const int* gvar;  // index in the whole problem of local variable i
  const int* grow;  // ... of local row j
  int total_n;
  Scalar feasibility_tolerance;

  // The whole problem's index of local constraint c.
  [[nodiscard]] int global(int c, int n) const noexcept { return c < n ? gvar[c] : total_n + grow[c - n]; }

  // Writes the block's x (ax = A x when ax_current, else formed here into ax), multipliers,
  // activities and active set, adds its iterations and kept warm-start constraints, and returns
  // `status`. The whole result was cleared (zero multipliers, inactive) before the first block.
  AFMPC_QP_ALWAYS_INLINE Status write(Status status, const ActiveSet<N, M>& as, const Constraints<N, M>& cons,
                                      const Scalar* x, Scalar* ax, bool ax_current, Scalar* sax,
                                      int iterations, int warm_kept) noexcept {
    const int n = cons.n;
    const int q = as.q;
    // Multipliers in the qp-format.md convention: lambda = -side * u.
    for (int i = 0; i < q; ++i) {
      const int c = as.act[i];
      const Scalar lambda = -static_cast<Scalar>(as.sd[i]) * as.u[i];
      if (c < n) {
        res.multipliers_variable[gvar[c]] = lambda;
      } else {
        res.multipliers_constraint[grow[c - n]] = lambda;
      }
    }
    for (int i = 0; i < n; ++i) res.x[gvar[i]] = x[i];
    for (int i = 0; i < q; ++i) {
      const int c = as.act[i];
      const Activity a =
          cons.is_equality(c) ? Activity::equality : (as.sd[i] > 0 ? Activity::lower : Activity::upper);
      if (c < n) {
        res.activity_variable[static_cast<std::size_t>(gvar[c])] = a;
      } else {
        res.activity_constraint[static_cast<std::size_t>(grow[c - n])] = a;
      }
      res.active_set[static_cast<std::size_t>(res.active_set_size) + static_cast<std::size_t>(i)] =
          global(c, n);
    }
    res.active_set_size += q;
    res.warm_start_constraints += warm_kept;
    res.iterations += iterations;
    if (!ax_current) cons.compute_ax(x, ax);
    record_feasibility(cons, x, ax, sax);
    // Warm-start memory (Solver keeps it only when every block ends optimal or at the cap).
    for (int i = 0; i < q; ++i) {
      const auto slot = static_cast<std::size_t>(warm.fill) + static_cast<std::size_t>(i);
      warm.final_constraint[slot] = global(as.act[i], n);
      warm.final_side[slot] = as.sd[i];
    }
    warm.fill += q;
    return status;
  }

 private:
  // Violation of constraint c at `value`; a NaN value (or an infinite one at an infinite side)
  // counts as infinitely violated.
  static Scalar violation_of(const Constraints<N, M>& cons, int c, Scalar value) noexcept {
    const Scalar vl = cons.lo[c] - value;
    const Scalar vu = value - cons.hi[c];
    const Scalar v = vl > vu ? vl : vu;
    return v > 0.0 ? v : (v == v ? 0.0 : kInf);
  }

  // Feasibility of the returned x, with the scaling of KktResiduals::primal_feasibility
  // (violation <= tolerance (1 + |x_i|), or (1 + sum_k |A_jk x_k|) for a row). The absolute
  // violations come first: every scale is >= 1, so when none exceeds the tolerance the scaled
  // test cannot fail and the |A| |x| pass is skipped (same verdict as the full test).
  AFMPC_QP_ALWAYS_INLINE void record_feasibility(const Constraints<N, M>& cons, const Scalar* x,
                                                 const Scalar* ax, Scalar* sax) noexcept {
    const int n = cons.n;
    const int m = cons.m;
    Scalar worst_abs = 0.0;
    // Bounds and rows in separate loops (no select on the value's source: packed).
    for (int i = 0; i < n; ++i) {
      const Scalar viol = violation_of(cons, i, x[i]);
      worst_abs = viol > worst_abs ? viol : worst_abs;
    }
    for (int j = 0; j < m; ++j) {
      const Scalar viol = violation_of(cons, n + j, ax[j]);
      worst_abs = viol > worst_abs ? viol : worst_abs;
    }
    bool feasible = true;
    if (!(worst_abs <= feasibility_tolerance)) {
      for (int j = 0; j < m; ++j) {
        Scalar acc = 0.0;
        if (cons.sparse_rows) {
          acc = std::abs(cons.sp_val[j][0]) * std::abs(x[cons.sp_idx[j][0]]) +
                std::abs(cons.sp_val[j][1]) * std::abs(x[cons.sp_idx[j][1]]);
        } else {
          for (int k = 0; k < n; ++k)
            acc += std::abs(cons.A[j + static_cast<std::ptrdiff_t>(k) * m]) * std::abs(x[k]);
        }
        sax[j] = acc;
      }
      for (int c = 0; c < n + m; ++c) {
        const Scalar scale = 1.0 + (c < n ? std::abs(x[c]) : sax[c - n]);
        const Scalar value = c < n ? x[c] : ax[c - n];
        if (!(violation_of(cons, c, value) <= feasibility_tolerance * scale)) feasible = false;
      }
    }
    res.max_violation = worst_abs > res.max_violation ? worst_abs : res.max_violation;
    res.primal_feasible = res.primal_feasible && feasible;
  }
};

}  // namespace afmpc::qp::detail
