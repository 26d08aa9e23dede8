#pragma once
// The dual iteration of Goldfarb & Idnani (GI §3) on one block, in the partial-J form of
// active_set.hpp: a start (the unconstrained minimiser with a forced prefix of constraints),
// then per iteration a scan for the constraint to add (choose), its primal and dual steps
// (add_violated), and at the end the result (BlockOutput::write).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "active_set.hpp"
#include "block_output.hpp"
#include "constraints.hpp"
#include "dense_kernels.hpp"
#include "factorization.hpp"

namespace afmpc::qp::detail {

// The arrays of the iteration (in the kernel's Workspace).
struct IterationArrays {
  Scalar* x;
  Scalar* g;          // Q1' L^-1 f (start)
  Scalar* rs;         // R^-1 d1: the dual step direction; R^-T b at the start
  Scalar* mw;         // m = L^-1 n of the candidate
  Scalar* z;          // z = L^-T zw, the primal step direction
  Scalar* ax;         // A x
  Scalar* sax;        // |A| |x|
  Scalar* score;      // the scan's penalised violations
  Scalar* row_norm2;  // ||L^-1 a_j||^2 of each row, formed on the first scan with a violated row
};

template <int N, int M>
struct DualIteration : IterationArrays {
  static constexpr int kBlock = 64;  // constraints per violation mask
  static constexpr int kRowMasks = (kMaxConstraints + kBlock - 1) / kBlock;
  static_assert(kMaxVariables <= kBlock, "the bounds' candidates fit one mask");

  DualIteration(IterationArrays arrays, Constraints<N, M>& constraints, const InverseFactors<N>& inverse,
                ActiveSet<N, M>& active, BlockOutput<N, M>& output, const Settings& st,
                int iteration_cap) noexcept
      : IterationArrays(arrays),
        n(constraints.n),
        m(constraints.m),
        cons(constraints),
        factors(inverse),
        as(active),
        out(output),
        activation_tolerance(st.activation_tolerance),
        dep2(st.dependency_tolerance * st.dependency_tolerance),
        max_iterations(iteration_cap) {}

  int n;
  int m;
  Constraints<N, M>& cons;
  const InverseFactors<N>& factors;
  ActiveSet<N, M>& as;
  BlockOutput<N, M>& out;
  Scalar activation_tolerance;
  Scalar dep2;  // dependency_tolerance^2
  int max_iterations;
  int it = 0;                    // dual iterations of this block
  int warm_kept = 0;             // constraints kept from the warm-start set
  bool ax_current = false;       // ax = A x for the current x
  bool row_norms_ready = false;  // row_norm2 formed

  AFMPC_QP_ALWAYS_INLINE Status finish(Status status) noexcept {
    return out.write(status, as, cons, x, ax, ax_current, sax, it, warm_kept);
  }

  // Adds constraint c on `side` to the start's prefix unless it is active, infinite or dependent
  // on the prefix so far.
  bool force(int c, int side) noexcept {
    if (cons.pos[c] != -1 || as.q >= n) return false;
    const Scalar b = side > 0 ? cons.lo[c] : -cons.hi[c];
    if (!std::isfinite(b)) return false;
    const Normal nr = cons.normal(c, side);
    factors.to_w_space(nr, mw);
    bool dependent = false;
    const Scalar d2 = as.direction(nr, mw, dot<N>(mw, mw, n), dependent);
    if (dependent) return false;
    factors.to_x_space(as.zw, z);
    as.append(c, side, b, 0.0, d2, z);
    return true;
  }

  // The start: the previous active set in its order, then the equalities (never dropped), then
  // x0 = -H^-1 f corrected for that prefix.
  AFMPC_QP_ALWAYS_INLINE void start(const KernelTask& task, const DataCheck& check,
                                    const Scalar* f) noexcept {
    for (int i = 0; i < task.warm_size; ++i) {
      if (force(task.warm_constraint[i], task.warm_side[i])) ++warm_kept;
    }
    if (!check.contradictory && check.any_equality) {
      for (int c = 0; c < n + m; ++c) {
        if (cons.pos[c] == -1 && cons.is_equality(c) && std::isfinite(cons.lo[c])) force(c, +1);
      }
    }
    // Unconstrained minimiser x0 = -L^-T (L^-1 f); L^-1 f kept in zw for the prefix below.
    factors.times_inverse_l(f, as.zw);
    factors.to_x_space(as.zw, x);
    for (int i = 0; i < n; ++i) x[i] = -x[i];
    if (as.q > 0) start_from_prefix();
  }

