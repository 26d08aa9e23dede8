#pragma once
// The poor-start test of a warm start that reuses the kept factorisation (Hessian::unchanged).
//
// A warm start re-adds the previous final active set S and then drops the constraints of S whose
// multipliers at the new QP are negative, one at a time; each addition and drop is O(q n) work.
// It pays only when S is (nearly) the new optimal set. A constraint of the new optimal set is,
// but for coupling, violated at the new unconstrained minimiser x0 = -H^-1 f (a constraint met
// by x0 and still active at the optimum needs another active constraint to push x there); a
// constraint of S that x0 meets is one the start will most likely have to drop again. So S is a
// good start when x0 violates every inequality of it. Otherwise the solve starts from an empty
// set: with the kept factors when x0 is feasible (then x0 is the answer, and one scan proves it),
// else as a cold solve (split into blocks when that pays), which then costs what a cold solve
// costs plus this test (x0 from the kept factors, and |S| products with the normals).
#include <cstdint>

#include "afmpc/qp/problem.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

// x0 = -L^-T (L^-1 f) from the whole H's kept factors (n = 9 unrolled).
void unconstrained_minimiser(const FactorView& factors, int n, const Scalar* f, Scalar* x0) noexcept;

// What the test makes of the warm-start set warm.start_* at x0.
enum class WarmStartVerdict : std::uint8_t {
  keep,            // x0 violates every inequality of the set: start from it
  nothing_to_add,  // x0 meets one of them but is feasible: it is the answer, from an empty set
  poor,            // x0 meets one of them and is infeasible: solve cold
};

// The verdict on the warm-start set at x0 (equalities are added in any case and are not tested;
// an infinite side is always met).
WarmStartVerdict judge_warm_set(const Problem& problem, const WarmStartMemory& warm,
                                const Scalar* x0) noexcept;

}  // namespace afmpc::qp::detail
