// The kernel of one block solve: the parts of dual_iteration.hpp composed on the workspace of
// one size. It is a template on the compile-time numbers of variables N and rows M (0: run-time),
// so the default MPC size gets fully unrolled loops behind the same interface. A build with
// AFMPC_QP_FIXED_SIZE_KERNELS=0 (the firmware's, for flash) has the run-time kernel alone.
#include "block_kernel.hpp"

#include "active_set.hpp"
#include "block_output.hpp"
#include "constraints.hpp"
#include "dual_iteration.hpp"
#include "factorization.hpp"
#include "workspace.hpp"

namespace afmpc::qp::detail {

namespace {

// Factorises H into task.factors; on failure, the status to end with (a NaN or infinite entry of
// the lower triangle always fails, as it reaches the pivot of its row: only then is H checked).
template <int N>
AFMPC_QP_ALWAYS_INLINE bool factorize_block(const KernelTask& task, Scalar pivot_tolerance,
                                            Status& failure) noexcept {
  const int n = size_of<N>(task.qp.n);
  if (factorize<N>(task.qp.h, n, pivot_tolerance, task.factors)) return true;
  const Scalar* h = task.qp.h;
  bool finite_h = true;
  for (int k = 0; k < n; ++k)
    for (int i = k; i < n; ++i) finite_h &= std::isfinite(h[i + k * n]);
  failure = finite_h ? Status::not_positive_definite : Status::invalid_problem;
  return false;
}

}  // namespace

// The kernel of one size: one function per size, not inlined into the dispatch, so each keeps
// its own frame and the page alignment of its KernelStorage.
template <int N, int M>
Status solve_block(KernelTask& task, KernelContext& ctx) noexcept {
  const ProblemView& qp = task.qp;
  const int n = size_of<N>(qp.n);
  const int m = size_of<M>(qp.m);
  const Settings& st = ctx.settings;
  if (task.clear_result) clear_result<N, M>(ctx.result, ctx.warm, n, m);
  KernelStorage<N, M> storage;
  const Workspace w = storage.bind(ctx.heap, n, m);
  Constraints<N, M> cons(w.constraints, n, m, qp.a);
  ActiveSet<N, M> as(w.active_set, cons, st.dependency_tolerance);
  const InverseFactors<N> factors{.j0 = task.factors.j0, .bound_norm2 = task.factors.bound_norm2, .n = n};
  BlockOutput<N, M> out{.res = ctx.result,
                        .warm = ctx.warm,
                        .gvar = task.variable,
                        .grow = task.row,
                        .total_n = task.total_n,
                        .feasibility_tolerance = st.feasibility_tolerance};
  DualIteration<N, M> dual(w.iteration, cons, factors, as, out, st, task.max_iterations);

  // 1. Sides, rows and the data checks.
  DataCheck check = cons.read_sides(qp);
  as.reset();
  for (int j = 0; j < m; ++j) w.iteration.row_norm2[j] = -1.0;
  cons.analyse_rows(task.rows, task.keep_row_structure ? &ctx.row_cache : nullptr, check);
  task.factor_ok = !task.refactor;  // this H is not factorised yet: Hessian::unchanged must not reuse
  if (check.nan_bound || check.non_finite) {
    for (int i = 0; i < n; ++i) w.iteration.x[i] = 0.0;
    return dual.finish(Status::invalid_problem);
  }
  // 2. The factorisation of H (reused when unchanged).
  if (task.refactor) {
    Status failure = Status::optimal;
    if (!factorize_block<N>(task, st.pivot_tolerance, failure)) {
      for (int i = 0; i < n; ++i) w.iteration.x[i] = 0.0;
      return dual.finish(failure);
    }
    task.factor_ok = true;
  }
  // 3. The start, 4. the dual iterations.
  dual.start(task, check, qp.f);
  if (check.contradictory) return dual.finish(Status::primal_infeasible);
  return dual.iterate();
}

#if AFMPC_QP_FIXED_SIZE_KERNELS
bool has_fixed_size_kernel(int n, int m) noexcept { return n == 9 || (n == 3 && m == 3); }

Status run_block_kernel(KernelTask& task, KernelContext& ctx) noexcept {
  if (task.qp.n == 9) return task.qp.m == 9 ? solve_block<9, 9>(task, ctx) : solve_block<9, 0>(task, ctx);
  if (task.qp.n == 3 && task.qp.m == 3) return solve_block<3, 3>(task, ctx);
  return solve_block<0, 0>(task, ctx);
}
#else
// The run-time kernel alone (AFMPC_QP_FIXED_SIZE_KERNELS=OFF, the firmware): one copy of the
// solver's code instead of four.
bool has_fixed_size_kernel(int, int) noexcept { return false; }

Status run_block_kernel(KernelTask& task, KernelContext& ctx) noexcept {
  return solve_block<0, 0>(task, ctx);
}
#endif

}  // namespace afmpc::qp::detail
