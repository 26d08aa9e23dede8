// Goldfarb-Idnani dual active-set method (Math. Programming 27:1-33, 1983,
// doi:10.1007/BF02591962); see include/afmpc/qp/solver.hpp and docs/qp-solver.md.
//
// The kernel is a template on the compile-time number of variables N (0 = run-time n), so the
// default MPC size gets fully unrolled loops behind the same interface.
#include "afmpc/qp/solver.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace afmpc::qp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// `noexcept` and always-inline for a lambda (the two compilers want them in opposite orders). The
// kernel's largest lambdas (finish, add, drop) are inlined so that no closure of references to its
// locals has to be built on every call: that was ~220 instructions of each kernel call, 11 ns of a
// warm solve and 3 times that of a split one.
#if defined(__clang__)
#define AFMPC_NOEXCEPT_INLINE __attribute__((always_inline)) noexcept
#elif defined(__GNUC__)
#define AFMPC_NOEXCEPT_INLINE noexcept __attribute__((always_inline))
#else
#define AFMPC_NOEXCEPT_INLINE noexcept
#endif
constexpr double kInfiniteBound = 1e20;

inline double clean_lower(double v) { return v <= -kInfiniteBound ? -kInf : v; }
inline double clean_upper(double v) { return v >= kInfiniteBound ? kInf : v; }

template <int N>
inline int size_of(int n_rt) {
  return N > 0 ? N : n_rt;
}

// Two lanes of doubles (a packed SSE2 register on x86-64, NEON on AArch64); element-wise IEEE
// operations, so the values are those of the scalar two-accumulator loop.
using Lanes2 = double __attribute__((vector_size(16)));

inline Lanes2 load2(const double* p) {
  Lanes2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Two accumulators (even and odd terms, then their sum): a short dependency chain, deterministic,
// and one packed multiply-add per pair of terms.
template <int N>
inline double dot(const double* a, const double* b, int n_rt) {
  const int n = size_of<N>(n_rt);
  Lanes2 acc = {0.0, 0.0};
  int i = 0;
  for (; i + 1 < n; i += 2) acc += load2(a + i) * load2(b + i);
  double s0 = acc[0];
  const double s1 = acc[1];
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

// ||c0 p0 + c1 p1||^2 for two vectors of length n: the products, sums and two-accumulator order of
// dot<N>(v, v) applied to v = c0 p0 + c1 p1, so the same value as forming v first.
template <int N>
inline double combined_norm2(const double* c0, double p0, const double* c1, double p1, int n_rt) {
  const int n = size_of<N>(n_rt);
  Lanes2 acc = {0.0, 0.0};
  int i = 0;
  for (; i + 1 < n; i += 2) {
    const Lanes2 t = load2(c0 + i) * p0 + load2(c1 + i) * p1;
    acc += t * t;
  }
  double s0 = acc[0];
  const double s1 = acc[1];
  if (i < n) {
    const double t = c0[i] * p0 + c1[i] * p1;
    s0 += t * t;
  }
  return s0 + s1;
}

template <int N>
inline void axpy(double alpha, const double* __restrict x, double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
}

// y += x .* x, element-wise (x and y distinct: packed).
template <int N>
inline void add_squares(const double* __restrict x, double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += x[i] * x[i];
}

// y = x (x and y distinct: packed).
template <int N>
inline void copy(const double* __restrict x, double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = x[i];
}

// y = a p + b r, element-wise (y distinct from a and b: packed).
template <int N>
inline void combine(const double* __restrict a, double p, const double* __restrict b, double r,
                    double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = a[i] * p + b[i] * r;
}

// acc[p] += vk * U(2p .. 2p+1, K) for the row pairs p <= K / 2 of column K (see upper_times).
template <int K>
inline void add_upper_column(const double* col, double vk, Lanes2* acc) {
  for (int p = 0; 2 * p <= K; ++p) acc[p] += vk * load2(col + 2 * p);
}

// out = U v for an upper-triangular U of compile-time order N (column-major, the zeros below the
// diagonal stored): the columns from the last to the first, with the partial sums of each pair of
// rows kept in a register. Row r sums the columns k >= r in decreasing k, as the axpy sweep of the
// run-time kernel does; the second row of a pair also adds the stored zero U(2p + 1, 2p).
template <int N>
inline void upper_times(const double* U, const double* v, double* out) {
  constexpr int pairs = N / 2;
  Lanes2 acc[pairs > 0 ? pairs : 1];
  double tail = 0.0;
  const double* last = U + (N - 1) * N;
  for (int p = 0; p < pairs; ++p) acc[p] = v[N - 1] * load2(last + 2 * p);
  if constexpr (N % 2 == 1) tail = v[N - 1] * last[N - 1];
  [&]<int... Ks>(std::integer_sequence<int, Ks...>) {
    (add_upper_column<N - 2 - Ks>(U + (N - 2 - Ks) * N, v[N - 2 - Ks], acc), ...);
  }
  (std::make_integer_sequence<int, N - 1>{});
  for (int p = 0; p < pairs; ++p) std::memcpy(out + 2 * p, &acc[p], sizeof acc[p]);
  if constexpr (N % 2 == 1) out[N - 1] = tail;
}

// y = alpha x (x and y distinct).
template <int N>
inline void scale_copy(double alpha, const double* __restrict x, double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] = alpha * x[i];
}

// Rotate columns a, b: a <- c a + s b, b <- -s a + c b. a and b are distinct columns; saying so
// (__restrict) lets the compiler use packed SSE2 operations (the same IEEE operations on each
// element as the scalar loop, so the same values).
template <int N>
inline void rotate(double c, double s, double* __restrict a, double* __restrict b, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) {
    const double ai = a[i];
    const double bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

// first ? a : b on the bit patterns, so that it cannot become a branch: the scan's choice of side
// is data-dependent. When GCC compiled it as a branch, cachegrind's branch simulation counted 17
// more mispredictions per rand_Np3 QP and the solve was 19 % slower (docs/qp-solver.md, "What was tried").
inline double select(bool first, double a, double b) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(first);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) |
                               (std::bit_cast<std::uint64_t>(b) & ~mask));
}

// max_i |x_i| over n entries (a NaN entry is skipped), in pairs.
template <int N>
inline double max_abs(const double* x, int n_rt) {
  const int n = size_of<N>(n_rt);
  Lanes2 acc = {0.0, 0.0};
  int i = 0;
  for (; i + 1 < n; i += 2) {
    const Lanes2 v = load2(x + i);
    const Lanes2 a = v < 0.0 ? -v : v;
    acc = a > acc ? a : acc;
  }
  double r = acc[1] > acc[0] ? acc[1] : acc[0];
  if (i < n) {
    const double a = std::abs(x[i]);
    r = a > r ? a : r;
  }
  return r;
}

// Violations of up to 64 constraints with values v: score[k] = max(lo[k] - v[k], v[k] - hi[k]) +
// pen[k] (the scalar expression, element by element, in pairs), and the mask of the k with
// score[k] > 0 (a NaN score never sets its bit).
template <int C>
inline std::uint64_t violations(const double* lo, const double* hi, const double* v, const double* pen,
                                int count_rt, double* score) {
  const int count = C > 0 ? C : count_rt;
  std::uint64_t mask = 0;
  int k = 0;
  for (; k + 1 < count; k += 2) {
    const Lanes2 vk = load2(v + k);
    const Lanes2 vl = load2(lo + k) - vk;
    const Lanes2 vu = vk - load2(hi + k);
    const Lanes2 sk = (vl > vu ? vl : vu) + load2(pen + k);
    std::memcpy(score + k, &sk, sizeof sk);
#if defined(__SSE2__)
    const auto bits = static_cast<unsigned>(_mm_movemask_pd(_mm_cmpgt_pd(sk, _mm_setzero_pd())));
#else
    const auto bits = static_cast<unsigned>(sk[0] > 0.0) | (static_cast<unsigned>(sk[1] > 0.0) << 1U);
#endif
    mask |= static_cast<std::uint64_t>(bits) << k;
  }
  if (k < count) {
    const double vl = lo[k] - v[k];
    const double vu = v[k] - hi[k];
    score[k] = (vl > vu ? vl : vu) + pen[k];
    mask |= static_cast<std::uint64_t>(score[k] > 0.0) << k;
  }
  return mask;
}

// Bit i set for each entry v[i] != 0 of n <= 64 entries (a NaN counts as non-zero), in pairs.
inline std::uint64_t nonzero_mask(const double* v, int n) {
  std::uint64_t mask = 0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    const Lanes2 x = load2(v + i);
#if defined(__SSE2__)
    const auto bits = static_cast<unsigned>(_mm_movemask_pd(_mm_cmpneq_pd(x, _mm_setzero_pd())));
#else
    const auto bits = static_cast<unsigned>(x[0] != 0.0) | (static_cast<unsigned>(x[1] != 0.0) << 1U);
#endif
    mask |= static_cast<std::uint64_t>(bits) << i;
  }
  if (i < n) mask |= static_cast<std::uint64_t>(v[i] != 0.0 ? 1 : 0) << i;
  return mask;
}

// Row j of a column-major matrix with `rows` rows and `cols` columns: ||a_j||_1 (summed in column
// order) into norm1 and its first two non-zeros as (column, value) pairs into index / value,
// padded with (0, 0.0); returns the row's number of non-zeros.
inline int analyse_row(const double* a, int j, int rows, int cols, int* index, double* value, double& norm1) {
  double s1 = 0.0;
  int nnz = 0;
  index[0] = index[1] = 0;
  value[0] = value[1] = 0.0;
  for (int k = 0; k < cols; ++k) {
    const double v = a[j + static_cast<std::ptrdiff_t>(k) * rows];
    s1 += std::abs(v);
    if (v != 0.0) {
      if (nnz < 2) {
        index[nnz] = k;
        value[nnz] = v;
      }
      ++nnz;
    }
  }
  norm1 = s1;
  return nnz;
}

