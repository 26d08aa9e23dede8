#pragma once
/// The horizon-rule registry: rule name -> factory that builds the policy from a scenario's
/// `mpc.horizon` block (docs/horizon-policies.md). The built-in rules are registered the same way
/// as a program's own: adding a rule is one definition and one register_horizon_rule() call, with
/// no enum, parser or factory to edit. The io layer reads the keys a definition declares, and the
/// writer writes them back; a MpcController built on the configuration gets the policy.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/model/named_parameters.hpp"
#include "afmpc/mpc/horizon_config.hpp"
#include "afmpc/mpc/horizon_policy.hpp"

namespace afmpc {

/// A setting a rule reads beyond the shared ones of HorizonConfig (initial, minimum, maximum,
/// threshold_rad, alpha, allocation_cap): its key in `mpc.horizon`, default and allowed range.
using HorizonParameterSpec = ParameterSpec;

/// What a factory receives: the configuration (shared settings already in prediction steps, after
/// resolve_timing), its own parameters with defaults filled in, and the time base.
class HorizonRuleArgs {
 public:
  HorizonRuleArgs(const HorizonConfig& config, const std::vector<HorizonParameterSpec>& declared,
                  const HorizonTiming& timing)
      : config_(config), declared_(declared), timing_(timing) {}
  [[nodiscard]] const HorizonConfig& config() const noexcept { return config_; }
  [[nodiscard]] const HorizonTiming& timing() const noexcept { return timing_; }
  /// The value of a declared parameter: the configuration's, else its default. Throws
  /// std::logic_error for a key the definition does not declare (a bug in the factory).
  [[nodiscard]] double parameter(std::string_view key) const;

 private:
  const HorizonConfig& config_;
  const std::vector<HorizonParameterSpec>& declared_;
  HorizonTiming timing_;
};

/// One named rule.
struct HorizonRuleDefinition {
  std::string name;                              ///< the `mpc.horizon.rule` value, e.g. "hysteresis"
  std::string summary;                           ///< one line, for docs and `--help`-like listings
  std::vector<HorizonParameterSpec> parameters;  ///< its own settings
  /// Builds a policy; throws ParameterError naming a field of `mpc.horizon` for bad settings.
  std::function<std::unique_ptr<HorizonPolicy>(const HorizonRuleArgs&)> make;
};

/// Adds a rule. Throws std::invalid_argument for an empty or taken name, a key that is not
/// letters, digits and '_' or that is a shared key, an empty range, a default outside it, or a
/// missing factory. Thread-safe; register before building controllers that name the rule.
void register_horizon_rule(HorizonRuleDefinition definition);

/// The rule of this name, or nullptr. Thread-safe.
std::shared_ptr<const HorizonRuleDefinition> find_horizon_rule(std::string_view name);

/// The registered names, the built-in ones first, then in registration order.
std::vector<std::string> horizon_rule_names();

/// Every key a registered rule declares (each once, in registration order), for the readers.
std::vector<std::string> horizon_parameter_keys();

/// The policy of a configuration: looks the rule up, checks each parameter against the rule's
/// declared range (and that the rule declares it), calls the factory and checks what it built
/// (1 <= minimum() <= current() <= capacity() <= kLargestHorizon). Throws ParameterError with
/// fields relative to `mpc.horizon`: "rule" (the message lists the registered names), "<key>", or
/// the factory's own.
std::unique_ptr<HorizonPolicy> make_horizon_policy(const HorizonConfig& config,
                                                   const HorizonTiming& timing = {});

/// The check make_horizon_policy() makes of what a factory built, for any policy: throws
/// ParameterError(field, "a policy with 1 <= minimum() <= current() <= capacity() <= 10000",
/// got_prefix + "minimum .., current .., capacity ..") unless those hold.
void require_policy_bounds(const HorizonPolicy& policy, const char* field, const std::string& got_prefix);

}  // namespace afmpc
