#pragma once
/// Settings of the prediction-horizon policy (paper §3.2).
namespace afmpc {

enum class HorizonRule {
  fixed,               ///< Np = initial for ever
  adaptive,            ///< paper's rule kept within [min, max] (default bounds [Nc, 20])
  adaptive_unbounded,  ///< paper's literal rule: Np >= 1, no configured maximum (allocation_cap)
};

struct HorizonConfig {
  HorizonRule rule = HorizonRule::adaptive;
  int initial = 10;             ///< Np at start (docs/experiments.md: 10)
  int minimum = 3;              ///< Np_min (docs/experiments.md: Nc)
  int maximum = 20;             ///< Np_max (docs/experiments.md: 20)
  double threshold_rad = 0.01;  ///< e(k) threshold (paper §3.2: 0.01)
  int alpha = 1;                ///< step of the rule (paper: 1)
  int allocation_cap = 200;     ///< adaptive_unbounded only: the largest Np storage is sized for
  /// Largest Np the policy can produce (for preallocation).
  [[nodiscard]] int capacity() const;
  void validate() const;  ///< throws ParameterError
};

}  // namespace afmpc
