// The motor lag's discretisation (include/afmpc/fuzzy/actuator_lag.hpp): exact against the
// analytic integrals of the hover model, against a fine integration of the continuous augmented
// model at a tilted operating point, and the controller's own torque state against the closed form.
#include "afmpc/fuzzy/actuator_lag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

AffineModel hover_continuous() { return linearise(QuadrotorParams::paper(), State::Zero(), Input::Zero()); }

// GIVEN the hover model, where each axis is a double integrator angle'' = tau / J THEN the effect
// of the torque present at the step's start, tau(s) = tau_0 e^{-s/T}, is with v = ts - s
//   rate row:  int_0^ts e^{-v/T} / J dv = T (1 - e^{-ts/T}) / J,
//   angle row: int_0^ts v e^{-(ts-v)/T} / J dv = (T ts - T^2 (1 - e^{-ts/T})) / J,
// and the pole is e^{-ts/T}.
TEST(ActuatorLag, HoverTermsAreTheAnalyticIntegrals) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const double inertia[3] = {p.inertia_xx, p.inertia_yy, p.inertia_zz};
  const int angle[3] = {state_index::kPhi, state_index::kTheta, state_index::kPsi};
  const int rate[3] = {state_index::kP, state_index::kQ, state_index::kR};
  for (const double ts : {0.004, 0.04, 0.2}) {
    for (const double t_a : {0.0125, 0.03}) {
      const ActuatorLagTerms terms = discretise_actuator_lag(hover_continuous(), ts, t_a);
      const double e = std::exp(-ts / t_a);
      for (int axis = 0; axis < 3; ++axis) {
        const double j = inertia[axis];
        const double rate_term = t_a * (1.0 - e) / j;
        const double angle_term = (t_a * ts - t_a * t_a * (1.0 - e)) / j;
        EXPECT_NEAR(terms.b_torque(rate[axis], axis), rate_term, 1e-12 * std::abs(rate_term))
            << ts << " " << t_a;
        EXPECT_NEAR(terms.b_torque(angle[axis], axis), angle_term, 1e-11 * std::abs(angle_term)) << ts;
        EXPECT_EQ(terms.pole(axis), e);
      }
    }
  }
}

/// The continuous augmented model d/dt [x; tau] = [A x + B tau + R; (u - tau) / T] by classic RK4.
State integrate_lagged(const AffineModel& m, State x, Input tau, const Input& u, double ts, double t_a) {
  const int steps = 4000;
  const double h = ts / steps;
  const auto f = [&](const State& xs, const Input& ts_tau, State& dx, Input& dtau) {
    dx = m.a * xs + m.b * ts_tau + m.r;
    dtau = (u - ts_tau) / t_a;
  };
  for (int i = 0; i < steps; ++i) {
    State k1, k2, k3, k4;
    Input l1, l2, l3, l4;
    f(x, tau, k1, l1);
    f(x + 0.5 * h * k1, tau + 0.5 * h * l1, k2, l2);
    f(x + 0.5 * h * k2, tau + 0.5 * h * l2, k3, l3);
    f(x + h * k3, tau + h * l3, k4, l4);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    tau += h / 6.0 * (l1 + 2.0 * l2 + 2.0 * l3 + l4);
  }
  return x;
}

// GIVEN a tilted operating point (coupled axes, an affine term) THEN one step of
// x+ = A_d x + B_tau tau + (B_d - B_tau) u + R_d equals the integrated continuous model.
TEST(ActuatorLag, StepEqualsTheIntegratedContinuousModel) {
  State x0 = State::Zero();
  x0(state_index::kPhi) = 0.4;
  x0(state_index::kTheta) = -0.3;
  const AffineModel m = linearise(QuadrotorParams::paper(), x0, Input::Zero());
  const double ts = 0.04;
  const double t_a = 0.02;
  const DiscreteAffineModel d = discretise(m, ts, Discretisation::zoh);
  const ActuatorLagTerms lag = discretise_actuator_lag(m, ts, t_a);
  State x;
  x << 0.35, 0.2, -0.25, -0.1, 0.05, 0.3;
  const Input tau(0.05, -0.03, 0.01);
  const Input u(-0.02, 0.04, -0.015);
  const State expected = integrate_lagged(m, x, tau, u, ts, t_a);
  const State stepped = d.a * x + lag.b_torque * tau + (d.b - lag.b_torque) * u + d.r;
  EXPECT_LE((stepped - expected).cwiseAbs().maxCoeff(), 1e-12) << (stepped - expected).transpose();
}

