// Every bad scenario input is rejected with a message naming the file, line, column,
// key and allowed range. One table row per input; the expected text is the whole message.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io {
namespace {

struct BadInput {
  const char* name;  // what is wrong
  std::string yaml;  // the whole file
  std::string expected;
  std::vector<Override> overrides = {};
};

// Lines 1-3 of most rows: a valid minimal scenario the row appends to (or replaces).
const std::string kHead = "name: t\nduration_s: 1\ncontrollers: [pid]\n";
const std::string kMpcHead = "name: t\nduration_s: 1\ncontrollers: [do-afmpc]\n";

std::string error_of(const BadInput& row) {
  try {
    (void)parse_scenario(row.yaml, "bad.yaml", row.overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<accepted>";
}

const std::vector<BadInput>& table() {
  static const std::vector<BadInput> rows = {
      // ---- not a scenario at all
      {"empty file", "", "bad.yaml: the file is empty; expected a scenario map"},
      {"only a comment", "# nothing here\n", "bad.yaml: the file is empty; expected a scenario map"},
      {"not YAML", "name: [t\n", "bad.yaml:2:1: not valid YAML: end of sequence flow not found"},
      {"tab-indented garbage", "a: b: c\n", "bad.yaml:1:5: not valid YAML: illegal map value"},
      {"top level list", "- name\n- t\n", "bad.yaml: expected a map of scenario keys at the top level"},
      {"top level scalar", "hello\n", "bad.yaml: expected a map of scenario keys at the top level"},
      // ---- missing required keys
      {"missing name", "duration_s: 1\ncontrollers: [pid]\n", "bad.yaml: name: missing required key"},
      {"missing duration", "name: t\ncontrollers: [pid]\n", "bad.yaml: duration_s: missing required key"},
      {"missing controllers", "name: t\nduration_s: 1\n",
       "bad.yaml: controllers: missing required key (a list of pid, mpc, fuzzy-mpc, afmpc, do-afmpc, "
       "px4-cascade)"},
      {"controller without type", "name: t\nduration_s: 1\ncontrollers: [{label: a}]\n",
       "bad.yaml: controllers[0].type: missing required key (one of pid, mpc, fuzzy-mpc, afmpc, do-afmpc, "
       "px4-cascade)"},
      {"step without value", kHead + "reference: {phi: {step: {time_s: 1}}}\n",
       "bad.yaml: reference.phi.step.value: missing required key"},
      {"empty controller list", "name: t\nduration_s: 1\ncontrollers: []\n",
       "bad.yaml:3:14: controllers: the list is empty (allowed: at least one controller)"},
      // ---- unknown or misspelled keys
      {"misspelled top-level key", kHead + "duraton_s: 2\n",
       "bad.yaml:4:1: duraton_s: unknown key 'duraton_s' (allowed: name, description, sample_time_s, "
       "duration_s, integration_step_s, seed, nominal, plant, initial_state, reference, disturbance, "
       "vehicle, "
       "sensors, turbulence, controllers, pid, mpc, px4, monte_carlo, sweep, metrics, paper_experiment); did "
       "you "
       "mean "
       "'duration_s'?"},
      {"misspelled parameter", kHead + "nominal: {mass: 1}\n",
       "bad.yaml:4:11: nominal.mass: unknown key 'mass' (allowed: mass_kg, arm_length_m, thrust_coefficient, "
       "drag_coefficient, inertia_xx, inertia_yy, inertia_zz, omega_min, omega_max, gravity)"},
      {"misspelled horizon key", kMpcHead + "mpc: {horizon: {maximun: 20}}\n",
       "bad.yaml:4:17: mpc.horizon.maximun: unknown key 'maximun' (allowed: rule, initial, minimum, maximum, "
       "threshold_rad, alpha, allocation_cap, grow_below_rad, shrink_above_rad, calm_horizon, "
       "transient_horizon, "
       "full_error_rad, rate_weight_s, max_step, candidate_count, compute_penalty); did you mean 'maximum'?"},
      {"unknown controller type", "name: t\nduration_s: 1\ncontrollers: [pdi]\n",
       "bad.yaml:3:15: controllers[0]: unknown value 'pdi' (allowed: pid, mpc, fuzzy-mpc, afmpc, do-afmpc, "
       "px4-cascade); did you mean 'pid'?"},
      {"unknown enum value", kMpcHead + "mpc: {fuzzy: {discretisation: tustin}}\n",
       "bad.yaml:4:31: mpc.fuzzy.discretisation: unknown value 'tustin' (allowed: zoh, euler)"},
      {"unknown signal channel", kHead + "reference: {roll: 0.1}\n",
       "bad.yaml:4:13: reference.roll: unknown key 'roll' (allowed: phi, theta, psi, all); did you mean "
       "'all'?"},
      // ---- wrong types
      {"duration is text", "name: t\nduration_s: abc\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: expected a number, got 'abc'"},
      {"duration is a list", "name: t\nduration_s: [1]\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: expected a scalar, got a list"},
      {"duration quoted", "name: t\nduration_s: \"1\"\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: expected a number, got the quoted string '1'"},
      {"controllers is a map", "name: t\nduration_s: 1\ncontrollers: {pid: 1}\n",
       "bad.yaml:3:14: controllers: expected a list, got a map"},
      {"nominal is a scalar", kHead + "nominal: 3\n", "bad.yaml:4:10: nominal: expected a map, got a scalar"},
      {"bool written as yes", kHead + "pid: {anti_windup: yes}\n",
       "bad.yaml:4:20: pid.anti_windup: expected true or false, got 'yes'"},
      {"fractional control horizon", kMpcHead + "mpc: {control_horizon: 2.5}\n",
       "bad.yaml:4:24: mpc.control_horizon: expected an integer, got 2.5"},
      {"negative seed", kHead + "seed: -1\n",
       "bad.yaml:4:7: seed: expected a non-negative integer (0 .. 18446744073709551615), got '-1'"},
      {"initial state too short", kHead + "initial_state: [0, 0]\n",
       "bad.yaml:4:16: initial_state: expected 6 numbers [phi, p, theta, q, psi, r], got 2"},
      {"lambda list of 2", kMpcHead + "mpc: {observer: {lambda: [0.5, 0.5]}}\n",
       "bad.yaml:4:26: mpc.observer.lambda: expected 3 numbers or one number, got a list of 2"},
      // ---- NaN / Inf written in the file
      {"duration NaN", "name: t\nduration_s: .nan\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: expected a finite number, got .nan"},
      {"inertia Inf", kHead + "nominal: {inertia_xx: .inf}\n",
       "bad.yaml:4:23: nominal.inertia_xx: expected a finite number, got .inf"},
      {"reference -Inf", kHead + "reference: {phi: -.inf}\n",
       "bad.yaml:4:18: reference.phi: expected a finite number, got -.inf"},
      {"number beyond a double", kHead + "initial_state: [0, 0, 0, 0, 1e400, 0]\n",
       "bad.yaml:4:29: initial_state[4]: number out of the range of a double: 1e400"},
      // ---- out-of-range values (validation, mapped back to the key)
      {"zero duration", "name: t\nduration_s: 0\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: got 0 (allowed: > 0 and finite)"},
      {"negative duration", "name: t\nduration_s: -5\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: got -5 (allowed: > 0 and finite)"},
      {"zero sample time", kHead + "sample_time_s: 0\n",
       "bad.yaml:4:16: sample_time_s: got 0 (allowed: > 0 and finite)"},
      {"negative sample time", kHead + "sample_time_s: -0.2\n",
       "bad.yaml:4:16: sample_time_s: got -0.2 (allowed: > 0 and finite)"},
      {"zero mass", kHead + "nominal: {mass_kg: 0}\n",
       "bad.yaml:4:20: nominal.mass_kg: got 0 (allowed: > 0 and finite)"},
      {"negative inertia", kHead + "plant: {inertia_yy: -1}\n",
       "bad.yaml:4:21: plant.inertia_yy: got -1 (allowed: > 0 and finite)"},
      {"omega_min == omega_max", kHead + "nominal: {omega_min: 900, omega_max: 900}\n",
       "bad.yaml:4:38: nominal.omega_max: got 900 (allowed: > omega_min (900) and finite)"},
      {"omega_min > omega_max", kHead + "nominal: {omega_min: 1000, omega_max: 900}\n",
       "bad.yaml:4:39: nominal.omega_max: got 900 (allowed: > omega_min (1000) and finite)"},
      {"Np_min > Np_max", kMpcHead + "mpc: {horizon: {minimum: 20, maximum: 10}}\n",
       "bad.yaml:4:39: mpc.horizon.maximum: got 10 (allowed: >= minimum (20) and <= 10000) (controller "
       "'do-afmpc')"},
      {"Np initial outside [min, max]", kMpcHead + "mpc: {horizon: {initial: 30}}\n",
       "bad.yaml:4:26: mpc.horizon.initial: got 30 (allowed: within [3, 20]) (controller 'do-afmpc')"},
      {"Nc = 0", kMpcHead + "mpc: {control_horizon: 0}\n",
       "bad.yaml:4:24: mpc.control_horizon: out of range: got 0 (allowed: 1 .. 16)"},
      {"sigma = 0", kMpcHead + "mpc: {fuzzy: {sigma_rad: 0}}\n",
       "bad.yaml:4:26: mpc.fuzzy.sigma_rad: got 0 (allowed: > 0 and finite) (controller 'do-afmpc')"},
      {"sigma < 0", kMpcHead + "mpc: {fuzzy: {sigma_rad: -0.1}}\n",
       "bad.yaml:4:26: mpc.fuzzy.sigma_rad: got -0.1 (allowed: > 0 and finite) (controller "
       "'do-afmpc')"},
      {"lambda = 1", kMpcHead + "mpc: {observer: {lambda: 1}}\n",
       "bad.yaml:4:26: mpc.observer.lambda: got 1 (allowed: finite, |lambda| < 1) (controller 'do-afmpc')"},
      {"lambda = -1.5", kMpcHead + "mpc: {observer: {lambda: [0.5, 0.5, -1.5]}}\n",
       "bad.yaml:4:37: mpc.observer.lambda[2]: got -1.5 (allowed: finite, |lambda| < 1) (controller "
       "'do-afmpc')"},
      {"rate limit 0", kMpcHead + "mpc: {rate_limit_fraction: 0}\n",
       "bad.yaml:4:28: mpc.rate_limit_fraction: got 0 (allowed: in (0, 2]) (controller 'do-afmpc')"},
      {"pid pole 1", kHead + "pid: {closed_loop_pole: 1}\n",
       "bad.yaml:4:25: pid.closed_loop_pole: got 1 (allowed: [0, 1)) (controller 'pid')"},
      {"theta at the singularity", kHead + "initial_state: [0, 0, 1.6, 0, 0, 0]\n",
       "bad.yaml:4:16: initial_state: theta is 1.6 (allowed: |theta| < 1.5 rad (the "
       "Euler-angle "
       "model is singular at pi/2))"},
      {"fuzzy points not increasing", kMpcHead + "mpc: {fuzzy: {phi_points_rad: [0, 0]}}\n",
       "bad.yaml:4:35: mpc.fuzzy.phi_points_rad[1]: got 0 (allowed: > the previous point (0), strictly "
       "increasing) (controller 'do-afmpc')"},
      {"negative sine frequency", kHead + "disturbance: {u1: {sine: {amplitude: 1, frequency_hz: -1}}}\n",
       "bad.yaml:4:55: disturbance.u1.sine.frequency_hz: got -1 (allowed: >= 0)"},
      {"duplicate labels", "name: t\nduration_s: 1\ncontrollers: [pid, pid]\n",
       "bad.yaml:3:20: controllers[1].label: 'pid' appears twice (allowed: unique labels) [default value]"},
      {"label that is a path", "name: t\nduration_s: 1\ncontrollers: [{type: pid, label: ../evil}]\n",
       "bad.yaml:3:34: controllers[0].label: a label names the run's files: 1 to 64 of the characters A-Z "
       "a-z 0-9 . _ + -, not starting with '.'"},
      {"label with a slash", "name: t\nduration_s: 1\ncontrollers: [{type: pid, label: a/b}]\n",
       "bad.yaml:3:34: controllers[0].label: a label names the run's files: 1 to 64 of the characters A-Z "
       "a-z 0-9 . _ + -, not starting with '.'"},
      {"integration step > ts", kHead + "integration_step_s: 0.5\n",
       "bad.yaml:4:21: integration_step_s: got 0.5 (allowed: <= sample_time_s (0.2) and "
       "dividing it exactly)"},
      {"duration not a multiple of ts", "name: t\nduration_s: 1.1\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: got 1.1 (allowed: a multiple of sample_time_s "
       "(0.2))"},
      {"mpc settings on a pid", "name: t\nduration_s: 1\ncontrollers: [{type: pid, mpc: {}}]\n",
       "bad.yaml:3:32: controllers[0].mpc: mpc settings do not apply to a controller of type pid (it reads "
       "pid)"},
      // ---- absurdly large values
      {"duration 1e300", "name: t\nduration_s: 1e300\ncontrollers: [pid]\n",
       "bad.yaml:2:13: duration_s: got 5e+300 samples (allowed: <= 1e7 samples)"},
      {"inertia 1e308", kHead + "nominal: {inertia_xx: 1e308}\n",
       "bad.yaml:4:23: nominal.inertia_xx: got 1e+308 (allowed: <= 1e6 [SI units])"},
      {"omega_max 1e200", kHead + "nominal: {omega_max: 1e200}\n",
       "bad.yaml:4:22: nominal.omega_max: got 1e+200 (allowed: <= 1e6 [SI units])"},
      {"integration step 1e-300", kHead + "integration_step_s: 1e-300\n",
       "bad.yaml:4:21: integration_step_s: got 1e-300 (allowed: >= 1e-6 s)"},
      // ---- --set overrides
      {"--set negative duration",
       kHead,
       "--set duration_s: duration_s: got -1 (allowed: > 0 and finite)",
       {{"duration_s", "-1"}}},
      {"--set unknown key",
       kHead,
       "--set nominal.mas_kg: nominal.mas_kg: unknown key 'mas_kg' (allowed: mass_kg, arm_length_m, "
       "thrust_coefficient, drag_coefficient, inertia_xx, inertia_yy, inertia_zz, omega_min, omega_max, "
       "gravity); did you mean 'mass_kg'?",
       {{"nominal.mas_kg", "1"}}},
      {"--set missing element",
       kHead,
       "--set controllers[3].label: 'controllers' has 1 element (index 0): it has no element [3]",
       {{"controllers[3].label", "x"}}},
      {"--set empty value", kHead, "--set duration_s: empty value", {{"duration_s", ""}}},
  };
  return rows;
}

TEST(BadInput, TableHasAtLeastFortyRows) { EXPECT_GE(table().size(), 40u); }

TEST(BadInput, EveryRowIsRejectedWithItsExactMessage) {
  for (const BadInput& row : table()) {
    EXPECT_EQ(error_of(row), row.expected) << "row: " << row.name;
  }
}

TEST(BadInput, OverrideWithoutEqualsSignIsRejected) {
  try {
    (void)parse_override("duration_s");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "--set duration_s: expected KEY=VALUE, e.g. --set mpc.horizon.initial=12");
  }
}

/// The message load_scenario raises for `path`.
std::string load_error(const std::filesystem::path& path) {
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<accepted>";
}

TEST(BadInput, FileSystemProblemsAreNamed) {
  const auto dir = std::filesystem::temp_directory_path() / ("afmpc_bad_input_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_EQ(load_error(dir), dir.string() + ": is a directory, expected a scenario file");
  EXPECT_EQ(load_error(dir / "missing.yaml"), (dir / "missing.yaml").string() + ": no such file");
  // A file whose read fails after a successful open (EIO at offset 0): not "empty".
  EXPECT_EQ(load_error("/proc/self/mem"), "/proc/self/mem: cannot be read: Input/output error");
  std::filesystem::remove_all(dir);
}

TEST(BadInput, UnreadableFileIsNamed) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "running as root: chmod 000 does not stop root reading; /proc/self/mem covers a "
                    "failing read in FileSystemProblemsAreNamed";
  }
  const auto file =
      std::filesystem::temp_directory_path() / ("afmpc_unreadable_" + std::to_string(::getpid()));
  { std::ofstream(file) << kHead; }
  ::chmod(file.c_str(), 0);
  EXPECT_EQ(load_error(file), file.string() + ": cannot be read: Permission denied");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace afmpc::io
