#include "qp_command.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/qp/solver.hpp"
#include "code_evictor.hpp"

namespace afmpc::cli {

namespace {

struct BenchOptions {
  std::string file;
  bool cold = false;
  bool warm = false;
  int reps = 1;
  bool whole = false;
  int evict_kib = 0;
  int evict_code_kib = 0;
  std::string solutions;
};

// Writes one byte per 64-byte line of `buffer`, so that the solver's code, workspace and QP are
// pushed out of the private caches as by the other work of a control step.
void evict_caches(std::vector<unsigned char>& buffer) {
  for (std::size_t i = 0; i < buffer.size(); i += 64) buffer[i] = static_cast<unsigned char>(buffer[i] + 1);
  asm volatile("" : : "r"(buffer.data()) : "memory");
}

double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const auto index = static_cast<std::size_t>(std::lround(q * static_cast<double>(samples.size() - 1)));
  return samples[std::min(index, samples.size() - 1)];
}

void run_bench(const BenchOptions& o) {
  std::vector<qp::Problem> problems;
  try {
    problems = io::read_qp_file(o.file);
  } catch (const io::QpFormatError& e) {
    std::fprintf(stderr, "afmpc qp bench: %s\n", e.what());
    throw CLI::RuntimeError(2);
  }
  if (problems.empty()) {
    std::fprintf(stderr, "afmpc qp bench: %s: no QP records\n", o.file.c_str());
    throw CLI::RuntimeError(2);
  }
  int max_n = 1;
  int max_m = 0;
  for (const auto& p : problems) {
    max_n = std::max(max_n, p.num_variables());
    max_m = std::max(max_m, p.num_constraints());
  }
  if (max_n > qp::kMaxVariables || max_m > qp::kMaxConstraints) {
    std::fprintf(stderr, "afmpc qp bench: %s: sizes n = %d, m = %d exceed the solver capacity (%d, %d)\n",
                 o.file.c_str(), max_n, max_m, qp::kMaxVariables, qp::kMaxConstraints);
    throw CLI::RuntimeError(2);
  }
  const bool warm = o.warm;
  // Hessian::unchanged where H equals the previous H exactly (decided outside the timing).
  std::vector<char> same_h(problems.size(), 0);
  for (std::size_t k = 1; k < problems.size(); ++k) {
    same_h[k] = problems[k].hessian.rows() == problems[k - 1].hessian.rows() &&
                problems[k].hessian == problems[k - 1].hessian;
  }
  qp::Solver solver(max_n, max_m, qp::Settings{.decompose = !o.whole});
  std::vector<double> samples_us;
  samples_us.reserve(problems.size() * static_cast<std::size_t>(o.reps));
  std::vector<qp::Result> first_rep(problems.size());
  std::vector<unsigned char> evict_buffer(static_cast<std::size_t>(o.evict_kib) * 1024);
  std::unique_ptr<CodeEvictor> code_evictor;
  if (o.evict_code_kib > 0) {
    try {
      code_evictor = std::make_unique<CodeEvictor>(o.evict_code_kib);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "afmpc qp bench: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  }
  for (int rep = 0; rep < o.reps; ++rep) {
    solver.reset_warm_start();
    for (std::size_t k = 0; k < problems.size(); ++k) {
      const qp::Start start = warm && k > 0 ? qp::Start::warm : qp::Start::cold;
      const qp::Hessian hessian = warm && same_h[k] ? qp::Hessian::unchanged : qp::Hessian::changed;
      if (o.evict_kib > 0) evict_caches(evict_buffer);
      if (code_evictor) code_evictor->run();
      const auto t0 = std::chrono::steady_clock::now();
      solver.solve(problems[k], start, hessian);
      const auto t1 = std::chrono::steady_clock::now();
      samples_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (rep == 0) first_rep[k] = solver.result();
    }
  }
  std::array<int, 5> counts{};
  std::array<int, 5> warm_starts{};  // by qp::WarmStartOutcome
  double worst_kkt = 0.0;
  long iterations = 0;
  int max_iterations = 0;
  long blocks = 0;
  int max_blocks = 0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const auto& r = first_rep[k];
    ++counts[static_cast<std::size_t>(r.status)];
    ++warm_starts[static_cast<std::size_t>(r.warm_start)];
    iterations += r.iterations;
    max_iterations = std::max(max_iterations, r.iterations);
    blocks += r.blocks;
    max_blocks = std::max(max_blocks, r.blocks);
    if (r.status == qp::Status::optimal)
      worst_kkt = std::max(worst_kkt, qp::kkt_residuals(problems[k], r).worst());
  }
  std::printf("file: %s (%zu QPs, n <= %d, m <= %d)\n", o.file.c_str(), problems.size(), max_n, max_m);
  std::printf("mode: %s%s, reps: %d, samples: %zu", warm ? "warm" : "cold (incl. factorisation)",
              o.whole ? ", whole (not split into blocks)" : "", o.reps, samples_us.size());
  if (o.evict_kib > 0) std::printf(", %d KiB written before each solve", o.evict_kib);
  if (o.evict_code_kib > 0) std::printf(", %d KiB of other code run before each solve", o.evict_code_kib);
  std::printf("\n");
  std::printf("time per solve [us]: median %.3f  p99 %.3f  max %.3f\n", percentile(samples_us, 0.5),
              percentile(samples_us, 0.99), percentile(samples_us, 1.0));
  // Each QP's fastest repetition, averaged over the file: interference (another process, an
  // interrupt) only ever adds time, so this is the steadiest figure for comparing two builds on
  // a shared machine (with --reps >= 10). The median and p99 above are the figures of record.
  double best_sum = 0.0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    double best = samples_us[k];
    for (int rep = 1; rep < o.reps; ++rep)
      best = std::min(best, samples_us[static_cast<std::size_t>(rep) * problems.size() + k]);
    best_sum += best;
  }
  std::printf("fastest repetition per QP [us]: mean %.3f\n", best_sum / static_cast<double>(problems.size()));
  std::printf("iterations: mean %.2f  max %d\n",
              static_cast<double>(iterations) / static_cast<double>(problems.size()), max_iterations);
  std::printf("blocks: mean %.2f  max %d\n",
              static_cast<double>(blocks) / static_cast<double>(problems.size()), max_blocks);
  if (warm) {
    const auto count = [&](qp::WarmStartOutcome outcome) {
      return warm_starts[static_cast<std::size_t>(outcome)];
    };
    std::printf("warm starts: kept %d, declined unsettled %d, declined poor start %d, unconstrained %d\n",
                count(qp::WarmStartOutcome::kept), count(qp::WarmStartOutcome::unsettled),
                count(qp::WarmStartOutcome::poor_start), count(qp::WarmStartOutcome::unconstrained));
  }
  std::printf("status:");
  for (std::size_t s = 0; s < counts.size(); ++s) {
    if (counts[s] > 0) std::printf(" %s %d", qp::to_string(static_cast<qp::Status>(s)), counts[s]);
  }
  std::printf("\nworst KKT residual (optimal results): %.3g\n", worst_kkt);

  if (!o.solutions.empty()) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(o.solutions.c_str(), "w"), &std::fclose);
    if (!out) {
      std::fprintf(stderr, "afmpc qp bench: %s: cannot open file for writing\n", o.solutions.c_str());
      throw CLI::RuntimeError(2);
    }
    for (const auto& r : first_rep) {
      std::fprintf(out.get(), "%s %d", qp::to_string(r.status), r.iterations);
      for (int i = 0; i < r.x.size(); ++i) std::fprintf(out.get(), " %.17g", r.x[i]);
      std::fprintf(out.get(), "\n");
    }
  }
}

}  // namespace

