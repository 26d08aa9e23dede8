#include "afmpc/model/control_allocation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "afmpc/model/rotor_mixer.hpp"  // RotorSpeedsSquared

namespace afmpc {
namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

/// One allocation problem in w = omega^2 [(rad/s)^2]: find s, y in [0, 1] and a collective shift
/// delta in [shift_min, shift_max] with lo <= b + delta t + s v + y z <= hi for every rotor,
/// where b is the clamped collective, v the roll/pitch and z the yaw demand (columns of E^-1).
struct Problem {
  RotorSpeedsSquared b;
  RotorSpeedsSquared t;  // collective column of E^-1, entries > 0
  RotorSpeedsSquared v;
  RotorSpeedsSquared z;
  Real lo;
  Real hi;
  Real shift_min;
  Real shift_max;
};

/// a s + b y <= c.
struct HalfPlane {
  Real a;
  Real b;
  Real c;
};

/// The constraints on (s, y) left when delta is eliminated (Fourier-Motzkin), plus 0 <= s, y <= 1.
/// Rotor i allows delta in [L_i, U_i] with L_i = (lo - b_i)/t_i - s gv_i - y gz_i and
/// U_i = (hi - b_i)/t_i - s gv_i - y gz_i (g = ./t); delta exists iff every L_i <= U_j,
/// L_i <= shift_max and shift_min <= U_j. An infinite shift limit gives no constraint.
class Constraints {
 public:
  explicit Constraints(const Problem& p) noexcept {
    const RotorSpeedsSquared lower = (p.lo - p.b.array()) / p.t.array();
    const RotorSpeedsSquared upper = (p.hi - p.b.array()) / p.t.array();
    const RotorSpeedsSquared gv = p.v.array() / p.t.array();
    const RotorSpeedsSquared gz = p.z.array() / p.t.array();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (i != j) add({gv(j) - gv(i), gz(j) - gz(i), upper(j) - lower(i)});
      }
      add({-gv(i), -gz(i), p.shift_max - lower(i)});
      add({gv(i), gz(i), upper(i) - p.shift_min});
    }
    add({1.0, 0.0, 1.0});
    add({-1.0, 0.0, 0.0});
    add({0.0, 1.0, 1.0});
    add({0.0, -1.0, 0.0});
  }

  /// The largest s for which some y satisfies every row (pairs of rows eliminate y).
  [[nodiscard]] Real max_s() const noexcept {
    Real s = 1.0;
    for (int k = 0; k < count_; ++k) {
      const HalfPlane& r = rows_[k];
      if (r.b == 0.0) s = std::min(s, bound_on_s(r.a, r.c));
      if (r.b <= 0.0) continue;
      for (int m = 0; m < count_; ++m) {
        const HalfPlane& l = rows_[m];
        if (l.b < 0.0) s = std::min(s, bound_on_s(-l.b * r.a + r.b * l.a, -l.b * r.c + r.b * l.c));
      }
    }
    return std::max(s, 0.0);  // s = 0, y = 0, delta = 0 is feasible; below 0 is rounding
  }

  /// The largest y allowed at this s (at least the smallest allowed, against rounding).
  [[nodiscard]] Real max_y(Real s) const noexcept {
    Real y_lo = 0.0;
    Real y_hi = 1.0;
    for (int k = 0; k < count_; ++k) {
      const HalfPlane& r = rows_[k];
      if (r.b > 0.0) y_hi = std::min(y_hi, (r.c - r.a * s) / r.b);
      if (r.b < 0.0) y_lo = std::max(y_lo, (r.c - r.a * s) / r.b);
    }
    return std::max(y_hi, y_lo);
  }

 private:
  static constexpr int kCapacity = 4 * 3 + 4 + 4 * 2;  // 12 pairs i != j, 4 bounds, 8 shift rows

  void add(const HalfPlane& row) noexcept {
    if (row.c == kInf) return;  // an infinite shift limit constrains nothing
    rows_[count_++] = row;
  }

  // a s <= c with the feasible s = 0 inside: an upper bound on s when a > 0, else none.
  static Real bound_on_s(Real a, Real c) noexcept { return a > 0.0 ? c / a : kInf; }

  std::array<HalfPlane, kCapacity> rows_{};
  int count_ = 0;
};

