#include "afmpc/sim/controller_registry.hpp"

#include <stdexcept>
#include <utility>

#include "../model/named_registry.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "builtin_controllers.hpp"

namespace afmpc {
namespace {

/// The checks NamedRegistry does not know: what a definition of each block must (not) have.
void check_block(const ControllerTypeDefinition& d) {
  const std::string owner = "controller type '" + d.name + "'";
  if (d.block != SettingsBlock::own && !d.parameters.empty())
    throw std::invalid_argument(owner + ": own settings are declared only by a type of SettingsBlock::own");
  if (d.block == SettingsBlock::mpc && !d.mpc_preset)
    throw std::invalid_argument(owner + ": an MPC type needs its mpc_preset");
}

detail::NamedRegistry<ControllerTypeDefinition>& registry() {
  // Built on first use (no static-initialisation order to rely on), never destroyed. The
  // `settings` block has no shared keys.
  static detail::NamedRegistry<ControllerTypeDefinition>* const instance = [] {
    std::vector<ControllerTypeDefinition> builtins = detail::builtin_controller_types();
    for (const ControllerTypeDefinition& d : builtins) check_block(d);
    return new detail::NamedRegistry<ControllerTypeDefinition>("controller type", {}, std::move(builtins));
  }();
  return *instance;
}

}  // namespace

double ControllerBuildArgs::parameter(std::string_view key) const {
  return detail::declared_value(spec_.settings, declared_, key, "controller type factory");
}

void register_controller_type(ControllerTypeDefinition definition) {
  check_block(definition);
  registry().add(std::move(definition));
}

std::shared_ptr<const ControllerTypeDefinition> find_controller_type(std::string_view name) {
  return registry().find(name);
}

std::vector<std::string> controller_type_names() { return registry().names(); }

std::shared_ptr<const ControllerTypeDefinition> require_controller_type(std::string_view name) {
  std::shared_ptr<const ControllerTypeDefinition> d = find_controller_type(name);
  if (!d) {
    const std::string text(name);
    throw ParameterError("type", "one of " + detail::joined(controller_type_names()), "got '" + text + "'");
  }
  return d;
}

MpcConfig mpc_preset(std::string_view type) {
  const std::shared_ptr<const ControllerTypeDefinition> d = find_controller_type(type);
  if (d && d->block == SettingsBlock::mpc) return d->mpc_preset();
  std::vector<std::string> mpc_types;
  for (const auto& definition : registry().all()) {
    if (definition->block == SettingsBlock::mpc) mpc_types.push_back(definition->name);
  }
  const std::string text(type);
  throw ParameterError("type", "one of " + detail::joined(mpc_types), "'" + text + "' is not an MPC type");
}

}  // namespace afmpc
