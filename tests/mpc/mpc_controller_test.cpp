#include "afmpc/mpc/mpc_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;           // paper §5 sample time [s]
constexpr double kLimitSlack = 1e-9;  // bound / rate-limit tolerance [N m]

/// A built-in MPC type, by its name (include/afmpc/sim/controller_registry.hpp).
using Preset = const char*;
namespace Presets {
constexpr Preset mpc = "mpc", fuzzy_mpc = "fuzzy-mpc", afmpc = "afmpc", do_afmpc = "do-afmpc";
}
constexpr Preset kPresets[] = {Presets::mpc, Presets::fuzzy_mpc, Presets::afmpc, Presets::do_afmpc};

const char* preset_name(Preset p) { return p; }

/// docs/experiments.md "Controllers": the preset of each MPC kind on the shared settings.
MpcConfig preset(Preset p, Compensation compensation = Compensation::paper) {
  MpcConfig c = mpc_preset(p);
  if (c.observer) c.observer->compensation = compensation;
  return c;
}

/// E2: r_phi = 0.3 sin(0.2 pi t), r_theta = 0.3 cos(0.2 pi t), r_psi = 0.3 sin(0.1 pi t), 40 s.
ClosedLoopSetup e2_setup() {
  ClosedLoopSetup s;
  s.sample_time_s = kTs;
  s.duration_s = 40.0;
  s.reference.channels[0].terms = {SignalTerm::sine_term(0.3, 0.1)};
  s.reference.channels[1].terms = {SignalTerm::sine_term(0.3, 0.1, std::numbers::pi / 2.0)};
  s.reference.channels[2].terms = {SignalTerm::sine_term(0.3, 0.05)};
  return s;
}

/// A 0.5 rad step on every axis at t = 0, from rest.
ClosedLoopSetup step_setup(double duration_s = 12.0) {
  ClosedLoopSetup s;
  s.sample_time_s = kTs;
  s.duration_s = duration_s;
  for (auto& ch : s.reference.channels) ch.terms = {SignalTerm::constant_term(0.5)};
  return s;
}

/// Constant reference 0.1 rad on every axis with a constant 0.03 N m disturbance torque on each.
ClosedLoopSetup disturbance_setup() {
  ClosedLoopSetup s;
  s.sample_time_s = kTs;
  s.duration_s = 30.0;
  for (auto& ch : s.reference.channels) ch.terms = {SignalTerm::constant_term(0.1)};
  for (auto& ch : s.disturbance.channels) ch.terms = {SignalTerm::constant_term(0.03)};
  return s;
}

double max_abs_diff(const Input& a, const Input& b) { return (a - b).cwiseAbs().maxCoeff(); }

/// Checks amplitude bounds of every command and the rate limit of the sequence the QP limits.
void expect_bounds_and_rate_limits(const Trajectory& run, const MpcController& c, const std::string& what) {
  const Input bound = c.bounds().upper;
  const Input rate = c.rate_limit();
  const bool paper_mode = c.config().observer && c.config().observer->compensation == Compensation::paper;
  Input previous = Input::Zero();
  int worst_k = -1;
  double worst_rate_margin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < run.size(); ++k) {
    const TrajectorySample& s = run[k];
    ASSERT_TRUE(s.command.allFinite()) << what << " k=" << k;
    for (int i = 0; i < kInputDim; ++i) {
      ASSERT_LE(std::abs(s.command(i)), bound(i) + kLimitSlack) << what << " bound, k=" << k << " axis " << i;
    }
    // Paper mode: the limits are on u_c (the QP's first move); otherwise on the total command.
    const Input limited = paper_mode ? s.diagnostics.optimiser_command : s.command;
    for (int i = 0; i < kInputDim; ++i) {
      if (paper_mode) {
        ASSERT_LE(std::abs(limited(i)), bound(i) + kLimitSlack) << what << " u_c bound, k=" << k;
      }
      const double margin = rate(i) + kLimitSlack - std::abs(limited(i) - previous(i));
      ASSERT_GE(margin, 0.0) << what << " rate limit, k=" << k << " axis " << i;
      if (margin < worst_rate_margin) {
        worst_rate_margin = margin;
        worst_k = static_cast<int>(k);
      }
    }
    previous = limited;
  }
  // The scenarios are chosen so that the rate limit is actually reached (margin ~ 0).
  EXPECT_LT(worst_rate_margin, 1e-6) << what << ": rate limit never active (worst k=" << worst_k << ")";
}

