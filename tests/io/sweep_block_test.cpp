// The scenario file's `sweep` block (docs/scenario-format.md "sweep"): what is read, located
// errors with their exact messages, and the resolved-scenario round trip.
#include <gtest/gtest.h>

#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "scenario_error.hpp"

namespace afmpc::io {
namespace {

const std::string kHead = "name: t\nduration_s: 1\ncontrollers: [pid, mpc]\n";

TEST(SweepBlock, ReadsGridAndRandom) {
  const Scenario s = parse_scenario(kHead +
                                        "sweep:\n"
                                        "  grid:\n"
                                        "    - {key: mpc.horizon.initial, values: [5, 10]}\n"
                                        "    - {key: mpc.output_weight, values: [[1, 1, 1], [2, 2, 1]]}\n"
                                        "  random:\n"
                                        "    count: 3\n"
                                        "    seed: 9\n"
                                        "    ranges: [{key: pid.closed_loop_pole, min: 0.4, max: 0.8}]\n",
                                    "test.yaml");
  ASSERT_EQ(s.sweep.grid.size(), 2u);
  EXPECT_EQ(s.sweep.grid[0].values, (std::vector<std::string>{"5", "10"}));
  EXPECT_EQ(s.sweep.grid[1].values, (std::vector<std::string>{"[1, 1, 1]", "[2, 2, 1]"}));
  EXPECT_EQ(s.sweep.grid[0].value_locations[1], "test.yaml:6:46: sweep.grid[0].values[1]");
  EXPECT_EQ(s.sweep.random_count, 3);
  EXPECT_EQ(s.sweep.random_seed, 9u);
  EXPECT_EQ(s.sweep.setting_count(), 2 * 2 * 3);
  // The resolved file reads back to the same block.
  const Scenario back = parse_scenario(scenario_to_yaml(s), "resolved.yaml");
  EXPECT_EQ(back.sweep.keys(), s.sweep.keys());
  EXPECT_EQ(back.sweep.grid[1].values, s.sweep.grid[1].values);
  EXPECT_EQ(back.sweep.random_count, 3);
  EXPECT_EQ(back.sweep.random_seed, 9u);
  EXPECT_EQ(back.sweep.random[0].max, 0.8);
  EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(s));
}

TEST(SweepBlock, ExactErrors) {
  EXPECT_EQ(error_of(kHead + "sweep: {}\n"),
            "test.yaml:4:8: sweep: expected grid, random or both (docs/scenario-format.md \"sweep\")");
  EXPECT_EQ(error_of(kHead + "sweep: {grid: [{key: mpc.horizon.initial, values: []}]}\n"),
            "test.yaml:4:51: sweep.grid[0].values: the list is empty (allowed: at least one value)");
  EXPECT_EQ(error_of(kHead + "sweep: {grid: [{key: 'mpc..x', values: [1]}]}\n"),
            "test.yaml:4:22: sweep.grid[0].key: 'mpc..x' is not a key path (a dotted path like "
            "mpc.horizon.initial or controllers[1].label)");
  EXPECT_EQ(error_of(kHead + "sweep: {grid: [{key: sweep.grid, values: [1]}]}\n"),
            "test.yaml:4:22: sweep.grid[0].key: a sweep cannot vary its own block");
  EXPECT_EQ(error_of(kHead + "sweep: {grid: [{key: a, valeus: [1]}]}\n"),
            "test.yaml:4:25: sweep.grid[0].valeus: unknown key 'valeus' (allowed: key, values); did you mean "
            "'values'?");
  EXPECT_EQ(error_of(kHead + "sweep: {random: {ranges: [{key: a, min: 0, max: 1}]}}\n"),
            "test.yaml: sweep.random.count: missing required key");
  EXPECT_EQ(error_of(kHead + "sweep: {random: {count: 0, ranges: [{key: a, min: 0, max: 1}]}}\n"),
            "test.yaml:4:25: sweep.random.count: out of range: got 0 (allowed: 1 .. 100000)");
  EXPECT_EQ(error_of(kHead + "sweep: {random: {count: 2, ranges: [{key: a, min: 2, max: 1}]}}\n"),
            "test.yaml:4:59: sweep.random.ranges[0].max: got 1 (allowed: >= min (2))");
  EXPECT_EQ(error_of(kHead + "sweep: {grid: {key: a}}\n"),
            "test.yaml:4:15: sweep.grid: expected a list of {key, values} axes");
}

}  // namespace
}  // namespace afmpc::io
