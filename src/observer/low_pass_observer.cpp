#include "afmpc/observer/low_pass_observer.hpp"

#include <cmath>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

Real filter_gain_of(double tau_s, double ts) {
  if (!(std::isfinite(tau_s) && tau_s > 0.0))
    AFMPC_RAISE(
        ParameterError("filter_time_constant_s", "> 0 and finite [s]", "got " + format_number(tau_s)));
  if (!(std::isfinite(ts) && ts > 0.0))
    AFMPC_RAISE(ParameterError("sample_time_s", "> 0 and finite [s]", "got " + format_number(ts)));
  return static_cast<Real>(1.0 - std::exp(-ts / tau_s));
}

}  // namespace

LowPassObserver::LowPassObserver(const ObserverConfig& config, double filter_time_constant_s,
                                 double sample_time_s)
    : paper_(config), beta_(filter_gain_of(filter_time_constant_s, sample_time_s)) {}

std::optional<Input> LowPassObserver::estimate(const State& x, const DiscreteAffineModel& model) noexcept {
  const std::optional<Input> raw = paper_.estimate(x, model);
  if (!raw) return std::nullopt;
  // The paper observer restarts (d̂ = 0) in exactly these cases; the filter restarts with it.
  if (!initialised_ || pending_ || !have_transition_) {
    filtered_ = *raw;
    initialised_ = true;
  } else {
    filtered_ += beta_ * (*raw - filtered_);
  }
  pending_ = true;
  have_transition_ = false;
  return filtered_;
}

bool LowPassObserver::record_applied_input(const Input& u_applied) noexcept {
  if (!paper_.record_applied_input(u_applied)) return false;
  pending_ = false;
  have_transition_ = true;
  return true;
}

void LowPassObserver::reset() noexcept {
  paper_.reset();
  filtered_.setZero();
  initialised_ = false;
  pending_ = false;
  have_transition_ = false;
}

std::optional<Input> LowPassObserver::current() const noexcept {
  return initialised_ ? std::optional<Input>(filtered_) : std::nullopt;
}

}  // namespace afmpc
