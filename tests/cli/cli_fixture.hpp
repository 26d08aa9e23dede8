#pragma once
// A scratch folder per test and a way to run the built afmpc binary in it (for the cli tests
// of tests/cli other than cli_test.cpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace afmpc::cli_test {

namespace fs = std::filesystem;

inline const std::string kCli = AFMPC_CLI_PATH;
inline const fs::path kSourceDir = AFMPC_SOURCE_DIR;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh scratch folder per test, removed afterwards.
class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(kCli.empty()) << "AFMPC_CLI_PATH is empty: the afmpc_cli target was not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("afmpc_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const fs::path& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  /// Runs `<binary> <args>` in `cwd` (the scratch folder by default) through the shell; stdout
  /// and stderr captured (in the scratch folder).
  Outcome run(const std::string& args, const fs::path& cwd = {}, const std::string& binary = kCli) {
    const std::string command = "cd '" + (cwd.empty() ? dir_ : cwd).string() + "' && '" + binary + "' " +
                                args + " >'" + (dir_ / "stdout.txt").string() + "' 2>'" +
                                (dir_ / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    Outcome o;
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = read_text(dir_ / "stdout.txt");
    o.err = read_text(dir_ / "stderr.txt");
    return o;
  }
  fs::path dir_;
};

}  // namespace afmpc::cli_test
