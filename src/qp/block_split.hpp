#pragma once
// The split of a QP into independent blocks (Settings::decompose).
//
// x_i and x_k are coupled when H_ik != 0 in the lower triangle or a row of A has non-zeros in both
// columns. Each connected component of that graph, with its bounds and the rows that touch it,
// is a QP of its own (a zero row goes with the first block), solved by the same kernel; the
// answers combine: iterations and kept warm-start constraints add up, the cap is on their sum,
// and the status is the most severe of the blocks' (Status is declared in that order).
// H's pattern is scanned on every split attempt (a full first column ends it: one block); the
// rows' patterns and the layout are kept while A is bitwise the same.
// Cholesky fills in only within a component, so the blocks' factors, put in place, are the
// whole H's factors (assemble_factors): a later Hessian::unchanged solve of the whole QP uses them.
#include <array>
#include <cstdint>
#include <vector>

#include "afmpc/qp/problem.hpp"
#include "afmpc/qp/types.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

// The factorisation the solver keeps for Hessian::unchanged: of the whole H (blocks == 1), or
// of the blocks of the last split solve (blocks > 1, in BlockSplit).
struct FactorStore {
  std::vector<Scalar> j0, bound_norm2;
  int n = -1;  // n of the H factorised, -1: none kept
  int blocks = 0;
  [[nodiscard]] FactorView view() noexcept { return {j0.data(), bound_norm2.data()}; }
};

class BlockSplit {
 public:
  void size(int max_n, int max_m);

  // Connected components of the coupling graph; returns their number (1: not split).
  int find_blocks(const Problem& problem) noexcept;
  // Whether solving the found blocks apart is expected to be faster than solving the whole QP.
  [[nodiscard]] bool split_pays(int n, int m, int blocks) const noexcept;
  // Solves the found blocks one after the other into ctx.result (cleared first), from the warm
  // set ctx.warm.start_*, with `cap` iterations in all; keeps their factors in `factors`.
  Status solve(const Problem& problem, int blocks, int cap, KernelContext& ctx,
               FactorStore& factors) noexcept;
  // Puts the kept blocks' factors in place in `factors` (the whole H, unchanged since).
  void assemble_factors(FactorStore& factors, int n) noexcept;
  // x0 = -H^-1 f from the kept blocks' factors (the whole H, unchanged since), block by block.
  void unconstrained_minimiser(const FactorStore& factors, const Real* f, Real* x0) const noexcept;

 private:
  // Block `block` of the layout: its numbers of variables and rows and their indices.
  struct Extent {
    int n;
    int m;
    const int* variables;
    const int* rows;
  };
  [[nodiscard]] Extent extent(int block) const noexcept;
  // Whether H's lower triangle connects all variables; keeps its pattern (h_same: unchanged).
  bool h_connects_all(const Real* h, int n, bool& h_same) noexcept;
  // The rows' non-zero masks, kept while A is bitwise the same; whether they were.
  bool update_row_masks(const Real* A, int n, int m) noexcept;
  void build_layout(const Real* A, int n, int m, int blocks) noexcept;
  // Copies a block's H, f and sides out of the problem.
  void copy_block(const Problem& problem, const Extent& e) noexcept;
  // Block b's constraints of the warm-start set, in order, in local indices; returns their number.
  int block_warm_set(const WarmStartMemory& warm, int b, int nb, int n) noexcept;

  int max_n_ = 0;
  // The pattern of the last H that was not connected, and the row masks of the last A.
  std::array<std::uint64_t, kMaxVariables> h_below_{};  // column k: bits i > k with H_ik != 0
  bool h_connected_ = false;
  int h_pattern_n_ = -1;  // h_below_ holds the pattern of an H of this size that is not connected
  std::vector<Real> mask_a_;
  std::vector<std::uint64_t> row_mask_;
  int mask_rows_ = -1;
  int mask_cols_ = -1;
  bool a_finite_ = true;        // every entry of the kept A (mask_a_) is finite
  std::vector<int> block_of_;   // block of each variable
  std::vector<int> row_block_;  // block of each row (0 for a zero row)
  // The layout, kept while the patterns of H and A and the values of A are the same: variables
  // and rows grouped by block (increasing within a block), each block's rows copied out of A (at
  // offset sum of nb mb of the blocks before) with their analysis (local column indices).
  int layout_blocks_ = 0;
  int layout_n_ = -1;
  int layout_m_ = -1;
  std::array<int, kMaxVariables + 1> var_start_{};
  std::array<int, kMaxVariables + 1> row_start_{};
  std::array<int, kMaxVariables> block_max_nnz_{};
  std::vector<int> block_variables_;
  std::vector<int> block_rows_;
  std::vector<int> local_index_;  // index of a variable (or row, after max_n_) within its block
  std::vector<Real> split_a_;
  std::vector<int> split_index_;
  std::vector<Real> split_value_;
  std::vector<Real> split_norm1_;
  // The blocks' factorisations of the last split solve, block after block (nb x nb each).
  std::vector<Real> block_j0_, block_bound_norm2_;
  // One block's H, f, sides and warm-start set, copied out of the problem.
  std::vector<Real> block_h_, block_f_, block_lb_, block_ub_, block_la_, block_ua_;
  std::vector<int> block_warm_constraint_;
  std::vector<std::int8_t> block_warm_side_;
};

}  // namespace afmpc::qp::detail
