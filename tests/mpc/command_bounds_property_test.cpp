// Faults on the real-time path: over 10^5 random (state, reference, command history)
// triples, with NaN/Inf entries mixed in and the QP iteration cap forced to 1 in part of the
// runs, every command of every controller is finite and within the input bounds, and every
// MPC first move u_c respects the rate limit w.r.t. the u_prev the controller used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/sim/controller_factory.hpp"

namespace afmpc {
namespace {

constexpr double kSlack = 1e-9;  // bound / rate-limit tolerance [N m]
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Uniform in [lo, hi) from the top 53 bits (portable across standard libraries).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
bool chance(std::mt19937_64& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }

double non_finite(std::mt19937_64& rng) {
  const double pick = uniform(rng, 0.0, 3.0);
  return pick < 1.0 ? kNan : pick < 2.0 ? kInf : -kInf;
}

State random_state(std::mt19937_64& rng) {
  State x;
  const double angle_span = chance(rng, 0.1) ? 3.0 : 1.0;  // mostly near hover, sometimes far
  const double rate_span = chance(rng, 0.05) ? 1e3 : 5.0;  // occasionally absurd rates
  for (int i = 0; i < kStateDim; ++i)
    x(i) = (i % 2 == 0) ? uniform(rng, -angle_span, angle_span) : uniform(rng, -rate_span, rate_span);
  x(state_index::kTheta) = std::clamp(x(state_index::kTheta), -1.4, 1.4);
  if (chance(rng, 0.03)) x(static_cast<int>(uniform(rng, 0.0, kStateDim))) = non_finite(rng);
  return x;
}

// Every preset and its variants, on the shared settings of the paper's scenarios.
const char* const kScenario = R"(
name: property
duration_s: 1
controllers:
  - pid
  - mpc
  - fuzzy-mpc
  - afmpc
  - do-afmpc
  - {type: do-afmpc, label: do-afmpc-integrated, mpc: {observer: {compensation: integrated}}}
  - {type: do-afmpc, label: do-afmpc-literal, mpc: {observer: {form: literal}}}
  - {type: afmpc, label: afmpc-unbounded, mpc: {horizon: {rule: adaptive_unbounded}}}
  - {type: mpc, label: mpc-cap1, mpc: {max_qp_iterations: 1}}
  - {type: fuzzy-mpc, label: fuzzy-mpc-cap1, mpc: {max_qp_iterations: 1}}
  - {type: afmpc, label: afmpc-cap1, mpc: {max_qp_iterations: 1}}
  - {type: do-afmpc, label: do-afmpc-cap1, mpc: {max_qp_iterations: 1}}
  - {type: do-afmpc, label: do-afmpc-integrated-cap1, mpc: {max_qp_iterations: 1, observer: {compensation: integrated}}}
mpc:
  input_weight: [0.1, 0.1, 0.1]
  control_horizon: 3
  rate_limit_fraction: 0.5
  fuzzy: {phi_points_rad: [-0.5, 0, 0.5], theta_points_rad: [-0.5, 0, 0.5], sigma_rad: 0.25}
  horizon: {initial: 10, minimum: 3, maximum: 20, threshold_rad: 0.01, alpha: 1}
  observer: {lambda: [0.5, 0.5, 0.5], compensation: paper}
)";

constexpr int kTotalSteps = 100000;  // random states over all controllers

struct Tally {
  int steps = 0;
  int non_finite_inputs = 0;
  int qp_not_optimal = 0;
  int rate_checks = 0;
};

TEST(CommandBoundsProperty, EveryCommandIsFiniteBoundedAndRateLimitedUnderRandomHistories) {
  const Scenario scenario = io::parse_scenario(kScenario, "property.yaml");
  const InputBounds bounds = input_bounds(scenario.nominal);
  const int per_controller = kTotalSteps / static_cast<int>(scenario.controllers.size()) + 1;
  Tally total;
  for (std::size_t c = 0; c < scenario.controllers.size(); ++c) {
    const ControllerSpec& spec = scenario.controllers[c];
    std::unique_ptr<Controller> controller = make_controller(spec, scenario);
    const auto* mpc = dynamic_cast<const MpcController*>(controller.get());
    // u_prev of the rate limit: u_c in paper compensation with an observer, else the total u.
    const bool rate_on_optimiser = mpc != nullptr && spec.mpc.observer.has_value() &&
                                   spec.mpc.observer->compensation == Compensation::paper;
    std::mt19937_64 rng(0x5eed0000ULL + c);  // per-controller seed from the base seed
    std::vector<Output> preview(static_cast<std::size_t>(controller->preview_length()));
    Command previous;
    bool previous_was_qp = false;
    int remaining_in_history = 0;
    Tally tally;
    for (int k = 0; k < per_controller; ++k) {
      if (remaining_in_history-- <= 0) {  // a new random history of 1 .. 40 steps
        remaining_in_history = static_cast<int>(uniform(rng, 1.0, 41.0));
        if (chance(rng, 0.5)) {
          controller->reset();
          previous = Command{};
          previous_was_qp = false;
        }
      }
      const State x = random_state(rng);
      const Output r0(uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0));
      for (Output& r : preview)
        r = chance(rng, 0.5) ? r0 : Output(r0 + Output::Constant(uniform(rng, -0.1, 0.1)));
      bool bad_reference = false;
      if (chance(rng, 0.01)) {
        preview[static_cast<std::size_t>(uniform(rng, 0.0, static_cast<double>(preview.size())))](0) =
            non_finite(rng);
        bad_reference = true;
      }
      const Command u = controller->step(x, ReferencePreview(preview));
      const StepDiagnostics& d = u.diagnostics;
      const bool fault = has_flag(d.flags, StepFlag::non_finite_measurement);
      // THEN: the command is finite and within the bounds, whatever happened.
      ASSERT_TRUE(u.torque.allFinite()) << spec.label << " step " << k;
      ASSERT_TRUE(bounds.contains(u.torque, kSlack))
          << spec.label << " step " << k << ": " << u.torque.transpose();
      if (!x.allFinite() || bad_reference) {
        ASSERT_TRUE(fault) << spec.label << " step " << k << ": a non-finite input was not flagged";
        ++tally.non_finite_inputs;
      }
      if (mpc != nullptr) {
        const Input& limit = mpc->rate_limit();
        if (fault) {
          // Hold, then ramp to zero: never faster than the rate limit from the previous command.
          ASSERT_TRUE(((u.torque - previous.torque).cwiseAbs() - limit).maxCoeff() <= kSlack)
              << spec.label << " step " << k;
        } else {
          ASSERT_TRUE(d.optimiser_command.allFinite()) << spec.label << " step " << k;
          ASSERT_TRUE(bounds.contains(d.optimiser_command, kSlack)) << spec.label << " step " << k;
          // After a reset or a recovery u_prev is 0; otherwise the previous QP step's u_prev.
          const bool fresh = !previous_was_qp || has_flag(d.flags, StepFlag::recovered);
          const Input u_prev =
              fresh ? Input::Zero()
                    : (rate_on_optimiser ? previous.diagnostics.optimiser_command : previous.torque);
          ASSERT_TRUE(((d.optimiser_command - u_prev).cwiseAbs() - limit).maxCoeff() <= kSlack)
              << spec.label << " step " << k << ": u_c " << d.optimiser_command.transpose() << ", u_prev "
              << u_prev.transpose() << ", limit " << limit.transpose();
          ++tally.rate_checks;
          if (has_flag(d.flags, StepFlag::qp_not_optimal)) ++tally.qp_not_optimal;
        }
        previous_was_qp = !fault;
      }
      previous = u;
      ++tally.steps;
    }
    // The fault paths were exercised, not just the nominal one.
    EXPECT_GT(tally.non_finite_inputs, 0) << spec.label;
    if (spec.mpc.max_qp_iterations == 1 && mpc != nullptr) {
      EXPECT_GT(tally.qp_not_optimal, 0) << spec.label;
    }
    total.steps += tally.steps;
    total.non_finite_inputs += tally.non_finite_inputs;
    total.qp_not_optimal += tally.qp_not_optimal;
    total.rate_checks += tally.rate_checks;
  }
  EXPECT_GE(total.steps, kTotalSteps);
  std::printf(
      "[ figures  ] %d random steps over %zu controllers: %d non-finite inputs, %d rate-limit checks, "
      "%d QP fallbacks\n",
      total.steps, scenario.controllers.size(), total.non_finite_inputs, total.rate_checks,
      total.qp_not_optimal);
}

}  // namespace
}  // namespace afmpc
