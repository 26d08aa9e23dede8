#include "afmpc/mpc/horizon_rules.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

void require_int(const char* field, int value, int lo, int hi) {
  if (value < lo || value > hi) {
    AFMPC_RAISE(ParameterError(field, "within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
                               "got " + std::to_string(value)));
  }
}

/// 1 <= minimum <= initial <= maximum <= kLargestHorizon (the fields of HorizonConfig).
void require_bounds(int initial, int minimum, int maximum) {
  require_int("minimum", minimum, 1, kLargestHorizon);
  require_int("maximum", maximum, minimum, kLargestHorizon);
  require_int("initial", initial, minimum, maximum);
}

void require_positive(const char* field, double value, bool zero_allowed) {
  if (!std::isfinite(value) || value < 0.0 || (!zero_allowed && value == 0.0)) {
    AFMPC_RAISE(ParameterError(field, zero_allowed ? ">= 0 and finite" : "> 0 and finite",
                               "got " + format_number(value)));
  }
}

int as_int(double value) { return static_cast<int>(value); }  // declared integer: whole already

}  // namespace

HysteresisHorizon::HysteresisHorizon(int initial, int minimum, int maximum, int alpha, double grow_below_rad,
                                     double shrink_above_rad)
    : initial_(initial),
      minimum_(minimum),
      maximum_(maximum),
      alpha_(alpha),
      grow_below_rad_(grow_below_rad),
      shrink_above_rad_(shrink_above_rad),
      current_(initial) {
  require_bounds(initial, minimum, maximum);
  require_int("alpha", alpha, 1, kLargestHorizon);
  require_positive("grow_below_rad", grow_below_rad, false);
  require_positive("shrink_above_rad", shrink_above_rad, false);
  if (shrink_above_rad < grow_below_rad) {
    AFMPC_RAISE(ParameterError("shrink_above_rad",
                               ">= grow_below_rad (" + format_number(grow_below_rad) + ")",
                               "got " + format_number(shrink_above_rad)));
  }
}

int HysteresisHorizon::update(double tracking_error_rad) noexcept {
  const double e = tracking_error_rad;
  if (!std::isfinite(e)) return current_;
  if (e > shrink_above_rad_) {
    current_ = std::max(current_ - alpha_, minimum_);
  } else if (e < grow_below_rad_) {
    current_ = std::min(current_ + alpha_, maximum_);  // no overflow: both <= kLargestHorizon
  }
  return current_;
}

ScheduledHorizon::ScheduledHorizon(const Settings& settings) : s_(settings), current_(settings.initial) {
  require_bounds(s_.initial, s_.minimum, s_.maximum);
  require_int("calm_horizon", s_.calm_horizon, s_.minimum, s_.maximum);
  require_int("transient_horizon", s_.transient_horizon, s_.minimum, s_.maximum);
  require_positive("full_error_rad", s_.full_error_rad, false);
  require_positive("rate_weight_s", s_.rate_weight_s, true);
  require_int("max_step", s_.max_step, 1, kLargestHorizon);
  require_positive("sample_time_s", s_.sample_time_s, false);
}

void ScheduledHorizon::reset() noexcept {
  current_ = s_.initial;
  previous_error_rad_ = 0.0;
  have_previous_ = false;
}

int ScheduledHorizon::update(double tracking_error_rad) noexcept {
  const double e = tracking_error_rad;
  if (!std::isfinite(e)) return current_;
  const double rate = have_previous_ ? (e - previous_error_rad_) / s_.sample_time_s : 0.0;
  previous_error_rad_ = e;
  have_previous_ = true;
  const double s =
      std::min<double>(1.0, (e + s_.rate_weight_s * std::max<double>(0.0, rate)) / s_.full_error_rad);
  const int target = static_cast<int>(
      std::lround(s_.calm_horizon + (s_.transient_horizon - s_.calm_horizon) * std::max<double>(0.0, s)));
  const int step = std::clamp(target - current_, -s_.max_step, s_.max_step);
  current_ = std::clamp(current_ + step, s_.minimum, s_.maximum);
  return current_;
}

