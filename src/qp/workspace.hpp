#pragma once
// The arrays of one block solve, and where they live.
//
// A kernel of compile-time size keeps them on its stack (KernelStorage), where the compiler can
// see that none of them aliases the problem data, the result or each other, and keeps values in
// registers across the loops. The run-time-size kernel uses the RuntimeWorkspace sized at
// construction. Both are bound to one Workspace of pointers, which the parts read.
// The stack storage is aligned to a 4 KiB page: without that the time per solve depended on
// where the stack happened to lie (4K aliasing of workspace stores with loads of the solver's
// heap arrays). It costs up to 4 KiB of extra stack per solve.
#include <cstdint>
#include <vector>

#include "active_set.hpp"
#include "afmpc/qp/types.hpp"
#include "constraints.hpp"
#include "dual_iteration.hpp"
#include "scalar.hpp"

namespace afmpc::qp::detail {

// The kernel's arrays for run-time sizes, sized once for max_n variables and max_m rows.
struct RuntimeWorkspace {
  std::vector<Scalar> j1, q1, r;  // n x n
  // n + 1 each: d1, z, the dual step R^-1 d1, u, a dense normal, x, Q1' L^-1 f, 1 / R_ii,
  // m = L^-1 n, zw, the active sides' b
  std::vector<Scalar> d1, z, dual_step, u, dense_normal, x, q1_f, rinv, mw, zw, b;
  std::vector<Scalar> ax, abs_ax, norm1;      // m + 1 each
  std::vector<Scalar> lower;                  // n + m
  std::vector<Scalar> j1_rowdot2;             // m + 1
  std::vector<Scalar> j1_row2, dense_row;     // n + 1 each
  std::vector<Scalar> row_norm2;              // m + 1
  std::vector<Scalar> score, penalty, upper;  // n + m each
  std::vector<int> active;
  std::vector<std::int8_t> side;
  std::vector<int> position;  // n + m
  void size(int max_n, int max_m);
};

// The arrays one block solve works on, grouped by the part that uses them.
struct Workspace {
  ConstraintArrays constraints;
  ActiveSetArrays active_set;
  IterationArrays iteration;
};

// Stack storage of a kernel with compile-time sizes: the n-sized arrays when N > 0, the
// (n + m)-sized ones when M > 0 too; unused groups have length 1. The sparse rows are always
// here (M rows, or kMaxConstraints for a run-time m).
template <int N, int M>
struct KernelStorage {
  static constexpr bool local_n = N > 0;
  static constexpr bool local_c = N > 0 && M > 0;
  static constexpr int ln = local_n ? N : 1;
  static constexpr int lc = local_c ? N + M : 1;
  static constexpr int ls = local_c ? M : kMaxConstraints;
  alignas(local_n ? 4096 : 64) Scalar q1[ln * ln];
  alignas(64) Scalar j1[ln * ln];
  alignas(64) Scalar r[ln * ln];
  alignas(64) Scalar vectors[11][ln + 1];     // the n + 1 vectors
  alignas(64) Scalar row_vectors[3][lc + 1];  // ax, |A||x|, ||a_j||_1
  alignas(64) Scalar sides[2][lc];
  alignas(64) int active[ln + 1];
  alignas(64) std::int8_t side[ln + 1];
  alignas(64) int position[lc];
  alignas(64) int sp_index[ls][2];
  alignas(64) Scalar sp_value[ls][2];
  alignas(64) Scalar score[lc];
  alignas(64) Scalar penalty[lc];
  alignas(64) Scalar row_norm2[local_c ? M : 1];
  alignas(64) Scalar j1_rowdot2[local_c ? M : 1];
  alignas(64) Scalar j1_row2[ln];
  alignas(64) Scalar dense_row[ln];

  // The workspace of this kernel: the stack arrays where they are sized, the heap's otherwise.
  Workspace bind(RuntimeWorkspace& heap) noexcept {
    // An array of the n-sized group (or of the (n + m)-sized one): the stack's where it is sized.
    const auto by_n = [](auto* stack, auto& in_heap) { return local_n ? stack : in_heap.data(); };
    const auto by_c = [](auto* stack, auto& in_heap) { return local_c ? stack : in_heap.data(); };
    Workspace w{};
    w.constraints = {by_c(sides[0], heap.lower),
                     by_c(sides[1], heap.upper),
                     by_c(position, heap.position),
                     by_c(penalty, heap.penalty),
                     by_c(row_vectors[2], heap.norm1),
                     sp_index,
                     sp_value,
                     by_n(vectors[4], heap.dense_normal)};
    w.active_set = {by_n(q1, heap.q1),
                    by_n(j1, heap.j1),
                    by_n(r, heap.r),
                    by_n(vectors[8], heap.rinv),
                    by_n(active, heap.active),
                    by_n(side, heap.side),
                    by_n(vectors[7], heap.b),
                    by_n(vectors[3], heap.u),
                    by_n(vectors[0], heap.d1),
                    by_n(vectors[10], heap.zw),
                    by_n(j1_row2, heap.j1_row2),
                    by_c(j1_rowdot2, heap.j1_rowdot2),
                    by_n(dense_row, heap.dense_row)};
    w.iteration = {
        by_n(vectors[5], heap.x),          by_n(vectors[6], heap.q1_f), by_n(vectors[2], heap.dual_step),
        by_n(vectors[9], heap.mw),         by_n(vectors[1], heap.z),    by_c(row_vectors[0], heap.ax),
        by_c(row_vectors[1], heap.abs_ax), by_c(score, heap.score),     by_c(row_norm2, heap.row_norm2)};
    return w;
  }
};

}  // namespace afmpc::qp::detail
