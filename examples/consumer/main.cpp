// A minimal downstream program: evaluates the paper's model through the installed package.
#include <afmpc/model/dynamics.hpp>
#include <afmpc/model/input_bounds.hpp>
#include <afmpc/version.hpp>
#include <cstdio>

int main() {
  const afmpc::QuadrotorParams params = afmpc::QuadrotorParams::paper();
  params.validate();
  const afmpc::InputBounds bounds = afmpc::input_bounds(params);
  const afmpc::State xdot = afmpc::dynamics(params, afmpc::State::Zero(), bounds.upper);
  std::printf("afmpc %s: roll acceleration at full roll torque %.4f rad/s^2\n", afmpc::kVersion,
              xdot(afmpc::state_index::kP));
  return xdot(afmpc::state_index::kP) > 0.0 ? 0 : 1;
}
