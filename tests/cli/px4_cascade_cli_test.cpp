// `afmpc run` on a scenario with a px4-cascade controller beside pid: PX4's default gains at
// 250 Hz on the paper's vehicle settle a 0.2 rad roll step (docs/px4-cascade.md), the resolved
// scenario spells out the px4 block, and `--set controllers[i].px4.<key>` reaches the entry.
#include <cmath>
#include <sstream>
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

/// The columns of the last row of a trajectory CSV, by the header's names.
double last_value(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<std::string> names, values;
  std::string cell;
  for (std::istringstream h(header); std::getline(h, cell, ',');) names.push_back(cell);
  for (std::istringstream v(last); std::getline(v, cell, ',');) values.push_back(cell);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    if (names[i] == column) return std::stod(values[i]);
  }
  ADD_FAILURE() << "no column " << column << " in " << header;
  return std::nan("");
}

TEST_F(Px4CascadeCli, PX4DefaultsAt250HzSettleARollStepOfThePapersVehicle) {
  write("px4.yaml", kScenario);
  const Outcome o = run("run px4.yaml --out o --no-plot");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("px4-cascade"), std::string::npos) << o.out;
  const std::string csv = read_text(dir_ / "o" / "px4-cascade.csv");
  const double error = last_value(csv, "r_phi") - last_value(csv, "phi");
  // Settled: within 10 % of the step (0.02 rad) at t = 2 s, 1.8 s after it.
  EXPECT_LT(std::abs(error), 0.02) << "phi error at the end " << error << " rad";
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
  const Outcome o = run("run px4.yaml --set 'controllers[1].px4.roll_p=5' --set 'px4.d_term_cutoff_hz=off' "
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