PredictedCostHorizon::PredictedCostHorizon(int initial, int minimum, int maximum, int candidate_count,
                                           double compute_penalty)
    : initial_(initial),
      minimum_(minimum),
      maximum_(maximum),
      compute_penalty_(compute_penalty),
      current_(initial) {
  require_bounds(initial, minimum, maximum);
  require_int("candidate_count", candidate_count, 2, kMaxCandidates);
  require_positive("compute_penalty", compute_penalty, true);
  const double spacing = static_cast<double>(maximum - minimum) / (candidate_count - 1);
  for (int i = 0; i < candidate_count; ++i) {
    const int c = minimum + static_cast<int>(std::lround(i * spacing));
    if (count_ == 0 || candidates_[count_ - 1] != c) candidates_[count_++] = c;  // rising: repeats adjacent
  }
}

int PredictedCostHorizon::update(double /*tracking_error_rad*/) noexcept { return current_; }

int PredictedCostHorizon::update(double tracking_error_rad, HorizonCostProbe& probe) noexcept {
  if (!std::isfinite(tracking_error_rad)) return current_;
  double best_score = std::numeric_limits<double>::infinity();
  for (const int c : candidates()) {
    const double cost = probe.optimal_cost(c);
    const double score = cost / c + compute_penalty_ * c;
    if (score < best_score) {  // strict: a tie keeps the shorter candidate
      best_score = score;
      current_ = c;
    }
  }
  return current_;  // unchanged when no candidate's QP was solved (every score infinite)
}

std::vector<HorizonRuleDefinition> improved_horizon_rules() {
  std::vector<HorizonRuleDefinition> rules;
  rules.push_back({"hysteresis",
                   "the paper's rule with a dead band: shrink above shrink_above_rad, grow below "
                   "grow_below_rad, else hold",
                   {{"grow_below_rad", 0.005, 1e-9, 10.0, false, "Np grows while e(k) is below it [rad]"},
                    {"shrink_above_rad", 0.02, 1e-9, 10.0, false, "Np shrinks while e(k) is above it [rad]"}},
                   [](const HorizonRuleArgs& a) {
                     const HorizonConfig& c = a.config();
                     return std::make_unique<HysteresisHorizon>(c.initial, c.minimum, c.maximum, c.alpha,
                                                                a.parameter("grow_below_rad"),
                                                                a.parameter("shrink_above_rad"));
                   }});
  rules.push_back(
      {"scheduled",
       "Np scheduled between calm_horizon and transient_horizon from e(k) and its rate, moving by at most "
       "max_step per sample",
       {{"calm_horizon", 20, 1, kLargestHorizon, true, "Np at zero error [prediction steps]"},
        {"transient_horizon", 3, 1, kLargestHorizon, true,
         "Np at an error of full_error_rad or more [prediction steps]"},
        {"full_error_rad", 0.1, 1e-9, 10.0, false, "the error at which Np reaches transient_horizon [rad]"},
        {"rate_weight_s", 0.0, 0.0, 100.0, false, "tau: look-ahead on a growing error, e + tau de/dt [s]"},
        {"max_step", 1, 1, kLargestHorizon, true, "largest change of Np per sample [prediction steps]"}},
       [](const HorizonRuleArgs& a) {
         const HorizonConfig& c = a.config();
         ScheduledHorizon::Settings s;
         s.initial = c.initial;
         s.minimum = c.minimum;
         s.maximum = c.maximum;
         s.calm_horizon = as_int(a.parameter("calm_horizon"));
         s.transient_horizon = as_int(a.parameter("transient_horizon"));
         s.full_error_rad = a.parameter("full_error_rad");
         s.rate_weight_s = a.parameter("rate_weight_s");
         s.max_step = as_int(a.parameter("max_step"));
         s.sample_time_s = a.timing().sample_time_s;
         return std::make_unique<ScheduledHorizon>(s);
       }});
  rules.push_back(
      {"predicted_cost",
       "Np = the candidate in [minimum, maximum] of least predicted cost per prediction step plus "
       "compute_penalty Np (solves candidate_count QPs per step)",
       {{"candidate_count", 3, 2, PredictedCostHorizon::kMaxCandidates, true,
         "K candidates evenly spread over [minimum, maximum]"},
        {"compute_penalty", 0.0, 0.0, 1e6, false, "lambda: cost charged per prediction step of Np"}},
       [](const HorizonRuleArgs& a) {
         const HorizonConfig& c = a.config();
         return std::make_unique<PredictedCostHorizon>(c.initial, c.minimum, c.maximum,
                                                       as_int(a.parameter("candidate_count")),
                                                       a.parameter("compute_penalty"));
       }});
  return rules;
}

}  // namespace afmpc
