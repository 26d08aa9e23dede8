#pragma once
// One block solve: the dual active-set method on one QP (a block of the problem, or all of it),
// with a kernel compiled for the sizes that have one.
#include "afmpc/qp/types.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

// Whether (n, m) has a compile-time kernel: the default MPC (Nc = 3: n = 9 with 9 rate rows, or
// any m) and one axis of the hover-model MPC (a block of the split default QP: n = m = 3); none
// in a build without them (AFMPC_QP_FIXED_SIZE_KERNELS=0).
bool has_fixed_size_kernel(int n, int m) noexcept;

// Solves task.qp into ctx.result (at the task's indices of the whole problem), factorising H into
// task.factors when task.refactor; records the final active set in ctx.warm.
Status run_block_kernel(KernelTask& task, KernelContext& ctx) noexcept;

}  // namespace afmpc::qp::detail
