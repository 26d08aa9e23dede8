#include "afmpc/fuzzy/fuzzy_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

std::size_t checked_rule(int rule, int rule_count) {
  if (rule < 0 || rule >= rule_count) {
    AFMPC_RAISE(
        std::out_of_range("FuzzyModel: rule " + std::to_string(rule) + " of " + std::to_string(rule_count)));
  }
  return static_cast<std::size_t>(rule);
}

}  // namespace

FuzzyModel::FuzzyModel(const QuadrotorParams& nominal, Real ts_s, const FuzzyModelConfig& config) {
  nominal.validate();
  config.validate();
  ts_s_ = ts_s;
  sigma_rad_ = config.sigma_rad;
  method_ = config.discretisation;
  owned_.reserve(config.phi_points_rad.size() * config.theta_points_rad.size());
  for (const Real phi : config.phi_points_rad) {
    for (const Real theta : config.theta_points_rad) {
      State x0 = State::Zero();
      x0(state_index::kPhi) = phi;
      x0(state_index::kTheta) = theta;
      const DiscreteAffineModel m =
          discretise(linearise(nominal, x0, Input::Zero()), ts_s, config.discretisation);
      FuzzyRuleData& rule = owned_.emplace_back();
      rule.phi_rad = phi;
      rule.theta_rad = theta;
      Eigen::Map<StateMatrix>(rule.a) = m.a;
      Eigen::Map<InputMatrix>(rule.b) = m.b;
      Eigen::Map<State>(rule.r) = m.r;
    }
  }
}

FuzzyModel FuzzyModel::hover(const QuadrotorParams& nominal, Real ts_s, Discretisation method) {
  FuzzyModelConfig config;
  config.phi_points_rad = {0.0};
  config.theta_points_rad = {0.0};
  config.discretisation = method;
  return FuzzyModel(nominal, ts_s, config);
}

FuzzyModel FuzzyModel::referencing(std::span<const FuzzyRuleData> rules, Real ts_s, Real sigma_rad,
                                   Discretisation method) {
  if (rules.empty() || rules.size() > static_cast<std::size_t>(kMaxFuzzyRules)) {
    AFMPC_RAISE(ParameterError("rules", "1 .. " + std::to_string(kMaxFuzzyRules),
                               "got " + std::to_string(rules.size())));
  }
  if (!std::isfinite(sigma_rad) || sigma_rad <= 0.0)
    AFMPC_RAISE(ParameterError("sigma_rad", "> 0 and finite", "got " + format_number(sigma_rad)));
  if (!std::isfinite(ts_s) || ts_s <= 0.0)
    AFMPC_RAISE(ParameterError("ts", "> 0 and finite [s]", "got " + format_number(ts_s)));
  FuzzyModel out;
  out.referenced_ = rules;
  out.ts_s_ = ts_s;
  out.sigma_rad_ = sigma_rad;
  out.method_ = method;
  return out;
}

OperatingPoint FuzzyModel::operating_point(int rule) const {
  const FuzzyRuleData& r = rules()[checked_rule(rule, rule_count())];
  return {r.phi_rad, r.theta_rad};
}

DiscreteAffineModel FuzzyModel::local_model(int rule) const {
  const FuzzyRuleData& r = rules()[checked_rule(rule, rule_count())];
  DiscreteAffineModel m;
  m.a = Eigen::Map<const StateMatrix>(r.a);
  m.b = Eigen::Map<const InputMatrix>(r.b);
  m.r = Eigen::Map<const State>(r.r);
  return m;
}

bool FuzzyModel::memberships(Real phi_rad, Real theta_rad, std::span<Real> out) const noexcept {
  const int rules = rule_count();
  const std::size_t written = std::min(out.size(), static_cast<std::size_t>(rules));
  std::array<Real, kMaxFuzzyRules> exponent{};
  Real largest = -std::numeric_limits<Real>::infinity();
  const Real scale = 1.0 / (2.0 * sigma_rad_ * sigma_rad_);
  const std::span<const FuzzyRuleData> rule = this->rules();
  for (int i = 0; i < rules; ++i) {
    const Real dp = phi_rad - rule[i].phi_rad;
    const Real dt = theta_rad - rule[i].theta_rad;
    exponent[i] = -(dp * dp + dt * dt) * scale;
    largest = std::max(largest, exponent[i]);
  }
  // NaN premises make every comparison false (largest stays -inf); overflowing ones give -inf.
  if (!std::isfinite(largest) || !std::isfinite(phi_rad) || !std::isfinite(theta_rad)) {
    std::fill_n(out.begin(), written, std::numeric_limits<Real>::quiet_NaN());
    return false;
  }
  // exp(e_i - max) is in (0, 1] and equals 1 for the largest, so the sum is >= 1: no 0/0.
  Real sum = 0.0;
  for (int i = 0; i < rules; ++i) {
    exponent[i] = std::exp(exponent[i] - largest);
    sum += exponent[i];
  }
  for (std::size_t i = 0; i < written; ++i) out[i] = exponent[i] / sum;
  return true;
}

bool FuzzyModel::blend(const State& x, DiscreteAffineModel& out,
                       std::span<Real> memberships_out) const noexcept {
  std::array<Real, kMaxFuzzyRules> mu{};
  const int rules = rule_count();
  const bool ok = memberships(x(state_index::kPhi), x(state_index::kTheta),
                              std::span<Real>(mu.data(), static_cast<std::size_t>(rules)));
  const std::size_t written = std::min(memberships_out.size(), static_cast<std::size_t>(rules));
  std::copy_n(mu.begin(), written, memberships_out.begin());
  if (!ok) {
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    out.a.setConstant(nan);
    out.b.setConstant(nan);
    out.r.setConstant(nan);
    return false;
  }
  out.a.setZero();
  out.b.setZero();
  out.r.setZero();
  const std::span<const FuzzyRuleData> rule = this->rules();
  for (int i = 0; i < rules; ++i) {
    if (mu[i] == 0.0) continue;  // underflowed rules contribute exactly nothing
    out.a += mu[i] * Eigen::Map<const StateMatrix>(rule[i].a);
    out.b += mu[i] * Eigen::Map<const InputMatrix>(rule[i].b);
    out.r += mu[i] * Eigen::Map<const State>(rule[i].r);
  }
  return true;
}

}  // namespace afmpc
