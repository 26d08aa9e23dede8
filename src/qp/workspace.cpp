// Sizing of the solver's kept memory (once, at construction: no solve allocates).
#include "workspace.hpp"

#include "solve_types.hpp"

namespace afmpc::qp::detail {

void RowAnalysisCache::size(int max_n, int max_m) {
  const auto m = static_cast<std::size_t>(max_m);
  a.assign(m * static_cast<std::size_t>(max_n), 0.0);
  index.assign(2 * m, 0);
  value.assign(2 * m, 0.0);
  norm1.assign(m, 0.0);
}

void RuntimeWorkspace::size(int max_n, int max_m) {
  const auto n = static_cast<std::size_t>(max_n);
  const auto m = static_cast<std::size_t>(max_m);
  const std::size_t nc = n + m;
  j1.assign(n * n, 0.0);
  q1.assign(n * n, 0.0);
  r.assign(n * n, 0.0);
  for (auto* v : {&d1, &z, &dual_step, &u, &dense_normal, &x, &q1_f, &rinv, &mw, &zw, &b})
    v->assign(n + 1, 0.0);
  for (auto* v : {&ax, &abs_ax, &norm1}) v->assign(m + 1, 0.0);
  lower.assign(nc, 0.0);
  j1_rowdot2.assign(m + 1, 0.0);
  j1_row2.assign(n + 1, 0.0);
  dense_row.assign(n + 1, 0.0);
  row_norm2.assign(m + 1, 0.0);
  score.assign(nc, 0.0);
  penalty.assign(nc, 0.0);
  upper.assign(nc, 0.0);
  active.assign(n + 1, 0);
  side.assign(n + 1, 0);
  position.assign(nc, -1);
}

void WarmStartMemory::size(int max_n, int max_m) {
  const auto n = static_cast<std::size_t>(max_n);
  mark.assign(n + static_cast<std::size_t>(max_m), 0);
  final_constraint.assign(n + 1, 0);
  final_side.assign(n + 1, 0);
  start_constraint.assign(n + 1, 0);
  start_side.assign(n + 1, 0);
}

}  // namespace afmpc::qp::detail
