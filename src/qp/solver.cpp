// qp::Solver: the checks of a solve, the warm-start memory, the choice between the whole QP and
// its independent blocks, and the composition of the parts (src/qp/solve_types.hpp lists them).
// Method: include/afmpc/qp/solver.hpp and docs/qp-solver.md.
#include "afmpc/qp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "block_kernel.hpp"
#include "solver_state.hpp"

namespace afmpc::qp {

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::optimal:
      return "optimal";
    case Status::iteration_limit:
      return "iteration_limit";
    case Status::primal_infeasible:
      return "primal_infeasible";
    case Status::not_positive_definite:
      return "not_positive_definite";
    case Status::invalid_problem:
      return "invalid_problem";
  }
  return "unknown";
}

detail::WarmStartJudgement Solver::State::judge_warm_start(const Problem& problem) noexcept {
  Real* x0 = start_point.data();
#if AFMPC_QP_BLOCK_SPLIT
  if (factors.blocks > 1) {
    split.unconstrained_minimiser(factors, problem.gradient.data(), x0);
    return detail::judge_warm_set(problem, warm, x0);
  }
#endif
  detail::unconstrained_minimiser(factors.view(), problem.num_variables(), problem.gradient.data(), x0);
  return detail::judge_warm_set(problem, warm, x0);
}

Solver::State::State(int max_n, int max_m) {
  const auto n = static_cast<std::size_t>(max_n);
  row_cache.size(max_n, max_m);
  factors.j0.assign(n * n, 0.0);
  factors.bound_norm2.assign(n, 0.0);
  heap.size(max_n, max_m);
  warm.size(max_n, max_m);
#if AFMPC_QP_BLOCK_SPLIT
  split.size(max_n, max_m);
#endif
  identity.resize(std::max(n, static_cast<std::size_t>(max_m)) + 1);
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<int>(i);
  start_point.assign(n, 0.0);
}

namespace {

void check_tolerance(Real v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    AFMPC_RAISE(std::invalid_argument(std::string("qp::Settings::") + name + " must be finite and > 0"));
  }
}

int iteration_cap(const Settings& settings, int n, int m) noexcept {
  return settings.max_iterations > 0 ? settings.max_iterations : 5 * (n + m) + 10;
}

// Records the status and the warm-start memory. An iterate that overflowed (finite data, e.g.
// f = 1e201 against H = 1e-112: the unconstrained minimiser the dual method starts from is
// infinite, and no bound can be added from there) is no answer: invalid_problem with an empty
// result, never `optimal` with an infinite x. x_i - x_i is 0 for a finite entry and NaN
// otherwise (a packed sum without -ffast-math).
Status end_solve(Status status, int n, int m, Result& result, detail::WarmStartMemory& warm) noexcept {
  if (status == Status::optimal || status == Status::iteration_limit) {
    const Real* x = result.x.data();
    Real probe = 0.0;
    for (int i = 0; i < n; ++i) probe += x[i] - x[i];
    if (probe != 0.0) {
      detail::clear_result<0, 0>(result, warm, n, m);
      result.primal_feasible = false;
      status = Status::invalid_problem;
    }
  }
  result.status = status;
  const bool keep = status == Status::optimal || status == Status::iteration_limit;
  warm.final_size = keep ? warm.fill : -1;
  warm.final_n = n;
  warm.final_m = m;
  return status;
}

}  // namespace

Solver::Solver(int max_variables, int max_constraints, Settings settings)
    : max_n_(max_variables), max_m_(max_constraints), settings_(settings) {
  if (max_variables < 1 || max_variables > kMaxVariables) {
    AFMPC_RAISE(std::invalid_argument("qp::Solver: max_variables = " + std::to_string(max_variables) +
                                      " must be in [1, " + std::to_string(kMaxVariables) + "]"));
  }
  if (max_constraints < 0 || max_constraints > kMaxConstraints) {
    AFMPC_RAISE(std::invalid_argument("qp::Solver: max_constraints = " + std::to_string(max_constraints) +
                                      " must be in [0, " + std::to_string(kMaxConstraints) + "]"));
  }
  if (settings.decompose && !kHasBlockSplit) {
    AFMPC_RAISE(std::invalid_argument(
        "qp::Settings::decompose: this build has no block split (AFMPC_QP_BLOCK_SPLIT=OFF)"));
  }
  if (settings.max_iterations < 0) {
    AFMPC_RAISE(std::invalid_argument("qp::Settings::max_iterations must be >= 0"));
  }
  check_tolerance(settings.feasibility_tolerance, "feasibility_tolerance");
  check_tolerance(settings.activation_tolerance, "activation_tolerance");
  check_tolerance(settings.dependency_tolerance, "dependency_tolerance");
  check_tolerance(settings.pivot_tolerance, "pivot_tolerance");
  state_ = std::make_unique<State>(max_n_, max_m_);
  result_.x.setZero(max_n_);
  result_.multipliers_variable.setZero(max_n_);
  result_.multipliers_constraint.setZero(max_m_);
}

Solver::~Solver() = default;
Solver::Solver(Solver&& other) noexcept = default;
Solver& Solver::operator=(Solver&& other) noexcept = default;
Solver::Solver(const Solver& other)
    : max_n_(other.max_n_),
      max_m_(other.max_m_),
      settings_(other.settings_),
      result_(other.result_),
      state_(std::make_unique<State>(*other.state_)) {}
Solver& Solver::operator=(const Solver& other) {
  if (this != &other) *this = Solver(other);
  return *this;
}

