// The paper's comparators in E1-E4 keep their whole-run RMSE and E1 settling times: the figures
// below are those of the report before the `metrics:` settings existed (docs/results.md), in
// shortest round-trip form. Adding a transient or changing the settling channels must not move
// them; a change of the controllers or the simulator that does must update them on purpose.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

struct Pinned {
  const char* label;
  std::array<double, 3> rmse;  // phi, theta, psi [rad], whole run
  double settling_s;           // phi ±0.05 rad; -1: never settles
};

struct Experiment {
  const char* file;
  std::vector<Pinned> runs;
};

const Experiment kPinned[] = {
    {"e1_horizon.yaml",
     {{"fuzzy-mpc-Np6", {0.07652767362914993, 0.07728650814187144, 0.09532754018172522}, 0.8},
      {"fuzzy-mpc-Np10", {0.07747095847081578, 0.07801039748602617, 0.09550581828301287}, 0.8},
      {"fuzzy-mpc-Np20", {0.07830422397818877, 0.0787047816159946, 0.09735585931743443}, 0.6000000000000001},
      {"afmpc", {0.07731754144996954, 0.07819957298422271, 0.09600691028894809}, 0.8}}},
    {"e2_tracking.yaml",
     {{"pid", {0.04825852504482494, 0.05542744842996371, 0.020660536004860376}, 39.2},
      {"mpc", {0.004106889121004787, 0.0241455808748208, 0.01044605096410538}, 0.0},
      {"afmpc", {0.007409299729380847, 0.024660835015941754, 0.0012041725856431055}, 0.0},
      {"do-afmpc", {0.0074416938131357715, 0.024642711391874406, 0.0012195034921109141}, 0.0}}},
    {"e3_disturbance.yaml",
     {{"pid", {0.05802272552730496, 0.05801502237943304, 0.030595847402494596}, -1},
      {"mpc", {0.09098673598709102, 0.09103630069538513, 0.19407699038595588}, -1},
      {"afmpc", {0.0892358934561618, 0.08706879475158497, 0.1145584998375826}, -1},
      {"do-afmpc", {0.006460352390574135, 0.00634905117752975, 0.004437982313444929}, 0.0}}},
    {"e4_uncertainty.yaml",
     {{"pid", {0.0486032625492512, 0.05464920240725325, 0.020953910344816702}, 39.2},
      {"mpc", {0.00422491661043704, 0.023716597756272516, 0.010484324595943395}, 0.0},
      {"afmpc", {0.007370670190933313, 0.024288062473419872, 0.0013307674000681393}, 0.0},
      {"do-afmpc", {0.007335680632939306, 0.02420454924688598, 0.0012343427139153993}, 0.0}}},
};

// Relative 1e-12: the same code on another compiler may round differently in the last bits; any
// change of behaviour moves these figures by far more.
void expect_close(double got, double pinned, const std::string& what) {
  EXPECT_NEAR(got, pinned, 1e-12 * pinned) << what;
}

TEST(WholeRunMetrics, ThePapersComparatorsKeepTheirWholeRunRmseAndSettlingTimes) {
  for (const Experiment& e : kPinned) {
    const Scenario scenario = io::load_scenario(std::string(AFMPC_SOURCE_DIR) + "/scenarios/" + e.file);
    std::vector<std::string> labels;
    for (const Pinned& p : e.runs) labels.emplace_back(p.label);
    const std::vector<io::RunRecord> runs = run_scenario(scenario, labels);
    ASSERT_EQ(runs.size(), e.runs.size()) << e.file;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Pinned& p = e.runs[i];
      const RunMetrics& m = runs[i].metrics;
      const std::string what = std::string(e.file) + " " + p.label;
      ASSERT_EQ(runs[i].spec->label, p.label) << what;
      for (int c = 0; c < 3; ++c)
        expect_close(m.rmse(c), p.rmse[static_cast<std::size_t>(c)], what + " channel " + std::to_string(c));
      EXPECT_EQ(m.settling.settled, p.settling_s >= 0.0) << what;
      if (p.settling_s >= 0.0) {
        EXPECT_NEAR(m.settling.time_s, p.settling_s, 1e-9) << what;
      }
    }
  }
}

TEST(WholeRunMetrics, TheMetricsSettingsChangeNeitherTheRunNorItsWholeRunRmse) {
  const std::string file = std::string(AFMPC_SOURCE_DIR) + "/scenarios/e2_tracking.yaml";
  const Scenario plain = io::load_scenario(file, {io::parse_override("metrics.transient_s=0")});
  const Scenario cut = io::load_scenario(file, {io::parse_override("metrics.transient_s=7.4"),
                                                io::parse_override("metrics.settling.channels=[theta, psi]"),
                                                io::parse_override("metrics.settling.band_rad=0.01")});
  const io::RunRecord a = run_scenario(plain, {"do-afmpc"}).front();
  const io::RunRecord b = run_scenario(cut, {"do-afmpc"}).front();
  EXPECT_EQ(a.metrics.rmse, b.metrics.rmse);  // bit for bit
  EXPECT_EQ(a.metrics.rmse_after_transient, a.metrics.rmse);
  EXPECT_NE(b.metrics.rmse_after_transient, b.metrics.rmse);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) ASSERT_EQ(a.trajectory[k].x, b.trajectory[k].x) << k;
}

}  // namespace
}  // namespace afmpc