// X = L^-1 = J0' (column-major, full: the zeros above the diagonal are stored too), so that the
// w-space normal  m = L^-1 e_p  of a bound is the contiguous column X(:, p).
template <int N>
inline void transpose_into(const double* j0, double* x, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) x[r + c * n] = j0[c + r * n];
}

// nrm[p] = ||L^-1 e_p||^2 = (H^-1)_pp, the squared w-space norm of bound p's normal.
template <int N>
inline void column_norms(const double* x, double* nrm, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int c = 0; c < n; ++c) nrm[c] = dot<N>(x + c * n, x + c * n, n);
}

}  // namespace

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::optimal:
      return "optimal";
    case Status::iteration_limit:
      return "iteration_limit";
    case Status::primal_infeasible:
      return "primal_infeasible";
    case Status::not_positive_definite:
      return "not_positive_definite";
    case Status::invalid_problem:
      return "invalid_problem";
  }
  return "unknown";
}

Solver::Solver(int max_variables, int max_constraints, Settings settings)
    : max_n_(max_variables), max_m_(max_constraints), settings_(settings) {
  if (max_variables < 1 || max_variables > kMaxVariables) {
    throw std::invalid_argument("qp::Solver: max_variables = " + std::to_string(max_variables) +
                                " must be in [1, " + std::to_string(kMaxVariables) + "]");
  }
  if (max_constraints < 0 || max_constraints > kMaxConstraints) {
    throw std::invalid_argument("qp::Solver: max_constraints = " + std::to_string(max_constraints) +
                                " must be in [0, " + std::to_string(kMaxConstraints) + "]");
  }
  if (settings.max_iterations < 0) {
    throw std::invalid_argument("qp::Settings::max_iterations must be >= 0");
  }
  const auto check_tol = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("qp::Settings::") + name + " must be finite and > 0");
    }
  };
  check_tol(settings.feasibility_tolerance, "feasibility_tolerance");
  check_tol(settings.activation_tolerance, "activation_tolerance");
  check_tol(settings.dependency_tolerance, "dependency_tolerance");
  check_tol(settings.pivot_tolerance, "pivot_tolerance");

  const auto n = static_cast<std::size_t>(max_n_);
  const auto nc = static_cast<std::size_t>(max_n_) + static_cast<std::size_t>(max_m_);
  row_structure_.a.assign(static_cast<std::size_t>(max_m_) * n, 0.0);
  row_structure_.index.assign(2 * static_cast<std::size_t>(max_m_), 0);
  row_structure_.value.assign(2 * static_cast<std::size_t>(max_m_), 0.0);
  row_structure_.norm1.assign(static_cast<std::size_t>(max_m_), 0.0);
  j0_.assign(n * n, 0.0);
  linv_.assign(n * n, 0.0);
  bound_norm2_.assign(n, 0.0);
  j1_.assign(n * n, 0.0);
  j_.assign(n * n, 0.0);
  r_.assign(n * n, 0.0);
  for (auto* v : {&d_, &z_, &step_, &u_, &normal_, &x_, &g_, &rinv_, &h_, &hz_, &rhs_}) v->assign(n + 1, 0.0);
  for (auto* v : {&ax_, &sax_, &norm1_}) v->assign(static_cast<std::size_t>(max_m_) + 1, 0.0);
  lo_.assign(nc, 0.0);
  j1_rowdot2_.assign(static_cast<std::size_t>(max_m_) + 1, 0.0);
  j1_row2_.assign(n + 1, 0.0);
  arow_.assign(n + 1, 0.0);
  row_norm2_.assign(static_cast<std::size_t>(max_m_) + 1, 0.0);
  score_.assign(nc, 0.0);
  pen_.assign(nc, 0.0);
  hi_.assign(nc, 0.0);
  active_.assign(n + 1, 0);
  side_.assign(n + 1, 0);
  position_.assign(nc, -1);
  prev_active_.assign(n + 1, 0);
  prev_side_.assign(n + 1, 0);
  warm_constraint_.assign(n + 1, 0);
  warm_side_.assign(n + 1, 0);
  block_warm_constraint_.assign(n + 1, 0);
  block_warm_side_.assign(n + 1, 0);
  const auto m_sz = static_cast<std::size_t>(max_m_);
  mask_a_.assign(m_sz * n, 0.0);
  row_mask_.assign(m_sz + 1, 0);
  block_of_.assign(n, 0);
  row_block_.assign(m_sz + 1, 0);
  identity_.resize(std::max(n, m_sz) + 1);
  for (std::size_t i = 0; i < identity_.size(); ++i) identity_[i] = static_cast<int>(i);
  block_variables_.assign(n, 0);
  block_rows_.assign(m_sz + 1, 0);
  local_index_.assign(n + m_sz, 0);
  block_h_.assign(n * n, 0.0);
  block_j0_.assign(n * n, 0.0);
  block_linv_.assign(n * n, 0.0);
  block_bound_norm2_.assign(n, 0.0);
  split_a_.assign(m_sz * n, 0.0);
  split_index_.assign(2 * m_sz + 2, 0);
  split_value_.assign(2 * m_sz + 2, 0.0);
  split_norm1_.assign(m_sz + 1, 0.0);
  for (auto* v : {&block_f_, &block_lb_, &block_ub_}) v->assign(n, 0.0);
  for (auto* v : {&block_la_, &block_ua_}) v->assign(m_sz + 1, 0.0);
  result_.x.setZero(max_n_);
  result_.multipliers_variable.setZero(max_n_);
  result_.multipliers_constraint.setZero(max_m_);
}

template <int N>
bool Solver::factorize(const double* h, int n_rt, double* j0, double* linv, double* bound_norm2) noexcept {
  const int n = size_of<N>(n_rt);
  // All work happens in local arrays: the compiler then knows they alias nothing (with the
  // member workspace it had to assume they might, and every inner-loop update went through
  // memory as a store-to-load chain). Arithmetic and its order are unchanged.
  constexpr int cap = N > 0 ? N : kMaxVariables;
  alignas(64) double L[cap * cap];
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(h[i + i * n]));
  const double threshold = settings_.pivot_tolerance * max_diag;
  if constexpr (N > 0) {
    // Compile-time n: the square-root-free form H = U D U' (U unit lower), L = U D^1/2, so that
    // no square root sits on the column-to-column dependency chain (only 1 / D_j does);
    // 1 / sqrt(D_j) is formed on the side. Column j of U and row i of U^-1 are each a separate
    // instantiation with a compile-time trip count, so only the triangular ranges are computed
    // and every loop is still unrolled and vectorised. Entries outside the triangles of U, UD
    // and Y are never read and are left unset.
    (void)L;
    alignas(64) double U[N * N];
    alignas(64) double UD[N * N];  // U(:, k) D_k
    alignas(64) double inv_sqrt_d[N];
    const auto ldl_col = [&]<int j>() noexcept {
      constexpr int len = N - j;
      alignas(64) double t[len];
      const double* hj = h + j * N + j;
      for (int i = 0; i < len; ++i) t[i] = hj[i];
      for (int k = 0; k < j; ++k) {
        const double a = -U[j + k * N];
        const double* dk = UD + k * N + j;
        for (int i = 0; i < len; ++i) t[i] += a * dk[i];
      }
      const double pivot = t[0];
      if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
      const double inv = 1.0 / pivot;
      inv_sqrt_d[j] = 1.0 / std::sqrt(pivot);
      double* dcol = UD + j * N + j;
      double* ucol = U + j * N + j;
      for (int i = 0; i < len; ++i) dcol[i] = t[i];
      for (int i = 1; i < len; ++i) ucol[i] = t[i] * inv;
      return true;
    };
    const bool ok = [&]<int... Js>(std::integer_sequence<int, Js...>) {
      return (ldl_col.template operator()<Js>() && ...);
    }
    (std::make_integer_sequence<int, N>{});
    if (!ok) return false;
    // J0 = L^-T = U^-T D^-1/2: column i of J0 = row i of L^-1 = D_i^-1/2 Y(i, :) with Y = U^-1
    // (unit lower): Y(i, :) = e_i' - sum_{k<i} U(i, k) Y(k, :), over c <= i (Y(k, c) = 0, c > k).
    double* J0 = j0;
    alignas(64) double Y[N * N];
    alignas(64) double col_norm2[N] = {};
    const auto inv_row = [&]<int i>() noexcept {
      constexpr int len = i + 1;
      alignas(64) double t[len];
      for (int c = 0; c < len; ++c) t[c] = c == i ? 1.0 : 0.0;
      for (int k = 0; k < i; ++k) {
        const double a = -U[i + k * N];
        const double* yk = Y + k * N;
        for (int c = 0; c < len; ++c) t[c] += a * yk[c];
      }
      double* yi = Y + i * N;
      for (int c = 0; c < len; ++c) yi[c] = t[c];
      for (int c = len; c < N; ++c) yi[c] = 0.0;
      const double sc = inv_sqrt_d[i];
      double* ji = J0 + i * N;
      for (int c = 0; c < len; ++c) {
        const double v = t[c] * sc;
        ji[c] = v;
        col_norm2[c] += v * v;  // ||L^-1 e_c||^2, summed over the rows i >= c in order
      }
      for (int c = len; c < N; ++c) ji[c] = 0.0;
    };
    [&]<int... Is>(std::integer_sequence<int, Is...>) { (inv_row.template operator()<Is>(), ...); }
    (std::make_integer_sequence<int, N>{});
    transpose_into<N>(J0, linv, n);
    std::copy(col_norm2, col_norm2 + N, bound_norm2);
    return true;
  }
  // Left-looking column Cholesky on the lower triangle, in full-length column operations
  // (fixed trip count n: unrolled and vectorised for compile-time n). L is kept with explicit
  // zeros above the diagonal, so  t = H(:, j) - sum_{k<j} L(j,k) L(:, k)  gives every entry
  // L(i,j), i >= j, with the same operations in the same order (k increasing) as the
  // entry-wise formula; rows i < j are cleared. Only the lower triangle of H is read.
  // The column is accumulated in a separate local array t: it then aliases no column of L
  // that is read, and stays in (packed) registers across the k loop.
  alignas(64) double inv_diag[cap];
  alignas(64) double t[cap];
  for (int j = 0; j < n; ++j) {
    double* col = L + j * n;
    const double* hj = h + j * n;
    for (int i = 0; i < n; ++i) t[i] = i >= j ? hj[i] : 0.0;
    for (int k = 0; k < j; ++k) {
      if constexpr (N > 0) {
        axpy<N>(-L[j + k * n], L + k * n, t, n);  // fixed length: unrolled
      } else {
        axpy<0>(-L[j + k * n], L + k * n + j, t + j, n - j);  // rows >= j only (same values)
      }
    }
    for (int i = 0; i < j; ++i) t[i] = 0.0;
    const double pivot = t[j];
    if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
    const double ljj = std::sqrt(pivot);
    const double inv = 1.0 / ljj;
    inv_diag[j] = inv;
    for (int i = 0; i < n; ++i) col[i] = t[i] * inv;
    col[j] = ljj;
  }
  // J0 = L^-T, column i of J0 = row i of X = L^-1, by forward substitution on whole rows:
  // X(i,:) = (e_i' - sum_{k<i} L(i,k) X(k,:)) / L(i,i). X(k, c) = 0 for c > k, so each entry
  // sees the same operations in the same order as the entry-wise recurrence.
  double* J0 = j0;
  for (int i = 0; i < n; ++i) {
    double* ji = J0 + i * n;
    for (int c = 0; c < n; ++c) t[c] = c == i ? 1.0 : 0.0;
    for (int k = 0; k < i; ++k) {
      if constexpr (N > 0) {
        axpy<N>(-L[i + k * n], J0 + k * n, t, n);  // fixed length: unrolled
      } else {
        axpy<0>(-L[i + k * n], J0 + k * n, t, k + 1);  // X(k, c) = 0 for c > k
      }
    }
    const double inv = inv_diag[i];
    for (int c = 0; c < n; ++c) ji[c] = t[c] * inv;
  }
  transpose_into<N>(J0, linv, n);
  column_norms<N>(linv, bound_norm2, n);
  return true;
}

