#pragma once
// Factorisation of the Hessian, H = L L', and the products with its inverse factors.
//
// The solver never uses L itself: it keeps J0 = L^-T (upper triangular) and ||L^-1 e_i||^2 =
// (H^-1)_ii (FactorView). With w = L'x the Hessian becomes I, a constraint normal n becomes
// m = L^-1 n (to_w_space) and a w-space vector v maps back as L^-T v (to_x_space). L^-1 = J0' is
// not stored a second time: its column p is row p of J0, read with stride n (the same numbers, and
// the same operations in the same order, as a stored copy gave), so a solve writes and reads one
// n x n factor instead of two.
//  - Compile-time n: the square-root-free H = U D U' (U unit lower), L = U D^1/2, so that no
//    square root sits on the column-to-column dependency chain (only 1 / D_j does).
//  - Run-time n: a left-looking column Cholesky.
// Both stop at a pivot <= pivot_tolerance * max_i H_ii or a non-finite one (H is then not
// positive definite, or not finite). Only the lower triangle of H is read.
#include <algorithm>
#include <cmath>
#include <utility>

#include "afmpc/qp/types.hpp"
#include "dense_kernels.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

// The U D U' factorisation's arrays (compile-time order N). Entries outside the triangles of U,
// UD and Y are never read and are left unset. Y = U^-1 is formed after the last column of UD is
// read, so it takes UD's place (one n x n array fewer to write).
template <int N>
struct UduFactors {
  alignas(64) Scalar U[N * N];
  alignas(64) Scalar UD[N * N];  // U(:, k) D_k, then Y = U^-1 (unit lower), row i at UD + i N
  alignas(64) Scalar inv_sqrt_d[N];
  alignas(64) Scalar col_norm2[N] = {};
};

// Column j of U and D: t = H(j:, j) - sum_{k<j} U(j, k) UD(j:, k), D_j = t_0, U(j+1:, j) = t / D_j.
// A separate instantiation per column: compile-time trip counts over the triangle only.
template <int N, int j>
inline bool udu_column(const Scalar* h, Scalar threshold, UduFactors<N>& f) noexcept {
  constexpr int len = N - j;
  alignas(64) Scalar t[len];
  const Scalar* hj = h + j * N + j;
  for (int i = 0; i < len; ++i) t[i] = hj[i];
  for (int k = 0; k < j; ++k) {
    const Scalar a = -f.U[j + k * N];
    const Scalar* dk = f.UD + k * N + j;
    for (int i = 0; i < len; ++i) t[i] += a * dk[i];
  }
  const Scalar pivot = t[0];
  if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
  const Scalar inv = 1.0 / pivot;
  f.inv_sqrt_d[j] = 1.0 / std::sqrt(pivot);  // formed on the side of the dependency chain
  Scalar* dcol = f.UD + j * N + j;
  Scalar* ucol = f.U + j * N + j;
  for (int i = 0; i < len; ++i) dcol[i] = t[i];
  for (int i = 1; i < len; ++i) ucol[i] = t[i] * inv;
  return true;
}

// Column i of J0 = L^-T = U^-T D^-1/2, i.e. row i of L^-1 = D_i^-1/2 Y(i, :) with Y = U^-1:
// Y(i, :) = e_i' - sum_{k<i} U(i, k) Y(k, :), over c <= i (Y(k, c) = 0 for c > k). Adds the
// row's squares to ||L^-1 e_c||^2, summed over the rows i >= c in order.
template <int N, int i>
inline void udu_inverse_row(UduFactors<N>& f, Scalar* j0) noexcept {
  constexpr int len = i + 1;
  alignas(64) Scalar t[len];
  for (int c = 0; c < len; ++c) t[c] = c == i ? 1.0 : 0.0;
  for (int k = 0; k < i; ++k) {
    const Scalar a = -f.U[i + k * N];
    const Scalar* yk = f.UD + k * N;
    for (int c = 0; c < len; ++c) t[c] += a * yk[c];
  }
  Scalar* yi = f.UD + i * N;
  for (int c = 0; c < len; ++c) yi[c] = t[c];
  for (int c = len; c < N; ++c) yi[c] = 0.0;
  const Scalar sc = f.inv_sqrt_d[i];
  Scalar* ji = j0 + i * N;
  for (int c = 0; c < len; ++c) {
    const Scalar v = t[c] * sc;
    ji[c] = v;
    f.col_norm2[c] += v * v;
  }
  for (int c = len; c < N; ++c) ji[c] = 0.0;
}

// H = U D U' for compile-time n = N, into `out`; false at a bad pivot.
template <int N>
bool factorize_udu(const Scalar* h, Scalar threshold, const FactorView& out) noexcept {
  UduFactors<N> f;
  const bool ok = [&]<int... Js>(std::integer_sequence<int, Js...>) {
    return (udu_column<N, Js>(h, threshold, f) && ...);
  }
  (std::make_integer_sequence<int, N>{});
  if (!ok) return false;
  [&]<int... Is>(std::integer_sequence<int, Is...>) { (udu_inverse_row<N, Is>(f, out.j0), ...); }
  (std::make_integer_sequence<int, N>{});
  std::copy(f.col_norm2, f.col_norm2 + N, out.bound_norm2);
  return true;
}

