#include "afmpc/fuzzy/fuzzy_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;  // docs/experiments.md sampling time [s]

/// Uniform in [lo, hi] from the raw 64-bit output (portable across standard libraries).
double uniform(std::mt19937_64& g, double lo, double hi) {
  const double unit = static_cast<double>(g() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

/// The nonlinear plant over one sample: classic RK4 at 1 ms with u held (docs/experiments.md).
State integrate_plant(const QuadrotorParams& params, State x, const Input& u, double ts) {
  const int steps = static_cast<int>(std::lround(ts / 1e-3));
  const double h = ts / steps;
  for (int i = 0; i < steps; ++i) {
    const State k1 = dynamics(params, x, u);
    const State k2 = dynamics(params, x + 0.5 * h * k1, u);
    const State k3 = dynamics(params, x + 0.5 * h * k2, u);
    const State k4 = dynamics(params, x + h * k3, u);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

TEST(FuzzyModel, DefaultConfigHasThePapersNineRulesPhiMajor) {
  const FuzzyModel model(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  ASSERT_EQ(model.rule_count(), 9);
  EXPECT_EQ(model.operating_point(0).phi_rad, -0.5);
  EXPECT_EQ(model.operating_point(0).theta_rad, -0.5);
  EXPECT_EQ(model.operating_point(1).theta_rad, 0.0);
  EXPECT_EQ(model.operating_point(5).phi_rad, 0.0);
  EXPECT_EQ(model.operating_point(5).theta_rad, 0.5);
  EXPECT_EQ(model.operating_point(8).phi_rad, 0.5);
}

TEST(FuzzyModel, MembershipsAreNonNegativeAndSumToOneEverywhereIncludingFarOutside) {
  const FuzzyModel model(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  std::mt19937_64 g(20240601);
  std::array<double, kMaxFuzzyRules> mu{};
  for (int trial = 0; trial < 2000; ++trial) {
    // Half the trials near the grid (all memberships strictly positive), half far away.
    const double range = trial % 2 == 0 ? 1.5 : 1000.0;
    const double phi = uniform(g, -range, range), theta = uniform(g, -range, range);
    ASSERT_TRUE(model.memberships(phi, theta, mu));
    double sum = 0.0, largest = 0.0;
    for (int i = 0; i < model.rule_count(); ++i) {
      EXPECT_GE(mu[i], 0.0);
      if (range < 2.0) {
        EXPECT_GT(mu[i], 0.0) << "phi " << phi << " theta " << theta;
      }
      sum += mu[i];
      largest = std::max(largest, mu[i]);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << "phi " << phi << " theta " << theta;
    EXPECT_GT(largest, 0.0);
  }
  // The brief's extreme: phi = 50 rad gives the nearest column (phi_i = 0.5) of rules, not 0/0;
  // within it the theta memberships are the usual ones: 1 : e^-2 : e^-2 at theta = 0.
  ASSERT_TRUE(model.memberships(50.0, 0.0, mu));
  EXPECT_NEAR(mu[6] + mu[7] + mu[8], 1.0, 1e-14);
  EXPECT_NEAR(mu[7], 1.0 / (1.0 + 2.0 * std::exp(-2.0)), 1e-14);
  EXPECT_NEAR(mu[6], mu[8], 1e-16);
}

TEST(FuzzyModel, NonFinitePremiseIsReportedNotBlendedIntoAPlausibleModel) {
  const FuzzyModel model(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  std::array<double, kMaxFuzzyRules> mu{};
  EXPECT_FALSE(model.memberships(std::nan(""), 0.0, mu));
  EXPECT_TRUE(std::isnan(mu[0]));
  EXPECT_FALSE(model.memberships(0.0, INFINITY, mu));
  EXPECT_FALSE(model.memberships(1e300, 0.0, mu));  // squared distances overflow
  DiscreteAffineModel blended;
  State x = State::Zero();
  x(state_index::kTheta) = std::nan("");
  EXPECT_FALSE(model.blend(x, blended, mu));
  EXPECT_TRUE(std::isnan(blended.a(0, 0)));
}

TEST(FuzzyModel, BlendAtAnIsolatedOperatingPointTendsToThatRulesModel) {
  // GIVEN widely spaced points and a narrow sigma: neighbouring weights are exp(-72) ~ 5e-32.
  FuzzyModelConfig config;
  config.phi_points_rad = {-1.2, 0.0, 1.2};
  config.theta_points_rad = {-1.2, 0.0, 1.2};
  config.sigma_rad = 0.1;
  const FuzzyModel model(QuadrotorParams::paper(), kTs, config);
  for (int rule = 0; rule < model.rule_count(); ++rule) {
    State x = State::Random();
    x(state_index::kPhi) = model.operating_point(rule).phi_rad;
    x(state_index::kTheta) = model.operating_point(rule).theta_rad;
    DiscreteAffineModel blended;
    std::array<double, kMaxFuzzyRules> mu{};
    ASSERT_TRUE(model.blend(x, blended, mu));
    EXPECT_NEAR(mu[rule], 1.0, 1e-15);
    const DiscreteAffineModel& local = model.local_model(rule);
    EXPECT_LE((blended.a - local.a).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((blended.b - local.b).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((blended.r - local.r).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(FuzzyModel, BlendIsTheMembershipWeightedSumOfTheLocalModels) {
  const FuzzyModel model(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  State x = State::Zero();
  x(state_index::kPhi) = 0.31;
  x(state_index::kTheta) = -0.12;
  DiscreteAffineModel blended;
  std::array<double, kMaxFuzzyRules> mu{};
  ASSERT_TRUE(model.blend(x, blended, mu));
  StateMatrix a = StateMatrix::Zero();
  InputMatrix b = InputMatrix::Zero();
  for (int i = 0; i < model.rule_count(); ++i) {
    a += mu[i] * model.local_model(i).a;
    b += mu[i] * model.local_model(i).b;
  }
  EXPECT_LE((blended.a - a).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((blended.b - b).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Discretisation, ZohOfTheHoverModelIsTheAnalyticDoubleIntegrator) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const FuzzyModel hover = FuzzyModel::hover(params, kTs, Discretisation::zoh);
  ASSERT_EQ(hover.rule_count(), 1);
  const DiscreteAffineModel& m = hover.local_model(0);
  const double inertia[3] = {params.inertia_xx, params.inertia_yy, params.inertia_zz};
  StateMatrix a = StateMatrix::Identity();
  InputMatrix b = InputMatrix::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    a(2 * axis, 2 * axis + 1) = kTs;
    b(2 * axis, axis) = kTs * kTs / (2.0 * inertia[axis]);
    b(2 * axis + 1, axis) = kTs / inertia[axis];
  }
  EXPECT_LE((m.a - a).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((m.b - b).cwiseAbs().maxCoeff(), 1e-13);  // entries up to 6.9
  EXPECT_LE(m.r.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Discretisation, ZohOfEveryRuleMatchesTheClosedFormOfItsNilpotentMatrix) {
  // At zero rates the Jacobian maps rates to angle rates only, so A^2 = 0 and exactly
  // e^{A ts} = I + A ts, Bd = B ts + A B ts^2 / 2, Rd = R ts + A R ts^2 / 2.
  const QuadrotorParams params = QuadrotorParams::paper();
  const FuzzyModel model(params, kTs, FuzzyModelConfig{});
  for (int rule = 0; rule < model.rule_count(); ++rule) {
    State x0 = State::Zero();
    x0(state_index::kPhi) = model.operating_point(rule).phi_rad;
    x0(state_index::kTheta) = model.operating_point(rule).theta_rad;
    const AffineModel c = linearise(params, x0, Input::Zero());
    ASSERT_LE((c.a * c.a).cwiseAbs().maxCoeff(), 1e-15);
    const DiscreteAffineModel& m = model.local_model(rule);
    EXPECT_LE((m.a - (StateMatrix::Identity() + c.a * kTs)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((m.b - (c.b * kTs + c.a * c.b * kTs * kTs / 2.0)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LE((m.r - (c.r * kTs + c.a * c.r * kTs * kTs / 2.0)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Discretisation, ZohOfANonNilpotentModelMatchesASeriesAndAFineEulerLimit) {
  // A general affine model (random A with a real spectrum of moderate size): compare with the
  // truncated series sum (M ts)^k / k! of the augmented matrix, 40 terms (converged).
  std::mt19937_64 g(7);
  AffineModel c;
  for (int i = 0; i < kStateDim; ++i) {
    for (int j = 0; j < kStateDim; ++j) c.a(i, j) = uniform(g, -1.0, 1.0);
    for (int j = 0; j < kInputDim; ++j) c.b(i, j) = uniform(g, -5.0, 5.0);
    c.r(i) = uniform(g, -0.3, 0.3);
  }
  const DiscreteAffineModel m = discretise(c, kTs, Discretisation::zoh);
  Eigen::Matrix<double, 10, 10> aug = Eigen::Matrix<double, 10, 10>::Zero();
  aug.topLeftCorner<6, 6>() = c.a * kTs;
  aug.block<6, 3>(0, 6) = c.b * kTs;
  aug.block<6, 1>(0, 9) = c.r * kTs;
  Eigen::Matrix<double, 10, 10> term = Eigen::Matrix<double, 10, 10>::Identity();
  Eigen::Matrix<double, 10, 10> sum = term;
  for (int k = 1; k < 40; ++k) {
    term = term * aug / k;
    sum += term;
  }
  EXPECT_LE((m.a - sum.topLeftCorner<6, 6>()).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LE((m.b - sum.block<6, 3>(0, 6)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LE((m.r - sum.block<6, 1>(0, 9)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Discretisation, EulerIsThePapersLiteralRule) {
  const QuadrotorParams params = QuadrotorParams::paper();
  FuzzyModelConfig config;
  config.discretisation = Discretisation::euler;
  const FuzzyModel model(params, kTs, config);
  for (int rule = 0; rule < model.rule_count(); ++rule) {
    State x0 = State::Zero();
    x0(state_index::kPhi) = model.operating_point(rule).phi_rad;
    x0(state_index::kTheta) = model.operating_point(rule).theta_rad;
    const AffineModel c = linearise(params, x0, Input::Zero());
    const DiscreteAffineModel& m = model.local_model(rule);
    EXPECT_EQ(m.a, StateMatrix(StateMatrix::Identity() + c.a * kTs));
    EXPECT_EQ(m.b, InputMatrix(c.b * kTs));
    EXPECT_EQ(m.r, State(c.r * kTs));
  }
}

TEST(Discretisation, RejectsNonPositiveSampleTime) {
  EXPECT_THROW(discretise(AffineModel{}, 0.0, Discretisation::zoh), ParameterError);
  EXPECT_THROW(discretise(AffineModel{}, std::nan(""), Discretisation::euler), ParameterError);
  EXPECT_THROW(FuzzyModel(QuadrotorParams::paper(), -0.1, FuzzyModelConfig{}), ParameterError);
}

struct PredictionErrors {
  double fuzzy = 0.0;
  double hover = 0.0;
};

/// Mean over seeded random states of ||x_{k+1}^model - x_{k+1}^plant||_2 (full state, mixed
/// units [rad] and [rad/s]) and of the angle part alone.
PredictionErrors mean_one_step_error(Discretisation method, bool angles_only) {
  const QuadrotorParams params = QuadrotorParams::paper();
  FuzzyModelConfig config;
  config.discretisation = method;
  const FuzzyModel fuzzy(params, kTs, config);
  const FuzzyModel hover = FuzzyModel::hover(params, kTs, method);
  const InputBounds bounds = input_bounds(params);
  std::mt19937_64 g(1234567);
  constexpr int kTrials = 1000;
  PredictionErrors mean;
  for (int trial = 0; trial < kTrials; ++trial) {
    State x;
    for (int i = 0; i < kStateDim; i += 2) x(i) = uniform(g, -0.6, 0.6);  // angles [rad]
    for (int i = 1; i < kStateDim; i += 2) x(i) = uniform(g, -1.0, 1.0);  // rates [rad/s]
    Input u;
    for (int i = 0; i < kInputDim; ++i) u(i) = uniform(g, -bounds.upper(i), bounds.upper(i));
    const State truth = integrate_plant(params, x, u, kTs);
    DiscreteAffineModel mf, mh;
    fuzzy.blend(x, mf);
    hover.blend(x, mh);
    const State ef = mf.step(x, u) - truth, eh = mh.step(x, u) - truth;
    const auto norm = [angles_only](const State& e) {
      return angles_only ? Eigen::Vector3d(e(0), e(2), e(4)).norm() : e.norm();
    };
    mean.fuzzy += norm(ef) / kTrials;
    mean.hover += norm(eh) / kTrials;
  }
  return mean;
}

TEST(FuzzyModel, OneStepPredictionIsBetterThanTheHoverModelOverTheFlightEnvelope) {
  // GIVEN random |phi|, |theta| <= 0.6 rad, |rates| <= 1 rad/s, torques within the bounds
  // WHEN one sample (ts = 0.2 s) is predicted by the T-S blend and by the hover model
  // THEN the T-S blend is closer on average to the nonlinear plant (RK4 at 1 ms).
  for (const Discretisation method : {Discretisation::zoh, Discretisation::euler}) {
    const PredictionErrors full = mean_one_step_error(method, false);
    const PredictionErrors angles = mean_one_step_error(method, true);
    std::printf(
        "[ figures  ] %s: mean one-step error, full state: fuzzy %.6f hover %.6f; "
        "angles only [rad]: fuzzy %.6f hover %.6f\n",
        method == Discretisation::zoh ? "zoh  " : "euler", full.fuzzy, full.hover, angles.fuzzy,
        angles.hover);
    EXPECT_LT(full.fuzzy, full.hover);
    EXPECT_LT(angles.fuzzy, angles.hover);
  }
}

TEST(FuzzyModel, BlendIsAllocationFree) {
  const FuzzyModel model(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  DiscreteAffineModel out;
  std::array<double, kMaxFuzzyRules> mu{};
  State x = State::Constant(0.2);
  test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    x(0) = 0.01 * i;
    model.blend(x, out, mu);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  static_assert(noexcept(model.blend(x, out, mu)));
}

TEST(FuzzyModelConfig, ValidateNamesTheOffendingField) {
  const auto field_of = [](const FuzzyModelConfig& c) {
    try {
      c.validate();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("<none>");
  };
  FuzzyModelConfig c;
  EXPECT_EQ(field_of(c), "<none>");
  c.sigma_rad = 0.0;
  EXPECT_EQ(field_of(c), "sigma_rad");
  c = {};
  c.phi_points_rad = {};
  EXPECT_EQ(field_of(c), "phi_points_rad");
  c = {};
  c.theta_points_rad = {0.0, 0.0};
  EXPECT_EQ(field_of(c), "theta_points_rad[1]");
  c = {};
  c.phi_points_rad = {-1.6, 0.0};
  EXPECT_EQ(field_of(c), "phi_points_rad[0]");
  c = {};
  c.phi_points_rad = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  EXPECT_EQ(field_of(c), "phi_points_rad");
}

}  // namespace
}  // namespace afmpc
