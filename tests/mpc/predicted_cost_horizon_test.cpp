// The predicted-cost rule (docs/horizon-policies.md, `predicted_cost`): its candidates, its choice
// on analytic costs, and, in the controller, that the probe's QPs leave the step's own result
// unchanged and that J*(Np) has the properties the rule's normalisation relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/horizon_rules.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

/// A probe with a given cost function J(c), counting its calls.
class FakeProbe final : public HorizonCostProbe {
 public:
  explicit FakeProbe(double (*cost)(int)) : cost_(cost) {}
  Real optimal_cost(int np) noexcept override {
    ++calls;
    return cost_(np);
  }
  int calls = 0;

 private:
  double (*cost_)(int);
};

std::vector<int> candidates_of(int minimum, int maximum, int count) {
  const PredictedCostHorizon p(minimum, minimum, maximum, count, 0.0);
  return {p.candidates().begin(), p.candidates().end()};
}

TEST(PredictedCostHorizon, CandidatesAreSpreadEvenlyOverTheBoundsEachOnce) {
  EXPECT_EQ(candidates_of(3, 10, 3), (std::vector<int>{3, 7, 10}));  // 3 + round(3.5 i)
  EXPECT_EQ(candidates_of(1, 20, 4), (std::vector<int>{1, 7, 14, 20}));
  EXPECT_EQ(candidates_of(3, 4, 5), (std::vector<int>{3, 4}));  // more candidates than horizons
  EXPECT_EQ(candidates_of(5, 5, 2), (std::vector<int>{5}));
}

TEST(PredictedCostHorizon, ChoosesTheLeastMeanStageCostPlusPenalty) {
  // J(c) = c ((c - 6)^2 + 1), so J/c = (c - 6)^2 + 1: 10, 2, 17 at the candidates 3, 7, 10.
  auto cost = [](int c) { return c * ((c - 6.0) * (c - 6.0) + 1.0); };
  FakeProbe probe(cost);
  PredictedCostHorizon free(10, 3, 10, 3, 0.0);
  EXPECT_EQ(free.update(0.1, probe), 7);
  EXPECT_EQ(probe.calls, 3);
  PredictedCostHorizon light(10, 3, 10, 3, 1.0);  // 13, 9, 27
  EXPECT_EQ(light.update(0.1, probe), 7);
  PredictedCostHorizon heavy(10, 3, 10, 3, 3.0);  // 19, 23, 47
  EXPECT_EQ(heavy.update(0.1, probe), 3);
}

TEST(PredictedCostHorizon, TiesGoShortAndNoInformationHoldsNp) {
  FakeProbe equal([](int c) { return 2.0 * c; });  // J/c = 2 for every candidate
  PredictedCostHorizon p(10, 3, 10, 3, 0.0);
  EXPECT_EQ(p.update(0.1, equal), 3);
  FakeProbe unsolved([](int) { return std::numeric_limits<double>::infinity(); });
  PredictedCostHorizon q(7, 3, 10, 3, 0.0);
  EXPECT_EQ(q.update(0.1, unsolved), 7);
  FakeProbe never([](int) { return 0.0; });
  EXPECT_EQ(q.update(std::nan(""), never), 7);
  EXPECT_EQ(never.calls, 0);
  EXPECT_EQ(q.update(0.1), 7);  // without a probe it holds
  EXPECT_TRUE(q.compares_costs());
  p.reset();
  EXPECT_EQ(p.current(), 10);
}

