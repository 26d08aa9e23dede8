#include "afmpc/analysis/common_lyapunov.hpp"

#include <sdpa_call.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <streambuf>

#include "afmpc/analysis/lyapunov.hpp"

namespace afmpc {
namespace {

/// Symmetric basis E_k of n x n matrices: k -> (row, col) with row <= col, E_k = e_r e_c' + e_c e_r'
/// (or e_r e_r' on the diagonal); P = sum_k x_k E_k.
struct SymmetricBasis {
  explicit SymmetricBasis(int n) {
    for (int c = 0; c < n; ++c)
      for (int r = 0; r <= c; ++r) entries.emplace_back(r, c);
  }
  [[nodiscard]] Eigen::MatrixXd element(int k, int n) const {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, n);
    const auto [r, c] = entries[static_cast<std::size_t>(k)];
    e(r, c) = 1.0;
    e(c, r) = 1.0;
    return e;
  }
  std::vector<std::pair<int, int>> entries;
};

/// Writes the upper triangle of a dense symmetric matrix into SDPA's F_k of block l (1-based).
void input_block(SDPA& sdpa, int k, int block, const Eigen::MatrixXd& f) {
  for (int j = 0; j < f.cols(); ++j)
    for (int i = 0; i <= j; ++i)
      if (f(i, j) != 0.0) sdpa.inputElement(k, block, i + 1, j + 1, f(i, j));
}

/// SDPA reports oddities (e.g. "Strange behavior : primal < dual") on std::cout with its own
/// macros (sdpa_tool.h: rMessage, rError), and its API has no switch for them (setDisplay and
/// setResultFile cover only its FILE* output), so they cannot be silenced at SDPA's level. The
/// library prints nothing, so std::cout's buffer is swapped for a null one while SDPA runs.
/// The swap is process-wide, and SDPA itself is not re-entrant (concurrent solves corrupt each
/// other and can end the process through rError, which calls exit(0)): every SDPA section holds
/// sdpa_mutex(), so concurrent solves (the Python module's certify with the GIL released,
/// several threads certifying) run one at a time and never interleave their swaps. A thread of
/// the caller's writing to std::cout during a solve still loses that output: the library itself
/// never does.
std::mutex& sdpa_mutex() {
  static std::mutex m;
  return m;
}

class SilenceStdout {
 public:
  SilenceStdout() : lock_(sdpa_mutex()), saved_(std::cout.rdbuf(&null_)) {}
  ~SilenceStdout() { std::cout.rdbuf(saved_); }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

 private:
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
  } null_;
  std::lock_guard<std::mutex> lock_;  // before saved_: taken before the swap, released after the restore
  std::streambuf* saved_;
};

}  // namespace

const char* to_string(CommonLyapunovResult::Status status) {
  switch (status) {
    case CommonLyapunovResult::Status::feasible:
      return "feasible";
    case CommonLyapunovResult::Status::infeasible:
      return "infeasible";
    case CommonLyapunovResult::Status::solver_failed:
      return "solver_failed";
  }
  return "unknown";
}

