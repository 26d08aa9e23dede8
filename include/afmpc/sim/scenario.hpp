#pragma once
/// A scenario: plant, timing, signals and the controllers to compare (plain config structs).
#include <cstdint>
#include <string>
#include <vector>

#include "afmpc/analysis/metrics_config.hpp"
#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/pid/pid_config.hpp"
#include "afmpc/sim/flight_setup.hpp"
#include "afmpc/sim/monte_carlo.hpp"
#include "afmpc/sim/signal.hpp"
#include "afmpc/sim/sweep.hpp"

namespace afmpc {

/// The controllers of the paper's comparison, and PX4's cascade as a flight-stack baseline
/// (docs/px4-cascade.md). Each MPC kind is a preset of MpcConfig: mpc = hover model + fixed Np;
/// fuzzy-mpc = T-S model + fixed Np; afmpc = T-S + adaptive Np; do-afmpc = afmpc + disturbance
/// observer.
enum class ControllerKind { pid, mpc, fuzzy_mpc, afmpc, do_afmpc, px4_cascade };

/// "pid", "mpc", "fuzzy-mpc", "afmpc", "do-afmpc", "px4-cascade".
const char* controller_kind_name(ControllerKind kind);

/// Whether `kind` is one of the MPC family (mpc, fuzzy-mpc, afmpc, do-afmpc): a controller whose
/// ControllerSpec::mpc is used, that solves QPs and that `afmpc certify` applies to.
bool is_mpc_kind(ControllerKind kind);

/// The MPC configuration a kind stands for (docs/experiments.md "Controllers"), on default shared settings:
/// mpc = hover model + fixed Np; fuzzy-mpc = T-S + fixed; afmpc = T-S + adaptive; do-afmpc = afmpc +
/// observer. For pid and px4-cascade it is the afmpc preset (unused).
MpcConfig mpc_preset(ControllerKind kind);

/// One controller of a scenario, fully resolved (preset + shared block + entry overrides).
struct ControllerSpec {
  std::string label;  ///< unique within the scenario; the preset name unless the entry gives one
  ControllerKind kind = ControllerKind::pid;
  PidConfig pid;         ///< used when kind == pid
  MpcConfig mpc;         ///< used by the MPC kinds (is_mpc_kind)
  Px4CascadeConfig px4;  ///< used when kind == px4_cascade
};

/// Everything a closed-loop run needs. Units SI, angles in rad.
struct Scenario {
  std::string name;
  std::string description;
  double sample_time_s = 0.2;        ///< ts (paper §5: 0.2 s)
  double duration_s = 0.0;           ///< t_N, a multiple of ts
  double integration_step_s = 1e-3;  ///< plant RK4 step; ts is a multiple of it
  std::uint64_t seed = 1;            ///< base seed of any random draw of the scenario
  QuadrotorParams nominal;           ///< what the controllers believe (paper's table by default)
  QuadrotorParams plant;             ///< the "true" plant (= nominal unless the file says otherwise)
  State initial_state = State::Zero();
  VectorSignal reference;    ///< (phi, theta, psi) [rad]
  VectorSignal disturbance;  ///< (u1, u2, u3) torques [N m], added after saturation
  std::vector<ControllerSpec> controllers;
  /// The flight-realistic parts (vehicle, sensors, turbulence; docs/scenario-format.md "Flight
  /// blocks"); none by default, which is the paper's world. closed_loop_setup() fills the
  /// vehicle's `believed` parameters from `nominal` and the noise seed from `seed`.
  FlightSetup flight;
  MonteCarloConfig monte_carlo;  ///< what a `afmpc montecarlo` campaign varies (empty: nothing set)
  SweepConfig sweep;             ///< what a `afmpc sweep` campaign varies (empty: nothing set)
  MetricsConfig metrics;         ///< what settling and the after-transient RMSE measure
  /// "E1" .. "E4" when the scenario is one of the paper's experiments (the report judges it against
  /// that experiment's table and claims); empty for any other scenario (a neutral report).
  std::string paper_experiment;

  /// Throws ParameterError with the dotted field path (e.g. "controllers[2].mpc.horizon.minimum")
  /// for any value outside its range (docs/scenario-format.md; the scenario's own ranges are in
  /// sim/ranges.hpp), including a reference that can leave the attitude limits and Monte Carlo
  /// scales that would draw an invalid plant. Building the controllers is check_buildable().
  void validate() const;
  /// The controller with this label, or nullptr.
  [[nodiscard]] const ControllerSpec* find_controller(const std::string& label) const;
  /// The controllers with these labels, in the scenario's order and each once; all of them when
  /// `labels` is empty. Throws ParameterError("controller", "one of <labels>", ...) for a label the
  /// scenario does not have.
  [[nodiscard]] std::vector<const ControllerSpec*> select_controllers(
      const std::vector<std::string>& labels) const;
};

}  // namespace afmpc
