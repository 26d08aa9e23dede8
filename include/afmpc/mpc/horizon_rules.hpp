#pragma once
/// Horizon rules beyond the paper's (docs/horizon-policies.md), registered as built-ins.
#include <vector>

#include "afmpc/mpc/horizon_registry.hpp"

namespace afmpc {

/// The definitions of the improved built-in rules, in the order they are registered.
std::vector<HorizonRuleDefinition> improved_horizon_rules();

}  // namespace afmpc
