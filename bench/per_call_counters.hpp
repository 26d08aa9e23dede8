#pragma once
// The per-call counters of the step benchmarks: median_us, p99_us and max_us of the calls' own
// times (each call timed alone with steady_clock).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace afmpc::bench {

/// Sets state.counters median_us / p99_us / max_us from `us` (reordered; nothing when empty).
inline void set_per_call_counters(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  const auto quantile = [&](double q) {
    const std::size_t idx =
        std::min(us.size() - 1, static_cast<std::size_t>(q * static_cast<double>(us.size() - 1)));
    std::nth_element(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(idx), us.end());
    return us[idx];
  };
  state.counters["median_us"] = quantile(0.5);
  state.counters["p99_us"] = quantile(0.99);
  state.counters["max_us"] = *std::max_element(us.begin(), us.end());
}

}  // namespace afmpc::bench