// H = L L' for run-time n, into `out`; false at a bad pivot.
// Left-looking column Cholesky on the lower triangle: t = H(j:, j) - sum_{k<j} L(j, k) L(j:, k)
// (k increasing, the entry-wise formula's order), L(j, j) = sqrt(t_j), L(j+1:, j) = t / L(j, j).
// L is kept with explicit zeros above the diagonal. The column is accumulated in a separate local
// array t: it then aliases no column of L that is read, and stays in registers across the k loop.
// Then J0 = L^-T, column i of J0 = row i of X = L^-1, by forward substitution on whole rows:
// X(i, :) = (e_i' - sum_{k<i} L(i, k) X(k, :)) / L(i, i), over the columns c <= k (X(k, c) = 0
// for c > k), so each entry sees the operations of the entry-wise recurrence in the same order.
inline bool factorize_cholesky(const Scalar* h, int n, Scalar threshold, const FactorView& out) noexcept {
  alignas(64) Scalar L[kMaxVariables * kMaxVariables];
  alignas(64) Scalar inv_diag[kMaxVariables];
  alignas(64) Scalar t[kMaxVariables];
  for (int j = 0; j < n; ++j) {
    Scalar* col = L + j * n;
    const Scalar* hj = h + j * n;
    for (int i = 0; i < n; ++i) t[i] = i >= j ? hj[i] : 0.0;
    for (int k = 0; k < j; ++k) axpy<0>(-L[j + k * n], L + k * n + j, t + j, n - j);
    for (int i = 0; i < j; ++i) t[i] = 0.0;
    const Scalar pivot = t[j];
    if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
    const Scalar ljj = std::sqrt(pivot);
    const Scalar inv = 1.0 / ljj;
    inv_diag[j] = inv;
    for (int i = 0; i < n; ++i) col[i] = t[i] * inv;
    col[j] = ljj;
  }
  Scalar* J0 = out.j0;
  for (int i = 0; i < n; ++i) {
    Scalar* ji = J0 + i * n;
    for (int c = 0; c < n; ++c) t[c] = c == i ? 1.0 : 0.0;
    for (int k = 0; k < i; ++k) axpy<0>(-L[i + k * n], J0 + k * n, t, k + 1);
    const Scalar inv = inv_diag[i];
    for (int c = 0; c < n; ++c) ji[c] = t[c] * inv;
  }
  for (int c = 0; c < n; ++c) out.bound_norm2[c] = strided_norm2<0>(J0 + c, n, n);
  return true;
}

// Factorise H (n x n, N > 0: compile-time n) into `out`; false when a pivot is
// <= pivot_tolerance * max_i |H_ii| or not finite.
template <int N>
bool factorize(const Scalar* h, int n_rt, Scalar pivot_tolerance, const FactorView& out) noexcept {
  const int n = size_of<N>(n_rt);
  Scalar max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(h[i + i * n]));
  const Scalar threshold = pivot_tolerance * max_diag;
  if constexpr (N > 0) {
    return factorize_udu<N>(h, threshold, out);
  } else {
    return factorize_cholesky(h, n, threshold, out);
  }
}

// Products with the inverse factors of one H (compile-time order N, 0: run-time n).
template <int N>
struct InverseFactors {
  const Scalar* j0;  // J0 = L^-T; column p of L^-1 is row p of J0, j0 + p with stride n
  const Scalar* bound_norm2;
  int n;

  [[nodiscard]] int ld() const noexcept { return size_of<N>(n); }

  // out = L^-1 n = J0' n. A bound's and a sparse row's from the rows of J0 (columns of L^-1); a
  // dense one as out_i = (J0 e_i)' n summed in index order from zero, the value of the axpy sweep
  // over the columns of L^-1.
  void to_w_space(const Normal& nr, Scalar* out) const noexcept {
    if (nr.kind == Normal::bound) {
      strided_scale_copy<N>(nr.p0, j0 + nr.i0, ld(), out, n);
      return;
    }
    if (nr.kind == Normal::sparse) {
      strided_combine<N>(j0 + nr.i0, nr.p0, j0 + nr.i1, nr.p1, ld(), out, n);
      return;
    }
    for (int i = 0; i < n; ++i) out[i] = ordered_dot<N>(nr.values, j0 + i * ld(), n);
  }

  // ||L^-1 (p0 e_i0 + p1 e_i1)||^2 of a sparse row, the value of dot<N>(m, m) for its m.
  [[nodiscard]] Scalar sparse_norm2(int i0, Scalar p0, int i1, Scalar p1) const noexcept {
    return strided_combined_norm2<N>(j0 + i0, p0, j0 + i1, p1, ld(), n);
  }

  // out = L^-T v = J0 v (x-space image of a w-space vector): the columns of J0 in decreasing
  // order, column k over its non-zero rows 0..k only (compile-time lengths for fixed n).
  void to_x_space(const Scalar* v, Scalar* out) const noexcept {
    if constexpr (N > 0) {
      upper_times<N>(j0, v, out);
    } else {
      scale_copy<0>(v[n - 1], j0 + (n - 1) * n, out, n);
      for (int k = n - 2; k >= 0; --k) axpy<0>(v[k], j0 + k * n, out, k + 1);
    }
  }

  // out = L^-1 f = J0' f, each column over its non-zero rows 0..j (compile-time lengths for
  // fixed n).
  void times_inverse_l(const Scalar* f, Scalar* out) const noexcept {
    if constexpr (N > 0) {
      [&]<int... Js>(std::integer_sequence<int, Js...>) { ((out[Js] = dot<Js + 1>(j0 + Js * N, f, 0)), ...); }
      (std::make_integer_sequence<int, N>{});
    } else {
      for (int j = 0; j < n; ++j) out[j] = dot<0>(j0 + j * n, f, j + 1);
    }
  }

  // x0 = -H^-1 f = -L^-T (L^-1 f), the unconstrained minimiser; `scratch` holds L^-1 f (n).
  void minimiser(const Scalar* f, Scalar* scratch, Scalar* x0) const noexcept {
    times_inverse_l(f, scratch);
    to_x_space(scratch, x0);
    for (int i = 0; i < n; ++i) x0[i] = -x0[i];
  }
};

}  // namespace afmpc::qp::detail