// Empty result for n variables and m rows (compile-time sizes where known: fixed-length stores).
template <int N, int M>
void Solver::clear_result(int n_rt, int m_rt) noexcept {
  const int n = size_of<N>(n_rt);
  const int m = size_of<M>(m_rt);
  Result& res = result_;
  res.iterations = 0;
  res.warm_start_constraints = 0;
  res.blocks = 1;
  res.x.setZero(n);
  res.multipliers_variable.setZero(n);
  res.multipliers_constraint.setZero(m);
  std::fill_n(res.activity_variable.begin(), n, Activity::inactive);
  std::fill_n(res.activity_constraint.begin(), m, Activity::inactive);
  res.active_set_size = 0;
  res.max_violation = 0.0;
  res.primal_feasible = true;
  prev_fill_ = 0;
}

template <int N, int M>
Status Solver::solve_kernel(Block& block) noexcept {
  const View& problem = block.qp;
  const int n = size_of<N>(problem.n);
  const int m = size_of<M>(problem.m);
  const int nc = n + m;
  // The result of the whole problem, into which this block writes its entries (solve() has
  // cleared it); global(c) is the whole problem's index of local constraint c.
  Result& res = result_;
  const int* const gvar = block.variable;
  const int* const grow = block.row;
  const auto global = [&](int c) noexcept { return c < n ? gvar[c] : block.total_n + grow[c - n]; };
  int warm_kept = 0;
  if (block.clear_result) clear_result<N, M>(n, m);
  // Dual iterations of this block (its share of the cap), added to the result by finish.
  int it = 0;

  const double* A = problem.a;
  const double* f = problem.f;
  // Workspace: with compile-time sizes it lives on the stack, where the compiler can see that
  // none of it aliases the problem data, the result or each other (it then keeps values in
  // registers across the loops); the run-time-size kernel uses the members sized at construction.
  // The fixed-size frame is aligned to a 4 KiB page (the first array): without that the time per
  // solve depended on where the stack happened to lie (shifting the environment by 16 bytes moved
  // rand_Np10 between 1.15 and 1.40 us, and about 40 % of the processes ran slow), which points at
  // 4K aliasing of workspace stores with loads of the solver's heap arrays. Page-aligned, every
  // stack position measured the same. It costs up to 4 KiB of extra stack per solve.
  constexpr bool local_n = N > 0;
  constexpr bool local_c = N > 0 && M > 0;
  constexpr int ln = local_n ? N : 1;
  constexpr int lc = local_c ? N + M : 1;
  alignas(local_n ? 4096 : 64) double j_loc[ln * ln];
  alignas(64) double j1_loc[ln * ln];
  alignas(64) double r_loc[ln * ln];
  alignas(64) double v_loc[11][ln + 1];
  alignas(64) double c_loc[3][lc + 1];
  alignas(64) double bnd_loc[2][lc];
  alignas(64) int act_loc[ln + 1];
  alignas(64) std::int8_t sd_loc[ln + 1];
  alignas(64) int pos_loc[lc];
  // Sparse rows: a row with at most two non-zeros is kept as (index, value) pairs, padded with
  // (0, 0.0); every product over it then gives the same value as the dense sum (a zero term
  // adds exactly 0, and two terms are summed in the same order by every dense loop used here).
  constexpr int ls = local_c ? M : kMaxConstraints;
  alignas(64) int sp_idx[ls][2];
  alignas(64) double sp_val[ls][2];
  alignas(64) double score_loc[lc];  // scaled violations of one scan
  alignas(64) double pen_loc[lc];
  alignas(64) double row_norm2_loc[local_c ? M : 1];
  alignas(64) double j1_rowdot2_loc[local_c ? M : 1];
  alignas(64) double j1_row2_loc[ln];
  alignas(64) double arow_loc[ln];
  double* const Q = local_n ? j_loc : j_.data();     // Q1 (w = L'x space), columns 0..q-1
  double* const J1 = local_n ? j1_loc : j1_.data();  // J1 = L^-T Q1 (x space), same columns
  const double* const J0 = block.j0;
  const double* const Xl = block.linv;  // L^-1
  const double* const bound_norm2 = block.bound_norm2;
  double* R = local_n ? r_loc : r_.data();
  double* d = local_n ? v_loc[0] : d_.data();
  double* z = local_n ? v_loc[1] : z_.data();
  double* rs = local_n ? v_loc[2] : step_.data();
  double* u = local_n ? v_loc[3] : u_.data();
  double* np = local_n ? v_loc[4] : normal_.data();
  double* x = local_n ? v_loc[5] : x_.data();
  double* g = local_n ? v_loc[6] : g_.data();
  double* bA = local_n ? v_loc[7] : rhs_.data();
  double* rinv = local_n ? v_loc[8] : rinv_.data();
  double* mw = local_n ? v_loc[9] : h_.data();    // m = L^-1 n of the candidate
  double* zw = local_n ? v_loc[10] : hz_.data();  // w-space direction m - Q1 d1; also L^-1 f
  double* ax = local_c ? c_loc[0] : ax_.data();
  double* sax = local_c ? c_loc[1] : sax_.data();
  double* norm1 = local_c ? c_loc[2] : norm1_.data();
  double* score = local_c ? score_loc : score_.data();
  // 0 for a free constraint, -inf for an active or ignored one: added to a violation it gives
  // -inf, or NaN for an infinite one, and neither can win the scan.
  double* pen = local_c ? pen_loc : pen_.data();
  // ||L^-1 a_j||^2 of row j, formed on the row's first violation (-1: not yet).
  double* row_norm2 = local_c ? row_norm2_loc : row_norm2_.data();
  double* j1_rowdot2 = local_c ? j1_rowdot2_loc : j1_rowdot2_.data();
  double* j1_row2 = local_n ? j1_row2_loc : j1_row2_.data();
  double* arow = local_n ? arow_loc : arow_.data();  // a dense row of A (scratch)
  double* lo = local_c ? bnd_loc[0] : lo_.data();
  double* hi = local_c ? bnd_loc[1] : hi_.data();
  int* act = local_n ? act_loc : active_.data();
  std::int8_t* sd = local_n ? sd_loc : side_.data();
  int* pos = local_c ? pos_loc : position_.data();
  bool ax_current = false;  // ax = A x for the current x
  const Settings& st = settings_;
  const int max_it = block.max_iterations;

  bool row_norms_ready = false;  // row_norm2 formed (lazily, by the first scan with a violated row)
  bool sparse_rows = false;      // every row has at most two non-zeros (sp_idx / sp_val valid)
  // ax = A x, row by row with one register accumulator (same summation order over k as a
  // column-oriented product).
  const auto compute_ax = [&]() noexcept {
    if (sparse_rows) {
      for (int j = 0; j < m; ++j) ax[j] = sp_val[j][0] * x[sp_idx[j][0]] + sp_val[j][1] * x[sp_idx[j][1]];
      return;
    }
    for (int j = 0; j < m; ++j) {
      double acc = 0.0;
      for (int k = 0; k < n; ++k) acc += A[j + static_cast<std::ptrdiff_t>(k) * m] * x[k];
      ax[j] = acc;
    }
  };
  const auto finish = [&](Status status, int q) AFMPC_NOEXCEPT_INLINE {
    // Multipliers in the qp-format.md convention: lambda = -side * u.
    // (solve() has set the whole result to zero multipliers and inactive constraints.)
    for (int i = 0; i < q; ++i) {
      const int c = act[i];
      const double lambda = -static_cast<double>(sd[i]) * u[i];
      if (c < n) {
        res.multipliers_variable[gvar[c]] = lambda;
      } else {
        res.multipliers_constraint[grow[c - n]] = lambda;
      }
    }
    for (int i = 0; i < n; ++i) res.x[gvar[i]] = x[i];
    for (int i = 0; i < q; ++i) {
      const int c = act[i];
      const Activity a =
          lo[c] == hi[c] ? Activity::equality : (sd[i] > 0 ? Activity::lower : Activity::upper);
      if (c < n) {
        res.activity_variable[static_cast<std::size_t>(gvar[c])] = a;
      } else {
        res.activity_constraint[static_cast<std::size_t>(grow[c - n])] = a;
      }
      res.active_set[static_cast<std::size_t>(res.active_set_size) + static_cast<std::size_t>(i)] = global(c);
    }
    res.active_set_size += q;
    res.warm_start_constraints += warm_kept;
    res.iterations += it;
    // Feasibility of the returned x (scaling of KktResiduals::primal_feasibility). The absolute
    // violations come first; every scale is >= 1, so when none exceeds the tolerance the scaled
    // test cannot fail and the |A| |x| pass is skipped (same result as the full test).
    if (!ax_current) compute_ax();
    // A NaN value (or an infinite one at an infinite bound) counts as infinitely violated.
    const auto violation_of = [&](int c, double value) noexcept {
      const double vl = lo[c] - value;
      const double vu = value - hi[c];
      const double v = vl > vu ? vl : vu;
      return v > 0.0 ? v : (v == v ? 0.0 : kInf);
    };
    const auto violation = [&](int c) noexcept { return violation_of(c, c < n ? x[c] : ax[c - n]); };
    // Bounds and rows in separate loops (no select on the value's source: packed).
    double worst_abs = 0.0;
    for (int i = 0; i < n; ++i) {
      const double viol = violation_of(i, x[i]);
      worst_abs = viol > worst_abs ? viol : worst_abs;
    }
    for (int j = 0; j < m; ++j) {
      const double viol = violation_of(n + j, ax[j]);
      worst_abs = viol > worst_abs ? viol : worst_abs;
    }
    bool feasible = true;
    if (!(worst_abs <= st.feasibility_tolerance)) {
      for (int j = 0; j < m; ++j) {
        double acc = 0.0;
        if (sparse_rows) {
          acc = std::abs(sp_val[j][0]) * std::abs(x[sp_idx[j][0]]) +
                std::abs(sp_val[j][1]) * std::abs(x[sp_idx[j][1]]);
        } else {
          for (int k = 0; k < n; ++k)
            acc += std::abs(A[j + static_cast<std::ptrdiff_t>(k) * m]) * std::abs(x[k]);
        }
        sax[j] = acc;
      }
      for (int c = 0; c < nc; ++c) {
        const double scale = 1.0 + (c < n ? std::abs(x[c]) : sax[c - n]);
        if (!(violation(c) <= st.feasibility_tolerance * scale)) feasible = false;
      }
    }
    res.max_violation = worst_abs > res.max_violation ? worst_abs : res.max_violation;
    res.primal_feasible = res.primal_feasible && feasible;
    // Warm-start memory (solve() keeps it only when every block ends optimal or at the cap).
    for (int i = 0; i < q; ++i) {
      const auto slot = static_cast<std::size_t>(prev_fill_) + static_cast<std::size_t>(i);
      prev_active_[slot] = global(act[i]);
      prev_side_[slot] = sd[i];
    }
    prev_fill_ += q;
    return status;
  };

  // --- 1. Bounds (|v| >= 1e20 is infinite) and row norms.
  bool contradictory = false;
  bool nan_bound = false;
  bool non_finite = false;  // NaN or infinite entry in f or A (H: see the factorisation below)
  for (int i = 0; i < n; ++i) non_finite |= !std::isfinite(f[i]);
  bool any_equality = false;
  for (int i = 0; i < n; ++i) {
    lo[i] = clean_lower(problem.lb[i]);
    hi[i] = clean_upper(problem.ub[i]);
    pos[i] = -1;
    pen[i] = 0.0;
    j1_row2[i] = 0.0;
  }
  for (int j = 0; j < m; ++j) {
    lo[n + j] = clean_lower(problem.la[j]);
    hi[n + j] = clean_upper(problem.ua[j]);
    pos[n + j] = -1;
    pen[n + j] = 0.0;
    row_norm2[j] = -1.0;
    j1_rowdot2[j] = 0.0;
  }
  // NaN / contradictory bounds and equalities in one branch-free pass.
  for (int c = 0; c < nc; ++c) {
    nan_bound |= std::isnan(lo[c]);
    nan_bound |= std::isnan(hi[c]);
    // lo > hi, or a side no finite value meets (lo = +inf, hi = -inf): inf - inf is NaN.
    contradictory |= !(lo[c] - hi[c] <= 0.0);
    any_equality |= lo[c] == hi[c];
  }
  // Row norms ||a_j||_1 (for the activation tolerance) and the non-zeros of each row; the
  // first two are kept as (index, value) pairs, padded with (0, 0.0). This analysis is kept for the
  // last finite A and reused while A is bitwise the same (the MPC's rate rows never change): one
  // memcmp of A instead of a pass with a branch per entry (for the whole problem's A only; a
  // block's copy of its rows is analysed afresh).
  int max_nnz = 0;
  RowStructure& rs_cache = row_structure_;
  const auto a_bytes = static_cast<std::size_t>(m) * static_cast<std::size_t>(n) * sizeof(double);
  const bool keep = block.keep_row_structure;
  const auto use_rows = [&](const int* index, const double* value, const double* norms, int nnz) noexcept {
    for (int j = 0; j < m; ++j) {
      sp_idx[j][0] = index[2 * j];
      sp_idx[j][1] = index[2 * j + 1];
      sp_val[j][0] = value[2 * j];
      sp_val[j][1] = value[2 * j + 1];
      norm1[j] = norms[j];
    }
    max_nnz = nnz;
  };
  if (block.row_index != nullptr) {
    use_rows(block.row_index, block.row_value, block.row_norm1,
             block.row_max_nnz);  // a block's (finite) rows
  } else if (keep && m > 0 && rs_cache.rows == m && rs_cache.cols == n &&
             std::memcmp(A, rs_cache.a.data(), a_bytes) == 0) {
    use_rows(rs_cache.index.data(), rs_cache.value.data(), rs_cache.norm1.data(), rs_cache.max_nnz);
  } else {
    for (int j = 0; j < m; ++j) {
      max_nnz = std::max(max_nnz, analyse_row(A, j, m, n, sp_idx[j], sp_val[j], norm1[j]));
      non_finite |= !std::isfinite(norm1[j]);  // an infinite or NaN entry of A
    }
    if (keep) rs_cache.rows = -1;
    if (keep && m > 0 && !non_finite) {
      std::memcpy(rs_cache.a.data(), A, a_bytes);
      for (int j = 0; j < m; ++j) {
        rs_cache.index[2 * j] = sp_idx[j][0];
        rs_cache.index[2 * j + 1] = sp_idx[j][1];
        rs_cache.value[2 * j] = sp_val[j][0];
        rs_cache.value[2 * j + 1] = sp_val[j][1];
        rs_cache.norm1[j] = norm1[j];
      }
      rs_cache.max_nnz = max_nnz;
      rs_cache.rows = m;
      rs_cache.cols = n;
    }
  }
  // A zero row (||a_j||_1 = 0 for a finite row) constrains nothing but itself: lA <= 0 <= uA.
  for (int j = 0; j < m; ++j) {
    if (norm1[j] == 0.0) {
      if (lo[n + j] > 0.0 || hi[n + j] < 0.0) contradictory = true;
      pos[n + j] = -2;
      pen[n + j] = -kInf;
    }
  }
  sparse_rows = max_nnz <= 2;

  const bool refactor = block.refactor;
  block.factor_ok = !refactor;  // this H is not factorised yet: Hessian::unchanged must not reuse
  if (nan_bound || non_finite) {
    for (int i = 0; i < n; ++i) x[i] = 0.0;
    return finish(Status::invalid_problem, 0);
  }

  // --- 2. Factorisation of H (reused when unchanged).
  if (refactor) {
    if (!factorize<N>(problem.h, n, block.j0, block.linv, block.bound_norm2)) {
      // A NaN or infinite entry of the lower triangle always ends here (it reaches the pivot of
      // its row), so H is only checked for one on this path.
      const double* h = problem.h;
      bool finite_h = true;
      for (int k = 0; k < n; ++k)
        for (int i = k; i < n; ++i) finite_h &= std::isfinite(h[i + k * n]);
      for (int i = 0; i < n; ++i) x[i] = 0.0;
      return finish(finite_h ? Status::not_positive_definite : Status::invalid_problem, 0);
    }
    block.factor_ok = true;
  }

  // Oriented normal n of constraint c (side +1: n = a, b = lower; side -1: n = -a, b = -upper),
  // as the bound index, the (at most two) (index, value) pairs of a sparse row, or the dense
  // vector np. Every product with it below gives the dense product's value (a zero term adds
  // exactly 0, and two terms are summed in the same order as the dense loops).
  struct Normal {
    int kind;  // 0: bound e_i0 scaled by p0, 1: sparse row (i0, p0), (i1, p1), 2: dense (np)
    int i0;
    int i1;
    double p0;
    double p1;
  };
  const auto make_normal = [&](int c, int side) noexcept {
    const double s = static_cast<double>(side);
    if (c < n) return Normal{0, c, c, s, 0.0};
    const int row = c - n;
    if (sparse_rows) return Normal{1, sp_idx[row][0], sp_idx[row][1], s * sp_val[row][0], s * sp_val[row][1]};
    for (int k = 0; k < n; ++k) np[k] = s * A[row + k * m];
    return Normal{2, 0, 0, 0.0, 0.0};
  };
  // n'x.
  const auto normal_dot = [&](const Normal& nr, const double* v) noexcept {
    if (nr.kind == 0) return nr.p0 * v[nr.i0];
    if (nr.kind == 1) return nr.p0 * v[nr.i0] + nr.p1 * v[nr.i1];
    return dot<N>(np, v, n);
  };
  // out = L^-1 n = J0' n, from the columns of L^-1 (the dense case sums them in index order
  // from zero).
  const auto to_w_space = [&](const Normal& nr, double* out) noexcept {
    if (nr.kind == 0) {
      scale_copy<N>(nr.p0, Xl + nr.i0 * n, out, n);
      return;
    }
    if (nr.kind == 1) {
      const double* c0 = Xl + nr.i0 * n;
      const double* c1 = Xl + nr.i1 * n;
      combine<N>(c0, nr.p0, c1, nr.p1, out, n);
      return;
    }
    for (int i = 0; i < n; ++i) out[i] = 0.0;
    for (int k = 0; k < n; ++k) axpy<N>(np[k], Xl + k * n, out, n);
  };
  // out = L^-T v = J0 v (x-space image of a w-space vector): the columns of J0 in decreasing
  // order, column k over its non-zero rows 0..k only (compile-time lengths for fixed n).
  const auto to_x_space = [&](const double* v, double* out) noexcept {
    if constexpr (N > 0) {
      upper_times<N>(J0, v, out);
    } else {
      scale_copy<0>(v[n - 1], J0 + (n - 1) * n, out, n);
      for (int k = n - 2; k >= 0; --k) axpy<0>(v[k], J0 + k * n, out, k + 1);
    }
  };
  // Direction of a candidate constraint with w-space normal mw = L^-1 n, ||mw||^2 = nh (GI §3 in
  // the partial-J form, one classical Gram-Schmidt step):
  //   d1 = Q1' m = J1' n,   zw = m - Q1 d1  (L^-T zw = J2 J2' n),   returns ||zw||^2 = ||J2' n||^2.
  // d1 is read from J1's rows (it does not wait for m), zw needs m.
  // Classical Gram-Schmidt loses orthogonality in proportion to ||m|| / ||zw||, so zw is projected
  // once more, and the coefficients added to d1, when ||zw|| < ||m|| / kappa, kappa^2 = 10 (the
  // kappa criterion; kappa = sqrt 2 in Daniel, Gragg, Kaufman, Stewart, Math. Comp. 30 (1976)
  // 772-795, kappa = 10 in Rutishauser; two passes suffice: Giraud, Langou, Rozloznik, Comput.
  // Math. Appl. 50 (2005) 1069-1075). On rand_Np3 (cold) kappa^2 = 2 / 10 / 100 re-project 54 / 24
  // / 1.3 % of the additions, with worst KKT residuals 1.9e-15 / 9.4e-15 / 6.1e-14; 10 is about 8 %
  // faster than 2 there. With no second pass the residuals reach ~1e-12. `dependent` is GI's
  // "z = 0" case: ||J2' n|| <= dependency_tolerance * ||J' n||.
  constexpr double kReorthogonalise = 0.1;
  const auto direction = [&](const Normal& nr, int q, double nh, bool& dependent) noexcept {
    // d1 = Q1' m = Q1' L^-1 n = J1' n: for a bound a (signed) entry of each column of J1, for a
    // sparse row two; the dense path sums J1's column against n (the same value for a sparse row:
    // the other terms are zeros).
    if (nr.kind == 0) {
      for (int j = 0; j < q; ++j) d[j] = nr.p0 * J1[nr.i0 + j * n];
    } else if (nr.kind == 1) {
      for (int j = 0; j < q; ++j) d[j] = nr.p0 * J1[nr.i0 + j * n] + nr.p1 * J1[nr.i1 + j * n];
    } else {
      for (int j = 0; j < q; ++j) d[j] = dot<N>(J1 + j * n, np, n);
    }
    copy<N>(mw, zw, n);
    for (int j = 0; j < q; ++j) axpy<N>(-d[j], Q + j * n, zw, n);
    if (q >= n) {
      dependent = true;
      return 0.0;
    }
    double d2 = dot<N>(zw, zw, n);
    if (q > 0 && d2 <= kReorthogonalise * nh) {
      for (int j = 0; j < q; ++j) {
        const double c = dot<N>(Q + j * n, zw, n);
        d[j] += c;
        axpy<N>(-c, Q + j * n, zw, n);
      }
      d2 = dot<N>(zw, zw, n);
    }
    const double tol = st.dependency_tolerance;
    dependent = !(d2 > tol * tol * nh);
    return d2;
  };
  // Products of J1's rows kept for the choice of the next constraint (see the scan):
  // j1_row2[i] = ||J1(i, :)||^2 = ||J1' e_i||^2 and, for sparse rows, j1_rowdot2[j] = J1(i0, :) J1(i1, :)'
  // at row j's two non-zero columns. An addition adds its column's terms; a deletion rotates
  // J1's columns, so they are recomputed from the q remaining columns.
  const auto add_j1_column = [&](int col) noexcept {
    const double* jc = J1 + col * n;
    add_squares<N>(jc, j1_row2, n);
    if (sparse_rows) {
      for (int j = 0; j < m; ++j) {
        const double t = jc[sp_idx[j][0]] * sp_val[j][0] + jc[sp_idx[j][1]] * sp_val[j][1];
        j1_rowdot2[j] += t * t;
      }
    } else {
      for (int j = 0; j < m; ++j) {
        for (int k = 0; k < n; ++k) arow[k] = A[j + k * m];
        const double t = dot<N>(jc, arow, n);
        j1_rowdot2[j] += t * t;
      }
    }
  };
  const auto recompute_j1_products = [&](int q_now) noexcept {
    for (int i = 0; i < n; ++i) j1_row2[i] = 0.0;
    for (int j = 0; j < m; ++j) j1_rowdot2[j] = 0.0;
    for (int col = 0; col < q_now; ++col) add_j1_column(col);
  };
  // Append the constraint whose d1 is in d and w-space direction in zw, ||zw||^2 = d2:
  // Q1(:, q) = zw / sqrt(d2), R(:, q) = [d1; sqrt(d2)].
  const auto add = [&](int& q, int c, int side, double b, double multiplier, double d2)
                       AFMPC_NOEXCEPT_INLINE {
                         const double hd = std::sqrt(d2);
                         const double ihd = 1.0 / hd;
                         scale_copy<N>(ihd, zw, Q + q * n, n);
                         scale_copy<N>(ihd, z, J1 + q * n, n);  // z = L^-T zw
                         add_j1_column(q);
                         double* rc = R + q * n;
                         for (int i = 0; i < q; ++i) rc[i] = d[i];
                         rc[q] = hd;
                         rinv[q] = ihd;
                         act[q] = c;
                         sd[q] = static_cast<std::int8_t>(side);
                         bA[q] = b;
                         u[q] = multiplier;
                         pos[c] = q;
                         pen[c] = -kInf;
                         ++q;
                       };
  // Remove active position k: shift R's columns left, restore triangularity with rotations of
  // rows (k, k+1), ... applied to Q1's columns (GI §4.2); column q-1 of Q1 is then discarded.
  const auto drop = [&](int& q, int k) AFMPC_NOEXCEPT_INLINE {
    pos[act[k]] = -1;
    pen[act[k]] = 0.0;
    for (int c = k; c + 1 < q; ++c) {
      double* dst = R + c * n;
      const double* src = R + (c + 1) * n;
      for (int i = 0; i <= c + 1; ++i) dst[i] = src[i];
      act[c] = act[c + 1];
      sd[c] = sd[c + 1];
      bA[c] = bA[c + 1];
      u[c] = u[c + 1];
      pos[act[c]] = c;
    }
    --q;
    for (int c = k; c < q; ++c) {
      const double a = R[c + c * n];
      const double bb = R[c + 1 + c * n];
      if (bb == 0.0) continue;
      const double hh = std::sqrt(a * a + bb * bb);
      const double ih = 1.0 / hh;
      const double cs = a * ih;
      const double sn = bb * ih;
      R[c + c * n] = hh;
      R[c + 1 + c * n] = 0.0;
      for (int col = c + 1; col < q; ++col) {
        double* rc = R + col * n;
        const double ra = rc[c];
        const double rb = rc[c + 1];
        rc[c] = cs * ra + sn * rb;
        rc[c + 1] = cs * rb - sn * ra;
      }
      rotate<N>(cs, sn, Q + c * n, Q + (c + 1) * n, n);
      rotate<N>(cs, sn, J1 + c * n, J1 + (c + 1) * n, n);
    }
    for (int c = k; c < q; ++c) rinv[c] = 1.0 / R[c + c * n];
    recompute_j1_products(q);
  };
  // out = R^-1 in (first q entries), back substitution by columns.
  const auto back_solve = [&](int q, const double* in, double* out) noexcept {
    for (int i = 0; i < q; ++i) out[i] = in[i];
    for (int k = q - 1; k >= 0; --k) {
      const double* rc = R + k * n;
      const double v = out[k] * rinv[k];
      out[k] = v;
      for (int i = 0; i < k; ++i) out[i] -= rc[i] * v;
    }
  };
  const auto is_equality = [&](int c) noexcept { return lo[c] == hi[c]; };

  // --- 3. Start: forced prefix (warm set, then equalities), dual-feasibility repair, x.
  int q = 0;
  const auto force = [&](int c, int side) noexcept {
    if (pos[c] != -1 || q >= n) return false;
    const double b = side > 0 ? lo[c] : -hi[c];
    if (!std::isfinite(b)) return false;
    const Normal nr = make_normal(c, side);
    to_w_space(nr, mw);
    bool dependent = false;
    const double d2 = direction(nr, q, dot<N>(mw, mw, n), dependent);
    if (dependent) return false;  // dependent on the prefix so far
    to_x_space(zw, z);
    add(q, c, side, b, 0.0, d2);
    return true;
  };
  for (int i = 0; i < block.warm_size; ++i) {
    if (force(block.warm_constraint[i], block.warm_side[i])) ++warm_kept;
  }
  if (!contradictory && any_equality) {
    for (int c = 0; c < nc; ++c) {
      if (pos[c] == -1 && is_equality(c) && std::isfinite(lo[c])) force(c, +1);
    }
  }
  // Unconstrained minimiser x0 = -L^-T (L^-1 f); L^-1 f kept in zw for the prefix below.
  // L^-1 f = J0' f over each column's non-zero rows 0..j (compile-time lengths for fixed n).
  if constexpr (N > 0) {
    [&]<int... Js>(std::integer_sequence<int, Js...>) { ((zw[Js] = dot<Js + 1>(J0 + Js * N, f, 0)), ...); }
    (std::make_integer_sequence<int, N>{});
  } else {
    for (int j = 0; j < n; ++j) zw[j] = dot<0>(J0 + j * n, f, j + 1);
  }
  to_x_space(zw, x);
  for (int i = 0; i < n; ++i) x[i] = -x[i];
  if (q > 0) {
    // Prefix multipliers u = R^-1 (R^-T b + J1' f) (GI's equality-constrained pair, J1' f =
    // Q1' L^-1 f); the most negative inequality multiplier is dropped until none is negative;
    // then x = J1 R^-T b - J2 J2' f = x0 + L^-T Q1 (R^-T b + J1' f).
    for (;;) {
      for (int j = 0; j < q; ++j) g[j] = dot<N>(Q + j * n, zw, n);
      // w = R^-T b (forward substitution), stored in rs; z = w + J1' f.
      for (int i = 0; i < q; ++i) {
        const double* rc = R + i * n;
        double s = bA[i];
        for (int k = 0; k < i; ++k) s -= rc[k] * rs[k];
        rs[i] = s * rinv[i];
      }
      for (int i = 0; i < q; ++i) z[i] = rs[i] + g[i];
      back_solve(q, z, u);
      int worst = -1;
      double most_negative = 0.0;
      for (int i = 0; i < q; ++i) {
        if (!is_equality(act[i]) && u[i] < most_negative) {
          most_negative = u[i];
          worst = i;
        }
      }
      if (worst < 0) break;
      drop(q, worst);
      if (warm_kept > 0) --warm_kept;
      if (q == 0) break;
    }
    if (q > 0) {
      // mw = Q1 (R^-T b + J1' f), then x += L^-T mw.
      for (int i = 0; i < n; ++i) mw[i] = 0.0;
      for (int i = 0; i < q; ++i) axpy<N>(z[i], Q + i * n, mw, n);
      for (int j = 0; j < n; ++j) axpy<N>(mw[j], J0 + j * n, x, n);
    }
  }

  if (contradictory) return finish(Status::primal_infeasible, q);

  // --- 4. Goldfarb-Idnani dual iterations.
  for (;;) {
    // GI step 1, the choice of the violated constraint to add. Any violated constraint keeps the
    // method convergent; this one takes the constraint with the largest dual-objective gain of a
    // full step, s^2 / (2 ||J2' n||^2) (s the violation; GI §3: the gain of step t2 = s / ||J2' n||^2
    // is t2 s / 2). Against the most violated one it cuts the iterations on the shared instances
    // from 13.9 / 6.5 / 6.2 to 6.5 / 4.5 / 4.2 (rand_Np3 / 10 / 20; the final active sets have
    // 6.2 / 4.3 / 4.0 constraints), because it rarely adds a constraint that is dropped later.
    // ||J2' n||^2 = ||L^-1 n||^2 - ||J1' n||^2 is formed from the cached ||L^-1 n||^2 and a row of
    // J1 = L^-T Q1 (two rows for a sparse row): no product with Q1 per candidate. The cancellation
    // in that difference only affects the choice, never a step; it is floored at
    // dependency_tolerance^2 ||L^-1 n||^2 (a dependent constraint has the largest gain).
    // Candidates: the free constraints with a positive violation (filtered branch-free through
    // `score`, where an active, satisfied or NaN one cannot pass) that also exceed
    // activation_tolerance * (1 + |bound| + ||a||_1 ||x||_inf) (a = e_i for a bound). Ties go to the
    // first index, bounds before rows.
    compute_ax();
    ax_current = true;
    const double xinf = max_abs<N>(x, n);
    const double tol = st.activation_tolerance;
    const double dep2 = st.dependency_tolerance * st.dependency_tolerance;
    // Violations, branch-free and packed (+ pen: an active constraint gets -inf, a NaN value NaN),
    // and the masks of the free constraints with a positive one, bounds and rows apart, in blocks of
    // 64 (one block each for the default size).
    constexpr int kBlock = 64;
    static_assert(kMaxVariables <= kBlock, "the bounds' candidates fit one mask");
    const std::uint64_t bound_mask = violations<N>(lo, hi, x, pen, n, score);
    std::uint64_t row_mask[(kMaxConstraints + kBlock - 1) / kBlock] = {};
    bool any_row = false;
    if constexpr (M > 0 && M <= kBlock) {
      row_mask[0] = violations<M>(lo + n, hi + n, ax, pen + n, m, score + n);
      any_row = row_mask[0] != 0;
    } else {
      for (int b = 0; b * kBlock < m; ++b) {
        const int first = b * kBlock;
        row_mask[b] = violations<0>(lo + n + first, hi + n + first, ax + first, pen + n + first,
                                    std::min(kBlock, m - first), score + n + first);
        any_row |= row_mask[b] != 0;
      }
    }
    if (any_row && !row_norms_ready) {
      // ||L^-1 a_j||^2 of every row, once per solve, on the first scan with a violated row (a
      // warm solve with nothing to add forms none).
      for (int j = 0; j < m; ++j) {
        if (sparse_rows) {
          // ||L^-1 a_j||^2 from the row's two columns of L^-1: the value of the dense path's
          // dot(mw, mw) (see combined_norm2), without forming mw.
          row_norm2[j] =
              combined_norm2<N>(Xl + sp_idx[j][0] * n, sp_val[j][0], Xl + sp_idx[j][1] * n, sp_val[j][1], n);
        } else {
          to_w_space(make_normal(n + j, 1), mw);
          row_norm2[j] = dot<N>(mw, mw, n);
        }
      }
      row_norms_ready = true;
    }
    // Gain of a candidate with violation `viol` of its `lower` (or upper) side, tolerance weight
    // ||a||_1, ||L^-1 n||^2 and ||J1' n||^2; 0 when the violation is within the tolerance.
    const auto gain_of = [&](int c, double viol, bool lower, double weight, double norm2_w,
                             double d1sq) noexcept {
      const double threshold = tol * (1.0 + weight * xinf + std::abs(select(lower, lo[c], hi[c])));
      const double d2 = norm2_w - d1sq;
      const double floor = dep2 * norm2_w;
      const double gain = viol * viol / (d2 > floor ? d2 : floor);
      return viol > threshold ? gain : 0.0;
    };
    // First maximum, kept with selects instead of a data-dependent branch.
    int p = -1;
    bool p_lower = false;
    double best_gain = 0.0;
    const auto consider = [&](int c, double gain, bool lower) noexcept {
      const bool better = gain > best_gain;
      best_gain = better ? gain : best_gain;
      p = better ? c : p;
      p_lower = better ? lower : p_lower;
    };
    for (std::uint64_t bits = bound_mask; bits != 0; bits &= bits - 1) {
      const int i = std::countr_zero(bits);
      const bool lower = lo[i] - x[i] > x[i] - hi[i];
      consider(i, gain_of(i, score[i], lower, 1.0, bound_norm2[i], j1_row2[i]), lower);
    }
    for (int b = 0; b * kBlock < m; ++b) {
      for (std::uint64_t bits = row_mask[b]; bits != 0; bits &= bits - 1) {
        const int j = b * kBlock + std::countr_zero(bits);
        const int c = n + j;
        const bool lower = lo[c] - ax[j] > ax[j] - hi[c];
        consider(c, gain_of(c, score[c], lower, norm1[j], row_norm2[j], j1_rowdot2[j]), lower);
      }
    }
    const int pside = p_lower ? 1 : -1;
    if (p < 0) return finish(Status::optimal, q);
    if (it >= max_it) return finish(Status::iteration_limit, q);

    const double bp = pside > 0 ? lo[p] : -hi[p];
    double up = 0.0;
    const Normal nr = make_normal(p, pside);
    to_w_space(nr, mw);
    // ||J' n||^2 = ||L^-1 n||^2, as cached for the scan (bounds: by the factorisation; rows: by
    // the scan on this solve's first violated row).
    const double nh = p < n ? bound_norm2[p] : row_norm2[p - n];
    for (;;) {
      const double nx = normal_dot(nr, x);
      bool dependent = false;
      const double d2 = direction(nr, q, nh, dependent);
      back_solve(q, d, rs);
      // Dual step length: first inequality multiplier to reach zero.
      double t1 = kInf;
      int k = -1;
      for (int i = 0; i < q; ++i) {
        if (rs[i] > 0.0 && !is_equality(act[i])) {
          const double ratio = u[i] / rs[i];
          if (ratio < t1) {
            t1 = ratio;
            k = i;
          }
        }
      }
      double t2 = kInf;
      if (!dependent) t2 = std::max(0.0, (bp - nx) / d2);
      const double t = std::min(t1, t2);
      if (!(t < kInf)) {
        // No primal step and no dual step: the constraints are contradictory (GI step 2(c)(i)).
        return finish(Status::primal_infeasible, q);
      }
      ++it;
      if (!dependent) {
        to_x_space(zw, z);  // z = J2 J2' n = L^-T (m - Q1 d1)
        axpy<N>(t, z, x, n);
        ax_current = false;
      }
      for (int i = 0; i < q; ++i) u[i] -= t * rs[i];
      up += t;
      if (t2 <= t1) {
        add(q, p, pside, bp, up, d2);
        break;
      }
      if (k >= 0) u[k] = 0.0;
      drop(q, k);
      if (it >= max_it) {
        // Report p's partial multiplier with the last iterate.
        const double lambda = -static_cast<double>(pside) * up;
        finish(Status::iteration_limit, q);
        if (p < n) {
          res.multipliers_variable[gvar[p]] = lambda;
        } else {
          res.multipliers_constraint[grow[p - n]] = lambda;
        }
        return Status::iteration_limit;
      }
    }
  }
}