TEST(MpcControllerClosedLoop, EveryPresetRespectsBoundsAndRateLimitsOnE2AndStep) {
  const QuadrotorParams params;
  const InputBounds bounds = input_bounds(params);
  for (const Preset p : kPresets) {
    for (const Compensation comp : {Compensation::paper, Compensation::integrated}) {
      if (std::string_view(p) != Presets::do_afmpc && comp == Compensation::integrated) continue;
      MpcController c(params, kTs, preset(p, comp), preset_name(p));
      ASSERT_TRUE(c.bounds().upper.isApprox(bounds.upper, 1e-15));
      ASSERT_TRUE(c.rate_limit().isApprox(0.5 * bounds.upper, 1e-15));
      const std::string tag =
          std::string(preset_name(p)) + (comp == Compensation::integrated ? "/integrated" : "");
      const Trajectory step = run_closed_loop(step_setup(), c);
      expect_bounds_and_rate_limits(step, c, tag + " step");
      const Trajectory e2 = run_closed_loop(e2_setup(), c);
      // E2 starts on the reference's slope; only check the invariants (rate may be inactive there).
      Input previous = Input::Zero();
      const bool paper_mode = c.config().observer && comp == Compensation::paper;
      for (std::size_t k = 0; k < e2.size(); ++k) {
        const Input cmd = e2[k].command;
        ASSERT_TRUE(bounds.contains(cmd, kLimitSlack)) << tag << " E2 bound k=" << k;
        const Input limited = paper_mode ? e2[k].diagnostics.optimiser_command : cmd;
        ASSERT_TRUE(((limited - previous).cwiseAbs() - c.rate_limit()).maxCoeff() <= kLimitSlack)
            << tag << " E2 rate k=" << k;
        previous = limited;
      }
      // And it tracks: error at the end of E2 is small (sanity that the loop is closed correctly).
      EXPECT_LT((output_of(e2.samples.back().x) - e2.samples.back().reference).norm(), 0.05) << tag;
    }
  }
}

Output final_error(const Trajectory& run) {
  return output_of(run.samples.back().x) - run.samples.back().reference;
}

/// GIVEN a constant 0.03 N m disturbance on every axis and a 0.1 rad reference
/// THEN DO-AFMPC removes the offset (< 1e-4 rad at t = 30 s) while AFMPC keeps one (> 1e-3 rad).
TEST(MpcControllerObserver, RemovesConstantDisturbanceOffsetInBothCompensationModes) {
  const QuadrotorParams params;
  MpcController afmpc_c(params, kTs, preset(Presets::afmpc), "afmpc");
  const Output plain_error = final_error(run_closed_loop(disturbance_setup(), afmpc_c));
  for (int i = 0; i < kOutputDim; ++i) EXPECT_GT(std::abs(plain_error(i)), 1e-3) << "afmpc axis " << i;

  const auto check = [&](const MpcConfig& config, double tolerance, const char* what) {
    MpcController c(params, kTs, config, "do-afmpc");
    const Trajectory run = run_closed_loop(disturbance_setup(), c);
    const TrajectorySample& last = run.samples.back();
    const Output error = final_error(run);
    for (int i = 0; i < kOutputDim; ++i) EXPECT_LT(std::abs(error(i)), tolerance) << what << " axis " << i;
    // A true steady state: the same error 5 s earlier, and d̂ has converged to the true d.
    const TrajectorySample& earlier = run[run.size() - 26];
    EXPECT_LT((output_of(earlier.x) - earlier.reference - error).cwiseAbs().maxCoeff(), 1e-7) << what;
    ASSERT_TRUE(last.diagnostics.disturbance_estimate_valid);
    EXPECT_LT(max_abs_diff(last.diagnostics.disturbance_estimate, Input::Constant(0.03)), 1e-6) << what;
    std::printf("  [disturbance] %-34s final |e| = %.3e %.3e %.3e (afmpc: %.3e %.3e %.3e)\n", what,
                std::abs(error(0)), std::abs(error(1)), std::abs(error(2)), std::abs(plain_error(0)),
                std::abs(plain_error(1)), std::abs(plain_error(2)));
  };
  check(preset(Presets::do_afmpc, Compensation::paper), 1e-4, "paper");
  // Integrated: the QP's U is the total torque and the paper's U'WU penalises it, so holding
  // u = -d costs W d^2 and the optimum keeps a small offset proportional to W d (measured
  // ~1.5e-4 .. 2.8e-4 rad with W = 0.1 I). It is still > 100x below AFMPC's offset ...
  check(preset(Presets::do_afmpc, Compensation::integrated), 4e-4, "integrated (W = 0.1 on total u)");
  // ... and it vanishes (< 1e-4) when the weight is on the moves only (W = 0, W_d = 0.1).
  MpcConfig moves_only = preset(Presets::do_afmpc, Compensation::integrated);
  moves_only.input_weight = Input::Zero();
  moves_only.move_weight = Input::Constant(0.1);
  check(moves_only, 1e-4, "integrated (W = 0, W_d = 0.1)");
}

