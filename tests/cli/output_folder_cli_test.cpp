// The output folder of run, reproduce and montecarlo (apps/afmpc/output_folder.hpp): a reused
// --out is refused without --force; --force (and the default folder) removes exactly what the
// earlier run wrote, and nothing when the folder holds a file afmpc did not write.
#include "cli_fixture.hpp"

namespace afmpc::cli_test {
namespace {

class OutputFolderCli : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    write("good.yaml", "name: good\nduration_s: 2\ncontrollers: [pid, do-afmpc]\n");
    write("tiny/e9_tiny.yaml", "name: tiny\nduration_s: 1\ncontrollers: [pid]\n");
    write("mc.yaml",
          "name: mc\nduration_s: 1\ncontrollers: [pid]\nmonte_carlo: {draws: 2, mass_scale: {min: 0.9, max: "
          "1.1}}\n");
  }
  /// The manifest's paths (no comments).
  std::string manifest(const fs::path& folder) {
    std::istringstream in(read_text(folder / ".afmpc-manifest"));
    std::string line, out;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != '#') out += line + "\n";
    }
    return out;
  }
};

TEST_F(OutputFolderCli, ReusedOutIsRefusedWithoutForce) {
  ASSERT_EQ(run("run good.yaml --no-plot --out o").exit_code, 0);
  EXPECT_EQ(manifest(dir_ / "o"),
            "do-afmpc.csv\nmetrics.json\npid.csv\nscenario.resolved.yaml\ntiming.json\n");
  const std::string metrics = read_text(dir_ / "o" / "metrics.json");
  const Outcome o = run("run good.yaml --no-plot --out o --controller pid");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(
      o.err,
      "afmpc: o: the output folder is not empty (it holds 'do-afmpc.csv', 'metrics.json', 'pid.csv' and 3 "
      "more); pass --force to replace what an earlier afmpc run wrote there, or choose another --out\n");
  EXPECT_EQ(read_text(dir_ / "o" / "metrics.json"), metrics) << "a refused run changed the folder";
  EXPECT_EQ(run("run good.yaml --no-plot --out empty --force").exit_code, 0) << "--force into a new folder";
}

TEST_F(OutputFolderCli, ForceRemovesTheStaleFilesOfTheEarlierRun) {
  ASSERT_EQ(run("run good.yaml --no-plot --out o").exit_code, 0);
  ASSERT_EQ(run("run good.yaml --no-plot --out o --force --controller pid").exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "o" / "do-afmpc.csv")) << "a stale CSV is left beside the new metrics";
  EXPECT_EQ(manifest(dir_ / "o"), "metrics.json\npid.csv\nscenario.resolved.yaml\ntiming.json\n");
  EXPECT_EQ(read_text(dir_ / "o" / "metrics.json").find("do-afmpc"), std::string::npos);
}

TEST_F(OutputFolderCli, ForceNeverRemovesAFileAfmpcDidNotWrite) {
  ASSERT_EQ(run("run good.yaml --no-plot --out o").exit_code, 0);
  write("o/notes.txt", "mine\n");
  Outcome o = run("run good.yaml --no-plot --out o --force --controller pid");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(
      o.err,
      "afmpc: o: the output folder holds files afmpc did not write there ('notes.txt'); afmpc replaces only "
      "the files its .afmpc-manifest lists: move the others away or choose another --out\n");
  EXPECT_TRUE(fs::exists(dir_ / "o" / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir_ / "o" / "do-afmpc.csv")) << "the refusal removed the earlier results";
  // An empty folder of the user's is not a file: it does not block, and is never removed.
  fs::remove(dir_ / "o" / "notes.txt");
  fs::create_directories(dir_ / "o" / "mine");
  for (int i = 0; i < 2; ++i) ASSERT_EQ(run("run good.yaml --no-plot --out o --force").exit_code, 0);
  EXPECT_TRUE(fs::is_directory(dir_ / "o" / "mine"));
  // A folder afmpc did not write (no manifest), and a manifest that points outside the folder.
  write("foreign/a.csv", "x\n");
  o = run("run good.yaml --no-plot --out foreign --force");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("('a.csv') and no .afmpc-manifest"), std::string::npos) << o.err;
  write("keep.txt", "mine\n");
  write("evil/.afmpc-manifest", "../keep.txt\n" + (dir_ / "keep.txt").string() + "\n");
  EXPECT_EQ(run("run good.yaml --no-plot --out evil --force").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "keep.txt")) << "a manifest line outside the folder removed a file";
  EXPECT_EQ(run("run good.yaml --no-plot --out good.yaml").err,
            "afmpc: good.yaml: the output folder exists and is not a folder\n");
}

