// Goldfarb-Idnani dual active-set method (Math. Programming 27:1-33, 1983,
// doi:10.1007/BF02591962); see include/afmpc/qp/solver.hpp and docs/qp-solver.md.
//
// The kernel is a template on the compile-time number of variables N (0 = run-time n), so the
// default MPC size gets fully unrolled loops behind the same interface.
#include "afmpc/qp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace afmpc::qp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kInfiniteBound = 1e20;

inline double clean_lower(double v) { return v <= -kInfiniteBound ? -kInf : v; }
inline double clean_upper(double v) { return v >= kInfiniteBound ? kInf : v; }

template <int N>
inline int size_of(int n_rt) {
  return N > 0 ? N : n_rt;
}

template <int N>
inline double dot(const double* a, const double* b, int n_rt) {
  const int n = size_of<N>(n_rt);
  // Two accumulators: shorter dependency chain, still deterministic.
  double s0 = 0.0;
  double s1 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

template <int N>
inline void axpy(double alpha, const double* __restrict x, double* __restrict y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
}

// d1 = sum_{j<q} d_j^2, d2 = sum_{j>=q} d_j^2, each summed in increasing j, over a fixed trip
// count n with the other part's terms replaced by +0.0 (a square is +0 or positive, so adding
// +0.0 changes nothing: the sums are those of the two split loops, without their
// q-dependent loop exits).
template <int N>
inline void split_norms(const double* d, int q, int n_rt, double& d1, double& d2) {
  const int n = size_of<N>(n_rt);
  double s1 = 0.0;
  double s2 = 0.0;
  for (int j = 0; j < n; ++j) {
    const double sq = d[j] * d[j];
    s1 += j < q ? sq : 0.0;
    s2 += j < q ? 0.0 : sq;
  }
  d1 = s1;
  d2 = s2;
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

// The Givens rotation with c = 0, s = +1 (a <- b, b <- -a) or s = -1 (a <- -b, b <- a).
template <int N>
inline void swap_columns(bool positive, double* __restrict a, double* __restrict b, int n_rt) {
  const int n = size_of<N>(n_rt);
  if (positive) {
    for (int i = 0; i < n; ++i) {
      const double ai = a[i];
      a[i] = b[i];
      b[i] = -ai;
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const double ai = a[i];
      a[i] = -b[i];
      b[i] = ai;
    }
  }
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
  j0_.assign(n * n, 0.0);
  j_.assign(n * n, 0.0);
  r_.assign(n * n, 0.0);
  for (auto* v : {&d_, &z_, &step_, &u_, &normal_, &x_, &g_, &rinv_, &rhs_}) v->assign(n + 1, 0.0);
  for (auto* v : {&ax_, &sax_, &norm1_, &norm2_, &rscale_})
    v->assign(static_cast<std::size_t>(max_m_) + 1, 0.0);
  lo_.assign(nc, 0.0);
  hi_.assign(nc, 0.0);
  active_.assign(n + 1, 0);
  side_.assign(n + 1, 0);
  position_.assign(nc, -1);
  prev_active_.assign(n + 1, 0);
  prev_side_.assign(n + 1, 0);
  result_.x.setZero(max_n_);
  result_.multipliers_variable.setZero(max_n_);
  result_.multipliers_constraint.setZero(max_m_);
}

template <int N>
bool Solver::factorize(const double* h, int n_rt) noexcept {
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
    // Compile-time n: column j of L and row i of L^-1 are each a separate instantiation with a
    // compile-time trip count, so only the triangular ranges are computed and every loop is
    // still unrolled and vectorised. Values and order of operations are those of the loops
    // below (which add the explicit zeros of the other rows; adding 0 changes nothing). The
    // upper triangle of L is never read here and is left unset.
    alignas(64) double inv_diag[N];
    const auto chol_col = [&]<int j>() noexcept {
      constexpr int len = N - j;
      alignas(64) double t[len];
      const double* hj = h + j * N + j;
      for (int i = 0; i < len; ++i) t[i] = hj[i];
      for (int k = 0; k < j; ++k) {
        const double a = -L[j + k * N];
        const double* lk = L + k * N + j;
        for (int i = 0; i < len; ++i) t[i] += a * lk[i];
      }
      const double pivot = t[0];
      if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
      const double ljj = std::sqrt(pivot);
      const double inv = 1.0 / ljj;
      inv_diag[j] = inv;
      double* col = L + j * N + j;
      col[0] = ljj;
      for (int i = 1; i < len; ++i) col[i] = t[i] * inv;
      return true;
    };
    const bool ok = [&]<int... Js>(std::integer_sequence<int, Js...>) {
      return (chol_col.template operator()<Js>() && ...);
    }
    (std::make_integer_sequence<int, N>{});
    if (!ok) return false;
    // J0 = L^-T: column i of J0 = row i of X = L^-1, X(i, c) = 0 for c > i; the products with
    // X(k, :) run over c <= i (X(k, c) = 0 is stored for k < c <= i, as in the loop below).
    double* J0 = j0_.data();
    const auto inv_row = [&]<int i>() noexcept {
      constexpr int len = i + 1;
      alignas(64) double t[len];
      for (int c = 0; c < len; ++c) t[c] = c == i ? 1.0 : 0.0;
      for (int k = 0; k < i; ++k) {
        const double a = -L[i + k * N];
        const double* xk = J0 + k * N;
        for (int c = 0; c < len; ++c) t[c] += a * xk[c];
      }
      const double inv = inv_diag[i];
      double* ji = J0 + i * N;
      for (int c = 0; c < len; ++c) ji[c] = t[c] * inv;
      for (int c = len; c < N; ++c) ji[c] = 0.0;
    };
    [&]<int... Is>(std::integer_sequence<int, Is...>) { (inv_row.template operator()<Is>(), ...); }
    (std::make_integer_sequence<int, N>{});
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
  double* J0 = j0_.data();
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
  return true;
}

template <int N, int M>
Status Solver::solve_kernel(const Problem& problem, Start start, Hessian hessian) noexcept {
  const int n = size_of<N>(problem.num_variables());
  const int m = size_of<M>(problem.num_constraints());
  const int nc = n + m;
  Result& res = result_;
  res.iterations = 0;
  res.warm_start_constraints = 0;
  res.x.resize(n);
  res.multipliers_variable.setZero(n);
  res.multipliers_constraint.setZero(m);
  res.active_set_size = 0;

  const double* A = problem.constraint_matrix.data();
  const double* f = problem.gradient.data();
  // J starts as the stored factor J0 and is copied to the work array on first modification
  // (own()), so a solve that never adds a constraint never copies it.
  double* J = j0_.data();
  bool j_owned = false;
  // Workspace: with compile-time sizes it lives on the stack, where the compiler can see that
  // none of it aliases the problem data, the result or each other (it then keeps values in
  // registers across the loops); the run-time-size kernel uses the members sized at construction.
  constexpr bool local_n = N > 0;
  constexpr bool local_c = N > 0 && M > 0;
  constexpr int ln = local_n ? N : 1;
  constexpr int lc = local_c ? N + M : 1;
  alignas(64) double j_loc[ln * ln];
  alignas(64) double r_loc[ln * ln];
  alignas(64) double v_loc[10][ln + 1];
  alignas(64) double c_loc[5][lc + 1];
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
  alignas(64) int cand[ls];  // violated free rows of one scan
  double* const j_work = local_n ? j_loc : j_.data();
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
  double* ax = local_c ? c_loc[0] : ax_.data();
  double* sax = local_c ? c_loc[1] : sax_.data();
  double* norm1 = local_c ? c_loc[2] : norm1_.data();
  double* norm2 = local_c ? c_loc[3] : norm2_.data();
  double* inv_norm2 = local_c ? c_loc[4] : rscale_.data();
  double* lo = local_c ? bnd_loc[0] : lo_.data();
  double* hi = local_c ? bnd_loc[1] : hi_.data();
  int* act = local_n ? act_loc : active_.data();
  std::int8_t* sd = local_n ? sd_loc : side_.data();
  int* pos = local_c ? pos_loc : position_.data();
  bool ax_current = false;  // ax = A x for the current x
  const Settings& st = settings_;
  const int max_it = st.max_iterations > 0 ? st.max_iterations : 5 * (n + m) + 10;

  bool sparse_rows = false;  // every row has at most two non-zeros (sp_idx / sp_val valid)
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
  const auto finish = [&](Status status, int q) noexcept {
    // Multipliers in the qp-format.md convention: lambda = -side * u.
    for (int i = 0; i < q; ++i) {
      const int c = act[i];
      const double lambda = -static_cast<double>(sd[i]) * u[i];
      if (c < n) {
        res.multipliers_variable[c] = lambda;
      } else {
        res.multipliers_constraint[c - n] = lambda;
      }
    }
    for (int i = 0; i < n; ++i) res.x[i] = x[i];
    // Activities: all inactive, then the q active ones.
    std::fill_n(res.activity_variable.begin(), n, Activity::inactive);
    std::fill_n(res.activity_constraint.begin(), m, Activity::inactive);
    for (int i = 0; i < q; ++i) {
      const int c = act[i];
      const Activity a =
          lo[c] == hi[c] ? Activity::equality : (sd[i] > 0 ? Activity::lower : Activity::upper);
      if (c < n) {
        res.activity_variable[static_cast<std::size_t>(c)] = a;
      } else {
        res.activity_constraint[static_cast<std::size_t>(c - n)] = a;
      }
      res.active_set[static_cast<std::size_t>(i)] = c;
    }
    res.active_set_size = q;
    // Feasibility of the returned x (scaling of KktResiduals::primal_feasibility). The absolute
    // violations come first; every scale is >= 1, so when none exceeds the tolerance the scaled
    // test cannot fail and the |A| |x| pass is skipped (same result as the full test).
    if (!ax_current) compute_ax();
    double worst_abs = 0.0;
    for (int c = 0; c < nc; ++c) {
      const double value = c < n ? x[c] : ax[c - n];
      const double viol = std::max({lo[c] - value, value - hi[c], 0.0});
      worst_abs = std::max(worst_abs, viol);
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
        const double value = c < n ? x[c] : ax[c - n];
        const double scale = 1.0 + (c < n ? std::abs(x[c]) : sax[c - n]);
        const double viol = std::max({lo[c] - value, value - hi[c], 0.0});
        if (!(viol <= st.feasibility_tolerance * scale)) feasible = false;
      }
    }
    res.max_violation = worst_abs;
    res.primal_feasible = feasible;
    res.status = status;
    // Warm-start memory.
    if (status == Status::optimal || status == Status::iteration_limit) {
      prev_q_ = q;
      prev_n_ = n;
      prev_m_ = m;
      for (int i = 0; i < q; ++i) {
        prev_active_[static_cast<std::size_t>(i)] = act[i];
        prev_side_[static_cast<std::size_t>(i)] = sd[i];
      }
    } else {
      prev_q_ = -1;
    }
    return status;
  };

  // --- 1. Bounds (|v| >= 1e20 is infinite) and row norms.
  bool contradictory = false;
  bool nan_bound = false;
  bool any_equality = false;
  for (int i = 0; i < n; ++i) {
    lo[i] = clean_lower(problem.variable_lower[i]);
    hi[i] = clean_upper(problem.variable_upper[i]);
    pos[i] = -1;
  }
  for (int j = 0; j < m; ++j) {
    lo[n + j] = clean_lower(problem.constraint_lower[j]);
    hi[n + j] = clean_upper(problem.constraint_upper[j]);
    pos[n + j] = -1;
  }
  // NaN / contradictory bounds and equalities in one branch-free pass.
  for (int c = 0; c < nc; ++c) {
    nan_bound |= std::isnan(lo[c]);
    nan_bound |= std::isnan(hi[c]);
    contradictory |= lo[c] > hi[c];
    any_equality |= lo[c] == hi[c];
  }
  // Row norms ||a_j||_1 and 1 / ||a_j||_2, with the square roots and divisions in separate
  // branch-free loops (packed sqrt / div), the zero-row test on the squared norm.
  // norm2 holds ||a_j||_2^2; inv_norm2 is 1 / ||a_j||_2, formed on the row's first violation.
  int max_nnz = 0;
  for (int j = 0; j < m; ++j) {
    double s1 = 0.0;
    double s2 = 0.0;
    int nnz = 0;
    sp_idx[j][0] = 0;
    sp_idx[j][1] = 0;
    sp_val[j][0] = 0.0;
    sp_val[j][1] = 0.0;
    for (int k = 0; k < n; ++k) {
      const double a = A[j + static_cast<std::ptrdiff_t>(k) * m];
      s1 += std::abs(a);
      s2 += a * a;
      if (a != 0.0) {
        if (nnz < 2) {
          sp_idx[j][nnz] = k;
          sp_val[j][nnz] = a;
        }
        ++nnz;
      }
    }
    max_nnz = std::max(max_nnz, nnz);
    norm1[j] = s1;
    norm2[j] = s2;
  }
  sparse_rows = max_nnz <= 2;
  for (int j = 0; j < m; ++j) {
    if (norm2[j] == 0.0) {
      // A zero row constrains nothing but itself: lA <= 0 <= uA.
      if (lo[n + j] > 0.0 || hi[n + j] < 0.0) contradictory = true;
      pos[n + j] = -2;
    }
  }
  for (int j = 0; j < m; ++j) inv_norm2[j] = -1.0;  // 1 / ||a_j||_2 not formed yet

  // --- 2. Factorisation of H (reused when unchanged).
  if (hessian == Hessian::changed || factor_n_ != n) {
    if (!factorize<N>(problem.hessian.data(), n)) {
      factor_n_ = -1;
      for (int i = 0; i < n; ++i) x[i] = 0.0;
      return finish(Status::not_positive_definite, 0);
    }
    factor_n_ = n;
  }

  const auto own = [&]() noexcept {
    if (!j_owned) {
      std::copy(j0_.data(), j0_.data() + n * n, j_work);
      J = j_work;
      j_owned = true;
    }
  };

  // Oriented normal of constraint c (side +1: n = a, b = lower; side -1: n = -a, b = -upper),
  // d = J' n; returns n'x.
  const auto load = [&](int c, int side) noexcept {
    const double s = static_cast<double>(side);
    if (c < n) {
      for (int j = 0; j < n; ++j) d[j] = s * J[c + j * n];
      return s * x[c];
    }
    const int row = c - n;
    if (sparse_rows) {
      // d = J' n from the rows of J at the (at most two) non-zeros: the same two products,
      // summed in the same order, as the dense dot products (the others are exact zeros).
      const int i0 = sp_idx[row][0];
      const int i1 = sp_idx[row][1];
      const double p0 = s * sp_val[row][0];
      const double p1 = s * sp_val[row][1];
      for (int j = 0; j < n; ++j) d[j] = J[i0 + j * n] * p0 + J[i1 + j * n] * p1;
      return p0 * x[i0] + p1 * x[i1];
    }
    for (int k = 0; k < n; ++k) np[k] = s * A[row + k * m];
    for (int j = 0; j < n; ++j) d[j] = dot<N>(J + j * n, np, n);
    return dot<N>(np, x, n);
  };
  // Givens rotations zeroing d[q+1..n) into d[q]; then R(:, q) = d(0..q].
  const auto add = [&](int& q, int c, int side, double b, double multiplier) noexcept {
    own();
    for (int j = n - 1; j > q; --j) {
      const double a = d[j - 1];
      const double bb = d[j];
      if (bb == 0.0) continue;
      d[j] = 0.0;
      if (a == 0.0) {
        // The rotation with c = 0, s = sign(bb) is a signed swap (exact; about 70 % of the
        // rotations of a cold start, where J = L^-T is still triangular in the leading part).
        d[j - 1] = std::abs(bb);
        swap_columns<N>(bb > 0.0, J + (j - 1) * n, J + j * n, n);
        continue;
      }
      const double h = std::sqrt(a * a + bb * bb);
      const double ih = 1.0 / h;
      const double cs = a * ih;
      const double sn = bb * ih;
      d[j - 1] = h;
      rotate<N>(cs, sn, J + (j - 1) * n, J + j * n, n);
    }
    double* rc = R + q * n;
    // d(q+1:n) is zero now and R's entries below the diagonal are never read, so the whole
    // column is copied (fixed trip count: no data-dependent loop exit).
    for (int i = 0; i < n; ++i) rc[i] = d[i];
    rinv[q] = 1.0 / d[q];
    act[q] = c;
    sd[q] = static_cast<std::int8_t>(side);
    bA[q] = b;
    u[q] = multiplier;
    pos[c] = q;
    ++q;
  };
  // Remove active position k: shift R's columns left, restore triangularity with rotations of
  // rows (k, k+1), ... applied to J's columns.
  const auto drop = [&](int& q, int k) noexcept {
    own();
    pos[act[k]] = -1;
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
      const double h = std::sqrt(a * a + bb * bb);
      const double ih = 1.0 / h;
      const double cs = a * ih;
      const double sn = bb * ih;
      R[c + c * n] = h;
      R[c + 1 + c * n] = 0.0;
      for (int col = c + 1; col < q; ++col) {
        double* rc = R + col * n;
        const double ra = rc[c];
        const double rb = rc[c + 1];
        rc[c] = cs * ra + sn * rb;
        rc[c + 1] = cs * rb - sn * ra;
      }
      rotate<N>(cs, sn, J + c * n, J + (c + 1) * n, n);
    }
    for (int c = k; c < q; ++c) rinv[c] = 1.0 / R[c + c * n];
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

  if (nan_bound) {
    for (int i = 0; i < n; ++i) x[i] = 0.0;
    return finish(Status::invalid_problem, 0);
  }

  // --- 3. Start: forced prefix (warm set, then equalities), dual-feasibility repair, x.
  int q = 0;
  const auto force = [&](int c, int side) noexcept {
    if (pos[c] != -1 || q >= n) return false;
    const double b = side > 0 ? lo[c] : -hi[c];
    if (!std::isfinite(b)) return false;
    load(c, side);
    double d1 = 0.0;
    double d2 = 0.0;
    split_norms<N>(d, q, n, d1, d2);
    const double tol = st.dependency_tolerance;
    if (d2 <= tol * tol * (d1 + d2)) return false;  // dependent on the prefix so far
    add(q, c, side, b, 0.0);
    return true;
  };
  if (start == Start::warm && prev_q_ >= 0 && prev_n_ == n && prev_m_ == m) {
    for (int i = 0; i < prev_q_; ++i) {
      if (force(prev_active_[static_cast<std::size_t>(i)], prev_side_[static_cast<std::size_t>(i)])) {
        ++res.warm_start_constraints;
      }
    }
  }
  if (!contradictory && any_equality) {
    for (int c = 0; c < nc; ++c) {
      if (pos[c] == -1 && is_equality(c) && std::isfinite(lo[c])) force(c, +1);
    }
  }
  // g = J' f; multipliers u = R^-1 (R^-T b + J1' f); x = J1 R^-T b - J2 J2' f.
  for (int j = 0; j < n; ++j) g[j] = dot<N>(J + j * n, f, n);
  for (;;) {
    // w = R^-T b (forward substitution), stored in rs.
    for (int i = 0; i < q; ++i) {
      const double* rc = R + i * n;
      double s = bA[i];
      for (int k = 0; k < i; ++k) s -= rc[k] * rs[k];
      rs[i] = s * rinv[i];
    }
    if (q == 0) break;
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
    if (res.warm_start_constraints > 0) --res.warm_start_constraints;
    for (int j = 0; j < n; ++j) g[j] = dot<N>(J + j * n, f, n);  // J changed
  }
  for (int i = 0; i < n; ++i) x[i] = 0.0;
  for (int i = 0; i < q; ++i) axpy<N>(rs[i], J + i * n, x, n);
  for (int j = q; j < n; ++j) axpy<N>(-g[j], J + j * n, x, n);

  if (contradictory) return finish(Status::primal_infeasible, q);

  // --- 4. Goldfarb-Idnani dual iterations.
  int it = 0;
  for (;;) {
    // Most violated constraint, distance-scaled (bounds: |violation|, rows: violation / ||a||_2).
    double xinf = 0.0;
    // v > xinf ? v : xinf is std::max(xinf, v) (also for NaN), written so that it becomes a
    // maxsd instead of a data-dependent branch.
    for (int k = 0; k < n; ++k) {
      const double v = std::abs(x[k]);
      xinf = v > xinf ? v : xinf;
    }
    compute_ax();
    ax_current = true;
    int p = -1;
    int pside = 0;
    double best = 0.0;
    const double tol = st.activation_tolerance;
    // Bounds: a side can only win with a positive violation, and lo - x > 0 <=> x < lo,
    // x - hi > 0 <=> x > hi (also for infinities and NaN), so the differences are formed only
    // for the violated side.
    for (int i = 0; i < n; ++i) {
      if (pos[i] != -1) continue;
      const double xi = x[i];
      if (xi < lo[i]) {
        const double vl = lo[i] - xi;
        if (vl > best && vl > tol * (1.0 + std::abs(lo[i]) + xinf)) {
          best = vl;
          p = i;
          pside = 1;
        }
      } else if (xi > hi[i]) {
        const double vu = xi - hi[i];
        if (vu > best && vu > tol * (1.0 + std::abs(hi[i]) + xinf)) {
          best = vu;
          p = i;
          pside = -1;
        }
      }
    }
    // A row can only win with a positive violation (best >= 0, scale > 0). The free rows with
    // one are listed first, branch-free (the test used to be a data-dependent branch per row,
    // the main source of mispredictions), then only they are scored, in index order.
    int ncand = 0;
    for (int j = 0; j < m; ++j) {
      const int c = n + j;
      const double a = ax[j];
      cand[ncand] = j;
      ncand += static_cast<int>((pos[c] == -1) & ((a < lo[c]) | (a > hi[c])));  // lo - a > 0 | a - hi > 0
    }
    for (int ci = 0; ci < ncand; ++ci) {
      const int j = cand[ci];
      const int c = n + j;
      const double vl = lo[c] - ax[j];
      const double vu = ax[j] - hi[c];
      // 1 / ||a_j||_2 is formed on a row's first violation (a warm solve with nothing to add
      // forms none).
      if (inv_norm2[j] < 0.0) inv_norm2[j] = 1.0 / std::sqrt(norm2[j]);
      const double scale = inv_norm2[j];
      const double base = 1.0 + norm1[j] * xinf;
      if (vl * scale > best && vl > tol * (base + std::abs(lo[c]))) {
        best = vl * scale;
        p = c;
        pside = 1;
      } else if (vu * scale > best && vu > tol * (base + std::abs(hi[c]))) {
        best = vu * scale;
        p = c;
        pside = -1;
      }
    }
    if (p < 0) return finish(Status::optimal, q);
    if (it >= max_it) return finish(Status::iteration_limit, q);

    const double bp = pside > 0 ? lo[p] : -hi[p];
    double up = 0.0;
    for (;;) {
      const double nx = load(p, pside);
      double d1 = 0.0;
      double d2 = 0.0;
      split_norms<N>(d, q, n, d1, d2);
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
      const double dtol = st.dependency_tolerance;
      const bool dependent = d2 <= dtol * dtol * (d1 + d2);
      double t2 = kInf;
      if (!dependent) t2 = std::max(0.0, (bp - nx) / d2);
      const double t = std::min(t1, t2);
      if (!(t < kInf)) {
        // No primal step and no dual step: the constraints are contradictory (GI step 2(c)(i)).
        return finish(Status::primal_infeasible, q);
      }
      ++it;
      ++res.iterations;
      if (!dependent) {
        // z = J2 d2 (not dependent, so q < n); 0 + y = y, so starting from the first term
        // gives the same values as starting from zero.
        scale_copy<N>(d[q], J + q * n, z, n);
        for (int j = q + 1; j < n; ++j) axpy<N>(d[j], J + j * n, z, n);
        axpy<N>(t, z, x, n);
        ax_current = false;
      }
      for (int i = 0; i < q; ++i) u[i] -= t * rs[i];
      up += t;
      if (t2 <= t1) {
        add(q, p, pside, bp, up);
        break;
      }
      if (k >= 0) u[k] = 0.0;
      drop(q, k);
      if (it >= max_it) {
        // Report p's partial multiplier with the last iterate.
        const double lambda = -static_cast<double>(pside) * up;
        finish(Status::iteration_limit, q);
        if (p < n) {
          res.multipliers_variable[p] = lambda;
        } else {
          res.multipliers_constraint[p - n] = lambda;
        }
        return Status::iteration_limit;
      }
    }
  }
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
    prev_q_ = -1;
    return Status::invalid_problem;
  }
  // Compile-time sizes for the default MPC (Nc = 3: n = 9, 9 rate rows); run-time otherwise.
  if (n == 9) {
    return m == 9 ? solve_kernel<9, 9>(problem, start, hessian) : solve_kernel<9, 0>(problem, start, hessian);
  }
  return solve_kernel<0, 0>(problem, start, hessian);
}

}  // namespace afmpc::qp