namespace {

// The sizes with a compile-time kernel (run_kernel): the default MPC (Nc = 3: n = 9, 9 rate rows
// or any m) and one axis of the hover-model MPC (a block of the split default QP: n = m = 3).
bool fixed_size_kernel(int n, int m) noexcept { return n == 9 || (n == 3 && m == 3); }

}  // namespace

Status Solver::run_kernel(Block& block) noexcept {
  if (block.qp.n == 9) return block.qp.m == 9 ? solve_kernel<9, 9>(block) : solve_kernel<9, 0>(block);
  if (block.qp.n == 3 && block.qp.m == 3) return solve_kernel<3, 3>(block);
  return solve_kernel<0, 0>(block);
}

bool Solver::split_pays(int n, int m, int blocks) const noexcept {
  // At these sizes a compile-time kernel is worth more than the split: the whole n = 9 QP is not
  // split into a block without one (the fuzzy model's H at rest, for example, splits into roll and
  // pitch, n = 6, and yaw; split it took 0.55 us against 0.41 us whole, 0 iterations).
  if (!fixed_size_kernel(n, m)) return true;
  for (int b = 0; b < blocks; ++b) {
    const Extent e = extent(b);
    if (!fixed_size_kernel(e.n, e.m)) return false;
  }
  return true;
}

