// Sizing of the solver's kept memory (once, at construction: no solve allocates).
#include "workspace.hpp"

#include "solve_types.hpp"

namespace afmpc::qp::detail {

namespace {

// Consecutive pieces of one buffer.
template <class T>
struct Pieces {
  T* next;
  T* take(int count) noexcept {
    T* p = next;
    next += count;
    return p;
  }
};

// The buffers' lengths for n variables and m rows (the pieces cut() takes).
constexpr int reals_for(int n, int m) {
  return 3 * n * n + Vec::count * (n + 1) + 3 * (m + 1) + 4 * (n + m) + 2 * (m + 1) + 2 * (n + 1);
}

}  // namespace

void RowAnalysisCache::size(int max_n, int max_m) {
  const auto m = static_cast<std::size_t>(max_m);
  a.assign(m * static_cast<std::size_t>(max_n), 0.0);
  index.assign(2 * m, 0);
  value.assign(2 * m, 0.0);
  norm1.assign(m, 0.0);
}

void RuntimeWorkspace::size(int max_n, int max_m) {
  reals.assign(static_cast<std::size_t>(reals_for(max_n, max_m)), 0.0);
  ints.assign(2 * static_cast<std::size_t>(max_n) + static_cast<std::size_t>(max_m) + 1, -1);
  bytes.assign(static_cast<std::size_t>(max_n) + 1, 0);
}

RuntimeWorkspace::Cut RuntimeWorkspace::cut(int n, int m) noexcept {
  Pieces<Scalar> s{reals.data()};
  Pieces<int> i{ints.data()};
  Cut c{};
  c.q1 = s.take(n * n);
  c.j1 = s.take(n * n);
  c.r = s.take(n * n);
  c.vectors = s.take(Vec::count * (n + 1));
  c.row_vectors = s.take(3 * (m + 1));
  c.lower = s.take(n + m);
  c.upper = s.take(n + m);
  c.score = s.take(n + m);
  c.penalty = s.take(n + m);
  c.row_norm2 = s.take(m + 1);
  c.j1_rowdot2 = s.take(m + 1);
  c.j1_row2 = s.take(n + 1);
  c.dense_row = s.take(n + 1);
  c.position = i.take(n + m);
  c.active = i.take(n + 1);
  c.side = bytes.data();
  return c;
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
