// The afmpc binary rejects bad input with exit code 2 and one exact message, writes
// nothing when it rejects, is deterministic, and leaves no partial result file when interrupted.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kCli = AFMPC_CLI_PATH;

using afmpc::cli_test::Outcome;
using afmpc::cli_test::read_text;

/// A fresh scratch folder per test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(kCli.empty()) << "AFMPC_CLI_PATH is empty: the afmpc_cli target was not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("afmpc_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("good.yaml", "name: good\nduration_s: 2\ncontrollers: [pid, do-afmpc]\n");
    write("bad.yaml", "name: bad\nduration_s: -1\ncontrollers: [pid]\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  /// Runs `afmpc <args>` in the scratch folder through the shell; stdout and stderr captured.
  Outcome run(const std::string& args) {
    const std::string command =
        "cd '" + dir_.string() + "' && '" + kCli + "' " + args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    Outcome o;
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = read_text(dir_ / "stdout.txt");
    o.err = read_text(dir_ / "stderr.txt");
    return o;
  }
  fs::path dir_;
};

struct BadCli {
  const char* args;
  const char* expected_stderr;  // the exact text
};

TEST_F(Cli, BadInputExitsWithCodeTwoAndOneMessageAndWritesNothing) {
  const std::vector<BadCli> rows = {
      {"run bad.yaml --out out", "afmpc: bad.yaml:2:13: duration_s: got -1 (allowed: > 0 and finite)\n"},
      {"run missing.yaml --out out", "afmpc: missing.yaml: no such file\n"},
      {"run . --out out", "afmpc: .: is a directory, expected a scenario file\n"},
      {"run good.yaml --out out --controller nope",
       "afmpc: controller: 'nope' is not a controller of good (allowed: one of pid, do-afmpc)\n"},
      {"run good.yaml --out out --set duration_s",
       "afmpc: --set duration_s: expected KEY=VALUE, e.g. --set mpc.horizon.initial=12\n"},
      {"run good.yaml --out out --set duration_s=0.3",
       "afmpc: --set duration_s: duration_s: got 0.3 (allowed: a multiple of sample_time_s "
       "(0.2))\n"},
      {"run good.yaml --out out --set nominal.inertia_xx=1e308",
       "afmpc: --set nominal.inertia_xx: nominal.inertia_xx: got 1e+308 (allowed: <= 1e6 [SI units])\n"},
      {"run good.yaml --out out --dump-qp out.qp",
       "afmpc: --dump-qp: select exactly one controller with --controller (the file holds one run's QPs)\n"},
      {"run good.yaml --out out --dump-qp out.qp --controller pid",
       "afmpc: --dump-qp: controller 'pid' is a PID controller and solves no QP\n"},
      {"run good.yaml --out out --dump-qp out.qp --controller nope",
       "afmpc: controller: 'nope' is not a controller of good (allowed: one of pid, do-afmpc)\n"},
      {"qp bench missing.qp", "afmpc qp bench: missing.qp: cannot open file\n"},
  };
  for (const BadCli& row : rows) {
    const Outcome o = run(row.args);
    EXPECT_EQ(o.exit_code, 2) << row.args;
    EXPECT_EQ(o.err, row.expected_stderr) << row.args;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << row.args << ": the output folder was created";
    EXPECT_FALSE(fs::exists(dir_ / "out.qp")) << row.args << ": the QP dump was created";
  }
}

TEST_F(Cli, BadFlagsExitWithCodeTwo) {
  // CLI11 writes these messages; the first line is asserted exactly, the usage text that follows is not.
  const std::vector<BadCli> rows = {
      {"", "A subcommand is required"},
      {"frobnicate", "A subcommand is required"},
      {"run", "scenario is required"},
      {"run good.yaml --bogus", "The following argument was not expected: --bogus"},
      {"run good.yaml --out", "--out: 1 required TEXT missing"},
      {"qp bench --reps 0 x.qp", "--reps: Value 0 not in range 1 to 1000000"},
      {"qp bench --cold --warm x.qp", "--cold excludes --warm"},
      {"qp bench --evict -1 x.qp", "--evict: Value -1 not in range 0 to 1048576"},
      {"qp bench --evict-code -1 x.qp", "--evict-code: Value -1 not in range 0 to 65536"},
      {"qp bench --evict-code 65537 x.qp", "--evict-code: Value 65537 not in range 0 to 65536"},
      {"reproduce --scenarios /nonexistent/afmpc",
       "--scenarios: Directory does not exist: /nonexistent/afmpc"},
  };
  for (const BadCli& row : rows) {
    const Outcome o = run(row.args);
    EXPECT_EQ(o.exit_code, 2) << row.args;
    EXPECT_EQ(o.err.substr(0, o.err.find('\n')), row.expected_stderr) << row.args;
    EXPECT_FALSE(fs::exists(dir_ / "results")) << row.args;
  }
}

