#include "afmpc/fuzzy/discrete_affine_model.hpp"

#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

DiscreteAffineModel discretise(const AffineModel& continuous, Real ts_s, Discretisation method) {
  if (!std::isfinite(ts_s) || ts_s <= 0.0) {
    AFMPC_RAISE(ParameterError("ts", "> 0 and finite [s]", "got " + format_number(ts_s)));
  }
  DiscreteAffineModel out;
  if (method == Discretisation::euler) {
    out.a = StateMatrix::Identity() + continuous.a * ts_s;
    out.b = continuous.b * ts_s;
    out.r = continuous.r * ts_s;
    return out;
  }
  // Augmented system d/dt [x; u; 1] = M [x; u; 1] with u and the constant 1 held over the sample.
  constexpr int n = kStateDim + kInputDim + 1;
  using Augmented = Eigen::Matrix<Real, n, n>;
  Augmented m = Augmented::Zero();
  m.topLeftCorner<kStateDim, kStateDim>() = continuous.a;
  m.block<kStateDim, kInputDim>(0, kStateDim) = continuous.b;
  m.block<kStateDim, 1>(0, kStateDim + kInputDim) = continuous.r;
  const Augmented phi = (m * ts_s).exp();
  out.a = phi.topLeftCorner<kStateDim, kStateDim>();
  out.b = phi.block<kStateDim, kInputDim>(0, kStateDim);
  out.r = phi.block<kStateDim, 1>(0, kStateDim + kInputDim);
  return out;
}

}  // namespace afmpc