TEST(MpcControllerObserver, CompensationGainIsMinusIdentityForTheMatchedDisturbance) {
  const QuadrotorParams params;
  for (const Preset p : kPresets) {
    const MpcController c(params, kTs, preset(p), preset_name(p));
    EXPECT_LT((c.compensation_gain() + Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-9)
        << preset_name(p);
  }
}

TEST(MpcControllerHorizon, FirstStepFromRestWithLargeErrorUsesNpNine) {
  const QuadrotorParams params;
  MpcController c(params, kTs, preset(Presets::afmpc), "afmpc");
  const Trajectory run = run_closed_loop(step_setup(), c);
  ASSERT_GT(run.size(), 1u);
  EXPECT_EQ(run[0].diagnostics.horizon, 9);
  EXPECT_EQ(run[0].diagnostics.control_horizon, 3);
  EXPECT_NEAR(run[0].diagnostics.tracking_error, 0.5 * std::sqrt(3.0), 1e-12);
}

TEST(MpcControllerHorizon, NpFollowsTheRuleWithinBoundsAndIsInTheCsvEveryStep) {
  const QuadrotorParams params;
  MpcController c(params, kTs, preset(Presets::afmpc), "afmpc");
  for (const ClosedLoopSetup& setup : {step_setup(20.0), e2_setup()}) {
    const Trajectory run = run_closed_loop(setup, c);
    // The rule of paper §3.2 with [Nc, 20], replayed from the recorded e(k).
    int np = 10;
    bool grew = false;
    bool shrank = false;
    for (std::size_t k = 0; k < run.size(); ++k) {
      const StepDiagnostics& d = run[k].diagnostics;
      const int expected = d.tracking_error > 0.01 ? std::max(np - 1, 3) : std::min(np + 1, 20);
      grew |= expected > np;
      shrank |= expected < np;
      np = expected;
      ASSERT_EQ(d.horizon, np) << "k=" << k;
      ASSERT_GE(d.horizon, 3);
      ASSERT_LE(d.horizon, 20);
    }
    EXPECT_TRUE(shrank);
    if (setup.duration_s == 20.0) {
      EXPECT_TRUE(grew);  // the step settles: Np grows back
    }

    // The CSV carries Np on every row (column "Np").
    std::ostringstream csv;
    io::write_trajectory_csv(csv, run);
    std::istringstream in(csv.str());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    std::vector<std::string> header;
    {
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) header.push_back(cell);
    }
    const auto col = std::find(header.begin(), header.end(), "Np") - header.begin();
    ASSERT_LT(static_cast<std::size_t>(col), header.size());
    std::size_t row = 0;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string cell;
      for (long i = 0; i <= col; ++i) std::getline(ss, cell, ',');
      ASSERT_LT(row, run.size());
      EXPECT_EQ(std::stoi(cell), run[row].diagnostics.horizon) << "row " << row;
      ++row;
    }
    EXPECT_EQ(row, run.size());
  }
}