Status Solver::end_solve(Status status, int n, int m) noexcept {
  // An iterate that overflowed (finite data, e.g. f = 1e201 against H = 1e-112: the unconstrained
  // minimiser the dual method starts from is infinite, and no bound can be added from there) is
  // no answer: invalid_problem with an empty result, never `optimal` with an infinite x.
  // x_i - x_i is 0 for a finite entry and NaN otherwise (a packed sum without -ffast-math).
  if (status == Status::optimal || status == Status::iteration_limit) {
    const double* x = result_.x.data();
    double probe = 0.0;
    for (int i = 0; i < n; ++i) probe += x[i] - x[i];
    if (probe != 0.0) {
      clear_result<0, 0>(n, m);
      result_.primal_feasible = false;
      status = Status::invalid_problem;
    }
  }
  result_.status = status;
  const bool keep = status == Status::optimal || status == Status::iteration_limit;
  prev_q_ = keep ? prev_fill_ : -1;
  prev_n_ = n;
  prev_m_ = m;
  return status;
}

int Solver::iteration_cap(int n, int m) const noexcept {
  return settings_.max_iterations > 0 ? settings_.max_iterations : 5 * (n + m) + 10;
}

Status Solver::solve_whole(const Problem& problem, Hessian hessian) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  Block block;
  block.clear_result = true;
  block.qp = View{n,
                  m,
                  problem.hessian.data(),
                  problem.gradient.data(),
                  problem.constraint_matrix.data(),
                  problem.variable_lower.data(),
                  problem.variable_upper.data(),
                  problem.constraint_lower.data(),
                  problem.constraint_upper.data()};
  block.variable = identity_.data();
  block.row = identity_.data();
  block.total_n = n;
  block.j0 = j0_.data();
  block.linv = linv_.data();
  block.bound_norm2 = bound_norm2_.data();
  block.refactor = hessian == Hessian::changed || factor_n_ != n;
  if (!block.refactor && factor_blocks_ > 1) assemble_factors(n);  // the blocks' factors, kept
  block.warm_constraint = warm_constraint_.data();
  block.warm_side = warm_side_.data();
  block.warm_size = warm_size_;
  block.max_iterations = iteration_cap(n, m);
  block.keep_row_structure = true;
  const Status status = run_kernel(block);
  if (block.refactor) {
    factor_n_ = block.factor_ok ? n : -1;
    factor_blocks_ = 1;
  }
  return end_solve(status, n, m);
}