void Solver::reset_warm_start() noexcept { state_->warm.final_size = -1; }

Status Solver::solve(const Problem& problem, Start start, Hessian hessian) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  const bool sizes_ok = n >= 1 && n <= max_n_ && m >= 0 && m <= max_m_ && problem.hessian.rows() == n &&
                        problem.hessian.cols() == n && problem.constraint_matrix.rows() == m &&
                        (m == 0 || problem.constraint_matrix.cols() == n) &&
                        problem.constraint_upper.size() == m && problem.variable_lower.size() == n &&
                        problem.variable_upper.size() == n;
  State& s = *state_;
  if (!sizes_ok) {
    result_.status = Status::invalid_problem;
    result_.iterations = 0;
    result_.warm_start_constraints = 0;
    result_.primal_feasible = false;
    result_.active_set_size = 0;
    result_.blocks = 1;
    result_.warm_start = WarmStartOutcome::cold;
    result_.warm_start_met = 0;
    s.warm.final_size = -1;
    return Status::invalid_problem;
  }
  detail::WarmStartMemory& warm = s.warm;
  const bool previous_fits = warm.final_size >= 0 && warm.final_n == n && warm.final_m == m;
  const bool warm_asked = start == Start::warm && previous_fits && warm.final_size > 0;
  const bool factorise = hessian == Hessian::changed || s.factors.n != n;
  // A warm start that reuses the factors is taken only if S settled (S against S', still in
  // start_*, read before the copy overwrites S'): such a solve is never split, so a poor start
  // costs it more than a cold solve. With H refactorised a warm solve is split as a cold one is.
  const bool settled = !warm_asked || factorise || detail::active_set_settled(warm);
  // The previous final active set, copied: the kernels write the new one as they go.
  warm.copied_size = previous_fits ? warm.final_size : -1;
  if (previous_fits) {
    std::copy_n(warm.final_constraint.begin(), warm.final_size, warm.start_constraint.begin());
    std::copy_n(warm.final_side.begin(), warm.final_size, warm.start_side.begin());
  }
  warm.start_size = warm_asked && settled ? warm.final_size : 0;
  result_.warm_start = !warm_asked ? WarmStartOutcome::cold
                       : settled   ? WarmStartOutcome::kept
                                   : WarmStartOutcome::unsettled;
  result_.warm_start_met = 0;
  if (warm.start_size > 0 && !factorise) {
    const detail::WarmStartJudgement judgement = s.judge_warm_start(problem);
    result_.warm_start = judgement.verdict == detail::WarmStartVerdict::keep ? WarmStartOutcome::kept
                         : judgement.verdict == detail::WarmStartVerdict::nothing_to_add
                             ? WarmStartOutcome::unconstrained
                             : WarmStartOutcome::poor_start;
    result_.warm_start_met = judgement.met;
  }
  // Split only when H is factorised anyway, or when a declined warm start makes this a cold
  // solve: that is where the split pays (three 3 x 3 factorisations instead of one 9 x 9, and
  // active-set steps of length 3). A warm solve that reuses the factorisation has little
  // active-set work left, and the fixed cost of each block's solve would outweigh it.
#if AFMPC_QP_BLOCK_SPLIT
  if (settings_.decompose && (factorise || declined_warm_start(result_.warm_start))) {
    const int blocks = s.split.find_blocks(problem);
    if (blocks > 1 && s.split.split_pays(n, m, blocks)) {
      detail::KernelContext ctx{settings_, result_, warm, s.row_cache, s.heap};
      Status status = s.split.solve(problem, blocks, iteration_cap(settings_, n, m), ctx, s.factors);
      status = end_solve(status, n, m, result_, warm);
      // Faults (a bad entry, an H that is not positive definite) are reported by the whole
      // problem's solve, so they read the same with and without the decomposition.
      if (status != Status::invalid_problem && status != Status::not_positive_definite) return status;
    }
  }
#endif
  return solve_whole(problem, hessian);
}

Status Solver::solve_whole(const Problem& problem, Hessian hessian) noexcept {
  State& s = *state_;
  detail::KernelContext ctx{settings_, result_, s.warm, s.row_cache, s.heap};
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  detail::KernelTask task;
  task.clear_result = true;
  task.qp = detail::ProblemView{n,
                                m,
                                problem.hessian.data(),
                                problem.gradient.data(),
                                problem.constraint_matrix.data(),
                                problem.variable_lower.data(),
                                problem.variable_upper.data(),
                                problem.constraint_lower.data(),
                                problem.constraint_upper.data()};
  task.variable = s.identity.data();
  task.row = s.identity.data();
  task.total_n = n;
  task.factors = s.factors.view();
  task.refactor = hessian == Hessian::changed || s.factors.n != n;
#if AFMPC_QP_BLOCK_SPLIT
  if (!task.refactor && s.factors.blocks > 1)
    s.split.assemble_factors(s.factors, n);  // the blocks' factors, kept
#endif
  task.warm_constraint = s.warm.start_constraint.data();
  task.warm_side = s.warm.start_side.data();
  task.warm_size = s.warm.start_size;
  task.max_iterations = iteration_cap(settings_, n, m);
  task.keep_row_structure = true;
  const Status status = detail::run_block_kernel(task, ctx);
  if (task.refactor) {
    s.factors.n = task.factor_ok ? n : -1;
    s.factors.blocks = 1;
  }
  return end_solve(status, n, m, result_, s.warm);
}

}  // namespace afmpc::qp
