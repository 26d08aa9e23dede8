// Controller step() at flight rates (docs/flight-rates.md), on the shipped flight suite:
//  - FlightStep/<label>/<scenario>: the full step() of a controller of scenarios/flight/<scenario>.yaml
//    on the states of its own closed-loop run, replayed in order (reset between passes, untimed),
//    so each pass repeats the closed loop's decisions. do-afmpc-flight is DO-AFMPC's flight preset.
//  - Horizon/do-afmpc-flight/<scenario>/Np:<n>: the same with the preset's horizon held at n
//    prediction steps of Tp = 0.04 s (horizon_min_s = horizon_max_s = n Tp): the cost of a step
//    against the number of prediction steps, at the scenario's loop rate.
// Every call is timed alone with steady_clock; median_us / p99_us / max_us are per-call figures
// (clock overhead of about 20-30 ns included); the benchmark's own time column is the mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/controller_factory.hpp"
#include "per_call_counters.hpp"

namespace {

using namespace afmpc;
using Clock = std::chrono::steady_clock;

Scenario flight_scenario(const std::string& name) {
  return io::load_scenario(std::filesystem::path(AFMPC_SCENARIO_DIR) / "flight" / (name + ".yaml"));
}

const ControllerSpec& spec_of(const Scenario& scenario, const std::string& label) {
  for (const ControllerSpec& c : scenario.controllers) {
    if (c.label == label) return c;
  }
  throw std::runtime_error("no controller '" + label + "' in " + scenario.name);
}

/// The states of a closed-loop run and, per sample, its reference preview r(t_k + j ts).
struct Replay {
  std::vector<State> states;
  std::vector<std::vector<Output>> previews;
};

Replay record(const Scenario& scenario, Controller& controller) {
  const ClosedLoopSetup setup = closed_loop_setup(scenario);
  const Trajectory run = run_closed_loop(setup, controller);
  Replay r;
  const int length = std::max(1, controller.preview_length());
  for (const TrajectorySample& sample : run.samples) {
    r.states.push_back(sample.x);
    std::vector<Output> p;
    for (int j = 0; j < length; ++j)
      p.push_back(setup.reference.evaluate(sample.t_s + j * setup.sample_time_s));
    r.previews.push_back(std::move(p));
  }
  return r;
}

void bench_replay(benchmark::State& state, const Scenario& scenario, const ControllerSpec& spec) {
  std::unique_ptr<Controller> controller = make_controller(spec, scenario);
  const Replay replay = record(scenario, *controller);
  controller->reset();
  std::vector<double> us(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == replay.states.size()) {
      state.PauseTiming();
      controller->reset();
      k = 0;
      state.ResumeTiming();
    }
    const ReferencePreview preview{std::span<const Output>(replay.previews[k])};
    const Clock::time_point t0 = Clock::now();
    Command c = controller->step(replay.states[k], preview);
    const Clock::time_point t1 = Clock::now();
    benchmark::DoNotOptimize(c);
    us[i++] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++k;
  }
  us.resize(i);
  bench::set_per_call_counters(state, us);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const std::string name : {"f2_tracking", "f2_tracking_500hz", "f2_tracking_1khz", "f3_gusts_1khz"}) {
    for (const std::string label : {"px4-cascade", "do-afmpc-flight"}) {
      const std::string title = "FlightStep/" + label + "/" + name;
      benchmark::RegisterBenchmark(title.c_str(), [name, label](benchmark::State& s) {
        const Scenario scenario = flight_scenario(name);
        bench_replay(s, scenario, spec_of(scenario, label));
      })->Unit(benchmark::kMicrosecond);
    }
  }
  for (const std::string name : {"f2_tracking", "f2_tracking_1khz"}) {
    for (const int np : {5, 10, 20, 40, 80}) {
      const std::string title = "Horizon/do-afmpc-flight/" + name + "/Np:" + std::to_string(np);
      benchmark::RegisterBenchmark(title.c_str(), [name, np](benchmark::State& s) {
        const Scenario scenario = flight_scenario(name);
        ControllerSpec spec = spec_of(scenario, "do-afmpc-flight");
        const double horizon_s = np * *spec.mpc.timing.prediction_step_s;
        spec.mpc.timing.prediction_horizon_s = horizon_s;
        spec.mpc.timing.horizon_min_s = horizon_s;
        spec.mpc.timing.horizon_max_s = horizon_s;
        bench_replay(s, scenario, spec);
      })->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
