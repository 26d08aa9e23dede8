// The firmware's DO-AFMPC from design data computed on the host (firmware/design.hpp,
// docs/embedded.md "Design data"): the committed table is what design_mpc() computes now (exactly
// in the double build, which reads the 17 digits back exactly; within float's rounding in the
// float build), and the controller built from it gives the commands of the one built from the
// plant and settings (the same in double, bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "design.hpp"
#include "recordings.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc::embedded {
namespace {

/// Largest |a - b| relative to the largest |b| (1 when b is all zero).
template <class Matrix>
Real relative_difference(const Matrix& a, const Matrix& b) {
  const Real scale = std::max<Real>(b.cwiseAbs().maxCoeff(), 1.0);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// Double: the table's 17 digits read back exactly. Float: design_mpc() in float against the double
// design rounded to float: a few units of float's roundoff (2^-24 = 6e-8) through the matrix
// exponential of the discretisation (and the bounds' last bit); 1e-5 keeps a margin.
constexpr Real kTableTolerance = scalar_tolerance(0.0, 1e-5);

TEST(FirmwareDesign, TheCommittedTableIsTheDesignOfTheHostDesignCode) {
  // GIVEN the design that MpcController's construction computes for the paper's DO-AFMPC
  const DesignedMpc host =
      design_mpc(QuadrotorParams::paper(), recorded::do_afmpc().sample_time_s, do_afmpc_config());
  // WHEN the firmware's table is read
  const MpcDesign table = firmware::do_afmpc_design();
  // THEN it has the same rules, models, K_d, bounds and sample time
  EXPECT_EQ(table.sample_time_s, host.design.sample_time_s);
  ASSERT_EQ(table.model.rule_count(), host.design.model.rule_count());
  EXPECT_EQ(table.model.sigma_rad(), host.design.model.sigma_rad());
  for (int i = 0; i < table.model.rule_count(); ++i) {
    EXPECT_EQ(table.model.operating_point(i).phi_rad, host.design.model.operating_point(i).phi_rad);
    EXPECT_EQ(table.model.operating_point(i).theta_rad, host.design.model.operating_point(i).theta_rad);
    const DiscreteAffineModel& t = table.model.local_model(i);
    const DiscreteAffineModel& h = host.design.model.local_model(i);
    EXPECT_LE(relative_difference(t.a, h.a), kTableTolerance) << "rule " << i;
    EXPECT_LE(relative_difference(t.b, h.b), kTableTolerance) << "rule " << i;
    EXPECT_LE(relative_difference(t.r, h.r), kTableTolerance) << "rule " << i;
  }
  EXPECT_LE(relative_difference(table.compensation_gain, host.design.compensation_gain), kTableTolerance);
  EXPECT_LE(relative_difference(table.bounds.upper, host.design.bounds.upper), kTableTolerance);
  EXPECT_FALSE(table.prediction_model.has_value());
  // and the directly built policy is the one config.horizon names
  EXPECT_EQ(firmware::do_afmpc_policy()->current(), host.policy->current());
  EXPECT_EQ(firmware::do_afmpc_policy()->minimum(), host.policy->minimum());
  EXPECT_EQ(firmware::do_afmpc_policy()->capacity(), host.policy->capacity());
}

TEST(FirmwareDesign, TheModelReadsTheTableInPlace) {
  // GIVEN the firmware's table of 9 rules (2 232 B of constants)
  // WHEN a model is made of it
  const test::AllocationCounter count;
  const FuzzyModel model =
      FuzzyModel::referencing(firmware::design_data::kRules, 0.2, 0.25, Discretisation::zoh);
  // THEN nothing is allocated (the rules are not copied) and it reads the table's entries
  EXPECT_EQ(count.allocations(), 0U);
  ASSERT_EQ(model.rule_count(), static_cast<int>(std::size(firmware::design_data::kRules)));
  const FuzzyRuleData& last = firmware::design_data::kRules[std::size(firmware::design_data::kRules) - 1];
  EXPECT_EQ(model.operating_point(model.rule_count() - 1).phi_rad, last.phi_rad);
  const DiscreteAffineModel m = model.local_model(model.rule_count() - 1);
  EXPECT_EQ(m.a(0, 1), last.a[kStateDim]);  // column-major: a(0, 1) = ts
  EXPECT_NE(m.a(0, 1), 0.0);
  EXPECT_EQ(m.b(1, 0), last.b[1]);
  EXPECT_NE(m.b(1, 0), 0.0);
}

TEST(FirmwareDesign, TheControllerFromTheTableGivesTheCommandsOfTheOneFromThePlant) {
  const Recording run = recorded::do_afmpc();
  MpcController from_plant(QuadrotorParams::paper(), static_cast<Real>(run.sample_time_s), do_afmpc_config(),
                           "do-afmpc");
  MpcController from_table(firmware::do_afmpc_design(), firmware::do_afmpc_policy(),
                           firmware::do_afmpc_observer(), "do-afmpc");
  EXPECT_EQ(from_table.preview_length(), from_plant.preview_length());
  EXPECT_EQ(from_table.compensation_gain(), from_plant.compensation_gain());
  // Both replay the host's recording within the scalar's tolerance ...
  const ReplayResult plant = replay(from_plant, run);
  const ReplayResult table = replay(from_table, run);
  EXPECT_EQ(table.steps, static_cast<int>(run.samples.size()));
  EXPECT_TRUE(table.finite);
  EXPECT_LE(table.max_error, kCommandTolerance);
  // ... and in double they are the same controller: the same deviation (0), bit for bit.
  if constexpr (std::is_same_v<Real, double>) {
    EXPECT_EQ(table.max_error, plant.max_error);
  }
}

#if AFMPC_TEST_CORE_HAS_EXCEPTIONS

TEST(FirmwareDesign, ADesignWithoutAPolicyIsRefusedNamingTheHorizon) {
  try {
    MpcController controller(firmware::do_afmpc_design(), nullptr, nullptr);
    FAIL() << "constructed";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "horizon: got none (allowed: a policy)");
  }
}

TEST(FirmwareDesign, AnEmptyTableIsRefusedNamingTheRules) {
  try {
    (void)FuzzyModel::referencing({}, 0.2, 0.25, Discretisation::zoh);
    FAIL() << "constructed";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "rules: got 0 (allowed: 1 .. 49)");
  }
}

#endif

}  // namespace
}  // namespace afmpc::embedded
