// Controller step() benchmarks (docs/controller-performance.md).
//  - Step/<controller>/Np:<n>: the full Controller::step() on the state sequence of that same
//    controller's own closed-loop E2 run (40 s, ts = 0.2 s, 201 samples), replayed in order; at the
//    end of the sequence the controller is reset (outside the timed region), so each pass repeats
//    exactly the decisions (warm starts, active sets) of the closed loop.
//    MPC variants run at a fixed Np (afmpc/do-afmpc: adaptive rule with initial = min = max = Np,
//    so the adaptive code path runs); "preset" entries use the docs/experiments.md adaptive [Nc, 20].
//  - Split/<part>: the parts of a DO-AFMPC step at Np = 20, each on the same replayed sequence:
//    membership + blend (FuzzyModel::blend), observer (estimate + record_applied_input),
//    condensing (Condenser::condense) and the QP (qp::Solver::solve, warm-started as in step()).
// Every call is timed alone with steady_clock into a preallocated array; the counters median_us
// and p99_us are the median and 99th percentile of those per-call times (clock overhead of about
// 20-30 ns included). The benchmark's own time column is the mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/pid/pid_controller.hpp"
#include "afmpc/qp/solver.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "per_call_counters.hpp"

namespace {

using namespace afmpc;
using Clock = std::chrono::steady_clock;

constexpr double kTs = 0.2;
constexpr int kPreview = 21;  // 1 + largest Np

/// A controller type's registered name (include/afmpc/sim/controller_registry.hpp).
using Kind = const char*;

/// np > 0: that horizon for ever; np = 0: the docs/experiments.md preset horizon.
MpcConfig config_of(Kind kind, int np) {
  MpcConfig c = mpc_preset(kind);
  const bool adaptive = c.horizon.rule == "adaptive";
  if (np > 0) {
    c.horizon.initial = np;
    if (adaptive) c.horizon.minimum = c.horizon.maximum = np;
  }
  return c;
}

std::unique_ptr<Controller> make(Kind kind, int np) {
  const QuadrotorParams params;
  if (std::string_view(kind) == "pid") return std::make_unique<PidController>(params, kTs);
  return std::make_unique<MpcController>(params, kTs, config_of(kind, np), kind);
}

ClosedLoopSetup e2_setup() {
  ClosedLoopSetup s;
  s.sample_time_s = kTs;
  s.duration_s = 40.0;
  s.reference.channels[0].terms = {SignalTerm::sine_term(0.3, 0.1, 0.0)};
  s.reference.channels[1].terms = {SignalTerm::sine_term(0.3, 0.1, std::numbers::pi / 2.0)};
  s.reference.channels[2].terms = {SignalTerm::sine_term(0.3, 0.05, 0.0)};
  return s;
}

/// A closed-loop sequence: the run's states, previews r(t_k + j ts) and samples.
struct Sequence {
  Trajectory run;
  std::vector<std::vector<Output>> previews;
  [[nodiscard]] std::size_t size() const { return run.size(); }
  [[nodiscard]] ReferencePreview preview(std::size_t k) const {
    return ReferencePreview(std::span<const Output>(previews[k]));
  }
};

Sequence record(Controller& controller) {
  const ClosedLoopSetup setup = e2_setup();
  Sequence s;
  s.run = run_closed_loop(setup, controller);
  for (const TrajectorySample& sample : s.run.samples) {
    std::vector<Output> p;
    for (int j = 0; j < kPreview; ++j) p.push_back(setup.reference.evaluate(sample.t_s + j * kTs));
    s.previews.push_back(std::move(p));
  }
  return s;
}

/// Per-call timing: body(k) is timed alone; between_passes() runs untimed after each pass.
template <class Body, class Between>
void timed(benchmark::State& state, std::size_t period, Body&& body, Between&& between_passes) {
  std::vector<double> us(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == period) {
      state.PauseTiming();
      between_passes();
      k = 0;
      state.ResumeTiming();
    }
    const Clock::time_point t0 = Clock::now();
    body(k);
    const Clock::time_point t1 = Clock::now();
    us[i++] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++k;
  }
  us.resize(i);
  bench::set_per_call_counters(state, us);
}

void bench_step(benchmark::State& state, Kind kind, int np) {
  std::unique_ptr<Controller> controller = make(kind, np);
  const Sequence seq = record(*controller);
  controller->reset();
  timed(
      state, seq.size(),
      [&](std::size_t k) {
        Command c = controller->step(seq.run[k].x, seq.preview(k));
        benchmark::DoNotOptimize(c);
      },
      [&] { controller->reset(); });
}

