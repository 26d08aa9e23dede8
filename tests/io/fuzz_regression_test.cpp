// Every input in fuzz/regressions/<target>/ (inputs that once crashed a fuzz target) and in
// fuzz/corpus/<target>/ (the seeds) runs through the fuzz target's own harness in the normal
// test build: each is parsed or rejected with the documented error, never a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

// The harnesses themselves, renamed so the three fit in one executable.
#define LLVMFuzzerTestOneInput fuzz_scenario_one_input
#include "../../fuzz/fuzz_scenario.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_qp_reader_one_input
#include "../../fuzz/fuzz_qp_reader.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_mpc_step_one_input
#include "../../fuzz/fuzz_mpc_step.cpp"
#undef LLVMFuzzerTestOneInput

namespace {

namespace fs = std::filesystem;
using Harness = int (*)(const std::uint8_t*, std::size_t);

/// Runs every file of fuzz/<kind>/<target>/ through `harness`; returns how many ran.
int run_folder(const std::string& kind, const std::string& target, Harness harness) {
  const fs::path dir = fs::path(AFMPC_SOURCE_DIR) / "fuzz" / kind / target;
  int count = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
    ++count;
  }
  return count;
}

TEST(FuzzRegression, ScenarioLoaderInputsAreParsedOrRejected) {
  EXPECT_GT(run_folder("corpus", "scenario", fuzz_scenario_one_input), 0);
  run_folder("regressions", "scenario", fuzz_scenario_one_input);
}

TEST(FuzzRegression, QpReaderInputsAreParsedOrRejected) {
  EXPECT_GT(run_folder("corpus", "qp_reader", fuzz_qp_reader_one_input), 0);
  run_folder("regressions", "qp_reader", fuzz_qp_reader_one_input);
}

TEST(FuzzRegression, MpcStepInputsGiveBoundedCommands) {
  EXPECT_GT(run_folder("corpus", "mpc_step", fuzz_mpc_step_one_input), 0);
  run_folder("regressions", "mpc_step", fuzz_mpc_step_one_input);
}

}  // namespace
