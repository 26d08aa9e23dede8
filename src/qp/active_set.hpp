#pragma once
// The active set of the dual method and its factors, in the "partial J" form.
//
// GI keep J = L^-T Q and R with J' N_active = [R; 0] (GI §3, eq. 3.2). In w = L'x space, where
// the Hessian is I and a normal n becomes m = L^-1 n, only the active part is kept here:
//   Q1 (n x q, orthonormal columns), R (q x q upper triangular) with [m_1 .. m_q] = Q1 R,
//   J1 = L^-T Q1 (x space).
// GI use J2 only through J2 J2' n = L^-T (m - Q1 Q1' m), so adding a constraint is one
// Gram-Schmidt step (direction, then append) and removing one re-triangularises R with Givens
// rotations (remove, GI §4.2). All matrices are column-major with leading dimension n.
#include <cmath>
#include <cstdint>

#include "constraints.hpp"
#include "dense_kernels.hpp"

namespace afmpc::qp::detail {

// The arrays of the active set (in the kernel's Workspace).
struct ActiveSetArrays {
  Scalar* Q;        // Q1, columns 0..q-1
  Scalar* J1;       // J1 = L^-T Q1, same columns
  Scalar* R;        // R, columns 0..q-1
  Scalar* rinv;     // 1 / R_ii
  int* act;         // constraint at each active position
  std::int8_t* sd;  // its side
  Scalar* bA;       // its b
  Scalar* u;        // its multiplier (GI's u, >= 0 for an inequality)
  Scalar* d;        // d1 = J1' n of the last direction
  Scalar* zw;       // zw = m - Q1 d1 of the last direction
  // j1_row2[i] = ||J1(i, :)||^2 = ||J1' e_i||^2 and, for sparse rows, j1_rowdot2[j] =
  // ||J1' a_j||^2 from row j's two non-zero columns: the ||J1' n||^2 of every candidate.
  Scalar* j1_row2;
  Scalar* j1_rowdot2;
  Scalar* arow;  // scratch: a dense row of A
};

template <int N, int M>
struct ActiveSet : ActiveSetArrays {
  ActiveSet(ActiveSetArrays arrays, Constraints<N, M>& constraints, Scalar dependency_tol) noexcept
      : ActiveSetArrays(arrays),
        n(constraints.n),
        m(constraints.m),
        cons(constraints),
        dependency_tolerance(dependency_tol) {}

  int n;
  int m;
  Constraints<N, M>& cons;  // its pos and pen mark the active constraints
  Scalar dependency_tolerance;
  int q = 0;  // active constraints

  void reset() noexcept {
    q = 0;
    for (int i = 0; i < n; ++i) j1_row2[i] = 0.0;
    for (int j = 0; j < m; ++j) j1_rowdot2[j] = 0.0;
  }

  // Direction of a candidate with normal nr and w-space normal mw = L^-1 n, ||mw||^2 = nh (one
  // classical Gram-Schmidt step):
  //   d1 = Q1' m = J1' n,   zw = m - Q1 d1  (L^-T zw = J2 J2' n),   returns ||zw||^2 = ||J2' n||^2.
  // d1 is read from J1's rows (it does not wait for m), zw needs m.
  // Classical Gram-Schmidt loses orthogonality in proportion to ||m|| / ||zw||, so zw is
  // projected once more, and the coefficients added to d1, when ||zw||^2 < ||m||^2 / 10 (the
  // kappa criterion; two passes suffice: Giraud, Langou, Rozloznik, Comput. Math. Appl. 50 (2005)
  // 1069-1075). `dependent` is GI's "z = 0" case: ||J2' n|| <= dependency_tolerance ||J' n||.
  Scalar direction(const Normal& nr, const Scalar* mw, Scalar nh, bool& dependent) noexcept {
    constexpr Scalar kReorthogonalise = 0.1;
    if (nr.kind == Normal::bound) {
      for (int j = 0; j < q; ++j) d[j] = nr.p0 * J1[nr.i0 + j * n];
    } else if (nr.kind == Normal::sparse) {
      for (int j = 0; j < q; ++j) d[j] = nr.p0 * J1[nr.i0 + j * n] + nr.p1 * J1[nr.i1 + j * n];
    } else {
      for (int j = 0; j < q; ++j) d[j] = dot<N>(J1 + j * n, nr.values, n);
    }
    copy<N>(mw, zw, n);
    for (int j = 0; j < q; ++j) axpy<N>(-d[j], Q + j * n, zw, n);
    if (q >= n) {
      dependent = true;
      return 0.0;
    }
    Scalar d2 = dot<N>(zw, zw, n);
    if (q > 0 && d2 <= kReorthogonalise * nh) {
      for (int j = 0; j < q; ++j) {
        const Scalar c = dot<N>(Q + j * n, zw, n);
        d[j] += c;
        axpy<N>(-c, Q + j * n, zw, n);
      }
      d2 = dot<N>(zw, zw, n);
    }
    const Scalar tol = dependency_tolerance;
    dependent = !(d2 > tol * tol * nh);
    return d2;
  }