TEST_F(OutputFolderCli, TheDefaultFolderIsReplacedAndKeepsOtherOutputsInside) {
  ASSERT_EQ(run("run good.yaml --no-plot").exit_code, 0);
  ASSERT_EQ(run("run good.yaml --no-plot --controller pid").exit_code, 0)
      << "a second run with the default --out";
  EXPECT_FALSE(fs::exists(dir_ / "results" / "good" / "do-afmpc.csv"));
  // reproduce's default folder results/ holds run's results/good: another output, left alone.
  for (int i = 0; i < 2; ++i) {
    const Outcome o = run("reproduce --scenarios tiny");
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  EXPECT_TRUE(fs::exists(dir_ / "results" / "e9_tiny" / "pid.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "results" / "good" / "pid.csv"));
  EXPECT_EQ(manifest(dir_ / "results").find("good/"), std::string::npos);
  // With an explicit --out, reproduce too needs --force.
  EXPECT_EQ(run("reproduce --scenarios tiny --out results").exit_code, 2);
  EXPECT_EQ(run("reproduce --scenarios tiny --out results --force").exit_code, 0);
}

TEST_F(OutputFolderCli, MontecarloRefusesAReusedOutButShardsShareOne) {
  ASSERT_EQ(run("montecarlo mc.yaml --no-plot --out m").exit_code, 0);
  EXPECT_EQ(run("montecarlo mc.yaml --no-plot --out m").exit_code, 2);
  EXPECT_EQ(run("montecarlo mc.yaml --no-plot --out m --force").exit_code, 0);
  for (const char* shard : {"0/2", "1/2", "1/2"}) {  // the last: a retried shard overwrites its file
    EXPECT_EQ(
        run(std::string("montecarlo mc.yaml --no-plot --no-plot --out parts --shard ") + shard).exit_code, 0)
        << shard;
  }
  EXPECT_EQ(run("merge parts/partial-0-of-2.json parts/partial-1-of-2.json --out parts").exit_code, 0);
}

TEST_F(OutputFolderCli, AQpDumpInsideTheOutFolderIsPartOfTheRun) {
  fs::create_directories(dir_ / "q");
  for (const char* force : {"", " --force"}) {
    const Outcome o =
        run(std::string("run good.yaml --no-plot --no-plot --out q --controller do-afmpc --dump-qp q/x.qp") +
            force);
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  EXPECT_EQ(manifest(dir_ / "q"), "do-afmpc.csv\nmetrics.json\nscenario.resolved.yaml\ntiming.json\nx.qp\n");
  const Outcome o = run("run good.yaml --no-plot --out none --controller do-afmpc --dump-qp none/x.qp");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "afmpc: --dump-qp none/x.qp: cannot open file for writing\n");
}

TEST_F(OutputFolderCli, MontecarloWithNothingToDrawIsRefused) {
  const Outcome o = run("montecarlo good.yaml --draws 10 --out m");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(
      o.err,
      "afmpc: good.yaml: monte_carlo: nothing to draw: the scenario has no monte_carlo block, so every draw "
      "would be the same run; add a range, e.g. monte_carlo: {mass_scale: {min: 0.9, max: 1.1}} "
      "(docs/scenario-format.md), or use afmpc run\n");
  EXPECT_NE(run("montecarlo mc.yaml --no-plot --set 'monte_carlo={draws: 3}'")
                .err.find("its monte_carlo block sets no range"),
            std::string::npos);
  EXPECT_NE(run("montecarlo mc.yaml --no-plot --set 'monte_carlo.mass_scale.max=0.9'")
                .err.find("every range of its monte_carlo block has min = max"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "m"));
  EXPECT_FALSE(fs::exists(dir_ / "results"));
}

}  // namespace
}  // namespace afmpc::cli_test
