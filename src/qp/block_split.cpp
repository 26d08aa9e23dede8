#include "block_split.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "block_kernel.hpp"
#include "constraints.hpp"
#include "dense_kernels.hpp"
#include "factorization.hpp"

namespace afmpc::qp::detail {

namespace {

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

// Connected components of a graph on n <= 64 nodes given as neighbour masks (g[i] has bit k when
// i and k are coupled): component of each node, numbered in the order of their lowest node.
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

void BlockSplit::size(int max_n, int max_m) {
  max_n_ = max_n;
  const auto n = static_cast<std::size_t>(max_n);
  const auto m_sz = static_cast<std::size_t>(max_m);
  block_warm_constraint_.assign(n + 1, 0);
  block_warm_side_.assign(n + 1, 0);
  mask_a_.assign(m_sz * n, 0.0);
  row_mask_.assign(m_sz + 1, 0);
  block_of_.assign(n, 0);
  row_block_.assign(m_sz + 1, 0);
  block_variables_.assign(n, 0);
  block_rows_.assign(m_sz + 1, 0);
  local_index_.assign(n + m_sz, 0);
  block_h_.assign(n * n, 0.0);
  block_j0_.assign(n * n, 0.0);
  block_bound_norm2_.assign(n, 0.0);
  split_a_.assign(m_sz * n, 0.0);
  split_index_.assign(2 * m_sz + 2, 0);
  split_value_.assign(2 * m_sz + 2, 0.0);
  split_norm1_.assign(m_sz + 1, 0.0);
  for (auto* v : {&block_f_, &block_lb_, &block_ub_}) v->assign(n, 0.0);
  for (auto* v : {&block_la_, &block_ua_}) v->assign(m_sz + 1, 0.0);
}

bool BlockSplit::split_pays(int n, int m, int blocks) const noexcept {
  // A QP of a size with a compile-time kernel is split only into blocks that have one too (the
  // hover model's n = 9 QP into its three n = m = 3 axes): a block on the run-time kernel costs
  // more than the whole QP on the compile-time one.
  if (!has_fixed_size_kernel(n, m)) return true;
  for (int b = 0; b < blocks; ++b) {
    const Extent e = extent(b);
    if (!has_fixed_size_kernel(e.n, e.m)) return false;
  }
  return true;
}

void BlockSplit::assemble_factors(FactorStore& factors, int n) noexcept {
  // H is block diagonal up to the order of its variables, and Cholesky fills in only within a
  // connected component (eliminating a variable couples its neighbours, which are in its
  // component). So L, and L^-1, are the blocks' factors in place, zeros elsewhere: a block's
  // variables keep their relative order, and the other components' zeros add nothing to its
  // entries.
  std::fill_n(factors.j0.begin(), static_cast<std::ptrdiff_t>(n) * n, 0.0);
  std::size_t factor_offset = 0;
  for (int b = 0; b < factors.blocks; ++b) {
    const auto [nb, mb, vars, rows] = extent(b);
    const Real* bj0 = block_j0_.data() + factor_offset;
    const Real* bnorm2 = block_bound_norm2_.data() + var_start_[static_cast<std::size_t>(b)];
    for (int k = 0; k < nb; ++k) {
      const std::ptrdiff_t column = static_cast<std::ptrdiff_t>(vars[k]) * n;
      for (int i = 0; i < nb; ++i) {
        factors.j0[static_cast<std::size_t>(column + vars[i])] = bj0[i + k * nb];
      }
      factors.bound_norm2[static_cast<std::size_t>(vars[k])] = bnorm2[k];
    }
    factor_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(nb);
  }
  factors.blocks = 1;
}

void BlockSplit::unconstrained_minimiser(const FactorStore& factors, const Real* f, Real* x0) const noexcept {
  std::size_t factor_offset = 0;
  Real fb[kMaxVariables];
  Real scratch[kMaxVariables];
  Real xb[kMaxVariables];
  for (int b = 0; b < factors.blocks; ++b) {
    const auto [nb, mb, vars, rows] = extent(b);
    const Real* j0 = block_j0_.data() + factor_offset;
    for (int k = 0; k < nb; ++k) fb[k] = f[vars[k]];
    if (nb == 3) {
      InverseFactors<3>{.j0 = j0, .bound_norm2 = nullptr, .n = 3}.minimiser(fb, scratch, xb);
    } else {
      InverseFactors<0>{.j0 = j0, .bound_norm2 = nullptr, .n = nb}.minimiser(fb, scratch, xb);
    }
    for (int k = 0; k < nb; ++k) x0[vars[k]] = xb[k];
    factor_offset += static_cast<std::size_t>(nb) * static_cast<std::size_t>(nb);
  }
}

bool BlockSplit::h_connects_all(const Real* h, int n, bool& h_same) noexcept {
  // The lower triangle's pattern (the only part of H that is read). A full first column (the
  // fuzzy model's H) already connects every variable.
  const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  const std::uint64_t first_column = nonzero_mask(h, n) | 1;  // a NaN couples
  if (first_column == all) {
    h_connected_ = true;
    h_pattern_n_ = -1;
    return true;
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
  return h_connected_;
}

bool BlockSplit::update_row_masks(const Real* A, int n, int m) noexcept {
  const auto a_bytes = static_cast<std::size_t>(m) * static_cast<std::size_t>(n) * sizeof(Real);
  const bool a_same =
      m == 0 || (mask_rows_ == m && mask_cols_ == n && std::memcmp(A, mask_a_.data(), a_bytes) == 0);
  if (a_same) return true;
  bool finite = true;
  for (int j = 0; j < m; ++j) {
    std::uint64_t mask = 0;
    for (int k = 0; k < n; ++k) {
      const Real a = A[j + k * m];
      mask |= static_cast<std::uint64_t>(a != 0.0 ? 1 : 0) << k;
      finite &= std::isfinite(a);
    }
    row_mask_[static_cast<std::size_t>(j)] = mask;
  }
  std::memcpy(mask_a_.data(), A, a_bytes);
  mask_rows_ = m;
  mask_cols_ = n;
  a_finite_ = finite;
  return false;
}

int BlockSplit::find_blocks(const Problem& problem) noexcept {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  bool h_same = false;  // the coupling pattern of H is the one the layout was built from
  if (h_connects_all(problem.hessian.data(), n, h_same)) return 1;
  const Real* A = problem.constraint_matrix.data();
  const bool a_same = update_row_masks(A, n, m);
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

BlockSplit::Extent BlockSplit::extent(int block) const noexcept {
  const auto b = static_cast<std::size_t>(block);
  return Extent{var_start_[b + 1] - var_start_[b], row_start_[b + 1] - row_start_[b],
                block_variables_.data() + var_start_[b], block_rows_.data() + row_start_[b]};
}

void BlockSplit::build_layout(const Real* A, int n, int m, int blocks) noexcept {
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
    Real* ab = split_a_.data() + a_offset;
    for (int kk = 0; kk < nb; ++kk) {
      const Real* ak = A + static_cast<std::ptrdiff_t>(vars[kk]) * m;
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

void BlockSplit::copy_block(const Problem& problem, const Extent& e) noexcept {
  const auto [nb, mb, vars, rows] = e;
  const int n = problem.num_variables();
  const Real* h = problem.hessian.data();
  for (int k = 0; k < nb; ++k) {
    const Real* hk = h + static_cast<std::ptrdiff_t>(vars[k]) * n;
    Real* hb = block_h_.data() + static_cast<std::ptrdiff_t>(k) * nb;
    for (int i = 0; i < nb; ++i) hb[i] = hk[vars[i]];
  }
  for (int k = 0; k < nb; ++k) {
    block_f_[static_cast<std::size_t>(k)] = problem.gradient[vars[k]];
    block_lb_[static_cast<std::size_t>(k)] = problem.variable_lower[vars[k]];
    block_ub_[static_cast<std::size_t>(k)] = problem.variable_upper[vars[k]];
  }
  for (int j = 0; j < mb; ++j) {
    block_la_[static_cast<std::size_t>(j)] = problem.constraint_lower[rows[j]];
    block_ua_[static_cast<std::size_t>(j)] = problem.constraint_upper[rows[j]];
  }
}

int BlockSplit::block_warm_set(const WarmStartMemory& warm, int b, int nb, int n) noexcept {
  int count = 0;
  for (int i = 0; i < warm.start_size; ++i) {
    const int c = warm.start_constraint[static_cast<std::size_t>(i)];
    const bool mine = c < n ? block_of_[static_cast<std::size_t>(c)] == b
                            : row_block_[static_cast<std::size_t>(c - n)] == b;
    if (!mine) continue;
    block_warm_constraint_[static_cast<std::size_t>(count)] =
        c < n ? local_index_[static_cast<std::size_t>(c)]
              : nb + local_index_[static_cast<std::size_t>(max_n_ + c - n)];
    block_warm_side_[static_cast<std::size_t>(count)] = warm.start_side[static_cast<std::size_t>(i)];
    ++count;
  }
  return count;
}

Status BlockSplit::solve(const Problem& problem, int blocks, int cap, KernelContext& ctx,
                         FactorStore& factors) noexcept {
  static_assert(Status::optimal < Status::iteration_limit &&
                    Status::iteration_limit < Status::primal_infeasible &&
                    Status::primal_infeasible < Status::not_positive_definite &&
                    Status::not_positive_definite < Status::invalid_problem,
                "Status is ordered by severity");
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  clear_result<0, 0>(ctx.result, ctx.warm, n, m);
  ctx.result.blocks = blocks;
  Status status = Status::optimal;
  bool factors_ok = true;
  std::size_t factor_offset = 0;
  std::size_t a_offset = 0;
  for (int b = 0; b < blocks; ++b) {
    const auto bs = static_cast<std::size_t>(b);
    const Extent e = extent(b);
    copy_block(problem, e);
    const auto r0 = static_cast<std::size_t>(row_start_[bs]);
    const RowAnalysis rows{split_index_.data() + 2 * r0, split_value_.data() + 2 * r0,
                           split_norm1_.data() + r0, block_max_nnz_[bs]};
    KernelTask task;
    task.qp = ProblemView{e.n,
                          e.m,
                          block_h_.data(),
                          block_f_.data(),
                          split_a_.data() + a_offset,
                          block_lb_.data(),
                          block_ub_.data(),
                          block_la_.data(),
                          block_ua_.data()};
    task.variable = e.variables;
    task.row = e.rows;
    task.total_n = n;
    task.factors = FactorView{block_j0_.data() + factor_offset, block_bound_norm2_.data() + var_start_[bs]};
    task.refactor = true;
    task.warm_constraint = block_warm_constraint_.data();
    task.warm_side = block_warm_side_.data();
    task.warm_size = block_warm_set(ctx.warm, b, e.n, n);
    task.max_iterations = cap - ctx.result.iterations;
    task.rows = &rows;
    status = std::max(status, run_block_kernel(task, ctx));  // the worse of the two
    factors_ok = factors_ok && task.factor_ok;
    factor_offset += static_cast<std::size_t>(e.n) * static_cast<std::size_t>(e.n);
    a_offset += static_cast<std::size_t>(e.n) * static_cast<std::size_t>(e.m);
  }
  // The blocks' factors are kept; a solve with Hessian::unchanged is solved whole and assembles
  // the whole H's factors from them (assemble_factors).
  factors.n = factors_ok ? n : -1;
  factors.blocks = blocks;
  return status;
}

}  // namespace afmpc::qp::detail
