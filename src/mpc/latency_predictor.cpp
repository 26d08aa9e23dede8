#include "afmpc/mpc/latency_predictor.hpp"

#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

std::size_t checked_size(int latency_samples) {
  LatencyPredictor::validate_latency(latency_samples);
  return static_cast<std::size_t>(latency_samples) + 1;
}

}  // namespace

void LatencyPredictor::validate_latency(int latency_samples) {
  if (latency_samples < 0 || latency_samples > kMaxLatencySamples) {
    AFMPC_RAISE(ParameterError("measurement_latency_samples", "0 .. " + std::to_string(kMaxLatencySamples),
                               "got " + std::to_string(latency_samples)));
  }
}

LatencyPredictor::LatencyPredictor(int latency_samples)
    : history_(checked_size(latency_samples), Input::Zero()) {}

const Input& LatencyPredictor::record_applied(const Input& applied_nm) noexcept {
  if (history_.size() == 1) return applied_nm;
  // The slot of u_{k-L-1} (the oldest, no longer needed) takes u_k; u_{k-L} becomes the oldest.
  history_[oldest_] = applied_nm;
  oldest_ = oldest_ + 1 == history_.size() ? 0 : oldest_ + 1;
  return history_[oldest_];
}

const Input& LatencyPredictor::applied(std::size_t i) const noexcept {
  const std::size_t slot = oldest_ + i;
  return history_[slot < history_.size() ? slot : slot - history_.size()];
}

State LatencyPredictor::predict(const State& measured, const DiscreteAffineModel& model,
                                const Input& disturbance_nm) const noexcept {
  State x = measured;
  for (std::size_t i = 1; i < history_.size(); ++i) x = model.step(x, applied(i) + disturbance_nm);
  return x;
}

void LatencyPredictor::reset() noexcept {
  for (Input& u : history_) u.setZero();
  oldest_ = 0;
}

}  // namespace afmpc
