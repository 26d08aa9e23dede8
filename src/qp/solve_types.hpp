#pragma once
// The types the parts of the QP solver share: the view of one QP, one kernel call (a block of
// the problem, or all of it), and the memory a kernel call reads and writes besides its task.
//
// Parts and their order of dependence (each includes only those before it, and this header):
//   lanes <- dense_kernels <- factorization <- constraints <- active_set <- block_output
//   <- dual_iteration <- block_kernel (with workspace) <- block_split <- Solver (solver.cpp)
// None includes include/afmpc/qp/solver.hpp: the public types they use are in types.hpp.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "afmpc/qp/types.hpp"
#include "scalar.hpp"

namespace afmpc::qp::detail {

// A QP as column-major arrays: the problem's own data, or a copy of one block's.
struct ProblemView {
  int n = 0;
  int m = 0;
  const Scalar* h = nullptr;
  const Scalar* f = nullptr;
  const Scalar* a = nullptr;
  const Scalar* lb = nullptr;
  const Scalar* ub = nullptr;
  const Scalar* la = nullptr;
  const Scalar* ua = nullptr;
};

// Where the factors of one H live: J0 = L^-T (upper, column-major with leading dimension n, the
// zeros below the diagonal stored; L^-1 is its transpose, read from it) and ||L^-1 e_i||^2 =
// (H^-1)_ii. L itself lives only in factorize().
struct FactorView {
  Scalar* j0 = nullptr;
  Scalar* bound_norm2 = nullptr;
};

// The analysis of a QP's rows: per row j its first two non-zeros as (column, value) pairs
// (index[2j], index[2j + 1], value[...]), padded with (0, 0.0), ||a_j||_1, and the largest
// non-zero count of a row.
struct RowAnalysis {
  const int* index = nullptr;
  const Scalar* value = nullptr;
  const Scalar* norm1 = nullptr;
  int max_nnz = 0;
};

// The analysis of the last finite A of the whole problem, kept while A is bitwise the same (a
// memcmp of A instead of a pass with a branch per entry: the MPC's rate rows never change).
struct RowAnalysisCache {
  std::vector<Scalar> a;  // copy of A, column-major, rows x cols
  std::vector<int> index;
  std::vector<Scalar> value;
  std::vector<Scalar> norm1;
  int rows = -1;  // -1: nothing kept
  int cols = -1;
  int max_nnz = 0;
  void size(int max_n, int max_m);
};

// One kernel call: a block's QP, where its answers go in the whole problem's result, where its
// factorisation is kept, its warm-start set and its share of the iteration budget.
struct KernelTask {
  ProblemView qp;
  const int* variable = nullptr;  // index in the whole problem of local variable i
  const int* row = nullptr;       // index in the whole problem of local row j
  int total_n = 0;                // n of the whole problem (active-set index of row j: total_n + row[j])
  FactorView factors;
  bool refactor = true;                  // factorise H (else `factors` holds this H's factors)
  bool factor_ok = false;                // out: `factors` holds this H's factors
  const int* warm_constraint = nullptr;  // warm-start set in local indices, in order
  const std::int8_t* warm_side = nullptr;
  int warm_size = 0;
  int max_iterations = 0;             // iterations this block may take
  bool keep_row_structure = false;    // use (and update) the RowAnalysisCache
  bool clear_result = false;          // start from an empty result (the whole problem's only block)
  const RowAnalysis* rows = nullptr;  // the rows' analysis, when done already (a block's rows)
};

// The last final active set S (indices of the whole problem, for the next warm start), and the
// copy a solve reads it from while the kernels write the new one. That copy is also the set S'
// before S at the next solve (copied_size entries), which tells whether the sets settle.
struct WarmStartMemory {
  std::vector<int> final_constraint;
  std::vector<std::int8_t> final_side;  // +1: lower side (n = +a), -1: upper side (n = -a)
  int final_size = -1;                  // -1: nothing kept
  int final_n = -1;
  int final_m = -1;
  int fill = 0;  // entries the kernels of the running solve have written
  std::vector<int> start_constraint;
  std::vector<std::int8_t> start_side;
  int start_size = 0;    // entries of the copy the running solve starts from (0: cold)
  int copied_size = -1;  // entries of S copied into start_* by the running (or last) solve; -1: none
  // Per constraint index, the stamp of the last settle test that found it in S' (with its side in
  // the lowest bit): the test marks S' and counts S's entries carrying this test's marks.
  std::vector<std::uint64_t> mark;
  std::uint64_t stamp = 0;
  void size(int max_n, int max_m);
};

struct RuntimeWorkspace;  // workspace.hpp

// What a kernel call reads and writes besides its task.
struct KernelContext {
  const Settings& settings;
  Result& result;
  WarmStartMemory& warm;
  RowAnalysisCache& row_cache;
  RuntimeWorkspace& heap;
};

// Empty result for n variables and m rows (compile-time sizes where known: fixed-length stores).
template <int N, int M>
void clear_result(Result& res, WarmStartMemory& warm, int n_rt, int m_rt) noexcept {
  const int n = size_of<N>(n_rt);
  const int m = size_of<M>(m_rt);
  res.iterations = 0;
  res.warm_start_constraints = 0;
  res.blocks = 1;
  res.x.setZero(n);
  res.multipliers_variable.setZero(n);
  res.multipliers_constraint.setZero(m);
  std::fill_n(res.activity_variable.begin(), n, Activity::inactive);
  std::fill_n(res.activity_constraint.begin(), m, Activity::inactive);
  res.active_set_size = 0;
  res.max_violation = 0.0;
  res.primal_feasible = true;
  warm.fill = 0;
}

}  // namespace afmpc::qp::detail
