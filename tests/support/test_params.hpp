#pragma once
/// Parameter sets shared by the tests.
#include "afmpc/model/quadrotor_params.hpp"

namespace afmpc::test {

/// An asymmetric body (all three inertias distinct) so no gyroscopic coupling term vanishes.
inline QuadrotorParams asymmetric_params() {
  QuadrotorParams p;
  p.inertia_xx = 0.021;
  p.inertia_yy = 0.034;
  p.inertia_zz = 0.047;
  return p;
}

}  // namespace afmpc::test