void Solver::assemble_factors(int n) noexcept {
  // H is block diagonal up to the order of its variables, and Cholesky fills in only within a
  // connected component (eliminating a variable couples its neighbours, which are in its
  // component). So L, and L^-1, are the blocks' factors in place, zeros elsewhere: a block's
  // variables keep their relative order, and the other components' zeros add nothing to its
  // entries.
  std::fill_n(j0_.begin(), static_cast<std::ptrdiff_t>(n) * n, 0.0);
  std::fill_n(linv_.begin(), static_cast<std::ptrdiff_t>(n) * n, 0.0);
  std::size_t factor_offset = 0;
  for (int b = 0; b < factor_blocks_; ++b) {
    const auto [nb, mb, vars, rows] = extent(b);
    const double* bj0 = block_j0_.data() + factor_offset;
    const double* blinv = block_linv_.data() + factor_offset;
    const double* bnorm2 = block_bound_norm2_.data() + var_start_[static_cast<std::size_t>(b)];
    for (int k = 0; k < nb; ++k) {
      const std::ptrdiff_t column = static_cast<std::ptrdiff_t>(vars[k]) * n;
      for (int i = 0; i < nb; ++i) {
        j0_[static_cast<std::size_t>(column + vars[i])] = bj0[i + k * nb];
        linv_[static_cast<std::size_t>(column + vars[i])] = blinv[i + k * nb];
      }
      bound_norm2_[static_cast<std::size_t>(vars[k])] = bnorm2[k];
    }
    factor_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(nb);
  }
  factor_blocks_ = 1;
}

