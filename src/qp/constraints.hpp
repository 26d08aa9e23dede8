#pragma once
// The constraints of one block solve: both kinds as one list c = 0 .. n + m - 1 (c < n: the bound
// on x_c; c = n + j: row j of A), each two-sided, lo_c <= a_c'x <= hi_c.
//
// A side with |v| >= 1e20 is infinite; lo_c == hi_c is an equality. A constraint is added with
// the side it violates, which fixes its oriented normal and right-hand side: side +1 (the lower)
// n = a, b = lo; side -1 (the upper) n = -a, b = -hi. Rows with at most two non-zeros are kept
// as (index, value) pairs (Normal::sparse), padded with (0, 0.0), so every product over them
// gives the dense product's value.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "dense_kernels.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

inline Scalar clean_lower(Scalar v) { return v <= -kInfiniteBound ? -kInf : v; }
inline Scalar clean_upper(Scalar v) { return v >= kInfiniteBound ? kInf : v; }

// Row j of a column-major matrix with `rows` rows and `cols` columns: ||a_j||_1 (summed in column
// order) into norm1 and its first two non-zeros as (column, value) pairs into index / value,
// padded with (0, 0.0); returns the row's number of non-zeros.
inline int analyse_row(const Scalar* a, int j, int rows, int cols, int* index, Scalar* value, Scalar& norm1) {
  Scalar s1 = 0.0;
  int nnz = 0;
  index[0] = index[1] = 0;
  value[0] = value[1] = 0.0;
  for (int k = 0; k < cols; ++k) {
    const Scalar v = a[j + static_cast<std::ptrdiff_t>(k) * rows];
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

// What the first pass over the data found.
struct DataCheck {
  bool contradictory = false;  // lo > hi, a side no finite value meets, a zero row excluding 0
  bool nan_bound = false;
  bool non_finite = false;  // a NaN or infinite entry in f or A (H: see the factorisation)
  bool any_equality = false;
};

// The arrays of the constraint data (in the kernel's Workspace).
struct ConstraintArrays {
  Scalar* lo;  // n + m sides, infinite ones cleaned to +-inf
  Scalar* hi;
  int* pos;  // active position per constraint, -1 inactive, -2 ignored (a zero row)
  // 0 for a free constraint, -inf for an active or ignored one: added to a violation it gives
  // -inf, or NaN for an infinite one, and neither can win the scan.
  Scalar* pen;
  Scalar* norm1;     // ||a_j||_1 per row
  int (*sp_idx)[2];  // a row's first two non-zeros (index, value), padded with (0, 0.0)
  Scalar (*sp_val)[2];
  Scalar* np;  // scratch: a dense normal
};

// The constraint data of one block solve (compile-time sizes N, M; 0: run-time).
template <int N, int M>
struct Constraints : ConstraintArrays {
  Constraints(ConstraintArrays arrays, int n_rt, int m_rt, const Scalar* a) noexcept
      : ConstraintArrays(arrays), n(n_rt), m(m_rt), A(a) {}

  int n;
  int m;
  const Scalar* A;           // m x n, column-major
  bool sparse_rows = false;  // every row has at most two non-zeros (sp_idx / sp_val valid)

  [[nodiscard]] bool is_equality(int c) const noexcept { return lo[c] == hi[c]; }

  // Sides (cleaned), free positions and zero penalties; NaN and contradictory sides and
  // equalities in one branch-free pass.
  DataCheck read_sides(const ProblemView& qp) noexcept {
    DataCheck check;
    for (int i = 0; i < n; ++i) check.non_finite |= !std::isfinite(qp.f[i]);
    for (int i = 0; i < n; ++i) {
      lo[i] = clean_lower(qp.lb[i]);
      hi[i] = clean_upper(qp.ub[i]);
      pos[i] = -1;
      pen[i] = 0.0;
    }
    for (int j = 0; j < m; ++j) {
      lo[n + j] = clean_lower(qp.la[j]);
      hi[n + j] = clean_upper(qp.ua[j]);
      pos[n + j] = -1;
      pen[n + j] = 0.0;
    }
    for (int c = 0; c < n + m; ++c) {
      check.nan_bound |= std::isnan(lo[c]);
      check.nan_bound |= std::isnan(hi[c]);
      // lo > hi, or a side no finite value meets (lo = +inf, hi = -inf): inf - inf is NaN.
      check.contradictory |= !(lo[c] - hi[c] <= 0.0);
      check.any_equality |= lo[c] == hi[c];
    }
    return check;
  }

  // The rows' analysis: the block's own (`given`), the cache's while A is bitwise the cached A
  // (`cache` non-null: the whole problem), or a fresh pass (kept in the cache when A is finite).
  // Then a zero row constrains nothing but itself (lA <= 0 <= uA) and is ignored.
  void analyse_rows(const RowAnalysis* given, RowAnalysisCache* cache, DataCheck& check) noexcept {
    const auto a_bytes = static_cast<std::size_t>(m) * static_cast<std::size_t>(n) * sizeof(Scalar);
    int max_nnz = 0;
    if (given != nullptr) {
      max_nnz = use_rows(given->index, given->value, given->norm1, given->max_nnz);
    } else if (cache != nullptr && m > 0 && cache->rows == m && cache->cols == n &&
               std::memcmp(A, cache->a.data(), a_bytes) == 0) {
      max_nnz = use_rows(cache->index.data(), cache->value.data(), cache->norm1.data(), cache->max_nnz);
    } else {
      for (int j = 0; j < m; ++j) {
        max_nnz = std::max(max_nnz, analyse_row(A, j, m, n, sp_idx[j], sp_val[j], norm1[j]));
        check.non_finite |= !std::isfinite(norm1[j]);  // an infinite or NaN entry of A
      }
      if (cache != nullptr) keep_rows(*cache, check.non_finite, max_nnz, a_bytes);
    }
    for (int j = 0; j < m; ++j) {
      if (norm1[j] == 0.0) {
        if (lo[n + j] > 0.0 || hi[n + j] < 0.0) check.contradictory = true;
        pos[n + j] = -2;
        pen[n + j] = -kInf;
      }
    }
    sparse_rows = max_nnz <= 2;
  }

  // Oriented normal of constraint c for `side` (np holds a dense one).
  Normal normal(int c, int side) const noexcept {
    const Scalar s = static_cast<Scalar>(side);
    if (c < n) return Normal{Normal::bound, c, c, s, 0.0, nullptr};
    const int row = c - n;
    if (sparse_rows) {
      return Normal{Normal::sparse,     sp_idx[row][0],     sp_idx[row][1],
                    s * sp_val[row][0], s * sp_val[row][1], nullptr};
    }
    for (int k = 0; k < n; ++k) np[k] = s * A[row + k * m];
    return Normal{Normal::dense, 0, 0, 0.0, 0.0, np};
  }

  // ax = A x, row by row with one register accumulator (same summation order over k as a
  // column-oriented product).
  void compute_ax(const Scalar* x, Scalar* ax) const noexcept {
    if (sparse_rows) {
      for (int j = 0; j < m; ++j) ax[j] = sp_val[j][0] * x[sp_idx[j][0]] + sp_val[j][1] * x[sp_idx[j][1]];
      return;
    }
    for (int j = 0; j < m; ++j) {
      Scalar acc = 0.0;
      for (int k = 0; k < n; ++k) acc += A[j + static_cast<std::ptrdiff_t>(k) * m] * x[k];
      ax[j] = acc;
    }
  }

 private:
  int use_rows(const int* index, const Scalar* value, const Scalar* norms, int max_nnz) noexcept {
    for (int j = 0; j < m; ++j) {
      sp_idx[j][0] = index[2 * j];
      sp_idx[j][1] = index[2 * j + 1];
      sp_val[j][0] = value[2 * j];
      sp_val[j][1] = value[2 * j + 1];
      norm1[j] = norms[j];
    }
    return max_nnz;
  }

  void keep_rows(RowAnalysisCache& cache, bool non_finite, int max_nnz, std::size_t a_bytes) noexcept {
    cache.rows = -1;
    if (m == 0 || non_finite) return;
    std::memcpy(cache.a.data(), A, a_bytes);
    for (int j = 0; j < m; ++j) {
      cache.index[2 * j] = sp_idx[j][0];
      cache.index[2 * j + 1] = sp_idx[j][1];
      cache.value[2 * j] = sp_val[j][0];
      cache.value[2 * j + 1] = sp_val[j][1];
      cache.norm1[j] = norm1[j];
    }
    cache.max_nnz = max_nnz;
    cache.rows = m;
    cache.cols = n;
  }
};

}  // namespace afmpc::qp::detail
