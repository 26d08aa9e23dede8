// Numbers as text: format_number is the shortest text that reads back to the bitwise same
// double, and the resolved scenario YAML uses it, so it reads back to the same runs.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

double read_back(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(ec, std::errc()) << text;
  EXPECT_EQ(end, text.data() + text.size()) << text;
  EXPECT_EQ(bits(std::strtod(text.c_str(), nullptr)), bits(value)) << "strtod disagrees on " << text;
  return value;
}

/// No other text that reads back to `value` is shorter: `text` is at most as long as printf's
/// "%.<p>g" with the fewest digits p that reads back (to_chars also takes the shorter of the
/// fixed and scientific forms: 40 rather than 4e+01).
void expect_shortest(double value, const std::string& text) {
  char shortest[400];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(shortest, sizeof shortest, "%.*g", digits, value);
    if (bits(std::strtod(shortest, nullptr)) == bits(value)) break;
  }
  EXPECT_LE(text.size(), std::string(shortest).size()) << text << " is longer than " << shortest;
}

TEST(FormatNumber, TrickyDoublesPrintShortestAndReadBackBitwise) {
  const std::pair<double, const char*> grid[] = {
      {0.1, "0.1"},
      {0.2, "0.2"},
      {0.1 + 0.2, "0.30000000000000004"},
      {1.0 / 3.0, "0.3333333333333333"},
      {2.0 / 3.0, "0.6666666666666666"},
      {5e-324, "5e-324"},                                    // the smallest subnormal
      {2.2250738585072014e-308, "2.2250738585072014e-308"},  // the smallest normal
      {1.7976931348623157e308, "1.7976931348623157e+308"},   // the largest double
      {-0.0, "-0"},
      {0.0, "0"},
      {40.0, "40"},
      {-0.029, "-0.029"},
      {1e6, "1e+06"},
      {1e23, "1e+23"},
      {9007199254740993.0, "9007199254740992"},  // 2^53 + 1 rounds to 2^53
      {1.5707963267948966, "1.5707963267948966"},
  };
  for (const auto& [value, expected] : grid) {
    const std::string text = format_number(value);
    EXPECT_EQ(text, expected);
    EXPECT_EQ(bits(read_back(text)), bits(value)) << text;
    expect_shortest(value, text);
  }
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatNumber, RandomBitPatternsReadBackBitwiseAndAreShortest) {
  std::mt19937_64 generator(20240613);
  for (int i = 0; i < 20000; ++i) {
    const double value = std::bit_cast<double>(generator());
    if (!std::isfinite(value)) continue;
    const std::string text = format_number(value);
    ASSERT_EQ(bits(read_back(text)), bits(value)) << text;
    expect_shortest(value, text);
  }
}

const std::string kScenarios = std::string(AFMPC_SOURCE_DIR) + "/scenarios/";

TEST(ResolvedYaml, WritesTheShortestNumbers) {
  const std::string yaml = io::scenario_to_yaml(io::load_scenario(kScenarios + "e2_tracking.yaml"));
  EXPECT_NE(yaml.find("\nsample_time_s: 0.2\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("\nintegration_step_s: 0.001\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("0000000000"), std::string::npos) << "a 17-digit number is left:\n" << yaml;
}

TEST(ResolvedYaml, TrickyValuesReadBackBitwise) {
  Scenario s = io::load_scenario(kScenarios + "e2_tracking.yaml");
  // (A disturbance sums to at most 1e6 N m: the largest double is in the grid above.)
  const double values[] = {0.1, 1.0 / 3.0, 5e-324, 123456.78901234567, -0.0, -1e-300};
  ScalarSignal signal;
  for (double v : values) signal.terms.push_back({SignalTerm::Kind::constant, v});
  s.disturbance.channels[0] = signal;
  s.initial_state << 1.0 / 3.0, -0.0, 0.1, 5e-324, 0.7, -2.0 / 3.0;
  const Scenario again = io::parse_scenario(io::scenario_to_yaml(s), "resolved.yaml");
  ASSERT_EQ(again.disturbance.channels[0].terms.size(), std::size(values));
  for (std::size_t i = 0; i < std::size(values); ++i)
    EXPECT_EQ(bits(again.disturbance.channels[0].terms[i].value), bits(values[i])) << values[i];
  for (int i = 0; i < kStateDim; ++i) EXPECT_EQ(bits(again.initial_state(i)), bits(s.initial_state(i))) << i;
}

TEST(ResolvedYaml, ReloadedE2GivesTheSameRuns) {
  const Scenario s = io::load_scenario(kScenarios + "e2_tracking.yaml", {io::parse_override("duration_s=4")});
  const Scenario again = io::parse_scenario(io::scenario_to_yaml(s), "resolved.yaml");
  const std::vector<io::RunRecord> a = run_scenario(s);
  const std::vector<io::RunRecord> b = run_scenario(again);
  EXPECT_EQ(io::scenario_metrics_json(again, b), io::scenario_metrics_json(s, a));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::ostringstream csv_a, csv_b;
    io::write_trajectory_csv(csv_a, a[i].trajectory);
    io::write_trajectory_csv(csv_b, b[i].trajectory);
    EXPECT_EQ(csv_b.str(), csv_a.str()) << a[i].spec->label;
  }
}

}  // namespace
}  // namespace afmpc
