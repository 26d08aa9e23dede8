#pragma once
/// The observer-law registry: law name -> factory that builds the law from a scenario's
/// `mpc.observer` block (docs/extending.md "Observer laws"). The built-in laws are registered as
/// a program's own are: adding a law is one class and one register_observer_law() call, with no
/// enum, parser or factory to edit. The io layer reads the keys a definition declares, the writer
/// writes them back, and a MpcController built on the configuration gets the law.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/model/named_parameters.hpp"
#include "afmpc/observer/observer_config.hpp"
#include "afmpc/observer/observer_law.hpp"

namespace afmpc {

/// What a factory receives: the configuration (lambda already per sample, after resolve_timing),
/// its own parameters with defaults filled in, and the sample time ts [s] of estimate().
class ObserverLawArgs {
 public:
  ObserverLawArgs(const ObserverConfig& config, const std::vector<ParameterSpec>& declared,
                  double sample_time_s)
      : config_(config), declared_(declared), sample_time_s_(sample_time_s) {}
  [[nodiscard]] const ObserverConfig& config() const noexcept { return config_; }
  [[nodiscard]] double sample_time_s() const noexcept { return sample_time_s_; }
  /// The value of a declared parameter: the configuration's, else its default. Throws
  /// std::logic_error for a key the definition does not declare (a bug in the factory).
  [[nodiscard]] double parameter(std::string_view key) const;

 private:
  const ObserverConfig& config_;
  const std::vector<ParameterSpec>& declared_;
  double sample_time_s_;
};

/// One named law.
struct ObserverLawDefinition {
  std::string name;                       ///< the `mpc.observer.law` value, e.g. "low_pass"
  std::string summary;                    ///< one line, for docs and listings
  std::vector<ParameterSpec> parameters;  ///< its own settings
  /// Builds a law; throws ParameterError naming a field of `mpc.observer` for bad settings.
  std::function<std::unique_ptr<ObserverLaw>(const ObserverLawArgs&)> make;
  /// Whether `afmpc certify`'s observer analysis (the error law e_{k+1} = (I - K B) e_k of the
  /// paper's observer, rho = max|lambda|) describes this law. false: certify reports the
  /// observer as not certified rather than claiming the paper's bound.
  bool certifiable = false;
};

/// Adds a law. Throws std::invalid_argument for an empty or taken name, a key that is not
/// letters, digits and '_' or that is a shared key (law, lambda, time_constant_s, compensation,
/// form), an empty range, a default outside it, or a missing factory. Thread-safe; register
/// before building controllers that name the law.
void register_observer_law(ObserverLawDefinition definition);

/// The law of this name, or nullptr. Thread-safe.
std::shared_ptr<const ObserverLawDefinition> find_observer_law(std::string_view name);

/// The registered names, the built-in ones first, then in registration order.
std::vector<std::string> observer_law_names();

/// Every key a registered law declares (each once, in registration order), for the readers.
std::vector<std::string> observer_parameter_keys();

/// Throws ParameterError "law" (the message lists the registered names) for a law not
/// registered, and "<key>" for a given setting outside its declared range or not the law's.
void validate_observer_law(const ObserverConfig& config);

/// The law of a configuration at the sample time ts: validates as above, then calls the factory.
/// Throws ParameterError with fields relative to `mpc.observer`, and for a factory that builds
/// nothing.
std::unique_ptr<ObserverLaw> make_observer_law(const ObserverConfig& config, double sample_time_s);

}  // namespace afmpc
