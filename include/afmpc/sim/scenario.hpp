#pragma once
/// A scenario: plant, timing, signals and the controllers to compare (plain config structs).
#include <cstdint>
#include <string>
#include <vector>

#include "afmpc/analysis/metrics_config.hpp"
#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/model/named_parameters.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/pid/pid_config.hpp"
#include "afmpc/sim/flight_setup.hpp"
#include "afmpc/sim/monte_carlo.hpp"
#include "afmpc/sim/signal.hpp"
#include "afmpc/sim/sweep.hpp"

namespace afmpc {

/// The settings block of a scenario entry a controller type reads (docs/scenario-format.md
/// "controllers"): one of the built-in blocks, or the type's own declared settings.
enum class SettingsBlock {
  pid,  ///< ControllerSpec::pid, the `pid` block
  mpc,  ///< ControllerSpec::mpc, the `mpc` block: an MPC that solves QPs and `afmpc certify` applies to
  px4,  ///< ControllerSpec::px4, the `px4` block
  own,  ///< ControllerSpec::settings, the entry's `settings` block (keys the type declares)
};

/// The `settings` block's name for each SettingsBlock ("pid", "mpc", "px4", "settings").
const char* settings_block_name(SettingsBlock block);

/// One controller of a scenario, fully resolved (preset + shared block + entry overrides). Its
/// type is a registered controller type (include/afmpc/sim/controller_registry.hpp: pid, mpc,
/// fuzzy-mpc, afmpc, do-afmpc, px4-cascade and a program's own); the type says which of the
/// settings below it reads.
struct ControllerSpec {
  std::string label;         ///< unique within the scenario; the type's name unless the entry gives one
  std::string type = "pid";  ///< the entry's `type`
  PidConfig pid;             ///< read by a type of SettingsBlock::pid
  MpcConfig mpc;             ///< read by a type of SettingsBlock::mpc
  Px4CascadeConfig px4;      ///< read by a type of SettingsBlock::px4
  std::vector<NamedValue> settings;  ///< read by a type of SettingsBlock::own: its declared keys

  /// The block the type reads. Throws ParameterError("type", "one of <registered types>", ...) for
  /// a type that is not registered.
  [[nodiscard]] SettingsBlock block() const;
  /// Whether the type is of the MPC family (SettingsBlock::mpc).
  [[nodiscard]] bool uses_mpc() const { return block() == SettingsBlock::mpc; }
  /// The kind of controller as messages name it: "PID" for a type of the pid block, else the type.
  [[nodiscard]] std::string kind_name() const;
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
