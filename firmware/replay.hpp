#pragma once
/// Replay of a recorded closed-loop run through a controller of the core (docs/embedded.md):
/// the measured states x_k and the references of a run of the host double build go in, the
/// commands come out and are compared with the recorded ones. Used by the firmware test program
/// (firmware/main.cpp, under QEMU) and by the core's host tests (tests/core), in either scalar.
/// Core-only: no I/O, no exceptions, no allocation in replay().
#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/control/controller.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc::embedded {

/// One row of a recording (the generated tests/data/embedded/*.inc): x_k and u_k.
struct RecordedSample {
  double x[kStateDim];  ///< measured state [rad, rad/s]
  double u[kInputDim];  ///< the host double build's command [N m]
};
/// r(t_j) [rad].
struct RecordedReference {
  double r[kOutputDim];
};

/// A recording: kSamples rows and kSamples + kPreview - 1 references.
struct Recording {
  std::span<const RecordedSample> samples;
  std::span<const RecordedReference> reference;
  int preview = 1;
  double sample_time_s = 0.0;
};

/// Largest preview the replay holds (DO-AFMPC's 1 + Np_max = 21).
inline constexpr int kMaxPreview = 64;

/// The largest |u_k - u_rec,k| the replay accepts [N m]. Double build: the same code on the same
/// inputs (the replay is exact; 1e-9 leaves room for another compiler's contraction). Float
/// build: the measured largest deviation over a whole run is 1.2e-5 N m for DO-AFMPC (x86-64
/// float host build; 8.7e-6 on the Cortex-M4F) and 2.3e-7 N m for px4-cascade, against commands
/// of up to 0.21 N m (DO-AFMPC) and 0.40 N m (px4-cascade); 1e-4 N m keeps a factor 8 of margin
/// (docs/embedded.md).
inline constexpr Real kCommandTolerance = scalar_tolerance(1e-9, 1e-4);

/// What a replay found.
struct ReplayResult {
  int steps = 0;
  Real max_error = 0;  ///< max over k and axes of |u_k - u_rec,k| [N m]
  int worst_step = -1;
  int worst_axis = -1;
  bool finite = true;  ///< every command was finite
};

/// The DO-AFMPC of the recordings: the paper's settings (MpcConfig's defaults: Q = I, W = 0.1 I,
/// Nc = 3, adaptive Np in [3, 20] from 10, fuzzy 3 x 3 grid, zoh) and the observer (Lambda = 0.5 I,
/// paper compensation), on the paper's nominal parameters.
inline MpcConfig do_afmpc_config() {
  MpcConfig config;
  config.observer = ObserverConfig{};
  return config;
}

/// Runs `controller` over the recording; `on_step(k)` is called before and `after_step(k)` after
/// each step() (the firmware counts instructions between them). No allocation.
template <class Before, class After>
ReplayResult replay(Controller& controller, const Recording& recording, Before&& on_step,
                    After&& after_step) {
  ReplayResult result;
  std::array<Output, kMaxPreview> preview{};
  if (recording.preview < 1 || recording.preview > kMaxPreview) return result;  // steps = 0: a failure
  const int p = recording.preview;
  controller.reset();
  const auto n = static_cast<int>(recording.samples.size());
  for (int k = 0; k < n; ++k) {
    const RecordedSample& row = recording.samples[static_cast<std::size_t>(k)];
    State x;
    for (int i = 0; i < kStateDim; ++i) x(i) = static_cast<Real>(row.x[i]);
    for (int j = 0; j < p; ++j) {
      const RecordedReference& r = recording.reference[static_cast<std::size_t>(k + j)];
      preview[static_cast<std::size_t>(j)] =
          Output(static_cast<Real>(r.r[0]), static_cast<Real>(r.r[1]), static_cast<Real>(r.r[2]));
    }
    on_step(k);
    const Command command = controller.step(x, ReferencePreview(std::span<const Output>(preview.data(), p)));
    after_step(k);
    for (int i = 0; i < kInputDim; ++i) {
      const Real u = command.torque(i);
      if (!std::isfinite(u)) result.finite = false;
      const Real error = std::abs(u - static_cast<Real>(row.u[i]));
      if (!(error <= result.max_error)) {
        result.max_error = error;
        result.worst_step = k;
        result.worst_axis = i;
      }
    }
    ++result.steps;
  }
  return result;
}

inline ReplayResult replay(Controller& controller, const Recording& recording) {
  return replay(
      controller, recording, [](int) {}, [](int) {});
}

}  // namespace afmpc::embedded
