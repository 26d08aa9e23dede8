// libFuzzer target: MpcController::step() (DO-AFMPC preset, the most stateful one) on arbitrary
// bytes read as doubles: each 9 doubles are one step's state x (6) and reference r (3), so an
// input is a history of steps. Every command must be finite and within the input bounds
// (the Controller contract); a violation traps.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "afmpc/mpc/mpc_controller.hpp"

namespace {

afmpc::MpcController& controller() {
  static afmpc::MpcController instance = [] {
    afmpc::MpcConfig config;
    config.model = afmpc::PredictionModel::fuzzy;
    config.horizon.rule = "adaptive";
    config.observer = afmpc::ObserverConfig{};
    return afmpc::MpcController(afmpc::QuadrotorParams::paper(), 0.2, config, "do-afmpc");
  }();
  return instance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  afmpc::MpcController& mpc = controller();
  mpc.reset();
  constexpr std::size_t kStep = 9 * sizeof(double);
  std::vector<afmpc::Output> preview(static_cast<std::size_t>(mpc.preview_length()));
  for (std::size_t offset = 0; offset + kStep <= size; offset += kStep) {
    std::array<double, 9> v{};
    std::memcpy(v.data(), data + offset, kStep);
    const afmpc::State x = Eigen::Map<const afmpc::State>(v.data());
    const afmpc::Output r(v[6], v[7], v[8]);
    for (afmpc::Output& p : preview) p = r;
    const afmpc::Command u = mpc.step(x, afmpc::ReferencePreview(preview));
    if (!u.torque.allFinite() || !mpc.bounds().contains(u.torque, 1e-9)) __builtin_trap();
  }
  return 0;
}