/// The shift in [shift_min, shift_max] nearest 0 that keeps b + delta t + s v + y z in the box.
Real nearest_shift(const Problem& p, Real s, Real y) noexcept {
  const RotorSpeedsSquared w = p.b + s * p.v + y * p.z;
  const Real lo_shift = std::max(p.shift_min, ((p.lo - w.array()) / p.t.array()).maxCoeff());
  const Real hi_shift = std::min(p.shift_max, ((p.hi - w.array()) / p.t.array()).minCoeff());
  return std::min(std::max(0.0, lo_shift), hi_shift);
}

/// The largest a >= 0 with lo <= b + a e <= hi componentwise (+inf when e = 0). b in the box.
Real reach(const RotorSpeedsSquared& b, const RotorSpeedsSquared& e, Real lo, Real hi) noexcept {
  Real a = kInf;
  for (int i = 0; i < 4; ++i) {
    if (e(i) > 0.0) a = std::min(a, (hi - b(i)) / e(i));
    if (e(i) < 0.0) a = std::min(a, (lo - b(i)) / e(i));
  }
  return std::max(a, 0.0);
}

}  // namespace

ControlAllocator::ControlAllocator(const QuadrotorParams& params, AllocationConfig config) : config_(config) {
  params.validate();
  effectiveness_ = effectiveness_matrix(params, config_.frame);
  inverse_ = effectiveness_.inverse();
  omega_min_ = params.omega_min;
  omega_max_ = params.omega_max;
  w_lo_ = omega_min_ * omega_min_;
  w_hi_ = omega_max_ * omega_max_;
  // Every rotor has the same k_T, so the collective column of E^-1 is uniform: T = 4 k_T w_c.
  min_thrust_ = effectiveness_.row(0).sum() * w_lo_;
  max_thrust_ = effectiveness_.row(0).sum() * w_hi_;
  hover_thrust_ = params.mass_kg * params.gravity;
}

Allocation ControlAllocator::allocate(Real thrust_n, const Input& torque_nm) const noexcept {
  Allocation out;
  const bool thrust_finite = std::isfinite(thrust_n);
  const bool torque_finite = torque_nm.allFinite();
  out.saturation.non_finite_demand = !thrust_finite || !torque_finite;
  const Real demand_t = thrust_finite ? thrust_n : hover_thrust_;
  const Input u = torque_finite ? torque_nm : Input::Zero();

  const Real clamped_t = std::clamp(demand_t, min_thrust_, max_thrust_);
  const RotorSpeedsSquared t = inverse_.col(0);
  // Airmode off: the collective may only be reduced below the clamped demand.
  const Problem problem{clamped_t * t,
                        t,
                        u(0) * inverse_.col(1) + u(1) * inverse_.col(2),
                        u(2) * inverse_.col(3),
                        w_lo_,
                        w_hi_,
                        -kInf,
                        config_.airmode ? kInf : 0.0};
  // Priorities in order: roll/pitch scale s, then yaw scale y, then the collective shift.
  const Constraints constraints(problem);
  const Real s = constraints.max_s();
  const Real y = constraints.max_y(s);
  const Real shift = nearest_shift(problem, s, y);
  const RotorSpeedsSquared w = problem.b + shift * t + s * problem.v + y * problem.z;

  // The fits are exact; the clamp only removes rounding at the box faces.
  out.omega_cmd = w.cwiseMax(w_lo_).cwiseMin(w_hi_).cwiseSqrt().cwiseMax(omega_min_).cwiseMin(omega_max_);
  const Eigen::Vector4<Real> produced = effectiveness_ * out.omega_cmd.cwiseAbs2();
  out.thrust_n = produced(0);
  out.torque_nm = produced.tail<3>();
  out.saturation.roll_pitch = s < 1.0;
  out.saturation.yaw = y < 1.0;
  out.saturation.thrust = clamped_t != demand_t || shift != 0.0;
  return out;
}

Input ControlAllocator::torque_authority(Real thrust_n) const noexcept {
  Input authority = Input::Zero();
  if (!std::isfinite(thrust_n) || thrust_n < min_thrust_ || thrust_n > max_thrust_) return authority;
  const RotorSpeedsSquared w = thrust_n * inverse_.col(0);
  for (int axis = 0; axis < 3; ++axis) {
    // The collective pinned: the reach along +e and -e of E^-1's column for this axis.
    const RotorSpeedsSquared e = inverse_.col(axis + 1);
    authority(axis) = std::min(reach(w, e, w_lo_, w_hi_), reach(w, -e, w_lo_, w_hi_));
  }
  return authority;
}

}  // namespace afmpc