CommonLyapunovResult common_lyapunov(const std::vector<Eigen::MatrixXd>& vertices,
                                     const CommonLyapunovOptions& options) {
  if (vertices.empty()) throw std::invalid_argument("common_lyapunov: no vertex matrices");
  const Eigen::Index n = vertices.front().rows();
  for (const Eigen::MatrixXd& m : vertices) {
    if (m.rows() != n || m.cols() != n || n == 0)
      throw std::invalid_argument("common_lyapunov: vertices must be square matrices of one size");
    if (!m.allFinite()) throw std::invalid_argument("common_lyapunov: vertex has non-finite entries");
  }
  const int ni = static_cast<int>(n);
  const SymmetricBasis basis(ni);
  const int n_p = static_cast<int>(basis.entries.size());
  const int m_dim = n_p + 1;  // x = (entries of P, t)
  const int n_vertices = static_cast<int>(vertices.size());
  const int n_blocks = n_vertices + 2;

  // SDPA primal form: minimise c'x s.t. X = sum_k F_k x_k - F_0 >= 0 (block diagonal).
  const SilenceStdout silence;
  SDPA sdpa;
  sdpa.setDisplay(nullptr);
  sdpa.setResultFile(nullptr);
  sdpa.setParameterType(SDPA::PARAMETER_DEFAULT);
  sdpa.setParameterMaxIteration(options.max_iterations);
  sdpa.setNumThreads(1);
  sdpa.inputConstraintNumber(m_dim);
  sdpa.inputBlockNumber(n_blocks);
  for (int l = 1; l <= n_blocks; ++l) {
    sdpa.inputBlockSize(l, ni);
    sdpa.inputBlockType(l, SDPA::SDP);
  }
  sdpa.initializeUpperTriangleSpace();
  sdpa.inputCVec(m_dim, -1.0);  // maximise t
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  for (int k = 0; k < n_p; ++k) {
    const Eigen::MatrixXd e = basis.element(k, ni);
    for (int j = 0; j < n_vertices; ++j) {
      const Eigen::MatrixXd& m = vertices[static_cast<std::size_t>(j)];
      input_block(sdpa, k + 1, j + 1, e - m.transpose() * e * m);  // P - M'PM - tI
    }
    input_block(sdpa, k + 1, n_vertices + 1, e);   // P - tI
    input_block(sdpa, k + 1, n_vertices + 2, -e);  // I - P
  }
  for (int j = 1; j <= n_vertices + 1; ++j) input_block(sdpa, m_dim, j, -identity);
  input_block(sdpa, 0, n_vertices + 2, -identity);
  sdpa.initializeUpperTriangle();
  sdpa.initializeSolve();
  sdpa.solve();

  CommonLyapunovResult result;
  result.iterations = sdpa.getIteration();
  char phase[64] = {};
  sdpa.getPhaseString(phase);
  result.solver_phase = phase;
  result.solver_phase.erase(result.solver_phase.find_last_not_of(' ') + 1);  // SDPA pads it
  const double* x = sdpa.getResultXVec();
  result.p = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n_p; ++k) {
    const auto [r, c] = basis.entries[static_cast<std::size_t>(k)];
    result.p(r, c) = x[k];
    result.p(c, r) = x[k];
  }
  result.margin = x[n_p];
  const SDPA::PhaseType phase_value = sdpa.getPhaseValue();
  sdpa.terminate();

  if (result.p.allFinite()) {
    result.min_p_eigenvalue = min_symmetric_eigenvalue(result.p);
    result.max_decrease_eigenvalue = -std::numeric_limits<double>::infinity();
    for (const Eigen::MatrixXd& m : vertices)
      result.max_decrease_eigenvalue = std::max(
          result.max_decrease_eigenvalue, max_symmetric_eigenvalue(m.transpose() * result.p * m - result.p));
  } else {
    result.min_p_eigenvalue = std::numeric_limits<double>::quiet_NaN();
    result.max_decrease_eigenvalue = std::numeric_limits<double>::quiet_NaN();
  }
  const bool optimum = phase_value == SDPA::pdOPT || phase_value == SDPA::pdFEAS;
  if (!optimum || !std::isfinite(result.margin)) {
    result.status = CommonLyapunovResult::Status::solver_failed;
  } else if (result.margin > options.margin_tolerance && result.max_decrease_eigenvalue < 0.0 &&
             result.min_p_eigenvalue > 0.0) {
    result.status = CommonLyapunovResult::Status::feasible;
  } else {
    result.status = CommonLyapunovResult::Status::infeasible;
  }
  return result;
}

std::vector<Eigen::MatrixXd> pairwise_vertices(const std::vector<std::vector<Eigen::MatrixXd>>& g) {
  const std::size_t r = g.size();
  for (const auto& row : g)
    if (row.size() != r) throw std::invalid_argument("pairwise_vertices: g must be r x r");
  std::vector<Eigen::MatrixXd> out;
  for (std::size_t i = 0; i < r; ++i) out.push_back(g[i][i]);
  for (std::size_t i = 0; i < r; ++i)
    for (std::size_t j = i + 1; j < r; ++j) out.push_back(0.5 * (g[i][j] + g[j][i]));
  return out;
}

}  // namespace afmpc
