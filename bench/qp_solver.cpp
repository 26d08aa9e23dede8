// QP solver benchmarks on the instance files of tests/data/qp (docs/qp-solver.md):
//  - Cold: every QP from scratch, including the factorisation of H (split into independent
//    blocks where H and A allow it, qp::Settings::decompose; the _whole variants never split).
//  - Warm: each QP from the previous one's active set, Hessian::unchanged when H repeats.
//  - Floor: one in-place Cholesky factorisation of the same H plus the solve with f
//    (the cost of the unconstrained minimiser, the least any method can do).
//  - Hot / evicted: cold or warm as above, each solve timed alone (manual time, so both include one
//    steady_clock read pair); evicted writes a 512 KiB buffer, a cache line at a time, before each
//    solve, so the solver's code, workspace and the QP come from L2/L3 as in a control loop that
//    does other work between steps.
// Each benchmark iteration solves one QP, cycling through the file in order.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/qp/solver.hpp"

namespace {

using afmpc::qp::Problem;

const std::vector<Problem>& instances(const std::string& name) {
  static std::vector<std::pair<std::string, std::vector<Problem>>> cache;
  for (const auto& [n, v] : cache)
    if (n == name) return v;
  cache.emplace_back(name, afmpc::io::read_qp_file(std::filesystem::path(AFMPC_QP_DATA_DIR) / name));
  return cache.back().second;
}

/// Random MPC-shaped QPs with n = 3 Nc (box bounds + two-sided rate rows), seeded.
std::vector<Problem> mpc_shaped(int nc, int count) {
  std::mt19937_64 engine(42);
  const auto uniform = [&](double a, double b) {
    return a + (b - a) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  };
  const int n = 3 * nc;
  std::vector<Problem> out;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = uniform(-1, 1);
  Eigen::MatrixXd H = 1000.0 * (M * M.transpose() / n + 0.05 * Eigen::MatrixXd::Identity(n, n));
  for (int k = 0; k < count; ++k) {
    Problem p = Problem::sized(n, n);
    p.hessian = H;
    for (int i = 0; i < n; ++i) {
      p.gradient[i] = uniform(-2000, 2000);
      const double umax = i % 3 == 2 ? 0.07 : 0.42;
      p.variable_lower[i] = -umax;
      p.variable_upper[i] = umax;
      p.constraint_matrix(i, i) = 1.0;
      if (i >= 3) p.constraint_matrix(i, i - 3) = -1.0;
      const double du = i % 3 == 2 ? 0.05 : 0.3;
      const double prev = i < 3 ? uniform(-umax, umax) : 0.0;
      p.constraint_lower[i] = prev - du;
      p.constraint_upper[i] = prev + du;
    }
    out.push_back(std::move(p));
  }
  return out;
}

void run_cold(benchmark::State& state, const std::vector<Problem>& qps, bool decompose = true) {
  afmpc::qp::Solver solver(qps[0].num_variables(), qps[0].num_constraints(),
                           afmpc::qp::Settings{.decompose = decompose});
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(qps[k]));
    k = k + 1 == qps.size() ? 0 : k + 1;
  }
}

void run_warm(benchmark::State& state, const std::vector<Problem>& qps) {
  afmpc::qp::Solver solver(qps[0].num_variables(), qps[0].num_constraints());
  std::vector<char> same(qps.size(), 0);
  for (std::size_t k = 1; k < qps.size(); ++k) same[k] = qps[k].hessian == qps[k - 1].hessian;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto start = k == 0 ? afmpc::qp::Start::cold : afmpc::qp::Start::warm;
    const auto hessian = same[k] ? afmpc::qp::Hessian::unchanged : afmpc::qp::Hessian::changed;
    benchmark::DoNotOptimize(solver.solve(qps[k], start, hessian));
    k = k + 1 == qps.size() ? 0 : k + 1;
  }
}

// Writes one byte per 64-byte line of a 512 KiB buffer (larger than L1 and most L2s).
void evict_caches() {
  static std::vector<unsigned char> buffer(512 * 1024);
  for (std::size_t i = 0; i < buffer.size(); i += 64) buffer[i] = static_cast<unsigned char>(buffer[i] + 1);
  benchmark::ClobberMemory();
}

void run_timed(benchmark::State& state, const std::vector<Problem>& qps, bool warm, bool evict) {
  afmpc::qp::Solver solver(qps[0].num_variables(), qps[0].num_constraints());
  std::vector<char> same(qps.size(), 0);
  for (std::size_t k = 1; k < qps.size(); ++k) same[k] = qps[k].hessian == qps[k - 1].hessian;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto start = warm && k > 0 ? afmpc::qp::Start::warm : afmpc::qp::Start::cold;
    const auto hessian = warm && same[k] ? afmpc::qp::Hessian::unchanged : afmpc::qp::Hessian::changed;
    if (evict) evict_caches();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(solver.solve(qps[k], start, hessian));
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    k = k + 1 == qps.size() ? 0 : k + 1;
  }
}

