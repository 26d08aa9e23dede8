#include "afmpc/sim/plant.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
long integer_multiple(double duration, double step) noexcept {
  if (!(std::isfinite(duration) && std::isfinite(step) && duration > 0.0 && step > 0.0)) return 0;
  const double ratio = duration / step;
  const double n = std::round(ratio);
  if (n < 1.0 || n > 1e15) return 0;
  if (std::abs(ratio - n) > 1e-9 * n) return 0;
  return static_cast<long>(n);
}

void PlantConfig::validate() const {
  if (!std::isfinite(integration_step_s) || integration_step_s <= 0.0) {
    throw ParameterError("integration_step_s", "> 0 and finite", "got " + format_number(integration_step_s));
  }
}

Plant::Plant(const QuadrotorParams& true_params, PlantConfig config, VectorSignal disturbance)
    : params_(true_params), step_s_(config.integration_step_s), disturbance_(std::move(disturbance)) {
  try {
    params_.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("true_params");
  }
  config.validate();
  bounds_ = input_bounds(params_);
}

long Plant::steps_in(double duration) const {
  const long n = integer_multiple(duration, step_s_);
  if (n == 0) {
    throw ParameterError(
        "duration_s",
        "a positive integer multiple of the integration step (" + format_number(step_s_) + " s)",
        "got " + format_number(duration));
  }
  return n;
}

template <class DisturbanceAt>
State Plant::integrate(const State& x, const Input& u, double t0, double duration,
                       const DisturbanceAt& disturbance_at) const {
  const long n = steps_in(duration);
  const double h = step_s_;
  auto f = [&](const State& s, double t) -> State { return dynamics(params_, s, u + disturbance_at(t)); };
  State s = x;
  for (long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    const State k1 = f(s, t);
    const State k2 = f(s + 0.5 * h * k1, t + 0.5 * h);
    const State k3 = f(s + 0.5 * h * k2, t + 0.5 * h);
    const State k4 = f(s + h * k3, t + h);
    s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

State Plant::advance(const State& x, const Input& u_cmd, double t0, double duration) const {
  return integrate(x, applied(u_cmd), t0, duration, [this](double t) { return disturbance(t); });
}

State Plant::advance(const State& x, const Input& u_cmd, double t0, double duration,
                     const std::function<Input(double)>& extra) const {
  return integrate(x, applied(u_cmd), t0, duration,
                   [this, &extra](double t) -> Input { return disturbance(t) + extra(t); });
}

}  // namespace afmpc
