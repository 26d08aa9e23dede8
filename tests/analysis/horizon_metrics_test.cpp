// The Np trajectory's statistics on hand-made sequences (exact counts) and on the paper's rule.
#include "afmpc/analysis/horizon_metrics.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/horizon_policy.hpp"

namespace afmpc {
namespace {

HorizonStats stats_of(const std::vector<int>& np) {
  const std::optional<HorizonStats> s = horizon_stats(np);
  EXPECT_TRUE(s.has_value());
  return s.value_or(HorizonStats{});
}

TEST(HorizonStats, CountsChangesAndReversalsExactly) {
  // 10 -> 9 -> 8 (down, down), -> 9 (turns up), -> 8 (turns down), -> 9 (turns up).
  const HorizonStats s = stats_of({10, 9, 8, 9, 8, 9});
  EXPECT_EQ(s.steps, 6);
  EXPECT_EQ(s.changes, 5);
  EXPECT_EQ(s.reversals, 3);
  EXPECT_DOUBLE_EQ(s.reversal_share, 3.0 / 5.0);
  EXPECT_EQ(s.minimum, 8);
  EXPECT_EQ(s.maximum, 10);
  EXPECT_DOUBLE_EQ(s.mean, 53.0 / 6.0);
}

TEST(HorizonStats, AHoldBetweenMovesDoesNotHideAReversal) {
  // Up 3 -> 4, held, then down 4 -> 3: one reversal over four transitions.
  const HorizonStats s = stats_of({3, 3, 4, 4, 3});
  EXPECT_EQ(s.changes, 2);
  EXPECT_EQ(s.reversals, 1);
  EXPECT_DOUBLE_EQ(s.reversal_share, 0.25);
}

TEST(HorizonStats, MonotoneAndConstantSequencesNeverReverse) {
  EXPECT_EQ(stats_of({3, 4, 6, 6, 20}).reversals, 0);
  EXPECT_EQ(stats_of({3, 4, 6, 6, 20}).changes, 3);
  const HorizonStats fixed = stats_of({10, 10, 10});
  EXPECT_EQ(fixed.changes, 0);
  EXPECT_EQ(fixed.reversal_share, 0.0);
  EXPECT_EQ(stats_of({7}).reversal_share, 0.0);  // no transition
}

TEST(HorizonStats, StepsWithoutAQpAreSkipped) {
  // Np = 0: no QP ran (a fault step); the sequence is 5, 6, 5.
  const HorizonStats s = stats_of({0, 5, 0, 6, 5});
  EXPECT_EQ(s.steps, 3);
  EXPECT_EQ(s.reversals, 1);
  EXPECT_DOUBLE_EQ(s.reversal_share, 0.5);
  EXPECT_DOUBLE_EQ(s.mean, 16.0 / 3.0);
  EXPECT_FALSE(horizon_stats(std::vector<int>{0, 0}).has_value());
  EXPECT_FALSE(horizon_stats(std::vector<int>{}).has_value());
}

TEST(HorizonStats, ThePapersRuleReversesOnEveryCrossingOfItsThreshold) {
  // GIVEN the paper's rule (§3.2) and an error alternating about its threshold
  AdaptiveHorizon rule(10, 3, 20, 0.01, 1, false);
  std::vector<int> np;
  for (int k = 0; k < 41; ++k) np.push_back(rule.update(k % 2 == 0 ? 0.02 : 0.0));
  // THEN every transition after the first turns back: 39 of 40
  const HorizonStats s = stats_of(np);
  EXPECT_EQ(s.changes, 40);
  EXPECT_EQ(s.reversals, 39);
  EXPECT_DOUBLE_EQ(s.reversal_share, 39.0 / 40.0);
}

TEST(HorizonStats, MetricsJsonCarriesTheStatisticsOfTheNpColumn) {
  Trajectory t;
  t.sample_time_s = 0.2;
  const std::vector<int> np = {10, 9, 8, 9, 8, 9};
  const std::vector<int> iterations = {1, 2, 3, 4, 5, 30};
  for (std::size_t k = 0; k < np.size(); ++k) {
    TrajectorySample s;
    s.t_s = 0.2 * static_cast<double>(k);
    s.diagnostics.horizon = np[k];
    s.diagnostics.solve_status = SolveStatus::optimal;
    s.diagnostics.qp_iterations = iterations[k];
    t.samples.push_back(s);
  }
  ControllerSpec spec;
  spec.label = "hand";
  spec.type = "afmpc";
  io::RunRecord run{&spec, t, compute_metrics(t, input_bounds(QuadrotorParams{}))};
  const nlohmann::json j = nlohmann::json::parse(io::run_metrics_json(run));
  EXPECT_EQ(j["horizon"]["reversals"], 3);
  EXPECT_EQ(j["horizon"]["changes"], 5);
  EXPECT_DOUBLE_EQ(j["horizon"]["reversal_share"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(j["horizon"]["mean"].get<double>(), 53.0 / 6.0);
  EXPECT_DOUBLE_EQ(j["qp_iterations"]["mean"].get<double>(), 45.0 / 6.0);
  EXPECT_EQ(j["qp_iterations"]["p99"], 30);  // nearest rank: the ceil(0.99 * 6) = 6th smallest
  EXPECT_EQ(j["qp_iterations"]["max"], 30);
}

}  // namespace
}  // namespace afmpc
