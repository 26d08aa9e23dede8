#pragma once
/// Control allocation: (collective thrust, body torques) -> rotor speed commands, with the
/// saturation handling of flight stacks (sequential desaturation, PX4 `ControlAllocator`).
///
/// The demand is mixed as w = E^-1 [T; u] (E = effectiveness_matrix(), w = omega^2 [(rad/s)^2])
/// and split along the columns of E^-1: w = T e_T + s w_rp + y w_y with w_rp = u1 e_1 + u2 e_2
/// (roll/pitch) and w_y = u3 e_3 (yaw). Every w_i must lie in [omega_min^2, omega_max^2]. When
/// the demand does not fit, the groups are given up in order of priority, roll/pitch kept first,
/// yaw next, thrust last (a lexicographic linear programme, solved exactly in closed form):
///   0. the collective T is clamped into [T_min, T_max] = 4 k_T [omega_min^2, omega_max^2];
///   1. s = the largest value in [0, 1] for which some yaw y in [0, 1] and some allowed collective
///      fit (roll and pitch scaled together: the direction u1 : u2 is kept);
///   2. y = the largest value in [0, 1] that fits with that s for some allowed collective;
///   3. the collective = the allowed one nearest the clamped T that fits with s and y.
/// Airmode rule (the allowed collectives):
///   off: the collective may only be reduced below the (clamped) demand, never raised
///        (PX4 MC_AIRMODE 0: "never increase the thrust to unsaturate a motor"); near idle this
///        leaves little roll/pitch authority, as on a real vehicle without airmode;
///   on:  the collective may be raised or lowered (PX4 MC_AIRMODE 2, roll/pitch/yaw), keeping
///        torque authority near idle and near full thrust.
/// Deviations from PX4's sequential desaturation (repeated gain steps along one axis at a time),
/// chosen on purpose: each priority is solved exactly; roll and pitch are scaled together
/// (PX4 reduces roll, then pitch, which turns the torque direction); yaw may use the other
/// rotors' room to keep roll/pitch (PX4 mixes roll/pitch without yaw first); and with airmode off
/// yaw ranks above thrust without PX4's cap (yaw may lower the collective by at most 15 % of the
/// range there, MINIMUM_YAW_MARGIN).
/// Inside the envelope (the demand fits as mixed: s = y = 1 with the collective unchanged)
/// nothing is changed, and the achieved thrust and torques equal the demand to rounding.
#include <Eigen/Core>

#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/rotor_geometry.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Settings of the allocator. Every combination is valid.
struct AllocationConfig {
  RotorFrame frame = RotorFrame::plus;  ///< rotor geometry (plus: the paper's mixer)
  bool airmode = false;  ///< may the collective rise to keep torque authority (see file comment)
};

/// Which priority groups were given up, in part, by one allocation.
struct AllocationSaturation {
  bool roll_pitch = false;         ///< roll/pitch scaled down (s < 1), direction kept
  bool yaw = false;                ///< yaw cut (y < 1)
  bool thrust = false;             ///< collective moved off the demand (clamped to its range or shifted)
  bool non_finite_demand = false;  ///< a NaN/Inf in the demand was replaced (see allocate())

  [[nodiscard]] bool any() const noexcept { return roll_pitch || yaw || thrust || non_finite_demand; }
};

/// One allocation: the rotor commands and what they produce in steady state.
struct Allocation {
  RotorSpeeds omega_cmd = RotorSpeeds::Zero();  ///< [rad/s], each in [omega_min, omega_max]
  Real thrust_n = 0.0;                          ///< achieved collective k_T sum(omega_cmd^2) [N]
  Input torque_nm = Input::Zero();              ///< achieved body torques, rows 2-4 of E omega_cmd^2 [N m]
  AllocationSaturation saturation;
};

/// Maps (T, u) to rotor speed commands for one vehicle (see the file comment for the method).
class ControlAllocator {
 public:
  /// Throws ParameterError (fields of QuadrotorParams as named there) when `params` is invalid.
  /// The rotor limits are [params.omega_min, params.omega_max].
  explicit ControlAllocator(const QuadrotorParams& params, AllocationConfig config = {});

  /// The rotor commands for collective thrust `thrust_n` [N] and body torques `torque_nm` [N m]
  /// (FRD), with the priorities of the file comment. A non-finite thrust is replaced by the hover
  /// thrust m g, and a torque demand with any non-finite component by zero torque (all three axes:
  /// its direction is undefined); non_finite_demand is then set and the rest proceeds as usual.
  /// noexcept, allocation-free.
  [[nodiscard]] Allocation allocate(Real thrust_n, const Input& torque_nm) const noexcept;

  /// Torque authority at collective `thrust_n` [N]: per axis i, the largest |u_i| [N m] that the
  /// rotors can produce with that axis alone demanded and the collective held at thrust_n
  /// (no collective shift, so it is the authority without airmode, and the same for both signs
  /// in the symmetric frames). Plus frame: 2 k_T l min(w_hi - w_c, w_c - w_lo) on roll and pitch,
  /// 4 k_D min(...) on yaw, with w_c = T / (4 k_T); at the middle of the thrust range these are
  /// the paper's InputBounds. Zero outside [T_min, T_max] and for a non-finite thrust.
  /// A PX4-style controller maps normalised torque [-1, 1] to N m with it.
  [[nodiscard]] Input torque_authority(Real thrust_n) const noexcept;

  [[nodiscard]] const Eigen::Matrix4<Real>& effectiveness() const noexcept { return effectiveness_; }
  [[nodiscard]] const AllocationConfig& config() const noexcept { return config_; }
  [[nodiscard]] Real min_thrust_n() const noexcept { return min_thrust_; }      ///< 4 k_T omega_min^2 [N]
  [[nodiscard]] Real max_thrust_n() const noexcept { return max_thrust_; }      ///< 4 k_T omega_max^2 [N]
  [[nodiscard]] Real hover_thrust_n() const noexcept { return hover_thrust_; }  ///< m g [N]

 private:
  AllocationConfig config_;
  Eigen::Matrix4<Real> effectiveness_;
  Eigen::Matrix4<Real> inverse_;
  Real omega_min_;
  Real omega_max_;
  Real w_lo_;  // omega_min^2
  Real w_hi_;  // omega_max^2
  Real min_thrust_;
  Real max_thrust_;
  Real hover_thrust_;
};

}  // namespace afmpc
