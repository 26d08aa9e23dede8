#pragma once
// Small dense kernels of the QP solver: dot products, axpy, triangular products, rotations and
// the packed violation scan, on column-major arrays.
//
// Each is a template on the compile-time length N (0: the run-time length n_rt), so a kernel of a
// fixed size gets loops of fixed trip count (unrolled, packed). The summation order is part of
// the contract: the solver's bits depend on it, and the comments say which order each one keeps.
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "lanes.hpp"
#include "scalar.hpp"

namespace afmpc::qp::detail {

// a'b with two accumulators (even and odd terms, then their sum): a short dependency chain,
// deterministic, and one packed multiply-add per pair of terms.
template <int N>
inline Scalar dot(const Scalar* a, const Scalar* b, int n_rt) {
  const int n = size_of<N>(n_rt);
  Lanes2 acc = splat(0.0);
  int i = 0;
  for (; i + 1 < n; i += 2) acc += load2(a + i) * load2(b + i);
  Scalar s0 = lane0(acc);
  const Scalar s1 = lane1(acc);
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

// The kernels below read x (and the second vector) with a stride: entry i at x[i ld]. They read
// a column of L^-1 as the row of the stored J0 = (L^-1)' (factorization.hpp), with the operations
// and the order of their contiguous counterparts above, so the same values.

// ||a||^2 for a with stride ld: dot<N>(a, a)'s two accumulators (even and odd terms).
template <int N>
inline Scalar strided_norm2(const Scalar* a, int ld, int n_rt) {
  const int n = size_of<N>(n_rt);
  Scalar s0 = 0.0;
  Scalar s1 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i * ld] * a[i * ld];
    s1 += a[(i + 1) * ld] * a[(i + 1) * ld];
  }
  if (i < n) s0 += a[i * ld] * a[i * ld];
  return s0 + s1;
}

// ||c0 p0 + c1 p1||^2 for two vectors with stride ld: the products, sums and two-accumulator
// order of dot<N>(v, v) applied to v = c0 p0 + c1 p1, so the same value as forming v first.
template <int N>
inline Scalar strided_combined_norm2(const Scalar* c0, Scalar p0, const Scalar* c1, Scalar p1, int ld,
                                     int n_rt) {
  const int n = size_of<N>(n_rt);
  Scalar s0 = 0.0;
  Scalar s1 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    const Scalar t0 = c0[i * ld] * p0 + c1[i * ld] * p1;
    const Scalar t1 = c0[(i + 1) * ld] * p0 + c1[(i + 1) * ld] * p1;
    s0 += t0 * t0;
    s1 += t1 * t1;
  }
  if (i < n) {
    const Scalar t = c0[i * ld] * p0 + c1[i * ld] * p1;
    s0 += t * t;
  }
  return s0 + s1;
}

// y = alpha x for x with stride ld.
template <int N>
inline void strided_scale_copy(Scalar alpha, const Scalar* __restrict x, int ld, Scalar* __restrict y,
                               int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = alpha * x[i * ld];
}

// y = a p + b r for a and b with stride ld.
template <int N>
inline void strided_combine(const Scalar* __restrict a, Scalar p, const Scalar* __restrict b, Scalar r,
                            int ld, Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = a[i * ld] * p + b[i * ld] * r;
}

