// In their own test program (tests/horizon/): the rules registered here would otherwise change
// the lists of names and keys that other programs' exact-message tests expect.
// The horizon-rule registry: rules by name, their own settings, and a program's own policy given
// to MpcController directly (docs/horizon-policies.md).
#include "afmpc/mpc/horizon_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

/// Np cycles through [lo, hi] whatever the error: a rule no built-in has, to see the controller use it.
class CyclingHorizon final : public HorizonPolicy {
 public:
  CyclingHorizon(int lo, int hi) : lo_(lo), hi_(hi), current_(lo) {}
  int update(double) noexcept override { return current_ = current_ == hi_ ? lo_ : current_ + 1; }
  void reset() noexcept override { current_ = lo_; }
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return hi_; }
  [[nodiscard]] int minimum() const noexcept override { return lo_; }

 private:
  int lo_, hi_, current_;
};

/// Registers "test_cycling" once per test program, with own settings `lo` and `hi`.
void register_cycling() {
  static const bool registered = [] {
    register_horizon_rule({"test_cycling",
                           "Np = lo, lo + 1, .., hi, lo, .. (test only)",
                           {{"lo", 4, 1, 100, true, "smallest Np"}, {"hi", 7, 1, 100, true, "largest Np"}},
                           [](const HorizonRuleArgs& a) {
                             return std::make_unique<CyclingHorizon>(static_cast<int>(a.parameter("lo")),
                                                                     static_cast<int>(a.parameter("hi")));
                           }});
    return true;
  }();
  (void)registered;
}

ParameterError error_of(const HorizonConfig& c) {
  try {
    c.validate();
  } catch (const ParameterError& e) {
    return e;
  }
  return ParameterError("<none>", "", "");
}

TEST(HorizonRegistry, BuiltInRulesAreRegisteredByName) {
  const std::vector<std::string> names = horizon_rule_names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "fixed");
  EXPECT_EQ(names[1], "adaptive");
  EXPECT_EQ(names[2], "adaptive_unbounded");
  for (const std::string& name : names) EXPECT_NE(find_horizon_rule(name), nullptr) << name;
  EXPECT_EQ(find_horizon_rule("no_such_rule"), nullptr);
}

TEST(HorizonRegistry, UnknownRuleIsRefusedWithTheRegisteredNames) {
  HorizonConfig c;
  c.rule = "adaptiv";
  const ParameterError e = error_of(c);
  EXPECT_EQ(e.field(), "rule");
  EXPECT_EQ(e.detail(), "got 'adaptiv'");
  std::string names;
  for (const std::string& n : horizon_rule_names()) names += (names.empty() ? "" : ", ") + n;
  EXPECT_EQ(e.allowed(), "one of " + names);
}

TEST(HorizonRegistry, ARegisteredRuleReadsItsOwnSettingsWithDefaults) {
  register_cycling();
  HorizonConfig c;
  c.rule = "test_cycling";
  auto policy = make_horizon_policy(c);  // defaults lo 4, hi 7
  EXPECT_EQ(policy->minimum(), 4);
  EXPECT_EQ(policy->capacity(), 7);
  EXPECT_EQ(c.capacity(), 7);
  c.set_parameter("hi", 5);
  policy = make_horizon_policy(c);
  std::vector<int> seen;
  for (int k = 0; k < 4; ++k) seen.push_back(policy->update(1.0));
  EXPECT_EQ(seen, (std::vector<int>{5, 4, 5, 4}));
  c.set_parameter("hi", 6);  // replaces, does not append
  EXPECT_EQ(c.parameters.size(), 1u);
  EXPECT_EQ(c.capacity(), 6);
}

TEST(HorizonRegistry, OwnSettingsOutsideTheirRangeOrOfAnotherRuleAreRefused) {
  register_cycling();
  HorizonConfig c;
  c.rule = "test_cycling";
  c.set_parameter("hi", 101);
  ParameterError e = error_of(c);
  EXPECT_EQ(e.field(), "hi");
  EXPECT_EQ(e.allowed(), "an integer in [1, 100] (largest Np)");
  c.set_parameter("hi", 5.5);
  EXPECT_EQ(error_of(c).field(), "hi");  // not a whole number
  c.parameters.clear();
  c.set_parameter("dead_band", 1.0);
  e = error_of(c);
  EXPECT_EQ(e.field(), "dead_band");
  EXPECT_EQ(e.allowed(), "a setting of rule 'test_cycling' (its own: lo, hi)");
  c.rule = "adaptive";  // the built-in has no own settings
  EXPECT_EQ(error_of(c).allowed(), "a setting of rule 'adaptive' (its own: none)");
}

