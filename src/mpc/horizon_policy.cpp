#include "afmpc/mpc/horizon_policy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

void require_range(const char* field, int value, int lo, int hi, const std::string& allowed) {
  if (value < lo || value > hi) AFMPC_RAISE(ParameterError(field, allowed, "got " + std::to_string(value)));
}

void validate_rule(int initial, int minimum, int maximum, double threshold_rad, int alpha,
                   const char* maximum_field) {
  require_range("minimum", minimum, 1, kLargestHorizon, "1 .. " + std::to_string(kLargestHorizon));
  require_range(maximum_field, maximum, minimum, kLargestHorizon,
                ">= minimum (" + std::to_string(minimum) + ") and <= " + std::to_string(kLargestHorizon));
  require_range("initial", initial, minimum, maximum,
                "within [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
  if (!std::isfinite(threshold_rad) || threshold_rad <= 0.0) {
    AFMPC_RAISE(
        ParameterError("threshold_rad", "> 0 and finite [rad]", "got " + format_number(threshold_rad)));
  }
  require_range("alpha", alpha, 1, kLargestHorizon, ">= 1");
}

}  // namespace

FixedHorizon::FixedHorizon(int horizon) : horizon_(horizon) {
  require_range("initial", horizon, 1, kLargestHorizon, "1 .. " + std::to_string(kLargestHorizon));
}

AdaptiveHorizon::AdaptiveHorizon(int initial, int minimum, int maximum, double threshold_rad, int alpha,
                                 bool report_cap)
    : initial_(initial),
      minimum_(minimum),
      maximum_(maximum),
      alpha_(alpha),
      threshold_rad_(threshold_rad),
      report_cap_(report_cap),
      current_(initial) {
  validate_rule(initial, minimum, maximum, threshold_rad, alpha, report_cap ? "allocation_cap" : "maximum");
}

int AdaptiveHorizon::update(double tracking_error_rad) noexcept {
  cap_reached_ = false;
  if (!std::isfinite(tracking_error_rad)) return current_;
  if (tracking_error_rad > threshold_rad_) {
    current_ = std::max(current_ - alpha_, minimum_);
  } else {
    const int wanted = current_ + alpha_;  // no overflow: both <= kLargestHorizon
    cap_reached_ = report_cap_ && wanted > maximum_;
    current_ = std::min(wanted, maximum_);
  }
  return current_;
}

void AdaptiveHorizon::reset() noexcept {
  current_ = initial_;
  cap_reached_ = false;
}

}  // namespace afmpc