// a'b summed in index order from zero with one accumulator: the value the loop
// `y = 0; for k: y += a_k x_k` (axpy sweeps over k) gives each entry of y.
template <int N>
inline Scalar ordered_dot(const Scalar* a, const Scalar* b, int n_rt) {
  const int n = size_of<N>(n_rt);
  Scalar s = 0.0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

// y += alpha x (x and y distinct: packed).
template <int N>
inline void axpy(Scalar alpha, const Scalar* __restrict x, Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
}

// y += x .* x, element-wise (x and y distinct: packed).
template <int N>
inline void add_squares(const Scalar* __restrict x, Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += x[i] * x[i];
}

// y = x (x and y distinct: packed).
template <int N>
inline void copy(const Scalar* __restrict x, Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = x[i];
}

// y = a p + b r, element-wise (y distinct from a and b: packed).
template <int N>
inline void combine(const Scalar* __restrict a, Scalar p, const Scalar* __restrict b, Scalar r,
                    Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = a[i] * p + b[i] * r;
}

// y = alpha x (x and y distinct).
template <int N>
inline void scale_copy(Scalar alpha, const Scalar* __restrict x, Scalar* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = alpha * x[i];
}

// acc[p] += vk * U(2p .. 2p+1, K) for the row pairs p <= K / 2 of column K (see upper_times).
template <int K>
inline void add_upper_column(const Scalar* col, Scalar vk, Lanes2* acc) {
  for (int p = 0; 2 * p <= K; ++p) acc[p] += vk * load2(col + 2 * p);
}

// out = U v for an upper-triangular U of compile-time order N (column-major, the zeros below the
// diagonal stored): the columns from the last to the first, with the partial sums of each pair of
// rows kept in a register. Row r sums the columns k >= r in decreasing k, as the axpy sweep of the
// run-time kernel does; the second row of a pair also adds the stored zero U(2p + 1, 2p).
template <int N>
inline void upper_times(const Scalar* U, const Scalar* v, Scalar* out) {
  constexpr int pairs = N / 2;
  Lanes2 acc[pairs > 0 ? pairs : 1];
  Scalar tail = 0.0;
  const Scalar* last = U + (N - 1) * N;
  for (int p = 0; p < pairs; ++p) acc[p] = v[N - 1] * load2(last + 2 * p);
  if constexpr (N % 2 == 1) tail = v[N - 1] * last[N - 1];
  [&]<int... Ks>(std::integer_sequence<int, Ks...>) {
    (add_upper_column<N - 2 - Ks>(U + (N - 2 - Ks) * N, v[N - 2 - Ks], acc), ...);
  }
  (std::make_integer_sequence<int, N - 1>{});
  for (int p = 0; p < pairs; ++p) store2(out + 2 * p, acc[p]);
  if constexpr (N % 2 == 1) out[N - 1] = tail;
}

// Rotate columns a, b: a <- c a + s b, b <- -s a + c b. a and b are distinct columns; saying so
// (__restrict) lets the compiler pack the loop (the same IEEE operations on each element).
template <int N>
inline void rotate(Scalar c, Scalar s, Scalar* __restrict a, Scalar* __restrict b, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) {
    const Scalar ai = a[i];
    const Scalar bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

// first ? a : b on the bit patterns, so that it cannot become a branch (the scan's choice of side
// is data-dependent and unpredictable).
inline Real select(bool first, Real a, Real b) {
  using Bits = std::conditional_t<sizeof(Real) == sizeof(std::uint64_t), std::uint64_t, std::uint32_t>;
  const Bits mask = Bits{0} - static_cast<Bits>(first);
  return std::bit_cast<Real>(
      static_cast<Bits>((std::bit_cast<Bits>(a) & mask) | (std::bit_cast<Bits>(b) & ~mask)));
}

// max_i |x_i| over n entries (a NaN entry is skipped), in pairs.
template <int N>
inline Scalar max_abs(const Scalar* x, int n_rt) {
  const int n = size_of<N>(n_rt);
  Lanes2 acc = splat(0.0);
  int i = 0;
  for (; i + 1 < n; i += 2) acc = greater_of(magnitude(load2(x + i)), acc);
  Scalar r = lane1(acc) > lane0(acc) ? lane1(acc) : lane0(acc);
  if (i < n) {
    const Scalar a = std::abs(x[i]);
    r = a > r ? a : r;
  }
  return r;
}

// Violations of up to 64 constraints with values v: score[k] = max(lo[k] - v[k], v[k] - hi[k]) +
// pen[k] (the scalar expression, element by element, in pairs), and the mask of the k with
// score[k] > 0 (a NaN score never sets its bit).
template <int C>
inline std::uint64_t violations(const Scalar* lo, const Scalar* hi, const Scalar* v, const Scalar* pen,
                                int count_rt, Scalar* score) {
  const int count = size_of<C>(count_rt);
  std::uint64_t mask = 0;
  int k = 0;
  for (; k + 1 < count; k += 2) {
    const Lanes2 vk = load2(v + k);
    const Lanes2 sk = greater_of(load2(lo + k) - vk, vk - load2(hi + k)) + load2(pen + k);
    store2(score + k, sk);
    mask |= static_cast<std::uint64_t>(positive_bits(sk)) << k;
  }
  if (k < count) {
    const Scalar vl = lo[k] - v[k];
    const Scalar vu = v[k] - hi[k];
    score[k] = (vl > vu ? vl : vu) + pen[k];
    mask |= static_cast<std::uint64_t>(score[k] > 0.0) << k;
  }
  return mask;
}

// Bit i set for each entry v[i] != 0 of n <= 64 entries (a NaN counts as non-zero), in pairs.
inline std::uint64_t nonzero_mask(const Scalar* v, int n) {
  std::uint64_t mask = 0;
  int i = 0;
  for (; i + 1 < n; i += 2) mask |= static_cast<std::uint64_t>(nonzero_bits(load2(v + i))) << i;
  if (i < n) mask |= static_cast<std::uint64_t>(v[i] != 0.0 ? 1 : 0) << i;
  return mask;
}

// A constraint's oriented normal n (side +1: n = a; side -1: n = -a) in the form its products
// use: a bound's e_i scaled by p0, a row with at most two non-zeros as (i0, p0), (i1, p1), or a
// dense vector. Every product with it gives the dense product's value (a zero term adds exactly
// 0, and two terms are summed in the same order as the dense loops).
struct Normal {
  enum Kind : int { bound = 0, sparse = 1, dense = 2 };
  int kind;
  int i0;
  int i1;
  Scalar p0;
  Scalar p1;
  const Scalar* values;  // the dense vector (kind dense)
};

// n'v.
template <int N>
inline Scalar normal_dot(const Normal& nr, const Scalar* v, int n_rt) {
  if (nr.kind == Normal::bound) return nr.p0 * v[nr.i0];
  if (nr.kind == Normal::sparse) return nr.p0 * v[nr.i0] + nr.p1 * v[nr.i1];
  return dot<N>(nr.values, v, n_rt);
}

}  // namespace afmpc::qp::detail