TEST(HorizonRegistry, BadDefinitionsAreRefusedAtRegistration) {
  register_cycling();
  const auto make = [](const HorizonRuleArgs&) { return std::make_unique<FixedHorizon>(3); };
  EXPECT_THROW(register_horizon_rule({"test_cycling", "", {}, make}), std::invalid_argument);  // taken
  EXPECT_THROW(register_horizon_rule({"", "", {}, make}), std::invalid_argument);
  EXPECT_THROW(register_horizon_rule({"has space", "", {}, make}), std::invalid_argument);
  EXPECT_THROW(register_horizon_rule({"no_factory", "", {}, nullptr}), std::invalid_argument);
  EXPECT_THROW(register_horizon_rule({"shared_key", "", {{"alpha", 1, 1, 2, true, ""}}, make}),
               std::invalid_argument);
  EXPECT_THROW(register_horizon_rule({"empty_range", "", {{"x", 1, 2, 1, false, ""}}, make}),
               std::invalid_argument);
  EXPECT_THROW(register_horizon_rule({"default_out", "", {{"x", 3, 1, 2, false, ""}}, make}),
               std::invalid_argument);
  EXPECT_EQ(find_horizon_rule("default_out"), nullptr);
}

TEST(HorizonRegistry, APolicyOutsideItsOwnBoundsIsRefused) {
  register_horizon_rule({"test_broken", "capacity below current", {}, [](const HorizonRuleArgs&) {
                           return std::make_unique<CyclingHorizon>(5, 4);
                         }});
  HorizonConfig c;
  c.rule = "test_broken";
  const ParameterError e = error_of(c);
  EXPECT_EQ(e.field(), "rule");
  EXPECT_EQ(e.detail(), "rule 'test_broken' built one with minimum 5, current 5, capacity 4");
}

TEST(MpcControllerOwnPolicy, TheControllerUsesTheGivenPolicyAndSizesForIt) {
  const QuadrotorParams params;
  MpcController c(params, 0.2, MpcConfig{}, std::make_unique<CyclingHorizon>(3, 25), "own");
  EXPECT_EQ(c.preview_length(), 26);  // 1 + capacity 25 samples, beyond the config's maximum 20
  EXPECT_EQ(c.horizon_policy().capacity(), 25);
  const std::vector<Output> preview(26, Output::Constant(0.1));
  std::vector<int> used;
  for (int k = 0; k < 24; ++k)
    used.push_back(c.step(State::Zero(), ReferencePreview(preview)).diagnostics.horizon);
  EXPECT_EQ(used.front(), 4);
  EXPECT_EQ(used[21], 25);
  EXPECT_EQ(used[22], 3);
  c.reset();
  EXPECT_EQ(c.horizon_policy().current(), 3);
}

TEST(MpcControllerOwnPolicy, StepWithAProgramsPolicyIsAllocationFree) {
  const QuadrotorParams params;
  MpcController c(params, 0.2, MpcConfig{}, std::make_unique<CyclingHorizon>(3, 20), "own");
  const std::vector<Output> preview(21, Output::Constant(0.2));
  State x = State::Zero();
  (void)c.step(x, ReferencePreview(preview));
  const test::AllocationCounter counter;
  double checksum = 0.0;
  for (int k = 0; k < 60; ++k) {  // every Np of [3, 20] three times
    x(0) = 0.01 * k;
    checksum += c.step(x, ReferencePreview(preview)).torque.sum();
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(MpcControllerOwnPolicy, APolicyOutsideItsBoundsIsRefusedAtConstruction) {
  const QuadrotorParams params;
  try {
    const MpcController c(params, 0.2, MpcConfig{}, std::make_unique<CyclingHorizon>(0, 5));
    FAIL() << "accepted minimum 0";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "horizon");
    EXPECT_EQ(e.detail(), "got minimum 0, current 0, capacity 5");
  }
}

}  // namespace
}  // namespace afmpc