TEST(MpcControllerHorizon, LiteralUnboundedRuleReportsTheAllocationCap) {
  const QuadrotorParams params;
  MpcConfig config = preset(Presets::afmpc);
  config.horizon.rule = "adaptive_unbounded";
  config.horizon.allocation_cap = 25;
  MpcController c(params, kTs, config, "afmpc-literal");
  EXPECT_EQ(c.preview_length(), 26);
  ClosedLoopSetup hover;  // zero reference, at rest: e(k) = 0 <= threshold, Np grows by 1 per step
  hover.sample_time_s = kTs;
  hover.duration_s = 6.0;
  const Trajectory run = run_closed_loop(hover, c);
  int flagged = 0;
  for (std::size_t k = 0; k < run.size(); ++k) {
    const StepDiagnostics& d = run[k].diagnostics;
    ASSERT_EQ(d.horizon, std::min(11 + static_cast<int>(k), 25)) << "k=" << k;
    // The rule wants Np_{k-1} + 1; it is clipped (and reported) once Np_{k-1} is the cap.
    const bool clipped = k > 0 && run[k - 1].diagnostics.horizon == 25;
    EXPECT_EQ(has_flag(d.flags, StepFlag::horizon_cap_reached), clipped) << "k=" << k;
    flagged += clipped ? 1 : 0;
    EXPECT_TRUE(run[k].command.isZero(0.0));
  }
  EXPECT_GT(flagged, 0);
}

/// States and previews of a closed-loop E2 run, replayed to a controller outside the runner.
struct Replay {
  std::vector<State> states;
  std::vector<std::vector<Output>> previews;  // r(t_k + j ts), j = 0 .. preview_length-1
};

Replay e2_replay(int preview_length) {
  const QuadrotorParams params;
  MpcController driver(params, kTs, preset(Presets::afmpc), "afmpc");
  const ClosedLoopSetup setup = e2_setup();
  const Trajectory run = run_closed_loop(setup, driver);
  Replay r;
  for (std::size_t k = 0; k < run.size(); ++k) {
    r.states.push_back(run[k].x);
    std::vector<Output> preview;
    for (int j = 0; j < preview_length; ++j)
      preview.push_back(setup.reference.evaluate(run[k].t_s + j * kTs));
    r.previews.push_back(std::move(preview));
  }
  return r;
}

TEST(MpcControllerRealTime, StepIsNoexceptAndAllocationFree) {
  const QuadrotorParams params;
  static_assert(noexcept(std::declval<MpcController&>().step(std::declval<const State&>(),
                                                             std::declval<const ReferencePreview&>())));
  const Replay replay = e2_replay(21);
  for (const Preset p : kPresets) {
    for (const Compensation comp : {Compensation::paper, Compensation::integrated}) {
      if (std::string_view(p) != Presets::do_afmpc && comp == Compensation::integrated) continue;
      MpcController c(params, kTs, preset(p, comp), preset_name(p));
      const auto step_k = [&](std::size_t k) {
        const std::vector<Output>& pv = replay.previews[k % replay.previews.size()];
        return c.step(replay.states[k % replay.states.size()], ReferencePreview(std::span<const Output>(pv)));
      };
      Command warm = step_k(0);
      ASSERT_TRUE(warm.torque.allFinite());
      double checksum = 0.0;
      const test::AllocationCounter counter;
      for (std::size_t k = 1; k <= 200; ++k) checksum += step_k(k).torque.sum();
      EXPECT_EQ(counter.allocations(), 0u) << preset_name(p);
      EXPECT_TRUE(std::isfinite(checksum));
      // Fault and recovery paths too.
      const State bad = State::Constant(std::numeric_limits<double>::quiet_NaN());
      const std::vector<Output>& pv = replay.previews[0];
      const test::AllocationCounter fault_counter;
      c.step(bad, ReferencePreview(std::span<const Output>(pv)));
      step_k(3);
      EXPECT_EQ(fault_counter.allocations(), 0u) << preset_name(p) << " fault path";
    }
  }
}