  // The prefix's multipliers u = R^-1 (R^-T b + J1' f) (GI's equality-constrained pair, J1' f =
  // Q1' L^-1 f); the most negative inequality multiplier is dropped until none is negative; then
  // x = J1 R^-T b - J2 J2' f = x0 + L^-T Q1 (R^-T b + J1' f). A valid GI start from any prefix.
  AFMPC_QP_ALWAYS_INLINE void start_from_prefix() noexcept {
    const Scalar* Q = as.Q;
    for (;;) {
      for (int j = 0; j < as.q; ++j) g[j] = dot<N>(Q + j * n, as.zw, n);
      as.forward_solve_b(rs);
      for (int i = 0; i < as.q; ++i) z[i] = rs[i] + g[i];
      as.back_solve(z, as.u);
      int worst = -1;
      Scalar most_negative = 0.0;
      for (int i = 0; i < as.q; ++i) {
        if (!cons.is_equality(as.act[i]) && as.u[i] < most_negative) {
          most_negative = as.u[i];
          worst = i;
        }
      }
      if (worst < 0) break;
      as.remove(worst);
      if (warm_kept > 0) --warm_kept;
      if (as.q == 0) break;
    }
    if (as.q > 0) {
      // mw = Q1 (R^-T b + J1' f), then x += L^-T mw.
      for (int i = 0; i < n; ++i) mw[i] = 0.0;
      for (int i = 0; i < as.q; ++i) axpy<N>(z[i], Q + i * n, mw, n);
      for (int j = 0; j < n; ++j) axpy<N>(mw[j], factors.j0 + j * n, x, n);
    }
  }

  // GI's loop: add the chosen violated constraint until none is left, the cap is reached or the
  // constraints are found contradictory.
  AFMPC_QP_ALWAYS_INLINE Status iterate() noexcept {
    for (;;) {
      const Candidate p = choose();
      if (p.c < 0) return finish(Status::optimal);
      if (it >= max_iterations) return finish(Status::iteration_limit);
      Status end = Status::optimal;
      if (!add_violated(p.c, p.lower ? 1 : -1, end)) return end;
    }
  }

  struct Candidate {
    int c = -1;
    bool lower = false;
    Scalar gain = 0.0;
  };

  // GI step 1, the choice of the violated constraint to add. Any violated constraint keeps the
  // method convergent; this one takes the largest dual-objective gain of a full step,
  // s^2 / (2 ||J2' n||^2) (s the violation; the gain of step t2 = s / ||J2' n||^2 is t2 s / 2),
  // which rarely adds a constraint that is dropped later.
  // ||J2' n||^2 = ||L^-1 n||^2 - ||J1' n||^2 from the cached ||L^-1 n||^2 and J1's rows (no
  // product with Q1 per candidate). The cancellation in that difference only affects the
  // choice, never a step; it is floored at dependency_tolerance^2 ||L^-1 n||^2.
  // Candidates: the free constraints with a positive violation (filtered branch-free through
  // `score`, where an active, satisfied or NaN one cannot pass) that also exceed
  // activation_tolerance (1 + |side| + ||a||_1 ||x||_inf) (a = e_i for a bound). Ties go to the
  // first index, bounds before rows.
  AFMPC_QP_ALWAYS_INLINE Candidate choose() noexcept {
    cons.compute_ax(x, ax);
    ax_current = true;
    const Scalar xinf = max_abs<N>(x, n);
    const std::uint64_t bound_mask = violations<N>(cons.lo, cons.hi, x, cons.pen, n, score);
    std::uint64_t row_mask[kRowMasks] = {};
    const bool any_row = row_violations(row_mask);
    if (any_row && !row_norms_ready) form_row_norms();
    Candidate best;
    for (std::uint64_t bits = bound_mask; bits != 0; bits &= bits - 1) {
      const int i = std::countr_zero(bits);
      const bool lower = cons.lo[i] - x[i] > x[i] - cons.hi[i];
      consider(best, i, gain_of(i, score[i], lower, 1.0, xinf, factors.bound_norm2[i], as.j1_row2[i]), lower);
    }
    for (int b = 0; b * kBlock < m; ++b) {
      for (std::uint64_t bits = row_mask[b]; bits != 0; bits &= bits - 1) {
        const int j = b * kBlock + std::countr_zero(bits);
        const int c = n + j;
        const bool lower = cons.lo[c] - ax[j] > ax[j] - cons.hi[c];
        consider(best, c, gain_of(c, score[c], lower, cons.norm1[j], xinf, row_norm2[j], as.j1_rowdot2[j]),
                 lower);
      }
    }
    return best;
  }

  // The rows' violations into score and one mask per 64 rows (one mask for the default size);
  // whether any row is violated.
  bool row_violations(std::uint64_t* row_mask) noexcept {
    if constexpr (M > 0 && M <= kBlock) {
      row_mask[0] = violations<M>(cons.lo + n, cons.hi + n, ax, cons.pen + n, m, score + n);
      return row_mask[0] != 0;
    } else {
      bool any_row = false;
      for (int b = 0; b * kBlock < m; ++b) {
        const int first = b * kBlock;
        row_mask[b] = violations<0>(cons.lo + n + first, cons.hi + n + first, ax + first,
                                    cons.pen + n + first, std::min(kBlock, m - first), score + n + first);
        any_row |= row_mask[b] != 0;
      }
      return any_row;
    }
  }

