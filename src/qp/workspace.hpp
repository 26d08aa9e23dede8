#pragma once
// The arrays of one block solve, and where they live.
//
// A kernel of compile-time size keeps them on its stack (KernelStorage), where the compiler can
// see that none of them aliases the problem data, the result or each other, and keeps values in
// registers across the loops. The run-time-size kernel uses the RuntimeWorkspace sized at
// construction. Both are bound to one Workspace of pointers, which the parts read.
// The arrays lie back to back, each sized by the solve's n and m (the heap's are cut for the
// actual sizes at every bind): with cold caches a solve pays per cache line it touches, and
// padding each array to a line of its own added about one line per array.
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

// The arrays of the run-time-size kernel (and the (n + m)-sized ones of a compile-time N with a
// run-time m): three buffers sized once for max_n variables and max_m rows, cut into the arrays
// of a solve's n and m by cut(), the first array of each group after the last of the one before.
struct RuntimeWorkspace {
  std::vector<Scalar> reals;
  std::vector<int> ints;
  std::vector<std::int8_t> bytes;
  void size(int max_n, int max_m);
  // The arrays for n variables and m rows, in the order of KernelStorage's.
  struct Cut {
    Scalar *q1, *j1, *r, *vectors, *row_vectors, *lower, *upper, *score, *penalty, *row_norm2, *j1_rowdot2,
        *j1_row2, *dense_row;
    int *position, *active;
    std::int8_t* side;
  };
  [[nodiscard]] Cut cut(int n, int m) noexcept;
};

// The arrays one block solve works on, grouped by the part that uses them.
struct Workspace {
  ConstraintArrays constraints;
  ActiveSetArrays active_set;
  IterationArrays iteration;
};

// The n + 1 vectors of a solve, by their index in KernelStorage::vectors (those every solve
// writes first).
struct Vec {
  enum : int { x, zw, mw, z, d1, u, dual_step, b, rinv, q1_f, dense_normal, count };
};

// Stack storage of a kernel with compile-time sizes: the n-sized arrays when N > 0, the
// (n + m)-sized ones when M > 0 too; unused groups have length 1. The sparse rows are always
// here (M rows, or kMaxConstraints for a run-time m).
template <int N, int M>
struct KernelStorage {
  static constexpr bool local_n = N > 0;
  static constexpr bool local_c = N > 0 && M > 0;
  static constexpr int ln = local_n ? N : 1;
  static constexpr int lm = local_c ? M : 1;
  static constexpr int lc = local_c ? N + M : 1;
  static constexpr int ls = local_c ? M : kMaxConstraints;
  alignas(local_n ? 4096 : 64) Scalar q1[ln * ln];
  Scalar j1[ln * ln];
  Scalar r[ln * ln];
  Scalar vectors[Vec::count][ln + 1];
  Scalar row_vectors[3][lm + 1];  // ax, |A||x|, ||a_j||_1
  Scalar sides[2][lc];
  Scalar score[lc];
  Scalar penalty[lc];
  Scalar sp_value[ls][2];
  Scalar row_norm2[lm];
  Scalar j1_rowdot2[lm];
  Scalar j1_row2[ln];
  Scalar dense_row[ln];
  int position[lc];
  int sp_index[ls][2];
  int active[ln + 1];
  std::int8_t side[ln + 1];

  // The workspace of this kernel for n variables and m rows: the stack arrays where they are
  // sized, the heap's otherwise.
  Workspace bind(RuntimeWorkspace& heap, int n, int m) noexcept {
    // A kernel with every array on the stack cuts nothing (the heap's arrays are not touched).
    const RuntimeWorkspace::Cut h = local_c ? RuntimeWorkspace::Cut{} : heap.cut(n, m);
    const auto by_n = [](auto* stack, auto* in_heap) { return local_n ? stack : in_heap; };
    const auto by_c = [](auto* stack, auto* in_heap) { return local_c ? stack : in_heap; };
    // vector k: stack row k, or the heap's k-th block of n + 1 (and the rows' vectors of m + 1)
    const auto vec = [&](int k) -> Scalar* {
      if constexpr (local_n) {
        return vectors[k];
      } else {
        return h.vectors + k * (n + 1);
      }
    };
    const auto row_vec = [&](int k) -> Scalar* {
      if constexpr (local_c) {
        return row_vectors[k];
      } else {
        return h.row_vectors + k * (m + 1);
      }
    };
    Workspace w{};
    w.constraints = {by_c(sides[0], h.lower),
                     by_c(sides[1], h.upper),
                     by_c(position, h.position),
                     by_c(penalty, h.penalty),
                     row_vec(2),
                     sp_index,
                     sp_value,
                     vec(Vec::dense_normal)};
    w.active_set = {by_n(q1, h.q1),
                    by_n(j1, h.j1),
                    by_n(r, h.r),
                    vec(Vec::rinv),
                    by_n(active, h.active),
                    by_n(side, h.side),
                    vec(Vec::b),
                    vec(Vec::u),
                    vec(Vec::d1),
                    vec(Vec::zw),
                    by_n(j1_row2, h.j1_row2),
                    by_c(j1_rowdot2, h.j1_rowdot2),
                    by_n(dense_row, h.dense_row)};
    w.iteration = {vec(Vec::x),  vec(Vec::q1_f),       vec(Vec::dual_step),
                   vec(Vec::mw), vec(Vec::z),          row_vec(0),
                   row_vec(1),   by_c(score, h.score), by_c(row_norm2, h.row_norm2)};
    return w;
  }
};

}  // namespace afmpc::qp::detail