// GIVEN an instance file WHEN it is benchmarked with hot caches and with other memory written and
// other code run before each solve THEN the harness says so and the solutions are the same bytes
// (the eviction touches nothing of the solver's).
TEST_F(Cli, QpBenchEvictionChangesNoSolution) {
  const std::string file = std::string(AFMPC_SOURCE_DIR) + "/tests/data/qp/cl_Np10.qps";
  const Outcome hot = run("qp bench '" + file + "' --reps 2 --solutions hot.txt");
  ASSERT_EQ(hot.exit_code, 0) << hot.err;
  const Outcome cold =
      run("qp bench '" + file + "' --reps 2 --evict 64 --evict-code 64 --solutions cold.txt");
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  EXPECT_NE(cold.out.find(", 64 KiB written before each solve, 64 KiB of other code run before each solve\n"),
            std::string::npos)
      << cold.out;
  EXPECT_EQ(hot.out.find("other code"), std::string::npos) << hot.out;
  const std::string solutions = read_text(dir_ / "hot.txt");
  EXPECT_EQ(std::count(solutions.begin(), solutions.end(), '\n'), 200);
  EXPECT_EQ(read_text(dir_ / "cold.txt"), solutions);
}

TEST_F(Cli, SameScenarioTwiceGivesByteIdenticalFiles) {
  ASSERT_EQ(run("run good.yaml --out a").exit_code, 0);
  ASSERT_EQ(run("run good.yaml --out b").exit_code, 0);
  for (const char* file : {"pid.csv", "do-afmpc.csv", "metrics.json", "scenario.resolved.yaml"}) {
    ASSERT_TRUE(fs::exists(dir_ / "a" / file)) << file;
    EXPECT_EQ(read_text(dir_ / "a" / file), read_text(dir_ / "b" / file)) << file;
  }
}

/// Every file under `dir` is complete: no temporary left, JSON parses, each CSV line ends with a
/// newline and has the header's number of fields.
void expect_only_complete_files(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << entry.path();
    const std::string text = read_text(entry.path());
    ASSERT_FALSE(text.empty()) << entry.path();
    EXPECT_EQ(text.back(), '\n') << "truncated: " << entry.path();
    if (entry.path().extension() == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(text)) << "incomplete JSON: " << entry.path();
    } else if (entry.path().extension() == ".csv") {
      std::istringstream lines(text);
      std::string line;
      std::getline(lines, line);
      const auto fields = std::count(line.begin(), line.end(), ',');
      while (std::getline(lines, line))
        ASSERT_EQ(std::count(line.begin(), line.end(), ','), fields) << entry.path();
    }
  }
}

/// Starts `afmpc <args>` in `dir`, sends `signal_number` after `delay`, returns the exit status.
int interrupt_after(const fs::path& dir, std::vector<std::string> args, int signal_number,
                    std::chrono::milliseconds delay) {
  args.insert(args.begin(), kCli);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, (dir / "stdout.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, (dir / "stderr.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, kCli.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  std::this_thread::sleep_for(delay);
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

TEST_F(Cli, InterruptedRunExits130And143AndLeavesNoPartialFile) {
  // 1e5 s of DO-AFMPC (5e5 samples) runs for minutes: the signal always arrives mid-run.
  for (const auto& [signal_number, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const fs::path out = dir_ / ("out" + std::to_string(signal_number));
    const int status = interrupt_after(dir_,
                                       {"run", (dir_ / "good.yaml").string(), "--set", "duration_s=100000",
                                        "--controller", "do-afmpc", "--out", out.string()},
                                       signal_number, std::chrono::milliseconds(500));
    EXPECT_EQ(status, code);
    EXPECT_EQ(read_text(dir_ / "stderr.txt"), "afmpc: interrupted; no partial result file left\n");
    EXPECT_FALSE(fs::exists(out)) << "results written for an interrupted run";
  }
}

TEST_F(Cli, InterruptedReproduceLeavesOnlyCompleteFiles) {
  // Interrupt at several points of the run (the later ones may fall into the writing phase or
  // after the end, which must then be a clean exit 0).
  for (const int delay_ms : {300, 1500, 4000}) {
    const fs::path out = dir_ / ("repro" + std::to_string(delay_ms));
    const int status = interrupt_after(dir_, {"reproduce", "--out", out.string()}, SIGINT,
                                       std::chrono::milliseconds(delay_ms));
    EXPECT_TRUE(status == 130 || status == 0) << "exit status " << status << " after " << delay_ms << " ms";
    expect_only_complete_files(out);
  }
}

}  // namespace
