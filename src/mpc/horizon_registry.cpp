#include "afmpc/mpc/horizon_registry.hpp"

#include <stdexcept>

#include "../model/named_registry.hpp"
#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/horizon_rules.hpp"

namespace afmpc {
namespace {

/// The keys of HorizonConfig itself: no rule may declare them as its own.
constexpr const char* kSharedKeys[] = {"rule",          "initial", "minimum",       "maximum",
                                       "threshold_rad", "alpha",   "allocation_cap"};

/// The rules shipped with the library, registered through the same checks as a program's own.
std::vector<HorizonRuleDefinition> builtin_rules() {
  std::vector<HorizonRuleDefinition> rules;
  rules.push_back({"fixed", "Np = initial for ever", {}, [](const HorizonRuleArgs& a) {
                     return std::make_unique<FixedHorizon>(a.config().initial);
                   }});
  rules.push_back({"adaptive",
                   "the paper's rule (§3.2) kept within [minimum, maximum]",
                   {},
                   [](const HorizonRuleArgs& a) {
                     const HorizonConfig& c = a.config();
                     return std::make_unique<AdaptiveHorizon>(c.initial, c.minimum, c.maximum,
                                                              c.threshold_rad, c.alpha, false);
                   }});
  rules.push_back({"adaptive_unbounded",
                   "the paper's literal rule: Np >= 1, grows up to allocation_cap",
                   {},
                   [](const HorizonRuleArgs& a) {
                     const HorizonConfig& c = a.config();
                     return std::make_unique<AdaptiveHorizon>(c.initial, 1, c.allocation_cap, c.threshold_rad,
                                                              c.alpha, true);
                   }});
  for (HorizonRuleDefinition& rule : improved_horizon_rules()) rules.push_back(std::move(rule));
  return rules;
}

detail::NamedRegistry<HorizonRuleDefinition>& registry() {
  // Built on first use (no static-initialisation order to rely on), never destroyed.
  static detail::NamedRegistry<HorizonRuleDefinition>* const instance =
      new detail::NamedRegistry<HorizonRuleDefinition>("horizon rule", kSharedKeys, builtin_rules());
  return *instance;
}

}  // namespace

double HorizonRuleArgs::parameter(std::string_view key) const {
  return detail::declared_value(config_.parameters, declared_, key, "horizon rule factory");
}

void register_horizon_rule(HorizonRuleDefinition definition) { registry().add(std::move(definition)); }

std::shared_ptr<const HorizonRuleDefinition> find_horizon_rule(std::string_view name) {
  return registry().find(name);
}

std::vector<std::string> horizon_rule_names() { return registry().names(); }

std::vector<std::string> horizon_parameter_keys() { return registry().keys(); }

std::unique_ptr<HorizonPolicy> make_horizon_policy(const HorizonConfig& config, const HorizonTiming& timing) {
  const std::shared_ptr<const HorizonRuleDefinition> rule = find_horizon_rule(config.rule);
  if (!rule)
    AFMPC_RAISE(ParameterError("rule", "one of " + detail::joined(horizon_rule_names()),
                               "got '" + config.rule + "'"));
  detail::check_given(config.parameters, rule->parameters, "rule '" + rule->name + "'");
  std::unique_ptr<HorizonPolicy> policy = rule->make(HorizonRuleArgs(config, rule->parameters, timing));
  const std::string built = "rule '" + rule->name + "' built ";
  if (!policy)
    AFMPC_RAISE(ParameterError("rule", "a rule whose factory builds a policy", built + "no policy"));
  require_policy_bounds(*policy, "rule", built + "one with ");
  return policy;
}

void require_policy_bounds(const HorizonPolicy& policy, const char* field, const std::string& got_prefix) {
  const int lo = policy.minimum(), hi = policy.capacity(), now = policy.current();
  if (!(1 <= lo && lo <= now && now <= hi && hi <= kLargestHorizon)) {
    AFMPC_RAISE(ParameterError(field, "a policy with 1 <= minimum() <= current() <= capacity() <= 10000",
                               got_prefix + "minimum " + std::to_string(lo) + ", current " +
                                   std::to_string(now) + ", capacity " + std::to_string(hi)));
  }
}

std::optional<double> HorizonConfig::parameter(std::string_view key) const {
  return find_named_value(parameters, key);
}

void HorizonConfig::set_parameter(std::string_view key, double value) {
  set_named_value(parameters, key, value);
}

int HorizonConfig::capacity(const HorizonTiming& timing) const {
  return make_horizon_policy(*this, timing)->capacity();
}

void HorizonConfig::validate(const HorizonTiming& timing) const { (void)make_horizon_policy(*this, timing); }

}  // namespace afmpc
