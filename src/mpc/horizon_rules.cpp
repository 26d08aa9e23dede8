#include "afmpc/mpc/horizon_rules.hpp"

namespace afmpc {

std::vector<HorizonRuleDefinition> improved_horizon_rules() { return {}; }

}  // namespace afmpc