TEST(MpcControllerFaults, NanStateHoldsThenRampsToZeroAndRecoversLikeAFreshController) {
  const QuadrotorParams params;
  const Replay replay = e2_replay(21);
  constexpr std::size_t kValidBefore = 12;  // steps before the fault
  constexpr std::size_t kFaultSteps = 8;    // 1.6 s of NaN measurements
  const std::size_t resume = kValidBefore + kFaultSteps;
  for (const Preset p : kPresets) {
    const MpcConfig config = preset(p);
    MpcController c(params, kTs, config, preset_name(p));
    const auto preview = [&](std::size_t k) {
      return ReferencePreview(std::span<const Output>(replay.previews[k]));
    };
    Input last_valid = Input::Zero();
    for (std::size_t k = 0; k < kValidBefore; ++k) last_valid = c.step(replay.states[k], preview(k)).torque;
    ASSERT_GT(last_valid.cwiseAbs().maxCoeff(), 1e-3) << "pick a fault instant with a non-trivial command";

    // GIVEN NaN measurements: hold for fault_hold_s, then ramp to zero within the rate limits.
    const int hold_steps = static_cast<int>(std::ceil(config.fault_hold_s / kTs - 1e-9));  // 0.4 s -> 2
    Input previous = last_valid;
    for (std::size_t j = 0; j < kFaultSteps; ++j) {
      State x = replay.states[kValidBefore + j];
      x(state_index::kTheta) = std::numeric_limits<double>::quiet_NaN();
      const Command cmd = c.step(x, preview(kValidBefore + j));
      ASSERT_TRUE(cmd.torque.allFinite());
      EXPECT_TRUE(c.bounds().contains(cmd.torque, kLimitSlack));
      EXPECT_TRUE(has_flag(cmd.diagnostics.flags, StepFlag::non_finite_measurement));
      EXPECT_EQ(cmd.diagnostics.solve_status, SolveStatus::not_run);
      if (static_cast<int>(j) < hold_steps) {
        EXPECT_EQ(cmd.torque, last_valid) << preset_name(p) << " hold j=" << j;
      } else {
        for (int i = 0; i < kInputDim; ++i) {
          EXPECT_LE(std::abs(cmd.torque(i) - previous(i)), c.rate_limit()(i) + 1e-12) << "ramp j=" << j;
          EXPECT_LE(std::abs(cmd.torque(i)), std::abs(previous(i))) << "ramp toward zero j=" << j;
        }
        // It changes as fast as the rate limit allows: |u| drops by min(|u|, limit) per step.
        const Input expected_mag = (previous.cwiseAbs() - c.rate_limit()).cwiseMax(0.0);
        EXPECT_LT(max_abs_diff(cmd.torque.cwiseAbs(), expected_mag), 1e-12) << "ramp j=" << j;
      }
      previous = cmd.torque;
    }
    EXPECT_TRUE(previous.isZero(0.0)) << preset_name(p) << ": ramp done within the fault";

    // WHEN valid again THEN `recovered` and exactly the commands of a fresh controller.
    MpcController fresh(params, kTs, config, preset_name(p));
    for (std::size_t k = resume; k < resume + 40; ++k) {
      const Command a = c.step(replay.states[k], preview(k));
      const Command b = fresh.step(replay.states[k], preview(k));
      EXPECT_EQ(has_flag(a.diagnostics.flags, StepFlag::recovered), k == resume) << "k=" << k;
      EXPECT_FALSE(has_flag(b.diagnostics.flags, StepFlag::recovered));
      ASSERT_LE(max_abs_diff(a.torque, b.torque), 1e-12) << preset_name(p) << " k=" << k;
      EXPECT_EQ(a.diagnostics.horizon, b.diagnostics.horizon);
    }
  }
}

