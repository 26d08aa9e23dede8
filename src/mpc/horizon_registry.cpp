#include "afmpc/mpc/horizon_registry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/horizon_rules.hpp"

#if !defined(__GLIBCXX__) || defined(_GLIBCXX_HAS_GTHREADS)
#include <mutex>
#define AFMPC_REGISTRY_THREADS 1
#endif

namespace afmpc {
namespace {

#ifdef AFMPC_REGISTRY_THREADS
using RegistryMutex = std::mutex;
using RegistryLock = std::lock_guard<std::mutex>;
#else
/// A target without threads (bare-metal newlib: no std::mutex): nothing to lock.
struct RegistryMutex {};
struct RegistryLock {
  explicit RegistryLock(RegistryMutex& /*unused*/) noexcept {}
};
#endif

/// The keys of HorizonConfig itself: no rule may declare them as its own.
constexpr const char* kSharedKeys[] = {"rule",          "initial", "minimum",       "maximum",
                                       "threshold_rad", "alpha",   "allocation_cap"};

/// Not empty, and only letters, digits, '_' and the characters of `extra`.
bool is_word(const std::string& text, const char* extra = "") {
  return !text.empty() && std::all_of(text.begin(), text.end(), [extra](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || std::strchr(extra, c) != nullptr;
  });
}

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

void check_definition(const HorizonRuleDefinition& d) {
  if (!is_word(d.name, "-"))
    AFMPC_RAISE(
        std::invalid_argument("horizon rule '" + d.name + "': a name of letters, digits, '_' and '-'"));
  if (!d.make) AFMPC_RAISE(std::invalid_argument("horizon rule '" + d.name + "': no factory"));
  for (const HorizonParameterSpec& p : d.parameters) {
    const std::string what = "horizon rule '" + d.name + "', parameter '" + p.key + "': ";
    if (!is_word(p.key)) AFMPC_RAISE(std::invalid_argument(what + "a key of letters, digits and '_'"));
    if (std::find(std::begin(kSharedKeys), std::end(kSharedKeys), p.key) != std::end(kSharedKeys))
      AFMPC_RAISE(
          std::invalid_argument(what + "a shared key of mpc.horizon (HorizonConfig) cannot be redeclared"));
    if (!(p.lowest <= p.highest) || !std::isfinite(p.lowest) || !std::isfinite(p.highest))
      AFMPC_RAISE(std::invalid_argument(what + "an empty or non-finite range"));
    if (!(p.default_value >= p.lowest && p.default_value <= p.highest))
      AFMPC_RAISE(std::invalid_argument(what + "the default lies outside the range"));
  }
}

class Registry {
 public:
  Registry() {
    for (HorizonRuleDefinition& rule : builtin_rules()) add(std::move(rule));
  }
  void add(HorizonRuleDefinition definition) {
    check_definition(definition);
    const RegistryLock lock(mutex_);
    for (const auto& rule : rules_) {
      if (rule->name == definition.name)
        AFMPC_RAISE(std::invalid_argument("horizon rule '" + definition.name + "' is already registered"));
    }
    rules_.push_back(std::make_shared<const HorizonRuleDefinition>(std::move(definition)));
  }
  std::shared_ptr<const HorizonRuleDefinition> find(std::string_view name) const {
    const RegistryLock lock(mutex_);
    for (const auto& rule : rules_) {
      if (rule->name == name) return rule;
    }
    return nullptr;
  }
  std::vector<std::shared_ptr<const HorizonRuleDefinition>> all() const {
    const RegistryLock lock(mutex_);
    return rules_;
  }

 private:
  mutable RegistryMutex mutex_;
  std::vector<std::shared_ptr<const HorizonRuleDefinition>> rules_;
};

Registry& registry() {
  static Registry instance;  // built on first use: no static-initialisation order to rely on
  return instance;
}

std::string joined_names() {
  std::string text;
  for (const std::string& name : horizon_rule_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// Each given parameter is declared by the rule and within its range.
void check_parameters(const HorizonConfig& config, const HorizonRuleDefinition& rule) {
  for (const HorizonParameter& p : config.parameters) {
    const auto spec = std::find_if(rule.parameters.begin(), rule.parameters.end(),
                                   [&](const HorizonParameterSpec& s) { return s.key == p.key; });
    if (spec == rule.parameters.end()) {
      std::string own;
      for (const HorizonParameterSpec& s : rule.parameters) own += (own.empty() ? "" : ", ") + s.key;
      AFMPC_RAISE(ParameterError(
          p.key, "a setting of rule '" + rule.name + "' (its own: " + (own.empty() ? "none" : own) + ")",
          "rule '" + rule.name + "' has no setting '" + p.key + "'"));
    }
    const bool whole = !spec->integer || std::floor(p.value) == p.value;
    if (!(p.value >= spec->lowest && p.value <= spec->highest) || !whole) {
      AFMPC_RAISE(ParameterError(p.key,
                                 std::string(spec->integer ? "an integer " : "") + "in [" +
                                     format_number(spec->lowest) + ", " + format_number(spec->highest) +
                                     "] (" + spec->description + ")",
                                 "got " + format_number(p.value)));
    }
  }
}

}  // namespace

double HorizonRuleArgs::parameter(std::string_view key) const {
  for (const HorizonParameterSpec& spec : declared_) {
    if (spec.key == key) return config_.parameter(key).value_or(spec.default_value);
  }
  AFMPC_RAISE(
      std::logic_error("horizon rule factory reads '" + std::string(key) + "', which it does not declare"));
}

void register_horizon_rule(HorizonRuleDefinition definition) { registry().add(std::move(definition)); }

std::shared_ptr<const HorizonRuleDefinition> find_horizon_rule(std::string_view name) {
  return registry().find(name);
}

std::vector<std::string> horizon_rule_names() {
  std::vector<std::string> names;
  for (const auto& rule : registry().all()) names.push_back(rule->name);
  return names;
}

std::vector<std::string> horizon_parameter_keys() {
  std::vector<std::string> keys;
  for (const auto& rule : registry().all()) {
    for (const HorizonParameterSpec& p : rule->parameters) {
      if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) keys.push_back(p.key);
    }
  }
  return keys;
}

std::unique_ptr<HorizonPolicy> make_horizon_policy(const HorizonConfig& config, const HorizonTiming& timing) {
  const std::shared_ptr<const HorizonRuleDefinition> rule = find_horizon_rule(config.rule);
  if (!rule) AFMPC_RAISE(ParameterError("rule", "one of " + joined_names(), "got '" + config.rule + "'"));
  check_parameters(config, *rule);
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
  for (const HorizonParameter& p : parameters) {
    if (p.key == key) return p.value;
  }
  return std::nullopt;
}

void HorizonConfig::set_parameter(std::string_view key, double value) {
  for (HorizonParameter& p : parameters) {
    if (p.key == key) {
      p.value = value;
      return;
    }
  }
  parameters.push_back({std::string(key), value});
}

int HorizonConfig::capacity(const HorizonTiming& timing) const {
  return make_horizon_policy(*this, timing)->capacity();
}

void HorizonConfig::validate(const HorizonTiming& timing) const { (void)make_horizon_policy(*this, timing); }

}  // namespace afmpc
