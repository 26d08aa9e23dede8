// Paper §4 for one frozen closed loop z+ = M z + E e: P, gamma and the ultimate bound
// (docs/stability.md "The bound"), for the 6-state loop and the augmented loops of a move weight.
#include <fmt/format.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/analysis/lyapunov.hpp"

namespace afmpc {
namespace {

constexpr double kResidualLimit = 1e-10;

double norm2(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  return svd.singularValues()(0);
}

std::string fmt_g(double v) { return fmt::format("{:.4g}", v); }

/// The vertex of M, E and the literal E. Templated on the matrix types so that the 6-state loop
/// keeps its fixed-size products (the same rounding as before the augmented loops existed).
template <class Loop, class Error, class Literal>
VertexCertificate evaluate(const Loop& m, const Error& e, const Literal& e_literal,
                           const CertificateOptions& o, std::optional<double> observer_rho) {
  o.validate();
  const Eigen::Index n = m.rows();
  VertexCertificate v;
  v.closed_loop = m;
  v.spectral_radius = spectral_radius(v.closed_loop);
  const Eigen::MatrixXd q = o.q_weight * Eigen::MatrixXd::Identity(n, n);
  if (!(v.spectral_radius < 1.0)) return v;
  Loop p;
  try {
    p = solve_discrete_lyapunov(v.closed_loop, q);
  } catch (const std::invalid_argument&) {
    return v;
  }
  v.p = p;
  v.lyapunov_residual = discrete_lyapunov_residual(v.closed_loop, v.p, q);
  v.p_min_eigenvalue = min_symmetric_eigenvalue(v.p);
  v.p_max_eigenvalue = max_symmetric_eigenvalue(v.p);
  v.lyapunov_solved = v.p_min_eigenvalue > 0.0 && v.lyapunov_residual < kResidualLimit;
  if (!v.lyapunov_solved) return v;
  v.eta = 2.0 / o.q_weight;
  const double c_x = o.q_weight - 1.0 / v.eta;  // lambda_min(Q) - 1/eta > 0
  v.cross_norm = norm2(m.transpose() * p * e);
  v.error_norm = norm2(e.transpose() * p * e);
  const double coupling = v.eta * v.cross_norm * v.cross_norm + v.error_norm;
  const double literal_cross = norm2(m.transpose() * p * e_literal);
  const double literal_coupling =
      v.eta * literal_cross * literal_cross + norm2(e_literal.transpose() * p * e_literal);
  if (observer_rho.has_value()) {
    const double rho_obs = *observer_rho;
    if (!(rho_obs < 1.0)) return v;
    const double one_minus = 1.0 - rho_obs * rho_obs;
    v.gamma_min = coupling / one_minus;
    v.gamma_min_paper_literal = literal_coupling / one_minus;
    // dV <= -c_x |z|^2 - c_e |e|^2 + 2 gamma rho dbar |e| + gamma dbar^2, c_e = gamma(1-rho^2) - coupling
    // > 0 for gamma > gamma_min. Outside S = {c_x |z|^2 + c_e (|e| - s)^2 <= R^2} (s = gamma rho dbar / c_e,
    // R^2 = gamma dbar^2 + c_e s^2) dV < 0, and dV <= R^2 on S, so {V <= max_S V + R^2} is invariant and
    // attracts. gamma = f gamma_min, with the f of a small grid that gives the smallest bound.
    const double d = o.disturbance_rate;
    v.ultimate_bound = std::numeric_limits<double>::infinity();
    for (const double f : {1.05, 1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0}) {
      const double gamma = f * v.gamma_min;
      const double c_e = gamma * one_minus - coupling;
      const double shift = gamma * rho_obs * d / c_e;
      const double r2 = gamma * d * d + c_e * shift * shift;
      const double e_max = shift + std::sqrt(r2 / c_e);
      const double v_max = v.p_max_eigenvalue * r2 / c_x + gamma * e_max * e_max;
      const double bound = std::sqrt((v_max + r2) / v.p_min_eigenvalue);
      if (bound < v.ultimate_bound) {
        v.ultimate_bound = bound;
        v.gamma = gamma;
      }
    }
  } else {
    // No estimate: e = d itself, dV <= -c_x |z|^2 + coupling |d|^2.
    const double r2 = coupling * o.disturbance_bound * o.disturbance_bound;
    v.ultimate_bound = std::sqrt((v.p_max_eigenvalue * r2 / c_x + r2) / v.p_min_eigenvalue);
  }
  v.certified = std::isfinite(v.ultimate_bound);
  return v;
}

}  // namespace

void CertificateOptions::validate() const {
  if (!(q_weight > 0.0) || !std::isfinite(q_weight))
    throw std::invalid_argument("--q-weight: must be finite and > 0, got " + fmt_g(q_weight));
  if (!(disturbance_rate >= 0.0) || !std::isfinite(disturbance_rate))
    throw std::invalid_argument("--disturbance-rate: must be finite and >= 0, got " +
                                fmt_g(disturbance_rate));
  if (!(disturbance_bound >= 0.0) || !std::isfinite(disturbance_bound))
    throw std::invalid_argument("disturbance_bound: must be finite and >= 0, got " +
                                fmt_g(disturbance_bound));
  if (blend_samples_per_axis < 2) throw std::invalid_argument("blend_samples_per_axis: must be >= 2");
}

VertexCertificate certify_vertex(const StateMatrix& a, const InputMatrix& b, const FeedbackGain& k,
                                 const CertificateOptions& o, std::optional<double> observer_rho) {
  const StateMatrix m = a + b * k;
  const StateMatrix bk = b * k;
  VertexCertificate v = evaluate(m, b, bk, o, observer_rho);
  v.k = k;
  return v;
}

VertexCertificate certify_loop_vertex(const Eigen::MatrixXd& m, const Eigen::MatrixXd& e,
                                      const Eigen::MatrixXd& e_literal, const CertificateOptions& o,
                                      std::optional<double> observer_rho) {
  if (m.rows() != m.cols() || m.rows() == 0 || e.rows() != m.rows() || e_literal.rows() != m.rows() ||
      e.cols() == 0 || e_literal.cols() == 0)
    throw std::invalid_argument("certify_loop_vertex: M must be n x n, E n x k and E_literal n x k'");
  return evaluate(m, e, e_literal, o, observer_rho);
}

Eigen::MatrixXd certificate_loop_matrix(const StateMatrix& a, const InputMatrix& b, const MoveFeedback& k,
                                        bool previous_input_state) {
  const StateMatrix m = a + b * k.state;
  if (!previous_input_state) return m;
  Eigen::MatrixXd out(kStateDim + kInputDim, kStateDim + kInputDim);
  out << m, b * k.previous, k.state, k.previous;
  return out;
}

}  // namespace afmpc
