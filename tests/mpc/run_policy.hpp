#pragma once
// Shared by the horizon-policy tests: the Np a policy returns for a sequence of errors.
#include <vector>

#include "afmpc/mpc/horizon_policy.hpp"

namespace afmpc {

/// policy.update(e) for each e of `errors`, in order.
inline std::vector<int> run(HorizonPolicy& policy, const std::vector<double>& errors) {
  std::vector<int> out;
  for (const double e : errors) out.push_back(policy.update(e));
  return out;
}

}  // namespace afmpc
