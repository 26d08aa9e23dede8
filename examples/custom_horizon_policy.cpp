// Adding a horizon rule in one file (docs/horizon-policies.md "Adding a rule"): a policy class, its
// registration under a name with its own settings, and a scenario that names it. Nothing in the
// library is edited. Built by the build (tests/CMakeLists.txt) and run by the test
// examples.custom_horizon_policy, which checks what it prints.
//
// The rule, "two_level": Np = long_horizon while e(k) <= threshold_rad, else short_horizon
// (a switch between two horizons instead of the paper's +-1 walk).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace {

class TwoLevelHorizon final : public afmpc::HorizonPolicy {
 public:
  TwoLevelHorizon(int short_np, int long_np, double threshold_rad)
      : short_(short_np), long_(long_np), threshold_rad_(threshold_rad), current_(long_np) {}
  int update(double e) noexcept override {
    if (std::isfinite(e)) current_ = e > threshold_rad_ ? short_ : long_;
    return current_;
  }
  void reset() noexcept override { current_ = long_; }
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return long_; }
  [[nodiscard]] int minimum() const noexcept override { return short_; }

 private:
  int short_, long_;
  double threshold_rad_;
  int current_;
};

void register_two_level() {
  afmpc::register_horizon_rule(
      {"two_level",
       "Np = long_horizon while e(k) <= threshold_rad, else short_horizon",
       {{"short_horizon", 3, 1, 10000, true, "Np while the error is large [prediction steps]"},
        {"long_horizon", 20, 1, 10000, true, "Np while the error is small [prediction steps]"}},
       [](const afmpc::HorizonRuleArgs& a) {
         const int short_np = static_cast<int>(a.parameter("short_horizon"));
         const int long_np = static_cast<int>(a.parameter("long_horizon"));
         if (long_np < short_np) throw afmpc::ParameterError("long_horizon", ">= short_horizon", "got less");
         return std::make_unique<TwoLevelHorizon>(short_np, long_np, a.config().threshold_rad);
       }});
}

// E2's reference and shared settings (scenarios/e2_tracking.yaml), shortened to 10 s.
constexpr const char* kScenario = R"(
name: two-level-demo
sample_time_s: 0.2
duration_s: 10
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}
controllers:
  - afmpc
  - {type: afmpc, label: afmpc-two-level, mpc: {horizon: {rule: two_level, short_horizon: 4, long_horizon: 16}}}
)";

}  // namespace

int main() {
  register_two_level();
  int failures = 0;
  auto expect = [&failures](bool ok, const char* what) {
    if (!ok) std::printf("FAILED: %s\n", what);
    failures += ok ? 0 : 1;
  };
  // 1. By name, from a scenario file.
  const afmpc::Scenario scenario = afmpc::io::parse_scenario(kScenario, "two-level-demo.yaml");
  for (const afmpc::io::RunRecord& run : afmpc::run_scenario(scenario)) {
    int lowest = 1 << 30, highest = 0, others = 0;
    for (const auto& s : run.trajectory.samples) {
      const int np = s.diagnostics.horizon;
      lowest = std::min(lowest, np);
      highest = std::max(highest, np);
      others += np != 4 && np != 16 ? 1 : 0;
    }
    std::printf("%s: Np in [%d, %d], RMSE phi %.4f rad\n", run.spec->label.c_str(), lowest, highest,
                run.metrics.rmse(0));
    if (run.spec->label == "afmpc-two-level")
      expect(lowest == 4 && highest == 16 && others == 0, "the two-level run uses Np 4 and 16 only");
  }
  // 2. Directly through the C++ API, without a name.
  const afmpc::MpcController controller(afmpc::QuadrotorParams::paper(), 0.2, afmpc::MpcConfig{},
                                        std::make_unique<TwoLevelHorizon>(5, 12, 0.01), "direct");
  std::printf("direct: capacity %d, preview %d samples\n", controller.horizon_policy().capacity(),
              controller.preview_length());
  expect(controller.preview_length() == 13, "the preview covers the policy's capacity, 1 + 12 samples");
  // 3. A misspelt name is refused, at its line, with the registered names.
  try {
    (void)afmpc::io::parse_scenario(
        "name: x\nduration_s: 1\nreference: {all: 0}\ncontrollers:\n"
        "  - {type: afmpc, mpc: {horizon: {rule: two_levels}}}\n",
        "typo.yaml");
    expect(false, "the misspelt rule is refused");
  } catch (const afmpc::io::ConfigError& e) {
    std::printf("%s\n", e.what());
    const std::string text = e.what();
    expect(text.find("typo.yaml:5:") == 0 && text.find("two_level") != std::string::npos,
           "the error names the file, the line and the registered rule");
  }
  return failures == 0 ? 0 : 1;
}
