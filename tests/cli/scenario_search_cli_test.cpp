// `afmpc reproduce` without --scenarios (apps/afmpc/scenario_dir.hpp): a copy of the binary in a
// prefix finds <prefix>/share/afmpc/scenarios from any folder, else ./scenarios, else exits 2
// listing where it looked. (scripts/test.sh checks the same on the real `cmake --install`.)
#include "cli_fixture.hpp"

namespace afmpc::cli_test {
namespace {

class ScenarioSearchCli : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    binary_ = dir_ / "prefix" / "bin" / "afmpc";
    fs::create_directories(binary_.parent_path());
    fs::copy_file(kCli, binary_);
    fs::create_directories(dir_ / "elsewhere");
  }
  const std::string tiny_ = "name: tiny\nduration_s: 1\ncontrollers: [pid]\n";
  fs::path binary_;  // the copy in <scratch>/prefix/bin
};

TEST_F(ScenarioSearchCli, InstalledScenariosAreFoundFromAnyFolder) {
  write("prefix/share/afmpc/scenarios/e9_tiny.yaml", tiny_);
  const Outcome help = run("reproduce --help", dir_ / "elsewhere", binary_.string());
  EXPECT_NE(help.out.find("\nfound: " + (dir_ / "prefix" / "share" / "afmpc" / "scenarios").string() + "\n"),
            std::string::npos)
      << help.out;
  const Outcome o = run("reproduce --out o", dir_ / "elsewhere", binary_.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "o" / "e9_tiny" / "pid.csv"));
}

TEST_F(ScenarioSearchCli, ElseTheCurrentFoldersScenarios) {
  write("elsewhere/scenarios/e9_tiny.yaml", tiny_);
  const Outcome o = run("reproduce --out o", dir_ / "elsewhere", binary_.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "o" / "e9_tiny" / "pid.csv"));
}

TEST_F(ScenarioSearchCli, NoneFoundExitsTwoListingThePlacesSearched) {
  write("prefix/share/afmpc/scenarios/readme.txt", "not a scenario\n");
  const Outcome o = run("reproduce --out o", dir_ / "elsewhere", binary_.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "afmpc: reproduce: no folder of scenario files (*.yaml, *.yml) found; searched:\n  " +
                       (dir_ / "prefix" / "share" / "afmpc" / "scenarios").string() +
                       " (<folder of the afmpc executable>/../share/afmpc/scenarios): holds no scenario file "
                       "(*.yaml, *.yml)\n"
                       "  ./scenarios (in the current folder): no such folder\n"
                       "pass --scenarios DIR, or run afmpc from a folder that has scenarios/\n");
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "o"));
  const Outcome empty = run("reproduce --scenarios . --out o", dir_ / "elsewhere", binary_.string());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_EQ(empty.err, "afmpc: --scenarios .: holds no scenario file (*.yaml, *.yml)\n");
}

}  // namespace
}  // namespace afmpc::cli_test
