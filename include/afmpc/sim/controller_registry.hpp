#pragma once
/// The controller-type registry: the `type` of a scenario's controller entry -> the definition
/// that says which settings block the type reads and builds its controller (docs/extending.md
/// "A controller type"). The built-in types (pid, mpc, fuzzy-mpc, afmpc, do-afmpc, px4-cascade)
/// are registered the same way as a program's own: adding a controller is one class and one
/// register_controller_type() call, with no enum, parser or factory to edit. The scenario reader
/// accepts the registered names and a type's declared settings (with their ranges, file and
/// line), the resolved-scenario writer writes them back, make_controller() builds them, and the
/// runner, report, sweeps and Monte Carlo treat them like any other row.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/control/controller.hpp"
#include "afmpc/model/named_parameters.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

/// What a factory receives: the resolved entry and the scenario it belongs to (nominal parameters
/// the controller is designed on, ts in seconds), with the type's own settings looked up.
class ControllerBuildArgs {
 public:
  ControllerBuildArgs(const ControllerSpec& spec, const Scenario& scenario,
                      const std::vector<ParameterSpec>& declared)
      : spec_(spec), scenario_(scenario), declared_(declared) {}
  [[nodiscard]] const ControllerSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const Scenario& scenario() const noexcept { return scenario_; }
  [[nodiscard]] const QuadrotorParams& nominal() const noexcept { return scenario_.nominal; }
  [[nodiscard]] double sample_time_s() const noexcept { return scenario_.sample_time_s; }
  /// The value of a declared own setting (SettingsBlock::own): the entry's, else its default.
  /// Throws std::logic_error for a key the definition does not declare (a bug in the factory).
  [[nodiscard]] double parameter(std::string_view key) const;

 private:
  const ControllerSpec& spec_;
  const Scenario& scenario_;
  const std::vector<ParameterSpec>& declared_;
};

/// One named controller type.
struct ControllerTypeDefinition {
  std::string name;     ///< the entry's `type`, e.g. "do-afmpc"; letters, digits, '_' and '-'
  std::string summary;  ///< one line, for docs and listings
  SettingsBlock block = SettingsBlock::own;  ///< the settings it reads
  /// Its own settings (block == own: the keys of the entry's `settings` block); empty otherwise.
  std::vector<ParameterSpec> parameters;
  /// block == mpc: the configuration an entry of this type starts from, before the scenario's
  /// shared `mpc` block and the entry's own are laid over it. Required for mpc, unused otherwise.
  std::function<MpcConfig()> mpc_preset;
  /// Builds the controller; throws ParameterError naming a field of its block for bad settings,
  /// or any std::exception when the design fails numerically (make_controller() reports it as
  /// "the controller design failed: <what()>" at the block).
  std::function<std::unique_ptr<Controller>(const ControllerBuildArgs&)> make;
  /// The reference samples the controller reads per step (r(t_k) .. r(t_k + (n - 1) ts)), known
  /// before it is built, for the check that the reference stays within the attitude limits over
  /// every time a controller sees it. Empty: 1.
  std::function<int(const ControllerBuildArgs&)> preview_samples;
};

/// Adds a type. Throws std::invalid_argument for an empty or taken name, a name not of letters,
/// digits, '_' and '-', a key not of letters, digits and '_', an empty range, a default outside
/// it, own settings declared by a type that reads a built-in block, a missing factory, or an MPC
/// type without a preset. Thread-safe; register before reading scenarios that name the type.
void register_controller_type(ControllerTypeDefinition definition);

/// The type of this name, or nullptr. Thread-safe.
std::shared_ptr<const ControllerTypeDefinition> find_controller_type(std::string_view name);

/// The registered names, the built-in ones first, then in registration order.
std::vector<std::string> controller_type_names();

/// The type of this name. Throws ParameterError("type", "one of <registered names>", "got '<name>'").
std::shared_ptr<const ControllerTypeDefinition> require_controller_type(std::string_view name);

/// The MpcConfig an MPC type stands for (docs/experiments.md "Controllers"), on default shared
/// settings: mpc = hover model + fixed Np; fuzzy-mpc = T-S + fixed; afmpc = T-S + adaptive;
/// do-afmpc = afmpc + observer. Throws ParameterError("type", "one of <the MPC types>", ...) for a
/// type that is not registered or does not read the mpc block.
MpcConfig mpc_preset(std::string_view type);

}  // namespace afmpc
