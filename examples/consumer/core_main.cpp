// A minimal downstream program on the core alone (find_package(afmpc COMPONENTS core), Eigen only):
// DO-AFMPC with the paper's settings, ten steps towards a 0.1 rad roll reference.
#include <afmpc/control/reference_preview.hpp>
#include <afmpc/model/dynamics.hpp>
#include <afmpc/mpc/mpc_controller.hpp>
#include <afmpc/version.hpp>
#include <cstdio>
#include <vector>

int main() {
  const afmpc::QuadrotorParams params = afmpc::QuadrotorParams::paper();
  afmpc::MpcConfig config;
  config.observer = afmpc::ObserverConfig{};  // DO-AFMPC
  const afmpc::Real ts = 0.2;                 // [s]; Real: double, or float in a float build of the core
  afmpc::MpcController controller(params, ts, config, "do-afmpc");
  std::vector<afmpc::Output> reference(static_cast<std::size_t>(controller.preview_length()),
                                       afmpc::Output(0.1, 0.0, 0.0));
  afmpc::State x = afmpc::State::Zero();
  afmpc::Command command;
  for (int k = 0; k < 10; ++k) {
    command = controller.step(x, afmpc::ReferencePreview(reference));
    x += ts * afmpc::dynamics(params, x, command.torque);  // a coarse Euler plant, enough to move
  }
  std::printf("afmpc %s core: roll after 2 s %.4f rad, roll torque %.5f N m\n", afmpc::kVersion,
              x(afmpc::state_index::kPhi), command.torque(0));
  return x(afmpc::state_index::kPhi) > 0.0 ? 0 : 1;
}
