#pragma once
// The parts a qp::Solver composes, and the memory they keep between solves.
#include <vector>

#include "afmpc/qp/solver.hpp"
#include "block_split.hpp"
#include "solve_types.hpp"
#include "warm_start_check.hpp"
#include "workspace.hpp"

namespace afmpc::qp {

struct Solver::State {
  detail::RowAnalysisCache row_cache;  // the analysis of the last finite A
  detail::FactorStore factors;         // the factorisation kept for Hessian::unchanged
  detail::RuntimeWorkspace heap;       // the run-time-size kernel's arrays
  detail::WarmStartMemory warm;        // the last final active set
#if AFMPC_QP_BLOCK_SPLIT
  detail::BlockSplit split;  // the independent-block split and its kept layout
#endif
  std::vector<int> identity;      // 0, 1, 2, ...: the index maps of an unsplit solve
  std::vector<Real> start_point;  // x0 = -H^-1 f of the poor-start test

  // Sized for max_n variables and max_m rows (in the order of the solver's first layout of its
  // heap arrays).
  State(int max_n, int max_m);

  // The poor-start test of a warm start from warm.start_* on the kept factors
  // (warm_start_check.hpp).
  detail::WarmStartJudgement judge_warm_start(const Problem& problem) noexcept;
};

}  // namespace afmpc::qp
