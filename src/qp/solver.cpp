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
inline void axpy(double alpha, const double* x, double* y, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
}

// Rotate columns a, b: a <- c a + s b, b <- -s a + c b.
template <int N>
inline void rotate(double c, double s, double* a, double* b, int n_rt) {
  const int n = size_of<N>(n_rt);
  for (int i = 0; i < n; ++i) {
    const double ai = a[i];
    const double bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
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
  chol_.assign(n * n, 0.0);
  j0_.assign(n * n, 0.0);
  j_.assign(n * n, 0.0);
  r_.assign(n * n, 0.0);
  for (auto* v : {&d_, &z_, &step_, &u_, &normal_, &x_, &g_, &rinv_, &rhs_}) v->assign(n + 1, 0.0);
  for (auto* v : {&ax_, &sax_, &norm1_, &norm2_}) v->assign(static_cast<std::size_t>(max_m_) + 1, 0.0);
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
  double* L = chol_.data();
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(h[i + i * n]));
  const double threshold = settings_.pivot_tolerance * max_diag;
  // Left-looking column Cholesky on the lower triangle: column j = H(j:n, j) - sum_k L(j,k) L(j:n, k).
  for (int j = 0; j < n; ++j) {
    double* col = L + j * n;
    for (int i = j; i < n; ++i) col[i] = h[i + j * n];
    for (int k = 0; k < j; ++k) {
      const double* ck = L + k * n;
      const double ljk = ck[j];
      for (int i = j; i < n; ++i) col[i] -= ljk * ck[i];
    }
    const double pivot = col[j];
    if (!(pivot > threshold) || !std::isfinite(pivot)) return false;
    const double ljj = std::sqrt(pivot);
    col[j] = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < n; ++i) col[i] *= inv;
  }
  // J0 = L^-T: row c of J0 is column c of X = L^-1, from L X = I by column-oriented forward
  // substitution (axpys on L's columns, multiplications by the inverse diagonal).
  double* J0 = j0_.data();
  double* inv_diag = g_.data();
  double* y = z_.data();
  for (int k = 0; k < n; ++k) inv_diag[k] = 1.0 / L[k + k * n];
  for (int c = 0; c < n; ++c) {
    for (int i = 0; i < n; ++i) y[i] = 0.0;
    y[c] = 1.0;
    for (int k = c; k < n; ++k) {
      const double yk = y[k] * inv_diag[k];
      y[k] = yk;
      const double* lk = L + k * n;
      for (int i = k + 1; i < n; ++i) y[i] -= lk[i] * yk;
    }
    for (int k = 0; k < n; ++k) J0[c + k * n] = y[k];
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
  double* J = j_.data();
  double* R = r_.data();
  double* d = d_.data();
  double* z = z_.data();
  double* rs = step_.data();
  double* u = u_.data();
  double* np = normal_.data();
  double* x = x_.data();
  double* g = g_.data();
  double* ax = ax_.data();
  double* lo = lo_.data();
  double* hi = hi_.data();
  double* bA = rhs_.data();
  double* rinv = rinv_.data();
  double* sax = sax_.data();
  bool ax_current = false;  // ax = A x for the current x
  int* act = active_.data();
  std::int8_t* sd = side_.data();
  int* pos = position_.data();
  const Settings& st = settings_;
  const int max_it = st.max_iterations > 0 ? st.max_iterations : 5 * (n + m) + 10;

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
    for (int c = 0; c < nc; ++c) {
      Activity a = Activity::inactive;
      if (pos[c] >= 0)
        a = lo[c] == hi[c] ? Activity::equality : (sd[pos[c]] > 0 ? Activity::lower : Activity::upper);
      if (c < n) {
        res.activity_variable[static_cast<std::size_t>(c)] = a;
      } else {
        res.activity_constraint[static_cast<std::size_t>(c - n)] = a;
      }
    }
    res.active_set_size = q;
    for (int i = 0; i < q; ++i) res.active_set[static_cast<std::size_t>(i)] = act[i];
    // Feasibility of the returned x (scaling of KktResiduals::primal_feasibility).
    if (!ax_current) {
      for (int j = 0; j < m; ++j) ax[j] = 0.0;
      for (int k = 0; k < n; ++k) {
        const double* col = A + static_cast<std::ptrdiff_t>(k) * m;
        for (int j = 0; j < m; ++j) ax[j] += col[j] * x[k];
      }
    }
    for (int j = 0; j < m; ++j) sax[j] = 0.0;
    for (int k = 0; k < n; ++k) {
      const double* col = A + static_cast<std::ptrdiff_t>(k) * m;
      const double ak = std::abs(x[k]);
      for (int j = 0; j < m; ++j) sax[j] += std::abs(col[j]) * ak;
    }
    double worst_abs = 0.0;
    bool feasible = true;
    for (int c = 0; c < nc; ++c) {
      const double value = c < n ? x[c] : ax[c - n];
      const double scale = 1.0 + (c < n ? std::abs(x[c]) : sax[c - n]);
      const double viol = std::max({lo[c] - value, value - hi[c], 0.0});
      worst_abs = std::max(worst_abs, viol);
      if (!(viol <= st.feasibility_tolerance * scale)) feasible = false;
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
  for (int j = 0; j < m; ++j) norm1_[j] = norm2_[j] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* col = A + static_cast<std::ptrdiff_t>(k) * m;
    for (int j = 0; j < m; ++j) {
      norm1_[j] += std::abs(col[j]);
      norm2_[j] += col[j] * col[j];
    }
  }
  for (int j = 0; j < m; ++j) {
    norm2_[j] = std::sqrt(norm2_[j]);
    if (norm2_[j] == 0.0) {
      // A zero row constrains nothing but itself: lA <= 0 <= uA.
      if (lo[n + j] > 0.0 || hi[n + j] < 0.0) contradictory = true;
      pos[n + j] = -2;
    }
  }
  for (int c = 0; c < nc; ++c) {
    if (std::isnan(lo[c]) || std::isnan(hi[c])) nan_bound = true;
    if (lo[c] > hi[c]) contradictory = true;
  }

  // --- 2. Factorisation of H (reused when unchanged).
  if (hessian == Hessian::changed || factor_n_ != n) {
    if (!factorize<N>(problem.hessian.data(), n)) {
      factor_n_ = -1;
      for (int i = 0; i < n; ++i) x[i] = 0.0;
      return finish(Status::not_positive_definite, 0);
    }
    factor_n_ = n;
  }

  std::copy(j0_.data(), j0_.data() + n * n, J);

  // Oriented normal of constraint c (side +1: n = a, b = lower; side -1: n = -a, b = -upper),
  // d = J' n; returns n'x.
  const auto load = [&](int c, int side) noexcept {
    const double s = static_cast<double>(side);
    if (c < n) {
      for (int j = 0; j < n; ++j) d[j] = s * J[c + j * n];
      return s * x[c];
    }
    const int row = c - n;
    for (int k = 0; k < n; ++k) np[k] = s * A[row + k * m];
    for (int j = 0; j < n; ++j) d[j] = dot<N>(J + j * n, np, n);
    return dot<N>(np, x, n);
  };
  // Givens rotations zeroing d[q+1..n) into d[q]; then R(:, q) = d(0..q].
  const auto add = [&](int& q, int c, int side, double b, double multiplier) noexcept {
    for (int j = n - 1; j > q; --j) {
      const double a = d[j - 1];
      const double bb = d[j];
      if (bb == 0.0) continue;
      const double h = std::sqrt(a * a + bb * bb);
      const double ih = 1.0 / h;
      const double cs = a * ih;
      const double sn = bb * ih;
      d[j - 1] = h;
      d[j] = 0.0;
      rotate<N>(cs, sn, J + (j - 1) * n, J + j * n, n);
    }
    double* rc = R + q * n;
    for (int i = 0; i <= q; ++i) rc[i] = d[i];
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
    double d2 = 0.0;
    double d1 = 0.0;
    for (int j = q; j < n; ++j) d2 += d[j] * d[j];
    for (int j = 0; j < q; ++j) d1 += d[j] * d[j];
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
  if (!contradictory) {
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
    for (int j = 0; j < m; ++j) ax[j] = 0.0;
    double xinf = 0.0;
    for (int k = 0; k < n; ++k) {
      const double* col = A + static_cast<std::ptrdiff_t>(k) * m;
      const double xk = x[k];
      xinf = std::max(xinf, std::abs(xk));
      for (int j = 0; j < m; ++j) ax[j] += col[j] * xk;
    }
    ax_current = true;
    int p = -1;
    int pside = 0;
    double best = 0.0;
    const double tol = st.activation_tolerance;
    for (int i = 0; i < n; ++i) {
      if (pos[i] != -1) continue;
      const double vl = lo[i] - x[i];
      const double vu = x[i] - hi[i];
      if (vl > best && vl > tol * (1.0 + std::abs(lo[i]) + xinf)) {
        best = vl;
        p = i;
        pside = 1;
      } else if (vu > best && vu > tol * (1.0 + std::abs(hi[i]) + xinf)) {
        best = vu;
        p = i;
        pside = -1;
      }
    }
    for (int j = 0; j < m; ++j) {
      const int c = n + j;
      if (pos[c] != -1) continue;
      const double vl = lo[c] - ax[j];
      const double vu = ax[j] - hi[c];
      const double scale = 1.0 / norm2_[j];
      const double base = 1.0 + norm1_[j] * xinf;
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
      double d2 = 0.0;
      double d1 = 0.0;
      for (int j = q; j < n; ++j) d2 += d[j] * d[j];
      for (int j = 0; j < q; ++j) d1 += d[j] * d[j];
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
        for (int i = 0; i < n; ++i) z[i] = 0.0;
        for (int j = q; j < n; ++j) axpy<N>(d[j], J + j * n, z, n);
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
