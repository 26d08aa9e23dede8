#pragma once
// The solver's arithmetic type and the conventions its parts share.
//
// Every part of the solver computes in `Scalar`; the public interface (Problem, Result) is in
// double. It is double today, and the parts are written against the alias (and Lanes2, two of
// them) so that a single-precision build (a Cortex-M4F's FPU) can change it in one place.
#include <limits>

#include "afmpc/scalar.hpp"

namespace afmpc::qp::detail {

using Scalar = Real;

inline constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
// A side with |v| >= kInfiniteBound is infinite (docs/qp-format.md).
inline constexpr Scalar kInfiniteBound = 1e20;

// N, M > 0 are compile-time sizes; 0 means the run-time size n_rt.
template <int N>
inline int size_of(int n_rt) {
  return N > 0 ? N : n_rt;
}

}  // namespace afmpc::qp::detail

// Always inline: the parts of one block solve that run on every iteration are inlined into the
// kernel of each size, so that no object of references to the kernel's arrays is built per
// call and the compiler still sees that the stack workspace aliases nothing.
#if defined(__GNUC__) || defined(__clang__)
#define AFMPC_QP_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define AFMPC_QP_ALWAYS_INLINE inline
#endif
