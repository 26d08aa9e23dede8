#include "afmpc/observer/observer_registry.hpp"

#include <stdexcept>

#include "../model/named_registry.hpp"
#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/observer/low_pass_observer.hpp"

namespace afmpc {
namespace {

/// The keys of ObserverConfig itself: no law may declare them as its own.
constexpr const char* kSharedKeys[] = {"law", "lambda", "time_constant_s", "compensation", "form"};

/// The laws shipped with the library, registered through the same checks as a program's own.
std::vector<ObserverLawDefinition> builtin_laws() {
  std::vector<ObserverLawDefinition> laws;
  laws.push_back({"paper",
                  "the paper's observer (§2): d̂ with the error law e_{k+1} = Lambda e_k",
                  {},
                  [](const ObserverLawArgs& a) { return std::make_unique<DisturbanceObserver>(a.config()); },
                  true});
  laws.push_back(
      {"low_pass",
       "the paper's observer, then d̂_f += (1 - exp(-ts / tau_f)) (d̂ - d̂_f)",
       {{"filter_time_constant_s", 0.02, 1e-6, 1e3, false, "tau_f of the first-order low-pass on d̂ [s]"}},
       [](const ObserverLawArgs& a) {
         return std::make_unique<LowPassObserver>(a.config(), a.parameter("filter_time_constant_s"),
                                                  a.sample_time_s());
       },
       false});
  return laws;
}

detail::NamedRegistry<ObserverLawDefinition>& registry() {
  // Built on first use (no static-initialisation order to rely on), never destroyed.
  static detail::NamedRegistry<ObserverLawDefinition>* const instance =
      new detail::NamedRegistry<ObserverLawDefinition>("observer law", kSharedKeys, builtin_laws());
  return *instance;
}

}  // namespace

double ObserverLawArgs::parameter(std::string_view key) const {
  return detail::declared_value(config_.parameters, declared_, key, "observer law factory");
}

void register_observer_law(ObserverLawDefinition definition) { registry().add(std::move(definition)); }

std::shared_ptr<const ObserverLawDefinition> find_observer_law(std::string_view name) {
  return registry().find(name);
}

std::vector<std::string> observer_law_names() { return registry().names(); }

std::vector<std::string> observer_parameter_keys() { return registry().keys(); }

void validate_observer_law(const ObserverConfig& config) {
  const std::shared_ptr<const ObserverLawDefinition> law = find_observer_law(config.law);
  if (!law)
    AFMPC_RAISE(
        ParameterError("law", "one of " + detail::joined(observer_law_names()), "got '" + config.law + "'"));
  detail::check_given(config.parameters, law->parameters, "law '" + law->name + "'");
}

std::unique_ptr<ObserverLaw> make_observer_law(const ObserverConfig& config, double sample_time_s) {
  config.validate();
  validate_observer_law(config);
  const std::shared_ptr<const ObserverLawDefinition> law = find_observer_law(config.law);
  std::unique_ptr<ObserverLaw> built = law->make(ObserverLawArgs(config, law->parameters, sample_time_s));
  if (!built)
    AFMPC_RAISE(ParameterError("law", "a law whose factory builds an observer",
                               "law '" + law->name + "' built none"));
  return built;
}

}  // namespace afmpc