namespace {

// Connected components of a graph on n <= 64 nodes given as neighbour masks (g[i] has bit k when
// i and k are coupled): component of each node, numbered in the order of their lowest node.
// g[i]: bit i, and bit k for every H_ik != 0 of the lower triangle (i > k, bit i of below[k]) or of
// its mirror image (i < k): the neighbour masks of H's coupling graph.
void symmetric_pattern(const std::uint64_t* below, int n, std::uint64_t* g) noexcept {
  for (int i = 0; i < n; ++i) g[i] = std::uint64_t{1} << i;
  for (int k = 0; k < n; ++k) {
    g[k] |= below[k];
    for (std::uint64_t bits = below[k]; bits != 0; bits &= bits - 1)
      g[std::countr_zero(bits)] |= std::uint64_t{1} << k;
  }
}

int label_components(const std::uint64_t* g, int n, int* component) noexcept {
  std::uint64_t remaining = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  int count = 0;
  while (remaining != 0) {
    std::uint64_t comp = remaining & (~remaining + 1);  // lowest remaining node
    std::uint64_t frontier = comp;
    while (frontier != 0) {
      const int i = std::countr_zero(frontier);
      frontier &= frontier - 1;
      const std::uint64_t fresh = g[i] & ~comp;
      comp |= fresh;
      frontier |= fresh;
    }
    for (std::uint64_t bits = comp; bits != 0; bits &= bits - 1) component[std::countr_zero(bits)] = count;
    remaining &= ~comp;
    ++count;
  }
  return count;
}

}  // namespace

int Solver::find_blocks(const Problem& problem) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  bool h_same = false;  // the coupling pattern of H is the one the layout was built from
  {
    // The lower triangle's pattern (the only part of H that is read). A full first column (the
    // fuzzy model's H) already connects every variable.
    const double* h = problem.hessian.data();
    const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
    const std::uint64_t first_column = nonzero_mask(h, n) | 1;  // a NaN couples
    if (first_column == all) {
      h_connected_ = true;
      h_pattern_n_ = -1;
      return 1;
    }
    // The non-zeros below the diagonal, column by column, compared with the kept ones.
    std::uint64_t below[kMaxVariables];
    below[0] = first_column & (all << 1);
    for (int k = 1; k < n; ++k) below[k] = nonzero_mask(h + k * n, n) & (all << (k + 1));
    h_same = h_pattern_n_ == n && std::equal(below, below + n, h_below_.begin());
    if (!h_same) {
      std::copy(below, below + n, h_below_.begin());
      h_pattern_n_ = n;
      std::uint64_t hc[kMaxVariables];
      symmetric_pattern(below, n, hc);
      h_connected_ = label_components(hc, n, block_of_.data()) == 1;
    }
  }
  if (h_connected_) return 1;
  // Rows: the non-zero pattern of each, kept while A is bitwise the same.
  const double* A = problem.constraint_matrix.data();
  const auto a_bytes = static_cast<std::size_t>(m) * static_cast<std::size_t>(n) * sizeof(double);
  const bool a_same =
      m == 0 || (mask_rows_ == m && mask_cols_ == n && std::memcmp(A, mask_a_.data(), a_bytes) == 0);
  if (!a_same) {
    bool finite = true;
    for (int j = 0; j < m; ++j) {
      std::uint64_t mask = 0;
      for (int k = 0; k < n; ++k) {
        const double a = A[j + k * m];
        mask |= static_cast<std::uint64_t>(a != 0.0 ? 1 : 0) << k;
        finite &= std::isfinite(a);
      }
      row_mask_[static_cast<std::size_t>(j)] = mask;
    }
    std::memcpy(mask_a_.data(), A, a_bytes);
    mask_rows_ = m;
    mask_cols_ = n;
    a_finite_ = finite;
  }
  if (m > 0 && !a_finite_) return 1;  // a bad entry: the whole problem's solve reports it
  if (h_same && a_same && layout_n_ == n && layout_m_ == m) return layout_blocks_;

  // A new layout. Components of H's pattern merged by the rows.
  layout_n_ = -1;
  std::uint64_t g[kMaxVariables];
  symmetric_pattern(h_below_.data(), n, g);
  for (int j = 0; j < m; ++j) {
    const std::uint64_t r = row_mask_[static_cast<std::size_t>(j)];
    if (std::popcount(r) < 2) continue;
    for (std::uint64_t bits = r; bits != 0; bits &= bits - 1) g[std::countr_zero(bits)] |= r;
  }
  int* block_of = block_of_.data();
  const int blocks = label_components(g, n, block_of);
  if (blocks == 1) {
    layout_blocks_ = 1;
  } else {
    for (int j = 0; j < m; ++j) {
      const std::uint64_t r = row_mask_[static_cast<std::size_t>(j)];
      row_block_[static_cast<std::size_t>(j)] =
          r != 0 ? block_of[std::countr_zero(r)] : 0;  // a zero row: block 0
    }
    build_layout(A, n, m, blocks);
  }
  layout_n_ = n;
  layout_m_ = m;
  return layout_blocks_;
}

