// The true plant's motor lag in the certificate's loops (docs/stability.md "Motor lag of the
// true plant"): the torque lag of each motor time constant, the observer's error as a state.
#include <cstddef>

#include "afmpc/analysis/lyapunov.hpp"
#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/dynamics.hpp"
#include "certificate_parts.hpp"

namespace afmpc {

LagLoop motor_lag_loop(const StateMatrix& a, const InputMatrix& b, const ActuatorLagTerms& lag,
                       const MoveFeedback& k, bool previous_input_state, const LagLoopObserver* observer) {
  // Layout: x [0, 6), tau (+ d) [6, 9), then u_prev, then e = d - d̂.
  constexpr Eigen::Index kX = 0, kTau = kStateDim;
  Eigen::Index n = kStateDim + kInputDim;
  const Eigen::Index iu = previous_input_state ? n : -1;
  if (previous_input_state) n += kInputDim;
  const Eigen::Index ie = observer != nullptr ? n : -1;
  if (observer != nullptr) n += kInputDim;
  // u_c = S_c z; the applied torque relative to -d is v = u_c + e = S_v z (v = u_c without observer).
  Eigen::MatrixXd s_c = Eigen::MatrixXd::Zero(kInputDim, n);
  s_c.middleCols(kX, kStateDim) = k.state;
  if (iu >= 0) s_c.middleCols(iu, kInputDim) = k.previous;
  Eigen::MatrixXd s_v = s_c;
  if (ie >= 0) s_v.middleCols(ie, kInputDim) = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d pole = lag.pole.asDiagonal();
  const Eigen::Matrix3d eye = Eigen::Matrix3d::Identity();

  LagLoop loop{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, kInputDim)};
  Eigen::MatrixXd& m = loop.m;
  // x+ = A x + B_tau tau + (B - B_tau) v
  m.block(kX, kX, kStateDim, kStateDim) = a;
  m.block(kX, kTau, kStateDim, kInputDim) = lag.b_torque;
  m.middleRows(kX, kStateDim) += (b - lag.b_torque) * s_v;
  // tau+ = a tau + (1 - a) v
  m.block(kTau, kTau, kInputDim, kInputDim) = pole;
  m.middleRows(kTau, kInputDim) += (eye - pole) * s_v;
  if (iu >= 0) m.middleRows(iu, kInputDim) = s_c;  // u_prev+ = u_c
  if (observer != nullptr) {
    // e+ = Lambda e + w - K ((A - A_n) x + B_tau (tau + d) + (B - B_tau - B_n) v)
    Eigen::MatrixXd innovation = (b - lag.b_torque - observer->b) * s_v;
    innovation.middleCols(kX, kStateDim) += a - observer->a;
    innovation.middleCols(kTau, kInputDim) += lag.b_torque;
    m.middleRows(ie, kInputDim) = -observer->gain * innovation;
    m.block(ie, ie, kInputDim, kInputDim) += observer->lambda.asDiagonal().toDenseMatrix();
    loop.e.block(kTau, 0, kInputDim, kInputDim) = eye;
    loop.e.block(ie, 0, kInputDim, kInputDim) = eye;
  } else {
    loop.e.topRows(kStateDim) = b;
  }
  return loop;
}

namespace detail {
namespace {

State operating_state(const OperatingPoint& p) {
  State x = State::Zero();
  x(state_index::kPhi) = p.phi_rad;
  x(state_index::kTheta) = p.theta_rad;
  return x;
}

/// One rule's true plant at ts with the lag T_m, and the observer on the controller's model.
struct LagRule {
  DiscreteAffineModel plant;
  ActuatorLagTerms lag;
  std::optional<LagLoopObserver> observer;
};

std::vector<LagRule> lag_rules(const CertificateProblem& problem, const LagLoopDesign& design, double t_m) {
  std::vector<LagRule> out;
  for (int i = 0; i < design.model->rule_count(); ++i) {
    const AffineModel c =
        linearise(problem.plant, operating_state(design.model->operating_point(i)), Input::Zero());
    LagRule r{discretise(c, problem.sample_time_s, Discretisation::zoh),
              discretise_actuator_lag(c, problem.sample_time_s, t_m), std::nullopt};
    if (design.lambda) {
      LagLoopObserver o;
      o.lambda = *design.lambda;
      o.a = design.model->local_model(i).a;
      o.b = design.model->local_model(i).b;
      if (!observer_gain(o.lambda, o.b, o.gain)) o.gain.setConstant(std::numeric_limits<double>::quiet_NaN());
      r.observer = o;
    }
    out.push_back(std::move(r));
  }
  return out;
}

LagLoop rule_loop(const LagRule& r, const MoveFeedback& k, bool previous_input_state) {
  return motor_lag_loop(r.plant.a, r.plant.b, r.lag, k, previous_input_state,
                        r.observer ? &*r.observer : nullptr);
}

}  // namespace

LoopCertificate motor_lag_loops(const CertificateProblem& problem, const LagLoopDesign& design,
                                const CertificateOptions& options) {
  LoopCertificate loop;
  loop.name = "true plant + motor lag";
  loop.motor_lag = true;
  // The bound's input: d_{k+1} - d_k with the observer, d itself without.
  CertificateOptions o = options;
  if (design.lambda) o.disturbance_bound = options.disturbance_rate;
  const std::vector<int>& horizons = *design.horizons;
  const int rules = design.model->rule_count();
  std::vector<Eigen::MatrixXd> all, pairs;
  for (const double t_m : problem.motor_time_constants_s) {
    validate_actuator_time_constant(t_m, "motor_time_constants_s");
    const std::vector<LagRule> lag = lag_rules(problem, design, t_m);
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      const std::vector<MoveFeedback>& gains = (*design.gains)[h];
      std::vector<std::vector<Eigen::MatrixXd>> g(static_cast<std::size_t>(rules));
      for (int i = 0; i < rules; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        const LagLoop l = rule_loop(lag[iu], gains[iu], design.previous_input_state);
        VertexCertificate v = certify_loop_vertex(l.m, l.e, l.e, o, std::nullopt);
        v.rule = i;
        v.point = design.model->operating_point(i);
        v.prediction_horizon = horizons[h];
        v.k = gains[iu].state;
        v.k_previous = gains[iu].previous;
        all.push_back(v.closed_loop);
        loop.vertices.push_back(std::move(v));
        if (rules > 1)
          for (int j = 0; j < rules; ++j)
            g[iu].push_back(
                rule_loop(lag[iu], gains[static_cast<std::size_t>(j)], design.previous_input_state).m);
      }
      if (rules > 1)
        for (Eigen::MatrixXd& m : pairwise_vertices(g)) pairs.push_back(std::move(m));
    }
  }
  loop.common = common_lyapunov(all, options.lmi);
  if (rules > 1) {
    loop.has_pairwise = true;
    loop.pairwise = common_lyapunov(pairs, options.lmi);
  }
  return loop;
}

}  // namespace detail
}  // namespace afmpc
