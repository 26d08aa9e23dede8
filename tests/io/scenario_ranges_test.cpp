// Every numeric setting has a documented range (docs/scenario-format.md), enforced at
// load with a message naming the file, line, key and range; a reference may not leave the
// attitude limits initial_state has; a design that fails numerically on settings each in range
// is a ConfigError at the controller's block. One table row per rule; the expected text is the
// whole message. The numbers are chosen to print the same in any round-trip format.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io {
namespace {

struct Row {
  const char* name;
  std::string yaml;
  std::string expected;  // "" when the file is valid
};

const std::string kPid = "name: t\nduration_s: 1\ncontrollers: [pid]\n";
const std::string kMpc = "name: t\nduration_s: 1\ncontrollers: [do-afmpc]\n";
const std::string kTheta = "(allowed: |theta| < 1.5 rad (the Euler-angle model is singular at pi/2))";

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_scenario(yaml, "r.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::vector<Row>& timing_and_state_rows() {
  static const std::vector<Row> rows = {
      {"ts above 1 s", kPid + "sample_time_s: 2\n",
       "r.yaml:4:16: sample_time_s: got 2 (allowed: in [1e-4, 1] s (10 kHz to 1 Hz: an attitude loop's "
       "sample time))"},
      {"ts = 1 s", "name: t\nduration_s: 2\nsample_time_s: 1\ncontrollers: [pid]\n", ""},
      {"duration below one sample", "name: t\nduration_s: 0.0625\nsample_time_s: 0.25\ncontrollers: [pid]\n",
       "r.yaml:2:13: duration_s: got 0.0625 (allowed: a multiple of sample_time_s (0.25))"},
      {"phi beyond pi", kPid + "initial_state: [4, 0, 0, 0, 0, 0]\n",
       "r.yaml:4:16: initial_state: phi is 4 (allowed: |phi| <= pi rad (every roll angle has a value in "
       "[-pi, pi]))"},
      {"yaw rate beyond 100 rad/s", kPid + "initial_state: [0, 0, 0, 0, 0, -101]\n",
       "r.yaml:4:16: initial_state: r is -101 (allowed: |r| <= 100 rad/s (3 x the fastest quadrotors' rate "
       "limit))"},
      {"parameter below 1e-12", kPid + "nominal: {drag_coefficient: 1e-13}\n",
       "r.yaml:4:29: nominal.drag_coefficient: got 1e-13 (allowed: >= 1e-12 [SI units])"},
  };
  return rows;
}

const std::vector<Row>& signal_rows() {
  static const std::vector<Row> rows = {
      {"theta constant 2", kPid + "reference: {theta: 2}\n",
       "r.yaml:4:20: reference.theta: theta can reach 2 " + kTheta},
      {"theta sine amplitude 1 + offset 0.5",
       kPid + "reference: {theta: {sine: {amplitude: 1, frequency_hz: 0.5, offset: 0.5}}}\n",
       "r.yaml:4:20: reference.theta: theta can reach 1.5 " + kTheta},
      {"theta summed terms", kPid + "reference: {theta: [1, {step: {time_s: 0.5, value: 0.5}}]}\n",
       "r.yaml:4:20: reference.theta: theta can reach 1.5 " + kTheta},
      {"theta through all", kPid + "reference: {all: -2}\n",
       "r.yaml:4:18: reference.all: theta can reach 2 " + kTheta},
      {"a slow sine that stays below the limit in the run",
       kPid + "reference: {theta: {sine: {amplitude: 2, frequency_hz: 0.01}}}\n", ""},
      {"a step to 2 after the run and the preview",
       kPid + "reference: {theta: {step: {time_s: 4, value: 2}}}\n", ""},
      {"a step to 2 inside the MPC preview", kMpc + "reference: {theta: {step: {time_s: 4, value: 2}}}\n",
       "r.yaml:4:20: reference.theta: theta can reach 2 " + kTheta},
      {"phi beyond pi", kPid + "reference: {phi: {step: {time_s: 0.5, value: 4}}}\n",
       "r.yaml:4:18: reference.phi: phi can reach 4 (allowed: |phi| <= pi rad (every roll angle has a value "
       "in "
       "[-pi, pi]))"},
      {"reference above Nyquist",
       "name: t\nduration_s: 1\nsample_time_s: 0.25\ncontrollers: [pid]\nreference: {psi: {sine: {amplitude: "
       "0.5, frequency_hz: 4}}}\n",
       "r.yaml:5:56: reference.psi.sine.frequency_hz: got 4 (allowed: <= 2 Hz (the Nyquist frequency of its "
       "sampling))"},
      {"disturbance at 400 Hz (below the plant's 500 Hz)",
       kPid + "disturbance: {u1: {sine: {amplitude: 0.5, frequency_hz: 400}}}\n", ""},
      {"phase beyond 2 pi",
       kPid + "disturbance: {u2: {sine: {amplitude: 0.5, frequency_hz: 1, phase_rad: 7}}}\n",
       "r.yaml:4:71: disturbance.u2.sine.phase_rad: got 7 (allowed: |phase| <= 2 pi rad (a phase is defined "
       "modulo 2 pi))"},
      {"negative step time", kPid + "disturbance: {u3: {step: {time_s: -1, value: 0.5}}}\n",
       "r.yaml:4:35: disturbance.u3.step.time_s: got -1 (allowed: >= 0 s (a run starts at t = 0))"},
      {"disturbance beyond 1e6 N m", kPid + "disturbance: {u1: [1e6, 1e6]}\n",
       "r.yaml:4:19: disturbance.u1: can reach 2e+06 (allowed: |d(t)| <= 1e6 N m, like every SI value of "
       "the "
       "model)"},
  };
  return rows;
}

const std::vector<Row>& controller_rows() {
  static const std::vector<Row> rows = {
      {"output weight 0", kMpc + "mpc: {output_weight: [1, 0, 1]}\n",
       "r.yaml:4:26: mpc.output_weight[1]: got 0 (allowed: in [1e-6, 1e6] (weight ratios beyond 1e12 defeat "
       "the design)) (controller 'do-afmpc')"},
      {"input weight 0 is off", kMpc + "mpc: {input_weight: 0, move_weight: 0.5}\n", ""},
      {"input weight below 1e-6", kMpc + "mpc: {input_weight: 4.76837158203125e-7}\n",
       "r.yaml:4:21: mpc.input_weight: got 4.76837158203125e-07 (allowed: 0 or in [1e-6, 1e6] (weight ratios "
       "beyond 1e12 defeat the design)) (controller 'do-afmpc')"},
      {"move weight above 1e6", kMpc + "mpc: {move_weight: 2e6}\n",
       "r.yaml:4:20: mpc.move_weight: got 2e+06 (allowed: 0 or in [1e-6, 1e6] (weight ratios beyond 1e12 "
       "defeat the design)) (controller 'do-afmpc')"},
      {"Nc 17", kMpc + "mpc: {control_horizon: 17}\n",
       "r.yaml:4:24: mpc.control_horizon: out of range: got 17 (allowed: 1 .. 16)"},
      {"Np 10001", kMpc + "mpc: {horizon: {maximum: 10001}}\n",
       "r.yaml:4:26: mpc.horizon.maximum: out of range: got 10001 (allowed: 1 .. 10000)"},
      {"sigma above 10 rad", kMpc + "mpc: {fuzzy: {sigma_rad: 16}}\n",
       "r.yaml:4:26: mpc.fuzzy.sigma_rad: got 16 (allowed: in [0.001, 10] rad) (controller 'do-afmpc')"},
      {"threshold above 10 rad", kMpc + "mpc: {horizon: {threshold_rad: 16}}\n",
       "r.yaml:4:32: mpc.horizon.threshold_rad: got 16 (allowed: in (0, 10] rad (above, no attitude error "
       "crosses it)) (controller 'do-afmpc')"},
      {"design not solvable though each setting is in range",
       "name: t\nsample_time_s: 1e-4\nintegration_step_s: 1e-4\nduration_s: 0.001\n"
       "nominal: {inertia_xx: 1e6, inertia_yy: 1e6, inertia_zz: 1e6}\ncontrollers: [pid, mpc]\n",
       "r.yaml:6:20: controllers[1].mpc: the controller design failed: compensation_gain: C (I - A - B F)^-1 "
       "B "
       "is singular (outputs not controllable in steady state) (allowed: settings the design can solve; it "
       "depends on output_weight, input_weight, move_weight, control_horizon, horizon.initial and fuzzy of "
       "this mpc block, nominal and sample_time_s) [default value] (controller 'mpc')"},
  };
  return rows;
}

const std::vector<Row>& monte_carlo_rows() {
  static const std::vector<Row> rows = {
      {"inertia scale above 100", kPid + "monte_carlo: {inertia_scale: {min: 1, max: 128}}\n",
       "r.yaml:4:44: monte_carlo.inertia_scale.max: got 128 (allowed: in [0.01, 100] (a scale factor; beyond "
       "it is another vehicle))"},
      {"mass scale below 0.01", kPid + "monte_carlo: {mass_scale: {min: 0.0078125, max: 1}}\n",
       "r.yaml:4:33: monte_carlo.mass_scale.min: got 0.0078125 (allowed: in [0.01, 100] (a scale factor; "
       "beyond it is another vehicle))"},
      {"scaled plant beyond 1e6",
       kPid + "plant: {inertia_zz: 65536}\nmonte_carlo: {inertia_scale: {min: 1, max: 32}}\n",
       "r.yaml:5:44: monte_carlo.inertia_scale.max: got 2097152 for plant.inertia_zz x 32 (allowed: <= 1e6 "
       "[SI "
       "units] for every drawn plant.inertia_zz)"},
      {"scaled disturbance beyond 1e6 N m",
       kPid + "disturbance: {u1: 65536}\nmonte_carlo: {disturbance_amplitude_scale: {min: 1, max: 32}}\n",
       "r.yaml:5:58: monte_carlo.disturbance_amplitude_scale.max: the disturbance x 32 can reach 2097152 "
       "(allowed: |d(t)| <= 1e6 N m for every drawn disturbance)"},
      {"phase beyond 2 pi", kPid + "monte_carlo: {disturbance_phase_rad: {min: -8, max: 0}}\n",
       "r.yaml:4:44: monte_carlo.disturbance_phase_rad.min: got -8 (allowed: in [-2 pi, 2 pi] rad (a phase "
       "is "
       "defined modulo 2 pi))"},
      {"initial state range beyond pi",
       kPid + "monte_carlo: {initial_state: {min: [0, 0, 0, 0, -4, 0], max: [0, 0, 0, 0, 0, 0]}}\n",
       "r.yaml:4:36: monte_carlo.initial_state.min: psi is -4 (allowed: |psi| <= pi rad (every yaw angle has "
       "a "
       "value in [-pi, pi]))"},
  };
  return rows;
}

void expect_rows(const std::vector<Row>& rows) {
  for (const Row& row : rows) EXPECT_EQ(error_of(row.yaml), row.expected) << "row: " << row.name;
}

TEST(ScenarioRanges, TimingAndStates) { expect_rows(timing_and_state_rows()); }
TEST(ScenarioRanges, SignalsAndTheReferenceAttitudeLimits) { expect_rows(signal_rows()); }
TEST(ScenarioRanges, ControllersAndTheirDesign) { expect_rows(controller_rows()); }
TEST(ScenarioRanges, MonteCarloScalesKeepTheDrawnPlantValid) { expect_rows(monte_carlo_rows()); }

TEST(ScenarioRanges, ShippedScenariosAndTheirDocumentedVariantsStayValid) {
  // The variants docs/scenario-format.md and docs/paper-notes.md name, over every shipped file.
  const std::vector<std::vector<Override>> variants = {
      {},
      {{"mpc.horizon.initial", "12"}},
      {{"mpc.fuzzy.discretisation", "euler"}},
      {{"mpc.observer.form", "literal"}},
      {{"mpc.observer.compensation", "integrated"}},
      {{"mpc.observer.lambda", "0.2"}},
      {{"mpc.observer.lambda", "0.8"}},
      {{"mpc.input_weight", "0"}, {"mpc.move_weight", "0.1"}},
      {{"mpc.fault_hold_s", "0"}},
      {{"pid.closed_loop_pole", "0"}},
  };
  const std::filesystem::path dir = std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    for (const std::vector<Override>& variant : variants) {
      const std::string what =
          entry.path().filename().string() + (variant.empty() ? "" : " --set " + variant[0].key);
      try {
        (void)load_scenario(entry.path(), variant);
      } catch (const ConfigError& e) {
        ADD_FAILURE() << what << ": " << e.what();
      }
    }
  }
  EXPECT_GE(files, 5);
}

}  // namespace
}  // namespace afmpc::io
