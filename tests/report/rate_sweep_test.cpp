// DO-AFMPC configured in seconds means the same controller at every loop rate
// (scenarios/rates/e2_rate_sweep.yaml, docs/flight-rates.md "Rate sweep"): at 100 Hz its E2 yaw
// RMSE stays within a small factor of its 5 Hz value, while the same settings counted in
// samples (the E-suite's do-afmpc) degrade by two orders of magnitude.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

constexpr int kPsi = 2;

/// psi's whole-run RMSE [rad] of `label` in the rate-sweep E2 at sample time ts.
double psi_rmse(const std::string& label, const std::string& ts) {
  const Scenario s = io::load_scenario(AFMPC_SOURCE_DIR "/scenarios/rates/e2_rate_sweep.yaml",
                                       {io::parse_override("sample_time_s=" + ts)});
  const std::vector<io::RunRecord> runs = run_scenario(s, {label});
  return runs.at(0).metrics.rmse(kPsi);
}

TEST(RateSweep, DoAfmpcInSecondsKeepsItsE2YawRmseAt100Hz) {
  const double at_5hz = psi_rmse("do-afmpc-seconds", "0.2");
  const double at_100hz = psi_rmse("do-afmpc-seconds", "0.01");
  // At 5 Hz the seconds are the E-suite's counts: the same controller as E2's do-afmpc, but for the
  // observer's lambda = exp(-ts / tau), 0.5 to the last bits.
  EXPECT_NEAR(at_5hz, psi_rmse("do-afmpc", "0.2"), 1e-9 * at_5hz);
  // Measured 0.00122 and 0.00138 rad (docs/flight-rates.md): within a factor 1.5.
  EXPECT_LT(at_100hz, 1.5 * at_5hz) << at_100hz << " against " << at_5hz;
  // The same settings in samples cover 0.03-0.2 s at 100 Hz: more than 50 times worse (0.206).
  EXPECT_GT(psi_rmse("do-afmpc", "0.01"), 50.0 * at_5hz);
}

TEST(RateSweep, TheSweepFilesAreTheirExperimentsWithTheirControllersAtEveryRate) {
  for (const auto& [sweep_file, experiment, rates] :
       {std::tuple{"rates/e2_rate_sweep.yaml", "e2_tracking.yaml", 5u},
        std::tuple{"rates/f2_rate_sweep.yaml", "flight/f2_tracking.yaml", 4u}}) {
    const std::string dir = AFMPC_SOURCE_DIR "/scenarios/";
    Scenario a = io::load_scenario(dir + sweep_file);
    Scenario b = io::load_scenario(dir + experiment);
    ASSERT_EQ(a.sweep.grid.size(), 1u) << sweep_file;
    EXPECT_EQ(a.sweep.grid[0].key, "sample_time_s") << sweep_file;
    EXPECT_EQ(a.sweep.grid[0].values.size(), rates) << sweep_file;
    // Everything but the name, the controllers, the sweep and (E2) the paper's table is the experiment's.
    a.controllers = b.controllers = {};
    a.name = b.name = a.description = b.description = "";
    a.paper_experiment = b.paper_experiment = "";
    a.sweep = b.sweep = {};
    a.sample_time_s = b.sample_time_s;
    EXPECT_EQ(io::scenario_to_yaml(a), io::scenario_to_yaml(b)) << sweep_file;
  }
}

}  // namespace
}  // namespace afmpc