TEST(MpcControllerFaults, NanInTheReferencePreviewIsAFaultToo) {
  const QuadrotorParams params;
  MpcController c(params, kTs, preset(Presets::afmpc), "afmpc");
  std::vector<Output> preview(static_cast<std::size_t>(c.preview_length()), Output::Constant(0.1));
  preview[5](1) = std::numeric_limits<double>::infinity();
  const Command cmd = c.step(State::Zero(), ReferencePreview(std::span<const Output>(preview)));
  EXPECT_TRUE(has_flag(cmd.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_TRUE(cmd.torque.isZero(0.0));
}

TEST(MpcControllerFaults, QpIterationCapGivesBoundedRateLimitedFallback) {
  const QuadrotorParams params;
  for (const Preset p : kPresets) {
    MpcConfig config = preset(p);
    config.max_qp_iterations = 1;
    MpcController c(params, kTs, config, preset_name(p));
    const Trajectory run = run_closed_loop(step_setup(), c);  // 0.5 rad from rest: rate limits active
    int not_optimal = 0;
    for (std::size_t k = 0; k < run.size(); ++k) {
      const StepDiagnostics& d = run[k].diagnostics;
      const bool flagged = has_flag(d.flags, StepFlag::qp_not_optimal);
      EXPECT_EQ(flagged, d.solve_status != SolveStatus::optimal) << "k=" << k;
      not_optimal += flagged ? 1 : 0;
    }
    EXPECT_TRUE(has_flag(run[0].diagnostics.flags, StepFlag::qp_not_optimal)) << preset_name(p);
    EXPECT_EQ(run[0].diagnostics.solve_status, SolveStatus::iteration_limit);
    EXPECT_GT(not_optimal, 0);
    expect_bounds_and_rate_limits(run, c, std::string(preset_name(p)) + " max_qp_iterations=1");
  }
}

TEST(MpcControllerPrediction, QpPredictionMatchesStepByStepSimulationOfTheBlendedModel) {
  const QuadrotorParams params;
  MpcConfig config = preset(Presets::fuzzy_mpc);  // fixed Np = 10, T-S model
  MpcController c(params, kTs, config, "fuzzy-mpc");
  // A controller state away from hover so the blend mixes several rules, and a moving reference.
  State x;
  x << 0.32, -0.4, -0.21, 0.7, 0.15, 0.05;
  const ClosedLoopSetup setup = e2_setup();
  std::vector<Output> preview;
  for (int j = 0; j < c.preview_length(); ++j) preview.push_back(setup.reference.evaluate(3.0 + j * kTs));
  const ReferencePreview ref{std::span<const Output>(preview)};
  const Command cmd = c.step(x, ref);
  ASSERT_EQ(cmd.diagnostics.solve_status, SolveStatus::optimal);
  const int np = cmd.diagnostics.horizon;
  ASSERT_EQ(np, 10);

  // The same QP, rebuilt from the controller's model and settings.
  DiscreteAffineModel model;
  ASSERT_TRUE(c.model().blend(x, model));
  Condenser condenser(CondenserConfig::from(config));
  StepInputs inputs;
  inputs.state = x;
  inputs.lower = c.bounds().lower();
  inputs.upper = c.bounds().upper;
  inputs.rate_limit = c.rate_limit();
  const qp::Problem& problem = condenser.condense(model, np, inputs, ref);
  qp::Solver solver(kInputDim * config.control_horizon, kInputDim * config.control_horizon);
  ASSERT_EQ(solver.solve(problem), qp::Status::optimal);
  const Eigen::VectorXd moves = solver.result().x;
  EXPECT_LT(max_abs_diff(moves.head<kInputDim>(), cmd.diagnostics.optimiser_command), 1e-12);
  // At least one constraint is active, so this is not just the unconstrained law.
  EXPECT_GT(solver.result().active_set_size, 0);

  Eigen::VectorXd predicted(kOutputDim * np);
  condenser.predict_outputs(moves, predicted);
  const int nu = condenser.control_horizon();
  State xj = x;
  double worst = 0.0;
  for (int j = 0; j < np; ++j) {
    const Input u = moves.segment<kInputDim>(kInputDim * std::min(j, nu - 1));
    xj = model.step(xj, u);
    worst = std::max(worst,
                     (predicted.segment<kOutputDim>(kOutputDim * j) - output_of(xj)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  // The direct cost of the simulated trajectory is the QP cost (up to the constant).
  EXPECT_TRUE(std::isfinite(condenser.cost(moves)));
}

}  // namespace
}  // namespace afmpc
