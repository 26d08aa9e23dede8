#include "afmpc/sim/motor_model.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "support/parameter_error_field.hpp"

namespace afmpc {
namespace {

TEST(MotorModel, DerivativeUsesTheSpinUpConstantOnlyWhenTheCommandIsAbove) {
  const MotorModel motor(MotorConfig{0.01, 0.04});
  const RotorSpeeds omega(500.0, 500.0, 500.0, 500.0);
  const RotorSpeeds cmd(600.0, 400.0, 500.0, 501.0);
  const RotorSpeeds rate = motor.derivative(omega, cmd);
  EXPECT_DOUBLE_EQ(rate(0), 100.0 / 0.01);   // up
  EXPECT_DOUBLE_EQ(rate(1), -100.0 / 0.04);  // down
  EXPECT_EQ(rate(2), 0.0);                   // at the command: at rest
  EXPECT_DOUBLE_EQ(rate(3), 1.0 / 0.01);
}

TEST(MotorModel, DefaultsAreThePx4SimulationConstants) {
  const MotorConfig config;
  EXPECT_EQ(config.spin_up_time_constant_s, 0.0125);
  EXPECT_EQ(config.spin_down_time_constant_s, 0.025);
  EXPECT_EQ(config.fastest_time_constant_s(), 0.0125);
}

TEST(MotorModel, NonPositiveOrNonFiniteTimeConstantsThrowNamingTheField) {
  const double bad[] = {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  for (const double value : bad) {
    EXPECT_EQ(test::thrown_field([&] {
                (void)MotorModel(MotorConfig{value, 0.025});
              }),
              "spin_up_time_constant_s");
    EXPECT_EQ(test::thrown_field([&] {
                MotorConfig{0.0125, value}.validate();
              }),
              "spin_down_time_constant_s");
  }
}

}  // namespace
}  // namespace afmpc
