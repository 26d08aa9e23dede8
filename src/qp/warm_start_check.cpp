// The poor-start test of a warm start: warm_start_check.hpp.
#include "warm_start_check.hpp"

#include "factorization.hpp"

namespace afmpc::qp::detail {

void unconstrained_minimiser(const FactorView& factors, int n, const Scalar* f, Scalar* x0) noexcept {
  Scalar lf[kMaxVariables];
  if (n == 9) {
    const InverseFactors<9> inverse{.j0 = factors.j0, .bound_norm2 = factors.bound_norm2, .n = 9};
    inverse.minimiser(f, lf, x0);
  } else {
    const InverseFactors<0> inverse{.j0 = factors.j0, .bound_norm2 = factors.bound_norm2, .n = n};
    inverse.minimiser(f, lf, x0);
  }
}

namespace {

// Row j of A times x0 (A column-major, m rows).
Scalar row_value(const Problem& problem, int j, const Scalar* x0) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  const Scalar* a = problem.constraint_matrix.data();
  Scalar value = 0.0;
  for (int k = 0; k < n; ++k) value += a[j + k * m] * x0[k];
  return value;
}

// Whether x0 violates constraint c on `lower` (or the upper) side: strictly, so a NaN or an
// infinite side reads as met.
bool violated(const Problem& problem, int c, bool lower, const Scalar* x0) noexcept {
  const int n = problem.num_variables();
  if (c < n) return lower ? x0[c] < problem.variable_lower[c] : x0[c] > problem.variable_upper[c];
  const Scalar value = row_value(problem, c - n, x0);
  return lower ? value < problem.constraint_lower[c - n] : value > problem.constraint_upper[c - n];
}

bool is_equality(const Problem& problem, int c) noexcept {
  const int n = problem.num_variables();
  return c < n ? problem.variable_lower[c] == problem.variable_upper[c]
               : problem.constraint_lower[c - n] == problem.constraint_upper[c - n];
}

bool feasible(const Problem& problem, const Scalar* x0) noexcept {
  const int n = problem.num_variables();
  for (int i = 0; i < n; ++i) {
    if (x0[i] < problem.variable_lower[i] || x0[i] > problem.variable_upper[i]) return false;
  }
  for (int j = 0; j < problem.num_constraints(); ++j) {
    const Scalar value = row_value(problem, j, x0);
    if (value < problem.constraint_lower[j] || value > problem.constraint_upper[j]) return false;
  }
  return true;
}

}  // namespace

bool active_set_settled(WarmStartMemory& warm) noexcept {
  if (warm.copied_size < 0) return true;  // no S' known: the warm start is tried
  warm.stamp += 2;
  for (int j = 0; j < warm.copied_size; ++j) {
    const auto k = static_cast<std::size_t>(j);
    warm.mark[static_cast<std::size_t>(warm.start_constraint[k])] =
        warm.stamp + (warm.start_side[k] > 0 ? 1 : 0);
  }
  int common = 0;
  for (int i = 0; i < warm.final_size; ++i) {
    const auto k = static_cast<std::size_t>(i);
    common += static_cast<int>(warm.mark[static_cast<std::size_t>(warm.final_constraint[k])] ==
                               warm.stamp + (warm.final_side[k] > 0 ? 1 : 0));
  }
  const int changes = warm.final_size + warm.copied_size - 2 * common;
  return changes <= kSettledChanges || 2 * changes <= warm.final_size;
}

WarmStartJudgement judge_warm_set(const Problem& problem, WarmStartMemory& warm, const Scalar* x0) noexcept {
  int inequalities = 0;
  int met = 0;
  for (int i = 0; i < warm.start_size; ++i) {
    const int c = warm.start_constraint[i];
    if (is_equality(problem, c)) continue;
    ++inequalities;
    met += static_cast<int>(!violated(problem, c, warm.start_side[i] > 0, x0));
  }
  WarmStartJudgement out{.verdict = WarmStartVerdict::keep, .met = met};
  if (met == 0 || 2 * met < inequalities) return out;
  warm.start_size = 0;
  out.verdict = feasible(problem, x0) ? WarmStartVerdict::nothing_to_add : WarmStartVerdict::poor;
  return out;
}

}  // namespace afmpc::qp::detail
