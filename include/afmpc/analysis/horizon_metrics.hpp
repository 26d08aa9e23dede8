#pragma once
/// Statistics of a run's prediction-horizon trajectory Np(k) (docs/horizon-policies.md "Report"):
/// how far the adaptive rule moves the horizon, and how often it turns back.
#include <optional>
#include <span>

#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// Over the steps k whose QP ran (Np(k) > 0; faults and non-MPC controllers have Np = 0):
///   mean = (1/n) sum Np(k),  changes = #{k : Np(k) != Np(k-1)},
///   reversals = #{k : dNp(k) != 0 and sign dNp(k) = -sign dNp(j)}, j < k the last step with
///   dNp(j) != 0 (the horizon turns back), dNp(k) = Np(k) - Np(k-1) between consecutive such steps;
///   reversal_share = reversals / (n - 1), the share of step-to-step transitions that reverse
///   (0 when n < 2). The paper's rule (§3.2) reverses on every crossing of its threshold.
struct HorizonStats {
  int steps = 0;  ///< n
  int minimum = 0;
  int maximum = 0;
  double mean = 0.0;
  int changes = 0;
  int reversals = 0;
  double reversal_share = 0.0;
};

/// The statistics of the sequence `horizons` (entries <= 0 are skipped); nullopt when none is > 0.
std::optional<HorizonStats> horizon_stats(std::span<const int> horizons);

/// The same for the Np column of a run's diagnostics.
std::optional<HorizonStats> horizon_stats(const Trajectory& trajectory);

}  // namespace afmpc