  // ||L^-1 a_j||^2 of every row, once per solve (a warm solve with nothing to add forms none).
  // A sparse row's comes from its two columns of L^-1 (rows of J0), with the value of the dense
  // dot(mw, mw).
  void form_row_norms() noexcept {
    for (int j = 0; j < m; ++j) {
      if (cons.sparse_rows) {
        row_norm2[j] =
            factors.sparse_norm2(cons.sp_idx[j][0], cons.sp_val[j][0], cons.sp_idx[j][1], cons.sp_val[j][1]);
      } else {
        factors.to_w_space(cons.normal(n + j, 1), mw);
        row_norm2[j] = dot<N>(mw, mw, n);
      }
    }
    row_norms_ready = true;
  }

  // Gain of a candidate with violation `viol` of its `lower` (or upper) side, tolerance weight
  // ||a||_1, ||L^-1 n||^2 and ||J1' n||^2; 0 when the violation is within the tolerance.
  Scalar gain_of(int c, Scalar viol, bool lower, Scalar weight, Scalar xinf, Scalar norm2_w,
                 Scalar d1sq) const noexcept {
    const Scalar threshold =
        activation_tolerance * (1.0 + weight * xinf + std::abs(select(lower, cons.lo[c], cons.hi[c])));
    const Scalar d2 = norm2_w - d1sq;
    const Scalar floor = dep2 * norm2_w;
    const Scalar gain = viol * viol / (d2 > floor ? d2 : floor);
    return viol > threshold ? gain : 0.0;
  }

  // First maximum, kept with selects instead of a data-dependent branch.
  static void consider(Candidate& best, int c, Scalar gain, bool lower) noexcept {
    const bool better = gain > best.gain;
    best.gain = better ? gain : best.gain;
    best.c = better ? c : best.c;
    best.lower = better ? lower : best.lower;
  }

  // GI step 2 for the violated constraint p on side pside: partial steps (an active multiplier
  // reaches zero first, t1 < t2: it is removed and p tried again) until the full step t2 adds p.
  // Returns false when the solve ends here, with its status in `end`.
  AFMPC_QP_ALWAYS_INLINE bool add_violated(int p, int pside, Status& end) noexcept {
    const Scalar bp = pside > 0 ? cons.lo[p] : -cons.hi[p];
    Scalar up = 0.0;
    const Normal nr = cons.normal(p, pside);
    factors.to_w_space(nr, mw);
    // ||J' n||^2 = ||L^-1 n||^2, as cached for the scan.
    const Scalar nh = p < n ? factors.bound_norm2[p] : row_norm2[p - n];
    for (;;) {
      const Scalar nx = normal_dot<N>(nr, x, n);
      bool dependent = false;
      const Scalar d2 = as.direction(nr, mw, nh, dependent);
      as.back_solve(as.d, rs);
      // Dual step length t1: the first inequality multiplier to reach zero.
      Scalar t1 = kInf;
      int k = -1;
      for (int i = 0; i < as.q; ++i) {
        if (rs[i] > 0.0 && !cons.is_equality(as.act[i])) {
          const Scalar ratio = as.u[i] / rs[i];
          if (ratio < t1) {
            t1 = ratio;
            k = i;
          }
        }
      }
      // Primal (full) step length t2, which makes p active.
      Scalar t2 = kInf;
      if (!dependent) t2 = std::max(0.0, (bp - nx) / d2);
      const Scalar t = std::min(t1, t2);
      if (!(t < kInf)) {
        // No primal step and no dual step: the constraints are contradictory (GI step 2(c)(i)).
        end = finish(Status::primal_infeasible);
        return false;
      }
      ++it;
      if (!dependent) {
        factors.to_x_space(as.zw, z);  // z = J2 J2' n = L^-T (m - Q1 d1)
        axpy<N>(t, z, x, n);
        ax_current = false;
      }
      for (int i = 0; i < as.q; ++i) as.u[i] -= t * rs[i];
      up += t;
      if (t2 <= t1) {
        as.append(p, pside, bp, up, d2, z);
        return true;
      }
      if (k >= 0) as.u[k] = 0.0;
      as.remove(k);
      if (it >= max_iterations) {
        end = finish_partial(p, pside, up);
        return false;
      }
    }
  }

  // The cap fell during p's partial steps: the last iterate, with p's partial multiplier.
  AFMPC_QP_ALWAYS_INLINE Status finish_partial(int p, int pside, Scalar up) noexcept {
    const Scalar lambda = -static_cast<Scalar>(pside) * up;
    finish(Status::iteration_limit);
    if (p < n) {
      out.res.multipliers_variable[out.gvar[p]] = lambda;
    } else {
      out.res.multipliers_constraint[out.grow[p - n]] = lambda;
    }
    return Status::iteration_limit;
  }
};

}  // namespace afmpc::qp::detail