/// The inputs of each step of a DO-AFMPC run at Np = 20, for the split benchmarks.
struct SplitData {
  MpcConfig config = config_of("do-afmpc", 20);
  QuadrotorParams params;
  FuzzyModel model{params, kTs, config.fuzzy};
  Sequence seq;
  std::vector<DiscreteAffineModel> blended;
  std::vector<StepInputs> inputs;
  std::vector<qp::Problem> problems;
  SplitData() {
    MpcController c(params, kTs, config, "do-afmpc");
    seq = record(c);
    const InputBounds bounds = input_bounds(params);
    Condenser condenser(CondenserConfig::from(config));
    Input u_prev = Input::Zero();
    for (std::size_t k = 0; k < seq.size(); ++k) {
      DiscreteAffineModel m;
      model.blend(seq.run[k].x, m);
      blended.push_back(m);
      StepInputs in;
      in.state = seq.run[k].x;
      in.previous_input = u_prev;  // paper mode: the previous u_c
      in.lower = bounds.lower();
      in.upper = bounds.upper;
      in.rate_limit = config.rate_limit_fraction * bounds.upper;
      inputs.push_back(in);
      problems.push_back(condenser.condense(m, 20, in, seq.preview(k)));
      u_prev = seq.run[k].diagnostics.optimiser_command;
    }
  }
};

const SplitData& split_data() {
  static const SplitData data;
  return data;
}

void bench_blend(benchmark::State& state) {
  const SplitData& d = split_data();
  DiscreteAffineModel out;
  std::array<double, kMaxRules> mu{};
  const std::span<double> memberships(mu.data(), static_cast<std::size_t>(d.model.rule_count()));
  timed(
      state, d.seq.size(),
      [&](std::size_t k) {
        benchmark::DoNotOptimize(d.model.blend(d.seq.run[k].x, out, memberships));
        benchmark::ClobberMemory();
      },
      [] {});
}

void bench_observer(benchmark::State& state) {
  const SplitData& d = split_data();
  DisturbanceObserver observer(*d.config.observer);
  timed(
      state, d.seq.size(),
      [&](std::size_t k) {
        auto e = observer.estimate(d.seq.run[k].x, d.blended[k]);
        benchmark::DoNotOptimize(e);
        benchmark::DoNotOptimize(observer.record_applied_input(d.seq.run[k].command));
      },
      [&] { observer.reset(); });
}

void bench_condense(benchmark::State& state) {
  const SplitData& d = split_data();
  Condenser condenser(CondenserConfig::from(d.config));
  timed(
      state, d.seq.size(),
      [&](std::size_t k) {
        const qp::Problem& p = condenser.condense(d.blended[k], 20, d.inputs[k], d.seq.preview(k));
        benchmark::DoNotOptimize(&p);
        benchmark::ClobberMemory();
      },
      [] {});
}

void bench_qp(benchmark::State& state) {
  const SplitData& d = split_data();
  const int n = kInputDim * d.config.control_horizon;
  qp::Solver solver(n, n, qp::Settings{.max_iterations = d.config.max_qp_iterations});
  bool first = true;
  timed(
      state, d.seq.size(),
      [&](std::size_t k) {
        benchmark::DoNotOptimize(solver.solve(d.problems[k], first ? qp::Start::cold : qp::Start::warm));
        first = false;
      },
      [&] {
        solver.reset_warm_start();
        first = true;
      });
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RegisterBenchmark("Step/pid", [](benchmark::State& s) {
    bench_step(s, "pid", 0);
  })->Unit(benchmark::kMicrosecond);
  for (const Kind kind : {"mpc", "fuzzy-mpc", "afmpc", "do-afmpc"}) {
    for (const int np : {3, 6, 10, 20}) {
      const std::string name = std::string("Step/") + kind + "/Np:" + std::to_string(np);
      benchmark::RegisterBenchmark(name.c_str(), [kind, np](benchmark::State& s) {
        bench_step(s, kind, np);
      })->Unit(benchmark::kMicrosecond);
    }
  }
  for (const Kind kind : {"afmpc", "do-afmpc"}) {
    const std::string name = std::string("Step/") + kind + "/preset";
    benchmark::RegisterBenchmark(name.c_str(), [kind](benchmark::State& s) {
      bench_step(s, kind, 0);
    })->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("Split/do-afmpc/Np:20/blend", bench_blend)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Split/do-afmpc/Np:20/observer", bench_observer)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Split/do-afmpc/Np:20/condense", bench_condense)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Split/do-afmpc/Np:20/qp", bench_qp)->Unit(benchmark::kMicrosecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
