// `afmpc run` on a scenario with a px4-cascade controller beside pid: PX4's default gains at
// 250 Hz on the paper's vehicle settle a 0.2 rad roll step (docs/px4-cascade.md), the resolved
// scenario spells out the px4 block, and `--set controllers[i].px4.<key>` reaches the entry.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace afmpc::cli_test {
namespace {

using Px4CascadeCli = CliFixture;

// 250 Hz attitude loop, plant RK4 at 2 kHz, a 0.2 rad roll step at 0.2 s, 2 s in all.
const std::string kScenario =
    "name: px4 roll step\n"
    "sample_time_s: 0.004\n"
    "integration_step_s: 0.0005\n"
    "duration_s: 2\n"
    "reference: {phi: {step: {time_s: 0.2, value: 0.2}}}\n"
    "controllers: [pid, px4-cascade]\n";

/// The largest |r_phi - phi| of a trajectory CSV over the rows with t_s >= `from_s`.
double largest_roll_error_from(const std::string& csv, double from_s) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t t = column("t_s"), phi = column("phi"), r_phi = column("r_phi");
  EXPECT_LT(std::max({t, phi, r_phi}), names.size()) << line;
  double largest = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> values;  // some columns are not numbers (qp_status)
    for (std::istringstream v(line); std::getline(v, cell, ',');) values.push_back(cell);
    if (values.size() <= std::max({t, phi, r_phi}) || std::stod(values[t]) < from_s) continue;
    largest = std::max(largest, std::abs(std::stod(values[r_phi]) - std::stod(values[phi])));
    ++rows;
  }
  EXPECT_GT(rows, 0);
  return largest;
}

TEST_F(Px4CascadeCli, PX4DefaultsAt250HzSettleARollStepOfThePapersVehicle) {
  write("px4.yaml", kScenario);
  const Outcome o = run("run px4.yaml --out o --no-plot");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("px4-cascade"), std::string::npos) << o.out;
  const std::string csv = read_text(dir_ / "o" / "px4-cascade.csv");
  // Settled: within 10 % of the step (0.02 rad) over the last 0.25 s of the run (measured: inside
  // from t = 1.66 s, 0.013 rad at 2 s, after a 37 % overshoot; docs/px4-cascade.md).
  EXPECT_LT(largest_roll_error_from(csv, 1.75), 0.02);
  EXPECT_TRUE(fs::exists(dir_ / "o" / "pid.csv"));
  const std::string resolved = read_text(dir_ / "o" / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("  - type: px4-cascade\n    label: \"px4-cascade\"\n    px4:\n      roll_p: 6.5\n"),
            std::string::npos)
      << resolved;
  // The resolved file runs again to the same trajectory.
  const Outcome again = run("run o/scenario.resolved.yaml --out o2 --no-plot");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_text(dir_ / "o2" / "px4-cascade.csv"), csv);
}

TEST_F(Px4CascadeCli, SetReachesTheSettingsOfAScalarPx4Entry) {
  write("px4.yaml", kScenario);
  const Outcome o =
      run("run px4.yaml --set 'controllers[1].px4.roll_p=5' --set 'px4.d_term_cutoff_hz=off' "
          "--controller px4-cascade --out o --no-plot");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string resolved = read_text(dir_ / "o" / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("      roll_p: 5\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("      d_term_cutoff_hz: off\n"), std::string::npos) << resolved;
  const Outcome bad = run("run px4.yaml --set 'controllers[1].px4.roll_p=-1' --out o2 --no-plot");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err,
            "afmpc: --set controllers[1].px4.roll_p: controllers[1].px4.roll_p: got -1 (allowed: [0, 1e6]) "
            "(controller 'px4-cascade')\n");
}

}  // namespace
}  // namespace afmpc::cli_test
