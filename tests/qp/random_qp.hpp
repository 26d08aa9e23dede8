#pragma once
/// Seeded random strictly convex QPs with a known optimum, built around a chosen x*:
/// constraint types are drawn per bound/row (inactive, active lower/upper, equality, infinite),
/// multipliers of the right sign are drawn for the active ones, and f is set so that
/// H x* + f + lambda_box + A' lambda_A = 0. The QP is then feasible with unique optimum x*.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "afmpc/qp/problem.hpp"

namespace afmpc::test {

/// Uniform doubles from mt19937_64 with our own (platform-independent) mapping.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// U[0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Integer in [a, b].
  int integer(int a, int b) {
    return a + static_cast<int>(engine_() % static_cast<std::uint64_t>(b - a + 1));
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

/// Per-trial seed from a base seed and the trial index (splitmix64 of their combination).
inline std::uint64_t trial_seed(std::uint64_t base, std::uint64_t trial) {
  std::uint64_t z = base + 0x9E3779B97F4A7C15ull * (trial + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct RandomQp {
  qp::Problem problem;
  Eigen::VectorXd solution;  ///< x*
};

struct RandomQpOptions {
  double p_active = 0.3;           ///< probability a bound/row is active at x*
  double p_equality = 0.08;        ///< probability a bound/row is an equality
  double p_infinite = 0.2;         ///< probability an inactive side is infinite
  double p_zero_multiplier = 0.1;  ///< active with zero multiplier (degenerate)
  bool cap_active = true;          ///< at most n active constraints (else over-determined sets)
  double hessian_shift = 0.1;      ///< H = M M' / n + shift I
};

inline Eigen::MatrixXd random_spd(Rng& rng, int n, double shift) {
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = rng.uniform(-1.0, 1.0);
  Eigen::MatrixXd H = M * M.transpose() / n;
  H.diagonal().array() += shift;
  return H;
}

inline RandomQp random_qp(Rng& rng, int n, int m, const RandomQpOptions& o = {}) {
  RandomQp out;
  qp::Problem& p = out.problem;
  p = qp::Problem::sized(n, m);
  p.hessian = random_spd(rng, n, o.hessian_shift);
  Eigen::VectorXd xs(n);
  for (int i = 0; i < n; ++i) xs[i] = rng.uniform(-1.0, 1.0);
  Eigen::VectorXd lam_b = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd lam_a = Eigen::VectorXd::Zero(m);
  int active = 0;
  // kind: 0 inactive, 1 active lower, 2 active upper, 3 equality
  const auto draw_kind = [&]() {
    if (o.cap_active && active >= n) return 0;
    const double r = rng.uniform();
    if (r < o.p_equality) return 3;
    if (r < o.p_equality + o.p_active) return rng.chance(0.5) ? 1 : 2;
    return 0;
  };
  const auto multiplier = [&]() { return rng.chance(o.p_zero_multiplier) ? 0.0 : rng.uniform(0.1, 2.0); };
  const auto fill = [&](double v, int kind, double& lower, double& upper, double& lambda) {
    const double gap_l = rng.uniform(0.05, 1.0);
    const double gap_u = rng.uniform(0.05, 1.0);
    lower = rng.chance(o.p_infinite) ? -qp::kInfinity : v - gap_l;
    upper = rng.chance(o.p_infinite) ? qp::kInfinity : v + gap_u;
    if (kind == 1) {
      lower = v;
      lambda = -multiplier();
    } else if (kind == 2) {
      upper = v;
      lambda = multiplier();
    } else if (kind == 3) {
      lower = upper = v;
      lambda = rng.uniform(-2.0, 2.0);
    }
    if (kind != 0) ++active;
  };
  for (int i = 0; i < n; ++i) fill(xs[i], draw_kind(), p.variable_lower[i], p.variable_upper[i], lam_b[i]);
  for (int j = 0; j < m; ++j) {
    for (int k = 0; k < n; ++k) p.constraint_matrix(j, k) = rng.uniform(-1.0, 1.0);
    const double v = p.constraint_matrix.row(j).dot(xs);
    fill(v, draw_kind(), p.constraint_lower[j], p.constraint_upper[j], lam_a[j]);
  }
  p.gradient = -(p.hessian * xs + lam_b + p.constraint_matrix.transpose() * lam_a);
  out.solution = xs;
  return out;
}

/// An MPC-shaped QP: n = 3 Nc variables with box bounds and m = n two-sided rate-like rows
/// (u_k - u_{k-1} per axis; the first block row is relative to a previous input).
inline qp::Problem mpc_shaped_qp(Rng& rng, int nc) {
  const int n = 3 * nc;
  qp::Problem p = qp::Problem::sized(n, n);
  p.hessian = random_spd(rng, n, 0.05) * 1000.0;
  for (int i = 0; i < n; ++i) p.gradient[i] = rng.uniform(-2000.0, 2000.0);
  for (int i = 0; i < n; ++i) {
    const double umax = i % 3 == 2 ? 0.07 : 0.42;
    p.variable_lower[i] = -umax;
    p.variable_upper[i] = umax;
    p.constraint_matrix(i, i) = 1.0;
    if (i >= 3) p.constraint_matrix(i, i - 3) = -1.0;
    const double du = i % 3 == 2 ? 0.05 : 0.3;
    const double prev = i < 3 ? rng.uniform(-umax, umax) : 0.0;
    p.constraint_lower[i] = prev - du;
    p.constraint_upper[i] = prev + du;
  }
  return p;
}

}  // namespace afmpc::test
