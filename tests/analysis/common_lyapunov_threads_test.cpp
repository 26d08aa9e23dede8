// common_lyapunov from several threads at once (the Python module's certify releases the GIL).
// Unserialised, concurrent SDPA solves corrupt each other (SDPA is not re-entrant) and may end
// the process through SDPA's rError, which calls exit(0), with std::cout silenced; so the
// concurrent part runs in a child process that must reach its own exit code.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <vector>

#include "afmpc/analysis/common_lyapunov.hpp"

namespace afmpc {
namespace {

constexpr int kAllAgreed = 42;

/// 8 threads solve the pair 5 times each; exits kAllAgreed when std::cout has its buffer back and
/// every answer is `alone`'s bit for bit, 1 otherwise.
[[noreturn]] void solve_concurrently(const Eigen::MatrixXd& a1, const Eigen::MatrixXd& a2,
                                     const CommonLyapunovResult& alone) {
  std::streambuf* const before = std::cout.rdbuf();
  std::vector<CommonLyapunovResult> results(8);
  std::vector<std::thread> threads;
  for (CommonLyapunovResult& r : results)
    threads.emplace_back([&] {
      for (int i = 0; i < 5; ++i) r = common_lyapunov({a1, a2});
    });
  for (std::thread& t : threads) t.join();
  bool same = std::cout.rdbuf() == before;  // interleaved swaps would leave it on a dead null buffer
  for (const CommonLyapunovResult& r : results)
    same = same && r.status == alone.status && r.margin == alone.margin && r.p == alone.p;
  std::exit(same ? kAllAgreed : 1);
}

TEST(CommonLyapunovThreadsDeathTest, ConcurrentSolvesRestoreStdoutAndAgreeWithOneThread) {
  // GIVEN a stable pair and its single-threaded answer
  Eigen::MatrixXd a1(2, 2), a2(2, 2);
  a1 << 0.6, 0.8, 0.0, 0.6;
  a2 << 0.3, -0.5, 0.0, 0.3;
  const CommonLyapunovResult alone = common_lyapunov({a1, a2});
  ASSERT_TRUE(alone.feasible());
  // WHEN 8 threads solve it concurrently (in a child process)
  // THEN the child ends with kAllAgreed: not ended early by SDPA, std::cout restored, same answers
  EXPECT_EXIT(solve_concurrently(a1, a2, alone), ::testing::ExitedWithCode(kAllAgreed), "");
}

}  // namespace
}  // namespace afmpc
