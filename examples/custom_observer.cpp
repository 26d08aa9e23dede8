// Adding an observer law in one file (docs/extending.md "Observer laws"): a law class, its
// registration under a name with its own setting, and a scenario that names it. Nothing in the
// library is edited. Built by the build (tests/CMakeLists.txt) and run by the test
// examples.custom_observer, which checks what it prints.
//
// The law, "moving_average": d̂_k = (1 / n) sum_{j=0}^{n-1} d̂p_{k-j}, the mean of the paper
// observer's last n = window_samples estimates (fewer right after a start), a finite-memory
// alternative to the built-in low-pass.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/observer/observer_registry.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace {

using afmpc::Input;

class MovingAverageObserver final : public afmpc::ObserverLaw {
 public:
  static constexpr int kLongest = 64;  // fixed storage: estimate() allocates nothing
  MovingAverageObserver(const afmpc::ObserverConfig& config, int window) : paper_(config), window_(window) {}
  std::optional<Input> estimate(const afmpc::State& x,
                                const afmpc::DiscreteAffineModel& m) noexcept override {
    const bool restart = !paper_.initialised() || pending_;  // the paper observer restarts then too
    const std::optional<Input> raw = paper_.estimate(x, m);
    if (!raw) return std::nullopt;
    if (restart) filled_ = next_ = 0;
    ring_[static_cast<std::size_t>(next_)] = *raw;
    next_ = (next_ + 1) % window_;
    filled_ = std::min(filled_ + 1, window_);
    mean_.setZero();
    for (int j = 0; j < filled_; ++j) mean_ += ring_[static_cast<std::size_t>(j)];
    mean_ /= filled_;
    pending_ = true;
    return mean_;
  }
  bool record_applied_input(const Input& u) noexcept override {
    if (!paper_.record_applied_input(u)) return false;
    pending_ = false;
    return true;
  }
  void reset() noexcept override {
    paper_.reset();
    filled_ = next_ = 0;
    pending_ = false;
  }
  [[nodiscard]] std::optional<Input> current() const noexcept override {
    return paper_.initialised() ? std::optional<Input>(mean_) : std::nullopt;
  }

 private:
  afmpc::DisturbanceObserver paper_;
  int window_;
  std::array<Input, kLongest> ring_{};
  Input mean_ = Input::Zero();
  int filled_ = 0;  // valid entries of ring_, at most window_
  int next_ = 0;    // where the next estimate goes
  bool pending_ = false;
};

void register_moving_average() {
  afmpc::register_observer_law({"moving_average",
                                "the mean of the paper observer's last window_samples estimates",
                                {{"window_samples", 4, 1, MovingAverageObserver::kLongest, true,
                                  "n, the estimates averaged [samples]"}},
                                [](const afmpc::ObserverLawArgs& a) {
                                  return std::make_unique<MovingAverageObserver>(
                                      a.config(), static_cast<int>(a.parameter("window_samples")));
                                }});
}

// E3's hover under a sinusoidal torque (scenarios/e3_disturbance.yaml), shortened to 20 s.
constexpr const char* kScenario = R"(
name: moving-average-demo
sample_time_s: 0.2
duration_s: 20
reference: {all: 0}
disturbance:
  all: {sine: {amplitude: 0.1, frequency_hz: 0.0318}}
controllers:
  - afmpc
  - do-afmpc
  - {type: do-afmpc, label: do-afmpc-moving-average, mpc: {observer: {law: moving_average, window_samples: 3}}}
)";

}  // namespace

int main() {
  register_moving_average();
  int failures = 0;
  auto expect = [&failures](bool ok, const char* what) {
    if (!ok) std::printf("FAILED: %s\n", what);
    failures += ok ? 0 : 1;
  };
  // 1. By name, from a scenario file: the law rejects the disturbance as the paper's does.
  const afmpc::Scenario scenario = afmpc::io::parse_scenario(kScenario, "moving-average-demo.yaml");
  double rmse_afmpc = 0.0, rmse_average = 0.0;
  for (const afmpc::io::RunRecord& run : afmpc::run_scenario(scenario)) {
    std::printf("%s: RMSE phi %.4f rad\n", run.spec->label.c_str(), run.metrics.rmse(0));
    if (run.spec->label == "afmpc") rmse_afmpc = run.metrics.rmse(0);
    if (run.spec->label == "do-afmpc-moving-average") rmse_average = run.metrics.rmse(0);
  }
  expect(rmse_average > 0.0 && rmse_average < 0.5 * rmse_afmpc,
         "the moving-average observer at least halves the RMSE of afmpc without an observer");
  // 2. Directly through the C++ API, without a name.
  afmpc::MpcConfig config;
  config.observer = afmpc::ObserverConfig{};
  const afmpc::MpcController controller(afmpc::QuadrotorParams::paper(), 0.2, config, nullptr,
                                        std::make_unique<MovingAverageObserver>(*config.observer, 5),
                                        "direct");
  expect(dynamic_cast<const MovingAverageObserver*>(controller.observer_law()) != nullptr,
         "the controller steps the program's own law");
  // 3. A misspelt name is refused, at its line, with the registered names and the nearest.
  try {
    (void)afmpc::io::parse_scenario(
        "name: x\nduration_s: 1\nreference: {all: 0}\ncontrollers:\n"
        "  - {type: do-afmpc, mpc: {observer: {law: moving_averag}}}\n",
        "typo.yaml");
    expect(false, "the misspelt law is refused");
  } catch (const afmpc::io::ConfigError& e) {
    std::printf("%s\n", e.what());
    const std::string text = e.what();
    expect(text.find("typo.yaml:5:") == 0 && text.find("did you mean 'moving_average'") != std::string::npos,
           "the error names the file, the line and the nearest registered law");
  }
  return failures == 0 ? 0 : 1;
}
