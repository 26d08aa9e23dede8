#pragma once
// The two tests a warm start that reuses the kept factorisation (Hessian::unchanged) passes before
// it is taken (docs/qp-solver.md, "Warm start"): the sets settle, and the new unconstrained
// minimiser does not meet half of the set. Such a solve is never split into blocks, so a poor
// start costs it more than a cold (split) solve; with H refactorised, a warm solve is split too.
//
// A warm start re-adds the previous final active set S and then drops the constraints of S whose
// multipliers at the new QP are negative, one at a time; each addition and drop is O(q n) work.
// It pays only when S is (nearly) the new optimal set. A constraint of the new optimal set is,
// but for coupling, violated at the new unconstrained minimiser x0 = -H^-1 f (a constraint met
// by x0 and still active at the optimum needs another active constraint to push x there); a
// constraint of S that x0 meets is one the start may have to drop again. With coupled
// constraints, though, many stay active although x0 meets them (on drifting sequences of
// block QPs about a quarter of a 13-constraint set), and re-adding them is still far cheaper than
// finding them again. So S is kept unless x0 meets at least half of its inequalities; trimming
// the met ones off S was measured worse than both (docs/qp-solver.md, "Warm start"). A declined
// set starts the solve from an empty set: with the kept factors when x0 is feasible (then x0 is
// the answer, and one scan proves it), else as a cold solve (split into blocks when that pays),
// which then costs what a cold solve costs plus this test (x0 from the kept factors, and |S|
// products with the normals).
#include <cstdint>

#include "afmpc/qp/problem.hpp"
#include "solve_types.hpp"

namespace afmpc::qp::detail {

// Whether the final active sets settle: |S delta S'| <= max(kSettledChanges, |S| / 2) for the
// last final set S (warm.final_*) and the one before it S' (warm.start_*, copied_size entries;
// true when S' is not known). A set that changed by more than half at the last QP is taken to
// change as much at the next: re-adding it and dropping the wrong half costs more than finding
// the new set cold. A change of one or two constraints (a closed loop's transient releasing its
// bounds one by one) keeps the warm start: there the old set is still the better start.
// This is the first test of a warm start that reuses the factors: O(|S| + |S'|) with warm.mark.
inline constexpr int kSettledChanges = 2;
bool active_set_settled(WarmStartMemory& warm) noexcept;

// x0 = -L^-T (L^-1 f) from the whole H's kept factors (n = 9 unrolled).
void unconstrained_minimiser(const FactorView& factors, int n, const Scalar* f, Scalar* x0) noexcept;

// What the test makes of the warm-start set warm.start_* at x0.
enum class WarmStartVerdict : std::uint8_t {
  keep,            // x0 meets fewer than half the set's inequalities: start from the whole set
  nothing_to_add,  // x0 meets at least half of them but is feasible: it is the answer, from an empty set
  poor,            // x0 meets at least half of them and is infeasible: solve cold
};

struct WarmStartJudgement {
  WarmStartVerdict verdict;
  int met;  // inequalities of the set that x0 meets
};

// The verdict on the warm-start set at x0; warm.start_size is set to 0 unless the set is kept
// (equalities are added in any case and are not counted; an infinite side is always met).
WarmStartJudgement judge_warm_set(const Problem& problem, WarmStartMemory& warm, const Scalar* x0) noexcept;

}  // namespace afmpc::qp::detail
