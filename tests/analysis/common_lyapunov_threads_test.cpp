// common_lyapunov from several threads at once (the Python module's certify releases the GIL):
// SDPA's std::cout silencing is serialised, so std::cout keeps its buffer and every thread gets
// the single-threaded answer.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <iostream>
#include <thread>
#include <vector>

#include "afmpc/analysis/common_lyapunov.hpp"

namespace afmpc {
namespace {

TEST(CommonLyapunovThreads, ConcurrentSolvesRestoreStdoutAndAgreeWithOneThread) {
  // GIVEN a stable pair and std::cout's buffer before any solve
  Eigen::MatrixXd a1(2, 2), a2(2, 2);
  a1 << 0.6, 0.8, 0.0, 0.6;
  a2 << 0.3, -0.5, 0.0, 0.3;
  std::streambuf* const before = std::cout.rdbuf();
  const CommonLyapunovResult alone = common_lyapunov({a1, a2});

  // WHEN 8 threads solve it 5 times each, concurrently
  std::vector<CommonLyapunovResult> results(8);
  std::vector<std::thread> threads;
  for (CommonLyapunovResult& r : results)
    threads.emplace_back([&] {
      for (int i = 0; i < 5; ++i) r = common_lyapunov({a1, a2});
    });
  for (std::thread& t : threads) t.join();

  // THEN std::cout has its own buffer back (interleaved swaps would leave it on a null buffer)
  // and every thread's answer is the single-threaded one, bit for bit
  EXPECT_EQ(std::cout.rdbuf(), before);
  for (const CommonLyapunovResult& r : results) {
    EXPECT_EQ(r.status, alone.status);
    EXPECT_EQ(r.margin, alone.margin);
    EXPECT_EQ(r.p, alone.p);
  }
}

}  // namespace
}  // namespace afmpc