// GIVEN a T-S model THEN every rule's terms are those of its own linearisation, and the blend is
// the membership-weighted sum.
TEST(ActuatorLag, ModelBlendsTheRulesTerms) {
  const QuadrotorParams p = QuadrotorParams::paper();
  FuzzyModelConfig config;
  config.discretisation = Discretisation::zoh;
  const FuzzyModel fuzzy(p, 0.04, config);
  const ActuatorLagModel lag(p, fuzzy, 0.02);
  ASSERT_EQ(lag.rule_count(), fuzzy.rule_count());
  for (int i = 0; i < fuzzy.rule_count(); ++i) {
    State x0 = State::Zero();
    x0(state_index::kPhi) = fuzzy.operating_point(i).phi_rad;
    x0(state_index::kTheta) = fuzzy.operating_point(i).theta_rad;
    EXPECT_EQ(lag.rule_terms(i).b_torque,
              discretise_actuator_lag(linearise(p, x0, Input::Zero()), 0.04, 0.02).b_torque);
  }
  std::vector<Real> mu(static_cast<std::size_t>(fuzzy.rule_count()));
  ASSERT_TRUE(fuzzy.memberships(0.3, -0.1, mu));
  ActuatorLagTerms blended;
  lag.blend(mu, blended);
  InputMatrix expected = InputMatrix::Zero();
  for (int i = 0; i < fuzzy.rule_count(); ++i)
    expected += mu[static_cast<std::size_t>(i)] * lag.rule_terms(i).b_torque;
  EXPECT_LE((blended.b_torque - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(blended.pole, lag.rule_terms(0).pole);
}

// GIVEN the torque sent held over samples THEN the state is the closed-form response
// tau(t) = u + (tau_0 - u) e^{-t/T}, and the mean over a sample is its integral divided by ts.
TEST(ActuatorLag, StateFollowsTheFirstOrderResponse) {
  const double t_a = 0.02;
  const double ts = 0.004;
  ActuatorLagState state(t_a, ts);
  const Input u(0.1, -0.05, 0.02);
  for (int k = 1; k <= 10; ++k) {
    const Input mean = state.mean_over_sample(u);
    const Input before = state.torque();
    state.advance(u);
    const double decay = std::exp(-k * ts / t_a);
    EXPECT_LE((state.torque() - (u - u * decay)).cwiseAbs().maxCoeff(), 1e-15) << k;
    // int_0^ts (u + (tau_0 - u) e^{-s/T}) ds / ts
    const Input exact_mean = u + (before - u) * (t_a / ts) * (1.0 - std::exp(-ts / t_a));
    EXPECT_LE((mean - exact_mean).cwiseAbs().maxCoeff(), 1e-15) << k;
  }
  state.reset();
  EXPECT_EQ(state.torque(), Input::Zero());
}

TEST(ActuatorLag, RefusesTimeConstantsOutsideItsRangeAndTheEulerModel) {
  for (const double t_a : {-0.01, 10.5, std::nan("")}) {
    try {
      validate_actuator_time_constant(t_a);
      FAIL() << "accepted " << t_a;
    } catch (const ParameterError& e) {
      EXPECT_EQ(std::string(e.what()), "actuator_time_constant_s: got " + format_number(t_a) +
                                           " (allowed: 0 (off) or in (0, 10] s)");
    }
  }
  EXPECT_NO_THROW(validate_actuator_time_constant(0.0));
  const FuzzyModel euler = FuzzyModel::hover(QuadrotorParams::paper(), 0.2, Discretisation::euler);
  try {
    const ActuatorLagModel lag(QuadrotorParams::paper(), euler, 0.02);
    FAIL() << "accepted the euler model";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "discretisation: got euler (allowed: zoh with a motor lag (actuator_time_constant_s > 0))");
  }
}

}  // namespace
}  // namespace afmpc
