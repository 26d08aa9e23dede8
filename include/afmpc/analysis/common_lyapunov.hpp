#pragma once
/// Common quadratic Lyapunov functions for sets of discrete closed loops, by LMIs (SDPA).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace afmpc {

struct CommonLyapunovOptions {
  /// The LMI margin t* must exceed this to count as feasible (P is normalised to P <= I).
  double margin_tolerance = 1e-9;
  int max_iterations = 200;  ///< SDPA's iteration cap
};

struct CommonLyapunovResult {
  enum class Status {
    feasible,       ///< t* > tolerance and the a-posteriori check below holds
    infeasible,     ///< t* <= tolerance: no common quadratic Lyapunov function (to tolerance)
    solver_failed,  ///< SDPA did not reach a primal-dual optimum
  };
  Status status = Status::solver_failed;
  Eigen::MatrixXd p;    ///< the solver's P (n x n, symmetric), even when not feasible
  double margin = 0.0;  ///< t* of the LMI problem below
  /// A-posteriori check with P, in double precision, independent of the solver:
  /// max_j lambda_max(M_j' P M_j - P) (< 0 required) and lambda_min(P) (> 0 required).
  double max_decrease_eigenvalue = 0.0;
  double min_p_eigenvalue = 0.0;
  int iterations = 0;
  std::string solver_phase;  ///< SDPA's phase string, e.g. "pdOPT"
  [[nodiscard]] bool feasible() const noexcept { return status == Status::feasible; }
};

const char* to_string(CommonLyapunovResult::Status status);

/// Searches a P common to every vertex M_j (each n x n) of
///   x_{k+1} = M_{sigma(k)} x_k  under arbitrary switching sigma,
/// so that V = x'Px decreases along every vertex, by the semidefinite program
///   maximise t  over P = P' (n x n), t
///   s.t.  P - M_j' P M_j >= t I  (every j),   P >= t I,   P <= I.
/// The problem is always feasible (P = 0, t = 0) and bounded (t <= 1); a common quadratic
/// Lyapunov function exists iff t* > 0. Status::feasible also requires the independent check
/// max_j lambda_max(M_j'PM_j - P) < 0 and lambda_min(P) > 0 (so a feasible answer is a proof to
/// rounding, not the solver's word). Solved with SDPA (Yamashita, Fujisawa, Kojima 2003,
/// doi:10.1080/1055678031000118482), all blocks dense SDP blocks, display off. Safe to call from
/// several threads: the SDPA solves of a process run one at a time (src/analysis/common_lyapunov.cpp).
/// Throws std::invalid_argument for an empty set, non-square, mismatched or non-finite vertices.
CommonLyapunovResult common_lyapunov(const std::vector<Eigen::MatrixXd>& vertices,
                                     const CommonLyapunovOptions& options = {});

/// The vertex set of the relaxed T-S condition for a parallel-distributed-compensation loop
/// x+ = sum_i sum_j mu_i mu_j G_ij x, G_ij = A_i + B_i K_j (Tanaka, Ikeda, Wang 1998, "Fuzzy
/// regulators and fuzzy observers: relaxed stability conditions and LMI-based designs",
/// IEEE TFS 6(2):250-265, doi:10.1109/91.669023, Theorem 2 with s = all rules):
///   {G_ii} and {(G_ij + G_ji)/2 : i < j};
/// a common P for these (through common_lyapunov) makes V = x'Px decrease for every membership
/// history. g[i][j] must be square matrices of one size, g square (r x r).
std::vector<Eigen::MatrixXd> pairwise_vertices(const std::vector<std::vector<Eigen::MatrixXd>>& g);

}  // namespace afmpc