Solver::Extent Solver::extent(int block) const noexcept {
  const auto b = static_cast<std::size_t>(block);
  return Extent{var_start_[b + 1] - var_start_[b], row_start_[b + 1] - row_start_[b],
                block_variables_.data() + var_start_[b], block_rows_.data() + row_start_[b]};
}

void Solver::build_layout(const double* A, int n, int m, int blocks) noexcept {
  layout_blocks_ = blocks;
  // Variables and rows grouped by block (increasing within each), and their local indices.
  std::fill_n(var_start_.begin(), blocks + 1, 0);
  std::fill_n(row_start_.begin(), blocks + 1, 0);
  for (int i = 0; i < n; ++i)
    ++var_start_[static_cast<std::size_t>(block_of_[static_cast<std::size_t>(i)]) + 1];
  for (int j = 0; j < m; ++j)
    ++row_start_[static_cast<std::size_t>(row_block_[static_cast<std::size_t>(j)]) + 1];
  for (std::size_t b = 0; b < static_cast<std::size_t>(blocks); ++b) {
    var_start_[b + 1] += var_start_[b];
    row_start_[b + 1] += row_start_[b];
  }
  std::array<int, kMaxVariables> var_fill{};
  std::array<int, kMaxVariables> row_fill{};
  std::copy_n(var_start_.begin(), blocks, var_fill.begin());
  std::copy_n(row_start_.begin(), blocks, row_fill.begin());
  for (int i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(block_of_[static_cast<std::size_t>(i)]);
    local_index_[static_cast<std::size_t>(i)] = var_fill[b] - var_start_[b];
    block_variables_[static_cast<std::size_t>(var_fill[b]++)] = i;
  }
  for (int j = 0; j < m; ++j) {
    const auto b = static_cast<std::size_t>(row_block_[static_cast<std::size_t>(j)]);
    local_index_[static_cast<std::size_t>(max_n_) + static_cast<std::size_t>(j)] =
        row_fill[b] - row_start_[b];
    block_rows_[static_cast<std::size_t>(row_fill[b]++)] = j;
  }
  // Each block's rows (column-major, mb x nb) and their analysis, as the kernel's: ||a_j||_1 and
  // the first two non-zeros as (local index, value) pairs, padded with (0, 0.0).
  std::size_t a_offset = 0;
  for (int b = 0; b < blocks; ++b) {
    const auto bs = static_cast<std::size_t>(b);
    const auto [nb, mb, vars, rows] = extent(b);
    double* ab = split_a_.data() + a_offset;
    for (int kk = 0; kk < nb; ++kk) {
      const double* ak = A + static_cast<std::ptrdiff_t>(vars[kk]) * m;
      for (int jj = 0; jj < mb; ++jj) ab[jj + kk * mb] = ak[rows[jj]];
    }
    int max_nnz = 0;
    for (int jj = 0; jj < mb; ++jj) {
      const auto r = static_cast<std::size_t>(row_start_[bs]) + static_cast<std::size_t>(jj);
      max_nnz = std::max(max_nnz, analyse_row(ab, jj, mb, nb, split_index_.data() + 2 * r,
                                              split_value_.data() + 2 * r, split_norm1_[r]));
    }
    block_max_nnz_[bs] = max_nnz;
    a_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(mb);
  }
}

Status Solver::solve_split(const Problem& problem, int blocks) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  clear_result<0, 0>(n, m);
  Result& res = result_;
  res.blocks = blocks;
  const double* h = problem.hessian.data();
  const double* f = problem.gradient.data();
  const int cap = iteration_cap(n, m);
  Status status = Status::optimal;
  bool factors_ok = true;
  std::size_t factor_offset = 0;
  std::size_t a_offset = 0;
  for (int b = 0; b < blocks; ++b) {
    const auto bs = static_cast<std::size_t>(b);
    const auto [nb, mb, vars, rows] = extent(b);
    // This block's part of the problem.
    for (int k = 0; k < nb; ++k) {
      const double* hk = h + static_cast<std::ptrdiff_t>(vars[k]) * n;
      double* hb = block_h_.data() + static_cast<std::ptrdiff_t>(k) * nb;
      for (int i = 0; i < nb; ++i) hb[i] = hk[vars[i]];
    }
    for (int k = 0; k < nb; ++k) {
      block_f_[static_cast<std::size_t>(k)] = f[vars[k]];
      block_lb_[static_cast<std::size_t>(k)] = problem.variable_lower[vars[k]];
      block_ub_[static_cast<std::size_t>(k)] = problem.variable_upper[vars[k]];
    }
    for (int j = 0; j < mb; ++j) {
      block_la_[static_cast<std::size_t>(j)] = problem.constraint_lower[rows[j]];
      block_ua_[static_cast<std::size_t>(j)] = problem.constraint_upper[rows[j]];
    }
    // The previous active set's constraints of this block, in order, in local indices.
    int warm = 0;
    for (int i = 0; i < warm_size_; ++i) {
      const int c = warm_constraint_[static_cast<std::size_t>(i)];
      const bool mine = c < n ? block_of_[static_cast<std::size_t>(c)] == b
                              : row_block_[static_cast<std::size_t>(c - n)] == b;
      if (!mine) continue;
      block_warm_constraint_[static_cast<std::size_t>(warm)] =
          c < n ? local_index_[static_cast<std::size_t>(c)]
                : nb + local_index_[static_cast<std::size_t>(max_n_ + c - n)];
      block_warm_side_[static_cast<std::size_t>(warm)] = warm_side_[static_cast<std::size_t>(i)];
      ++warm;
    }
    Block block;
    block.qp = View{nb,
                    mb,
                    block_h_.data(),
                    block_f_.data(),
                    split_a_.data() + a_offset,
                    block_lb_.data(),
                    block_ub_.data(),
                    block_la_.data(),
                    block_ua_.data()};
    block.variable = vars;
    block.row = rows;
    block.total_n = n;
    block.j0 = block_j0_.data() + factor_offset;
    block.linv = block_linv_.data() + factor_offset;
    block.bound_norm2 = block_bound_norm2_.data() + var_start_[bs];
    block.refactor = true;
    block.warm_constraint = block_warm_constraint_.data();
    block.warm_side = block_warm_side_.data();
    block.warm_size = warm;
    block.max_iterations = cap - res.iterations;
    const auto r0 = static_cast<std::size_t>(row_start_[bs]);
    block.row_index = split_index_.data() + 2 * r0;
    block.row_value = split_value_.data() + 2 * r0;
    block.row_norm1 = split_norm1_.data() + r0;
    block.row_max_nnz = block_max_nnz_[bs];
    const Status s = run_kernel(block);
    static_assert(Status::optimal < Status::iteration_limit &&
                      Status::iteration_limit < Status::primal_infeasible &&
                      Status::primal_infeasible < Status::not_positive_definite &&
                      Status::not_positive_definite < Status::invalid_problem,
                  "Status is ordered by severity");
    status = std::max(status, s);  // the worse of the two
    factors_ok = factors_ok && block.factor_ok;
    factor_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(nb);
    a_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(mb);
  }
  // The blocks' factors are kept; a solve with Hessian::unchanged is solved whole and assembles
  // the whole H's factors from them (assemble_factors).
  factor_n_ = factors_ok ? n : -1;
  factor_blocks_ = blocks;
  return end_solve(status, n, m);
}

Status Solver::solve(const Problem& problem, Start start, Hessian hessian) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  const bool sizes_ok = n >= 1 && n <= max_n_ && m >= 0 && m <= max_m_ && problem.hessian.rows() == n &&
                        problem.hessian.cols() == n && problem.constraint_matrix.rows() == m &&
                        (m == 0 || problem.constraint_matrix.cols() == n) &&
                        problem.constraint_upper.size() == m && problem.variable_lower.size() == n &&
                        problem.variable_upper.size() == n;
  if (!sizes_ok) {
    result_.status = Status::invalid_problem;
    result_.iterations = 0;
    result_.warm_start_constraints = 0;
    result_.primal_feasible = false;
    result_.active_set_size = 0;
    result_.blocks = 1;
    prev_q_ = -1;
    return Status::invalid_problem;
  }
  // The previous final active set, copied: the kernels write the new one as they go.
  warm_size_ = 0;
  if (start == Start::warm && prev_q_ >= 0 && prev_n_ == n && prev_m_ == m) {
    std::copy_n(prev_active_.begin(), prev_q_, warm_constraint_.begin());
    std::copy_n(prev_side_.begin(), prev_q_, warm_side_.begin());
    warm_size_ = prev_q_;
  }
  // Split only when H is factorised anyway: that is where the split pays (three 3 x 3
  // factorisations instead of one 9 x 9, and active-set steps of length 3). A warm solve that
  // reuses the factorisation has little active-set work left, and the fixed cost of each block's
  // solve would outweigh it (docs/qp-solver.md, "What was tried").
  const bool factorise = hessian == Hessian::changed || factor_n_ != n;
  if (settings_.decompose && factorise) {
    const int blocks = find_blocks(problem);
    if (blocks > 1 && split_pays(n, m, blocks)) {
      const Status status = solve_split(problem, blocks);
      // Faults (a bad entry, an H that is not positive definite) are reported by the whole
      // problem's solve, so they read the same with and without the decomposition.
      if (status != Status::invalid_problem && status != Status::not_positive_definite) return status;
    }
  }
  return solve_whole(problem, hessian);
}

}  // namespace afmpc::qp
