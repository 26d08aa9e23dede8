#pragma once
/// Latency compensation of the MPC family (docs/flight-rates.md "Measurement latency"): the
/// measurement a step receives is L samples old; the controller predicts it forward to the present
/// with the torques applied since, which it has recorded.
#include <cstddef>
#include <vector>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Largest latency the MPC family compensates, in samples (1 s at 1 kHz).
inline constexpr int kMaxLatencySamples = 1000;

/// The applied-torque history of the last L + 1 samples and the forward prediction through a known
/// measurement latency of L samples. At sample k the step receives y_k = x_{k-L} (state order of
/// model/types.hpp) and estimates the present state with the model of this step (A, B, R at ts) and
/// a matched disturbance d̂ held over the delay (G = B, as the observer's, paper §2):
///   x̂_{j+1} = A x̂_j + B (u_j + d̂) + R,  j = k-L .. k-1,  x̂_{k-L} = y_k,   x̂_k is the prediction.
/// The torques u_j are those record_applied() received (the achieved torques when the loop reports
/// them), zero before the first. L = 0 is the identity: predict() returns y_k and record_applied()
/// returns its argument, so a controller without latency is unchanged bit for bit.
/// The history is allocated at construction; record_applied() and predict() allocate nothing.
class LatencyPredictor {
 public:
  /// Throws ParameterError("measurement_latency_samples", "0 .. 1000", ...) outside that range.
  explicit LatencyPredictor(int latency_samples);
  /// The check of the constructor (MpcConfig::validate uses it too).
  static void validate_latency(int latency_samples);

  /// u_k, the torque applied at sample k [N m] (once per sample, after the step of sample k).
  /// Returns u_{k-L}, the torque applied at the sample the next step's measurement y_{k+1} = x_{k+1-L}
  /// follows from: the input of the observer's transition x_{k-L} -> x_{k+1-L}.
  const Input& record_applied(const Input& applied_nm) noexcept;
  /// x̂_k from y_k = x_{k-L} (the equation above).
  [[nodiscard]] State predict(const State& measured, const DiscreteAffineModel& model,
                              const Input& disturbance_nm) const noexcept;
  /// Forgets the history (all zero torques).
  void reset() noexcept;
  /// L.
  [[nodiscard]] int latency_samples() const noexcept { return static_cast<int>(history_.size()) - 1; }

 private:
  /// u_{k-L+i}, i = 0 .. L, after record_applied(u_k): i = 0 the oldest.
  [[nodiscard]] const Input& applied(std::size_t i) const noexcept;

  std::vector<Input> history_;  // a ring of L + 1 torques
  std::size_t oldest_ = 0;      // the slot of u_{k-L}
};

}  // namespace afmpc
