#pragma once
// Two lanes of the solver's scalar: the packed pairs its kernels sum, compare and select in.
//
// Every operation is element-wise IEEE arithmetic on each lane, so a loop written with these
// pairs gives the values of the scalar loop that keeps two accumulators (even and odd terms).
// Two implementations with the same operations, lane by lane:
//  - native: a GCC/Clang vector of two scalars (`vector_size`), one SSE2 register on x86-64
//    (one NEON register on AArch64), with SSE2's movemask for the comparison bits;
//  - portable: a plain struct of two scalars, for other compilers and targets (a Cortex-M4F) and
//    whenever AFMPC_QP_PORTABLE is defined (CMake option AFMPC_QP_PORTABLE).
// Both are always declared (tests compare them); `Lanes2` is the one the solver uses.
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "scalar.hpp"

#if !defined(AFMPC_QP_PORTABLE) && (defined(__GNUC__) || defined(__clang__)) && \
    (defined(__SSE2__) || defined(__ARM_NEON))
#define AFMPC_QP_NATIVE_LANES 1
#endif
// The vector extension's comparison bits are written for double (SSE2's movemask_pd): a float
// core (AFMPC_SCALAR_FLOAT, include/afmpc/scalar.hpp) has the portable lanes only.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(AFMPC_SCALAR_FLOAT)
#define AFMPC_QP_HAVE_VECTOR_LANES 1
#endif

namespace afmpc::qp::detail {

namespace portable {

// Two scalars; the operators are those of the vector extension, applied lane by lane.
struct Lanes2 {
  Scalar lane[2];
};

inline Lanes2 operator+(Lanes2 a, Lanes2 b) { return {{a.lane[0] + b.lane[0], a.lane[1] + b.lane[1]}}; }
inline Lanes2 operator-(Lanes2 a, Lanes2 b) { return {{a.lane[0] - b.lane[0], a.lane[1] - b.lane[1]}}; }
inline Lanes2 operator*(Lanes2 a, Lanes2 b) { return {{a.lane[0] * b.lane[0], a.lane[1] * b.lane[1]}}; }
inline Lanes2 operator*(Lanes2 a, Scalar s) { return {{a.lane[0] * s, a.lane[1] * s}}; }
inline Lanes2 operator*(Scalar s, Lanes2 a) { return {{s * a.lane[0], s * a.lane[1]}}; }
inline Lanes2& operator+=(Lanes2& a, Lanes2 b) { return a = a + b; }
inline Lanes2 splat(Scalar s) { return {{s, s}}; }
inline Lanes2 load2(const Scalar* p) { return {{p[0], p[1]}}; }
inline void store2(Scalar* p, Lanes2 v) {
  p[0] = v.lane[0];
  p[1] = v.lane[1];
}
inline Scalar lane0(Lanes2 v) { return v.lane[0]; }
inline Scalar lane1(Lanes2 v) { return v.lane[1]; }
// a > b ? a : b per lane (b where the comparison is false, a NaN lane of a included).
inline Lanes2 greater_of(Lanes2 a, Lanes2 b) {
  return {{a.lane[0] > b.lane[0] ? a.lane[0] : b.lane[0], a.lane[1] > b.lane[1] ? a.lane[1] : b.lane[1]}};
}
// v < 0 ? -v : v per lane (-0 and NaN stay as they are).
inline Lanes2 magnitude(Lanes2 v) {
  return {{v.lane[0] < 0 ? -v.lane[0] : v.lane[0], v.lane[1] < 0 ? -v.lane[1] : v.lane[1]}};
}
// Bit k set when lane k is > 0 (a NaN lane never is).
inline unsigned positive_bits(Lanes2 v) {
  return static_cast<unsigned>(v.lane[0] > 0) | (static_cast<unsigned>(v.lane[1] > 0) << 1U);
}
// Bit k set when lane k is != 0 (a NaN lane is).
inline unsigned nonzero_bits(Lanes2 v) {
  return static_cast<unsigned>(v.lane[0] != 0) | (static_cast<unsigned>(v.lane[1] != 0) << 1U);
}

}  // namespace portable

#if defined(AFMPC_QP_HAVE_VECTOR_LANES)
namespace native {

using Lanes2 = Scalar __attribute__((vector_size(2 * sizeof(Scalar))));

inline Lanes2 splat(Scalar s) { return Lanes2{s, s}; }
inline Lanes2 load2(const Scalar* p) {
  Lanes2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(Scalar* p, Lanes2 v) { std::memcpy(p, &v, sizeof v); }
inline Scalar lane0(Lanes2 v) { return v[0]; }
inline Scalar lane1(Lanes2 v) { return v[1]; }
inline Lanes2 greater_of(Lanes2 a, Lanes2 b) { return a > b ? a : b; }
inline Lanes2 magnitude(Lanes2 v) { return v < 0.0 ? -v : v; }
inline unsigned positive_bits(Lanes2 v) {
#if defined(__SSE2__)
  return static_cast<unsigned>(_mm_movemask_pd(_mm_cmpgt_pd(v, _mm_setzero_pd())));
#else
  return static_cast<unsigned>(v[0] > 0.0) | (static_cast<unsigned>(v[1] > 0.0) << 1U);
#endif
}
inline unsigned nonzero_bits(Lanes2 v) {
#if defined(__SSE2__)
  return static_cast<unsigned>(_mm_movemask_pd(_mm_cmpneq_pd(v, _mm_setzero_pd())));
#else
  return static_cast<unsigned>(v[0] != 0.0) | (static_cast<unsigned>(v[1] != 0.0) << 1U);
#endif
}

}  // namespace native
#endif

#if defined(AFMPC_QP_NATIVE_LANES)
namespace lanes = native;
#else
namespace lanes = portable;
#endif
using lanes::greater_of;
using lanes::lane0;
using lanes::lane1;
using lanes::Lanes2;
using lanes::load2;
using lanes::magnitude;
using lanes::nonzero_bits;
using lanes::positive_bits;
using lanes::splat;
using lanes::store2;

}  // namespace afmpc::qp::detail