void add_qp_commands(CLI::App& app) {
  auto* qp_cmd = app.add_subcommand("qp", "QP solver tools");
  qp_cmd->require_subcommand(1);
  auto options = std::make_shared<BenchOptions>();
  auto* bench = qp_cmd->add_subcommand("bench", "Time the QP solver on every QP of a qpset file");
  bench->add_option("FILE", options->file, "qpset v1 file (docs/qp-format.md)")->required();
  auto* cold = bench->add_flag("--cold", options->cold, "solve every QP cold, factorising H (default)");
  bench->add_flag("--warm", options->warm, "solve each QP from the previous one's active set")
      ->excludes(cold);
  bench->add_option("--reps", options->reps, "repetitions of the whole file")->check(CLI::Range(1, 1000000));
  bench->add_flag("--whole", options->whole,
                  "solve every QP as one block (qp::Settings::decompose = false), never split");
  bench
      ->add_option("--evict", options->evict_kib,
                   "write this many KiB of other memory before each solve (cold caches), 0: none")
      ->check(CLI::Range(0, 1 << 20));
  bench
      ->add_option("--evict-code", options->evict_code_kib,
                   "run this many KiB of other code before each solve (cold instruction caches), 0: none")
      ->check(CLI::Range(0, 1 << 16));
  bench->add_option("--solutions", options->solutions, "write status, iterations and x of each QP here");
  bench->callback([options]() { run_bench(*options); });
}

}  // namespace afmpc::cli
