// Weights in physical terms (MpcConfig::normalised_weights, resolve_weights;
// docs/flight-rates.md "Weights in physical terms"): the scaling rule, its equivalence with the
// absolute weights it stands for, and the property it exists for: on a vehicle with k times the
// torque bounds and the inertias, the same numbers command k times the torques.
#include "afmpc/mpc/weight_normalisation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_controller.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;

MpcConfig flight_like() {
  MpcConfig c;
  c.fuzzy.discretisation = Discretisation::zoh;
  c.prediction_step_samples = 10;
  c.horizon.rule = "fixed";
  c.horizon.initial = 12;
  c.output_weight = Output(1.0, 2.0, 0.5);
  c.input_weight = Input(0.1, 0.2, 0.05);
  c.move_weight = Input(1.0, 0.5, 2.0);
  return c;
}

TEST(WeightNormalisation, ScalesByTheReferenceScaleAndTheTorqueBounds) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  MpcConfig c = flight_like();
  EXPECT_EQ(resolve_weights(c, bounds).output_weight, c.output_weight);  // absent: unchanged
  c.normalised_weights = WeightNormalisation{Output(0.3, 0.2, 0.5)};
  const MpcConfig r = resolve_weights(c, bounds);
  EXPECT_FALSE(r.normalised_weights.has_value());
  for (int i = 0; i < 3; ++i) {
    const double s = c.normalised_weights->reference_scale_rad(i);
    const double u = bounds.upper(i);
    EXPECT_EQ(r.output_weight(i), c.output_weight(i) / (s * s));
    EXPECT_EQ(r.input_weight(i), c.input_weight(i) / (u * u));
    EXPECT_EQ(r.move_weight(i), c.move_weight(i) / (u * u));
  }
}

std::vector<Input> run(const QuadrotorParams& vehicle, const MpcConfig& config, int samples) {
  MpcController controller(vehicle, kTs, config);
  const DiscreteAffineModel plant = FuzzyModel::hover(vehicle, kTs, Discretisation::zoh).local_model(0);
  std::vector<Output> reference(300, Output(0.2, -0.1, 0.3));
  std::vector<Input> commands;
  State x = State::Zero();
  for (int k = 0; k < samples; ++k) {
    const Command c = controller.step(x, ReferencePreview(reference));
    commands.push_back(c.torque);
    x = plant.step(x, c.torque);
  }
  return commands;
}

double largest_gap(const std::vector<Input>& a, const std::vector<Input>& b, double scale_b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    gap = std::max(gap, (a[k] - b[k] / scale_b).cwiseAbs().maxCoeff());
  return gap;
}

// GIVEN normalised numbers chosen as Q s^2, W ū^2, W_d ū^2 THEN the controller commands what the
// absolute weights command (the same QP up to the rounding of the scaling).
TEST(WeightNormalisation, NormalisedNumbersOfTheAbsoluteWeightsGiveTheSameController) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const Input u = input_bounds(p).upper;
  const Output s(0.3, 0.3, 0.2);
  const MpcConfig absolute = flight_like();
  MpcConfig normalised = absolute;
  normalised.normalised_weights = WeightNormalisation{s};
  normalised.output_weight = absolute.output_weight.cwiseProduct(s.cwiseProduct(s));
  normalised.input_weight = absolute.input_weight.cwiseProduct(u.cwiseProduct(u));
  normalised.move_weight = absolute.move_weight.cwiseProduct(u.cwiseProduct(u));
  EXPECT_LE(largest_gap(run(p, absolute, 150), run(p, normalised, 150), 1.0), 1e-12);
}

// GIVEN a vehicle with twice the thrust and drag coefficients (twice the torque bounds) and twice
// the inertias (the same angular accelerations per unit of bound) THEN with normalised weights it
// commands exactly twice the torques; with the same absolute weights it does not.
TEST(WeightNormalisation, TheSameNumbersMeanTheSameOnAScaledVehicle) {
  const QuadrotorParams p = QuadrotorParams::paper();
  QuadrotorParams big = p;
  big.thrust_coefficient *= 2.0;
  big.drag_coefficient *= 2.0;
  big.inertia_xx *= 2.0;
  big.inertia_yy *= 2.0;
  big.inertia_zz *= 2.0;
  MpcConfig normalised = flight_like();
  normalised.normalised_weights = WeightNormalisation{Output(0.3, 0.3, 0.2)};
  EXPECT_LE(largest_gap(run(p, normalised, 150), run(big, normalised, 150), 2.0), 1e-9);
  EXPECT_GE(largest_gap(run(p, flight_like(), 150), run(big, flight_like(), 150), 2.0), 1e-3);
}

TEST(WeightNormalisation, RefusesAScaleThatIsNotPositive) {
  MpcConfig c = flight_like();
  c.normalised_weights = WeightNormalisation{Output(0.3, 0.0, 0.2)};
  try {
    MpcController controller(QuadrotorParams::paper(), kTs, c);
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "normalised_weights.reference_scale_rad[1]: got 0 (allowed: > 0 and finite [rad])");
  }
}

}  // namespace
}  // namespace afmpc
