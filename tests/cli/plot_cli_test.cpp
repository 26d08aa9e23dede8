// `afmpc run` and `afmpc montecarlo` / `merge` draw their figures into the output
// folder: on by default when gnuplot is installed, never with --no-plot, and without
// gnuplot one line on stderr and the run carries on.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kCli = AFMPC_CLI_PATH;
const fs::path kScenarios = fs::path(AFMPC_SOURCE_DIR) / "scenarios";
const char* const kNoGnuplot = "afmpc: gnuplot not found, so no plots were drawn (--no-plot skips them)\n";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool gnuplot_installed() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

/// The names of the files in `dir` that end with `extension`.
std::set<std::string> files(const fs::path& dir, const std::string& extension) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == extension) out.insert(entry.path().filename().string());
  }
  return out;
}

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(kCli.empty()) << "AFMPC_CLI_PATH is empty: the afmpc_cli target was not built";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("afmpc_plot_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `[env] afmpc <args>` in the scratch folder; returns the exit code, keeps stderr.
  int run(const std::string& args, const std::string& env = "") {
    const std::string command =
        "cd '" + dir_.string() + "' && " + env + " '" + kCli + "' " + args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
  std::string err_;
};

const std::string kRun =
    "run " + (kScenarios / "e2_tracking.yaml").string() +
    " --set duration_s=2 --set metrics.transient_s=0 --controller pid --controller do-afmpc";
const std::string kMonteCarlo = "montecarlo " + (kScenarios / "e4_uncertainty_montecarlo.yaml").string() +
                                " --set duration_s=2 --set metrics.transient_s=0 --draws 2";

TEST_F(PlotCli, RunDrawsEveryFigureByDefaultAndNoneWithNoPlot) {
  ASSERT_EQ(run(kRun + " --no-plot --out quiet"), 0) << err_;
  EXPECT_EQ(err_, "");
  EXPECT_TRUE(files(dir_ / "quiet", ".svg").empty());
  EXPECT_TRUE(files(dir_ / "quiet", ".gp").empty());
  EXPECT_EQ(files(dir_ / "quiet", ".csv"), (std::set<std::string>{"pid.csv", "do-afmpc.csv"}));
  if (!gnuplot_installed()) GTEST_SKIP() << "gnuplot is not installed: no figure can be drawn here";
  ASSERT_EQ(run(kRun + " --out drawn"), 0) << err_;
  EXPECT_EQ(err_, "");
  const std::set<std::string> figures = {"attitude.svg", "error.svg", "torques.svg", "horizon.svg",
                                         "disturbance.svg"};
  EXPECT_EQ(files(dir_ / "drawn", ".svg"), figures);
  for (const std::string& svg : figures) {
    const std::string text = read_text(dir_ / "drawn" / svg);
    EXPECT_NE(text.find("</svg>"), std::string::npos) << svg << " is incomplete";
  }
  ASSERT_EQ(run(kRun + " --plot --out explicit"), 0) << err_;
  EXPECT_EQ(files(dir_ / "explicit", ".svg"), figures);
}

TEST_F(PlotCli, WithoutGnuplotSaysSoOnceAndCarriesOn) {
  ASSERT_EQ(run(kRun + " --out run", "PATH=/nonexistent"), 0) << err_;
  EXPECT_EQ(err_, kNoGnuplot);
  EXPECT_TRUE(files(dir_ / "run", ".svg").empty());
  EXPECT_TRUE(fs::exists(dir_ / "run" / "metrics.json"));
  ASSERT_EQ(run(kMonteCarlo + " --out mc", "PATH=/nonexistent"), 0) << err_;
  EXPECT_EQ(err_, kNoGnuplot);
  EXPECT_TRUE(fs::exists(dir_ / "mc" / "montecarlo.json"));
  EXPECT_TRUE(files(dir_ / "mc", ".svg").empty());
}

TEST_F(PlotCli, MonteCarloAndMergeDrawTheRmseDistribution) {
  ASSERT_EQ(run(kMonteCarlo + " --no-plot --out quiet"), 0) << err_;
  EXPECT_TRUE(files(dir_ / "quiet", ".svg").empty());
  if (!gnuplot_installed()) GTEST_SKIP() << "gnuplot is not installed: no figure can be drawn here";
  ASSERT_EQ(run(kMonteCarlo + " --out mc"), 0) << err_;
  EXPECT_EQ(err_, "");
  EXPECT_EQ(files(dir_ / "mc", ".svg"), std::set<std::string>{"rmse_distribution.svg"});
  EXPECT_NE(read_text(dir_ / "mc" / "rmse_distribution.svg").find("</svg>"), std::string::npos);
  // Shards draw nothing; their merge draws the figure of the whole campaign.
  ASSERT_EQ(run(kMonteCarlo + " --shard 0/2 --out shards"), 0) << err_;
  ASSERT_EQ(run(kMonteCarlo + " --shard 1/2 --out shards"), 0) << err_;
  EXPECT_TRUE(files(dir_ / "shards", ".svg").empty());
  ASSERT_EQ(run("merge shards/partial-0-of-2.json shards/partial-1-of-2.json --out merged"), 0) << err_;
  EXPECT_EQ(read_text(dir_ / "merged" / "rmse_distribution.gp"),
            read_text(dir_ / "mc" / "rmse_distribution.gp"));
  EXPECT_EQ(files(dir_ / "merged", ".svg"), std::set<std::string>{"rmse_distribution.svg"});
}

}  // namespace
