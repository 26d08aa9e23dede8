#pragma once
/// The record of one closed-loop run: one row per sample k = 0 .. N (docs/experiments.md "Timing").
#include <cstddef>
#include <string>
#include <vector>

#include "afmpc/control/command.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Row k of a run, at t_k = k ts.
struct TrajectorySample {
  double t_s = 0.0;                   ///< t_k = k ts [s]
  State x = State::Zero();            ///< x(t_k), the exact state the controller measured [rad, rad/s]
  Output reference = Output::Zero();  ///< r(t_k) [rad]
  Input command = Input::Zero();      ///< u_cmd: the controller's Command::torque [N m]
  Input applied = Input::Zero();      ///< sat(u_cmd) to the TRUE bounds [N m], held over [t_k, t_{k+1});
                                      ///< at k = N it is what would be applied (the run ends at t_N)
  Input disturbance = Input::Zero();  ///< d(t_k) [N m] (the plant evaluates d at its RK4 stage times)
  StepDiagnostics diagnostics;        ///< the controller's diagnostics of this step
  double step_wall_time_s = 0.0;      ///< wall time of the step() call, measured by the runner [s]
};

/// What a flight-realistic run records beside a TrajectorySample (docs/experiments.md "The flight
/// suite"): the measurement the controller received and the rotors. Rotors are numbered as in
/// model/rotor_geometry.hpp.
struct FlightSample {
  State measured = State::Zero();  ///< what the controller received at t_k: noisy and delayed [rad, rad/s]
  Input achieved = Input::Zero();  ///< torque the allocation achieves for the command [N m]; fed back
  double thrust_n = 0.0;           ///< collective thrust the allocation achieves [N]
  Eigen::Vector4d rotor_command = Eigen::Vector4d::Zero();  ///< omega_cmd held over [t_k, t_{k+1}) [rad/s]
  Eigen::Vector4d rotor_speed = Eigen::Vector4d::Zero();    ///< true rotor speeds omega(t_k) [rad/s]
  Input rotor_torque = Input::Zero();  ///< torque the rotors produce at t_k, E omega(t_k)^2 [N m]
  bool rotor_saturated = false;        ///< a rotor command sits at omega_min or omega_max
};

/// A run: samples k = 0 .. N inclusive with t_N = duration (N = duration / ts).
struct Trajectory {
  std::string controller_name;
  double sample_time_s = 0.0;  ///< ts [s]
  std::vector<TrajectorySample> samples;
  /// One per sample in a flight-realistic run (rotor plant or sensor model), else empty.
  std::vector<FlightSample> flight;

  [[nodiscard]] std::size_t size() const noexcept { return samples.size(); }
  [[nodiscard]] bool empty() const noexcept { return samples.empty(); }
  [[nodiscard]] const TrajectorySample& operator[](std::size_t k) const { return samples[k]; }
};

}  // namespace afmpc
