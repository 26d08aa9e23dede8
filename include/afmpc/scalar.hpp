#pragma once
/// The core's arithmetic type, chosen at compile time (docs/embedded.md "Scalar type").
///
/// `Real` is double unless the core is configured with AFMPC_SCALAR=float (CMake), which defines
/// AFMPC_SCALAR_FLOAT for the core and its consumers: then every vector, matrix, parameter and
/// computation of the core (model, fuzzy, qp, mpc, observer, pid, cascade, control) is single
/// precision, as on a Cortex-M4F's FPU. The double build is the reference: its results are those
/// of the code as it was before the alias (the same types, bit for bit).
#include <limits>

namespace afmpc {

#if defined(AFMPC_SCALAR_FLOAT)
using Real = float;
#else
using Real = double;
#endif

/// True when the core computes in single precision.
inline constexpr bool kSingleScalar = sizeof(Real) == sizeof(float);

/// A numerical tolerance that follows the scalar: `for_double` in the double build (the value
/// the code has always used), `for_float` in the float build, where the unit roundoff is
/// 2^-24 ~ 6e-8 instead of 2^-53 ~ 1.1e-16 and a double's tolerance would never be met.
[[nodiscard]] constexpr Real scalar_tolerance(double for_double, double for_float) noexcept {
  return static_cast<Real>(kSingleScalar ? for_float : for_double);
}

}  // namespace afmpc

/// The same as scalar_tolerance, as a literal: `for_double` in the double build, `for_float` in
/// the float build (the default member initialisers of settings structs use it). The float values
/// of the core are the same power of the unit roundoff as the double ones (docs/embedded.md).
#if defined(AFMPC_SCALAR_FLOAT)
#define AFMPC_SCALAR_TOLERANCE(for_double, for_float) for_float
#else
#define AFMPC_SCALAR_TOLERANCE(for_double, for_float) for_double
#endif