void run_floor(benchmark::State& state, const std::vector<Problem>& qps) {
  const int n = qps[0].num_variables();
  Eigen::MatrixXd work(n, n);
  Eigen::VectorXd x(n);
  std::size_t k = 0;
  for (auto _ : state) {
    work = qps[k].hessian;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(work);  // in place
    x = -qps[k].gradient;
    llt.solveInPlace(x);
    benchmark::DoNotOptimize(x.data());
    k = k + 1 == qps.size() ? 0 : k + 1;
  }
}

void BM_Cold_rand_Np3(benchmark::State& s) { run_cold(s, instances("rand_Np3.qps")); }
void BM_Cold_rand_Np10(benchmark::State& s) { run_cold(s, instances("rand_Np10.qps")); }
void BM_Cold_rand_Np20(benchmark::State& s) { run_cold(s, instances("rand_Np20.qps")); }
void BM_Cold_rand_Np3_whole(benchmark::State& s) { run_cold(s, instances("rand_Np3.qps"), false); }
void BM_Cold_rand_Np10_whole(benchmark::State& s) { run_cold(s, instances("rand_Np10.qps"), false); }
void BM_Cold_rand_Np20_whole(benchmark::State& s) { run_cold(s, instances("rand_Np20.qps"), false); }
void BM_Warm_cl_Np10(benchmark::State& s) { run_warm(s, instances("cl_Np10.qps")); }
void BM_Warm_cl_Np20(benchmark::State& s) { run_warm(s, instances("cl_Np20.qps")); }
void BM_Cold_cl_Np10(benchmark::State& s) { run_cold(s, instances("cl_Np10.qps")); }
void BM_Floor_rand_Np10(benchmark::State& s) { run_floor(s, instances("rand_Np10.qps")); }
void BM_Floor_cl_Np10(benchmark::State& s) { run_floor(s, instances("cl_Np10.qps")); }
void BM_Cold_mpc_n30(benchmark::State& s) {
  static const auto qps = mpc_shaped(10, 200);
  run_cold(s, qps);
}
void BM_Floor_mpc_n30(benchmark::State& s) {
  static const auto qps = mpc_shaped(10, 200);
  run_floor(s, qps);
}

// Hot against evicted caches, each solve timed alone.
#define AFMPC_HOT_EVICTED(name, file, warm)                                                    \
  void BM_##name##_hot(benchmark::State& s) { run_timed(s, instances(file), warm, false); }    \
  void BM_##name##_evicted(benchmark::State& s) { run_timed(s, instances(file), warm, true); } \
  BENCHMARK(BM_##name##_hot)->UseManualTime();                                                 \
  BENCHMARK(BM_##name##_evicted)->UseManualTime();
AFMPC_HOT_EVICTED(Cold_rand_Np3, "rand_Np3.qps", false)
AFMPC_HOT_EVICTED(Cold_rand_Np10, "rand_Np10.qps", false)
AFMPC_HOT_EVICTED(Cold_rand_Np20, "rand_Np20.qps", false)
AFMPC_HOT_EVICTED(Cold_cl_Np10, "cl_Np10.qps", false)
AFMPC_HOT_EVICTED(Warm_rand_Np3, "rand_Np3.qps", true)
AFMPC_HOT_EVICTED(Warm_cl_Np10, "cl_Np10.qps", true)
AFMPC_HOT_EVICTED(Warm_cl_Np20, "cl_Np20.qps", true)

BENCHMARK(BM_Cold_rand_Np3);
BENCHMARK(BM_Cold_rand_Np10);
BENCHMARK(BM_Cold_rand_Np20);
BENCHMARK(BM_Cold_rand_Np3_whole);
BENCHMARK(BM_Cold_rand_Np10_whole);
BENCHMARK(BM_Cold_rand_Np20_whole);
BENCHMARK(BM_Warm_cl_Np10);
BENCHMARK(BM_Warm_cl_Np20);
BENCHMARK(BM_Cold_cl_Np10);
BENCHMARK(BM_Floor_rand_Np10);
BENCHMARK(BM_Floor_cl_Np10);
BENCHMARK(BM_Cold_mpc_n30);
BENCHMARK(BM_Floor_mpc_n30);

}  // namespace

BENCHMARK_MAIN();
