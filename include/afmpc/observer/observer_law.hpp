#pragma once
/// The interface of a disturbance-observer law (docs/extending.md "Observer laws"): what
/// MpcController asks of the estimator of the matched disturbance d in
/// x_{k+1} = A_k x_k + B_k (u_k + d_k) + R_k. The paper's observer (DisturbanceObserver) is one;
/// a program's own law implements this class and is given to MpcController, or registered under
/// a name (observer_registry.hpp) for scenario files.
#include <optional>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Per step k the controller calls estimate(x_k, model_k) once, before its QP, and then
/// record_applied_input(u_k) once with the torque actually applied (achieved or saturated).
/// Every call is noexcept and must not allocate (it runs inside MpcController::step()).
class ObserverLaw {
 public:
  virtual ~ObserverLaw() = default;

  /// d̂_k [N m] from the measured state x_k and the blended model of step k (at the sample time).
  /// nullopt: no estimate this step (the controller then compensates nothing).
  virtual std::optional<Input> estimate(const State& x, const DiscreteAffineModel& model) noexcept = 0;
  /// u_k actually applied [N m], after estimate() of the same step. false: ignored.
  virtual bool record_applied_input(const Input& u_applied) noexcept = 0;
  /// Back to the state after construction.
  virtual void reset() noexcept = 0;
  /// d̂ of the last estimate(), or nullopt before the first one.
  [[nodiscard]] virtual std::optional<Input> current() const noexcept = 0;
};

}  // namespace afmpc
