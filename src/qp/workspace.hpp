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

#include "afmpc/qp/types.hpp"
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

// The arrays one block solve works on (names as in the parts that use them).
struct Workspace {
  Scalar* q1;  // Q1 (w = L'x space), n x n
  Scalar* j1;  // J1 = L^-T Q1 (x space), n x n
  Scalar* r;   // R, n x n
  Scalar *d1, *z, *dual_step, *u, *dense_normal, *x, *q1_f, *rinv, *mw, *zw, *b;  // n + 1 each
  Scalar *ax, *abs_ax, *norm1;                                                    // m + 1 each
  Scalar *lower, *upper;                                                          // n + m each
  int* active;
  std::int8_t* side;
  int* position;       // n + m
  int (*sp_index)[2];  // m: a row's first two non-zeros, as (index, value) pairs
  Scalar (*sp_value)[2];
  Scalar *score, *penalty;         // n + m each
  Scalar *row_norm2, *j1_rowdot2;  // m each
  Scalar *j1_row2, *dense_row;     // n each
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
    Workspace w{};
    w.q1 = local_n ? q1 : heap.q1.data();
    w.j1 = local_n ? j1 : heap.j1.data();
    w.r = local_n ? r : heap.r.data();
    w.d1 = local_n ? vectors[0] : heap.d1.data();
    w.z = local_n ? vectors[1] : heap.z.data();
    w.dual_step = local_n ? vectors[2] : heap.dual_step.data();
    w.u = local_n ? vectors[3] : heap.u.data();
    w.dense_normal = local_n ? vectors[4] : heap.dense_normal.data();
    w.x = local_n ? vectors[5] : heap.x.data();
    w.q1_f = local_n ? vectors[6] : heap.q1_f.data();
    w.b = local_n ? vectors[7] : heap.b.data();
    w.rinv = local_n ? vectors[8] : heap.rinv.data();
    w.mw = local_n ? vectors[9] : heap.mw.data();
    w.zw = local_n ? vectors[10] : heap.zw.data();
    w.ax = local_c ? row_vectors[0] : heap.ax.data();
    w.abs_ax = local_c ? row_vectors[1] : heap.abs_ax.data();
    w.norm1 = local_c ? row_vectors[2] : heap.norm1.data();
    w.lower = local_c ? sides[0] : heap.lower.data();
    w.upper = local_c ? sides[1] : heap.upper.data();
    w.active = local_n ? active : heap.active.data();
    w.side = local_n ? side : heap.side.data();
    w.position = local_c ? position : heap.position.data();
    w.sp_index = sp_index;
    w.sp_value = sp_value;
    w.score = local_c ? score : heap.score.data();
    w.penalty = local_c ? penalty : heap.penalty.data();
    w.row_norm2 = local_c ? row_norm2 : heap.row_norm2.data();
    w.j1_rowdot2 = local_c ? j1_rowdot2 : heap.j1_rowdot2.data();
    w.j1_row2 = local_n ? j1_row2 : heap.j1_row2.data();
    w.dense_row = local_n ? dense_row : heap.dense_row.data();
    return w;
  }
};

}  // namespace afmpc::qp::detail
