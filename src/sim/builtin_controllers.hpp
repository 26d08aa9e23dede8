#pragma once
// Internal to sim: the controller types shipped with the library (pid, mpc, fuzzy-mpc, afmpc,
// do-afmpc, px4-cascade), registered by controller_registry.cpp through the same checks as a
// program's own.
#include <vector>

#include "afmpc/sim/controller_registry.hpp"

namespace afmpc::detail {

/// The built-in definitions, in the order the messages list them.
std::vector<ControllerTypeDefinition> builtin_controller_types();

}  // namespace afmpc::detail