TEST(PredictedCostHorizon, RefusesBadSettingsNamingTheField) {
  auto field_of = [](int count, double penalty) {
    try {
      PredictedCostHorizon(3, 3, 10, count, penalty);
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(field_of(1, 0.0), "candidate_count");
  EXPECT_EQ(field_of(17, 0.0), "candidate_count");
  EXPECT_EQ(field_of(3, -1.0), "compute_penalty");
  EXPECT_EQ(field_of(3, std::numeric_limits<double>::infinity()), "compute_penalty");
  EXPECT_EQ(field_of(16, 1e6), "accepted");
}

/// Probes every Np of [lo, hi], records J*(Np), then uses the fixed `np`.
class ProbeAllThenFixed final : public HorizonPolicy {
 public:
  ProbeAllThenFixed(int np, int lo, int hi) : np_(np), lo_(lo), hi_(hi) {}
  int update(double) noexcept override { return np_; }
  [[nodiscard]] bool compares_costs() const noexcept override { return true; }
  int update(double, HorizonCostProbe& probe) noexcept override {
    for (int c = lo_; c <= hi_; ++c) costs[static_cast<std::size_t>(c - lo_)] = probe.optimal_cost(c);
    return np_;
  }
  void reset() noexcept override {}
  [[nodiscard]] int current() const noexcept override { return np_; }
  [[nodiscard]] int capacity() const noexcept override { return hi_; }
  [[nodiscard]] int minimum() const noexcept override { return lo_; }
  std::array<double, 32> costs{};

 private:
  int np_, lo_, hi_;
};

/// Seeded states spanning the attitude box and fast rates, so that bounds become active.
State state_at(int k) {
  State x;
  for (int i = 0; i < kStateDim; ++i) x(i) = (i % 2 == 0 ? 0.5 : 2.0) * std::sin(0.7 * k + 1.3 * i);
  return x;
}

TEST(PredictedCostProbe, ProbingLeavesTheStepsResultAndItsCostsBehaveAsTheRuleAssumes) {
  const QuadrotorParams params;
  MpcConfig config;  // T-S model, Nc = 3
  config.horizon.rule = "fixed";
  config.horizon.initial = 6;
  auto owned = std::make_unique<ProbeAllThenFixed>(6, 3, 12);
  const ProbeAllThenFixed& probing_policy = *owned;
  MpcController probing(params, 0.2, config, std::move(owned), "probing");
  MpcController fixed(params, 0.2, config, "fixed");
  const std::vector<Output> preview(13, Output(0.2, -0.1, 0.3));
  for (int k = 0; k < 40; ++k) {
    const Command a = probing.step(state_at(k), ReferencePreview(preview));
    const Command b = fixed.step(state_at(k), ReferencePreview(preview));
    ASSERT_EQ(a.diagnostics.horizon, 6);
    // The same QP, solved after other QPs: equal within the solver's tolerance (warm starts differ).
    EXPECT_LT((a.torque - b.torque).lpNorm<Eigen::Infinity>(), 1e-9) << "k = " << k;
    // J*(Np) >= 0 and non-decreasing in Np >= Nc: a longer sum of non-negative stage costs over
    // the same decision and constraints.
    for (int c = 3; c <= 12; ++c) {
      const double j = probing_policy.costs[static_cast<std::size_t>(c - 3)];
      ASSERT_TRUE(std::isfinite(j)) << "k = " << k << ", Np = " << c;
      EXPECT_GE(j, 0.0);
      if (c > 3) {
        EXPECT_GE(j, probing_policy.costs[static_cast<std::size_t>(c - 4)] * (1.0 - 1e-12));
      }
    }
  }
}

TEST(PredictedCostProbe, TheRuleInTheControllerIsAllocationFreeAndUsesItsCandidates) {
  const QuadrotorParams params;
  MpcConfig config;
  config.horizon.rule = "predicted_cost";
  config.horizon.initial = 3;
  config.horizon.minimum = 3;
  config.horizon.maximum = 10;
  config.horizon.set_parameter("candidate_count", 3);
  MpcController c(params, 0.2, config, "predicted");
  const std::vector<Output> preview(11, Output(0.2, -0.1, 0.3));
  (void)c.step(state_at(0), ReferencePreview(preview));
  std::vector<int> used;
  used.reserve(40);
  const test::AllocationCounter counter;
  for (int k = 1; k <= 40; ++k)
    used.push_back(c.step(state_at(k), ReferencePreview(preview)).diagnostics.horizon);
  EXPECT_EQ(counter.allocations(), 0u);
  for (const int np : used) EXPECT_TRUE(np == 3 || np == 7 || np == 10) << np;
  // The seeded states move the least-cost candidate: every candidate is chosen at some step.
  for (const int candidate : {3, 7, 10})
    EXPECT_NE(std::count(used.begin(), used.end(), candidate), 0) << candidate;
}

}  // namespace
}  // namespace afmpc