  // Append constraint c on `side` with right-hand side b, using the last direction (d1 in d, zw,
  // ||zw||^2 = d2) and z = L^-T zw: Q1(:, q) = zw / sqrt(d2), J1(:, q) = z / sqrt(d2),
  // R(:, q) = [d1; sqrt(d2)].
  AFMPC_QP_ALWAYS_INLINE void append(int c, int side, Scalar b, Scalar multiplier, Scalar d2,
                                     const Scalar* z) noexcept {
    const Scalar hd = std::sqrt(d2);
    const Scalar ihd = 1.0 / hd;
    scale_copy<N>(ihd, zw, Q + q * n, n);
    scale_copy<N>(ihd, z, J1 + q * n, n);
    add_j1_column(q);
    Scalar* rc = R + q * n;
    for (int i = 0; i < q; ++i) rc[i] = d[i];
    rc[q] = hd;
    rinv[q] = ihd;
    act[q] = c;
    sd[q] = static_cast<std::int8_t>(side);
    bA[q] = b;
    u[q] = multiplier;
    cons.pos[c] = q;
    cons.pen[c] = -kInf;
    ++q;
  }

  // Remove active position k: shift R's columns left, restore triangularity with rotations of
  // rows (k, k+1), ... applied to the columns of Q1 and J1 (GI §4.2); their column q-1 is then
  // discarded.
  AFMPC_QP_ALWAYS_INLINE void remove(int k) noexcept {
    cons.pos[act[k]] = -1;
    cons.pen[act[k]] = 0.0;
    for (int c = k; c + 1 < q; ++c) {
      Scalar* dst = R + c * n;
      const Scalar* src = R + (c + 1) * n;
      for (int i = 0; i <= c + 1; ++i) dst[i] = src[i];
      act[c] = act[c + 1];
      sd[c] = sd[c + 1];
      bA[c] = bA[c + 1];
      u[c] = u[c + 1];
      cons.pos[act[c]] = c;
    }
    --q;
    for (int c = k; c < q; ++c) {
      const Scalar a = R[c + c * n];
      const Scalar bb = R[c + 1 + c * n];
      if (bb == 0.0) continue;
      const Scalar hh = std::sqrt(a * a + bb * bb);
      const Scalar ih = 1.0 / hh;
      const Scalar cs = a * ih;
      const Scalar sn = bb * ih;
      R[c + c * n] = hh;
      R[c + 1 + c * n] = 0.0;
      for (int col = c + 1; col < q; ++col) {
        Scalar* rc = R + col * n;
        const Scalar ra = rc[c];
        const Scalar rb = rc[c + 1];
        rc[c] = cs * ra + sn * rb;
        rc[c + 1] = cs * rb - sn * ra;
      }
      rotate<N>(cs, sn, Q + c * n, Q + (c + 1) * n, n);
      rotate<N>(cs, sn, J1 + c * n, J1 + (c + 1) * n, n);
    }
    for (int c = k; c < q; ++c) rinv[c] = 1.0 / R[c + c * n];
    recompute_j1_products();
  }

  // out = R^-1 in (first q entries), back substitution by columns.
  void back_solve(const Scalar* in, Scalar* out) const noexcept {
    for (int i = 0; i < q; ++i) out[i] = in[i];
    for (int k = q - 1; k >= 0; --k) {
      const Scalar* rc = R + k * n;
      const Scalar v = out[k] * rinv[k];
      out[k] = v;
      for (int i = 0; i < k; ++i) out[i] -= rc[i] * v;
    }
  }

  // out = R^-T b (forward substitution), the first q entries.
  void forward_solve_b(Scalar* out) const noexcept {
    for (int i = 0; i < q; ++i) {
      const Scalar* rc = R + i * n;
      Scalar s = bA[i];
      for (int k = 0; k < i; ++k) s -= rc[k] * out[k];
      out[i] = s * rinv[i];
    }
  }

 private:
  // Adds column col of J1 to j1_row2 and j1_rowdot2.
  void add_j1_column(int col) noexcept {
    const Scalar* jc = J1 + col * n;
    add_squares<N>(jc, j1_row2, n);
    if (cons.sparse_rows) {
      for (int j = 0; j < m; ++j) {
        const Scalar t =
            jc[cons.sp_idx[j][0]] * cons.sp_val[j][0] + jc[cons.sp_idx[j][1]] * cons.sp_val[j][1];
        j1_rowdot2[j] += t * t;
      }
    } else {
      for (int j = 0; j < m; ++j) {
        for (int k = 0; k < n; ++k) arow[k] = cons.A[j + k * m];
        const Scalar t = dot<N>(jc, arow, n);
        j1_rowdot2[j] += t * t;
      }
    }
  }

  // A removal rotates J1's columns: the products are formed again from the q remaining columns.
  void recompute_j1_products() noexcept {
    for (int i = 0; i < n; ++i) j1_row2[i] = 0.0;
    for (int j = 0; j < m; ++j) j1_rowdot2[j] = 0.0;
    for (int col = 0; col < q; ++col) add_j1_column(col);
  }
};

}  // namespace afmpc::qp::detail
