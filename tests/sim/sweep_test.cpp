// The settings of a sweep block (include/afmpc/sim/sweep.hpp): how many, each grid combination
// exactly once, random values in range and depending only on (seed, index), and validation.
#include "afmpc/sim/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

SweepConfig grid_3_by_2() {
  SweepConfig c;
  c.grid.push_back({"mpc.horizon.initial", {"5", "10", "20"}, {"a", "b", "c"}});
  c.grid.push_back({"mpc.fuzzy.discretisation", {"zoh", "euler"}, {"d", "e"}});
  return c;
}

std::string key_of(const SweepSetting& s) {
  std::string out;
  for (const SweepAssignment& a : s) out.append(a.key).append("=").append(a.value).append(";");
  return out;
}

std::string validation_error(const SweepConfig& c) {
  try {
    c.validate();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSettings, TheGridIsEveryCombinationOnceFirstAxisSlowest) {
  SweepConfig c = grid_3_by_2();
  c.random_count = 4;
  c.random.push_back({"pid.closed_loop_pole", 0.4, 0.8, false, false, "f"});
  ASSERT_EQ(c.setting_count(), 3 * 2 * 4);
  std::set<std::string> grid_points;
  for (long s = 0; s < c.setting_count(); ++s) {
    const SweepSetting setting = make_setting(c, 1, s);
    ASSERT_EQ(setting.size(), 3u);
    EXPECT_EQ(setting[0].value, c.grid[0].values[static_cast<std::size_t>(s / 8)]);
    EXPECT_EQ(setting[1].value, c.grid[1].values[static_cast<std::size_t>(s / 4 % 2)]);
    grid_points.insert(setting[0].value + "," + setting[1].value);
  }
  EXPECT_EQ(grid_points.size(), 6u);
  EXPECT_EQ(c.keys(), (std::vector<std::string>{"mpc.horizon.initial", "mpc.fuzzy.discretisation",
                                                "pid.closed_loop_pole"}));
}

TEST(SweepSettings, RandomValuesDependOnlyOnSeedAndIndexAndStayInRange) {
  SweepConfig small;
  small.random_count = 5;
  small.random.push_back({"mpc.input_weight[0]", 1e-3, 10, true, false, "a"});
  small.random.push_back({"mpc.horizon.initial", 3.2, 17.9, false, true, "b"});
  SweepConfig large = small;
  large.random_count = 50;
  std::set<std::string> distinct;
  for (long s = 0; s < large.random_count; ++s) {
    const SweepSetting setting = make_setting(large, 42, s);
    if (s < small.random_count) {
      EXPECT_EQ(key_of(setting), key_of(make_setting(small, 42, s)));
    }
    EXPECT_EQ(key_of(setting), key_of(make_setting(large, 42, s)));  // repeatable
    const double weight = std::stod(setting[0].value);
    EXPECT_GE(weight, 1e-3);
    EXPECT_LE(weight, 10.0);
    const long horizon = std::stol(setting[1].value);
    EXPECT_EQ(std::to_string(horizon), setting[1].value);  // an integer, written as one
    EXPECT_GE(horizon, 4);
    EXPECT_LE(horizon, 17);
    distinct.insert(key_of(setting));
  }
  EXPECT_EQ(distinct.size(), 50u);
  EXPECT_NE(key_of(make_setting(large, 42, 0)), key_of(make_setting(large, 43, 0)));
}

TEST(SweepSettings, LogRangesCoverTheDecadesEvenly) {
  const SweepRange r{"k", 1e-3, 1e3, true, false, ""};
  EXPECT_EQ(sweep_value(r, 0.0), "0.001");
  EXPECT_EQ(std::stod(sweep_value(r, 0.5)), std::stod(sweep_value(r, 0.5)));
  EXPECT_NEAR(std::stod(sweep_value(r, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(std::stod(sweep_value(r, 0.25)), std::sqrt(1e-3 * 1.0), 1e-12);
}

TEST(SweepValidation, ExactMessages) {
  SweepConfig empty_axis;
  empty_axis.grid.push_back({"mpc.horizon.initial", {}, {}});
  EXPECT_EQ(validation_error(empty_axis), "grid[0].values: the list is empty (allowed: at least one value)");
  SweepConfig twice = grid_3_by_2();
  twice.random_count = 2;
  twice.random.push_back({"mpc.horizon.initial", 1, 2, false, false, ""});
  EXPECT_EQ(validation_error(twice),
            "random.ranges[0].key: 'mpc.horizon.initial' is swept twice (allowed: each key swept once)");
  SweepConfig bad_log;
  bad_log.random_count = 2;
  bad_log.random.push_back({"k", 0, 1, true, false, ""});
  EXPECT_EQ(validation_error(bad_log), "random.ranges[0].min: got 0 (allowed: > 0 (a log range))");
  SweepConfig no_integer;
  no_integer.random_count = 2;
  no_integer.random.push_back({"k", 1.2, 1.8, false, true, ""});
  EXPECT_EQ(
      validation_error(no_integer),
      "random.ranges[0].max: [1.2, 1.8] holds none (allowed: a range holding an integer (integer: true))");
  SweepConfig huge;
  for (int a = 0; a < 6; ++a)
    huge.grid.push_back({std::to_string(a) + ".k", std::vector<std::string>(10, "1"), {}});
  EXPECT_EQ(validation_error(huge),
            "grid: the grid's values times random.count make more than 100000 (allowed: at most 100000 "
            "settings)");
  EXPECT_EQ(validation_error(grid_3_by_2()), "");
}

}  // namespace
}  // namespace afmpc
