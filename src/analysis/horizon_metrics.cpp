#include "afmpc/analysis/horizon_metrics.hpp"

#include <algorithm>
#include <vector>

namespace afmpc {

std::optional<HorizonStats> horizon_stats(std::span<const int> horizons) {
  HorizonStats s;
  double sum = 0.0;
  int previous = 0, last_direction = 0;
  for (const int np : horizons) {
    if (np <= 0) continue;
    sum += np;
    if (s.steps == 0) {
      s.minimum = s.maximum = np;
    } else {
      s.minimum = std::min(s.minimum, np);
      s.maximum = std::max(s.maximum, np);
      const int direction = (np > previous) - (np < previous);
      if (direction != 0) {
        ++s.changes;
        if (direction == -last_direction) ++s.reversals;
        last_direction = direction;
      }
    }
    previous = np;
    ++s.steps;
  }
  if (s.steps == 0) return std::nullopt;
  s.mean = sum / s.steps;
  s.reversal_share = s.steps > 1 ? static_cast<double>(s.reversals) / (s.steps - 1) : 0.0;
  return s;
}

std::optional<HorizonStats> horizon_stats(const Trajectory& trajectory) {
  std::vector<int> horizons;
  horizons.reserve(trajectory.size());
  for (const TrajectorySample& s : trajectory.samples) horizons.push_back(s.diagnostics.horizon);
  return horizon_stats(horizons);
}

}  // namespace afmpc
