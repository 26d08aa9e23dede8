#pragma once
// Internal to sim: what the paper loop (closed_loop.cpp) and the flight loop (flight_loop.cpp)
// do alike each sample: the reference preview, the timed controller step, the trajectory's rows.
#include <algorithm>
#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "afmpc/control/controller.hpp"
#include "afmpc/sim/signal.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc::detail {

/// A trajectory of `controller` at ts with N + 1 default rows, to be filled in sample order.
inline Trajectory sized_trajectory(const Controller& controller, double ts, long n) {
  Trajectory trajectory;
  trajectory.controller_name = std::string(controller.name());
  trajectory.sample_time_s = ts;
  trajectory.samples.resize(static_cast<std::size_t>(n) + 1);
  return trajectory;
}

/// The preview r(t_k + j ts), j = 0 .. max(1, preview_length()) - 1, in a buffer allocated once.
class PreviewBuffer {
 public:
  PreviewBuffer(const Controller& controller, const VectorSignal& reference, double ts)
      : reference_(reference),
        ts_(ts),
        values_(static_cast<std::size_t>(std::max(1, controller.preview_length()))),
        view_(std::span<const Output>(values_)) {}
  PreviewBuffer(const PreviewBuffer&) = delete;  // view_ points into values_
  PreviewBuffer& operator=(const PreviewBuffer&) = delete;

  /// The preview at t [s].
  const ReferencePreview& at(double t) {
    for (std::size_t j = 0; j < values_.size(); ++j)
      values_[j] = reference_.evaluate(t + static_cast<double>(j) * ts_);
    return view_;
  }
  /// r(t) of the last at(t).
  [[nodiscard]] const Output& current() const { return values_.front(); }

 private:
  const VectorSignal& reference_;
  double ts_;
  std::vector<Output> values_;
  ReferencePreview view_;
};

/// controller.step(x, preview), its wall time [s] in `wall_s` (steady_clock).
inline Command timed_step(Controller& controller, const State& x, const ReferencePreview& preview,
                          double& wall_s) {
  const auto start = std::chrono::steady_clock::now();
  Command command = controller.step(x, preview);
  const auto stop = std::chrono::steady_clock::now();
  wall_s = std::chrono::duration<double>(stop - start).count();
  return command;
}

}  // namespace afmpc::detail
